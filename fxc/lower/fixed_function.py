"""The vertex shader of a Direct3D 9 pass that has none: fixed-function vertex processing without
lighting, written as HLSL that fxc compiles like any other shader.

It computes what Direct3D 9's fixed-function pipeline computes with Lighting = FALSE:
position = POSITION (w from the vertex) x World x View x Projection, COLOR0/COLOR1 and
TEXCOORD0-7 as the vertex has them (a vertex without colours gets Direct3D's diffuse white and
specular 0 from the runtime: `VERTEX_DEFAULTS`, listed in the reflection).  It writes exactly the
semantics the pixel shader reads (`FixedFunctionVertex.outputs`, found by the checker).  Each
transform is the pass's transform state where it sets one (a float4x4 parameter, whose value the
shader's uniform takes, or a constant), else a uniform the host sets by its SAS semantic
(fxc_ff_world : WORLD, fxc_ff_view : VIEW, fxc_ff_projection : PROJECTION).

Why HLSL text, compiled as a module of its own, rather than IR built here: the generated shader
then goes through the same checker, lowering and emitter as the effect's shaders — mul's
convention, row_major uploads, the clip-space flip, every dialect and SPIR-V — and no hand-built
copy of the checker's typed IR has to be kept in step with it (compile_texture_shader in
fxc/pipeline.py does the same for texture fill shaders).  A module of its own, not text appended
to the effect, so that the effect is checked once and its diagnostics stay its own; its uniforms
are its own too, so a transform taken from an effect parameter is a uniform of its own that the
reflection ties to that parameter.
"""

from __future__ import annotations

from ..dataclass_cache import dataclass
from ..effect import Effect, FixedFunctionVertex, Pass, Ref, ShaderBinding, Value
from ..semantic import ir
from ..semantic.fixed_function import TRANSFORMS
from .program import StageProgram

ENTRY = "fxc_ff_vs"
PROFILE = "vs_3_0"   # the profile the generated HLSL is checked as (any D3D9 output semantic allowed)
SOURCE_NAME = "<fxc fixed-function vertex shader>"


@dataclass(frozen=True)
class Transform:
    """One of the three transforms of the generated shader."""

    state: str            # WorldTransform, ViewTransform, ProjectionTransform
    uniform: str          # its HLSL name in the generated shader (a uniform, or a constant)
    semantic: str         # the SAS semantic the host binds when the pass leaves the state alone
    value: Value          # the state's value: None (not set), a Ref to a float4x4 parameter, a constant matrix

    @property
    def constant(self) -> bool:
        return isinstance(self.value, tuple)


def transforms(p: Pass) -> tuple[Transform, ...]:
    """The pass's transforms, World first; a state assigned twice takes its last value."""
    values = {s.name: s.value for s in p.states if s.name in TRANSFORMS and s.index in (None, 0)}
    return tuple(Transform(state, uniform, semantic, values.get(state))
                 for state, (uniform, semantic) in TRANSFORMS.items())


def source(ff: FixedFunctionVertex, trans: tuple[Transform, ...], row_major: set[str]) -> str:
    """The HLSL of the vertex shader.  row_major: the states whose parameter is declared row_major
    (the uniform that takes its value is declared the same way)."""
    lines = []
    for t in trans:
        if t.constant:
            values = ", ".join(repr(float(x)) for row in t.value for x in row)
            lines.append(f"static const float4x4 {t.uniform} = {{ {values} }};")
        else:
            layout = "row_major " if t.state in row_major else ""
            semantic = f" : {t.semantic}" if t.value is None else ""
            lines.append(f"{layout}float4x4 {t.uniform}{semantic};")
    fields = "".join(f" float4 {sem} : {sem};" for sem in ff.outputs)
    params = "".join(f", float4 {sem} : {sem}" for sem in ff.outputs)
    copies = "".join(f" o.{sem} = {sem};" for sem in ff.outputs)
    world, view, projection = (t.uniform for t in trans)
    lines += [
        f"struct fxc_ff_out {{ float4 position : POSITION;{fields} }};",
        f"fxc_ff_out {ENTRY}(float4 position : POSITION{params})",
        "{",
        "    fxc_ff_out o;",
        f"    o.position = mul(mul(mul(position, {world}), {view}), {projection});",
        f"   {copies}" if copies else "",
        "    return o;",
        "}",
    ]
    return "\n".join(line for line in lines if line) + "\n"


@dataclass(frozen=True)
class FixedVertexShader:
    """The checked generated shader of one pass, ready to lower."""

    module: ir.Module
    effect: Effect
    transforms: tuple[Transform, ...]

    def program(self) -> StageProgram:
        from . import lower_stage

        prog = lower_stage(self.module, self.effect, ShaderBinding("vs", PROFILE, ENTRY, ()))
        prog.fixed_function = self.transforms
        return prog


def row_major_states(module: ir.Module, trans: tuple[Transform, ...]) -> set[str]:
    """The transform states whose parameter (in the effect's module) is declared row_major."""
    out = set()
    for t in trans:
        if isinstance(t.value, Ref):
            var = module.globals_by_name.get(t.value.name)
            if var is not None and var.row_major:
                out.add(t.state)
    return out
