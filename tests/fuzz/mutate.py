"""Mutants of real inputs: the demo effects and their headers, the conformance cases and the
effect sources written in the tests.

A seed is compiled as the file it came from (so its `#include`s resolve as they do for real);
each demo effect is also a seed with its headers pasted in, so that mutations reach the headers'
code in a self-contained text.  The mutations are those of the front end's fuzzer (byte flips,
token deletion, duplication and swaps, truncation, insertions of punctuation, keywords and
directives, junk) and some that keep the text closer to a valid effect, so that more mutants
reach the checker and the back end: another number, another operator, another type of the same
family, another identifier of the same text, a line moved, a piece spliced in from another seed.
"""

from __future__ import annotations

import ast
import functools
import random
import re
from dataclasses import dataclass
from pathlib import Path

from fxc.pipeline import Options

ROOT = Path(__file__).resolve().parents[2]
EFFECTS = ROOT / "effects"
TESTS = ROOT / "tests"
CONFORMANCE = TESTS / "conformance"


@dataclass(frozen=True)
class Seed:
    name: str        # short and unique: the mutant ids name it
    text: str
    path: str        # the file it is compiled as
    options: Options | None = None


_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([^"]+)"[^\n]*$', re.M)


def inline_includes(text: str, directory: Path, depth: int = 0) -> str:
    """The text with each `#include "x"` replaced by x's text (as far as it is found)."""
    def paste(m):
        path = directory / m.group(1).replace("\\", "/")
        if depth > 8 or not path.is_file():
            return m.group(0)
        return inline_includes(path.read_text(encoding="utf-8", errors="replace"), path.parent, depth + 1)
    return _INCLUDE.sub(paste, text)


def _test_sources() -> list[tuple[str, str]]:
    """Effect sources written as string literals in the tests (found by parsing the test files,
    not by importing them): every literal that looks like HLSL."""
    out = []
    for path in sorted(TESTS.glob("test_*.py")):
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"))
        except (SyntaxError, UnicodeDecodeError):
            continue
        seen = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                s = node.value
                if 40 <= len(s) <= 20_000 and ";" in s and s not in seen and \
                        re.search(r"\b(float[1-4]?|technique|struct|return|#define|sampler\w*|pass)\b", s) and \
                        not re.search(r"\[[a-z0-9-]+\]\n", s):   # not an expected diagnostic
                    seen.add(s)
                    out.append((f"{path.stem}.{len(seen)}", s))
    return out


@functools.lru_cache(maxsize=None)
def seeds() -> tuple[Seed, ...]:
    out = []
    for path in sorted(EFFECTS.glob("*.fx")):
        text = path.read_text(encoding="utf-8")
        out.append(Seed(f"effects/{path.name}", text, str(path)))
        out.append(Seed(f"inlined/{path.name}", inline_includes(text, path.parent), str(path)))
    for path in sorted((EFFECTS / "include").glob("*.fxh")):
        out.append(Seed(f"effects/include/{path.name}", path.read_text(encoding="utf-8"), str(path)))
    for path in sorted((Path(__file__).parent / "seeds").glob("*.fx*")):
        out.append(Seed(f"fuzz/{path.name}", path.read_text(encoding="utf-8"), str(path)))
    allow = Options(allow_paths=[str(CONFORMANCE / "conformance.fxh")])
    for path in sorted(CONFORMANCE.glob("*/*.fx")):
        out.append(Seed(f"conformance/{path.parent.name}/{path.name}", path.read_text(encoding="utf-8"),
                        str(path), allow))
    for name, text in _test_sources():
        out.append(Seed(f"tests/{name}", text, str(TESTS / "fuzz_input.fx")))
    return tuple(out)


def seed_named(name: str) -> Seed:
    for s in seeds():
        if s.name == name:
            return s
    raise KeyError(name)


# --------------------------------------------------------------------------- mutations

_TOKEN = re.compile(r"""//[^\n]*|/\*.*?\*/|"(?:[^"\\\n]|\\.)*"|[A-Za-z_]\w*|\.?\d[\w.]*|\s+"""
                    r"""|>>=|<<=|\.\.\.|##|&&|\|\||\+\+|--|->|[-+*/%&|^=<>!]=|.""", re.S)
_IDENT = re.compile(r"[A-Za-z_]\w*")
_NUMBER = re.compile(r"\.?\d[\w.]*")

PUNCT = ["{", "}", "(", ")", "[", "]", ";", ",", "<", ">", "=", "+", "-", "*", "/", "%", "?", ":", ".",
         "!", "~", "&", "|", "^", "#", "##", "\\", '"', "'", "/*", "*/", "//", "<<", ">>", "...", "::",
         "++", "--", "+=", "\n", "\r", "\r\n", "\t", "\0", "\ufeff", "@", "$", "`", "\\\n", "\xe9"]
WORDS = ["if", "else", "for", "while", "do", "switch", "case", "default", "return", "break", "continue",
         "discard", "struct", "typedef", "technique", "technique10", "technique11", "pass", "compile",
         "vs_3_0", "ps_3_0", "vs_4_0", "ps_5_0", "sampler_state", "asm", "register(c0)", "packoffset(c0)",
         "cbuffer", "static", "const", "uniform", "in", "out", "inout", "void", "float", "float4",
         "float4x4", "int2", "uint", "bool3", "half", "double", "Texture2D", "sampler2D", "SamplerState",
         "string", "true", "false", "vector", "matrix", "0", "1.0f", "0x1F", "1e", "1e39", "-0.0",
         "4294967295", "2147483648", '"s"', "'c'", "__LINE__", "__FILE__", "defined", "__VA_ARGS__",
         "POSITION", "SV_Position", "COLOR0", "TEXCOORD7", "VPOS", "VFACE", "SV_Target1", "DEPTH",
         "row_major", "column_major", "nointerpolation", "[unroll]", "[loop]", "[branch]",
         "mul", "tex2D", "lerp", "saturate", "clip", "ddx", "countbits", "x", "main"]
DIRECTIVES = ["#define X", "#define X X", "#define F(x) #x", "#define G(a, b) a ## b",
              "#define H(...) __VA_ARGS__", "#undef X", "#if 1", "#if 0", "#ifdef X", "#else", "#endif",
              '#include "include/common.fxh"', "#include <missing.fxh>", '#include "../secret.fxh"',
              '#include "/etc/passwd"', "#line 10", '#line 7 "other.fx"', "#pragma once",
              "#pragma pack_matrix(row_major)", "#pragma warning(disable: 3206)", "#error boom", "#"]
NUMBERS = ["0", "1", "-1", "2", "0.0", "-0.0", "0.5", "1e39", "-1e39", "1e-45", "3.4028235e38",
           "4294967295", "4294967296", "2147483647", "-2147483648", "0x80000000", "0xFFFFFFFF", "1.#INF",
           "99999999999999999999", "1.5e-300", "7u", "1.0h", "2.0f", "00", "010", "1e", "0x"]
OPERATORS = ["+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^", "&&", "||", "<", ">", "<=", ">=",
             "==", "!=", "=", "+=", "*=", "/=", "%=", "<<=", ">>=", "&=", "?", ":", ","]
_TYPE = re.compile(r"(bool|int|uint|half|float|double)([1-4])?(?:x([1-4]))?$")
SNIPPETS = ["float4 x = 0;", "return 0;", "discard;", "{", "}", "int i = 0; for (;;) {}",
            "while (true) { break; }", "float a[2] = { 1, 2 };", "static const float k = 1e39;",
            "float3x3 m = (float3x3)0;", "struct S { float a; };", "clip(-1);",
            "switch (0) { case 0: break; }", "asm { mov r0, r1 }"]


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text)


def _solid(toks: list[str]) -> list[int]:
    return [k for k, t in enumerate(toks) if not t.isspace()] or [0]


def flip_bytes(rng: random.Random, text: str, other: str) -> str:
    from fxc.source import decode

    data = bytearray(text.encode("utf-8") or b" ")
    for _ in range(rng.randint(1, 4)):
        k = rng.randrange(len(data))
        how = rng.random()
        if how < 0.4:
            data[k] ^= 1 << rng.randrange(8)
        elif how < 0.7:
            data[k] = rng.randrange(256)
        else:
            data[k] = rng.choice(b"\0\r\n\\\"'#{}()<>;/*\xff\xef\xbb\xbf\xe9\x80")
    return decode(bytes(data))


def delete_tokens(rng, text, other):
    toks = _tokens(text)
    k = rng.choice(_solid(toks))
    del toks[k:k + rng.randint(1, 3)]
    return "".join(toks)


def duplicate_tokens(rng, text, other):
    toks = _tokens(text)
    k = rng.choice(_solid(toks))
    toks[k:k] = toks[k:k + rng.randint(1, 8)] * rng.randint(1, 3)
    return "".join(toks)


def swap_tokens(rng, text, other):
    toks = _tokens(text)
    solid = _solid(toks)
    i = rng.randrange(len(solid))
    j = min(i + 1, len(solid) - 1) if rng.random() < 0.5 else rng.randrange(len(solid))
    a, b = solid[i], solid[j]
    if a < len(toks) and b < len(toks):
        toks[a], toks[b] = toks[b], toks[a]
    return "".join(toks)


def insert_item(rng, text, other):
    toks = _tokens(text)
    k = rng.randrange(len(toks) + 1)
    how = rng.random()
    if how < 0.35:
        item = rng.choice(PUNCT)
    elif how < 0.7:
        item = " " + rng.choice(WORDS) + " "
    elif how < 0.85:
        item = "\n" + rng.choice(DIRECTIVES) + "\n"
    else:
        item = " " + rng.choice(SNIPPETS) + " "
    toks.insert(k, item)
    return "".join(toks)


def truncate(rng, text, other):
    return text[:rng.randrange(len(text) + 1)]


def insert_garbage(rng, text, other):
    from fxc.source import decode

    k = rng.randrange(len(text) + 1)
    junk = decode(bytes(rng.randrange(256) for _ in range(rng.choice((8, 64, 600)))))
    return text[:k] + junk + text[k:]


def replace_number(rng, text, other):
    toks = _tokens(text)
    nums = [k for k, t in enumerate(toks) if _NUMBER.fullmatch(t)]
    if not nums:
        return insert_item(rng, text, other)
    toks[rng.choice(nums)] = rng.choice(NUMBERS)
    return "".join(toks)


def replace_operator(rng, text, other):
    toks = _tokens(text)
    ops = [k for k, t in enumerate(toks) if t in OPERATORS]
    if not ops:
        return swap_tokens(rng, text, other)
    toks[rng.choice(ops)] = rng.choice(OPERATORS)
    return "".join(toks)


def replace_type(rng, text, other):
    """A type by another of the family: float3 -> float4, int3, half3, float3x3, bool3, ..."""
    toks = _tokens(text)
    types = [k for k, t in enumerate(toks) if _TYPE.match(t)]
    if not types:
        return replace_identifier(rng, text, other)
    k = rng.choice(types)
    base, n, m = _TYPE.match(toks[k]).groups()
    how = rng.random()
    if how < 0.4:
        base = rng.choice(["bool", "int", "uint", "half", "float", "double"])
    elif how < 0.8:
        n = str(rng.randint(1, 4))
    else:
        m = str(rng.randint(1, 4)) if m is None else None
        n = n or str(rng.randint(1, 4))
    toks[k] = base + (n or "") + (f"x{m}" if m and n else "")
    return "".join(toks)


def replace_identifier(rng, text, other):
    """An identifier by another one of the same text (a variable by another variable, ...)."""
    toks = _tokens(text)
    idents = [k for k, t in enumerate(toks) if _IDENT.fullmatch(t)]
    if len(idents) < 2:
        return delete_tokens(rng, text, other)
    toks[rng.choice(idents)] = toks[rng.choice(idents)]
    return "".join(toks)


def move_line(rng, text, other):
    lines = text.splitlines(keepends=True)
    if len(lines) < 2:
        return swap_tokens(rng, text, other)
    line = lines.pop(rng.randrange(len(lines)))
    lines.insert(rng.randrange(len(lines) + 1), line)
    return "".join(lines)


def splice(rng, text, other):
    """A run of lines of another seed pasted in."""
    lines = other.splitlines(keepends=True) or [other]
    a = rng.randrange(len(lines))
    piece = "".join(lines[a:a + rng.randint(1, 12)])
    k = rng.randrange(len(text) + 1)
    return text[:k] + "\n" + piece + "\n" + text[k:]


MUTATIONS = [flip_bytes, delete_tokens, duplicate_tokens, swap_tokens, insert_item, truncate,
             insert_garbage, replace_number, replace_operator, replace_type, replace_identifier,
             move_line, splice]
# the mutations that keep a text close to valid come up more often: they reach the back end
WEIGHTS = [6, 6, 4, 5, 8, 3, 2, 10, 10, 10, 10, 4, 4]


def mutant(rng: random.Random, text: str, other: str) -> str:
    """`text` after one to four mutations."""
    for _ in range(1 if rng.random() < 0.65 else rng.randint(2, 4)):
        text = rng.choices(MUTATIONS, WEIGHTS)[0](rng, text, other)
    return text
