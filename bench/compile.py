"""Warm compile time: every pass of every demo effect to glsl330, in process, parser built.

Prints, per effect, the median time to compile every technique and pass to glsl330 (preprocess,
parse, check, lower and emit: `parse_file`, `_check` and `_compile`, the stages `compile_file`
runs), per pass and per 1,000 source lines (the effect and the files it includes), and where the
time goes: the front end (preprocess + parse), the checker (with the effect model) and lowering +
emission.  The total is the median of whole compiles; each stage column the median of that stage.
Numbers only; never fails on timing.
    python bench/compile.py [--repeat N]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import EFFECTS, fmt_ms, source_lines, table  # noqa: E402

from fxc.pipeline import Options, _check, _compile, compile_file, parse_file  # noqa: E402


def measure(repeat: int = 9, effects=None) -> dict:
    effects = effects or EFFECTS
    compile_file(str(effects[0]), "glsl330")  # warm: imports, parser tables, intrinsic tables
    rows = []
    for path in effects:
        p = str(path)
        first = compile_file(p, "glsl330")
        if not first.ok:
            raise RuntimeError(f"{path.name} does not compile")
        stages: list[tuple[float, float, float]] = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            front = parse_file(p)
            t1 = time.perf_counter()
            checked = _check(front, Options())
            t2 = time.perf_counter()
            _compile(checked, "glsl330")
            t3 = time.perf_counter()
            stages.append((t1 - t0, t2 - t1, t3 - t2))
        total = statistics.median(sum(s) for s in stages)
        rows.append({"effect": path.name, "lines": source_lines(first.sources), "passes": len(first.passes),
                     "front": statistics.median(s[0] for s in stages),
                     "check": statistics.median(s[1] for s in stages),
                     "lower_emit": statistics.median(s[2] for s in stages), "total": total})
    return {"rows": rows, "repeat": repeat}


def markdown(data: dict) -> str:
    rows = data["rows"]
    out = [[r["effect"], r["lines"], r["passes"], fmt_ms(r["front"]), fmt_ms(r["check"]), fmt_ms(r["lower_emit"]),
            fmt_ms(r["total"]), f"{r['total'] * 1e3 / r['passes']:.2f}", f"{r['total'] * 1e6 / r['lines']:.1f}"]
           for r in rows]
    lines = sum(r["lines"] for r in rows)
    passes = sum(r["passes"] for r in rows)
    total = sum(r["total"] for r in rows)
    out.append(["**all**", lines, passes, fmt_ms(sum(r["front"] for r in rows)), fmt_ms(sum(r["check"] for r in rows)),
                fmt_ms(sum(r["lower_emit"] for r in rows)), fmt_ms(total), f"**{total * 1e3 / passes:.2f}**",
                f"**{total * 1e6 / lines:.1f}**"])
    worst = max(rows, key=lambda r: r["total"] / r["passes"])
    return (table(["effect", "lines", "passes", "front end ms", "check ms", "lower+emit ms", "total ms",
                   "ms per pass", "ms per 1k lines"], out) + "\n\n"
            f"Medians of {data['repeat']} compiles each.  All effects: {passes} passes, {lines:,} lines in "
            f"{total * 1e3:.0f} ms: **{total * 1e3 / passes:.2f} ms per pass**, {total * 1e6 / lines:.1f} ms per "
            f"1,000 lines; the slowest effect per pass is {worst['effect']} "
            f"({worst['total'] * 1e3 / worst['passes']:.2f} ms: few passes for its code).  The stage columns are "
            "medians of their own and need not add up to the total.\n")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=9)
    args = ap.parse_args()
    print(markdown(measure(args.repeat)))


if __name__ == "__main__":
    main()
