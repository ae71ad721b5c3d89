"""Lowering: the typed IR of an effect to one StageProgram per shader of a pass.

The passes, in order:
    1. specialise  bind the entry point's uniform parameters to the `compile` arguments
    2. collect     the functions, globals and struct types the stage reaches
    3. samplers    combined samplers for DX9 samplers and DX10 texture/sampler pairs
    4. interface   parameters and results as attributes, varyings and outputs, by semantic
    5. states      pass states the shader must implement itself (AlphaTestEnable as a discard)
    6. layout      one uniform list and sampler numbering shared by the pass's stages
The GLSL emitter prints a StageProgram; nothing downstream looks at the checker.
"""

from __future__ import annotations

from dataclasses import replace

from ..effect import Effect, Pass, Technique
from ..semantic import ir
from .collect import reachable_functions, structs_in_order, types_used, used_globals
from .interface import pixel_interface, vertex_interface
from .program import StageProgram
from .samplers import collect_samplers
from .specialise import specialise

_ALPHA_FUNCS = {1: "never", 2: "<", 3: "==", 4: "<=", 5: ">", 6: "!=", 7: ">=", 8: "always"}


def _alpha_test(p: Pass):
    states = {s.name: s.value for s in p.states}
    if not states.get("AlphaTestEnable"):
        return None
    func = _ALPHA_FUNCS.get(states.get("AlphaFunc", 8), "always")
    ref = states.get("AlphaRef", 0)
    ref = ref / 255.0 if isinstance(ref, int) else float(ref)
    return (func, ref)


def lower_stage(module: ir.Module, effect: Effect, binding,
                vs_outputs: dict | None = None, p: Pass | None = None) -> StageProgram:
    globals_by_name = {g.var.name: g.var for g in module.globals}
    entry = specialise(module, binding, globals_by_name)
    functions = reachable_functions(module, entry)
    gvars = used_globals(functions, module)
    by_uid = {g.var.uid: g for g in module.globals}
    uniforms = [v for v in gvars if v.storage == "global"]
    statics = [by_uid[v.uid] for v in gvars if v.storage == "static"]
    consts = [by_uid[v.uid] for v in gvars if v.storage == "const"]
    structs = structs_in_order(types_used(functions, gvars))
    samplers = collect_samplers(functions, effect, globals_by_name)
    prog = StageProgram(binding.stage, binding.profile, entry, functions, uniforms, statics, consts,
                        structs, samplers)
    if binding.stage == "vs":
        prog.inputs_by_param, prog.outputs_by_param = vertex_interface(entry)
    else:
        prog.inputs_by_param, prog.outputs_by_param = pixel_interface(entry, vs_outputs or {})
        if p is not None:
            prog.alpha_test = _alpha_test(p)
    return prog


def lower_pass(module: ir.Module, effect: Effect, technique: Technique, p: Pass) -> dict[str, StageProgram]:
    programs: dict[str, StageProgram] = {}
    vs = p.shader("vs")
    vs_outputs = {}
    if vs is not None:
        programs["vs"] = lower_stage(module, effect, vs)
        for accs in programs["vs"].outputs_by_param.values():
            for a in accs:
                if a.var is not None:
                    vs_outputs[a.semantic] = a.var
    ps = p.shader("ps")
    if ps is not None:
        programs["ps"] = lower_stage(module, effect, ps, vs_outputs, p)
    _share_layout(module, programs)
    return programs


def _share_layout(module: ir.Module, programs: dict[str, StageProgram]) -> None:
    """Pass 6: one uniform list and one set of sampler bindings for the whole pass, so that
    stages linked together (or bound to one Vulkan descriptor set) agree on them."""
    used = {v.uid for prog in programs.values() for v in prog.uniforms}
    shared = [g.var for g in module.globals if g.var.uid in used]
    keys: list = []
    for prog in programs.values():
        keys += [k for k in prog.samplers if k not in keys]
    for prog in programs.values():
        prog.pass_uniforms = shared
        prog.samplers = {k: replace(b, binding=keys.index(k)) for k, b in prog.samplers.items()}
