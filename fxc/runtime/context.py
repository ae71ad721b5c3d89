"""A moderngl context without a window.

EGL is the default: Mesa's llvmpipe on machines without a GPU, the vendor's driver on a GPU.
When no backend works the error names what is missing, instead of a loader's traceback.
"""

from __future__ import annotations

import functools

BACKENDS = ("egl", "x11", "default")


class ContextError(Exception):
    """No GL context could be made; the message says why and what to install."""


def create_context(backend: str = "egl", require: int = 330):
    import moderngl

    if backend not in BACKENDS:
        raise ContextError(f"unknown GL backend '{backend}'; choose one of {', '.join(BACKENDS)}")
    try:
        if backend == "default":
            return moderngl.create_context(standalone=True, require=require)
        return moderngl.create_context(standalone=True, backend=backend, require=require)
    except Exception as e:  # glcontext reports missing libraries as plain exceptions
        text = str(e)
        hint = {"egl": "install libEGL and Mesa's EGL/GL drivers (Debian: libegl1 libgl1-mesa-dri)",
                "x11": "start an X server (or Xvfb) and set DISPLAY",
                "default": "install an OpenGL driver"}[backend]
        raise ContextError(f"cannot create an OpenGL {require // 100}.{require % 100 // 10} context "
                           f"with the '{backend}' backend: {text}; {hint}") from None


@functools.cache
def gl():
    """PyOpenGL's GL module, for what moderngl does not cover (sampler parameters, mip levels,
    SPIR-V programs); it acts on the current context.  Set up once: every draw calls it."""
    import os

    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import OpenGL

    OpenGL.ERROR_CHECKING = False  # moderngl owns the contexts; statuses are checked explicitly
    from OpenGL import GL

    return GL
