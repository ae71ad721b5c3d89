"""From preprocessor tokens to parser tokens.

The preprocessor knows identifiers, numbers and punctuation; the grammar needs keywords, built-in
type names, user type names and literal kinds.  This module tells them apart.  Its keyword and
operator tables are read from the grammar's own terminals, so the grammar file stays the one place
that spells the language.  User type names are tracked by scope (`struct S` and `typedef ... T;`
declare one in the current brace level) so `(S)0` parses as a cast.
"""

from __future__ import annotations

import re

from ..dataclass_cache import dataclass
from .. import tokens as T
from ..diagnostics import Diagnostics, Note
from ..tokens import PPToken

# ---------------------------------------------------------------------------- built-in type names

_SCALARS = ("bool", "int", "uint", "dword", "half", "float", "double",
            "min16float", "min10float", "min16int", "min12int", "min16uint")


def _numeric_type_names() -> set[str]:
    names = set()
    for s in _SCALARS:
        names.add(s)
        for n in "1234":
            names.add(s + n)
            for m in "1234":
                names.add(f"{s}{n}x{m}")
    return names


# Object types whose spelling the effect compiler accepts in any case.
CASE_INSENSITIVE_TYPES = {
    "texture", "texture1d", "texture2d", "texture3d", "texturecube",
}

OBJECT_TYPES = {
    "void", "string", "vector", "matrix",
    "texture", "texture1D", "texture2D", "texture3D", "textureCUBE",
    "Texture1D", "Texture1DArray", "Texture2D", "Texture2DArray", "Texture2DMS", "Texture2DMSArray",
    "Texture3D", "TextureCube", "TextureCubeArray",
    "Buffer", "ByteAddressBuffer", "StructuredBuffer", "RWBuffer", "RWByteAddressBuffer",
    "RWStructuredBuffer", "AppendStructuredBuffer", "ConsumeStructuredBuffer",
    "RWTexture1D", "RWTexture1DArray", "RWTexture2D", "RWTexture2DArray", "RWTexture3D",
    "sampler", "sampler1D", "sampler2D", "sampler3D", "samplerCUBE",
    "SamplerState", "SamplerComparisonState",
    "VertexShader", "PixelShader", "GeometryShader", "HullShader", "DomainShader", "ComputeShader",
    "BlendState", "DepthStencilState", "RasterizerState", "RenderTargetView", "DepthStencilView",
    "stateblock",
    "PointStream", "LineStream", "TriangleStream", "InputPatch", "OutputPatch",
}

BUILTIN_TYPES = _numeric_type_names() | OBJECT_TYPES

# Deeper bracket nesting than this is refused: later stages walk the tree recursively.
MAX_NESTING = 256

# ---------------------------------------------------------------------------- literals

INT_RE = re.compile(r"(0[xX][0-9a-fA-F]+|[0-9]+)([uUlL]*)\Z")
FLOAT_RE = re.compile(
    r"(([0-9]+\.[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|[0-9]+[eE][+-]?[0-9]+)([fFhHlL]?)\Z")


MAX_INT = 2**64 - 1  # the largest integer literal


def int_value(text: str) -> int:
    digits = INT_RE.match(text).group(1)
    if digits[:2] in ("0x", "0X"):
        return int(digits, 16)
    if len(digits) > 1 and digits[0] == "0" and digits.isdigit() and all(c in "01234567" for c in digits):
        return int(digits, 8)
    return int(digits, 10)


def float_value(text: str) -> float:
    return float(text.rstrip("fFhHlL"))


# ---------------------------------------------------------------------------- tables from the grammar


@dataclass(frozen=True)
class LexTables:
    punct: dict[str, str]            # "+=" -> terminal name
    keywords: dict[str, str]         # exact spelling -> terminal name
    keywords_ci: dict[str, str]      # lower-cased spelling -> terminal name (case-insensitive)
    display: dict[str, str]          # terminal name -> how to show it to a user

    @classmethod
    def from_terminals(cls, terminals) -> "LexTables":
        punct, kw, kw_ci, display = {}, {}, {}, {}
        for t in terminals:
            value = t.pattern.value
            if t.pattern.type != "str":
                continue
            display[t.name] = f"'{value}'"
            if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", value):
                if "i" in t.pattern.flags:
                    kw_ci[value.lower()] = t.name
                else:
                    kw[value] = t.name
            else:
                punct[value] = t.name
        display.update({
            "IDENT": "an identifier", "TYPE": "a type", "TYPE_ID": "a type",
            "INT": "an integer", "FLOAT": "a number", "STRING": "a string",
            "ASM_BLOCK": "an asm block", "PRAGMA": "#pragma", "$END": "the end of the file",
        })
        return cls(punct, kw, kw_ci, display)


# ---------------------------------------------------------------------------- the lexer


# A parser token is a tuple (terminal name, text, first, last): first and last are the indexes of
# its first and last token in the preprocessor's list (they differ only for an asm block).
ParserToken = tuple[str, str, int, int]


def _make(type_: str, text: str, first: int, last: int) -> ParserToken:
    return (type_, text, first, last)


class Lexer:
    def __init__(self, tables: LexTables, pptokens: list[PPToken], diags: Diagnostics):
        self.tables = tables
        self.pp = pptokens
        self.diags = diags
        self.scopes: list[set[str]] = [set()]
        self.template_depth = 0
        self.bad_tokens: set[int] = set()  # indexes of tokens with a lexical error already reported

    def is_user_type(self, name: str) -> bool:
        return any(name in s for s in self.scopes)

    def tokens(self) -> list[ParserToken]:
        out: list[ParserToken] = []
        pp = self.pp
        tables = self.tables
        pending_typedefs: dict[int, list[str]] = {}
        i, n = 0, len(pp)
        prev_type = None
        depth = 0    # braces, for type-name scopes and pragmas
        nesting = 0  # every kind of bracket
        while i < n:
            tok = pp[i]
            kind, text = tok.kind, tok.text
            if i in pending_typedefs:
                self.scopes[-1].update(pending_typedefs.pop(i))
            if kind == T.IDENT:
                if prev_type == "DOT":
                    ttype = "IDENT"
                elif text in tables.keywords:
                    ttype = tables.keywords[text]
                elif text.lower() in tables.keywords_ci:
                    ttype = tables.keywords_ci[text.lower()]
                elif text.lower() == "asm" and i + 1 < n and pp[i + 1].text == "{":
                    i = self._asm_block(i, out)
                    prev_type = "ASM_BLOCK"
                    continue
                elif text in BUILTIN_TYPES or text.lower() in CASE_INSENSITIVE_TYPES:
                    ttype = "TYPE"
                elif self.is_user_type(text):
                    ttype = "TYPE_ID"
                else:
                    ttype = "IDENT"
                if ttype in ("STRUCT", "CLASS", "INTERFACE") and i + 1 < n and pp[i + 1].kind == T.IDENT:
                    self.scopes[-1].add(pp[i + 1].text)
                elif ttype == "TYPEDEF":
                    end, names = self._typedef_names(i)
                    pending_typedefs.setdefault(end, []).extend(names)
                out.append((ttype, text, i, i))
            elif kind == T.NUMBER:
                out.append(self._number(tok, i))
                ttype = out[-1][0]
            elif kind == T.STRING:
                ttype = "STRING"
                out.append((ttype, text, i, i))
            elif kind == T.PUNCT:
                if text == ">>" and self.template_depth > 0:
                    out.append(_make("MORETHAN", ">", i, i))
                    out.append(_make("MORETHAN", ">", i, i))
                    self.template_depth = max(0, self.template_depth - 2)
                    prev_type = "MORETHAN"
                    i += 1
                    continue
                ttype = tables.punct.get(text)
                if ttype is None:
                    self.diags.error("syntax", f"unexpected '{text}'", tok.span, *expansion_notes(tok))
                    i += 1
                    continue
                if ttype == "LESSTHAN" and prev_type in ("TYPE", "TYPE_ID"):
                    self.template_depth += 1
                elif ttype == "MORETHAN" and self.template_depth:
                    self.template_depth -= 1
                elif ttype == "LBRACE":
                    depth += 1
                    self.scopes.append(set())
                elif ttype == "RBRACE":
                    depth = max(0, depth - 1)
                    if len(self.scopes) > 1:
                        self.scopes.pop()
                if ttype in ("LPAR", "LSQB", "LBRACE"):
                    nesting += 1
                    if nesting > MAX_NESTING:
                        self.diags.error(
                            "too-deep", f"brackets nested more than {MAX_NESTING} levels deep",
                            tok.span, *expansion_notes(tok))
                        return []
                elif ttype in ("RPAR", "RSQB", "RBRACE"):
                    nesting = max(0, nesting - 1)
                out.append((ttype, text, i, i))
            elif kind == T.PRAGMA:
                if depth == 0:
                    ttype = "PRAGMA"
                    out.append((ttype, text, i, i))
                else:
                    self.diags.warning(
                        "pragma-ignored", f"'#pragma {text}' inside a declaration has no effect",
                        tok.span)
                    i += 1
                    continue
            elif kind == T.CHAR:
                self.diags.error("syntax", "character literals are not part of HLSL", tok.span,
                                 *expansion_notes(tok))
                i += 1
                continue
            elif text[:1] in ('"', "'"):
                # the preprocessor's token for a literal that runs to the end of its line
                self.diags.error("syntax", f"missing terminating {text[0]} character"
                                 if text[0] == "'" else "missing terminating '\"' character",
                                 tok.span, *expansion_notes(tok))
                i += 1
                continue
            else:
                shown = text if text.isprintable() else f"\\x{ord(text[0]):02x}"
                self.diags.error("syntax", f"unexpected character '{shown}'", tok.span,
                                 *expansion_notes(tok))
                i += 1
                continue
            prev_type = ttype
            i += 1
        return out

    def _number(self, tok: PPToken, i: int) -> ParserToken:
        text = tok.text
        m = INT_RE.match(text)
        if m:
            digits = m.group(1)
            # more than 64 bits (and maybe more decimal digits than int() converts)
            if len(digits.lstrip("0")) > 22 or int_value(text) > MAX_INT:
                self.diags.error("bad-number", "integer literal is too large", tok.span,
                                 *expansion_notes(tok))
                self.bad_tokens.add(i)
                return _make("INT", "0", i, i)
            return _make("INT", text, i, i)
        if FLOAT_RE.match(text):
            return _make("FLOAT", text, i, i)
        self.diags.error("bad-number", f"invalid numeric literal '{text}'", tok.span,
                         *expansion_notes(tok))
        self.bad_tokens.add(i)
        return _make("INT", "0", i, i)

    def _asm_block(self, i: int, out: list[ParserToken]) -> int:
        """`asm { ... }` becomes one token; returns the index after the closing brace."""
        pp = self.pp
        j, depth = i + 1, 0
        while j < len(pp):
            if pp[j].text == "{":
                depth += 1
            elif pp[j].text == "}":
                depth -= 1
                if depth == 0:
                    break
            j += 1
        last = min(j, len(pp) - 1)
        body = " ".join(t.text for t in pp[i + 2:last])
        out.append(_make("ASM_BLOCK", body, i, last))
        return last + 1

    def _typedef_names(self, i: int) -> tuple[int, list[str]]:
        """The names a `typedef` at index i declares, and the index of its closing ';'."""
        pp = self.pp
        depth, j, names = 0, i + 1, []
        while j < len(pp):
            t = pp[j].text
            if t in "([{<":
                depth += 1
            elif t in ")]}>":
                depth -= 1
            elif depth == 0 and t == ";":
                break
            if depth == 0 and pp[j].kind == T.IDENT and j + 1 < len(pp) and pp[j + 1].text in (",", ";", "["):
                names.append(pp[j].text)
            j += 1
        return j, names


def expansion_notes(tok: PPToken) -> tuple[Note, ...]:
    """Notes naming the macros a token came out of, innermost first."""
    notes = []
    e = tok.expansion
    while e is not None:
        notes.append(Note(f"in expansion of macro '{e.macro}'", e.definition))
        e = e.parent
    return tuple(notes)
