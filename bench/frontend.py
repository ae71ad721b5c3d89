"""Front-end benchmark: warm parse time per 1,000 lines and the cold start of `fxc check`.

Prints numbers; never fails on timing.  Run from the repository root:
    python bench/frontend.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from common import median_time, source_lines  # noqa: E402  (bench/common.py, beside this script)
from fxc.diagnostics import Diagnostics  # noqa: E402
from fxc.pipeline import parse_file  # noqa: E402
from fxc.preprocess import preprocess  # noqa: E402
from fxc.source import SourceManager  # noqa: E402
from fxc.syntax.parser import parse_tokens  # noqa: E402


def warm(repeat: int) -> None:
    print("## Warm parse (in process, parser built)\n")
    print("| effect | lines | preprocess ms | parse ms | total ms | ms per 1k lines |")
    print("|---|---:|---:|---:|---:|---:|")
    parse_file(str(ROOT / "effects" / "per_pixel_lighting.fx"))  # build the parser once
    totals = []
    for path in sorted((ROOT / "effects").glob("*.fx")):
        result = parse_file(str(path))
        lines = source_lines(result.sources)

        def pp_only():
            sm = SourceManager()
            return preprocess(sm.load(str(path)), sm, Diagnostics())

        toks = pp_only()
        t_pp = median_time(pp_only, repeat)
        t_parse = median_time(lambda: parse_tokens(toks, Diagnostics()), repeat)
        t_all = median_time(lambda: parse_file(str(path)), repeat)
        totals.append((lines, t_all))
        print(f"| {path.name} | {lines} | {t_pp * 1e3:.2f} | {t_parse * 1e3:.2f} | {t_all * 1e3:.2f} "
              f"| {t_all * 1e3 / lines * 1000:.2f} |")
    lines = sum(n for n, _ in totals)
    secs = sum(t for _, t in totals)
    print(f"\nAll effects: {lines} lines in {secs * 1e3:.1f} ms = "
          f"**{secs * 1e3 / lines * 1000:.1f} ms per 1,000 lines**\n")


def cold(repeat: int) -> None:
    print("## Cold start of `fxc check` (one process per run)\n")
    from common import CHILD_ENV, prepare_children  # bytecode caches, as an installed fxc has

    prepare_children()
    effect = str(ROOT / "effects" / "per_pixel_lighting.fx")
    env = CHILD_ENV

    def run(args):
        return median_time(lambda: subprocess.run([sys.executable, *args], env=env, check=False,
                                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL),
                           repeat)

    base = run(["-c", "pass"])
    check = run(["-m", "fxc", "check", effect])
    print(f"- `python -c pass`: {base * 1e3:.0f} ms")
    print(f"- `fxc check per_pixel_lighting.fx`: {check * 1e3:.0f} ms "
          f"({(check - base) * 1e3:.0f} ms above the bare interpreter, ratio {check / base:.2f})")
    out = subprocess.run([sys.executable, "-X", "importtime", "-m", "fxc", "check", effect],
                         env=env, capture_output=True, text=True)
    rows = []
    for line in out.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            parts = [p.strip() for p in line[len("import time:"):].split("|")]
            if parts[0].isdigit():
                rows.append((int(parts[1]), parts[2]))
    rows.sort(reverse=True)
    print("\nLargest cumulative imports (µs):\n")
    for us, name in rows[:8]:
        print(f"- {name.strip()}: {us}")
    heavy = [m for m in ("numpy", "moderngl", "PIL") if any(name.strip() == m for _, name in rows)]
    print(f"\nnumpy / moderngl / Pillow imported by `fxc check`: {heavy or 'none'}\n")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=15)
    args = ap.parse_args()
    warm(args.repeat)
    cold(max(5, args.repeat // 2))


if __name__ == "__main__":
    main()
