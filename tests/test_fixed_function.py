"""Passes without a vertex shader (Direct3D 9's fixed-function vertex processing): fxc compiles a
vertex shader of its own; the runtime draws it with the transforms from the pass's states or the
host's SAS matrices, and the vertex colours from the mesh or Direct3D's defaults."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from check_helpers import diags
from fxc.diagnostics import render_all
from fxc.pipeline import compile_source
from fxc.runtime import meshes
from fxc.runtime.runner import EffectRunner

CLEAR = (51, 51, 64, 255)  # the runtime's background

QUADRANTS = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]],
                      [[0, 0, 255, 255], [255, 255, 255, 255]]], "u1")  # row 0 is the top

SPRITE = """
texture Tex < string ResourceName = "q.png"; >;
sampler2D S = sampler_state { Texture = <Tex>; MinFilter = Point; MagFilter = Point; MipFilter = None;
                              AddressU = Clamp; AddressV = Clamp; };
float4x4 Move;
float4x4 Identity = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};
float4 SpritePS(float4 color : COLOR0, float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv) * color; }
technique Placed
{
    pass P
    {
        Lighting = FALSE; CullMode = None;
        WorldTransform[0] = <Move>; ViewTransform = <Identity>; ProjectionTransform = <Identity>;
        PixelShader = compile ps_2_0 SpritePS();
    }
}

float4x4 WVP : WorldViewProjection;
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; };
V ReferenceVS(float4 p : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = mul(p, WVP); o.uv = uv; return o; }
float4 ReferencePS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S, uv); }
technique Host { pass P { Lighting = FALSE; PixelShader = compile ps_2_0 SpritePS(); } }
technique Reference { pass P { VertexShader = compile vs_2_0 ReferenceVS(); PixelShader = compile ps_2_0 ReferencePS(); } }
"""


@pytest.fixture
def sprite(tmp_path):
    Image.fromarray(QUADRANTS, "RGBA").save(tmp_path / "q.png")
    path = tmp_path / "sprite.fx"
    path.write_text(SPRITE)
    return str(path)


def _square(colour) -> meshes.Mesh:
    """A square from (-0.5, -0.5) to (0.5, 0.5) in clip space, uv (0,0) at its top-left, one colour."""
    pos = np.array([(-0.5, 0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5)], "f4")
    uv = np.array([(0, 0), (1, 0), (0, 1), (1, 1)], "f4")
    return meshes.Mesh("square", {"POSITION0": pos, "TEXCOORD0": uv, "COLOR0": np.tile(np.array(colour, "f4"), (4, 1))},
                       None, "triangle_strip")


def test_texture_times_vertex_colour_where_the_world_transform_puts_it(sprite):
    """The pixel-shader-only pass draws the square moved right by 0.5 (WorldTransform[0] = <Move>,
    a row-vector translation), each pixel the point-sampled texel times the vertex colour."""
    colour = (1.0, 0.5, 0.25, 1.0)
    runner = EffectRunner(sprite, size=(16, 16), mesh=_square(colour))
    move = np.eye(4)
    move[3, 0] = 0.5
    frame = runner.render("Placed", params={"Move": move})
    runner.release()
    assert frame.warnings == []
    expected = np.empty((16, 16, 4))
    expected[:] = CLEAR
    # clip x 0 .. 1 is columns 8-15, clip y 0.5 .. -0.5 rows 4-11; uv across the square
    for row in range(4, 12):
        for col in range(8, 16):
            u, v = (col - 8 + 0.5) / 8, (row - 4 + 0.5) / 8
            expected[row, col] = QUADRANTS[int(v * 2), int(u * 2)] * np.array(colour)
    assert np.abs(frame.image.astype(float) - expected).max() <= 1.0


def test_host_transforms_draw_what_a_vertex_shader_with_the_sas_matrices_draws(sprite):
    """Without transform states the host's World, View and Projection apply (fxc_ff_world : WORLD,
    ...), and a mesh without colours gives COLOR0 Direct3D's opaque white."""
    runner = EffectRunner(sprite, size=(48, 48), mesh="sphere")
    host, reference = runner.render("Host"), runner.render("Reference")
    runner.release()
    assert host.warnings == [] and reference.warnings == []
    drawn = (reference.image != np.array(CLEAR, "u1")).any(axis=2)
    assert 300 < drawn.sum() < 48 * 48
    assert np.array_equal(host.image, reference.image)


def _compile(src: str, target: str = "glsl330"):
    r = compile_source(src, "t.fx", target)
    assert r.ok, render_all(r.diags)
    return r


SPRITE_PS = """
sampler TextureSampler : register(s0);
float4 PS(float4 color : COLOR0, float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TextureSampler, uv) * color; }
"""


def test_reflection_names_the_fixed_function_vertex_shader_and_its_uniforms():
    src = SPRITE_PS + """
row_major float4x4 Placement : World;
static const float4x4 Flat = { 1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.5, 0,  0, 0, 0.5, 1 };
technique T { pass P { Lighting = FALSE; WorldTransform[0] = (Placement); ProjectionTransform = (Flat);
                       PixelShader = compile ps_2_0 PS(); } }"""
    p = _compile(src).reflection()["techniques"][0]["passes"][0]
    vertex = p["stages"]["vertex"]
    assert vertex["fixed_function"] is True and vertex["entry"] == "fxc_ff_vs"
    world, view, projection = vertex["transforms"]
    assert world == {"state": "WorldTransform", "glsl": "u_fxc1_ff1_world", "source": "parameter",
                     "parameter": "Placement", "semantic": "World"}
    assert view == {"state": "ViewTransform", "glsl": "u_fxc1_ff1_view", "source": "host", "semantic": "VIEW"}
    assert projection["source"] == "constant" and projection["glsl"] is None
    assert projection["value"][2] == [0.0, 0.0, 0.5, 0.0]
    uniforms = {u["glsl"]: u for u in p["uniforms"]}
    assert set(uniforms) == {"u_fxc1_ff1_world", "u_fxc1_ff1_view"}
    assert (uniforms["u_fxc1_ff1_world"]["parameter"], uniforms["u_fxc1_ff1_world"]["row_major"]) == ("Placement", True)
    assert uniforms["u_fxc1_ff1_view"]["semantic"] == "VIEW"
    assert uniforms["u_fxc1_ff1_view"]["fixed_function"] == "ViewTransform"
    inputs = {i["semantic"]: i for i in p["vertex_inputs"]}
    assert list(inputs) == ["POSITION0", "COLOR0", "TEXCOORD0"]
    assert inputs["COLOR0"]["default"] == [1.0, 1.0, 1.0, 1.0] and "default" not in inputs["TEXCOORD0"]


def test_the_vertex_shader_writes_exactly_what_the_pixel_shader_reads():
    src = """float4 PS(float2 detail : TEXCOORD3, float4 spec : COLOR1, float4 f : VPOS) : COLOR0 { return spec + detail.xyxy + f; }
technique T { pass P { Lighting = FALSE; PixelShader = compile ps_3_0 PS(); } }"""
    vs = _compile(src).passes[0].sources["vs"]
    assert "out vec4 v_TEXCOORD3;" in vs and "out vec4 v_COLOR1;" in vs
    assert [line for line in vs.splitlines() if line.startswith("out ")] == ["out vec4 v_TEXCOORD3;", "out vec4 v_COLOR1;"]


@pytest.mark.parametrize("target", ["es300", "glsl450", "spirv"])
def test_every_target_compiles_the_pass(target):
    r = _compile(SPRITE_PS + "technique T { pass P { Lighting = FALSE; PixelShader = compile ps_2_0 PS(); } }", target)
    assert set(r.passes[0].sources) == {"vs", "ps"}
    if target == "spirv":
        assert set(r.passes[0].spirv) == {"vs", "ps"}


WARNINGS = [
    ("lighting_left_on",
     SPRITE_PS + "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
     "t.fx:4:15: warning: pass 'P' of technique 'T': fixed-function lighting is not emulated: with Lighting left at "
     "TRUE (Direct3D's default), Direct3D 9 computes COLOR0 from the material and the lights; fxc passes the vertex's "
     "colours through, as with Lighting = FALSE (set Lighting = FALSE to say so) [fixed-function]\n"
     "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n"
     "              ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n"
     "t.fx:3:11: note: the pixel shader reads COLOR0 here\n"
     "float4 PS(float4 color : COLOR0, float2 uv : TEXCOORD0) : COLOR0 { return tex2D(TextureSampler, uv) * color; }\n"
     "          ^~~~~~~~~~~~~~~~~~~~~\n"),
    ("lighting_without_colours_is_silent",
     "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return uv.xyxy; }\n"
     "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }",
     ""),
    ("states_not_emulated",
     "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return uv.xyxy; }\n"
     "float4x4 M;\n"
     "technique T { pass P { FogVertexMode = Linear; VertexBlend = Tweening; TexCoordIndex[0] = 1; WorldTransform[2] = <M>; PixelShader = compile ps_2_0 PS(); } }",
     "t.fx:3:24: warning: 'FogVertexMode' (fixed-function fog) is not emulated by fxc's fixed-function vertex shader "
     "for pass 'P' of technique 'T': it has no effect [fixed-function]\n"
     "technique T { pass P { FogVertexMode = Linear; VertexBlend = Tweening; TexCoordIndex[0] = 1; WorldTransform[2] = <M>; PixelShader = compile ps_2_0 PS(); } }\n"
     "                       ^~~~~~~~~~~~~~~~~~~~~~~\n"
     "t.fx:3:48: warning: 'VertexBlend' (fixed-function vertex blending) is not emulated by fxc's fixed-function vertex "
     "shader for pass 'P' of technique 'T': it has no effect [fixed-function]\n"
     "technique T { pass P { FogVertexMode = Linear; VertexBlend = Tweening; TexCoordIndex[0] = 1; WorldTransform[2] = <M>; PixelShader = compile ps_2_0 PS(); } }\n"
     "                                               ^~~~~~~~~~~~~~~~~~~~~~~\n"
     "t.fx:3:72: warning: 'TexCoordIndex[0] = 1' is not emulated by fxc's fixed-function vertex shader for pass 'P' of "
     "technique 'T': TEXCOORD0 is the vertex's TEXCOORD0, untransformed [fixed-function]\n"
     "technique T { pass P { FogVertexMode = Linear; VertexBlend = Tweening; TexCoordIndex[0] = 1; WorldTransform[2] = <M>; PixelShader = compile ps_2_0 PS(); } }\n"
     "                                                                       ^~~~~~~~~~~~~~~~~~~~~\n"
     "t.fx:3:94: warning: 'WorldTransform[2]' is a vertex blending matrix, which fxc's fixed-function vertex shader "
     "does not emulate (it applies WorldTransform[0]) [fixed-function]\n"
     "technique T { pass P { FogVertexMode = Linear; VertexBlend = Tweening; TexCoordIndex[0] = 1; WorldTransform[2] = <M>; PixelShader = compile ps_2_0 PS(); } }\n"
     "                                                                                             ^~~~~~~~~~~~~~~~~~~~~~~~\n"),
    ("states_at_their_defaults_are_silent",
     "float4 PS(float2 uv : TEXCOORD1) : COLOR0 { return uv.xyxy; }\n"
     "technique T { pass P { TexCoordIndex[1] = 1; TextureTransformFlags[1] = Disable; FogEnable = FALSE; "
     "VertexBlend = Disable; SpecularEnable = FALSE; PixelShader = compile ps_2_0 PS(); } }",
     ""),
    ("shader_model_3_pixel_shader",
     "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return uv.xyxy; }\n"
     "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }",
     "t.fx:2:38: warning: pass 'P' of technique 'T' has a ps_3_0 pixel shader and no vertex shader: Direct3D 9 draws "
     "shader model 3 only with a vs_3_0 vertex shader, not with fixed-function vertex processing; fxc draws it with "
     "its fixed-function vertex shader [fixed-function]\n"
     "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n"
     "                                     ^~~~~~~~~~~~~~~~~~~\n"),
]


@pytest.mark.parametrize("name, src, expected", WARNINGS, ids=[w[0] for w in WARNINGS])
def test_warnings(name, src, expected):
    assert diags(src) == expected
    _compile(src)


def test_runtime_warns_only_for_the_states_it_leaves_out(tmp_path):
    """The transform states and Lighting = FALSE are the fixed-function shader's work; a fog state
    set in the pass is still reported as not honoured."""
    path = tmp_path / "f.fx"
    path.write_text("""float4x4 Identity = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};
float4 PS(float4 c : COLOR0) : COLOR0 { return c; }
technique T { pass P { Lighting = FALSE; WorldTransform[0] = <Identity>; ViewTransform = <Identity>;
                       ProjectionTransform = <Identity>; FogVertexMode = Linear; PixelShader = compile ps_2_0 PS(); } }""")
    runner = EffectRunner(str(path), size=(4, 4), mesh="quad")
    frame = runner.render()
    runner.release()
    assert frame.warnings == ["technique 'T', pass 'P': render state 'FogVertexMode = Linear' is not honoured by this runtime"]
    assert (frame.image == 255).all()  # the full-screen quad, diffuse white
