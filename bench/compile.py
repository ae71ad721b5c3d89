"""Warm compile time: every pass of every demo effect to glsl330, in process, parser built.

Prints the median per effect, per pass and per 1,000 source lines, and where the time goes
(front end, checker, lowering and emission).  Numbers only; never fails on timing.
    python bench/compile.py [--repeat N]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fxc.pipeline import Options, _check, _compile, parse_file  # noqa: E402
from frontend import median_time as median  # noqa: E402  (bench/ is on sys.path when run as a script)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=9)
    args = ap.parse_args()
    effects = sorted((ROOT / "effects").glob("*.fx"))
    _compile(_check(parse_file(str(effects[0]))), "glsl330")  # warm: parser tables, imports
    print("| effect | lines | passes | front end ms | check ms | lower+emit ms | total ms | ms per pass |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    all_lines = all_passes = all_time = 0.0
    for path in effects:
        front = parse_file(str(path))
        lines = sum(len(f.line_starts) for f in front.sources.files)
        checked = _check(front, Options())
        passes = len(_compile(checked, "glsl330").passes)
        t_front = median(lambda: parse_file(str(path)), args.repeat)
        t_check = median(lambda: _check(parse_file(str(path)), Options()), args.repeat) - t_front
        t_total = median(lambda: _compile(_check(parse_file(str(path)), Options()), "glsl330"), args.repeat)
        t_emit = t_total - t_front - t_check
        all_lines += lines
        all_passes += passes
        all_time += t_total
        print(f"| {path.name} | {lines} | {passes} | {t_front * 1e3:.1f} | {t_check * 1e3:.1f} | {t_emit * 1e3:.1f} "
              f"| {t_total * 1e3:.1f} | {t_total * 1e3 / passes:.2f} |")
    print(f"\nAll: {all_passes:.0f} passes, {all_lines:.0f} lines in {all_time * 1e3:.0f} ms: "
          f"**{all_time * 1e3 / all_passes:.2f} ms per pass**, {all_time * 1e3 / all_lines * 1000:.1f} ms per 1,000 lines")


if __name__ == "__main__":
    main()
