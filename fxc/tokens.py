"""The tokens the preprocessor hands to the parser.

Each token knows where it came from in an original file (`span`) and, for tokens produced by a
macro expansion, the chain of macros that produced it (`expansion`), so a diagnostic can point at
the use site and name the macro.
"""

from __future__ import annotations

from .dataclass_cache import dataclass
from .source import Span

# Token kinds.
IDENT = "ident"        # identifiers and keywords alike; the parser's lexer tells them apart
NUMBER = "number"      # a C pp-number: 1, 1.0f, .5, 1e-3, 0x1F, 1u, 2.h
STRING = "string"      # "text" including the quotes
CHAR = "char"          # 'c' including the quotes
PUNCT = "punct"        # operators and punctuation: the longest match (<<=, ++, ->, ##, ...)
PRAGMA = "pragma"      # one `#pragma` line; text is what follows `pragma`, e.g. "pack_matrix(row_major)"
OTHER = "other"        # any other single character (reported by the parser)


@dataclass(frozen=True, slots=True)
class Expansion:
    """One level of macro expansion a token went through."""

    macro: str
    definition: Span            # the macro's name in its #define
    parent: "Expansion | None" = None  # the expansion this one happened inside


@dataclass(frozen=True, slots=True)
class PPToken:
    kind: str
    text: str
    span: Span                  # the token in its file, or the outermost macro use if expanded
    expansion: Expansion | None = None
    space_before: bool = False  # whitespace preceded it (for printing and stringizing)
