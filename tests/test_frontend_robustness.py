"""The front end never crashes, whatever it is given.

The promise: for ANY input (half-written files, garbage bytes, hostile nesting) the front end
reports diagnostics whose locations lie inside the input and never raises; and whatever it
accepts, it prints to text that parses to the same AST.

Two halves:

* a deterministic mutation fuzzer (seeded `random.Random`, so every run makes the same ~1,500
  inputs) over the demo effects, their headers and the syntax tests' sources: byte flips, token
  deletion, duplication and swaps, truncation, insertion of punctuation, keywords and directives;
* targeted hostile inputs (NUL bytes, line endings, BOMs, Latin-1, deep nesting of every kind,
  huge literals, unterminated things), and the minimal reproducers of the bugs the fuzzer found.
"""

from __future__ import annotations

import random
import re
import shutil
import traceback
import zlib
from pathlib import Path
from typing import Callable

import pytest

import test_syntax_accept
import test_syntax_reject
from fxc import cli
from fxc.diagnostics import Diagnostics, render_all
from fxc.pipeline import FrontEndResult, Options, parse_file, parse_source
from fxc.preprocess import preprocess
from fxc.source import SourceManager, decode
from fxc.syntax import ast as A
from fxc.syntax.parser import MAX_DEPTH
from fxc.syntax.printer import print_expr, print_unit
from fuzz.harness import diagnostic_problem, shrink
from fuzz.mutate import (delete_tokens, duplicate_tokens, flip_bytes, insert_garbage, insert_item, swap_tokens,
                         truncate)

ROOT = Path(__file__).resolve().parents[1]
EFFECTS_DIR = ROOT / "effects"
EFFECTS = sorted(EFFECTS_DIR.glob("*.fx"))
HEADERS = sorted((EFFECTS_DIR / "include").glob("*.fxh"))
ACCEPT_SOURCES = [src for _, src, _ in test_syntax_accept.CASES]
REJECT_SOURCES = [src for src, _ in test_syntax_reject.CASES]

# --------------------------------------------------------------------------- the property


def problem_of(run: Callable[[], FrontEndResult]) -> str | None:
    """What is wrong with one front-end run, or None when it kept every promise."""
    return checked_run(run)[1]


def checked_run(run: Callable[[], FrontEndResult]) -> tuple[FrontEndResult | None, str | None]:
    """The result of a front-end run and what is wrong with it (None when nothing is)."""
    try:
        r = run()
    except Exception:  # any exception escaping the front end is a bug
        return None, "raised:\n" + "".join(traceback.format_exc(limit=-6))
    return r, _problem(r)


def _problem(r: FrontEndResult) -> str | None:
    problem = diagnostic_problem(r)
    if problem is not None:
        return problem
    if not r.diags.has_errors and r.unit is None:
        return "no unit and no error"
    if not r.ok:
        return None
    try:
        printed = print_unit(r.unit)
        again = parse_source(printed, "printed.fx")
        if not again.ok:
            return f"printed text does not parse:\n{printed[:2000]}\n{render_all(again.diags)[:2000]}"
        if again.unit != r.unit:
            return f"printed text parses to another AST:\n{printed[:2000]}"
        hash(r.unit)
        repr(r.unit)
    except Exception:
        return "printing or comparing raised:\n" + "".join(traceback.format_exc(limit=-6))
    return None


def parse_in(directory: Path, name: str = "mutant.fx") -> Callable[[str], FrontEndResult]:
    """A runner that parses text as if it were the file `directory/name`."""
    path = str(directory / name)
    options = Options(include_dirs=[str(directory)])
    return lambda text: parse_source(text, path, options)


def assert_ok(text: str, runner: Callable[[str], FrontEndResult] | None = None) -> FrontEndResult:
    """The property for one input; returns the result for further checks."""
    runner = runner or (lambda t: parse_source(t, "t.fx"))
    result, problem = checked_run(lambda: runner(text))
    assert problem is None, f"input {text[:300]!r}:\n{problem}"
    return result


# --------------------------------------------------------------------------- mutations

# the fuzz package's mutations (tests/fuzz/mutate.py) that need no second input
MUTATIONS = [flip_bytes, delete_tokens, duplicate_tokens, swap_tokens, insert_item, truncate, insert_garbage]


def mutants(seed_text: str, count: int, seed: str) -> list[str]:
    """`count` mutants of one text: an even share of each mutation, then some of several at once,
    and truncations at evenly spread positions (the earliest ones are the interesting ones)."""
    rng = random.Random(zlib.crc32(seed.encode()))
    out = []
    spread = max(1, count // 6)
    for k in range(spread):
        out.append(seed_text[:len(seed_text) * k // spread + rng.randrange(3)])
    while len(out) < count:
        text = seed_text
        for _ in range(1 if rng.random() < 0.7 else rng.randint(2, 4)):
            text = rng.choice(MUTATIONS)(rng, text, text)
        out.append(text)
    return out


def fuzz(texts: list[str], runner: Callable[[str], FrontEndResult]) -> None:
    """Run the property on every text; fail with the smallest reproducers of what broke."""
    failures = []
    for text in texts:
        problem = problem_of(lambda: runner(text))
        if problem is not None:
            kind = problem.splitlines()[0][:60]
            small = shrink(text, lambda t: (problem_of(lambda: runner(t)) or "").startswith(kind))
            failures.append(f"input {small[:400]!r}:\n{problem_of(lambda: runner(small))}")
            if len(failures) >= 3:
                break
    assert not failures, "\n\n".join(failures)


@pytest.fixture(scope="module")
def effects_copy(tmp_path_factory) -> Path:
    """The demo effects in a scratch folder, so headers can be mutated in place."""
    target = tmp_path_factory.mktemp("effects")
    shutil.copytree(EFFECTS_DIR, target, dirs_exist_ok=True)
    return target


EFFECT_MUTANTS = 24
HEADER_MUTANTS = 30
ACCEPT_MUTANTS = 4
REJECT_MUTANTS = 5


@pytest.mark.parametrize("path", EFFECTS, ids=[p.name for p in EFFECTS])
def test_fuzz_effect(path, effects_copy):
    fuzz(mutants(path.read_text(), EFFECT_MUTANTS, path.name), parse_in(effects_copy, path.name))


@pytest.mark.parametrize("path", HEADERS, ids=[p.name for p in HEADERS])
def test_fuzz_header(path, effects_copy):
    """A mutated header, included by a demo effect."""
    header = effects_copy / "include" / path.name
    includer = next(e for e in EFFECTS if f"include/{path.name}" in e.read_text())

    def runner(text: str) -> FrontEndResult:
        header.write_text(text, encoding="utf-8")
        return parse_file(str(effects_copy / includer.name))

    try:
        fuzz(mutants(path.read_text(), HEADER_MUTANTS, path.name), runner)
    finally:
        shutil.copy(path, header)


def _chunks(items: list[str], n: int) -> list[list[str]]:
    return [items[k:k + n] for k in range(0, len(items), n)]


ACCEPT_CHUNKS = _chunks(ACCEPT_SOURCES, 20)
REJECT_CHUNKS = _chunks(REJECT_SOURCES, 15)


@pytest.mark.parametrize("chunk", range(len(ACCEPT_CHUNKS)))
def test_fuzz_accepted_syntax(chunk, effects_copy):
    texts = [m for k, src in enumerate(ACCEPT_CHUNKS[chunk])
             for m in mutants(src, ACCEPT_MUTANTS, f"accept{chunk}.{k}")]
    fuzz(texts, parse_in(effects_copy))


@pytest.mark.parametrize("chunk", range(len(REJECT_CHUNKS)))
def test_fuzz_rejected_syntax(chunk, effects_copy):
    texts = [m for k, src in enumerate(REJECT_CHUNKS[chunk])
             for m in mutants(src, REJECT_MUTANTS, f"reject{chunk}.{k}")]
    fuzz(texts, parse_in(effects_copy))


def test_fuzz_input_count():
    """The fuzzer's size, kept in view: about 1,500 inputs."""
    total = (len(EFFECTS) * EFFECT_MUTANTS + len(HEADERS) * HEADER_MUTANTS
             + len(ACCEPT_SOURCES) * ACCEPT_MUTANTS + len(REJECT_SOURCES) * REJECT_MUTANTS)
    assert 1200 <= total <= 1800, total


def test_mutants_are_deterministic():
    src = EFFECTS[0].read_text()
    assert mutants(src, 12, "x") == mutants(src, 12, "x")
    assert mutants(src, 12, "x") != mutants(src, 12, "y")


# --------------------------------------------------------------------------- helpers for targeted tests


def diags_of(text: str, name: str = "t.fx") -> list[tuple[str, int, int, str]]:
    """(code, line, col, message) of each diagnostic, checking the property on the way."""
    r = assert_ok(text, lambda t: parse_source(t, name))
    out = []
    for d in r.diags:
        _, line, col = d.span.location() if d.span else ("", 0, 0)
        out.append((d.code, line, col, d.message))
    return out


def codes_of(text: str) -> list[str]:
    return [d[0] for d in diags_of(text)]


# --------------------------------------------------------------------------- bytes and line endings


def test_nul_bytes():
    assert diags_of("float x\0 = 1;") == [("syntax", 1, 8, "unexpected character '\\x00'")]
    assert diags_of("// a \0 comment\n/* \0 */ float x;") == []
    assert codes_of('string s = "a\0b";') == []
    assert codes_of("\0" * 50) == ["syntax"] * 50


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"], ids=["lf", "crlf", "cr"])
def test_line_endings_give_right_positions(newline):
    text = newline.join(["float a;", "/* two", "lines */ float b;", "", "float c = ;"])
    assert diags_of(text) == [("syntax", 5, 11, "unexpected ';', expected an expression or '{'")]
    text = newline.join(["float a = 1", "float b;"])
    assert diags_of(text) == [("syntax", 1, 12, "expected ';'")]
    text = newline.join(["#define X(a) a + 1", "float y = X(", "1) ;", "float z = 1 @;"])
    assert diags_of(text) == [("syntax", 4, 13, "unexpected character '@'")]


def test_mixed_line_endings():
    assert diags_of("float a;\r\r\nfloat b;\n\rfloat c = ;") == [
        ("syntax", 5, 11, "unexpected ';', expected an expression or '{'")]


def test_utf8_bom():
    text = decode(b"\xef\xbb\xbffloat y = ;")
    assert diags_of(text) == [("syntax", 1, 11, "unexpected ';', expected an expression or '{'")]


def test_bom_in_source_text_is_not_a_character():
    """Regression: text with a BOM given as a string (not through `decode`) reported an
    "unexpected character '\\xfeff'" at 1:1."""
    assert diags_of("\ufefffloat y;") == []
    assert diags_of("\ufefffloat y = ;") == [("syntax", 1, 11, "unexpected ';', expected an expression or '{'")]
    assert codes_of("float y;\ufeff") == ["syntax"]  # elsewhere it is a stray character


def test_bom_in_files(tmp_path):
    (tmp_path / "h.fxh").write_bytes(b"\xef\xbb\xbffloat h;\r\n")
    (tmp_path / "m.fx").write_bytes(b"\xef\xbb\xbf#include \"h.fxh\"\r\nfloat m = ;\r\n")
    r = parse_file(str(tmp_path / "m.fx"))
    assert [(d.span.location()[1:], d.message) for d in r.diags] == [
        ((2, 11), "unexpected ';', expected an expression or '{'")]


def test_latin1_in_comments():
    text = decode(b"// caf\xe9 \xb5 \xff\n/* na\xefve */ float y = ;")
    assert "caf\xe9" in text
    assert diags_of(text) == [("syntax", 2, 23, "unexpected ';', expected an expression or '{'")]
    assert diags_of(decode(b"float x; // \xe9\nfloat z;")) == []


def test_latin1_outside_comments_is_a_diagnostic():
    assert diags_of(decode(b"float x = 1 \xe9;")) == [("syntax", 1, 13, "unexpected character '\xe9'")]


def test_file_of_only_hashes():
    assert diags_of("#") == []
    assert diags_of("#\n#\n#") == []
    assert diags_of("# // comment") == []
    assert codes_of("##") == ["syntax"]
    assert codes_of("#" * 100) == ["syntax"] * 50  # `##` tokens: not a directive


def test_empty_and_blank_inputs():
    for text in ["", " ", "\n\n", "\r", "// only a comment", "/* */", "\t\f\v"]:
        assert diags_of(text) == []


# --------------------------------------------------------------------------- unterminated things


def test_unterminated_string():
    assert diags_of('string s = "abc') == [
        ("syntax", 1, 12, "missing terminating '\"' character"),
        ("syntax", 1, 16, "unexpected end of file, expected an expression or '{'")]
    assert codes_of('string s = "abc\nfloat x;')[0] == "syntax"


def test_unterminated_char():
    assert diags_of("float x = 'a;") == [
        ("syntax", 1, 11, "missing terminating ' character"),
        ("syntax", 1, 14, "unexpected end of file, expected an expression or '{'")]


def test_unterminated_comment():
    assert diags_of("float x; /* abc") == [("pp-unterminated-comment", 1, 10, "unterminated comment")]
    assert diags_of("float x;\r\n/*") == [("pp-unterminated-comment", 2, 1, "unterminated comment")]


def test_unterminated_constructs():
    for text in ["float4 f(", "float4 f() {", "technique T { pass P { VertexShader = compile",
                 "struct S {", "float x = {1, 2", "float a[", "cbuffer B {", "#if 1", "#define F(",
                 "#define F(x) x\nF(", 'string s = "', "float x <", "sampler s = sampler_state {"]:
        assert diags_of(text), text


# --------------------------------------------------------------------------- deep nesting

N = 10_000


@pytest.mark.parametrize("open_,close", [("(", ")"), ("{", "}"), ("[", "]")])
def test_ten_thousand_nested_brackets(open_, close):
    for text in ["float x = " + open_ * N + "1" + close * N + ";",
                 "void f() " + open_ * N + close * N,
                 open_ * N]:
        assert codes_of(text) == ["too-deep"]


def test_ten_thousand_nested_ifs():
    assert diags_of("#if 1\n" * N + "float x;\n" + "#endif\n" * N) == []
    assert codes_of("#if 1\n" * N) == ["pp-unterminated-if"]
    assert codes_of("#if 0\n" * N + "#endif\n" * (N + 1)) == ["pp-unmatched-conditional"]


def test_ten_thousand_nested_includes(tmp_path):
    for k in range(N):
        (tmp_path / f"h{k}.fxh").write_text(f'#include "h{k + 1}.fxh"\n')
    (tmp_path / f"h{N}.fxh").write_text("float deepest;\n")
    (tmp_path / "m.fx").write_text('#include "h0.fxh"\nfloat m;\n')
    r = parse_file(str(tmp_path / "m.fx"))
    assert [d.code for d in r.diags] == ["pp-include-depth"]
    assert problem_of(lambda: parse_file(str(tmp_path / "m.fx"))) is None


def test_self_include(tmp_path):
    (tmp_path / "m.fx").write_text('#include "m.fx"\nfloat m;\n')
    assert problem_of(lambda: parse_file(str(tmp_path / "m.fx"))) is None
    assert [d.code for d in parse_file(str(tmp_path / "m.fx")).diags] == ["pp-include-cycle"]


def test_include_bomb(tmp_path):
    """Regression: headers that each include the one before twice (2**40 inclusions) ran for
    ever, with memory growing and no diagnostic."""
    (tmp_path / "h0.fxh").write_text("float a;\n")
    for k in range(1, 41):
        (tmp_path / f"h{k}.fxh").write_text(f'#include "h{k - 1}.fxh"\n#include "h{k - 1}.fxh"\n')
    (tmp_path / "m.fx").write_text('#include "h40.fxh"\n')
    result, problem = checked_run(lambda: parse_file(str(tmp_path / "m.fx")))
    assert problem is None, problem
    assert [d.code for d in result.diags] == ["pp-include-limit"]
    assert result.diags.items[0].message == "too many files included (more than 10000)"


def test_guarded_reincludes_do_not_count(tmp_path):
    (tmp_path / "g.fxh").write_text("#ifndef G\n#define G\nfloat g;\n#endif\n")
    (tmp_path / "o.fxh").write_text("#pragma once\nfloat o;\n")
    (tmp_path / "m.fx").write_text('#include "g.fxh"\n#include "o.fxh"\n' * 6000)
    assert parse_file(str(tmp_path / "m.fx")).ok


def test_output_size_is_bounded():
    sources, diags = SourceManager(), Diagnostics()
    text = "a b c d e f g h i j\n" * 200  # ten tokens a line: line 101 passes 1000
    preprocess(sources.add("m.fx", text), sources, diags, max_output_tokens=1000)
    assert [(d.code, d.span.location()[1], d.message) for d in diags] == [
        ("pp-output-too-large", 101, "preprocessed output too large (more than 1000 tokens)")]


def test_hundred_thousand_term_sum():
    """Too deep for later stages' recursive walks: a clear diagnostic at the limit, no crash."""
    text = "float x = " + "+".join(["a"] * 100_000) + ";"
    assert diags_of(text) == [
        ("too-deep", 1, 11, f"expression nested more than {MAX_DEPTH} levels deep")]


def test_five_thousand_deep_unary_chain():
    assert codes_of("float x = " + "-(" * 5000 + "a" + ")" * 5000 + ";") == ["too-deep"]
    for op in ["-", "!", "~", "++", "- "]:
        assert codes_of("float x = " + op * 5000 + "a;") == ["too-deep"], op


# Chains the depth limit bounds (one AST level per repetition) ...
CHAINS = {
    "sum": lambda n: "float x = " + "+".join(["a"] * n) + ";",
    "negation": lambda n: "float x = " + "- " * n + "a;",
    "not": lambda n: "float x = " + "!" * n + "a;",
    "cast": lambda n: "float x = " + "(float)" * n + "a;",
    "member": lambda n: "float x = a" + ".x" * n + ";",
    "call": lambda n: "float x = f" + "()" * n + ";",
    "index": lambda n: "float x = a" + "[0]" * n + ";",
    "postfix": lambda n: "void f() { a" + "++" * n + "; }",
    "conditional": lambda n: "float x = " + "a ? b : " * n + "c;",
    "assignment": lambda n: "void f() { " + "a = " * n + "b; }",
    "if": lambda n: "void f() { " + "if (a) " * n + "; }",
    "else_if": lambda n: "void f() { if (a) ; " + "else if (a) ; " * n + "}",
    "for": lambda n: "void f() { " + "for (;;) " * n + "; }",
    "while": lambda n: "void f() { " + "while (1) " * n + "; }",
    "do": lambda n: "void f() { " + "do " * n + ";" + " while (1);" * n + " }",
    "template": lambda n: "float" + "<float" * n + ">" * n + " x;",
}
# ... and nestings of brackets, near both limits.
BRACKETED = {
    "parenthesised": "float x = " + "a * (" * 250 + "b" + ")" * 250 + ";",
    "negated_parentheses": "float x = " + "-(" * 250 + "a" + ")" * 250 + ";",
    "call_nest": "float x = " + "f(" * 250 + "a" + ")" * 250 + ";",
    "init_list": "float x = " + "{" * 250 + "a" + "}" * 250 + ";",
    "index_nest": "float x = " + "a[" * 250 + "a" + "]" * 250 + ";",
    "blocks": "void f() " + "{" * 250 + "}" * 250,
    "cast_dims": "float x = " + "(float[" * 120 + "1" + "])a" * 120 + ";",
}


def _prints_compares_hashes(text: str) -> None:
    r = assert_ok(text)  # the fuzzer's property: print, parse again, compare
    assert r.ok, render_all(r.diags)
    again = parse_source(print_unit(r.unit), "printed.fx").unit
    assert again == r.unit and not again != r.unit
    assert hash(again) == hash(r.unit)
    assert repr(again) == repr(r.unit)
    assert sum(1 for _ in A.walk(r.unit)) > MAX_DEPTH - 20


@pytest.mark.parametrize("name", CHAINS)
def test_deep_chains_inside_the_limit_print_compare_and_hash(name):
    """Regression: chains of operators or statements as deep as the parser allows printed and
    compared recursively (RecursionError a little deeper, or deeper in the caller's stack)."""
    _prints_compares_hashes(CHAINS[name](MAX_DEPTH - 10))


@pytest.mark.parametrize("name", CHAINS)
def test_deep_chains_beyond_the_limit_are_one_diagnostic(name):
    assert codes_of(CHAINS[name](MAX_DEPTH + 10)) == ["too-deep"]


@pytest.mark.parametrize("name", BRACKETED)
def test_bracket_nesting_at_the_limit_prints_compares_and_hashes(name):
    """Regression: 200 nested initialiser lists, 250 nested calls or blocks were accepted
    (inside the bracket limit) but made the printer and `==` raise RecursionError."""
    _prints_compares_hashes(BRACKETED[name])


def test_depth_limit_boundary():
    n = MAX_DEPTH - 3  # VarDecl, Declarator, n Unary, Name: MAX_DEPTH levels
    assert codes_of(CHAINS["negation"](n)) == []
    assert diags_of(CHAINS["negation"](n + 1)) == [  # reported at the Unary at the limit
        ("too-deep", 1, 11 + 2 * n, f"expression nested more than {MAX_DEPTH} levels deep")]
    assert diags_of(CHAINS["if"](2000))[0][3] == f"statements nested more than {MAX_DEPTH} levels deep"
    assert diags_of(CHAINS["template"](2000))[0][3] == f"type nested more than {MAX_DEPTH} levels deep"


def test_front_end_code_works_on_trees_of_any_depth():
    """The bound is for later stages: the AST's ==, hash, repr and the printer need no stack."""
    n = 50_000
    deep, other = A.Name("a"), A.Name("a")
    for _ in range(n):
        deep, other = A.Binary("+", deep, A.Name("b")), A.Binary("+", other, A.Name("b"))
    assert deep == other and hash(deep) == hash(other)
    assert deep != A.Binary("+", deep.left, A.Name("c"))
    assert repr(deep).count("Binary(") == n
    assert print_expr(deep) == "a" + " + b" * n
    wrapped = A.Name("x")
    for _ in range(n):
        wrapped = A.Unary("-", A.Unary("!", wrapped))
    assert print_expr(wrapped) == "-!" * n + "x"
    assert A.node_deeper_than(wrapped, n) is not None and A.node_deeper_than(wrapped, 2 * n + 1) is None


def test_printing_adds_no_brackets():
    """Regression: `- -a` printed as `-(-a)`, so 40 negations inside 230 parentheses (fine for
    the bracket limit) printed as 270 nested brackets, which the parser refused."""
    text = "float x = " + "(" * 230 + "- " * 40 + "a" + ")" * 230 + ";"
    assert codes_of(text) == []
    assert "(" not in print_unit(parse_source(text).unit)


def test_unary_printing_keeps_tokens_apart():
    r = assert_ok("float x = - -a + -(+b) + !!c + - --d + + ++e + -+f + ~-g + ++((float)h) + -(-(-i));")
    assert print_unit(r.unit) == (
        "float x = - -a + -+b + !!c + - --d + + ++e + -+f + ~-g + ++((float)h) + - - -i;\n")


def test_iterative_equality_hash_and_repr_match_the_dataclass_ones():
    assert A.Name("x") == A.Name("x", span=None) and A.Name("x") != A.Name("y")
    assert A.IntLit(1, "1") != A.FloatLit(1.0, "1")
    assert A.Name("x") != "x" and (A.Name("x") == "x") is False
    assert hash(A.Name("x")) == hash(A.Name("x"))
    assert repr(A.Unary("-", A.Name("x"))) == "Unary(op='-', operand=Name(id='x'))"
    assert repr(A.Call(A.Name("f"), (A.Name("a"),))) == "Call(callee=Name(id='f'), args=(Name(id='a'),))"
    assert repr(A.Call(A.Name("f"), ())) == "Call(callee=Name(id='f'), args=())"
    assert {A.Name("x"): 1}[A.Name("x")] == 1


def test_depth_limit_reports_each_declaration_and_keeps_going():
    deep = "+".join(["a"] * (MAX_DEPTH + 5))
    text = f"float x = {deep};\nfloat y = ;\nfloat z = {deep};"
    assert [c for c, *_ in diags_of(text)] == ["too-deep", "syntax", "too-deep"]


def test_deep_macro_expansion():
    text = "#define A a + a + a + a + a + a + a + a + a + a\n#define B A + A + A + A + A + A + A + A + A + A\n"
    text += "#define C B + B + B + B + B + B + B + B + B + B\nfloat x = C + C;"
    assert codes_of(text) == ["too-deep"]
    assert diags_of(text)[0][1:3] == (4, 11)


# --------------------------------------------------------------------------- literals and directives


def test_huge_integer_literal():
    """Regression: a literal of more than 4,300 decimal digits raised ValueError from int()."""
    assert diags_of("float x = " + "9" * 5000 + ";") == [
        ("bad-number", 1, 11, "integer literal is too large")]
    assert codes_of("float x = 99999999999999999999999;") == ["bad-number"]
    assert codes_of("float x = 18446744073709551616;") == ["bad-number"]
    assert codes_of("float x = 18446744073709551615;") == []
    assert codes_of("float x = 0x" + "F" * 5000 + ";") == ["bad-number"]
    assert codes_of("float x = " + "9" * 5000 + ".0;") == []


def test_huge_integer_in_if():
    """Regression: `#if` with a 5,000-digit number raised ValueError."""
    assert diags_of("#if " + "9" * 5000 + "\n#endif") == [
        ("pp-if-expression", 1, 5, f"integer constant '{'9' * 5000}' is too large")]
    assert codes_of("#if 18446744073709551616\n#endif") == ["pp-if-expression"]


def test_huge_line_number():
    """Regression: `#line` with a 5,000-digit number raised ValueError."""
    assert diags_of("#line " + "9" * 5000 + "\nfloat x;") == [
        ("pp-bad-directive", 1, 7, "#line number out of range")]
    assert codes_of("#line 2147483648\nfloat x;") == ["pp-bad-directive"]
    assert diags_of("#line 2147483647\nfloat x = ;")[0][1] == 2147483647


def test_line_zero():
    """Regression: `#line 0` made the next line's diagnostics say line 0 (found by the fuzzer)."""
    assert diags_of("#line 0\nfloat x = @;") == [
        ("pp-bad-directive", 1, 7, "#line directive requires a positive integer argument")]
    assert diags_of("#line 00\n") == [
        ("pp-bad-directive", 1, 7, "#line directive requires a positive integer argument")]
    assert diags_of("#line 010\nfloat x = 1 @;") == [("syntax", 10, 13, "unexpected character '@'")]


def test_void_params_error_during_recovery():
    """Regression: a `(float)` parameter list before a later syntax error raised the parser's
    internal _SyntaxIssue out of parse_source."""
    assert diags_of("float f(float); }") == [
        ("syntax", 1, 9, "expected a parameter name after 'float'"),
        ("syntax", 1, 17, "unexpected '}', expected a declaration or a technique")]


def test_stringized_backslash():
    """Regression: `#x` of a lone backslash made the string token `"\\"`, which the printer
    wrote back as an unterminated literal (the round trip failed)."""
    assert codes_of('#define S(x) #x\nstring s = S(\\);') == ["pp-stringize"]
    assert codes_of('#define S(x) #x\nstring s = S("a\\\\");') == []


# --------------------------------------------------------------------------- the command


def test_fxc_check_on_garbage(tmp_path, capsys):
    rng = random.Random(7)
    path = tmp_path / "garbage.fx"
    path.write_bytes(bytes(rng.randrange(256) for _ in range(4000)))
    assert cli.main(["check", str(path)]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal error" not in err
    assert re.search(re.escape(str(path)) + r":\d+:\d+: error: ", err)


def test_fxc_check_on_deep_input(tmp_path, capsys):
    path = tmp_path / "deep.fx"
    path.write_text("float x = " + "+".join(["a"] * 20000) + ";\nfloat y = ;")
    assert cli.main(["check", str(path)]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert f"{path}:1:11: error: expression nested more than {MAX_DEPTH} levels deep [too-deep]" in err
    assert f"{path}:2:11: error: unexpected ';'" in err
    assert "internal error" not in err


def test_fxc_check_at_the_depth_limit(tmp_path, capsys):
    """What the front end accepts, however deep, the whole `fxc check` survives."""
    path = tmp_path / "deep.fx"
    for name, make in CHAINS.items():
        path.write_text(make(MAX_DEPTH - 4))
        assert parse_file(str(path)).ok, name
        assert cli.main(["check", str(path)]) in (cli.EXIT_OK, cli.EXIT_ERRORS), name
        assert "internal error" not in capsys.readouterr().err, name


def test_too_many_errors():
    """Regression: the 201st error raised FatalError, and reporting "too many errors" raised it
    again out of the front end (`fxc check` on random bytes said "internal error")."""
    r = assert_ok("\0" * 300)
    assert [d.code for d in r.diags] == ["syntax"] * 201 + ["too-many-errors"]
    assert r.diags.items[-1].message == "too many errors (more than 200)"
    assert codes_of("#error x\n" * 250) == ["pp-error-directive"] * 201 + ["too-many-errors"]
