"""Path confinement (fxc.paths): what an effect may make fxc open, and where fxc writes.

An effect's `#include` (and, in the runtime, `ResourceName`) may lead only into the effect's
directory tree and the -I directories; absolute paths elsewhere, `..` escapes and symbolic links
leading out are refused with a diagnostic on the include's file name unless `--allow-path` /
`Options.allow_paths` allows them.  `fxc compile -o DIR` writes only directly under DIR.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from fxc import cli
from fxc.diagnostics import Diagnostics, render
from fxc.paths import Confinement, safe_file_name
from fxc.pipeline import Options, check_file, parse_file
from fxc.preprocess import preprocess
from fxc.source import SourceManager

EFFECT = ("float4 VS(float4 p : POSITION) : POSITION { return p; }\nfloat4 PS() : COLOR { return 1; }\n"
          "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n")


def write(root: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def pp_files(root: Path, files: dict[str, str], main: str = "fx/main.fx", **options):
    """Preprocess `main` from disk; (token texts, rendered diagnostics)."""
    write(root, files)
    sources, diags = SourceManager(), Diagnostics()
    toks = preprocess(sources.load(str(root / main)), sources, diags, **options)
    return [t.text for t in toks], [render(d) for d in diags]


def refusal_diags(root: Path, files: dict[str, str], main: str = "fx/main.fx", **options):
    r = parse_file(str(root / main), Options(**options)) if not files else None
    if files:
        write(root, files)
        r = parse_file(str(root / main), Options(**options))
    return [(d.code, d.span.location()[1:], d.span.text, d.message) for d in r.diags]


# --------------------------------------------------------------------------- Confinement itself


def test_inside_the_roots_is_allowed(tmp_path):
    write(tmp_path, {"fx/a.fxh": "", "fx/sub/b.fxh": "", "inc/c.fxh": "", "other/d.fxh": ""})
    c = Confinement.for_effect(str(tmp_path / "fx/main.fx"), [str(tmp_path / "inc")])
    assert c.check(str(tmp_path / "fx/a.fxh")) is None
    assert c.check(str(tmp_path / "fx/sub/../sub/b.fxh")) is None
    assert c.check(str(tmp_path / "inc/c.fxh")) is None
    assert c.check(str(tmp_path / "fx")) is None  # a root itself
    assert c.allows(str(tmp_path / "fx/sub/b.fxh"))
    assert not c.allows(str(tmp_path / "other/d.fxh"))
    assert not c.allows(str(tmp_path / "fxother/x.fxh"))  # a name starting like a root is not in it


def test_reasons_say_why(tmp_path):
    write(tmp_path, {"secret.fxh": ""})
    c = Confinement.for_effect(str(tmp_path / "fx/main.fx"))
    fx = tmp_path / "fx"
    where = f"outside the effect's directory tree ({fx})"
    assert c.check(str(fx / "../secret.fxh"), "../secret.fxh") == f"'..' leads to '{tmp_path / 'secret.fxh'}', {where}"
    assert c.check("/etc/passwd", "/etc/passwd") == f"the absolute path '/etc/passwd' is {where}"
    assert c.check("/etc/passwd") == f"'/etc/passwd' is {where}"
    assert c.hint(str(tmp_path / "secret.fxh")) == f"--allow-path {tmp_path}"
    assert c.refusal("../secret.fxh", str(fx / "../secret.fxh")) == (
        f"'..' leads to '{tmp_path / 'secret.fxh'}', {where}; to allow it, pass --allow-path {tmp_path} "
        "(or add its directory with -I)")
    assert c.refusal("a.fxh", str(fx / "a.fxh")) is None


def test_describe_names_every_root(tmp_path):
    c = Confinement.for_effect(str(tmp_path / "m.fx"), ["/inc/a", "/inc/b"], ["/data"])
    assert c.describe() == (f"the effect's directory tree ({tmp_path}), the -I directories (/inc/a, /inc/b) "
                            "and the allowed paths (/data)")
    assert Confinement(["/a", "/b"]).describe() == "the directories (/a, /b)"


def test_symlinks_are_followed(tmp_path):
    write(tmp_path, {"fx/real/in.fxh": "", "outside/out.fxh": ""})
    fx = tmp_path / "fx"
    (fx / "inside_link.fxh").symlink_to(fx / "real/in.fxh")
    (fx / "outside_link.fxh").symlink_to(tmp_path / "outside/out.fxh")
    (fx / "outside_dir").symlink_to(tmp_path / "outside", target_is_directory=True)
    c = Confinement.for_effect(str(fx / "main.fx"))
    assert c.check(str(fx / "inside_link.fxh")) is None
    assert c.check(str(fx / "outside_link.fxh")) == (
        f"a symbolic link leads to '{tmp_path / 'outside/out.fxh'}', outside the effect's directory tree ({fx})")
    assert c.check(str(fx / "outside_dir/out.fxh")).startswith("a symbolic link leads to")
    # a root reached through a link counts by both of its names
    (tmp_path / "alias").symlink_to(fx, target_is_directory=True)
    via_alias = Confinement.for_effect(str(tmp_path / "alias/main.fx"))
    assert via_alias.check(str(tmp_path / "alias/real/in.fxh")) is None
    assert via_alias.check(str(fx / "real/in.fxh")) is None


def test_allowed_directories_and_files(tmp_path):
    write(tmp_path, {"lib/a.fxh": "", "lib/b.fxh": "", "one/x.fxh": "", "one/y.fxh": ""})
    c = Confinement.for_effect(str(tmp_path / "fx/main.fx"), (),
                               [str(tmp_path / "lib"), str(tmp_path / "one/x.fxh")])
    assert c.check(str(tmp_path / "lib/a.fxh")) is None
    assert c.check(str(tmp_path / "lib/b.fxh")) is None
    assert c.check(str(tmp_path / "one/x.fxh")) is None
    assert c.check(str(tmp_path / "one/y.fxh")) is not None
    assert Confinement.for_effect(str(tmp_path / "fx/main.fx"), (), ["/"]).check("/etc/passwd") is None


def test_may_lead_inside_looks_at_the_name_only(tmp_path):
    c = Confinement.for_effect(str(tmp_path / "fx/main.fx"), [str(tmp_path / "inc")])
    assert c.may_lead_inside(str(tmp_path / "fx/not/there.fxh"))
    assert c.may_lead_inside(str(tmp_path / "fx/../inc/x.fxh"))
    assert not c.may_lead_inside(str(tmp_path / "fx/../x.fxh"))
    assert not c.may_lead_inside("/etc/passwd")


# --------------------------------------------------------------------------- #include


def test_parent_escape_is_refused_with_a_diagnostic_on_the_name(tmp_path):
    toks, diags = pp_files(tmp_path, {"fx/main.fx": 'a\n  #include "../secret.fxh"\nb', "secret.fxh": "s"})
    assert toks == ["a", "b"]
    fx = tmp_path / "fx"
    assert diags == [
        f'{fx / "main.fx"}:2:12: error: cannot include "../secret.fxh": \'..\' leads to '
        f"'{tmp_path / 'secret.fxh'}', outside the effect's directory tree ({fx}); to allow it, pass "
        f"--allow-path {tmp_path} (or add its directory with -I) [pp-include-refused]\n"
        '  #include "../secret.fxh"\n'
        "           ^~~~~~~~~~~~~~~"]


def test_refused_even_when_the_file_does_not_exist(tmp_path):
    """Nothing outside the roots is looked at, so the answer does not tell whether it exists."""
    _, there = pp_files(tmp_path, {"fx/main.fx": '#include "../secret.fxh"', "secret.fxh": "s"})
    (tmp_path / "secret.fxh").unlink()
    _, missing = pp_files(tmp_path, {})
    assert there == missing and "[pp-include-refused]" in there[0]


def test_absolute_include_is_refused(tmp_path):
    toks, diags = pp_files(tmp_path, {"fx/main.fx": '#include "/etc/passwd"\n#include </etc/hostname>\nok'})
    assert toks == ["ok"]
    assert [d.split(": error: ")[1].split(" [")[0].split(":")[0] for d in diags] == [
        'cannot include "/etc/passwd"', 'cannot include "/etc/hostname"']
    assert "the absolute path '/etc/passwd' is outside the effect's directory tree" in diags[0]
    assert diags[1].startswith(f"{tmp_path / 'fx/main.fx'}:2:10: error:")


def test_absolute_include_inside_the_tree_is_fine(tmp_path):
    toks, diags = pp_files(tmp_path, {"fx/main.fx": f'#include "{tmp_path}/fx/h.fxh"', "fx/h.fxh": "h"})
    assert (toks, diags) == (["h"], [])


def test_backslash_escape_is_refused(tmp_path):
    _, diags = pp_files(tmp_path, {"fx/main.fx": '#include "..\\\\..\\\\x.fxh"'})
    assert "[pp-include-refused]" in diags[0] and "'..' leads to" in diags[0]


def test_symlink_leaving_the_tree_is_refused(tmp_path):
    write(tmp_path, {"outside/evil.fxh": "evil", "fx/good/h.fxh": "good"})
    (tmp_path / "fx/link.fxh").symlink_to(tmp_path / "outside/evil.fxh")
    (tmp_path / "fx/dirlink").symlink_to(tmp_path / "outside", target_is_directory=True)
    (tmp_path / "fx/goodlink.fxh").symlink_to(tmp_path / "fx/good/h.fxh")
    toks, diags = pp_files(tmp_path, {"fx/main.fx": '#include "link.fxh"\n#include "dirlink/evil.fxh"\n'
                                                    '#include "goodlink.fxh"'})
    assert toks == ["good"]
    assert len(diags) == 2 and all("a symbolic link leads to" in d and "[pp-include-refused]" in d for d in diags)
    assert f"'{tmp_path / 'outside/evil.fxh'}'" in diags[0]


def test_headers_may_go_up_inside_the_tree(tmp_path):
    """A header in a sub-directory including `../x` stays in the effect's tree: fine."""
    toks, diags = pp_files(tmp_path, {"fx/main.fx": '#include "include/a.fxh"\nm',
                                      "fx/include/a.fxh": '#include "../shared.fxh"\na', "fx/shared.fxh": "s"})
    assert (toks, diags) == (["s", "a", "m"], [])


def test_a_header_cannot_escape_either(tmp_path):
    toks, diags = pp_files(tmp_path, {"fx/main.fx": '#include "include/a.fxh"\nm',
                                      "fx/include/a.fxh": '#include "../../x.fxh"\na', "x.fxh": "x"})
    assert toks == ["a", "m"]
    assert diags[0].startswith(f"{tmp_path / 'fx/include/a.fxh'}:1:10: error: cannot include \"../../x.fxh\"")


def test_include_directories_are_roots(tmp_path):
    files = {"fx/main.fx": '#include <lib.fxh>\n#include "../inc/lib.fxh"\n#include "sub/../lib.fxh"',
             "inc/lib.fxh": "#pragma once\nlib", "inc/sub/x": ""}
    toks, diags = pp_files(tmp_path, files, include_dirs=[str(tmp_path / "inc")])
    assert (toks, diags) == (["lib"], [])


def test_a_refused_candidate_does_not_hide_a_later_directory(tmp_path):
    """`"../x.fxh"` escapes from the effect's directory but names a file inside an -I directory's
    tree when looked up from there."""
    files = {"fx/main.fx": '#include "../x.fxh"', "x.fxh": "outside", "inc/sub/marker": "", "inc/x.fxh": "inside"}
    toks, diags = pp_files(tmp_path, files, include_dirs=[str(tmp_path / "inc/sub"), str(tmp_path / "inc")])
    assert (toks, diags) == (["inside"], [])


def test_allow_paths_allows(tmp_path):
    files = {"fx/main.fx": '#include "../lib/x.fxh"\n#include "/etc/hostname"', "lib/x.fxh": "x"}
    toks, diags = pp_files(tmp_path, files, allow_paths=[str(tmp_path / "lib"), "/etc/hostname"])
    assert toks[0] == "x" and diags == []


def test_case_insensitive_lookup_still_works(tmp_path):
    files = {"fx/main.fx": '#include "INCLUDE\\\\Common.FXH"\n#include "include/sub/../COMMON.fxh"\nm',
             "fx/include/common.fxh": "#pragma once\nc", "fx/include/sub/marker": ""}
    toks, diags = pp_files(tmp_path, files)
    assert (toks, diags) == (["c", "m"], [])
    # and through an allowed directory, with `..` in the name
    files = {"fx/main.fx": '#include "..\\\\Lib\\\\X.FXH"', "lib/x.fxh": "x"}
    toks, diags = pp_files(tmp_path, files, allow_paths=[str(tmp_path / "lib")])
    assert (toks, diags) == (["x"], [])


def test_case_insensitive_match_cannot_escape_through_a_link(tmp_path):
    write(tmp_path, {"outside/evil.fxh": "evil"})
    (tmp_path / "fx").mkdir()
    (tmp_path / "fx/Linked").symlink_to(tmp_path / "outside", target_is_directory=True)
    toks, diags = pp_files(tmp_path, {"fx/main.fx": '#include "linked/EVIL.fxh"'})
    assert toks == [] and "a symbolic link leads to" in diags[0]


def test_pipeline_options_and_text_in_memory(tmp_path, monkeypatch):
    write(tmp_path, {"fx/main.fx": '#include "../lib/x.fxh"\n' + EFFECT, "lib/x.fxh": "float4 Shared;\n"})
    r = check_file(str(tmp_path / "fx/main.fx"))
    assert [d.code for d in r.diags] == ["pp-include-refused"]
    assert check_file(str(tmp_path / "fx/main.fx"), Options(allow_paths=[str(tmp_path / "lib")])).ok
    # text held in memory under a made-up name: its directory is the current one
    from fxc.pipeline import parse_source

    monkeypatch.chdir(tmp_path / "fx")
    assert parse_source('#include "../lib/x.fxh"').diags.items[0].code == "pp-include-refused"
    monkeypatch.chdir(tmp_path)
    assert parse_source('#include "lib/x.fxh"').ok


def test_demo_effects_need_no_allowance():
    root = Path(__file__).resolve().parents[1]
    for path in sorted((root / "effects").glob("*.fx")):
        assert parse_file(str(path)).ok, path.name


# --------------------------------------------------------------------------- the command


def test_cli_allow_path_for_check_and_compile(tmp_path, capsys):
    write(tmp_path, {"fx/main.fx": '#include "../lib/x.fxh"\n' + EFFECT, "lib/x.fxh": "float4 Shared;\n"})
    main = str(tmp_path / "fx/main.fx")
    assert cli.main(["check", main]) == cli.EXIT_ERRORS
    err = capsys.readouterr().err
    assert f"{main}:1:10: error: cannot include \"../lib/x.fxh\"" in err and "--allow-path" in err
    assert cli.main(["check", main, "--allow-path", str(tmp_path / "lib")]) == cli.EXIT_OK
    out = tmp_path / "out"
    assert cli.main(["compile", main, "-o", str(out)]) == cli.EXIT_ERRORS
    assert cli.main(["compile", main, "-o", str(out), "--allow-path", str(tmp_path / "lib"),
                     "--allow-path", "/nonexistent"]) == cli.EXIT_OK
    assert sorted(p.name for p in out.iterdir()) == ["main.T.P.frag", "main.T.P.vert", "main.json"]
    assert cli.main(["compile", main, "-o", "-", "-I", str(tmp_path / "lib")]) == cli.EXIT_OK  # -I: a root too
    capsys.readouterr()


def test_cli_allow_path_in_plain_shader_mode(tmp_path, capsys):
    write(tmp_path, {"fx/ps.hlsl": '#include "../lib/x.fxh"\nfloat4 main() : COLOR { return Shared; }\n',
                     "lib/x.fxh": "float4 Shared;\n"})
    ps = str(tmp_path / "fx/ps.hlsl")
    assert cli.main(["compile", ps, "-E", "main", "-T", "ps_3_0", "-o", "-"]) == cli.EXIT_ERRORS
    assert "[pp-include-refused]" in capsys.readouterr().err
    assert cli.main(["compile", ps, "-E", "main", "-T", "ps_3_0", "-o", "-",
                     "--allow-path", str(tmp_path / "lib")]) == cli.EXIT_OK
    assert "Shared" in capsys.readouterr().out


def test_render_takes_allow_path():
    args = cli.build_parser().parse_args(["render", "x.fx", "--allow-path", "/a", "--allow-path", "/b"])
    assert args.allow_paths == ["/a", "/b"]
    assert cli._options(args).allow_paths == ["/a", "/b"]


def test_json_diagnostic_of_a_refusal(tmp_path, capsys):
    write(tmp_path, {"fx/main.fx": '\n#include "../x.fxh"\n', "x.fxh": ""})
    assert cli.main(["check", "--diagnostics-format", "json", str(tmp_path / "fx/main.fx")]) == cli.EXIT_ERRORS
    [d] = json.loads(capsys.readouterr().out)
    assert d["code"] == "pp-include-refused"
    assert d["location"] == {"file": str(tmp_path / "fx/main.fx"), "line": 2, "column": 10,
                             "end_line": 2, "end_column": 20}


# --------------------------------------------------------------------------- output under -o


@pytest.mark.parametrize("name,safe", [
    ("T", "T"), ("../../evil", ".._.._evil"), ("..", "_.."), (".", "_."), ("", "_"), ("a/b\\c", "a_b_c"),
    ("C:x", "C_x"), ("nul\0", "nul_"), ("tab\there", "tab_here"), ("é", "é")])
def test_safe_file_name(name, safe):
    assert safe_file_name(name) == safe
    assert os.sep not in safe_file_name(name) and safe_file_name(name) not in (".", "..")


def test_compile_writes_only_under_the_output_directory(tmp_path, monkeypatch, capsys):
    """Technique and pass names are identifiers today, but the file names are made safe anyway:
    names with separators or `..` (from a future front end, or a library user) stay in -o."""
    import fxc.pipeline as pipeline

    real = pipeline.compile_file

    def hostile(*args, **kwargs):
        result = real(*args, **kwargs)
        for cp in result.passes or ():
            cp.technique, cp.name = "../../escape", "/tmp/abs"
        result.reflection = lambda files=None: {"files": {"/".join(k): v for k, v in (files or {}).items()}}
        return result

    monkeypatch.setattr(pipeline, "compile_file", hostile)
    (tmp_path / "main.fx").write_text(EFFECT)
    out = tmp_path / "deep" / "out"
    assert cli.main(["compile", str(tmp_path / "main.fx"), "-o", str(out)]) == cli.EXIT_OK
    written = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file())
    assert written == ["deep/out/main..._.._escape._tmp_abs.frag", "deep/out/main..._.._escape._tmp_abs.vert",
                       "deep/out/main.json", "main.fx"]
    capsys.readouterr()
