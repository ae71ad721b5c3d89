"""A headless GL context for tests (EGL: Mesa's llvmpipe on machines without a GPU)."""

from __future__ import annotations

import functools

import numpy as np


@functools.cache
def context():
    import moderngl

    return moderngl.create_context(standalone=True, backend="egl")


def link(vertex: str, fragment: str):
    """Compiles and links with the driver; moderngl raises with the driver's log on failure."""
    return context().program(vertex_shader=vertex, fragment_shader=fragment)


def render_quad(vertex: str, fragment: str, size=(4, 4), uniforms=None, attributes=("a_POSITION0",)) -> np.ndarray:
    """Draws a full-screen quad (POSITION in clip space, TEXCOORD0 top-left (0,0)) into an RGBA32F
    target and returns its pixels, row 0 at the top, as the image is stored."""
    ctx = context()
    prog = link(vertex, fragment)
    for name, value in (uniforms or {}).items():
        if name in prog:
            prog[name].value = value
    # D3D's full-screen quad: clip-space corners, uv (0,0) at the top-left
    quad = np.array([
        -1, 1, 0, 1, 0, 0,
        1, 1, 0, 1, 1, 0,
        -1, -1, 0, 1, 0, 1,
        1, -1, 0, 1, 1, 1,
    ], dtype="f4")
    vbo = ctx.buffer(quad.tobytes())
    layout = []
    if "a_POSITION0" in prog:
        layout.append("a_POSITION0")
    if "a_TEXCOORD0" in prog:
        layout.append("a_TEXCOORD0")
    fmt = " ".join(["4f" if "a_POSITION0" in layout else "16x", "2f" if "a_TEXCOORD0" in layout else "8x"])
    vao = ctx.vertex_array(prog, [(vbo, fmt, *layout)])
    tex = ctx.texture(size, 4, dtype="f4")
    fbo = ctx.framebuffer([tex])
    fbo.use()
    ctx.viewport = (0, 0, *size)
    fbo.clear(0, 0, 0, 0)
    vao.render(mode=ctx.TRIANGLE_STRIP if hasattr(ctx, "TRIANGLE_STRIP") else 5)
    data = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype="f4").reshape(size[1], size[0], 4)
    for o in (vao, vbo, fbo, tex, prog):
        o.release()
    return data.copy()
