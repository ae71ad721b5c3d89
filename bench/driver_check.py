"""Compiles every pass of every demo effect to glsl330 and links it on this machine's GL driver
(headless EGL), printing the renderer and the counts.  Run it on each driver fxc targets, e.g.
through the device tool on an NVIDIA GPU:  python bench/driver_check.py
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fxc.diagnostics import render_all  # noqa: E402
from fxc.pipeline import compile_file  # noqa: E402


def main() -> int:
    import moderngl

    ctx = moderngl.create_context(standalone=True, backend="egl")
    print(f"GL_RENDERER: {ctx.info['GL_RENDERER']}; GL_VERSION: {ctx.info['GL_VERSION']}")
    passes = linked = 0
    failures = []
    for path in sorted((ROOT / "effects").glob("*.fx")):
        r = compile_file(str(path), "glsl330")
        if not r.ok:
            failures.append(f"{path.name}: {render_all(r.diags)}")
            continue
        for cp in r.passes:
            passes += 1
            try:
                ctx.program(vertex_shader=cp.sources["vs"], fragment_shader=cp.sources["ps"]).release()
                linked += 1
            except Exception as e:  # the driver's compile or link log
                failures.append(f"{path.name} {cp.technique}.{cp.name}: {e}")
    print(f"{linked} of {passes} passes ({2 * passes} shaders) compiled and linked")
    for f in failures:
        print("FAILED", f)
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
