"""The `fxc` command as a user runs it: exit codes, output formats, start-up hygiene."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fxc.cli import main

ROOT = Path(__file__).resolve().parents[1]


def run_fxc(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "fxc", *args], capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=120)


def test_check_clean_file_exits_0(tmp_path, capsys):
    f = tmp_path / "ok.fx"
    f.write_text("float4 VS(float4 p : POSITION) : POSITION { return p; }\nfloat4 PS() : COLOR { return 1; }\n"
                 "technique T { pass { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n")
    assert main(["check", str(f)]) == 0
    assert capsys.readouterr().err == ""


def test_check_error_exits_1_with_rendered_diagnostic(tmp_path, capsys):
    f = tmp_path / "bad.fx"
    f.write_text("float x = 1\nfloat y;\n")
    assert main(["check", str(f)]) == 1
    err = capsys.readouterr().err
    assert err == f"{f}:1:12: error: expected ';' [syntax]\nfloat x = 1\n           ^\n"


def test_check_missing_file_exits_2(tmp_path, capsys):
    assert main(["check", str(tmp_path / "nope.fx")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_usage_error_exits_2(capsys):
    with pytest.raises(SystemExit) as e:
        main(["check"])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        main(["frobnicate"])
    assert e.value.code == 2


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "usage: fxc" in capsys.readouterr().err


def test_worst_status_of_several_files(tmp_path, capsys):
    good, bad = tmp_path / "good.fx", tmp_path / "bad.fx"
    good.write_text("float a;\n")
    bad.write_text("float b = ;\n")
    assert main(["check", str(good), str(bad)]) == 1
    assert main(["check", str(good), str(tmp_path / "missing.fx")]) == 2


def test_defines_and_include_dirs(tmp_path, capsys):
    inc = tmp_path / "inc"
    inc.mkdir()
    (inc / "common.fxh").write_text("float4 Shared;\n")
    f = tmp_path / "main.fx"
    f.write_text('#include "common.fxh"\n#if !defined(FLAG) || VALUE != 3\n#error FLAG and VALUE=3 required\n#endif\n')
    assert main(["check", str(f), "-I", str(inc), "-D", "FLAG", "-D", "VALUE=3"]) == 0
    assert main(["check", str(f), "-I", str(inc), "-D", "VALUE=3"]) == 1
    assert "#error" in capsys.readouterr().err


def test_json_diagnostics(tmp_path, capsys):
    f = tmp_path / "bad.fx"
    f.write_text("float x = ;\n")
    assert main(["check", "--diagnostics-format", "json", str(f)]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data == [{
        "severity": "error", "code": "syntax",
        "message": "unexpected ';', expected an expression or '{'",
        "location": {"file": str(f), "line": 1, "column": 11, "end_line": 1, "end_column": 12},
        "notes": [],
    }]


def test_several_errors_in_one_run(tmp_path, capsys):
    f = tmp_path / "bad.fx"
    f.write_text("float a = ;\nfloat b;\nfloat4 f() { return 1 }\nfloat c = ;\n")
    assert main(["check", str(f)]) == 1
    err = capsys.readouterr().err
    assert [line.split(": error")[0] for line in err.splitlines() if ": error" in line] == [
        f"{f}:1:11", f"{f}:3:23", f"{f}:4:11"]


def test_check_does_not_import_numpy_or_moderngl(tmp_path):
    f = tmp_path / "ok.fx"
    f.write_text("float a;\n")
    code = ("import sys; from fxc.cli import main; rc = main(['check', %r]); "
            "bad = [m for m in ('numpy', 'moderngl', 'PIL') if m in sys.modules]; "
            "print(rc, bad)") % str(f)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=60)
    assert out.stdout.strip() == "0 []", out.stderr


# What a cold `fxc compile` must not pay for: the runtime's packages, Lark (only a syntax error, or
# a missing parse-table cache, needs it), and standard modules that cost milliseconds of start-up
# for conveniences (importlib.resources and pathlib for one file read, difflib for hints that only
# errors give).  Run with -S, where no site-packages start-up hook has imported them already.
_NOT_AT_START = ("numpy", "moderngl", "PIL", "lark", "pathlib", "importlib.resources", "difflib", "threading", "typing")


def test_compile_imports_only_what_it_needs(tmp_path):
    code = ("import sys; from fxc.cli import main; rc = main(['compile', %r, '-o', %r]); "
            "print(rc, [m for m in %r if m in sys.modules])") % (
        str(ROOT / "effects" / "per_pixel_lighting.fx"), str(tmp_path / "out"), _NOT_AT_START)
    env = dict(os.environ, PYTHONPATH=str(ROOT), XDG_CACHE_HOME=str(tmp_path / "cache"))
    for flags in ([], ["-S"]):  # the first run makes the per-user cache (the parse table needs Lark)
        out = subprocess.run([sys.executable, *flags, "-c", code], capture_output=True, text=True,
                             env=env, timeout=60)
    assert out.stdout.strip() == "0 []", out.stdout + out.stderr


def test_module_entry_point(tmp_path):
    f = tmp_path / "ok.fx"
    f.write_text("float a;\n")
    r = run_fxc("check", str(f))
    assert (r.returncode, r.stdout, r.stderr) == (0, "", "")
    r = run_fxc("--version")
    assert r.returncode == 0 and r.stdout.startswith("fxc ")
