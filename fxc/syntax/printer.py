"""AST back to effect source.

Parentheses come from one precedence table, so the printed text parses to the same AST
(`parse(print(parse(x))) == parse(x)`); layout is normalised (four-space indents, one declaration
per line).
"""

from __future__ import annotations

from functools import singledispatchmethod

from . import ast as A

# Binding strength of each expression form; higher binds tighter.
COMMA, ASSIGN, COND, LOGOR, LOGAND, BITOR, BITXOR, BITAND, EQUALITY, RELATIONAL, SHIFT, ADD, MUL, \
    UNARY, POSTFIX, PRIMARY = range(1, 17)

BINARY_PRECEDENCE = {
    "||": LOGOR, "&&": LOGAND, "|": BITOR, "^": BITXOR, "&": BITAND,
    "==": EQUALITY, "!=": EQUALITY, "<": RELATIONAL, ">": RELATIONAL, "<=": RELATIONAL,
    ">=": RELATIONAL, "<<": SHIFT, ">>": SHIFT, "+": ADD, "-": ADD, "*": MUL, "/": MUL, "%": MUL,
}

INDENT = "    "


class Printer:
    def __init__(self):
        self.lines: list[str] = []
        self.depth = 0

    # ------------------------------------------------------------------ output helpers

    def line(self, text: str) -> None:
        self.lines.append(INDENT * self.depth + text)

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"

    # ------------------------------------------------------------------ expressions

    def expr(self, e: A.Expr, min_prec: int = COMMA) -> str:
        s, prec = self._expr(e)
        return f"({s})" if prec < min_prec else s

    @singledispatchmethod
    def _expr(self, e) -> tuple[str, int]:
        raise TypeError(f"cannot print {type(e).__name__}")

    @_expr.register
    def _(self, e: A.Name):
        return e.id, PRIMARY

    @_expr.register
    def _(self, e: A.IntLit):
        return e.text, PRIMARY

    @_expr.register
    def _(self, e: A.FloatLit):
        return e.text, PRIMARY

    @_expr.register
    def _(self, e: A.BoolLit):
        return ("true" if e.value else "false"), PRIMARY

    @_expr.register
    def _(self, e: A.StringLit):
        return " ".join(e.parts), PRIMARY

    @_expr.register
    def _(self, e: A.Unary):
        operand = self.expr(e.operand, UNARY)
        # `- -x` must not print as `--x`; `++` takes no cast operand in the grammar
        if isinstance(e.operand, A.Unary) or (e.op in ("++", "--") and isinstance(e.operand, A.Cast)):
            operand = f"({operand})"
        return e.op + operand, UNARY

    @_expr.register
    def _(self, e: A.Postfix):
        return self.expr(e.operand, POSTFIX) + e.op, POSTFIX

    @_expr.register
    def _(self, e: A.Binary):
        prec = BINARY_PRECEDENCE[e.op]
        return f"{self.expr(e.left, prec)} {e.op} {self.expr(e.right, prec + 1)}", prec

    @_expr.register
    def _(self, e: A.Assign):
        return f"{self.expr(e.target, UNARY)} {e.op} {self.expr(e.value, ASSIGN)}", ASSIGN

    @_expr.register
    def _(self, e: A.Conditional):
        return (f"{self.expr(e.cond, LOGOR)} ? {self.expr(e.then)} : "
                f"{self.expr(e.otherwise, ASSIGN)}"), COND

    @_expr.register
    def _(self, e: A.Comma):
        return ", ".join(self.expr(x, ASSIGN) for x in e.exprs), COMMA

    @_expr.register
    def _(self, e: A.Cast):
        return f"({self.type(e.type)}{self.dims(e.dims)}){self.expr(e.operand, UNARY)}", UNARY

    @_expr.register
    def _(self, e: A.Call):
        return f"{self.expr(e.callee, POSTFIX)}({self.args(e.args)})", POSTFIX

    @_expr.register
    def _(self, e: A.Constructor):
        return f"{self.type(e.type)}({self.args(e.args)})", PRIMARY

    @_expr.register
    def _(self, e: A.Member):
        obj = self.expr(e.obj, POSTFIX)
        if isinstance(e.obj, (A.IntLit, A.FloatLit)):
            obj = f"({obj})"  # `1.x` would lex as one number
        return f"{obj}.{e.name}", POSTFIX

    @_expr.register
    def _(self, e: A.Index):
        return f"{self.expr(e.obj, POSTFIX)}[{self.expr(e.index)}]", POSTFIX

    @_expr.register
    def _(self, e: A.InitList):
        return "{" + ", ".join(self.expr(x, ASSIGN) for x in e.items) + "}", PRIMARY

    @_expr.register
    def _(self, e: A.Compile):
        return f"compile {e.profile} {e.entry}({self.args(e.args)})", PRIMARY

    @_expr.register
    def _(self, e: A.SamplerStateBlock):
        return "sampler_state " + self.state_block(e.states), PRIMARY

    @_expr.register
    def _(self, e: A.TextureRef):
        return f"<{e.name}>", PRIMARY

    @_expr.register
    def _(self, e: A.AsmBlock):
        return "asm { " + e.text + " }", PRIMARY

    @_expr.register
    def _(self, e: A.KeywordValue):
        return e.word, PRIMARY

    def args(self, args) -> str:
        return ", ".join(self.expr(a, ASSIGN) for a in args)

    # ------------------------------------------------------------------ declaration pieces

    def type(self, t) -> str:
        if isinstance(t, A.StructDef):
            return self.struct_def(t)
        if t.struct_keyword:
            return f"struct {t.name}"
        if t.args:
            inner = ", ".join(self.type(a) if isinstance(a, A.TypeRef) else a.text for a in t.args)
            return f"{t.name}<{inner}>"
        return t.name

    def struct_def(self, s: A.StructDef) -> str:
        members = " ".join(self.var_decl(m) for m in s.members)
        head = f"struct {s.name}" if s.name else "struct"
        return f"{head} {{ {members} }}" if members else f"{head} {{ }}"

    def dims(self, dims) -> str:
        return "".join("[]" if d is None else f"[{self.expr(d)}]" for d in dims)

    def bindings(self, bindings) -> str:
        out = []
        for b in bindings:
            if isinstance(b, A.Semantic):
                out.append(f" : {b.name}")
            elif isinstance(b, A.Register):
                out.append(f" : register({', '.join(b.args)})")
            else:
                comp = f".{b.component}" if b.component else ""
                out.append(f" : packoffset({b.register}{comp})")
        return "".join(out)

    def annotations(self, annotations) -> str:
        if annotations is None:
            return ""
        items = " ".join(
            f"{self.mods(a.modifiers)}{self.type(a.type)} {a.name}{self.dims(a.dims)} = "
            f"{self.expr(a.value, ASSIGN)};" for a in annotations)
        return f" < {items} >" if items else " < >"

    def state_block(self, states) -> str:
        return "{ " + " ".join(self.state(s) for s in states) + " }" if states else "{ }"

    def state(self, s) -> str:
        if isinstance(s, A.StateCall):
            return self.expr(s.call) + ";"
        index = "" if s.index is None else f"[{self.expr(s.index)}]"
        return f"{s.name}{index} = {self.expr(s.value)};"

    @staticmethod
    def mods(mods) -> str:
        return "".join(m + " " for m in mods)

    def declarator(self, d: A.Declarator) -> str:
        s = d.name + self.dims(d.dims) + self.bindings(d.bindings) + self.annotations(d.annotations)
        if d.init is not None:
            s += " = " + self.expr(d.init, ASSIGN)
        if d.states is not None:
            s += " " + self.state_block(d.states)
        return s

    def var_decl(self, v: A.VarDecl) -> str:
        decls = ", ".join(self.declarator(d) for d in v.declarators)
        return f"{self.mods(v.modifiers)}{self.type(v.type)} {decls};"

    def struct_decl(self, s: A.StructDecl) -> str:
        decls = ", ".join(self.declarator(d) for d in s.declarators)
        return f"{self.mods(s.modifiers)}{self.struct_def(s.struct)}{' ' + decls if decls else ''};"

    def typedef(self, t: A.Typedef) -> str:
        names = ", ".join(d.name + self.dims(d.dims) for d in t.names)
        return f"typedef {self.mods(t.modifiers)}{self.type(t.type)} {names};"

    def param(self, p: A.Param) -> str:
        s = f"{self.mods(p.modifiers)}{self.type(p.type)} {p.name}{self.dims(p.dims)}{self.bindings(p.bindings)}"
        return s if p.default is None else s + " = " + self.expr(p.default, ASSIGN)

    def attributes(self, attrs) -> str:
        return "".join(f"[{a.name}({self.args(a.args)})] " if a.args else f"[{a.name}] " for a in attrs)

    # ------------------------------------------------------------------ top level

    def unit(self, tu: A.TranslationUnit) -> str:
        for d in tu.decls:
            self.decl(d)
        return self.text()

    def decl(self, d) -> None:
        if isinstance(d, A.VarDecl):
            self.line(self.var_decl(d))
        elif isinstance(d, A.StructDecl):
            self.line(self.struct_decl(d))
        elif isinstance(d, A.Typedef):
            self.line(self.typedef(d))
        elif isinstance(d, A.Function):
            head = (f"{self.attributes(d.attributes)}{self.mods(d.modifiers)}{self.type(d.return_type)} "
                    f"{d.name}({', '.join(self.param(p) for p in d.params)}){self.bindings(d.bindings)}")
            if d.body is None:
                self.line(head + ";")
            else:
                self.line(head)
                self.stmt(d.body)
        elif isinstance(d, A.CBuffer):
            self.line(f"{d.kind} {d.name}{self.bindings(d.bindings)}")
            self.line("{")
            self.depth += 1
            for m in d.members:
                self.line(self.var_decl(m))
            self.depth -= 1
            self.line("}")
        elif isinstance(d, A.Technique):
            self.line(f"{d.keyword}{' ' + d.name if d.name else ''}{self.annotations(d.annotations)}")
            self.line("{")
            self.depth += 1
            for p in d.passes:
                self.line(f"pass{' ' + p.name if p.name else ''}{self.annotations(p.annotations)}")
                self.line("{")
                self.depth += 1
                for s in p.states:
                    self.line(self.state(s))
                self.depth -= 1
                self.line("}")
            self.depth -= 1
            self.line("}")
        elif isinstance(d, A.Pragma):
            self.lines.append(f"#pragma {d.text}")
        else:
            raise TypeError(f"cannot print {type(d).__name__}")

    # ------------------------------------------------------------------ statements

    def stmt(self, s: A.Stmt) -> None:
        if isinstance(s, A.Block):
            self.line("{")
            self.depth += 1
            for x in s.stmts:
                self.stmt(x)
            self.depth -= 1
            self.line("}")
        elif isinstance(s, A.DeclStmt):
            self.decl(s.decl)
        elif isinstance(s, A.ExprStmt):
            self.line(self.expr(s.expr) + ";")
        elif isinstance(s, A.EmptyStmt):
            self.line(";")
        elif isinstance(s, A.If):
            self.line(f"{self.attributes(s.attributes)}if ({self.expr(s.cond)})")
            then = s.then
            if s.otherwise is not None and _ends_in_open_if(then):
                then = A.Block((then,), span=then.span)
            self.body(then)
            if s.otherwise is not None:
                self.line("else")
                self.body(s.otherwise)
        elif isinstance(s, A.For):
            self.line(f"{self.attributes(s.attributes)}for ({self.for_init(s.init)} "
                      f"{'' if s.cond is None else self.expr(s.cond)}; "
                      f"{'' if s.step is None else self.expr(s.step)})")
            self.body(s.body)
        elif isinstance(s, A.While):
            self.line(f"{self.attributes(s.attributes)}while ({self.expr(s.cond)})")
            self.body(s.body)
        elif isinstance(s, A.DoWhile):
            self.line(f"{self.attributes(s.attributes)}do")
            self.body(s.body)
            self.line(f"while ({self.expr(s.cond)});")
        elif isinstance(s, A.Switch):
            self.line(f"{self.attributes(s.attributes)}switch ({self.expr(s.expr)})")
            self.line("{")
            for c in s.cases:
                self.line("default:" if c.value is None else f"case {self.expr(c.value)}:")
                self.depth += 1
                for x in c.body:
                    self.stmt(x)
                self.depth -= 1
            self.line("}")
        elif isinstance(s, A.Break):
            self.line("break;")
        elif isinstance(s, A.Continue):
            self.line("continue;")
        elif isinstance(s, A.Discard):
            self.line("discard;")
        elif isinstance(s, A.Return):
            self.line("return;" if s.value is None else f"return {self.expr(s.value)};")
        else:
            raise TypeError(f"cannot print {type(s).__name__}")

    def body(self, s: A.Stmt) -> None:
        if isinstance(s, A.Block):
            self.stmt(s)
        else:
            self.depth += 1
            self.stmt(s)
            self.depth -= 1

    def for_init(self, s: A.Stmt) -> str:
        if isinstance(s, A.DeclStmt):
            return self.var_decl(s.decl)
        if isinstance(s, A.ExprStmt):
            return self.expr(s.expr) + ";"
        return ";"


def _ends_in_open_if(s: A.Stmt) -> bool:
    """True when an `else` printed after s would bind to an inner `if`."""
    while True:
        if isinstance(s, A.If):
            if s.otherwise is None:
                return True
            s = s.otherwise
        elif isinstance(s, (A.For, A.While)):
            s = s.body
        else:
            return False


def print_unit(tu: A.TranslationUnit) -> str:
    return Printer().unit(tu)


def print_expr(e: A.Expr) -> str:
    return Printer().expr(e)
