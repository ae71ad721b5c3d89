"""The conformance suite (tests/conformance/, fxc/conformance/) on this machine's GL driver —
Mesa's llvmpipe in CI: one test per case and target, named after the case; cases marked as
expected to fail are strict xfails with their reason.  glsl330 and es300 run every case; glsl450
and spirv (slower: every stage goes through glslang) run a sample of files.  Also: the suite covers
every intrinsic of the table, the harness notices wrong values, glslang's second opinion runs, and
`fxc conformance` writes its JSON and Markdown reports."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from fxc.conformance import AREAS
from fxc.conformance import cases as C
from fxc.conformance.gl import desktop_context, has_gl_spirv

ROOT = Path(__file__).resolve().parent / "conformance"
FILES = C.load(ROOT)
SAMPLED = {"semantics/position.fx", "semantics/face.fx", "semantics/targets.fx", "semantics/vertex.fx",
           "textures/dx10.fx", "matrices/layout.fx", "intrinsics/bits.fx", "control/switch.fx"}
TARGETS = {"glsl330": None, "es300": None, "glsl450": SAMPLED, "spirv": SAMPLED}
SPIRV = has_gl_spirv(desktop_context())


def _params():
    for target, only in TARGETS.items():
        for cf in FILES:
            rel = f"{cf.area}/{cf.path.name}"
            if only is not None and rel not in only:
                continue
            for case in cf.cases:
                marks = []
                if target in ("glsl450", "spirv") and not SPIRV:
                    marks.append(pytest.mark.skip(reason="the GL driver has no GL_ARB_gl_spirv"))
                reason = case.xfail_reason(target)
                if reason:
                    marks.append(pytest.mark.xfail(strict=True, reason=reason))
                yield pytest.param(target, cf, case, id=f"{target}:{case.id}", marks=marks)


@pytest.fixture(scope="module")
def results():
    """Runs each (target, file) once, when its first case is asked for."""
    from fxc.conformance.runner import Runner

    runners, done = {}, {}

    def get(target: str, cf: C.CaseFile):
        key = (target, cf.path)
        if key not in done:
            if target not in runners:
                runners[target] = Runner(target, glslang=False)
            done[key] = {r.case.id: r for r in runners[target].run_file(cf)}
        return done[key]

    yield get
    for r in runners.values():
        r.close()


@pytest.mark.parametrize("target,case_file,case", list(_params()))
def test_case(target, case_file, case, results):
    r = results(target, case_file)[case.id]
    assert r.problem is None, r.problem


# --------------------------------------------------------------------------- the suite itself


def test_at_least_400_cases_in_every_area():
    counts = {a: sum(len(cf.cases) for cf in FILES if cf.area == a) for a in AREAS}
    assert sum(counts.values()) >= 400, counts
    assert all(n > 0 for n in counts.values()), counts
    assert all(cf.error is None for cf in FILES), [cf.error for cf in FILES if cf.error]
    assert not [c.id for cf in FILES for c in cf.cases if c.problem]


def test_every_intrinsic_usable_in_a_pixel_shader_has_a_case():
    from fxc.semantic.intrinsics import TABLE

    text = "\n".join(p.read_text() for p in ROOT.rglob("*.fx"))
    rows = [name for name, row in TABLE.items() if row.stages is None or "ps" in row.stages]
    missing = [name for name in rows if not re.search(rf"\b{re.escape(name)}\s*\(", text)]
    assert not missing, f"no case calls {missing}"


def test_case_ids_are_unique():
    ids = [c.id for cf in FILES for c in cf.cases]
    assert len(ids) == len(set(ids))


def _one_case_file(tmp_path, body: str, technique: str) -> Path:
    area = tmp_path / "operators"
    area.mkdir(exist_ok=True)
    (tmp_path / "conformance.fxh").write_text((ROOT / "conformance.fxh").read_text())
    path = area / "made_up.fx"
    path.write_text('#include "../conformance.fxh"\n' + body + technique)
    return path


def test_a_wrong_value_fails_and_a_fixed_xfail_is_reported(tmp_path):
    from fxc.conformance.runner import Runner

    path = _one_case_file(tmp_path, "float4 F() : COLOR { return float4(1, 2, 3, 4); }\n",
                          'technique Wrong < float4 Expected = {1, 2, 3, 5}; > { pass { PS3(F); } }\n'
                          'technique Right < float4 Expected = {1, 2, 3, 4}; string XFail = "stale"; > '
                          '{ pass { PS3(F); } }\n'
                          'technique Cleared < float4 Expected = {-9, -9, -9, -9}; > { pass { PS3(F); } }\n')
    runner = Runner("glsl330", glslang=False)
    try:
        got = {r.case.technique: r for r in runner.run_file(C.load_file(path, "operators"))}
    finally:
        runner.close()
    assert got["Wrong"].status == "fail" and "expected (1, 2, 3, 5)" in got["Wrong"].detail
    assert got["Right"].status == "xpass"
    assert got["Cleared"].status == "fail"


def test_glslang_second_opinion_agrees_and_disagrees():
    from fxc.conformance.runner import Runner

    if not SPIRV:
        pytest.skip("the GL driver has no GL_ARB_gl_spirv")
    runner = Runner("glsl330", glslang=True)
    try:
        cf = next(cf for cf in FILES if cf.path.name == "integer.fx")
        got = {r.case.technique: r for r in runner.run_file(cf)}
    finally:
        runner.close()
    assert got["DivideNegative"].glslang == "agree"
    # glslang's HLSL front end emits GLSL's %, whose sign is not the dividend's
    assert got["ScalarDivide"].glslang == "disagree"
    assert "fxc gets the expected value" in got["ScalarDivide"].glslang_detail
    assert all(r.status == "pass" for r in got.values())


def test_cli_writes_json_and_markdown_reports(tmp_path, capsys):
    from fxc.cli import main

    js, md = tmp_path / "r.json", tmp_path / "r.md"
    assert main(["conformance", "--area", "swizzles", "--report", str(js)]) == 0
    out = capsys.readouterr().out
    assert "swizzles" in out and "disagreements" in out
    data = json.loads(js.read_text())
    assert data["target"] == "glsl330"
    assert set(data["areas"]) == {"swizzles"}
    for entry in [data["total"], *data["areas"].values()]:
        for key in ("cases", "passed", "failed", "disagreements"):
            assert isinstance(entry[key], int)
    assert data["total"]["cases"] == data["areas"]["swizzles"]["cases"] > 0
    assert data["total"]["failed"] == 0
    assert main(["conformance", "--area", "swizzles", "--area", "functions", "--report", str(md)]) == 0
    text = md.read_text()
    assert "| area | cases | passed | failed | xfail | glslang | disagreements |" in text
    assert re.search(r"\| swizzles \| \d+ \| \d+ \| 0 \|", text)
    assert "| **total** |" in text


def test_cli_rejects_an_unknown_area(capsys):
    from fxc.cli import main

    with pytest.raises(SystemExit) as e:
        main(["conformance", "--area", "nope"])
    assert e.value.code == 2
