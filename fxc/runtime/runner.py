"""Runs an effect's technique with moderngl: parameters by SAS semantic, textures by
ResourceName, pass states, the mesh drawn once per pass.

Scope of this first version: techniques whose passes draw geometry or a full-screen quad
(`Draw=Buffer`), in order; render targets and the rest of the DXSAS Script language are not run
yet, and saying so is an error, not a silent wrong picture.  States the runtime cannot honour
are warnings naming them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..diagnostics import render_all
from ..effect import Ref
from ..pipeline import Options, compile_file
from ..semantic import types as T
from . import meshes
from .context import create_context
from .scene import Scene
from .semantics import light_value, matrix_for, scalar_for


class RenderError(Exception):
    """The effect cannot be rendered; the message holds the diagnostics or the reason."""


_GL_BLEND = {1: "ZERO", 2: "ONE", 3: "SRC_COLOR", 4: "ONE_MINUS_SRC_COLOR", 5: "SRC_ALPHA",
             6: "ONE_MINUS_SRC_ALPHA", 7: "DST_ALPHA", 8: "ONE_MINUS_DST_ALPHA", 9: "DST_COLOR",
             10: "ONE_MINUS_DST_COLOR", 11: "SRC_ALPHA_SATURATE"}
_GL_DEPTH_FUNC = {1: "never", 2: "<", 3: "==", 4: "<=", 5: ">", 6: "!=", 7: ">=", 8: "always"}
_SCRIPT_COMMANDS_RUN = {"Pass", "Draw", "Technique"}


@dataclass
class Frame:
    image: np.ndarray            # (H, W, 4) uint8, row 0 at the top
    warnings: list[str] = field(default_factory=list)


class EffectRunner:
    """Compiles an effect once and renders frames of one of its techniques."""

    def __init__(self, path: str, *, size=(512, 512), mesh="sphere", ctx=None, options: Options | None = None):
        self.path = Path(path)
        self.size = tuple(size)
        self.ctx = ctx or create_context()
        self.result = compile_file(str(self.path), "glsl330", options)
        if not self.result.ok:
            raise RenderError(render_all(self.result.diags))
        self.effect = self.result.effect
        self.reflection = self.result.reflection()
        self.warnings: list[str] = []
        self.mesh = meshes.mesh(mesh)
        self.quad = meshes.fullscreen_quad()
        self.programs = {}
        for cp in self.result.passes:
            self.programs[(cp.technique, cp.name)] = self.ctx.program(vertex_shader=cp.sources["vs"],
                                                                      fragment_shader=cp.sources["ps"])
        self.textures: dict[str, object] = {}
        self.color = self.ctx.texture(self.size, 4)
        self.depth = self.ctx.depth_renderbuffer(self.size)
        self.fbo = self.ctx.framebuffer([self.color], self.depth)
        self.vaos: dict = {}

    # ------------------------------------------------------------------ parameters

    def value_of(self, uniform: dict, scene: Scene, params: dict):
        name = uniform["parameter"]
        if name in params:
            return params[name]
        param = self.effect.parameter(name)
        semantic = uniform.get("semantic")
        aspect = self.size[0] / self.size[1]
        if semantic:
            m = matrix_for(semantic, scene, aspect)
            if m is not None:
                return m
            s = scalar_for(semantic, scene, self.size)
            if s is not None:
                return s
        obj = param.annotation("Object") if param else None
        if obj is not None and isinstance(obj.value, str):
            v = light_value(semantic, obj.value, scene)
            if v is not None:
                return v
        return param.value if param is not None else None

    def upload(self, prog, scene: Scene, params: dict, pass_info: dict) -> None:
        for u in pass_info["uniforms"]:
            name = u["glsl"]
            if name not in prog:
                continue  # optimised away by the driver
            value = self.value_of(u, scene, params)
            if value is None:
                continue
            member = prog[name]
            arr = np.asarray(value, dtype="f8")
            n = getattr(member, "dimension", 1) * max(1, getattr(member, "array_length", 1))
            flat = arr.flatten()
            if flat.size < n:  # a float3 parameter given as float4 (lights), or a short default
                flat = np.concatenate([flat, np.zeros(n - flat.size)])
            flat = flat[:n]
            if u["glsl_type"].startswith(("int", "ivec", "bool", "bvec", "uint", "uvec")):
                member.value = int(flat[0]) if n == 1 else tuple(int(x) for x in flat)
            else:
                member.value = float(flat[0]) if n == 1 else tuple(float(x) for x in flat)

    # ------------------------------------------------------------------ textures

    def texture_for(self, sampler: dict):
        name = sampler.get("texture")
        if name in self.textures:
            return self.textures[name]
        param = self.effect.parameter(name) if name else None
        resource = param.annotation("ResourceName") if param else None
        kind = sampler["glsl_type"]
        tex = None
        if resource is not None and isinstance(resource.value, str) and kind == "sampler2D":
            file = (self.path.parent / resource.value.replace("\\", "/"))
            try:
                from PIL import Image
                img = Image.open(file).convert("RGBA")
                tex = self.ctx.texture(img.size, 4, img.tobytes())  # top row first: uv (0,0) top-left
                tex.build_mipmaps()
            except (OSError, ValueError) as e:
                self.warn(f"texture '{name}': cannot load '{resource.value}' ({e}); using a stand-in")
        elif resource is None and param is not None:
            self.warn(f"texture '{name}' has no ResourceName; using a stand-in")
        if tex is None:
            if kind != "sampler2D":
                self.warn(f"texture '{name}': {kind} textures are not loaded yet; using a stand-in")
            tex = self.stand_in(kind)
        self.textures[name] = tex
        return tex

    def stand_in(self, kind: str):
        """A visible magenta and black checkerboard: a missing texture must not look right."""
        check = (np.indices((8, 8)).sum(0) % 2)[..., None]
        rgba = np.where(check, [255, 0, 255, 255], [0, 0, 0, 255]).astype("u1")
        if kind == "samplerCube":
            tex = self.ctx.texture_cube((8, 8), 4)
            for face in range(6):
                tex.write(face, rgba.tobytes())
            return tex
        if kind == "sampler3D":
            return self.ctx.texture3d((8, 8, 8), 4, np.repeat(rgba[None], 8, 0).tobytes())
        return self.ctx.texture((8, 8), 4, rgba.tobytes())

    def apply_sampler_states(self, tex, states: list[dict]) -> None:
        st = {s["name"]: s["text"].lower() for s in states}
        minf, magf, mipf = st.get("MinFilter", "point"), st.get("MagFilter", "point"), st.get("MipFilter", "none")
        import moderngl
        lin = {"linear", "anisotropic"}
        mag = moderngl.LINEAR if magf in lin else moderngl.NEAREST
        if mipf in ("none", "0"):
            mn = moderngl.LINEAR if minf in lin else moderngl.NEAREST
        elif mipf == "point":
            mn = moderngl.LINEAR_MIPMAP_NEAREST if minf in lin else moderngl.NEAREST_MIPMAP_NEAREST
        else:
            mn = moderngl.LINEAR_MIPMAP_LINEAR if minf in lin else moderngl.NEAREST_MIPMAP_LINEAR
        if hasattr(tex, "filter"):
            tex.filter = (mn, mag)
        for axis, attr in (("AddressU", "repeat_x"), ("AddressV", "repeat_y")):
            mode = st.get(axis, "wrap")
            if mode not in ("wrap", "clamp"):
                self.warn(f"sampler state {axis} = {mode} is not honoured yet (wrap used)")
                mode = "wrap"
            if hasattr(tex, attr):
                setattr(tex, attr, mode == "wrap")
        if "MaxAnisotropy" in st and hasattr(tex, "anisotropy"):
            tex.anisotropy = float(st["MaxAnisotropy"])

    # ------------------------------------------------------------------ states

    def apply_states(self, states: list[dict]) -> None:
        """Direct3D's defaults first, then the pass's states: nothing leaks between passes."""
        import moderngl
        ctx = self.ctx
        s = {x["name"]: x for x in states}
        flags = 0
        z = s.get("ZEnable", {"value": 1})["value"]
        if z:
            flags |= moderngl.DEPTH_TEST
        ctx.depth_func = _GL_DEPTH_FUNC.get(s.get("ZFunc", {"value": 4})["value"], "<=")
        cull = s.get("CullMode", {"value": 3})["value"]  # D3D default: cull counter-clockwise faces
        if cull in (2, 3):
            flags |= moderngl.CULL_FACE
            # with the vertex shader's y flip, GL's CCW front face is D3D's CW one
            ctx.cull_face = "back" if cull == 3 else "front"
        if s.get("AlphaBlendEnable", {"value": False})["value"]:
            flags |= moderngl.BLEND
            src = _GL_BLEND.get(s.get("SrcBlend", {"value": 2})["value"], "ONE")
            dst = _GL_BLEND.get(s.get("DestBlend", {"value": 1})["value"], "ZERO")
            ctx.blend_func = (getattr(moderngl, src), getattr(moderngl, dst))
        ctx.enable_only(flags)
        write = s.get("ZWriteEnable", {"value": True})["value"]
        self.fbo.depth_mask = bool(write)
        mask = s.get("ColorWriteEnable", {"value": 15})["value"]
        self.fbo.color_mask = (bool(mask & 1), bool(mask & 2), bool(mask & 4), bool(mask & 8))
        ctx.wireframe = s.get("FillMode", {"value": 3})["value"] == 2
        handled = {"ZEnable", "ZFunc", "CullMode", "AlphaBlendEnable", "SrcBlend", "DestBlend", "ZWriteEnable",
                   "ColorWriteEnable", "FillMode", "AlphaTestEnable", "AlphaFunc", "AlphaRef"}
        for name in s:
            if name not in handled:
                self.warn(f"render state '{name}' is not honoured yet")

    def warn(self, message: str) -> None:
        if message not in self.warnings:
            self.warnings.append(message)

    # ------------------------------------------------------------------ rendering

    def technique_names(self) -> list[str]:
        return [t.name for t in self.effect.techniques]

    def render(self, technique: str | None = None, params: dict | None = None, time: float = 0.0,
               scene: Scene | None = None) -> Frame:
        params = params or {}
        scene = scene or Scene()
        scene.time = time
        tech = self.pick_technique(technique)
        doc = next(t for t in self.reflection["techniques"] if t["name"] == tech.name)
        self.check_script(doc)
        self.fbo.use()
        self.ctx.viewport = (0, 0, *self.size)
        self.fbo.depth_mask = True
        self.fbo.color_mask = (True, True, True, True)
        self.fbo.clear(0.2, 0.2, 0.25, 1.0, depth=1.0)
        for info in doc["passes"]:
            prog = self.programs[(tech.name, info["name"])]
            self.apply_states(info["states"])
            self.upload(prog, scene, params, info)
            for unit, s in enumerate(info["samplers"]):
                tex = self.texture_for(s)
                self.apply_sampler_states(tex, s["states"])
                tex.use(location=unit)
                if s["glsl"] in prog:
                    prog[s["glsl"]].value = unit
            buffer_pass = any(c["command"] == "Draw" and c["value"] == "Buffer" for c in info["script"] or ())
            self.draw(prog, self.quad if buffer_pass else self.mesh, info)
        data = np.frombuffer(self.fbo.read(components=4), "u1").reshape(self.size[1], self.size[0], 4)
        return Frame(data.copy(), list(self.warnings))

    def pick_technique(self, name: str | None):
        if name is None:
            script = self.effect.script or ()
            chosen = next((c.value for c in script if c.command == "Technique"), None)
            name = chosen.split("?")[0] if chosen else self.effect.techniques[0].name
        tech = self.effect.technique(name)
        if tech is None:
            raise RenderError(f"the effect has no technique '{name}' (it has: {', '.join(self.technique_names())})")
        return tech

    def check_script(self, doc: dict) -> None:
        for info in doc["passes"]:
            for c in info["script"] or ():
                if c["command"] not in _SCRIPT_COMMANDS_RUN:
                    raise RenderError(f"technique '{doc['name']}', pass '{info['name']}': the Script command "
                                      f"'{c['command']}' is not run by this runtime yet")
        for c in doc["script"] or ():
            if c["command"] not in _SCRIPT_COMMANDS_RUN:
                raise RenderError(f"technique '{doc['name']}': the Script command '{c['command']}' is not run "
                                  "by this runtime yet")

    def draw(self, prog, mesh: meshes.Mesh, info: dict) -> None:
        import moderngl
        key = (id(prog), mesh.name)
        vao = self.vaos.get(key)
        if vao is None:
            content = []
            for attr in info["vertex_inputs"]:
                name, sem = attr["attribute"], attr["semantic"]
                if name not in prog:
                    continue
                data = mesh.streams.get(sem)
                if data is None:
                    self.warn(f"the mesh has no {sem} stream: attribute '{name}' reads (0, 0, 0, 1)")
                    continue
                buf = self.ctx.buffer(np.ascontiguousarray(data, "f4").tobytes())
                content.append((buf, f"{data.shape[1]}f", name))
            index = self.ctx.buffer(mesh.indices.astype("u4").tobytes()) if mesh.indices is not None else None
            vao = self.ctx.vertex_array(prog, content, index_buffer=index, index_element_size=4)
            self.vaos[key] = vao
        vao.render(moderngl.TRIANGLE_STRIP if mesh.primitive == "triangle_strip" else moderngl.TRIANGLES)

    def release(self) -> None:
        for obj in list(self.vaos.values()) + list(self.textures.values()) + list(self.programs.values()):
            obj.release()
        for obj in (self.fbo, self.color, self.depth):
            obj.release()


def render(path: str, technique: str | None = None, size=(512, 512), mesh: str = "sphere",
           params: dict | None = None, time: float = 0.0) -> np.ndarray:
    """One frame of a technique as an RGBA array (row 0 at the top)."""
    runner = EffectRunner(path, size=size, mesh=mesh)
    try:
        return runner.render(technique, params, time).image
    finally:
        runner.release()
