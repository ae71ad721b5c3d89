"""The runtime as FX Composer ran effects: DXSAS scripts with render targets (sized by ratio and
by Dimensions, multiple render targets, persistent across frames), clears, loops, the default
scene of ScriptExternal, and the render-state families read back from the GPU (blending, depth,
depth bias, stencil, scissor, colour masks, D3D10 state objects)."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from fxc.cli import main
from fxc.runtime.runner import EffectRunner, RenderError

QUAD = """
struct Q { float4 pos : POSITION; float2 uv : TEXCOORD0; };
Q QuadVS(float4 p : POSITION, float2 uv : TEXCOORD0) { Q o; o.pos = float4(p.xy, DEPTH, 1); o.uv = uv; return o; }
"""


def effect(tmp_path, body: str, depth: float = 0.0, name: str = "e.fx") -> str:
    path = tmp_path / name
    path.write_text(QUAD.replace("DEPTH", repr(depth)) + body)
    return str(path)


def run(path: str, size=(8, 8), frames: int = 1, **kw):
    runner = EffectRunner(path, size=size, mesh=kw.pop("mesh", "quad"), scissor=kw.pop("scissor", None))
    try:
        frame = None
        for _ in range(frames):
            frame = runner.render(kw.get("technique"), kw.get("params"))
        return frame, runner.target_images(), runner.allocations()
    finally:
        runner.release()


def pass_(name: str, ps: str, script: str = "Draw=Buffer;", states: str = "ZEnable = false; CullMode = None;") -> str:
    return (f'pass {name} < string Script = "{script}"; > {{ VertexShader = compile vs_3_0 QuadVS(); '
            f"PixelShader = compile ps_3_0 {ps}; {states} }}")


# ------------------------------------------------------------------ scripts and targets

DOWNSAMPLE = """
texture Full : RENDERCOLORTARGET < float2 ViewportRatio = {1, 1}; string Format = "A8R8G8B8"; >;
texture Quarter : RENDERCOLORTARGET < float2 ViewportRatio = {0.25, 0.25}; string Format = "A16B16G16R16F"; >;
texture Fixed : RENDERCOLORTARGET < int2 Dimensions = {3, 5}; string Format = "X8R8G8B8"; >;
texture QuarterDepth : RENDERDEPTHSTENCILTARGET < float2 ViewportRatio = {0.25, 0.25}; >;
sampler2D QuarterS = sampler_state { Texture = <Quarter>; MinFilter = Point; MagFilter = Point; AddressU = Clamp; AddressV = Clamp; };
sampler2D FullS = sampler_state { Texture = <Full>; MinFilter = Point; MagFilter = Point; AddressU = Clamp; AddressV = Clamp; };
float4 Gray = {0.5, 0.5, 0.5, 0.5};
float4 UV(Q i) : COLOR { return float4(i.uv, 0, 1); }
float4 ReadQuarter(Q i) : COLOR { return tex2D(QuarterS, i.uv); }
float4 ReadFull(Q i) : COLOR { return tex2D(FullS, i.uv) * 2; }
technique T < string Script = "ClearSetColor=Gray; RenderColorTarget0=Full; Clear=Color; Pass=Down; Pass=Up; Pass=Back;"; >
{
    PASS_DOWN
    PASS_UP
    PASS_BACK
}
"""


def test_a_multi_pass_script_with_down_sampled_targets_and_what_it_allocated(tmp_path):
    body = (DOWNSAMPLE.replace("PASS_DOWN", pass_("Down", "UV()", "RenderColorTarget0=Quarter;RenderDepthStencilTarget=QuarterDepth;Draw=Buffer;"))
            .replace("PASS_UP", pass_("Up", "ReadQuarter()", "RenderColorTarget0=Full;RenderDepthStencilTarget=;Draw=Buffer;"))
            .replace("PASS_BACK", pass_("Back", "ReadFull()", "RenderColorTarget0=;Draw=Buffer;")))
    frame, targets, alloc = run(effect(tmp_path, body), size=(16, 16))
    q = targets["Quarter"]
    assert q.shape == (4, 4, 4) and q.dtype == np.float16
    # the quarter target holds the uv of its 4x4 pixel centres, top row first (not flipped)
    assert np.allclose(q[..., 0], [[0.125, 0.375, 0.625, 0.875]] * 4, atol=1e-3)
    assert np.allclose(q[:, 0, 1], [0.125, 0.375, 0.625, 0.875], atol=1e-3)
    # Full: the quarter target magnified with point sampling; the back buffer doubles it
    full = targets["Full"].astype(float) / 255
    assert np.allclose(full[0, 0, :2], [0.125, 0.125], atol=1 / 255)
    assert np.allclose(full[15, 15, :2], [0.875, 0.875], atol=1 / 255)
    img = frame.image.astype(float) / 255
    assert np.allclose(img[0, 0, :3], [0.25, 0.25, 0.0], atol=2 / 255)
    assert np.allclose(img[15, 15, :2], [1.0, 1.0], atol=2 / 255)
    sizes = {n: t["size"] for n, t in alloc["targets"]["targets"].items()}
    assert sizes == {"Full": [16, 16], "Quarter": [4, 4], "Fixed": [3, 5], "QuarterDepth": [4, 4]}
    assert alloc["targets"]["bytes"] == 16 * 16 * 4 + 4 * 4 * 8 + 3 * 5 * 4 + 4 * 4 * 4
    assert alloc["pool"]["in_use"] == 2  # the runtime's back buffer and its depth-stencil surface
    assert not frame.warnings


def test_x8_targets_read_alpha_one_and_clears_use_clear_set_values(tmp_path):
    body = """
texture X : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = "X8R8G8B8"; >;
sampler2D XS = sampler_state { Texture = <X>; MinFilter = Point; MagFilter = Point; };
float4 C = {0.2, 0.4, 0.6, 0.0};
float4 Read(Q i) : COLOR { return tex2D(XS, i.uv); }
technique T < string Script = "RenderColorTarget0=X; ClearSetColor=C; Clear=Color; RenderColorTarget0=; Pass=P;"; >
{ PASS }
""".replace("PASS", pass_("P", "Read()"))
    frame, targets, _ = run(effect(tmp_path, body))
    assert np.allclose(frame.image[2, 2] / 255, [0.2, 0.4, 0.6, 1.0], atol=1 / 255)


def test_loops_run_their_body_count_times_with_the_index(tmp_path):
    body = """
texture Acc : RENDERCOLORTARGET < int2 Dimensions = {2, 2}; string Format = "A32B32G32R32F"; >;
int Count = 4;
float Index = -1;
float4 Add(Q i) : COLOR { return float4(1, Index, Index * Index, 0); }
technique T < string Script = "RenderColorTarget0=Acc; Clear=Color; LoopByCount=Count; LoopGetIndex=Index; Pass=P; LoopEnd;"; >
{ PASS }
""".replace("PASS", pass_("P", "Add()", states="ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One;"))
    _, targets, _ = run(effect(tmp_path, body))
    assert np.allclose(targets["Acc"][0, 0], [4, 0 + 1 + 2 + 3, 0 + 1 + 4 + 9, 0])
    _, targets, _ = run(effect(tmp_path, body), params={"Count": 0})
    assert np.allclose(targets["Acc"][0, 0], 0)


PING_PONG = """
texture A : RENDERCOLORTARGET < int2 Dimensions = {2, 2}; string Format = "A32B32G32R32F"; >;
texture B : RENDERCOLORTARGET < int2 Dimensions = {2, 2}; string Format = "A32B32G32R32F"; >;
sampler2D AS = sampler_state { Texture = <A>; MinFilter = Point; MagFilter = Point; };
sampler2D BS = sampler_state { Texture = <B>; MinFilter = Point; MagFilter = Point; };
bool Reset : FXCOMPOSER_RESETPULSE;
float4 Step(Q i) : COLOR { return tex2D(AS, i.uv) + float4(1, 0.5, 0, 0); }
float4 Copy(Q i) : COLOR { return tex2D(BS, i.uv); }
float4 Show(Q i) : COLOR { return tex2D(AS, i.uv) / 8; }
technique T < string Script = "LoopByCount=Reset; RenderColorTarget0=A; Clear=Color; LoopEnd; Pass=AB; Pass=BA; RenderColorTarget0=; Pass=Show;"; >
{ PASSES }
"""


def test_a_ping_pong_pair_keeps_its_contents_from_frame_to_frame(tmp_path):
    body = PING_PONG.replace("PASSES", pass_("AB", "Step()", "RenderColorTarget0=B;Draw=Buffer;")
                             + pass_("BA", "Copy()", "RenderColorTarget0=A;Draw=Buffer;") + pass_("Show", "Show()"))
    path = effect(tmp_path, body)
    for frames in (1, 3):
        frame, targets, _ = run(path, frames=frames)
        assert np.allclose(targets["A"][..., :2], [frames, frames / 2]), frames
        assert np.allclose(frame.image[0, 0, :2] / 255, [frames / 8, frames / 16], atol=1 / 255)


def test_multiple_render_targets_and_per_slot_clears(tmp_path):
    body = """
texture C0 : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = "A32B32G32R32F"; >;
texture C1 : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = "R32F"; >;
sampler2D S1 = sampler_state { Texture = <C1>; MinFilter = Point; MagFilter = Point; };
float4 Five = {5, 5, 5, 5};
struct Two { float4 a : COLOR0; float4 b : COLOR1; };
Two Write(Q i) { Two o; o.a = float4(i.uv, 1, 1); o.b = float4(i.uv.x * 10, 7, 7, 7); return o; }
float4 Read(Q i) : COLOR { return tex2D(S1, i.uv) / 8; }
technique T < string Script = "RenderColorTarget0=C0; RenderColorTarget1=C1; ClearSetColor=Five; Clear=Color1; Pass=W; RenderColorTarget0=; Pass=R;"; >
{ PASSES }
""".replace("PASSES", pass_("W", "Write()", "Clear=Color0; Draw=Buffer;") + pass_("R", "Read()"))
    frame, targets, _ = run(effect(tmp_path, body), size=(4, 4))
    assert np.allclose(targets["C0"][0, :, 0], [0.125, 0.375, 0.625, 0.875])
    assert targets["C1"].shape == (4, 4, 1) and np.allclose(targets["C1"][0, :, 0], [1.25, 3.75, 6.25, 8.75])
    # R32F samples as (r, 1, 1, 1), Direct3D's rule for missing channels
    assert np.allclose(frame.image[0, 0] / 255, [1.25 / 8, 1 / 8, 1 / 8, 1 / 8], atol=1 / 255)


def test_vpos_grows_downwards_and_the_back_buffer_is_stored_top_row_first(tmp_path):
    body = """
float2 Size : VIEWPORTPIXELSIZE;
float4 Pos(float2 vpos : VPOS) : COLOR { return float4(vpos / Size, 0, 1); }
technique T { PASS }
""".replace("PASS", pass_("P", "Pos()"))
    frame, _, _ = run(effect(tmp_path, body), size=(8, 4))
    img = frame.image.astype(float) / 255
    # Direct3D 9's VPOS is the pixel's integer position, counted from the top-left
    assert np.allclose(img[0, 0, :2], [0, 0], atol=1 / 255)
    assert np.allclose(img[3, 7, :2], [7 / 8, 3 / 4], atol=1 / 255)
    assert np.allclose(img[1, 0, :2], [0, 1 / 4], atol=1 / 255)


def test_script_external_renders_the_default_scene_into_the_bound_target(tmp_path):
    body = """
texture Scene : RENDERCOLORTARGET < float2 ViewportRatio = {1, 1}; >;
texture SceneDepth : RENDERDEPTHSTENCILTARGET < float2 ViewportRatio = {1, 1}; >;
sampler2D SS = sampler_state { Texture = <Scene>; MinFilter = Point; MagFilter = Point; };
float4 Invert(Q i) : COLOR { return float4(1 - tex2D(SS, i.uv).rgb, 1); }
technique T < string Script = "RenderColorTarget0=Scene; RenderDepthStencilTarget=SceneDepth; Clear=Color; Clear=Depth; ScriptExternal=color; Pass=P;"; >
{ PASS }
""".replace("PASS", pass_("P", "Invert()", "RenderColorTarget0=; RenderDepthStencilTarget=; Draw=Buffer;"))
    frame, targets, _ = run(effect(tmp_path, body), size=(64, 64), mesh="sphere")
    scene = targets["Scene"]
    assert scene[..., :3].std() > 20                      # a picture, not a clear colour
    assert np.abs(frame.image[..., :3].astype(int) - (255 - scene[..., :3].astype(int))).max() <= 1
    assert not (scene[32, 32, :3] == scene[0, 0, :3]).all()  # the mesh in front of the backdrop


def test_script_mistakes_are_errors_naming_the_technique(tmp_path):
    body = """
texture C1 : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; >;
float4 White(Q i) : COLOR { return 1; }
technique T < string Script = "RenderColorTarget1=C1; Pass=P;"; > { PASS }
""".replace("PASS", pass_("P", "White()"))
    with pytest.raises(RenderError, match="technique 'T': RenderColorTarget1=C1 while slot 0 is the back buffer"):
        run(effect(tmp_path, body))


def test_render_targets_too_large_are_diagnosed(tmp_path):
    body = """
texture Huge : RENDERCOLORTARGET < int2 Dimensions = {100000, 4}; >;
float4 White(Q i) : COLOR { return 1; }
technique T { PASS }
""".replace("PASS", pass_("P", "White()"))
    with pytest.raises(RenderError, match=r"render target 'Huge': Dimensions 100000x4 are outside 1\.\.16384"):
        run(effect(tmp_path, body))


def test_dump_targets_writes_every_target(tmp_path):
    body = PING_PONG.replace("PASSES", pass_("AB", "Step()", "RenderColorTarget0=B;Draw=Buffer;")
                             + pass_("BA", "Copy()", "RenderColorTarget0=A;Draw=Buffer;") + pass_("Show", "Show()"))
    path = effect(tmp_path, body)
    out = tmp_path / "dump"
    assert main(["render", path, "--size", "8x8", "--mesh", "quad", "-o", str(tmp_path / "o.png"),
                 "--dump-targets", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["A.png", "B.png"]
    assert Image.open(out / "A.png").size == (2, 2)


# ------------------------------------------------------------------ state families

FLAT = """
float4 Color = {1, 0, 0, 1};
float4 Flat(Q i) : COLOR { return Color; }
"""


def two_draws(first_states: str, second_states: str, second_color="{0, 1, 0, 1}", depth=(0.5, 0.5)) -> str:
    return (FLAT + "float4 Color2 = " + second_color + ";\nfloat4 Flat2(Q i) : COLOR { return Color2; }\n"
            "float4 QVS2(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 o : TEXCOORD0) : POSITION "
            f"{{ o = uv; return float4(p.xy, {depth[1]}, 1); }}\n"
            "technique T {\n"
            f"  pass A {{ VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Flat(); CullMode = None; {first_states} }}\n"
            f"  pass B {{ VertexShader = compile vs_3_0 QVS2(); PixelShader = compile ps_3_0 Flat2(); CullMode = None; {second_states} }}\n"
            "}\n")


@pytest.mark.parametrize("second,expect", [
    ("", (0, 255, 0)),                                    # ZFunc LessEqual: the equal depth passes
    ("ZFunc = Less;", (255, 0, 0)),
    ("ZFunc = Less; DepthBias = -0.001;", (0, 255, 0)),   # pulled towards the viewer
    ("ZFunc = Less; SlopeScaleDepthBias = -1; DepthBias = -0.0001;", (0, 255, 0)),
    ("ZFunc = Greater; DepthBias = 0.001;", (0, 255, 0)),
    ("ZEnable = false;", (0, 255, 0)),
])
def test_depth_test_and_depth_bias(tmp_path, second, expect):
    frame, _, _ = run(effect(tmp_path, two_draws("", second), depth=0.5))
    assert tuple(frame.image[4, 4, :3]) == expect


def test_z_write_disabled_leaves_the_depth_buffer_alone(tmp_path):
    frame, _, _ = run(effect(tmp_path, two_draws("ZWriteEnable = false;", "ZFunc = Greater;", depth=(0.5, 0.6)), depth=0.5))
    # the first draw wrote no depth, so the cleared 1.0 is what the second draw compares with
    assert tuple(frame.image[4, 4, :3]) == (255, 0, 0)
    frame, _, _ = run(effect(tmp_path, two_draws("ZWriteEnable = false;", "ZFunc = Less;", depth=(0.5, 0.6)), depth=0.5))
    assert tuple(frame.image[4, 4, :3]) == (0, 255, 0)


@pytest.mark.parametrize("states,expect", [
    ("AlphaBlendEnable = true; SrcBlend = One; DestBlend = One;", (1.0, 0.5, 0.25)),
    ("AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; BlendOp = RevSubtract;", (1.0, 0.0, 0.0)),
    ("AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; BlendOp = Max;", (1.0, 0.5, 0.25)),
    ("AlphaBlendEnable = true; SrcBlend = BlendFactor; DestBlend = Zero; BlendFactor = 0xFF808080;", (0.0, 0.251, 0.125)),
    ("AlphaBlendEnable = true; SrcBlend = BothSrcAlpha;", (0.75, 0.375, 0.1875)),
    ("ColorWriteEnable = Green;", (1.0, 0.5, 0.0)),
])
def test_blending_and_colour_writes(tmp_path, states, expect):
    # first draw: (1, 0, 0, 1); second: (0, 0.5, 0.25, 0.25) with the states
    frame, _, _ = run(effect(tmp_path, two_draws("", "ZEnable = false; " + states, "{0, 0.5, 0.25, 0.25}")))
    got = frame.image[4, 4, :3] / 255
    want = np.array(expect)
    if "BothSrcAlpha" in states:   # src * 0.25 + dst * 0.75
        want = np.array([0.75, 0.125, 0.0625])
    assert np.allclose(got, want, atol=1.5 / 255), got


def test_separate_alpha_blending(tmp_path):
    body = """
texture T32 : RENDERCOLORTARGET < int2 Dimensions = {2, 2}; string Format = "A32B32G32R32F"; >;
float4 One4 = {1, 1, 1, 1};
float4 Half(Q i) : COLOR { return float4(0.5, 0.5, 0.5, 0.25); }
technique T < string Script = "RenderColorTarget0=T32; ClearSetColor=One4; Clear=Color; Pass=P;"; > { PASS }
""".replace("PASS", pass_("P", "Half()", states="ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; "
                                                  "SeparateAlphaBlendEnable = true; SrcBlendAlpha = Zero; DestBlendAlpha = Zero;"))
    _, targets, _ = run(effect(tmp_path, body))
    assert np.allclose(targets["T32"][0, 0], [1.5, 1.5, 1.5, 0.0])


STENCIL = """
float4 Red(Q i) : COLOR { clip(0.5 - i.uv.x); return float4(1, 0, 0, 1); }
float4 Green(Q i) : COLOR { return float4(0, 1, 0, 1); }
technique T {
  pass Mark { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Red(); ZEnable = false; CullMode = None;
              StencilEnable = true; StencilFunc = Always; StencilPass = Replace; StencilRef = 3; }
  pass Test { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 Green(); ZEnable = false; CullMode = None;
              StencilEnable = true; StencilFunc = FUNC; StencilRef = 3; StencilPass = Keep; }
}
"""


@pytest.mark.parametrize("func,left,right", [("Equal", (0, 255, 0), (0, 0, 0)), ("NotEqual", (255, 0, 0), (0, 255, 0))])
def test_stencil_masks_the_second_pass(tmp_path, func, left, right):
    frame, _, _ = run(effect(tmp_path, STENCIL.replace("FUNC", func)))
    bg = (51, 51, 64)
    assert tuple(frame.image[4, 1, :3]) == left
    assert tuple(frame.image[4, 6, :3]) == (right if right != (0, 0, 0) else bg)


def test_two_sided_stencil_uses_the_ccw_states_for_back_faces(tmp_path):
    # the plane is seen from above (a front face) and, through a mirrored matrix, from behind
    body = """
float4x4 WVP : WorldViewProjection;
float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }
float4 Mark() : COLOR { return float4(1, 0, 0, 1); }
float4 Show() : COLOR { return float4(0, 1, 0, 1); }
technique T {
  pass Mark { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 Mark(); ZEnable = false; CullMode = None;
              StencilEnable = true; TwoSidedStencilMode = true; StencilFunc = Always; StencilPass = Replace; StencilRef = 1;
              CCW_StencilFunc = Always; CCW_StencilPass = Zero; }
  pass Show { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 Show(); ZEnable = false; CullMode = None;
              StencilEnable = true; StencilFunc = Equal; StencilRef = 1; CCW_StencilFunc = Equal; }
}
"""
    path = effect(tmp_path, body)

    def view_from_above(mirror: float) -> np.ndarray:
        m = np.zeros((4, 4))
        m[0, 0], m[2, 1], m[3, 2], m[3, 3] = 0.5 * mirror, -0.5, 0.5, 1.0  # x right, z down the screen
        return m

    front, _, _ = run(path, size=(16, 16), mesh="plane", params={"WVP": view_from_above(1)})
    back, _, _ = run(path, size=(16, 16), mesh="plane", params={"WVP": view_from_above(-1)})
    assert tuple(front.image[8, 8, :3]) == (0, 255, 0)   # clockwise: StencilPass = Replace wrote 1
    assert tuple(back.image[8, 8, :3]) == (255, 0, 0)    # counter-clockwise: CCW_StencilPass = Zero


def test_scissor_limits_drawing_to_the_hosts_rectangle(tmp_path):
    body = FLAT + "technique T { " + pass_("P", "Flat()", states="ZEnable = false; CullMode = None; ScissorTestEnable = true;") + " }"
    frame, _, _ = run(effect(tmp_path, body), scissor=(1, 2, 3, 4))  # left, top, width, height
    red = (frame.image[..., 0] == 255) & (frame.image[..., 1] == 0)
    ys, xs = np.nonzero(red)
    assert (ys.min(), ys.max(), xs.min(), xs.max()) == (2, 5, 1, 3)


D3D10 = """
float4 Red(Q i) : SV_Target { return float4(1, 0, 0, 1); }
float4 Half(Q i) : SV_Target { return float4(0, 0.5, 0, 1); }
Q QuadVS10(float4 p : POSITION, float2 uv : TEXCOORD0) { Q o; o.pos = float4(p.xy, 0.5, 1); o.uv = uv; return o; }
BlendState Add { BlendEnable[0] = TRUE; SrcBlend = ONE; DestBlend = ONE; };
DepthStencilState DepthLess { DepthEnable = TRUE; DepthFunc = LESS; };
DepthStencilState NoDepth { DepthEnable = FALSE; };
RasterizerState NoCull { CullMode = NONE; };
RasterizerState CullFront { CullMode = FRONT; };
technique10 T {
  pass A { SetVertexShader(CompileShader(vs_4_0, QuadVS10())); SetGeometryShader(NULL);
           SetPixelShader(CompileShader(ps_4_0, Red())); SetRasterizerState(NoCull); }
  pass B { SetVertexShader(CompileShader(vs_4_0, QuadVS10())); SetGeometryShader(NULL);
           SetPixelShader(CompileShader(ps_4_0, Half())); SECOND }
}
"""


@pytest.mark.parametrize("second,expect", [
    ("SetRasterizerState(NoCull);", (255, 0, 0)),                       # D3D10 default depth test: LESS
    ("SetRasterizerState(NoCull); SetDepthStencilState(NoDepth, 0);", (0, 128, 0)),
    ("SetRasterizerState(NoCull); SetDepthStencilState(NoDepth, 0); SetBlendState(Add, float4(0, 0, 0, 0), 0xFFFFFFFF);",
     (255, 128, 0)),
    ("SetRasterizerState(CullFront); SetDepthStencilState(NoDepth, 0);", (255, 0, 0)),  # the quad is a front face
    ("SetDepthStencilState(NoDepth, 0);", (0, 128, 0)),                  # default BACK culling keeps it
])
def test_d3d10_state_objects(tmp_path, second, expect):
    frame, _, _ = run(effect(tmp_path, D3D10.replace("SECOND", second)))
    assert np.allclose(frame.image[4, 4, :3], expect, atol=1), frame.image[4, 4]


def test_states_the_runtime_cannot_honour_are_warnings(tmp_path):
    body = FLAT + "technique T { " + pass_("P", "Flat()", states="ZEnable = false; CullMode = None; ClipPlaneEnable = 1; FogEnable = true;") + " }"
    frame, _, _ = run(effect(tmp_path, body))
    assert any("ClipPlaneEnable" in w for w in frame.warnings)
    assert any("FogEnable" in w for w in frame.warnings)


def test_no_state_leaks_from_one_pass_into_the_next(tmp_path):
    # pass A enables blending and masks green; pass B sets nothing and must draw opaque red
    body = (FLAT + "float4 Blue(Q i) : COLOR { return float4(0, 0, 1, 0.5); }\ntechnique T { "
            + pass_("A", "Blue()", states="ZEnable = false; CullMode = None; AlphaBlendEnable = true; SrcBlend = SrcAlpha; "
                                          "DestBlend = InvSrcAlpha; ColorWriteEnable = Blue|Green;")
            + pass_("B", "Flat()", states="CullMode = None;") + " }")
    frame, _, _ = run(effect(tmp_path, body))
    assert tuple(frame.image[4, 4]) == (255, 0, 0, 255)


# ------------------------------------------------------------------ parameters

def test_set_values_are_checked_against_the_type_and_ui_range(tmp_path):
    body = """
float Gain < float UIMin = 0; float UIMax = 1; > = 0.5;
float3 Tint = {1, 1, 1};
bool Flip = false;
float4 P(Q i) : COLOR { return float4(Tint * Gain, Flip ? 1 : 0); }
technique T { PASS }
""".replace("PASS", pass_("P", "P()"))
    path = effect(tmp_path, body)
    frame, _, _ = run(path, params={"Gain": 2.0, "Tint": "0.25,0.5,0", "Flip": "true"})
    assert np.allclose(frame.image[0, 0] / 255, [0.5, 1.0, 0.0, 1.0], atol=1 / 255)
    assert any("'Gain' = 2.0 is outside UIMax = 1" in w for w in frame.warnings)
    with pytest.raises(RenderError, match=r"'Tint' is a float3 and takes 3 values, not 2"):
        run(path, params={"Tint": (1, 2)})
    with pytest.raises(RenderError, match=r"no parameter 'gain' \(did you mean 'Gain'\?\)"):
        run(path, params={"gain": 1})


def test_identical_passes_of_two_techniques_are_told_apart(tmp_path):
    # Pass compares by value: the draw must be filed under the technique that runs it
    body = FLAT + "technique A { " + pass_("P", "Flat()") + " }\ntechnique B { " + pass_("P", "Flat()") + " }"
    runner = EffectRunner(effect(tmp_path, body), size=(4, 4), mesh="quad", profile=True)
    try:
        runner.render("B")
        assert list(runner.pass_times) == [("B", "P")]
    finally:
        runner.release()


def test_resizing_remakes_ratio_targets_and_releases_what_it_replaced(tmp_path):
    from fxc.runtime import glraw

    body = """
texture Half : RENDERCOLORTARGET < float2 ViewportRatio = {0.5, 0.5}; >;
float4 White(Q i) : COLOR { return 1; }
technique T < string Script = "RenderColorTarget0=Half; Clear=Color; Pass=P;"; > { PASS }
""".replace("PASS", pass_("P", "White()"))
    runner = EffectRunner(effect(tmp_path, body), size=(16, 16), mesh="quad")
    try:
        runner.render()
        census = glraw.object_census()
        for size in ((8, 12), (16, 16)):
            runner.resize(size)
            frame = runner.render()
            assert frame.image.shape == (size[1], size[0], 4)
            assert runner.allocations()["targets"]["targets"]["Half"]["size"] == [size[0] // 2, size[1] // 2]
        # the pool keeps the 8x12 back buffers for the next runner; nothing else was added
        assert glraw.object_census()["Framebuffer"] == census["Framebuffer"]
        assert glraw.object_census()["Texture"] == census["Texture"] + 2
    finally:
        runner.release()


def test_the_host_sets_quad_tex_offset_to_zero_unless_the_caller_sets_it(tmp_path):
    # FX Composer's Quad.fxh adds QuadTexOffset / size to the UVs for D3D9's pixel centres; GL
    # samples at pixel centres already, so the host gives the parameter 0
    body = """
float QuadTexOffset = 0.5;
float2 Size : VIEWPORTPIXELSIZE;
float4 UV(Q i) : COLOR { return float4(i.uv + QuadTexOffset / Size, 0, 1); }
technique T { PASS }
""".replace("PASS", pass_("P", "UV()"))
    path = effect(tmp_path, body)
    frame, _, _ = run(path, size=(4, 4))
    assert np.allclose(frame.image[0, 0, :2] / 255, [0.125, 0.125], atol=1 / 255)
    frame, _, _ = run(path, size=(4, 4), params={"QuadTexOffset": 0.5})
    assert np.allclose(frame.image[0, 0, :2] / 255, [0.25, 0.25], atol=1 / 255)


@pytest.mark.parametrize("script,params,picked", [
    ("Technique=Red;", None, "Red"),
    ("Technique=Missing?Green:Red;", None, "Green"),        # not a parameter: the first that exists
    ("Technique=UseRed?Red:Green;", None, "Green"),          # a bool parameter: false picks the second
    ("Technique=UseRed?Red:Green;", {"UseRed": True}, "Red"),
])
def test_the_global_script_picks_the_technique(tmp_path, script, params, picked):
    body = f"""
bool UseRed = false;
float Script : STANDARDSGLOBAL < string Script = "{script}"; > = 0.8;
float4 Red(Q i) : COLOR {{ return float4(1, 0, 0, 1); }}
float4 Green(Q i) : COLOR {{ return float4(0, 1, 0, 1); }}
technique Green {{ {pass_("P", "Green()")} }}
technique Red {{ {pass_("P", "Red()")} }}
"""
    frame, _, _ = run(effect(tmp_path, body), params=params)
    assert tuple(frame.image[2, 2, :3]) == ((255, 0, 0) if picked == "Red" else (0, 255, 0))


@pytest.mark.parametrize("script_class,kept", [("object", False), ("scene", True)])
def test_scene_effects_keep_the_back_buffer_and_object_effects_get_it_cleared(tmp_path, script_class, kept):
    body = f"""
float Script : STANDARDSGLOBAL < string ScriptClass = "{script_class}"; > = 0.8;
float4 Add(Q i) : COLOR {{ return float4(0.25, 0, 0, 0); }}
technique T {{ {pass_("P", "Add()", states="ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One;")} }}
"""
    frame, _, _ = run(effect(tmp_path, body), frames=3)
    red = frame.image[2, 2, 0] / 255
    assert np.isclose(red, min(1.0, 0.2 + (0.75 if kept else 0.25)), atol=1.5 / 255)
