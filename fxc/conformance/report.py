"""The conformance table: printed, as JSON, as Markdown.

Columns: ``cases``; ``passed``; ``failed`` (unexpected: wrong values, rejected cases, and
expected failures that pass); ``xfail`` (known fxc limitations, marked in the case with the
reason); ``glslang`` (cases glslang's HLSL front end also rendered); ``disagreements`` (of those,
the cases where glslang's image differs from fxc's; information, not failure).
"""

from __future__ import annotations

import json

from . import AREAS

COLUMNS = ("cases", "passed", "failed", "xfail", "glslang", "disagreements")


def summarize(results, target: str, mode: str) -> dict:
    areas: dict[str, dict[str, int]] = {}
    for r in results:
        a = areas.setdefault(r.case.area, dict.fromkeys(COLUMNS, 0))
        a["cases"] += 1
        a["passed"] += r.status == "pass"
        a["failed"] += r.status in ("fail", "xpass")
        a["xfail"] += r.status == "xfail"
        a["glslang"] += r.glslang is not None
        a["disagreements"] += r.glslang == "disagree"
    order = [a for a in AREAS if a in areas] + sorted(a for a in areas if a not in AREAS)
    total = {c: sum(areas[a][c] for a in order) for c in COLUMNS}
    return {
        "target": target,
        "mode": mode,
        "total": total,
        "areas": {a: areas[a] for a in order},
        "cases": [{"id": r.case.id, "area": r.case.area, "status": r.status, "detail": r.detail,
                   "glslang": r.glslang, "glslang_detail": r.glslang_detail} for r in results],
    }


def table(summary: dict) -> str:
    rows = [("area",) + COLUMNS]
    rows += [(a,) + tuple(str(v[c]) for c in COLUMNS) for a, v in summary["areas"].items()]
    rows.append(("total",) + tuple(str(summary["total"][c]) for c in COLUMNS))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = []
    for k, r in enumerate(rows):
        lines.append("  ".join(r[0].ljust(widths[0]) if i == 0 else r[i].rjust(widths[i]) for i in range(len(r))))
        if k == 0 or k == len(rows) - 2:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def text(summary: dict) -> str:
    """The table and, below it, every unexpected failure and every expected one with its reason."""
    out = [summary["mode"], "", table(summary)]
    bad = [c for c in summary["cases"] if c["status"] in ("fail", "xpass")]
    known = [c for c in summary["cases"] if c["status"] == "xfail"]
    if bad:
        out += ["", "failed:"] + [f"  {c['id']}: {_one_line(c['detail'])}" for c in bad]
    if known:
        out += ["", "expected to fail:"] + [f"  {c['id']}: {_one_line(c['detail'])}" for c in known]
    return "\n".join(out) + "\n"


def _one_line(s: str, limit: int = 400) -> str:
    s = " ".join(s.split())
    return s if len(s) <= limit else s[: limit - 3] + "..."


def markdown(summary: dict) -> str:
    out = [f"Target `{summary['target']}`: {summary['mode']}.", ""]
    out.append("| area | " + " | ".join(COLUMNS) + " |")
    out.append("|---|" + "---:|" * len(COLUMNS))
    for a, v in summary["areas"].items():
        out.append(f"| {a} | " + " | ".join(str(v[c]) for c in COLUMNS) + " |")
    out.append("| **total** | " + " | ".join(f"**{summary['total'][c]}**" for c in COLUMNS) + " |")
    sections = (("Unexpected failures", ("fail", "xpass"), "detail"),
                ("Expected failures (known fxc limitations)", ("xfail",), "detail"))
    for title, statuses, key in sections:
        rows = [c for c in summary["cases"] if c["status"] in statuses]
        if rows:
            out += ["", f"{title}:", ""] + [f"- `{c['id']}`: {_md(c[key])}" for c in rows]
    dis = [c for c in summary["cases"] if c["glslang"] == "disagree"]
    if dis:
        out += ["", "Disagreements with glslang:", ""] + [f"- `{c['id']}`: {_md(c['glslang_detail'])}" for c in dis]
    return "\n".join(out) + "\n"


def _md(s: str) -> str:
    return _one_line(s).replace("|", "\\|")


def write(summary: dict, path: str) -> None:
    """FILE.json or FILE.md (anything else: the printed text)."""
    if path.lower().endswith(".json"):
        data = json.dumps(summary, indent=2) + "\n"
    elif path.lower().endswith((".md", ".markdown")):
        data = markdown(summary)
    else:
        data = text(summary)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(data)
