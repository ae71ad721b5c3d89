"""A headless GL context for tests (EGL: Mesa's llvmpipe on machines without a GPU)."""

from __future__ import annotations

import functools

import numpy as np


@functools.cache
def context():
    import moderngl

    return moderngl.create_context(standalone=True, backend="egl")


def link(vertex: str, fragment: str):
    """Compiles and links with the driver (moderngl raises with the driver's log on failure),
    after glslangValidator accepts both stages: every shader a test runs is validated too."""
    from fxc.backend import spirv

    for source, stage in ((vertex, "vs"), (fragment, "ps")):
        ok, log = spirv.check_glsl(source, stage)
        assert ok, f"glslangValidator rejects the {stage} shader:\n{log}\n{source}"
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


QUAD = np.array([-1, 1, 0, 1, 0, 0, 1, 1, 0, 1, 1, 0, -1, -1, 0, 1, 0, 1, 1, -1, 0, 1, 1, 1], dtype="f4")
SPIR_V_FORMAT = 0x9551  # GL_SHADER_BINARY_FORMAT_SPIR_V


def gl():
    """PyOpenGL's GL module, on the EGL context moderngl made current."""
    import os

    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    context()
    import OpenGL

    OpenGL.ERROR_CHECKING = False  # moderngl owns the context; statuses are checked explicitly
    from OpenGL import GL

    return GL


def has_gl_spirv() -> bool:
    return "GL_ARB_gl_spirv" in context().extensions


def render_spirv(vertex: bytes, fragment: bytes, size=(4, 4), ubo: bytes | None = None,
                 entries=(b"main", b"main"), locations=(0, 1), textures=(), ubo_vs: bytes | None = None) -> np.ndarray:
    """Like render_quad, for SPIR-V modules loaded through GL_ARB_gl_spirv; the quad's POSITION is
    attribute `locations[0]` and TEXCOORD0 attribute `locations[1]` (None: unused); `ubo` holds the
    std140 uniform block (binding 0), `ubo_vs` a vertex-stage block at binding 1 when the stages'
    blocks differ; `textures` are (unit, moderngl texture) pairs."""
    import ctypes

    GL = gl()
    from OpenGL.GL.ARB.gl_spirv import glSpecializeShaderARB

    specialize = GL.glSpecializeShader if bool(GL.glSpecializeShader) else glSpecializeShaderARB
    ctx = context()
    prog = GL.glCreateProgram()
    shaders = []
    for module, kind, entry in ((vertex, GL.GL_VERTEX_SHADER, entries[0]),
                                (fragment, GL.GL_FRAGMENT_SHADER, entries[1])):
        sh = GL.glCreateShader(kind)
        GL.glShaderBinary(1, [sh], SPIR_V_FORMAT, module, len(module))
        specialize(sh, entry, 0, None, None)
        if not GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS):
            raise RuntimeError(GL.glGetShaderInfoLog(sh))
        GL.glAttachShader(prog, sh)
        shaders.append(sh)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        raise RuntimeError(GL.glGetProgramInfoLog(prog))
    tex = ctx.texture(size, 4, dtype="f4")
    fbo = ctx.framebuffer([tex])
    fbo.use()
    fbo.clear(0, 0, 0, 0)
    vbo = ctx.buffer(QUAD.tobytes())
    ubuf = ctx.buffer(ubo) if ubo else None
    vbuf = ctx.buffer(ubo_vs) if ubo_vs else None
    vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vao)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo.glo)
    for loc, offset, n in ((locations[0], 0, 4), (locations[1], 16, 2)):
        if loc is not None:
            GL.glEnableVertexAttribArray(loc)
            GL.glVertexAttribPointer(loc, n, GL.GL_FLOAT, False, 24, ctypes.c_void_p(offset))
    for unit, tex_obj in textures:
        tex_obj.use(location=unit)
    if ubuf is not None:
        GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, 0, ubuf.glo)
    if vbuf is not None:
        GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, 1, vbuf.glo)
    GL.glUseProgram(prog)
    GL.glViewport(0, 0, *size)
    GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 4)
    GL.glFinish()
    data = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype="f4").reshape(size[1], size[0], 4).copy()
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glDeleteVertexArrays(1, [vao])
    for sh in shaders:
        GL.glDeleteShader(sh)
    GL.glDeleteProgram(prog)
    for o in (vbo, fbo, tex) + tuple(b for b in (ubuf, vbuf) if b):
        o.release()
    return data
