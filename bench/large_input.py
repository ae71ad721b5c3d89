"""Large inputs (issue 8, "a 10 MB input compiles in time proportional to its size"): effects of
1 MB and 10 MB made of many helper functions, each compiled whole (`fxc check`'s work: preprocess,
parse, check, lower and emit glsl330) in a fresh process; prints the time of each stage, the peak
resident memory and the ratio between the sizes (10.0 for 10x the input is proportional).

Prints numbers, asserts nothing:
    python bench/large_input.py [--sizes 1,10] (MB)

Decision recorded in fxc/source.py: such inputs are compiled, not refused (the time grows about
linearly); what bounds them is memory (about 170 MB per MB of code): the preprocessor's
5,000,000-token output limit ends a compile of more than some 20 MB of dense code with a
diagnostic, and files over 64 MiB are refused unread.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_CHILD = r"""
import json, resource, sys, time
from fxc.pipeline import _check, _compile, parse_file
t0 = time.perf_counter()
front = parse_file(sys.argv[1])
t1 = time.perf_counter()
checked = _check(front)
t2 = time.perf_counter()
compiled = _compile(checked, "glsl330")
t3 = time.perf_counter()
print(json.dumps({"front": t1 - t0, "check": t2 - t1, "emit": t3 - t2, "total": t3 - t0, "ok": compiled.ok,
                  "errors": [d.message for d in compiled.diags][:3],
                  "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def effect(target_bytes: int) -> str:
    """Helper functions (loops, intrinsics, swizzles) up to the size, and one technique."""
    out = ["float4x4 WorldViewProj : WORLDVIEWPROJECTION;\nfloat4 Tint;\n"]
    n, k = len(out[0]), 0
    while n < target_bytes:
        f = (f"float3 helper{k}(float3 v, float s)\n{{\n    float3 r = v * s + Tint.xyz;\n"
             f"    for (int i = 0; i < 3; i++)\n        r = lerp(r, normalize(r + {k % 7}.0), 0.5);\n"
             f"    return saturate(r) * {k % 5 + 1}.0;\n}}\n\n")
        out.append(f)
        n += len(f)
        k += 1
    out.append("float4 VS(float4 p : POSITION) : POSITION { return mul(p, WorldViewProj); }\n"
               f"float4 PS() : COLOR {{ return float4(helper{k - 1}(Tint.xyz, 2.0) + helper0(Tint.xyz, 1.0), 1); }}\n"
               "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n")
    return "".join(out)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", default="1,10", help="sizes in MB, comma separated (default 1,10)")
    args = p.parse_args()
    sizes = [float(s) for s in args.sizes.split(",")]
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for mb in sizes:
            path = Path(tmp) / f"large_{mb:g}mb.fx"
            path.write_text(effect(int(mb * 1e6)))
            r = subprocess.run([sys.executable, "-c", _CHILD, str(path)], capture_output=True, text=True, env=env)
            if r.returncode != 0:
                print(f"{mb:g} MB: the compile failed:\n{r.stderr[-2000:]}")
                continue
            rows.append((mb, path.stat().st_size, json.loads(r.stdout.strip().splitlines()[-1])))
    print("| input | bytes | preprocess + parse s | check s | lower + emit s | total s | MB/s | peak RSS MB | ok |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
    for mb, size, d in rows:
        print(f"| {mb:g} MB | {size} | {d['front']:.2f} | {d['check']:.2f} | {d['emit']:.2f} | {d['total']:.2f} "
              f"| {size / 1e6 / d['total']:.2f} | {d['rss_mb']:.0f} | {d['ok']} {'; '.join(d['errors'])} |")
    for (mb_a, size_a, a), (mb_b, size_b, b) in zip(rows, rows[1:]):
        print(f"\n{mb_b:g} MB / {mb_a:g} MB: input x{size_b / size_a:.1f}, time x{b['total'] / a['total']:.1f}, "
              f"memory x{b['rss_mb'] / a['rss_mb']:.1f}")


if __name__ == "__main__":
    main()
