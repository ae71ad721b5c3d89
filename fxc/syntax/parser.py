"""Lark LALR parse of the lexer's tokens, and the transformer that builds the AST.

No Lark object leaves this module.  Tokens carry their index in the preprocessor's token list as
their position, so every node's span is the union of its first and last token's spans in the
original files.  On a syntax error the parser reports it in the user's words, skips to the end of
the broken top-level declaration and goes on, so one run reports the errors of several
declarations.
"""

from __future__ import annotations

import ast as pyast
import functools
from importlib import resources
from pathlib import Path

from lark import Lark, v_args
from lark.visitors import Transformer_NonRecursive
from lark.exceptions import UnexpectedInput, UnexpectedToken, VisitError
from lark.lexer import Lexer as LarkLexer

from ..diagnostics import Diagnostics, Note
from ..source import Span
from ..tokens import PPToken
from . import ast as A
from .lexer import LexTables, Lexer, expansion_notes, float_value, int_value

MAX_ERRORS_PER_FILE = 50

# ASTs deeper than this (a declaration is level 1) are refused with a diagnostic, as brackets
# nested deeper than lexer.MAX_NESTING are: later stages walk the tree recursively, a few Python
# frames a level.  The front end itself (builder, ==, hash, repr, printer) works at any depth.
MAX_DEPTH = 256


class _TokenList(LarkLexer):
    """Lark's view of our lexer: the tokens are made before parsing starts."""

    def __init__(self, lexer_conf):
        pass

    def lex(self, data):
        return iter(data)


def _grammar_text() -> str:
    try:
        return resources.files("fxc").joinpath("grammar/fx.lark").read_text()
    except (FileNotFoundError, NotADirectoryError):
        # a source checkout: the grammar lives at the top of the repository
        return (Path(__file__).resolve().parents[2] / "grammar" / "fx.lark").read_text()


@functools.cache
def _lark() -> Lark:
    return Lark(_grammar_text(), parser="lalr", lexer=_TokenList, propagate_positions=True,
                maybe_placeholders=True, cache=True)


@functools.cache
def _tables() -> LexTables:
    return LexTables.from_terminals(_lark().terminals)


# ---------------------------------------------------------------------------- tree -> AST


class _Dims(tuple):
    pass


class _Bindings(tuple):
    pass


class _Annotations(tuple):
    pass


class _States(tuple):
    pass


def _opt(x, default=()):
    return default if x is None else tuple(x)


def _unescape(text: str) -> str:
    """The value of a C string literal (the quotes included in text)."""
    try:
        return pyast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text[1:-1]


@v_args(meta=True)
class _Builder(Transformer_NonRecursive):
    def __init__(self, pp: list[PPToken]):
        super().__init__(visit_tokens=False)
        self.pp = pp

    def _span(self, meta) -> Span | None:
        if getattr(meta, "empty", True):
            return None
        return self.pp[meta.start_pos].span.to(self.pp[meta.end_pos - 1].span)

    def _tok_span(self, tok) -> Span:
        return self.pp[tok.start_pos].span.to(self.pp[tok.end_pos - 1].span)

    # -- file
    def start(self, meta, c):
        return A.TranslationUnit(tuple(d for d in c if d is not None), span=self._span(meta))

    def pragma(self, meta, c):
        return A.Pragma(str(c[0]), span=self._span(meta))

    def empty_decl(self, meta, c):
        return None

    # -- types
    def builtin_type(self, meta, c):
        return A.TypeRef(str(c[0]), _opt(c[1]), span=self._span(meta))

    def user_type(self, meta, c):
        return A.TypeRef(str(c[0]), user=True, span=self._span(meta))

    def struct_ref(self, meta, c):
        return A.TypeRef(c[0], user=True, struct_keyword=True, span=self._span(meta))

    def type_args(self, meta, c):
        return tuple(c)

    def int_lit(self, meta, c):
        text = str(c[0])
        return A.IntLit(int_value(text), text, span=self._span(meta))

    def float_lit(self, meta, c):
        text = str(c[0])
        return A.FloatLit(float_value(text), text, span=self._span(meta))

    def struct_def(self, meta, c):
        return A.StructDef(c[0], tuple(c[1:]), span=self._span(meta))

    def any_ident(self, meta, c):
        return str(c[0])

    def modifiers(self, meta, c):
        return tuple(c)

    def modifier(self, meta, c):
        return str(c[0])

    # -- declarations
    def var_decl(self, meta, c):
        return A.VarDecl(_opt(c[0]), c[1], tuple(c[2:]), span=self._span(meta))

    def struct_decl(self, meta, c):
        return A.StructDecl(_opt(c[0]), c[1], tuple(c[2:]), span=self._span(meta))

    def typedef_decl(self, meta, c):
        return A.Typedef(_opt(c[0]), c[1], tuple(c[2:]), span=self._span(meta))

    def typedef_name(self, meta, c):
        return A.Declarator(c[0], _opt(c[1]), span=self._span(meta))

    def declarator(self, meta, c):
        name, dims, bindings, annotations, value = c
        states = None
        if isinstance(value, _States):
            states, value = tuple(value), None
        return A.Declarator(str(name), _opt(dims), _opt(bindings),
                            None if annotations is None else tuple(annotations),
                            value, states, span=self._span(meta))

    def array_dims(self, meta, c):
        return _Dims(c)

    def array_dim(self, meta, c):
        return c[0]

    def bindings(self, meta, c):
        return _Bindings(c)

    def semantic(self, meta, c):
        return A.Semantic(c[0], span=self._span(meta))

    def semantic_name(self, meta, c):
        return str(c[0])

    def register(self, meta, c):
        return A.Register(tuple(c), span=self._span(meta))

    def register_arg(self, meta, c):
        return str(c[0]) if c[1] is None else f"{c[0]}[{c[1]}]"

    def packoffset(self, meta, c):
        return A.PackOffset(str(c[0]), None if c[1] is None else str(c[1]), span=self._span(meta))

    def annotations(self, meta, c):
        return _Annotations(c)

    def annotation(self, meta, c):
        mods, type_, name, dims, value = c
        return A.Annotation(_opt(mods), type_, str(name), _opt(dims), value, span=self._span(meta))

    def init_list(self, meta, c):
        return A.InitList(tuple(c), span=self._span(meta))

    def cbuffer(self, meta, c):
        kind, name, bindings, *members = c
        return A.CBuffer(kind, str(name), _opt(bindings), tuple(members), span=self._span(meta))

    def cbuffer_kw(self, meta, c):
        return str(c[0])

    # -- functions
    def function(self, meta, c):
        attrs, mods, ret, name, params, bindings = c[:6]
        body = c[6] if len(c) > 6 else None
        return A.Function(_opt(attrs), _opt(mods), ret, str(name), _opt(params), _opt(bindings),
                          body, span=self._span(meta))

    def params(self, meta, c):
        return tuple(c)

    def void_params(self, meta, c):
        if str(c[0]) != "void":
            raise _SyntaxIssue(f"expected a parameter name after '{c[0]}'", c[0])
        return ()

    def param(self, meta, c):
        mods, type_, name, dims, bindings, default = c
        return A.Param(_opt(mods), type_, str(name), _opt(dims), _opt(bindings), default,
                       span=self._span(meta))

    def attributes(self, meta, c):
        return tuple(c)

    def attribute(self, meta, c):
        return A.Attribute(str(c[0]), _opt(c[1]), span=self._span(meta))

    # -- techniques
    def technique(self, meta, c):
        kw, name, annotations, *passes = c
        return A.Technique(kw.lower(), name, None if annotations is None else tuple(annotations),
                           tuple(passes), span=self._span(meta))

    def technique_kw(self, meta, c):
        return str(c[0])

    def pass_(self, meta, c):
        name, annotations, *states = c
        return A.Pass(name, None if annotations is None else tuple(annotations), tuple(states),
                      span=self._span(meta))

    def state_call(self, meta, c):
        span = self._span(meta)
        callee = A.Name(str(c[0]), span=self._tok_span(c[0]))
        return A.StateCall(A.Call(callee, _opt(c[1]), span=span), span=span)

    def state_block(self, meta, c):
        return _States(c)

    def state_assign(self, meta, c):
        name, index, value = c
        return A.StateAssign(name, index, value, span=self._span(meta))

    def state_name(self, meta, c):
        return str(c[0])

    def texture_ref(self, meta, c):
        return A.TextureRef(c[0], span=self._span(meta))

    def keyword_value(self, meta, c):
        return A.KeywordValue(c[0], span=self._span(meta))

    # -- statements
    def block(self, meta, c):
        return A.Block(tuple(c), span=self._span(meta))

    def decl_stmt(self, meta, c):
        return A.DeclStmt(c[0], span=self._span(meta))

    def expr_stmt(self, meta, c):
        return A.ExprStmt(c[0], span=self._span(meta))

    def empty_stmt(self, meta, c):
        return A.EmptyStmt(span=self._span(meta))

    def if_stmt(self, meta, c):
        attrs, cond, then, otherwise = c
        return A.If(_opt(attrs), cond, then, otherwise, span=self._span(meta))

    def for_stmt(self, meta, c):
        attrs, init, cond, step, body = c
        return A.For(_opt(attrs), init, cond, step, body, span=self._span(meta))

    def while_stmt(self, meta, c):
        attrs, cond, body = c
        return A.While(_opt(attrs), cond, body, span=self._span(meta))

    def do_stmt(self, meta, c):
        attrs, body, cond = c
        return A.DoWhile(_opt(attrs), body, cond, span=self._span(meta))

    def switch_stmt(self, meta, c):
        attrs, expr, *cases = c
        return A.Switch(_opt(attrs), expr, tuple(cases), span=self._span(meta))

    def switch_case(self, meta, c):
        return A.SwitchCase(c[0], tuple(c[1:]), span=self._span(meta))

    def default_case(self, meta, c):
        return A.SwitchCase(None, tuple(c), span=self._span(meta))

    def break_stmt(self, meta, c):
        return A.Break(span=self._span(meta))

    def continue_stmt(self, meta, c):
        return A.Continue(span=self._span(meta))

    def discard_stmt(self, meta, c):
        return A.Discard(span=self._span(meta))

    def return_stmt(self, meta, c):
        return A.Return(c[0], span=self._span(meta))

    # -- expressions
    def comma(self, meta, c):
        return A.Comma(tuple(c), span=self._span(meta))

    def assign(self, meta, c):
        return A.Assign(c[1], c[0], c[2], span=self._span(meta))

    def conditional(self, meta, c):
        return A.Conditional(c[0], c[1], c[2], span=self._span(meta))

    def binary(self, meta, c):
        return A.Binary(c[1], c[0], c[2], span=self._span(meta))

    def _op(self, meta, c):
        return str(c[0])

    assign_op = logor_op = logand_op = bitor_op = bitxor_op = bitand_op = _op
    eq_op = rel_op = shift_op = add_op = mul_op = incdec_op = unary_op = _op

    def cast(self, meta, c):
        type_, dims, operand = c
        return A.Cast(type_, _opt(dims), operand, span=self._span(meta))

    def prefix(self, meta, c):
        return A.Unary(c[0], c[1], span=self._span(meta))

    def postfix(self, meta, c):
        return A.Postfix(c[1], c[0], span=self._span(meta))

    def index(self, meta, c):
        return A.Index(c[0], c[1], span=self._span(meta))

    def member(self, meta, c):
        return A.Member(c[0], c[1], span=self._span(meta))

    def member_name(self, meta, c):
        return str(c[0])

    def call(self, meta, c):
        return A.Call(c[0], _opt(c[1]), span=self._span(meta))

    def args(self, meta, c):
        return tuple(c)

    def name(self, meta, c):
        return A.Name(str(c[0]), span=self._span(meta))

    def string_lit(self, meta, c):
        parts = tuple(str(t) for t in c)
        return A.StringLit("".join(_unescape(p) for p in parts), parts, span=self._span(meta))

    def true_lit(self, meta, c):
        return A.BoolLit(True, span=self._span(meta))

    def false_lit(self, meta, c):
        return A.BoolLit(False, span=self._span(meta))

    def constructor(self, meta, c):
        return A.Constructor(c[0], _opt(c[1]), span=self._span(meta))

    def compile(self, meta, c):
        return A.Compile(str(c[0]), str(c[1]), _opt(c[2]), span=self._span(meta))

    def sampler_state(self, meta, c):
        return A.SamplerStateBlock(tuple(c), span=self._span(meta))

    def asm_block(self, meta, c):
        return A.AsmBlock(str(c[0]), span=self._span(meta))

    def __default__(self, data, children, meta):  # pragma: no cover - a grammar rule without a builder
        raise NotImplementedError(f"no AST builder for grammar rule '{data}'")


# `pass` is a Python keyword; the grammar rule is called pass.
setattr(_Builder, "pass", _Builder.pass_)


class _SyntaxIssue(Exception):
    """A syntax error found while building the AST (the grammar is looser than the language)."""

    def __init__(self, message: str, token):
        super().__init__(message)
        self.message = message
        self.token = token


# ---------------------------------------------------------------------------- errors


# Groups of terminals that a message names with one phrase.  Punctuation is given by its text
# (the grammar names operator terminals itself), keywords by terminal name.
_EXPR_START = {"IDENT", "INT", "FLOAT", "STRING", "TRUE", "FALSE", "COMPILE", "SAMPLER_STATE",
               "ASM_BLOCK", "(", "-", "+", "!", "~", "++", "--"}
_TYPE_START = {"TYPE", "TYPE_ID", "STRUCT"}
_MODIFIERS = {"STATIC", "UNIFORM", "EXTERN", "SHARED", "CONST", "VOLATILE", "ROW_MAJOR",
              "COLUMN_MAJOR", "PRECISE", "GROUPSHARED", "INLINE", "EXPORT", "IN", "OUT", "INOUT",
              "NOINTERPOLATION", "LINEAR", "CENTROID", "NOPERSPECTIVE", "SAMPLE", "POINT", "LINE",
              "LINEADJ", "TRIANGLE", "TRIANGLEADJ", "SNORM", "UNORM", "UNSIGNED"}
_OPERATORS = {"+", "-", "*", "/", "%", "|", "^", "&", "<", ">", "?", "=", ".", "[", "(", "||", "&&",
              "==", "!=", "<=", ">=", "<<", ">>", "++", "--", "+=", "-=", "*=", "/=", "%=", "<<=",
              ">>=", "&=", "|=", "^="}
_STATEMENT_START = {"IF", "FOR", "WHILE", "DO", "SWITCH", "RETURN", "BREAK", "CONTINUE", "DISCARD"}
_TOP_START = {"TECHNIQUE", "TECHNIQUE10", "TECHNIQUE11", "CBUFFER", "TBUFFER", "TYPEDEF"}


def describe_expected(expected: set[str], tables: LexTables) -> str:
    """Lark's expected terminals, in the words a user would use."""
    def names(group):
        return {tables.punct.get(x, x) for x in group}

    exp = set(expected)
    phrases: list[str] = []
    if exp & _STATEMENT_START and "IDENT" in exp:
        return "a statement"
    if exp & _TOP_START and exp & _TYPE_START:
        return "a declaration or a technique"
    if {"IDENT", "INT", "FLOAT"} <= exp:
        exp -= names(_EXPR_START) | _TYPE_START
        phrases.append("an expression")
    if len(exp & names(_OPERATORS)) > 3:
        exp -= names(_OPERATORS)
        phrases.append("an operator")
    if len(exp & _MODIFIERS) > 3 and not exp & _TYPE_START:
        exp -= _MODIFIERS  # keyword state values (`MinFilter = linear;`): too rare to list
    if exp & _MODIFIERS and exp & _TYPE_START:
        exp -= _MODIFIERS | _TYPE_START
        phrases.append("a type")
    if "IDENT" in exp and "TYPE_ID" in exp and "TYPE" not in exp:
        exp.discard("TYPE_ID")  # a name that happens to be a type name is still a name
    if {"TYPE", "TYPE_ID"} <= exp:
        exp -= {"TYPE", "TYPE_ID"}
        phrases.append("a type")
    if "PASS" in exp and "RBRACE" in exp:
        exp -= {"PASS"}
        phrases.append("'pass'")
    if phrases or len(exp) > 1:
        exp.discard("$END")
    order = sorted(exp, key=lambda t: tables.display.get(t, t))
    phrases += [tables.display.get(t, t.lower()) for t in order]
    if len(phrases) > 4:
        return "one of " + ", ".join(phrases[:4] + ["..."])
    if len(phrases) <= 2:
        return " or ".join(phrases)
    return ", ".join(phrases[:-1]) + " or " + phrases[-1]


def _acceptable(e: UnexpectedInput) -> set[str]:
    """The terminals that could have come instead: exact, unlike LALR's merged lookaheads."""
    ip = getattr(e, "interactive_parser", None)
    if ip is not None:
        try:
            return set(ip.accepts())
        except Exception:  # accepts() replays the parser; fall back to the table's view
            pass
    return set(getattr(e, "expected", None) or ())


def describe_token(tok, tables: LexTables) -> str:
    if tok.type == "$END":
        return "the end of the file"
    text = str(tok)
    if tok.type == "IDENT":
        return f"identifier '{text}'"
    if tok.type in ("TYPE", "TYPE_ID"):
        return f"type name '{text}'"
    if tok.type in ("INT", "FLOAT"):
        return f"number '{text}'"
    if tok.type == "STRING":
        return f"string {text}"
    if tok.type == "ASM_BLOCK":
        return "asm block"
    if tok.type == "PRAGMA":
        return "#pragma"
    return f"'{text}'"


# ---------------------------------------------------------------------------- driver


def _boundaries(toks) -> list[int]:
    """Indexes (into toks) where a top-level declaration may start, for error recovery."""
    out = []
    depth = nest = angle = 0  # braces; parentheses and brackets; annotation angle brackets
    n = len(toks)
    for k, t in enumerate(toks):
        ty = t.type
        if ty == "LBRACE":
            depth += 1
        elif ty == "RBRACE":
            depth = max(0, depth - 1)
            if depth == 0 and not (k + 1 < n and toks[k + 1].type in ("SEMICOLON", "IDENT", "COMMA")):
                out.append(k + 1)
        elif ty in ("LPAR", "LSQB"):
            nest += 1
        elif ty in ("RPAR", "RSQB"):
            nest = max(0, nest - 1)
        elif ty == "LESSTHAN" and depth == 0 and nest == 0:
            angle += 1
        elif ty == "MORETHAN" and depth == 0 and nest == 0:
            angle = max(0, angle - 1)
        elif ty == "SEMICOLON" and depth == 0 and angle == 0:
            out.append(k + 1)
        elif ty == "PRAGMA" and depth == 0:
            out += [k, k + 1]
    return out


class Parser:
    """Turns the preprocessor's tokens into a TranslationUnit, reporting syntax errors."""

    def __init__(self, pptokens: list[PPToken], diags: Diagnostics):
        self.pp = pptokens
        self.diags = diags
        self.tables = _tables()

    def parse(self) -> A.TranslationUnit:
        lexer = Lexer(self.tables, self.pp, self.diags)
        toks = lexer.tokens()
        self.lexical_errors = lexer.bad_tokens
        decls: list = []
        bounds = None
        pos, errors = 0, 0
        while True:
            part = toks[pos:] if pos else toks
            try:
                decls += self._build(part)
                break
            except UnexpectedInput as e:
                errors += 1
                bad = self._bad_index(e, toks)
                if bounds is None:
                    bounds = _boundaries(toks)
                good_end = max((b for b in bounds if pos < b <= bad), default=pos)
                if good_end > pos:  # the declarations before the error, reported first
                    try:
                        decls += self._build(toks[pos:good_end])
                    except UnexpectedInput:
                        pass
                    except _SyntaxIssue as issue:
                        self.diags.error("syntax", issue.message, self._lark_tok_span(issue.token))
                self._report(e, toks)
                nxt = min((b for b in bounds if b > bad), default=len(toks))
                if nxt >= len(toks) or errors >= MAX_ERRORS_PER_FILE:
                    break
                pos = nxt
            except _SyntaxIssue as e:
                self.diags.error("syntax", e.message, self._lark_tok_span(e.token))
                break
        span = None
        if self.pp:
            span = self.pp[0].span.to(self.pp[-1].span)
        return A.TranslationUnit(tuple(decls), span=span)

    def _build(self, toks) -> list:
        """The declarations of toks; those nested too deeply are reported and left out."""
        tree = _lark().parse(toks)
        try:
            unit = _Builder(self.pp).transform(tree)
        except VisitError as e:
            if isinstance(e.orig_exc, _SyntaxIssue):
                raise e.orig_exc from None
            raise
        return [d for d in unit.decls if self._within_depth(d)]

    def _within_depth(self, decl) -> bool:
        """False, after a diagnostic, when decl's AST is deeper than MAX_DEPTH.  Later stages
        (and anything recursive) may then rely on the bound."""
        node = A.node_deeper_than(decl, MAX_DEPTH)
        if node is None:
            return True
        if isinstance(node, A.Expr):
            what = "expression"
        elif isinstance(node, A.Stmt):
            what = "statements"
        elif isinstance(node, (A.TypeRef, A.StructDef)):
            what = "type"
        else:
            what = "declaration"
        self.diags.error("too-deep", f"{what} nested more than {MAX_DEPTH} levels deep",
                         node.span or decl.span)
        return False

    def _lark_tok_span(self, tok) -> Span:
        return self.pp[tok.start_pos].span.to(self.pp[tok.end_pos - 1].span)

    @staticmethod
    def _bad_index(e: UnexpectedInput, toks) -> int:
        """The index (in toks) of the token a syntax error is about."""
        tok = e.token if isinstance(e, UnexpectedToken) else None
        if tok is None or tok.type == "$END":
            return len(toks)
        return next(k for k in range(len(toks)) if toks[k].start_pos == tok.start_pos)

    def _report(self, e: UnexpectedInput, toks) -> int:
        """Reports a syntax error; returns the index (in toks) of the offending token."""
        tables = self.tables
        tok = e.token if isinstance(e, UnexpectedToken) else None
        expected = _acceptable(e)
        what = describe_expected(expected, tables) if expected else ""
        bad_index = self._bad_index(e, toks)
        if tok is None or tok.type == "$END":
            last = self.pp[-1] if self.pp else None
            span = None if last is None else Span(last.span.file, last.span.end, last.span.end)
            msg = "unexpected end of file" + (f", expected {what}" if what else "")
            self.diags.error("syntax", msg, span)
            return bad_index
        pptok = self.pp[tok.start_pos]
        prev = self.pp[toks[bad_index - 1].end_pos - 1] if bad_index > 0 else None
        if tok.start_pos in self.lexical_errors:
            return bad_index  # already reported by the lexer
        if (prev is not None and "SEMICOLON" in expected
                and prev.span.file is pptok.span.file
                and prev.span.file.physical_line_col(prev.span.end)[0]
                < pptok.span.file.physical_line_col(pptok.span.start)[0]):
            # `x = 1` at the end of a line: point just past it, as a reader expects
            span = Span(prev.span.file, prev.span.end, prev.span.end)
            self.diags.error("syntax", "expected ';'", span, *expansion_notes(prev))
            return bad_index
        msg = f"unexpected {describe_token(tok, tables)}" + (f", expected {what}" if what else "")
        self.diags.error("syntax", msg, self._lark_tok_span(tok), *expansion_notes(pptok))
        return bad_index


def parse_tokens(pptokens: list[PPToken], diags: Diagnostics) -> A.TranslationUnit:
    return Parser(pptokens, diags).parse()
