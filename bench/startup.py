"""Start-up: `fxc compile` and `fxc check` as cold processes, and what their import time goes to.

Every process is started as `python -m fxc ...` from this checkout (what the `fxc` console script
runs), with bytecode caches as an installed fxc has them (see common.CHILD_ENV).  The report also
says which heavy packages a run imports: `fxc check` and `fxc compile` must import neither numpy
nor moderngl (only `fxc render` needs them), and Lark only on a syntax error.
    python bench/startup.py [--repeat N]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import (CHILD_ENV, NO_BYTECODE_ENV, ROOT, fmt_ms, prepare_children,  # noqa: E402
                    process_time, table)

EFFECT = ROOT / "effects" / "per_pixel_lighting.fx"
MUST_NOT_IMPORT = ("numpy", "moderngl")
ALSO_SHOWN = ("PIL", "OpenGL", "lark")

# Run in a child: the CLI in process, then which packages it imported.
_MODULES_PROBE = """
import json, runpy, sys
sys.argv = ["fxc", *json.loads(sys.argv[1])]
try:
    runpy.run_module("fxc", run_name="__main__", alter_sys=True)
except SystemExit:
    pass
print("\\n@@" + json.dumps(sorted({m.split('.')[0] for m in sys.modules})))
"""

# Run in a child: imports, the first compile (one-time tables included) and a second one.
_SPLIT_PROBE = """
import sys, time
t0 = time.perf_counter()
import fxc.cli, fxc.pipeline, fxc.preprocess, fxc.syntax.parser, fxc.semantic.check
import fxc.semantic.techniques, fxc.lower, fxc.backend.glsl, fxc.backend.reflect
t1 = time.perf_counter()
from fxc.pipeline import compile_file
compile_file(sys.argv[1], "glsl330").reflection()
t2 = time.perf_counter()
compile_file(sys.argv[1], "glsl330").reflection()
t3 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2)
"""


def imported_packages(args: list[str]) -> set[str]:
    r = subprocess.run([sys.executable, "-c", _MODULES_PROBE, json.dumps(args)], env=CHILD_ENV,
                       capture_output=True, text=True)
    line = r.stdout.rsplit("@@", 1)[-1]
    return set(json.loads(line))


def import_times(args: list[str]) -> list[tuple[int, int, str]]:
    """(self µs, cumulative µs, module) of every import of one run, from `python -X importtime`."""
    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "fxc", *args], env=CHILD_ENV,
                       capture_output=True, text=True)
    rows = []
    for line in r.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            parts = [p for p in line[len("import time:"):].split("|")]
            if parts[0].strip().isdigit():
                rows.append((int(parts[0]), int(parts[1]), parts[2].strip()))
    return rows


def measure(repeat: int = 11) -> dict:
    prepare_children()
    out = {"repeat": repeat, "effect": EFFECT.name}
    with tempfile.TemporaryDirectory() as tmp:
        compile_args = ["compile", str(EFFECT), "-t", "glsl330", "-o", tmp]
        check_args = ["check", str(EFFECT)]
        py = [sys.executable]
        out["bare"] = process_time([*py, "-c", "pass"], repeat)
        out["bare_nosite"] = process_time([*py, "-S", "-c", "pass"], repeat)
        out["check"] = process_time([*py, "-m", "fxc", *check_args], repeat)
        out["compile"] = process_time([*py, "-m", "fxc", *compile_args], repeat)
        out["compile_nosite"] = process_time([*py, "-S", "-m", "fxc", *compile_args], repeat)
        out["compile_no_bytecode"] = process_time([*py, "-m", "fxc", *compile_args], max(3, repeat // 3),
                                                  env=NO_BYTECODE_ENV)
        splits = []
        for _ in range(max(3, repeat // 2)):
            r = subprocess.run([*py, "-c", _SPLIT_PROBE, str(EFFECT)], env=CHILD_ENV, capture_output=True,
                               text=True)
            splits.append(tuple(float(x) for x in r.stdout.split()))
        splits.sort(key=sum)
        out["split"] = splits[len(splits) // 2]
        out["imports"] = {name: sorted(imported_packages(a)) for name, a in
                          (("check", check_args), ("compile", compile_args))}
        out["importtime"] = import_times(compile_args)
    return out


def markdown(data: dict) -> str:
    imp, first, second = data["split"]
    bare = data["bare"]
    lines = [table(["process (median of %d)" % data["repeat"], "ms", "above `python -c pass`"], [
        ["`python -c pass`", fmt_ms(bare, 0), ""],
        ["`python -S -c pass` (no site-packages set-up)", fmt_ms(data["bare_nosite"], 0), ""],
        [f"`fxc check {data['effect']}`", fmt_ms(data["check"], 0), fmt_ms(data["check"] - bare, 0)],
        [f"`fxc compile {data['effect']} -t glsl330 -o DIR`", fmt_ms(data["compile"], 0),
         fmt_ms(data["compile"] - bare, 0)],
        ["the same compile with `python -S` (fxc needs nothing from site-packages to compile)",
         fmt_ms(data["compile_nosite"], 0), fmt_ms(data["compile_nosite"] - data["bare_nosite"], 0) + " (above `-S`)"],
        ["the same compile without bytecode caches (PYTHONDONTWRITEBYTECODE=1)",
         fmt_ms(data["compile_no_bytecode"], 0), fmt_ms(data["compile_no_bytecode"] - bare, 0)],
    ]), "",
        f"Inside one `fxc compile` process: imports {fmt_ms(imp, 0)} ms, the first compile "
        f"{fmt_ms(first, 0)} ms (one-time work included: the parse table read from its cache, "
        f"intrinsic tables), a second compile of the same effect {fmt_ms(second, 0)} ms.  The gap "
        f"between `python -c pass` and `python -S -c pass` is the interpreter's site-packages set-up "
        f"on this machine (.pth start-up hooks of installed packages), paid by every Python program "
        f"here, fxc included, and by none of the chain's programs.", ""]

    rows = data["importtime"]
    total_self = sum(r[0] for r in rows)
    by_package: dict[str, int] = defaultdict(int)
    for s, _, name in rows:
        top = name.split(".")[0]
        by_package["fxc" if top == "fxc" else "standard library" if top in sys.stdlib_module_names
                   else top] += s
    lines += [f"Import time of `fxc compile` (`python -X importtime`, one run): {total_self / 1e3:.0f} ms "
              "in all, by package (self time):", "",
              table(["package", "ms"], [[k, f"{v / 1e3:.1f}"] for k, v in
                                        sorted(by_package.items(), key=lambda kv: -kv[1])]), "",
              "The fxc modules with the most self time (module body: mostly dataclass creation and tables):",
              "", table(["module", "self ms", "cumulative ms"],
                        [[f"`{n}`", f"{s / 1e3:.1f}", f"{c / 1e3:.1f}"] for s, c, n in
                         sorted((r for r in rows if r[2].startswith("fxc")), reverse=True)[:10]]), ""]

    lines.append("Heavy packages imported:")
    lines.append("")
    ok = True
    for cmd, mods in data["imports"].items():
        bad = [m for m in MUST_NOT_IMPORT if m in mods]
        ok = ok and not bad
        shown = [m for m in MUST_NOT_IMPORT + ALSO_SHOWN if m in mods]
        verdict = "**FAILED**: imports " + ", ".join(bad) if bad else "passed"
        lines.append(f"- `fxc {cmd}`: assertion that numpy and moderngl are not imported {verdict} "
                     f"(of numpy, moderngl, PIL, OpenGL, lark it imports: {', '.join(shown) or 'none'})")
    data["assertion_ok"] = ok
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=11)
    args = ap.parse_args()
    data = measure(args.repeat)
    print(markdown(data))
    return 0 if data["assertion_ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
