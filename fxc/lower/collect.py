"""Pass 2: what a stage uses: functions (callees first), globals, struct types.

Only what the entry point can reach is emitted, so each GLSL shader is small and an effect's
other techniques cost nothing.
"""

from __future__ import annotations

from ..semantic import ir
from ..semantic import types as T


def reachable_functions(module: ir.Module, entry: ir.Function) -> list[ir.Function]:
    """Functions the entry calls, in an order where every callee comes before its callers."""
    by_uid = {f.decl.uid: f for f in module.functions}
    order: list[ir.Function] = []
    state: dict[int, int] = {}
    stack = [(entry, iter(_callees(entry)))]
    state[entry.decl.uid] = 1
    while stack:
        fn, it = stack[-1]
        callee = next(it, None)
        if callee is None:
            stack.pop()
            state[fn.decl.uid] = 2
            order.append(fn)
            continue
        target = by_uid.get(callee.uid)
        if target is not None and not state.get(callee.uid):
            state[callee.uid] = 1
            stack.append((target, iter(_callees(target))))
    return order


def _callees(fn: ir.Function):
    seen = set()
    for n in ir.walk(fn.body):
        if isinstance(n, ir.Call) and n.func.uid not in seen:
            seen.add(n.func.uid)
            yield n.func


def used_globals(functions: list[ir.Function], module: ir.Module) -> list[ir.Variable]:
    """The module's globals the functions read or write, in declaration order."""
    globals_ = {g.var.uid for g in module.globals}
    seen, out = set(), []
    for fn in functions:
        for n in ir.walk(fn.body):
            if isinstance(n, ir.VarRef) and n.var.uid in globals_ and n.var.uid not in seen:
                seen.add(n.var.uid)
    return [g.var for g in module.globals if g.var.uid in seen]


def _types_in(t: T.Type):
    while isinstance(t, T.Array):
        t = t.element
    if isinstance(t, T.Struct):
        yield t


def structs_in_order(types: list[T.Type]) -> list[T.Struct]:
    """Struct types used, each after the structs its fields use."""
    out: list[T.Struct] = []
    seen: set[int] = set()

    def add(st: T.Struct):
        if st.uid in seen:
            return
        seen.add(st.uid)
        for f in st.fields:
            for inner in _types_in(f.type):
                add(inner)
        out.append(st)

    for t in types:
        for st in _types_in(t):
            add(st)
    return out


def types_used(functions: list[ir.Function], globals_: list[ir.Variable]) -> list[T.Type]:
    types = [g.type for g in globals_]
    for fn in functions:
        types.append(fn.decl.return_type)
        types += [p.type for p in fn.decl.params]
        for n in ir.walk(fn.body):
            if isinstance(n, ir.Expr):
                types.append(n.type)
            elif isinstance(n, ir.Local):
                types.append(n.var.type)
    return types
