"""An effect's code as plain HLSL, the effect syntax stripped: what other HLSL compilers read.

Techniques, annotations, `sampler_state` and state blocks, texture, string, shader and
state-object variables go; `POSITION` outputs become `SV_Position`, which HLSL front ends without
an effect mode (glslang's) need.  The benchmark against glslang and the differential tests use
it; it is not a translation step of fxc itself.
"""

from __future__ import annotations

from dataclasses import replace

from . import ast as A
from .printer import print_unit

_DROPPED_TYPES = {"texture", "texture1d", "texture2d", "texture3d", "texturecube", "string",
                  "vertexshader", "pixelshader", "geometryshader", "blendstate", "depthstencilstate",
                  "rasterizerstate", "stateblock"}


def _semantic_fix(bindings, outputs: bool):
    if not outputs:
        return bindings
    return tuple(A.Semantic("SV_Position", span=b.span) if isinstance(b, A.Semantic)
                 and b.name.upper() in ("POSITION", "POSITION0") else b for b in bindings)


def _plain_decl(d, vs_structs: set[str]):
    if isinstance(d, (A.Technique, A.Pragma)):
        return d if isinstance(d, A.Pragma) and d.text.startswith("pack_matrix") else None
    if isinstance(d, A.VarDecl):
        if isinstance(d.type, A.TypeRef) and d.type.name.lower() in _DROPPED_TYPES:
            return None
        decls = tuple(replace(x, annotations=None, states=None,
                              init=None if isinstance(x.init, (A.SamplerStateBlock, A.Compile, A.InitList))
                              and d.type.name.lower().startswith("sampler") else x.init)
                      for x in d.declarators)
        return replace(d, declarators=decls)
    if isinstance(d, A.StructDecl) and d.struct.name in vs_structs:
        members = tuple(replace(m, declarators=tuple(replace(x, bindings=_semantic_fix(x.bindings, True))
                                                     for x in m.declarators)) for m in d.struct.members)
        return replace(d, struct=replace(d.struct, members=members))
    return d


def _vertex_entry(f: A.Function) -> A.Function:
    params = tuple(replace(p, bindings=_semantic_fix(p.bindings, "out" in p.modifiers)) for p in f.params)
    return replace(f, params=params, bindings=_semantic_fix(f.bindings, True))


def plain_hlsl(unit: A.TranslationUnit, vertex_entries: set[str]) -> str:
    """The unit without effect syntax; vertex_entries name the functions compiled as vertex shaders
    (their POSITION outputs, and the structs they return, are rewritten to SV_Position)."""
    vs_structs = {d.return_type.name for d in unit.decls
                  if isinstance(d, A.Function) and d.name in vertex_entries and d.return_type.user}
    decls = []
    for d in unit.decls:
        if isinstance(d, A.Function):
            decls.append(_vertex_entry(d) if d.name in vertex_entries else d)
            continue
        out = _plain_decl(d, vs_structs)
        if out is not None:
            decls.append(out)
    return print_unit(A.TranslationUnit(tuple(decls)))
