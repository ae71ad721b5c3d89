"""The DXSAS Script parser: real FX Composer scripts, and exact diagnostics for broken ones."""

from __future__ import annotations

import pytest

from fxc.diagnostics import Diagnostics, render
from fxc.effect import ScriptCommand
from fxc.semantic.script import parse_script
from fxc.source import SourceManager, Span


def parse(text: str, where: str):
    """Parse `text` as written in a one-line annotation; (commands, rendered diagnostics)."""
    src = f'string Script = "{text}";'
    f = SourceManager().add("t.fx", src)
    span = Span(f, src.index('"'), src.rindex('"') + 1)
    diags = Diagnostics()
    commands = parse_script(text, span, diags, where=where)
    return commands, [render(d) for d in diags]


def ok(text: str, where: str) -> list[tuple]:
    commands, errors = parse(text, where)
    assert errors == []
    return [(c.command, c.index, c.value) for c in commands]


def error_of(text: str, where: str) -> str:
    commands, errors = parse(text, where)
    assert len(errors) == 1, errors
    return errors[0]


# --------------------------------------------------------------------------- real scripts


def test_post_bloom_traced_example():
    """DXSAS.md §5: the global, technique and pass scripts of NV post_bloom.fx, technique Main."""
    assert ok("Technique=Main;", "global") == [("Technique", None, "Main")]
    technique = ("RenderColorTarget=gSceneTexture;"
                 "RenderDepthStencilTarget=gDepthBuffer;"
                 "ClearSetColor=gClearColor;"
                 "ClearSetDepth=gClearDepth;"
                 "Clear=Color;"
                 "Clear=Depth;"
                 "ScriptSignature=color;"
                 "ScriptExternal=;"
                 "Pass=DownSample;"
                 "Pass=GlowH;"
                 "Pass=GlowV;"
                 "Pass=FinalComp;")
    assert ok(technique, "technique") == [
        ("RenderColorTarget", None, "gSceneTexture"),
        ("RenderDepthStencilTarget", None, "gDepthBuffer"),
        ("ClearSetColor", None, "gClearColor"),
        ("ClearSetDepth", None, "gClearDepth"),
        ("Clear", None, "Color"),
        ("Clear", None, "Depth"),
        ("ScriptSignature", None, "color"),
        ("ScriptExternal", None, ""),
        ("Pass", None, "DownSample"),
        ("Pass", None, "GlowH"),
        ("Pass", None, "GlowV"),
        ("Pass", None, "FinalComp"),
    ]
    down_sample = ("RenderColorTarget0=gDownsampleTex;"
                   "RenderDepthStencilTarget=gDownDepthBuffer;"
                   "ClearSetColor=gClearColor;"
                   "Clear=Color;"
                   "Draw=Buffer;")
    assert ok(down_sample, "pass") == [
        ("RenderColorTarget", 0, "gDownsampleTex"),
        ("RenderDepthStencilTarget", None, "gDownDepthBuffer"),
        ("ClearSetColor", None, "gClearColor"),
        ("Clear", None, "Color"),
        ("Draw", None, "Buffer"),
    ]
    assert ok("RenderColorTarget0=gFinalBlurTex; Clear=color; Draw=Buffer;", "pass")[1] == ("Clear", None, "Color")
    assert ok("RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Buffer", "pass") == [
        ("RenderColorTarget", 0, ""), ("RenderDepthStencilTarget", None, ""), ("Draw", None, "Buffer")]


def test_choice_list_of_techniques():
    assert ok("Technique=Technique?Main:Main10;", "global") == [("Technique", None, "Technique?Main:Main10")]
    assert ok("Technique = Technique ? Main : Main10", "global") == [("Technique", None, "Technique?Main:Main10")]


def test_accumulation_loop_with_loop_index():
    """E9 MoBlur / SpinBlur: LoopByCount + LoopGetIndex around a pass pair."""
    text = ("RenderColorTarget0=AccumBuffer;"
            "RenderDepthStencilTarget=DepthBuffer;"
            "ClearSetColor=ClearColor;"
            "ClearSetDepth=ClearDepth;"
            "Clear=Color;"
            "Clear=Depth;"
            "LoopByCount=npasses;"
            "LoopGetIndex=passnumber;"
            "Pass=drawObj;"
            "Pass=Accumulate;"
            "LoopEnd;"
            "RenderColorTarget0=;"
            "Pass=Display;")
    assert ok(text, "technique")[6:11] == [
        ("LoopByCount", None, "npasses"),
        ("LoopGetIndex", None, "passnumber"),
        ("Pass", None, "drawObj"),
        ("Pass", None, "Accumulate"),
        ("LoopEnd", None, ""),
    ]


def test_reset_once_and_ping_pong_loops():
    """E9 reaction_diffusion: a reset loop on the reset pulse, then the ping-pong simulation."""
    text = ("LoopByCount=bReset; Pass=reset; LoopEnd=;"
            " LoopByCount=iterationsPerFrame; Pass=simulate01; Pass=simulate10; LoopEnd=;"
            " Pass=display;")
    assert [c[0] for c in ok(text, "technique")] == [
        "LoopByCount", "Pass", "LoopEnd", "LoopByCount", "Pass", "Pass", "LoopEnd", "Pass"]


def test_conditional_clear_inside_a_pass():
    """E9 paint_liquid: a loop in a pass script clears only on the reset pulse."""
    assert ok("RenderColorTarget0=PaintTex; LoopByCount=bReset; Clear=Color0; LoopEnd=; Draw=Buffer;", "pass") == [
        ("RenderColorTarget", 0, "PaintTex"), ("LoopByCount", None, "bReset"), ("Clear", None, "Color0"),
        ("LoopEnd", None, ""), ("Draw", None, "Buffer")]


def test_nested_loops():
    text = "LoopByCount=a; LoopGetIndex=i; LoopByCount=b; LoopGetCount=n; Pass=p; LoopEnd; LoopEnd;"
    assert [c[0] for c in ok(text, "technique")] == [
        "LoopByCount", "LoopGetIndex", "LoopByCount", "LoopGetCount", "Pass", "LoopEnd", "LoopEnd"]


def test_scene_capture_with_script_external_color():
    text = ("RenderColorTarget0=ScnMap; RenderDepthStencilTarget=DepthBuffer; ClearSetColor=ClearColor;"
            " ClearSetDepth=ClearDepth; Clear=Color; Clear=Depth; ScriptExternal=color; Pass=PostP0;")
    assert ("ScriptExternal", None, "Color") in ok(text, "technique")


def test_background_preprocess_and_mrt():
    assert ok("ClearSetDepth=ClearDepth; Clear=Depth; Pass=Bg; ScriptExternal=Scene;", "technique")[-1] == (
        "ScriptExternal", None, "Scene")
    mrt = ("RenderColorTarget0=ColrTex; RenderColorTarget1=NormTex; RenderColorTarget2=ViewTex;"
           " RenderDepthStencilTarget=DepthBuffer; ClearSetColor=ClearColor; ClearSetDepth=ClearDepth;"
           " Clear=Color0; Clear=Color1; Clear=Color2; Clear=Depth; Draw=Geometry;")
    out = ok(mrt, "pass")
    assert [c for c in out if c[0] == "RenderColorTarget"] == [
        ("RenderColorTarget", 0, "ColrTex"), ("RenderColorTarget", 1, "NormTex"), ("RenderColorTarget", 2, "ViewTex")]
    assert [c[2] for c in out if c[0] == "Clear"] == ["Color0", "Color1", "Color2", "Depth"]


def test_shadow_pass_with_render_port():
    assert ok("RenderPort=SpotLight0; RenderColorTarget0=ShadColorTex; RenderDepthStencilTarget=ShadDepthTex;"
              " ClearSetDepth=ClearDepth; Clear=Depth; Draw=geometry;", "pass")[-1] == ("Draw", None, "Geometry")
    assert ok("RenderPort=; Draw=Geometry;", "pass")[0] == ("RenderPort", None, "")


def test_case_whitespace_and_empty_commands():
    assert ok("  renderCOLORtarget1 = Tex ;; ; draw=GEOMETRY ;  ", "pass") == [
        ("RenderColorTarget", 1, "Tex"), ("Draw", None, "Geometry")]
    assert ok("", "pass") == []
    assert ok(" ; ;", "technique") == []
    assert ok("Pass=p1\n;\tPass=p2", "technique") == [("Pass", None, "p1"), ("Pass", None, "p2")]
    assert ok("Clear=DEPTH0; Clear=stencil", "technique") == [("Clear", None, "Depth0"), ("Clear", None, "Stencil")]


def test_hint_is_valid_everywhere():
    for where in ("global", "technique", "pass"):
        assert ok("Hint=whatever you like", where) == [("Hint", None, "whatever you like")]


def test_spans_cover_each_command():
    commands, _ = parse("Clear=Color; Draw=Buffer", "pass")
    assert [c.span.text for c in commands] == ["Clear=Color", "Draw=Buffer"]
    assert commands[0] == ScriptCommand("Clear", None, "Color")  # spans do not take part in equality


# --------------------------------------------------------------------------- diagnostics


def test_unknown_command_suggests_the_nearest():
    assert error_of("RenderColourTarget0=Tex; Draw=Buffer;", "pass") == (
        "t.fx:1:18: error: unknown Script command 'RenderColourTarget0'; did you mean 'RenderColorTarget0'? "
        "[script-unknown-command]\n"
        'string Script = "RenderColourTarget0=Tex; Draw=Buffer;";\n'
        "                 ^~~~~~~~~~~~~~~~~~~")
    assert error_of("Clear=Color; Darw=Buffer;", "pass") == (
        "t.fx:1:31: error: unknown Script command 'Darw'; did you mean 'Draw'? [script-unknown-command]\n"
        'string Script = "Clear=Color; Darw=Buffer;";\n'
        "                              ^~~~")
    assert error_of("Frobnicate=1", "pass") == (
        "t.fx:1:18: error: unknown Script command 'Frobnicate' [script-unknown-command]\n"
        'string Script = "Frobnicate=1";\n'
        "                 ^~~~~~~~~~")


def test_misplaced_commands():
    assert error_of("Clear=Color; Draw=Buffer;", "technique") == (
        "t.fx:1:31: error: Draw is not allowed in a technique script; it belongs in pass scripts [script-misplaced]\n"
        'string Script = "Clear=Color; Draw=Buffer;";\n'
        "                              ^~~~")
    assert error_of("Pass=p0", "pass") == (
        "t.fx:1:18: error: Pass is not allowed in a pass script; it belongs in technique scripts [script-misplaced]\n"
        'string Script = "Pass=p0";\n'
        "                 ^~~~")
    assert error_of("Technique=Main", "technique") == (
        "t.fx:1:18: error: Technique is not allowed in a technique script; it belongs in the global script "
        "[script-misplaced]\n"
        'string Script = "Technique=Main";\n'
        "                 ^~~~~~~~~")
    assert error_of("Clear=Color", "global") == (
        "t.fx:1:18: error: Clear is not allowed in the global script; it belongs in technique scripts and "
        "pass scripts [script-misplaced]\n"
        'string Script = "Clear=Color";\n'
        "                 ^~~~~")


def test_bad_values_point_at_the_value():
    assert error_of("Clear=Colour;", "pass") == (
        "t.fx:1:24: error: Clear= expects Color, Depth or Stencil (with an optional index), not 'Colour' "
        "[script-bad-value]\n"
        'string Script = "Clear=Colour;";\n'
        "                       ^~~~~~")
    assert error_of("Draw = Quad ;", "pass") == (
        "t.fx:1:25: error: Draw= expects Geometry, Buffer or Scene, not 'Quad' [script-bad-value]\n"
        'string Script = "Draw = Quad ;";\n'
        "                        ^~~~")
    assert error_of("ScriptExternal=depth;", "technique") == (
        "t.fx:1:33: error: ScriptExternal= expects Color, Scene or nothing, not 'depth' [script-bad-value]\n"
        'string Script = "ScriptExternal=depth;";\n'
        "                                ^~~~~")
    assert error_of("Clear=Color4", "pass") == (
        "t.fx:1:24: error: Clear=Color: the index must be between 0 and 3 [script-bad-value]\n"
        'string Script = "Clear=Color4";\n'
        "                       ^~~~~~")
    assert error_of("Clear=Depth1", "pass").splitlines()[0] == (
        "t.fx:1:24: error: Clear=Depth: the index must be 0 [script-bad-value]")
    assert error_of("Draw=Buffer2", "pass").splitlines()[0] == (
        "t.fx:1:23: error: Draw=Buffer takes no index [script-bad-value]")


def test_missing_and_malformed_values():
    assert error_of("Pass=;", "technique") == (
        "t.fx:1:18: error: Pass= needs a pass name [script-bad-value]\n"
        'string Script = "Pass=;";\n'
        "                 ^~~~~")
    assert error_of("Draw", "pass").splitlines()[0] == (
        "t.fx:1:18: error: Draw= expects Geometry, Buffer or Scene, not '' [script-bad-value]")
    assert error_of("ClearSetColor=gClear Color", "pass").splitlines()[0] == (
        "t.fx:1:32: error: ClearSetColor= expects a parameter name, not 'gClear Color' [script-bad-value]")
    assert error_of("LoopByCount=n; LoopEnd=now;", "pass").splitlines()[0] == (
        "t.fx:1:41: error: LoopEnd takes no value [script-bad-value]")
    assert error_of("Technique=?Main:Main10", "global").splitlines()[0] == (
        "t.fx:1:28: error: Technique= has a malformed choice '?Main:Main10': expected Selector?Option0:Option1 "
        "[script-bad-value]")
    assert error_of("Draw=bQuad?Buffer:Mesh", "pass").splitlines()[0] == (
        "t.fx:1:23: error: Draw= expects Geometry, Buffer or Scene, not 'Mesh' [script-bad-value]")
    assert ok("Draw=bQuad?buffer:geometry", "pass") == [("Draw", None, "bQuad?Buffer:Geometry")]
    assert error_of("=Buffer", "pass").splitlines()[0] == (
        "t.fx:1:18: error: a Script command needs a name before '=' [script-unknown-command]")


def test_bad_command_indices():
    assert error_of("RenderColorTarget4=Tex", "pass") == (
        "t.fx:1:18: error: RenderColorTarget index must be between 0 and 3 [script-bad-index]\n"
        'string Script = "RenderColorTarget4=Tex";\n'
        "                 ^~~~~~~~~~~~~~~~~~")
    assert error_of("Draw1=Buffer", "pass").splitlines()[0] == (
        "t.fx:1:18: error: Draw takes no index [script-bad-index]")


def test_loop_structure():
    assert error_of("LoopByCount=n; Pass=p;", "technique") == (
        "t.fx:1:18: error: LoopByCount without a matching LoopEnd [script-unclosed-loop]\n"
        'string Script = "LoopByCount=n; Pass=p;";\n'
        "                 ^~~~~~~~~~~~~")
    assert error_of("Pass=p; LoopEnd;", "technique") == (
        "t.fx:1:26: error: LoopEnd without a matching LoopByCount [script-misplaced]\n"
        'string Script = "Pass=p; LoopEnd;";\n'
        "                         ^~~~~~~")
    assert error_of("LoopGetIndex=i; Pass=p;", "technique") == (
        "t.fx:1:18: error: LoopGetIndex is only allowed between LoopByCount and LoopEnd [script-misplaced]\n"
        'string Script = "LoopGetIndex=i; Pass=p;";\n'
        "                 ^~~~~~~~~~~~")
    # a loop whose count is wrong is reported once; its LoopEnd is no second error
    commands, errors = parse("LoopByCount=; Pass=p; LoopEnd;", "technique")
    assert [e.splitlines()[0] for e in errors] == [
        "t.fx:1:18: error: LoopByCount= needs a parameter name [script-bad-value]"]
    assert [c.command for c in commands] == ["Pass", "LoopEnd"]


def test_erroneous_commands_are_left_out_and_the_rest_kept():
    commands, errors = parse("Clear=Color; Darw=Buffer; Pass=x; LoopByCount=n; Draw=Buffer;", "pass")
    assert [c.command for c in commands] == ["Clear", "Draw"]
    assert [e.splitlines()[0].rsplit("[", 1)[1] for e in errors] == [
        "script-unknown-command]", "script-misplaced]", "script-unclosed-loop]"]


def test_span_falls_back_to_the_whole_string():
    # a literal with an escape: offsets inside the value no longer match the source
    src = 'string Script = "Draw=Quad;\\n";'
    f = SourceManager().add("t.fx", src)
    span = Span(f, src.index('"'), src.rindex('"') + 1)
    diags = Diagnostics()
    parse_script("Draw=Quad;\n", span, diags, where="pass")
    assert render(diags.items[0]) == (
        "t.fx:1:17: error: Draw= expects Geometry, Buffer or Scene, not 'Quad' [script-bad-value]\n"
        'string Script = "Draw=Quad;\\n";\n'
        "                ^~~~~~~~~~~~~~")
    # adjacent literals concatenated: the span is the whole annotation value
    src = 'string Script = "Pass=a;" "Darw=Buffer;";'
    f = SourceManager().add("t.fx", src)
    span = Span(f, src.index('"'), src.rindex('"') + 1)
    diags = Diagnostics()
    parse_script("Pass=a;Darw=Buffer;", span, diags, where="technique")
    assert render(diags.items[0]).splitlines()[0] == (
        "t.fx:1:17: error: unknown Script command 'Darw'; did you mean 'Draw'? [script-unknown-command]")


def test_no_span_at_all():
    diags = Diagnostics()
    assert parse_script("Draw=Quad", None, diags, where="pass") == ()
    assert render(diags.items[0]) == (
        "fxc: error: Draw= expects Geometry, Buffer or Scene, not 'Quad' [script-bad-value]")


@pytest.mark.parametrize("text", [
    "=", "==", ";;=;;", "?", "Technique=?", "Technique=a?", "Pass=a?b:", "Clear=?:", "LoopEnd",
    "RenderColorTarget99999999999999999999=x", "Clear=Color99999999999999999", "\x00", "Draw=\u00e9",
    "RenderColorTarget=a?b:c", "0=1", "Pass=" + "x" * 5000, "LoopByCount=a;" * 50,
])
def test_never_raises(text):
    for where in ("global", "technique", "pass"):
        parse_script(text, None, Diagnostics(), where=where)
        parse(text.replace('"', ""), where)


def test_where_must_be_known():
    with pytest.raises(ValueError):
        parse_script("Pass=p", None, Diagnostics(), where="effect")
