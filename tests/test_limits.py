"""Limits and broken inputs through the whole compiler (issue 8).

* Nesting 10,000 deep of every kind (parentheses, blocks, initialiser braces, brackets, statements,
  operators, `#if`, `#if` expressions, macro arguments, `#include` chains of 10,000 files, a file
  including itself, typedef / struct / call chains) ends in a diagnostic or compiles; never a
  RecursionError, never an internal error of `fxc check` (exit status 3).  What the parser accepts
  just inside its depth limit compiles to shaders glslang accepts, even when the caller's stack is
  already deep.
* Exponential macro expansion and include bombs are bounded; so is the size of a file read (a
  10 MB input compiles in about proportional time: bench/large_input.py).
* Encodings: UTF-8 with or without BOM, Latin-1 / cp1252 bytes in comments, NUL bytes, CRLF and
  lone CR line endings; the positions of diagnostics (from the preprocessor, the parser and the
  checker) stay exact, as do the source line and caret printed under them.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fxc import cli
from fxc.diagnostics import render
from fxc.pipeline import check_file, check_source, compile_source
from fxc.source import MAX_FILE_BYTES
from fxc.syntax.parser import MAX_DEPTH

ROOT = Path(__file__).resolve().parents[1]
N = 10_000
VS_PS = ("\nfloat4 VS(float4 p : POSITION) : POSITION { return p; }\n"
         "float4 PS() : COLOR { return %s; }\n"
         "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n")

# name -> (source, the diagnostic codes it ends with; [] when it compiles)
DEEP = {
    "parentheses": ("static float x = " + "(" * N + "1" + ")" * N + ";" + VS_PS % "x", ["too-deep"]),
    "blocks": ("void f() " + "{" * N + "}" * N + VS_PS % "1", ["too-deep"]),
    "initialiser_braces": ("static float x = " + "{" * N + "1" + "}" * N + ";" + VS_PS % "x", ["too-deep"]),
    "brackets": ("static float a[2]; static float x = a" + "[a" * N + "[0" + "]" * (N + 1) + ";" + VS_PS % "x",
                 ["too-deep"]),
    "calls": ("float f(float v) { return v; } static float x = " + "f(" * N + "1" + ")" * N + ";" + VS_PS % "x",
              ["too-deep"]),
    "if_statements": ("void f() { " + "if (true) " * N + "; }" + VS_PS % "1", ["too-deep"]),
    "for_statements": ("void f() { " + "for (;;) " * N + "; }" + VS_PS % "1", ["too-deep"]),
    "else_if_chain": ("float g; float f() { if (g) return 0; " + "else if (g) return 1; " * N + "return 2; }" + VS_PS % "1",
                      ["too-deep"]),
    "unary_minus": ("static float x = " + "- " * N + "1;" + VS_PS % "x", ["too-deep"]),
    "casts": ("static float x = " + "(float)" * N + "1;" + VS_PS % "x", ["too-deep"]),
    "member_chain": ("static float4 v; static float x = v" + ".x" * N + ";" + VS_PS % "x", ["too-deep"]),
    "sum": ("static float x = " + "+".join(["1"] * N) + ";" + VS_PS % "x", ["too-deep"]),
    "template_args": ("vector" + "<vector" * N + ">" * N + " x;" + VS_PS % "1", ["too-deep"]),
    "if_directives": ("#if 1\n" * N + VS_PS % "1" + "#endif\n" * N, []),
    "if_directives_unterminated": ("#if 1\n" * N + VS_PS % "1", ["pp-unterminated-if"]),
    "if_expression": ("#if " + "(" * N + "1" + ")" * N + "\n#endif\n" + VS_PS % "1", ["pp-if-expression"]),
    "macro_arguments": ("#define F(x) x\nstatic float x = " + "F(" * N + "1" + ")" * N + ";" + VS_PS % "x",
                        ["pp-macro-args"]),
    "macro_chain": ("#define A0 1\n" + "".join(f"#define A{k + 1} A{k}\n" for k in range(N)) + VS_PS % f"A{N}", []),
    "typedef_chain": ("typedef float T0;\n" + "".join(f"typedef T{k} T{k + 1};\n" for k in range(N))
                      + f"T{N} g;" + VS_PS % "g", []),
    "struct_chain": ("struct S0 { float x; };\n" + "".join(f"struct S{k + 1} {{ S{k} s; }};\n" for k in range(N))
                     + f"S{N} g;" + VS_PS % "1", []),
    "array_dimensions": ("float a" + "[1]" * N + ";" + VS_PS % "1", []),
    "exponential_macros": ("#define A0 x\n" + "".join(f"#define A{i} A{i - 1} A{i - 1}\n" for i in range(1, 41))
                           + "A40\n" + VS_PS % "1", ["pp-expansion-too-large"]),
}


def codes(result) -> list[str]:
    return [d.code for d in result.diags]


@pytest.mark.parametrize("name", DEEP)
def test_ten_thousand_deep(name):
    text, expected = DEEP[name]
    r = compile_source(text, "deep.fx", "glsl330")   # every stage, as `fxc check` runs them
    assert codes(r) == expected, [d.message for d in r.diags][:3]
    assert r.ok == (expected == [])
    for d in r.diags:
        assert d.span is not None and d.span.location()[1] >= 1


def test_call_chain_of_ten_thousand_functions():
    text = "float f0() { return 1; }\n" + "".join(f"float f{k + 1}() {{ return f{k}(); }}\n" for k in range(N))
    r = compile_source(text + VS_PS % f"f{N}()", "deep.fx", "glsl330")
    assert r.ok, [d.message for d in r.diags][:3]
    assert r.passes[0].sources["ps"].count("float f") == N + 1


def test_deep_inputs_through_fxc_check(tmp_path):
    """One `fxc check` process over every deep input: exit status 1 (errors in the input), each
    error printed with its place, nothing internal."""
    paths = []
    for name, (text, expected) in DEEP.items():
        if expected:
            path = tmp_path / f"{name}.fx"
            path.write_text(text)
            paths.append(path)
    r = subprocess.run([sys.executable, "-m", "fxc", "check", *map(str, paths)], capture_output=True, text=True,
                       timeout=600, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert r.returncode == cli.EXIT_ERRORS, r.stderr[-3000:]
    for bad in ("internal error", "Traceback", "RecursionError"):
        assert bad not in r.stderr
    for path in paths:
        assert f"{path}:" in r.stderr, path.name


def test_include_chain_of_ten_thousand_files(tmp_path, capsys):
    for k in range(N):
        (tmp_path / f"h{k}.fxh").write_text(f'#include "h{k + 1}.fxh"\n')
    (tmp_path / f"h{N}.fxh").write_text("float deepest;\n")
    main = tmp_path / "m.fx"
    main.write_text('#include "h0.fxh"\n' + VS_PS % "1")
    assert cli.main(["check", str(main)]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert f"{tmp_path / 'h199.fxh'}:1:1: error: #include nested too deeply (more than 200 levels) [pp-include-depth]" in err
    assert "internal error" not in err


def test_self_include_and_mutual_includes(tmp_path, capsys):
    (tmp_path / "m.fx").write_text('#include "m.fx"\n' + VS_PS % "1")
    (tmp_path / "a.fx").write_text('#include "b.fxh"\n' + VS_PS % "1")
    (tmp_path / "b.fxh").write_text('#include "a.fx"\n')
    assert cli.main(["check", str(tmp_path / "m.fx"), str(tmp_path / "a.fx")]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert f"{tmp_path / 'm.fx'}:1:1: error: #include cycle: m.fx includes itself [pp-include-cycle]" in err
    assert "a.fx includes itself through b.fxh [pp-include-cycle]" in err


def test_include_bomb_through_fxc_check(tmp_path, capsys):
    (tmp_path / "h0.fxh").write_text("float a;\n")
    for k in range(1, 41):
        (tmp_path / f"h{k}.fxh").write_text(f'#include "h{k - 1}.fxh"\n#include "h{k - 1}.fxh"\n')
    (tmp_path / "m.fx").write_text('#include "h40.fxh"\n')
    assert cli.main(["check", str(tmp_path / "m.fx")]) == cli.EXIT_ERRORS
    assert "too many files included (more than 10000) [pp-include-limit]" in capsys.readouterr().err


# Chains and nestings the parser accepts, just inside its limit: every later stage must cope
AT_THE_LIMIT = {
    "blocks": "void f() " + "{" * (MAX_DEPTH - 6) + "}" * (MAX_DEPTH - 6) + VS_PS.replace("return %s;", "f(); return 1;"),
    "if_chain": "static float g = 1; void f() { " + "if (g) " * (MAX_DEPTH - 10) + "g += 1; }"
                + VS_PS.replace("return %s;", "f(); return g;"),
    "for_chain": "static float g = 1; void f() { " + "for (int i = 0; i < 2; i++) " * (MAX_DEPTH - 12) + "g += 1; }"
                 + VS_PS.replace("return %s;", "f(); return g;"),
    "else_if": "float g; float f() { if (g) return 0; " + "else if (g) return 1; " * (MAX_DEPTH - 10) + "return 2; }"
               + VS_PS % "f()",
    "sum": "float a; static float x = " + "+".join(["a"] * (MAX_DEPTH - 10)) + ";" + VS_PS % "x",
    "parentheses": "float a; static float x = " + "a * (" * 240 + "a" + ")" * 240 + ";" + VS_PS % "x",
    "calls": "float f(float v) { return v; } float a; static float x = " + "f(" * 240 + "a" + ")" * 240 + ";" + VS_PS % "x",
    "conditional": "float a; static float x = " + "a ? a : " * (MAX_DEPTH - 10) + "a;" + VS_PS % "x",
    "negation": "float a; static float x = " + "- " * (MAX_DEPTH - 10) + "a;" + VS_PS % "x",
}


def _nested(depth: int, fn):
    return fn() if depth == 0 else _nested(depth - 1, fn)


@pytest.mark.parametrize("caller_frames", [0, 400], ids=["shallow", "deep-caller"])
@pytest.mark.parametrize("name", AT_THE_LIMIT)
def test_at_the_depth_limit_every_stage_copes(name, caller_frames):
    """Regression: 250 nested blocks (accepted by the parser) made the checker raise
    RecursionError: `fxc check` said "internal error"."""
    from fuzz.harness import Validator

    r = _nested(caller_frames, lambda: compile_source(AT_THE_LIMIT[name], "deep.fx", "glsl330"))
    assert r.ok, [d.message for d in r.diags][:3]
    if caller_frames == 0:
        validator = Validator()
        for cp in r.passes:
            for stage, source in cp.sources.items():
                ok, log, _ = validator.check(source, stage)
                assert ok, log[:2000]


def test_recursion_limit_is_restored():
    before = sys.getrecursionlimit()
    compile_source(AT_THE_LIMIT["blocks"], "deep.fx", "glsl330")
    assert sys.getrecursionlimit() == before


# --------------------------------------------------------------------------- sizes


def test_a_file_over_the_size_limit_is_refused_unread(tmp_path, capsys):
    huge = tmp_path / "huge.fx"
    with open(huge, "wb") as fh:
        fh.truncate(MAX_FILE_BYTES + 1)   # sparse: nothing is written
    assert cli.main(["check", str(huge)]) == cli.EXIT_USAGE
    assert f"fxc: error: cannot read '{huge}': file too large ({MAX_FILE_BYTES + 1} bytes; fxc reads effects " \
           "of at most 64 MiB)" in capsys.readouterr().err
    (tmp_path / "m.fx").write_text('\n  #include "huge.fx"\n')
    assert cli.main(["check", str(tmp_path / "m.fx")]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert f"{tmp_path / 'm.fx'}:2:12: error: cannot open include file \"huge.fx\": file too large" in err


@pytest.mark.parametrize("decl", ["float a[2147483647] = (float[2147483647])0;", "float4 a[65536][65536] = 0.5;",
                                  "S a[100000] = (S[100000])0;"])
def test_a_huge_array_type_is_a_diagnostic_not_a_hang(decl):
    """A value of a 2^31-element array (a cast of 0, a splat) was built element by element."""
    r = check_source(f"struct S {{ float x, y; }};\nfloat4 PS() : COLOR {{ {decl} return 1; }}\n"
                     "float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
                     "technique T { pass { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }",
                     "t.fx")
    assert [d.code for d in r.diags] == ["array-size"]


# --------------------------------------------------------------------------- encodings and positions


def positions(tmp_path, data: bytes, name: str = "e.fx", **files: bytes) -> list[tuple[str, int, int]]:
    """(code, line, column) of each diagnostic of `fxc check`'s compile of the file `data`."""
    for other, content in files.items():
        (tmp_path / other.replace("_", ".")).write_bytes(content)
    path = tmp_path / name
    path.write_bytes(data)
    r = check_file(str(path))
    return [(d.code, *d.span.location()[1:]) for d in r.diags]


# an undeclared identifier in a function: a checker diagnostic, after preprocessing and parsing
UNDECLARED = b"float4 f() { return zz; }"     # zz at column 21


@pytest.mark.parametrize("newline", [b"\n", b"\r\n", b"\r"], ids=["lf", "crlf", "cr"])
def test_checker_positions_with_every_line_ending(tmp_path, newline):
    data = newline.join([b"// one", b"float a;", b"/* two", b"   lines */", b"", b"  " + UNDECLARED])
    assert positions(tmp_path, data) == [("undeclared", 6, 23)]
    mixed = b"float a;\r\n\r\nfloat b;\n\r" + UNDECLARED   # \r\n, \r\n, \n, \r: four breaks
    assert positions(tmp_path, mixed) == [("undeclared", 5, 21)]


@pytest.mark.parametrize("bom", [b"", b"\xef\xbb\xbf"], ids=["no-bom", "bom"])
def test_utf8_with_and_without_bom(tmp_path, bom):
    data = bom + "/* caf\u00e9 \u2014 \U0001f600 */ ".encode() + UNDECLARED + b"\n" + "// \u00fc\n".encode() + \
        b"\t" + UNDECLARED.replace(b"f()", b"g()")
    # columns count characters (a BOM is none): the comment and its space are 15
    assert positions(tmp_path, data) == [("undeclared", 1, 36), ("undeclared", 3, 22)]


def test_latin1_and_cp1252_bytes_in_comments(tmp_path):
    data = b"// caf\xe9 na\xefve \x93quoted\x94 \x80 \xff\r\n/* \xb5\xb0\xe9 */ " + UNDECLARED
    assert positions(tmp_path, data) == [("undeclared", 2, 31)]
    # a BOM and then Latin-1: still one character per byte after the BOM
    assert positions(tmp_path, b"\xef\xbb\xbf// \xe9\n" + UNDECLARED) == [("undeclared", 2, 21)]


def test_latin1_in_code_is_a_diagnostic_at_its_place(tmp_path):
    assert positions(tmp_path, b"// \xe9\nfloat x = 1 \xe9;") == [("syntax", 2, 13)]


def test_nul_bytes(tmp_path):
    data = b"// a \x00 comment\n/* \x00 */ string s = \"a\x00b\";\n" + UNDECLARED
    assert positions(tmp_path, data) == [("undeclared", 3, 21)]
    assert positions(tmp_path, b"float a;\n  float b\x00;") == [("syntax", 2, 10)]


def test_positions_in_an_included_file_of_another_encoding(tmp_path):
    header = b"// \xe9t\xe9\r\n\r\nfloat4 g() { return yy; }\r\n"          # Latin-1, CRLF
    main = "\ufeff// \u00e9\n#include \"h.fxh\"\n".encode() + UNDECLARED     # UTF-8 with a BOM
    got = positions(tmp_path, main, h_fxh=header)
    assert got == [("undeclared", 3, 21), ("undeclared", 3, 21)]
    r = check_file(str(tmp_path / "e.fx"))
    assert [Path(d.span.location()[0]).name for d in r.diags] == ["h.fxh", "e.fx"]


def test_positions_after_line_splices_and_line_directives(tmp_path):
    data = b"#define F(x) \\\r\n  (x + \\\n   1)\r\nfloat a = F(2);\n#line 40\n" + UNDECLARED
    assert positions(tmp_path, data) == [("undeclared", 40, 21)]


def test_rendered_line_and_caret_with_crlf_cr_tabs_and_wide_characters(tmp_path):
    for newline in (b"\r\n", b"\r"):
        path = tmp_path / "r.fx"
        path.write_bytes(b"float a;" + newline + "\t/* \u00e9 */ float4 f() { return zz; }".encode() + newline)
        [d] = check_file(str(path)).diags
        assert render(d) == (f"{path}:2:30: error: undeclared identifier 'zz' [undeclared]\n"
                             "\t/* \u00e9 */ float4 f() { return zz; }\n"
                             "\t" + " " * 28 + "^~")   # the tab kept, one space per other character


def test_json_positions_of_a_crlf_file(tmp_path, capsys):
    path = tmp_path / "j.fx"
    path.write_bytes(b"float a;\r\n\r\n   " + UNDECLARED + b"\r\n")
    assert cli.main(["check", "--diagnostics-format", "json", str(path)]) == cli.EXIT_ERRORS
    [d] = json.loads(capsys.readouterr().out)
    assert d["location"] == {"file": str(path), "line": 3, "column": 24, "end_line": 3, "end_column": 26}


# --------------------------------------------------------------------------- nothing is evaluated as Python


def test_string_escapes_are_decoded_as_c_does():
    """Regression: string literals were decoded with Python's ast.literal_eval (Python escapes
    such as \\N{...} and \\u1234 applied to effect text)."""
    from fxc.pipeline import check_source

    src = r'string a = "plain"; string b = "tab\there\n"; string c = "q\"uote\\ \x41\101\0z \N{X} \u1234 \?";'
    r = check_source(src, "t.fx")
    values = {p.name: p.value for p in r.effect.parameters}
    assert values == {"a": "plain", "b": "tab\there\n", "c": 'q"uote\\ AA\x00z N{X} u1234 ?'}


# The only two: the per-user cache reads what fxc itself wrote (fxc/cache.py), and the dataclass
# code cache runs the code it compiled from the standard library's own method texts.
_EVALUATION_ALLOWED = {("cache.py", "marshal.loads(data)"), ("dataclass_cache.py", "exec(code, globals, locals)")}


def test_no_python_evaluation_in_the_compiler():
    """No eval, exec, literal_eval or unpickling anywhere in fxc, but the two uses of its own
    cache; nothing an effect contains reaches either."""
    import re as _re

    pattern = _re.compile(r"(?<![\w.])(eval|exec|literal_eval|__import__)\(|pickle\.loads?\(|marshal\.loads?\(")
    offenders, allowed = [], set()
    for path in sorted((ROOT / "fxc").rglob("*.py")):
        for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            code = line.split("#", 1)[0]
            if not pattern.search(code):
                continue
            use = next(((path.name, a) for n, a in _EVALUATION_ALLOWED if n == path.name and a in code), None)
            if use is not None:
                allowed.add(use)
            else:
                offenders.append(f"{path.relative_to(ROOT)}:{k}: {line.strip()}")
    assert not offenders, "\n".join(offenders)
    assert allowed == _EVALUATION_ALLOWED  # the allowance names lines that exist
