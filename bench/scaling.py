"""Scaling: generated effects of 1k, 10k and 100k lines (bench/generate.py), each compiled whole
(every technique and pass to glsl330) in a fresh process with the parser built: time by stage,
peak memory, and the slope.

Time is the median of several compiles in the process (one at the largest size).  Peak memory is
the process's peak resident set (`resource.getrusage(...).ru_maxrss`) above its resident set
before the compile (after a small warm-up compile); `--tracemalloc` adds the peak of Python allocations (a slower, separate run).  The slope
is the exponent b of time ~ lines^b between neighbouring sizes: 1.0 is linear.
    python bench/scaling.py [--sizes 1000,10000,100000] [--tracemalloc]
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import CHILD_ENV, prepare_children, table  # noqa: E402
from generate import effect  # noqa: E402

SIZES = (1000, 10000, 100000)

_CHILD = """
import json, statistics, sys, time
from pathlib import Path
path, repeat, trace = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
try:
    import resource
except ImportError:  # not on Windows
    resource = None
from fxc.pipeline import Options, _check, _compile, parse_file
sys.path.insert(0, sys.argv[4])
from generate import effect
warm = Path(path).with_name("warm.fx")
warm.write_text(effect(1))
_compile(_check(parse_file(str(warm))), "glsl330")  # imports, parser tables, intrinsics

def peak_kib():
    if resource is None:
        return 0
    kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return kib // 1024 if sys.platform == "darwin" else kib  # bytes there, KiB elsewhere

def current_kib():
    try:  # Linux: resident pages now
        with open("/proc/self/statm") as f:
            import os
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024
    except (OSError, ValueError, AttributeError):
        return peak_kib()

before = current_kib()
if trace:
    import tracemalloc
    tracemalloc.start()
runs = []
for _ in range(repeat):
    t0 = time.perf_counter()
    front = parse_file(path)
    t1 = time.perf_counter()
    checked = _check(front, Options())
    t2 = time.perf_counter()
    result = _compile(checked, "glsl330")
    t3 = time.perf_counter()
    assert result.ok, [d.message for d in result.diags][:5]
    runs.append((t3 - t0, t1 - t0, t2 - t1, t3 - t2))
    lines = sum(len(f.line_starts) for f in front.sources.files)
    passes = len(result.passes)
    del front, checked, result
peak_py = tracemalloc.get_traced_memory()[1] if trace else None
runs.sort()
total, fe, ck, le = runs[len(runs) // 2]
print(json.dumps({"lines": lines, "passes": passes, "total": total, "front": fe, "check": ck,
                  "lower_emit": le, "rss_before_kib": before, "rss_growth_kib": peak_kib() - before,
                  "peak_python_bytes": peak_py, "repeat": repeat}))
"""


def measure(sizes=SIZES, trace: bool = False) -> dict:
    prepare_children()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            path = Path(tmp) / f"generated_{n}.fx"
            path.write_text(effect(n))
            repeat = 5 if n <= 2000 else 3 if n <= 20000 else 1
            r = subprocess.run([sys.executable, "-c", _CHILD, str(path), str(repeat), "0",
                                str(Path(__file__).resolve().parent)], env=CHILD_ENV, capture_output=True,
                               text=True)
            if r.returncode != 0:
                raise RuntimeError(f"scaling run of {n} lines failed:\n{r.stderr[-3000:]}")
            row = json.loads(r.stdout.strip().splitlines()[-1])
            row["target"] = n
            if trace:
                r = subprocess.run([sys.executable, "-c", _CHILD, str(path), "1", "1",
                                    str(Path(__file__).resolve().parent)], env=CHILD_ENV, capture_output=True,
                                   text=True)
                row["peak_python_bytes"] = json.loads(r.stdout.strip().splitlines()[-1])["peak_python_bytes"]
            rows.append(row)
    return {"rows": rows, "trace": trace}


def slopes(rows: list[dict]) -> list[float]:
    return [math.log(b["total"] / a["total"]) / math.log(b["lines"] / a["lines"]) for a, b in zip(rows, rows[1:])]


def markdown(data: dict) -> str:
    rows = data["rows"]
    out = []
    for r in rows:
        mem = f"{r['rss_growth_kib'] / 1024:.0f}"
        row = [f"{r['lines']:,}", r["passes"], f"{r['total']:.3f}", f"{r['front']:.3f}", f"{r['check']:.3f}",
               f"{r['lower_emit']:.3f}", f"{r['total'] * 1e6 / r['lines']:.1f}",
               f"{r['total'] * 1e3 / r['passes']:.2f}", mem]
        if data["trace"]:
            row.append(f"{(r['peak_python_bytes'] or 0) / 2**20:.0f}")
        row.append(f"{r['rss_growth_kib'] * 1024 / r['lines'] / 1024:.1f}")
        out.append(row)
    header = ["lines", "passes", "total s", "front end s", "check s", "lower+emit s", "ms per 1k lines",
              "ms per pass", "peak RSS growth MiB"]
    if data["trace"]:
        header.append("tracemalloc peak MiB")
    header.append("KiB per line")
    text = [table(header, out), ""]
    s = slopes(rows)
    per_line = [r["total"] / r["lines"] for r in rows]
    if s:
        verdict = "linear" if all(0.85 <= x <= 1.15 for x in s) else \
            "worse than linear" if any(x > 1.15 for x in s) else "better than linear (fixed costs dominate the small size)"
        text.append("Slope (exponent b in time ∝ lines^b between neighbouring sizes): " +
                    ", ".join(f"{a['lines']:,}→{b['lines']:,}: **{x:.2f}**" for a, b, x in zip(rows, rows[1:], s)) +
                    f"; time per line at the largest size is {per_line[-1] / per_line[0]:.2f}× that at the smallest: "
                    f"**{verdict}**.")
    text.append("")
    text.append("Repeats per size: " + ", ".join(f"{r['lines']:,}: {r['repeat']}" for r in rows) +
                " (median).  Memory: the process's peak resident set above its resident set before the "
                "compiles (after a small warm-up compile: imports, tables); interpreter and fxc themselves "
                "are not in it; at the smallest size it is mostly the allocator's first arenas, so the "
                "KiB per line of the larger sizes are the ones to compare.")
    return "\n".join(text) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default=",".join(map(str, SIZES)))
    ap.add_argument("--tracemalloc", action="store_true")
    args = ap.parse_args()
    print(markdown(measure([int(x) for x in args.sizes.split(",")], args.tracemalloc)))


if __name__ == "__main__":
    main()
