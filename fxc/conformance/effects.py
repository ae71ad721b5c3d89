"""The states area: effect states and DXSAS scripts, drawn by fxc's runtime.

A case of this area is a whole technique, rendered as `fxc render` renders it:
`fxc.runtime.runner.EffectRunner` applies every pass's states (Direct3D 9 render states,
Direct3D 10 state objects) and runs the technique's and the passes' `Script` annotations (render
targets, clears, loops, pass order).  The back buffer is A32B32G32R32F, so values are read back
unclamped; `Expected` is the back buffer after one frame, `Expected_<T>` the render target `T`
(fxc.conformance.cases).  The mesh `Draw=Geometry` draws is the runtime's full-screen quad unless
the case's `Mesh` says otherwise.

The runtime compiles the effect for glsl330 and draws on the desktop GL context, whatever target
the suite runs for, so these cases belong to the glsl330 run only; glslang's second opinion does
not apply to them (a case is several passes and their states, not one shader).

Drawing happens in the suite's worker process (fxc.conformance.worker), as for the quad cases, so
a driver crash costs the file being drawn, not the run.  One EffectRunner is made per file, size
and mesh, and renders each of its cases' techniques once: the effect compiles once.  Render
targets keep their contents from one technique to the next, so every case clears what it reads.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .cases import TARGET_PREFIX, CaseFile, compile_options
from .gl import RenderError

BACK_FORMAT = "A32B32G32R32F"
NO_OPINION = "no second opinion: the case is a technique drawn by fxc's runtime (states and scripts)"
TIMEOUT_S, PER_CASE_S = 60.0, 10.0   # how long the worker may take for a file: base + per case


# --------------------------------------------------------------------------- in the worker


def _as_float(image: np.ndarray) -> np.ndarray:
    """A target image as float32: UNORM formats normalised to 0..1, float formats as stored."""
    if image.dtype == np.uint8:
        return image.astype("f4") / 255.0
    if image.dtype == np.uint16:
        return image.astype("f4") / 65535.0
    return image.astype("f4")


def render_cases(path: str, requests: list[tuple[str, tuple[int, int], str]]) -> list[tuple[str, object]]:
    """Renders each (technique, size, mesh) of one effect file: ("ok", {"COLOR0": back buffer,
    "Target:<T>": image, ...}, warnings) or ("error", message) per request, in order.  Runs in
    the worker process, on the desktop context."""
    from ..runtime.runner import EffectRunner, RenderError as RuntimeError_
    from .gl import _current, desktop_context

    ctx = desktop_context()
    out: list[tuple] = []
    runner, key, broken = None, None, None
    with _current(ctx):
        try:
            for technique, size, mesh in requests:
                if (tuple(size), mesh) != key:
                    if runner is not None:
                        runner.release()
                        runner = None
                    key, broken = (tuple(size), mesh), None
                    try:
                        runner = EffectRunner(path, size=tuple(size), mesh=mesh, ctx=ctx, back_format=BACK_FORMAT,
                                              options=compile_options(Path(path)))
                    except RuntimeError_ as e:
                        broken = f"the runtime rejects the effect: {str(e).strip()}"
                    except Exception as e:  # a bug of the runtime: say what it was
                        broken = f"the runtime failed to load the effect: {type(e).__name__}: {e}"
                if broken:
                    out.append(("error", broken))
                    continue
                before = len(runner.warnings)
                try:
                    frame = runner.render(technique)
                    images = {"COLOR0": np.asarray(frame.hdr, "f4")}
                    for name, image in runner.target_images().items():
                        images[TARGET_PREFIX + name] = _as_float(image)
                    out.append(("ok", images, list(runner.warnings[before:])))
                except RuntimeError_ as e:
                    out.append(("error", f"the runtime: {str(e).strip()}"))
                except Exception as e:
                    out.append(("error", f"the runtime failed: {type(e).__name__}: {e}"))
        finally:
            if runner is not None:
                runner.release()
            _reset_state(ctx)
    return out


def _reset_state(ctx) -> None:
    """Leaves the context as the quad harness expects it (gl.Renderer sets only the states it
    uses): the runtime's colour and depth masks, stencil, polygon offset, fill mode, depth clamp,
    scissor and per-target blending must not reach the next quad case drawn by this worker."""
    import moderngl

    from ..runtime.context import gl

    GL = gl()
    ctx.enable_only(moderngl.NOTHING)
    for slot in range(8):
        GL.glDisablei(GL.GL_BLEND, slot)
        GL.glColorMaski(slot, True, True, True, True)
    GL.glDepthMask(True)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glStencilMask(0xFFFFFFFF)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glDisable(GL.GL_DEPTH_CLAMP)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    ctx.polygon_offset = (0.0, 0.0)
    ctx.front_face = "ccw"


# --------------------------------------------------------------------------- in the suite


def _lookup(images: dict, key: str):
    """The image of an expectation key; render target names are matched case-insensitively."""
    if key in images or not key.startswith(TARGET_PREFIX):
        return key
    want = key.lower()
    return next((k for k in images if k.lower() == want), key)


def run_file(runner, cf: CaseFile, only: set[str] | None = None) -> list:
    """The results of one states file for `runner` (a fxc.conformance.runner.Runner)."""
    from .runner import Result, compare

    if runner.target != "glsl330":
        raise RenderError(f"the {cf.area} area runs through fxc's runtime, which draws glsl330 only")
    cases = [c for c in cf.cases if only is None or c.id in only]
    if not cases:
        return []
    if cf.error:
        return [_opinion(runner._finish(c, cf.error, {})) for c in cases]
    todo = [c for c in cases if not c.problem]
    todo.sort(key=lambda c: (c.size, c.mesh))           # one runner per size and mesh
    replies: dict[str, tuple] = {}
    if todo:
        requests = [(c.technique, c.size, c.mesh) for c in todo]
        try:
            answers = runner.worker.call("effect", "gl", str(cf.path), requests,
                                         timeout=TIMEOUT_S + PER_CASE_S * len(requests))
        except RenderError as e:
            answers = [("error", f"the driver: {str(e).strip()}")] * len(todo)
        replies = {c.id: a for c, a in zip(todo, answers)}
    results = []
    for c in cases:
        if c.problem:
            results.append(_opinion(Result(c, runner.target, "fail", c.problem, problem=c.problem)))
            continue
        reply = replies[c.id]
        if reply[0] == "error":
            results.append(_opinion(runner._finish(c, reply[1], {})))
            continue
        images, warnings = reply[1], reply[2]
        outputs = {key: images.get(_lookup(images, key)) for key in c.expected}
        outputs = {k: v for k, v in outputs.items() if v is not None}
        problem = compare(c, outputs)
        problem = _label(problem) if problem else None
        if problem and warnings:
            problem += f" (runtime warnings: {'; '.join(warnings)})"
        if problem and any(k.startswith(TARGET_PREFIX) and k not in outputs for k in c.expected):
            names = [k[len(TARGET_PREFIX):] for k in images if k.startswith(TARGET_PREFIX)]
            problem += f" (the effect's render targets: {', '.join(names) or 'none'})"
        results.append(_opinion(runner._finish(c, problem, outputs)))
    return results


def _opinion(result):
    result.glslang_detail = NO_OPINION
    return result


def _label(problem: str) -> str:
    """A mismatch as compare() words it, with the images named for this area."""
    if problem.startswith("COLOR0"):
        return "the back buffer" + problem[len("COLOR0"):]
    if problem.startswith(TARGET_PREFIX):
        return "render target " + problem[len(TARGET_PREFIX):]
    return problem
