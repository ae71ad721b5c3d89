"""Resource hygiene over a long run: render N effects in a row in one process (default 1,000, the
demo effects round-robin, every technique in turn) and print the GL object census and the
resident memory every 100 renders.  Flat columns are the pass mark; nothing is asserted.

    python bench/leaks.py [--count 1000] [--size 64x64]
"""

from __future__ import annotations

import argparse
import itertools
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fxc.runtime import glraw  # noqa: E402
from fxc.runtime.context import create_context  # noqa: E402
from fxc.runtime.runner import EffectRunner  # noqa: E402


def rss_mb() -> float:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * resource.getpagesize() / 2**20


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--size", default="64x64")
    args = ap.parse_args(argv)
    size = tuple(int(x) for x in args.size.split("x"))
    ctx = create_context()
    effects = sorted((ROOT / "effects").glob("*.fx"))
    turn = itertools.count()
    start = time.perf_counter()
    print(f"{'renders':>8} {'rss MB':>8} {'s':>7}  GL objects alive")
    for n, path in zip(range(1, args.count + 1), itertools.cycle(effects)):
        runner = EffectRunner(str(path), size=size, ctx=ctx)
        names = runner.technique_names()
        runner.render(names[next(turn) % len(names)])
        runner.release()
        if n % 100 == 0 or n == 1:
            census = glraw.object_census()
            alive = ", ".join(f"{k} {v}" for k, v in census.items() if v)
            print(f"{n:8d} {rss_mb():8.1f} {time.perf_counter() - start:7.1f}  {alive}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
