"""Render timing: every technique of every demo effect, CPU time per frame and GPU time per pass.

    python bench/render.py [--size 1920x1080] [--frames 20] [--json FILE]

GPU time comes from GL timer queries around each draw (one query per pass, reused); CPU time is
the runtime's time to issue a frame without reading it back, minus nothing: it includes waiting
for the queries, so on a GPU it is an upper bound of the runtime's own overhead.  On Mesa's
llvmpipe "GPU" time is CPU rasterisation time.  Numbers, not assertions: benchmarks never fail.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fxc.runtime.context import create_context  # noqa: E402
from fxc.runtime.runner import EffectRunner  # noqa: E402


def measure(path: Path, size, frames: int, ctx) -> list[dict]:
    rows = []
    runner = EffectRunner(str(path), size=size, ctx=ctx, profile=True)
    try:
        for tech in runner.technique_names():
            params = {"UsePhoto": False} if runner.effect.parameter("UsePhoto") else None
            for _ in range(3):  # warm: programs, textures, targets
                runner.render(tech, params, read=False)
            runner.pass_times.clear()
            cpu = []
            for k in range(frames):
                t0 = time.perf_counter()
                runner.render(tech, params, time=k / 60, read=False)
                ctx.finish()
                cpu.append((time.perf_counter() - t0) * 1000)
            gpu = {p: statistics.median(v) / 1e6 for (t, p), v in runner.pass_times.items() if t == tech}
            frame_ms = statistics.median(cpu)
            rows.append({"effect": path.stem, "technique": tech, "frame_ms": frame_ms, "fps": 1000 / frame_ms,
                         "gpu_ms_per_pass": gpu, "gpu_ms": sum(gpu.values()),
                         "cpu_overhead_ms_per_draw": max(0.0, frame_ms - sum(gpu.values())) /
                         max(1, sum(len(v) for (t, _), v in runner.pass_times.items() if t == tech) / frames)})
    finally:
        runner.release()
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("effects", nargs="*", help="effect files (default: effects/*.fx)")
    args = ap.parse_args(argv)
    size = tuple(int(x) for x in args.size.split("x"))
    ctx = create_context()
    paths = [Path(p) for p in args.effects] or sorted((ROOT / "effects").glob("*.fx"))
    rows = []
    print(f"# {ctx.info['GL_RENDERER']} — {size[0]}x{size[1]}, median of {args.frames} frames")
    print(f"{'effect':26} {'technique':28} {'frame ms':>9} {'fps':>8} {'gpu ms':>8} {'cpu/draw ms':>11}")
    for path in paths:
        for r in measure(path, size, args.frames, ctx):
            rows.append(r)
            print(f"{r['effect']:26} {r['technique']:28} {r['frame_ms']:9.2f} {r['fps']:8.1f} {r['gpu_ms']:8.2f} "
                  f"{r['cpu_overhead_ms_per_draw']:11.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps({"renderer": ctx.info["GL_RENDERER"], "size": size, "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
