"""The effect-file AST: frozen dataclasses, one per construct, each with a span.

Spans are excluded from equality, so two parses of the same program compare equal whatever their
layout (the printer's round-trip test relies on it).  Nodes hold tuples, never lists, so every
node is hashable and immutable; passes build new nodes with `dataclasses.replace`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Iterator, Union

from ..source import Span


def _span():
    return field(default=None, compare=False, repr=False, kw_only=True)


@dataclass(frozen=True)
class Node:
    span: Span | None = _span()

    def children(self) -> Iterator["Node"]:
        """Direct child nodes, in source order."""
        for f in fields(self):
            if f.name == "span":
                continue
            v = getattr(self, f.name)
            if isinstance(v, Node):
                yield v
            elif isinstance(v, tuple):
                for x in v:
                    if isinstance(x, Node):
                        yield x


# --------------------------------------------------------------------------- types


@dataclass(frozen=True)
class TypeRef(Node):
    """A written type: `float4`, `Texture2D<float4>`, `matrix<float,4,4>`, `MyStruct`.

    `args` are template arguments (TypeRef or IntLit); `struct_keyword` records `struct S x;`.
    """

    name: str
    args: tuple["TypeRef | IntLit", ...] = ()
    user: bool = False
    struct_keyword: bool = False


@dataclass(frozen=True)
class StructDef(Node):
    name: str | None
    members: tuple["VarDecl", ...]


# --------------------------------------------------------------------------- expressions


@dataclass(frozen=True)
class Expr(Node):
    pass


@dataclass(frozen=True)
class Name(Expr):
    id: str


@dataclass(frozen=True)
class IntLit(Expr):
    value: int
    text: str


@dataclass(frozen=True)
class FloatLit(Expr):
    value: float
    text: str


@dataclass(frozen=True)
class BoolLit(Expr):
    value: bool


@dataclass(frozen=True)
class StringLit(Expr):
    """Adjacent literals `"a" "b"` are one node; `parts` keep the source spelling."""

    value: str
    parts: tuple[str, ...]


@dataclass(frozen=True)
class Unary(Expr):
    op: str  # + - ! ~ ++ -- (prefix)
    operand: Expr


@dataclass(frozen=True)
class Postfix(Expr):
    op: str  # ++ --
    operand: Expr


@dataclass(frozen=True)
class Binary(Expr):
    op: str
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Assign(Expr):
    op: str  # = += -= ...
    target: Expr
    value: Expr


@dataclass(frozen=True)
class Conditional(Expr):
    cond: Expr
    then: Expr
    otherwise: Expr


@dataclass(frozen=True)
class Comma(Expr):
    exprs: tuple[Expr, ...]


@dataclass(frozen=True)
class Cast(Expr):
    type: TypeRef
    dims: tuple["Expr | None", ...]
    operand: Expr


@dataclass(frozen=True)
class Call(Expr):
    """`f(x)`, and method calls `t.Sample(s, uv)` (callee is a Member)."""

    callee: Expr
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Constructor(Expr):
    type: TypeRef
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Member(Expr):
    """`.name`: struct fields, swizzles (`.xyz`, `._m00`), method names."""

    obj: Expr
    name: str


@dataclass(frozen=True)
class Index(Expr):
    obj: Expr
    index: Expr


@dataclass(frozen=True)
class InitList(Expr):
    """`{ a, b, {c, d} }` in initialisers."""

    items: tuple[Expr, ...]


@dataclass(frozen=True)
class Compile(Expr):
    """`compile ps_3_0 F(args)`."""

    profile: str
    entry: str
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class SamplerStateBlock(Expr):
    """`sampler_state { ... }` as an initialiser."""

    states: tuple["StateAssign", ...]


@dataclass(frozen=True)
class TextureRef(Expr):
    """`<name>` in a state assignment (`Texture = <tex>;`)."""

    name: str


@dataclass(frozen=True)
class AsmBlock(Expr):
    """An `asm { ... }` shader: recognised so the checker can reject it clearly."""

    text: str


@dataclass(frozen=True)
class KeywordValue(Expr):
    """A state value spelled as a keyword (`MinFilter = linear;`, `point`)."""

    word: str


# --------------------------------------------------------------------------- declarations


@dataclass(frozen=True)
class Semantic(Node):
    name: str


@dataclass(frozen=True)
class Register(Node):
    """`register(c0)`, `register(vs, c20)`, `register(t0, space1)`."""

    args: tuple[str, ...]


@dataclass(frozen=True)
class PackOffset(Node):
    """`packoffset(c1.y)`."""

    register: str
    component: str | None


Binding = Union[Semantic, Register, PackOffset]


@dataclass(frozen=True)
class Annotation(Node):
    modifiers: tuple[str, ...]
    type: TypeRef
    name: str
    dims: tuple["Expr | None", ...]
    value: Expr


@dataclass(frozen=True)
class StateAssign(Node):
    """`Name = value;` or `Name[i] = value;` in a pass, sampler_state or state object."""

    name: str
    index: Expr | None
    value: Expr


@dataclass(frozen=True)
class StateCall(Node):
    """A D3D10 pass statement: `SetVertexShader(CompileShader(vs_4_0, VS()));`."""

    call: Call


@dataclass(frozen=True)
class Declarator(Node):
    name: str
    dims: tuple[Expr | None, ...] = ()
    bindings: tuple[Binding, ...] = ()
    annotations: tuple[Annotation, ...] | None = None
    init: Expr | None = None
    states: tuple[StateAssign, ...] | None = None  # `SamplerState s { ... }`


@dataclass(frozen=True)
class VarDecl(Node):
    modifiers: tuple[str, ...]
    type: TypeRef | StructDef
    declarators: tuple[Declarator, ...]


@dataclass(frozen=True)
class StructDecl(Node):
    """`struct S { ... };`, optionally declaring variables: `struct S { ... } s;`."""

    modifiers: tuple[str, ...]
    struct: StructDef
    declarators: tuple[Declarator, ...] = ()


@dataclass(frozen=True)
class Typedef(Node):
    modifiers: tuple[str, ...]
    type: TypeRef | StructDef
    names: tuple[Declarator, ...]


@dataclass(frozen=True)
class Attribute(Node):
    """`[unroll]`, `[unroll(4)]`, `[numthreads(8,8,1)]`."""

    name: str
    args: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class Param(Node):
    modifiers: tuple[str, ...]
    type: TypeRef
    name: str
    dims: tuple[Expr | None, ...] = ()
    bindings: tuple[Binding, ...] = ()
    default: Expr | None = None


@dataclass(frozen=True)
class Function(Node):
    attributes: tuple[Attribute, ...]
    modifiers: tuple[str, ...]
    return_type: TypeRef
    name: str
    params: tuple[Param, ...]
    bindings: tuple[Binding, ...]
    body: "Block | None"  # None for a prototype


@dataclass(frozen=True)
class CBuffer(Node):
    kind: str  # cbuffer | tbuffer
    name: str
    bindings: tuple[Binding, ...]
    members: tuple[VarDecl, ...]


@dataclass(frozen=True)
class Pass(Node):
    name: str | None
    annotations: tuple[Annotation, ...] | None
    states: tuple[StateAssign | StateCall, ...]


@dataclass(frozen=True)
class Technique(Node):
    keyword: str  # technique | technique10 | technique11, lower-cased
    name: str | None
    annotations: tuple[Annotation, ...] | None
    passes: tuple[Pass, ...]


@dataclass(frozen=True)
class Pragma(Node):
    text: str


# --------------------------------------------------------------------------- statements


@dataclass(frozen=True)
class Stmt(Node):
    pass


@dataclass(frozen=True)
class Block(Stmt):
    stmts: tuple[Stmt, ...]


@dataclass(frozen=True)
class DeclStmt(Stmt):
    decl: VarDecl | StructDecl | Typedef


@dataclass(frozen=True)
class ExprStmt(Stmt):
    expr: Expr


@dataclass(frozen=True)
class EmptyStmt(Stmt):
    pass


@dataclass(frozen=True)
class If(Stmt):
    attributes: tuple[Attribute, ...]
    cond: Expr
    then: Stmt
    otherwise: Stmt | None


@dataclass(frozen=True)
class For(Stmt):
    attributes: tuple[Attribute, ...]
    init: Stmt  # DeclStmt, ExprStmt or EmptyStmt
    cond: Expr | None
    step: Expr | None
    body: Stmt


@dataclass(frozen=True)
class While(Stmt):
    attributes: tuple[Attribute, ...]
    cond: Expr
    body: Stmt


@dataclass(frozen=True)
class DoWhile(Stmt):
    attributes: tuple[Attribute, ...]
    body: Stmt
    cond: Expr


@dataclass(frozen=True)
class SwitchCase(Node):
    """One label and the statements after it (empty when it falls through to the next)."""

    value: Expr | None  # None for `default`
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class Switch(Stmt):
    attributes: tuple[Attribute, ...]
    expr: Expr
    cases: tuple[SwitchCase, ...]


@dataclass(frozen=True)
class Break(Stmt):
    pass


@dataclass(frozen=True)
class Continue(Stmt):
    pass


@dataclass(frozen=True)
class Discard(Stmt):
    pass


@dataclass(frozen=True)
class Return(Stmt):
    value: Expr | None


# --------------------------------------------------------------------------- the file


Decl = Union[VarDecl, StructDecl, Typedef, Function, CBuffer, Technique, Pragma]


@dataclass(frozen=True)
class TranslationUnit(Node):
    decls: tuple[Decl, ...]


def walk(node: Node) -> Iterator[Node]:
    """Every node under `node` (itself included), depth first, without recursion."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(list(n.children())))
