"""Pass 0: link a shader's interface calls statically to the classes its pass binds.

`g_light.Shade(n)`, with `g_light` bound to the class instance `g_sun` (BindInterfaces, or the
interface instance's initial value), becomes a call of the class's method `DirLight_Shade(g_sun, n)`
(no object argument when the class has no fields).  The entry point's interface parameters are
bound the same way (BindInterfaces), or were replaced by their class instance when `uniform`
(pass 1, specialise), and leave its signature.  Direct3D 11 would pick the class at draw time
(dynamic linkage, ID3D11ClassLinkage); fxc links once per compiled shader, so the runtime never
sees an interface.
"""

from __future__ import annotations

from dataclasses import replace

from ..effect import ShaderBinding
from ..semantic import ir
from ..semantic import types as T


def link_interfaces(module: ir.Module, entry: ir.Function,
                    binding: ShaderBinding) -> tuple[ir.Module, ir.Function]:
    """The module and the (specialised) entry point, calling for each interface instance the
    binding links the methods of the class instance bound to it."""
    by_name = module.globals_by_name
    bound = dict(binding.interfaces)
    instances = {by_name[iface].uid: by_name[inst] for iface, inst in binding.interfaces if iface in by_name}
    for p in entry.decl.params:
        if isinstance(p.type, T.Interface) and p.name in bound:
            instances[p.uid] = by_name[bound[p.name]]

    def method(inst: ir.Variable, call: ir.InterfaceCall) -> ir.FunctionDecl:
        name = f"{inst.type.name}_{call.name}"
        for f in module.functions_by_name.get(name, ()):
            params = f.decl.params
            has_this = bool(params) and params[0].name == "this" and params[0].type == inst.type
            if [p.type for p in params[has_this:]] == [p.type for p in call.decl.params]:
                return f.decl
        raise LookupError(f"no method {name} for {call.decl.signature()}")  # the checker made sure

    def link(e):
        if not isinstance(e, ir.InterfaceCall):
            return None
        inst = e.obj.var if isinstance(e.obj.type, T.Struct) else instances.get(e.obj.var.uid)
        if inst is None:
            return None
        decl = method(inst, e)
        args = e.args
        if len(decl.params) > len(e.args):
            args = (ir.VarRef(inst.type, inst, span=e.obj.span), *args)
        return ir.Call(e.type, decl, args, span=e.span)

    def linked(f: ir.Function) -> ir.Function:
        if any(isinstance(n, ir.InterfaceCall) for n in ir.walk(f.body)):
            return replace(f, body=ir.transform(f.body, link))
        return f

    entry = linked(entry)
    entry = replace(entry, decl=replace(entry.decl, params=tuple(
        p for p in entry.decl.params if not isinstance(p.type, T.Interface))))
    return replace(module, functions=tuple(linked(f) for f in module.functions)), entry
