"""The state tables: names, values, Direct3D numbers, defaults and checks (shared/reference/STATES.md)."""

from __future__ import annotations

import pytest

from fxc.effect import Ref, ShaderBinding
from fxc.semantic import states as S
from fxc.semantic.states import (
    FLT_MAX, GROUPS, check_index, check_value, default_at, defaults, find_state, resolve_ident,
    suggest_state, suggest_value, value_text,
)


def st(group: str, name: str) -> S.StateDef:
    d = find_state(group, name)
    assert d is not None, (group, name)
    return d


# --------------------------------------------------------------------------- table integrity


def test_every_group_has_its_states():
    assert GROUPS == ("pass", "sampler", "SamplerState", "BlendState", "DepthStencilState", "RasterizerState")
    for group in GROUPS:
        assert S.states(group), group
        for d in S.states(group):
            assert d.group == group
            assert find_state(group, d.name) is d


def test_rows_are_well_formed():
    kinds = {"bool", "int", "uint", "float", "float3", "float4", "color", "enum", "flags", "matrix",
             "texture", "sampler", "shader"}
    for group in GROUPS:
        for d in S.states(group):
            assert d.kind in kinds, d
            assert (d.enum is not None) == (d.kind in ("enum", "flags")), d
            assert d.index_required is False, d  # fxc reads a missing index as 0
            assert d.gl, d
            # every default is itself a valid value of its state
            assert check_value(d, d.default) is None, d
            for i in range(0, (d.max_index or 0) + 1):
                assert check_value(d, default_at(d, i)) is None, (d, i)


def test_unknown_group_is_a_programming_error():
    with pytest.raises(ValueError):
        find_state("technique", "ZEnable")


# --------------------------------------------------------------------------- names


def test_names_match_case_insensitively_and_keep_canonical_spelling():
    assert st("pass", "zenable").name == "ZEnable"
    assert st("pass", "ALPHABLENDENABLE").name == "AlphaBlendEnable"
    assert st("pass", "ccw_stencilfunc").name == "CCW_StencilFunc"
    assert st("pass", "pointsize_min").name == "PointSize_Min"
    assert st("sampler", "minfilter").name == "MinFilter"
    assert st("RasterizerState", "cullmode").name == "CullMode"
    assert find_state("pass", "NoSuchState") is None


def test_variant_spellings_are_aliases():
    assert st("pass", "SRBTexture").name == "SRGBTexture"
    assert st("sampler", "srbtexture").name == "SRGBTexture"
    assert st("pass", "TextCoordIndex").name == "TexCoordIndex"
    assert st("pass", "EnableAdaptiveTesselation").name == "EnableAdaptiveTessellation"
    assert st("DepthStencilState", "FrontFaceStencilZFail").name == "FrontFaceStencilDepthFail"
    assert st("DepthStencilState", "BACKFACESTENCILZFAIL").name == "BackFaceStencilDepthFail"
    assert st("RasterizerState", "ZClipEnable").name == "DepthClipEnable"
    assert st("RasterizerState", "AntializedLineEnable").name == "AntialiasedLineEnable"


def test_pass_group_has_render_sampler_stage_and_shader_states():
    for name in ("ZEnable", "ZWriteEnable", "ZFunc", "CullMode", "AlphaBlendEnable", "SrcBlend",
                 "DestBlend", "BlendOp", "ColorWriteEnable", "ColorWriteEnable3", "StencilFunc",
                 "TwoSidedStencilMode", "CCW_StencilPass", "SeparateAlphaBlendEnable", "BlendFactor",
                 "SRGBWriteEnable", "AlphaTestEnable", "AlphaRef", "Wrap15", "Lighting", "FogEnable",
                 "ColorOp", "ColorArg2", "TexCoordIndex", "Texture", "Sampler", "MinFilter", "AddressU",
                 "MipMapLodBias", "LightEnable", "VertexShaderConstantF", "WorldTransform"):
        assert find_state("pass", name) is not None, name
    assert st("pass", "VertexShader").kind == "shader"
    assert st("pass", "PixelShader").kind == "shader"
    # D3D10 pass calls and state-object fields are not pass states
    for name in ("SetBlendState", "BlendEnable", "DepthEnable", "GeometryShader", "Filter"):
        assert find_state("pass", name) is None, name


def test_sampler_groups():
    assert {d.name for d in S.states("sampler")} == {
        "Texture", "MinFilter", "MagFilter", "MipFilter", "MaxAnisotropy", "AddressU", "AddressV",
        "AddressW", "BorderColor", "MipMapLodBias", "MaxMipLevel", "SRGBTexture", "ElementIndex",
        "DMAPOffset", "Filter"}
    assert {d.name for d in S.states("SamplerState")} == {
        "Filter", "AddressU", "AddressV", "AddressW", "MipLODBias", "MaxAnisotropy", "ComparisonFunc",
        "BorderColor", "MinLOD", "MaxLOD", "Texture"}
    assert st("sampler", "Texture").kind == "texture"
    assert st("SamplerState", "Texture").kind == "texture"
    assert find_state("SamplerState", "MinFilter") is None


def test_indices():
    assert st("pass", "Texture").max_index == 7
    assert st("pass", "Sampler").max_index == 15
    assert st("pass", "MinFilter").max_index == 15
    assert st("pass", "ColorOp").max_index == 7
    assert st("pass", "ZEnable").max_index is None
    assert st("sampler", "MinFilter").max_index is None
    assert st("BlendState", "BlendEnable").max_index == 7
    assert st("BlendState", "RenderTargetWriteMask").max_index == 7
    assert st("BlendState", "AlphaToCoverageEnable").max_index is None
    assert check_index(st("pass", "Texture"), 7) is None
    assert check_index(st("pass", "Texture"), None) is None
    assert check_index(st("pass", "Texture"), 8) == "Texture index must be between 0 and 7"
    assert check_index(st("pass", "CullMode"), 0) == "CullMode takes no index"


def test_suggest_state():
    assert suggest_state("pass", "ZWriteEnabled") == "ZWriteEnable"
    assert suggest_state("pass", "BlendEnable") == "AlphaBlendEnable"
    assert suggest_state("pass", "cullmod") == "CullMode"
    assert suggest_state("sampler", "MinFiltre") == "MinFilter"
    assert suggest_state("BlendState", "RenderTargetWriteMsk") == "RenderTargetWriteMask"
    assert suggest_state("pass", "srbtextur") == "SRGBTexture"
    assert suggest_state("pass", "Xyzzy") is None


# --------------------------------------------------------------------------- values and numbers


def test_d3d9_enum_numbers():
    blend = st("pass", "SrcBlend").enum
    assert [blend[n] for n in ("Zero", "One", "SrcColor", "InvSrcColor", "SrcAlpha", "InvSrcAlpha",
                               "DestAlpha", "InvDestAlpha", "DestColor", "InvDestColor", "SrcAlphaSat",
                               "BothSrcAlpha", "BothInvSrcAlpha", "BlendFactor", "InvBlendFactor",
                               "SrcColor2", "InvSrcColor2")] == list(range(1, 18))
    assert dict(st("pass", "CullMode").enum) == {"None": 1, "CW": 2, "CCW": 3}
    assert dict(st("pass", "ZFunc").enum) == {
        "Never": 1, "Less": 2, "Equal": 3, "LessEqual": 4, "Greater": 5, "NotEqual": 6,
        "GreaterEqual": 7, "Always": 8}
    assert dict(st("pass", "BlendOp").enum) == {"Add": 1, "Subtract": 2, "RevSubtract": 3, "Min": 4, "Max": 5}
    assert dict(st("pass", "StencilFail").enum) == {
        "Keep": 1, "Zero": 2, "Replace": 3, "IncrSat": 4, "DecrSat": 5, "Invert": 6, "Incr": 7, "Decr": 8}
    assert dict(st("pass", "FillMode").enum) == {"Point": 1, "Wireframe": 2, "Solid": 3}
    assert dict(st("pass", "ColorWriteEnable").enum) == {"Red": 1, "Green": 2, "Blue": 4, "Alpha": 8}
    assert dict(st("sampler", "MinFilter").enum) == {
        "None": 0, "Point": 1, "Linear": 2, "Anisotropic": 3, "PyramidalQuad": 6, "GaussianQuad": 7,
        "ConvolutionMono": 8}
    assert dict(st("sampler", "MipFilter").enum) == {"None": 0, "Point": 1, "Linear": 2}
    assert dict(st("sampler", "AddressU").enum) == {"Wrap": 1, "Mirror": 2, "Clamp": 3, "Border": 4, "MirrorOnce": 5}
    assert dict(st("pass", "FogTableMode").enum) == {"None": 0, "Exp": 1, "Exp2": 2, "Linear": 3}
    assert st("pass", "PositionDegree").enum["Quintic"] == 5
    assert st("pass", "ColorOp").enum["Lerp"] == 26


def test_d3d10_enum_numbers():
    assert st("BlendState", "SrcBlend").enum["SRC1_ALPHA"] == 18
    assert st("BlendState", "DestBlend").enum["INV_SRC1_ALPHA"] == 19
    assert dict(st("BlendState", "BlendOp").enum) == {"ADD": 1, "SUBTRACT": 2, "REV_SUBTRACT": 3, "MIN": 4, "MAX": 5}
    assert dict(st("DepthStencilState", "DepthWriteMask").enum) == {"ZERO": 0, "ALL": 1}
    assert st("DepthStencilState", "DepthFunc").enum["LESS_EQUAL"] == 4
    assert st("DepthStencilState", "FrontFaceStencilPass").enum["INCR_SAT"] == 4
    assert dict(st("RasterizerState", "CullMode").enum) == {"NONE": 1, "FRONT": 2, "BACK": 3}
    assert dict(st("RasterizerState", "FillMode").enum) == {"WIREFRAME": 2, "SOLID": 3}
    assert st("SamplerState", "AddressU").enum["MIRROR_ONCE"] == 5
    f = st("SamplerState", "Filter").enum
    assert (f["MIN_MAG_MIP_POINT"], f["MIN_MAG_LINEAR_MIP_POINT"], f["MIN_MAG_MIP_LINEAR"], f["ANISOTROPIC"]) == (0, 0x14, 0x15, 0x55)
    assert (f["COMPARISON_MIN_MAG_MIP_POINT"], f["COMPARISON_MIN_MAG_MIP_LINEAR"], f["COMPARISON_ANISOTROPIC"]) == (0x80, 0x95, 0xD5)
    assert len(f) == 19


@pytest.mark.parametrize("group,name,ident,expected", [
    ("pass", "SrcBlend", "SrcAlpha", 5),
    ("pass", "SrcBlend", "srcalpha", 5),
    ("pass", "SrcBlend", "D3DBLEND_SRCALPHA", 5),
    ("pass", "DestBlend", "InvSrcAlpha", 6),
    ("pass", "CullMode", "None", 1),
    ("pass", "CullMode", "none", 1),
    ("pass", "CullMode", "D3DCULL_CCW", 3),
    ("pass", "ZFunc", "LessEqual", 4),
    ("pass", "ZFunc", "D3DCMP_LESSEQUAL", 4),
    ("pass", "ZEnable", "TRUE", 1),
    ("pass", "ZEnable", "UseW", 2),
    ("pass", "StencilZFail", "IncrSat", 4),
    ("pass", "StencilZFail", "D3DSTENCILOP_DECRSAT", 5),
    ("pass", "ColorWriteEnable", "Alpha", 8),
    ("pass", "ColorWriteEnable", "D3DCOLORWRITEENABLE_RED", 1),
    ("pass", "ColorArg2", "AlphaReplicate", 0x20),
    ("pass", "ColorOp", "D3DTOP_MODULATEALPHA_ADDCOLOR", 18),
    ("pass", "TexCoordIndex", "CameraSpaceReflectionVector", 0x30000),
    ("pass", "Wrap0", "D3DWRAPCOORD_3", 8),
    ("pass", "ClipPlaneEnable", "D3DCLIPPLANE5", 32),
    ("pass", "MinFilter", "Linear", 2),
    ("sampler", "MinFilter", "LINEAR", 2),
    ("sampler", "MipFilter", "D3DTEXF_NONE", 0),
    ("sampler", "AddressU", "Wrap", 1),
    ("sampler", "AddressU", "D3DTADDRESS_MIRRORONCE", 5),
    ("sampler", "AddressV", "Mirror_Once", 5),
    ("sampler", "Filter", "MIN_MAG_LINEAR_MIP_POINT", 0x14),
    ("BlendState", "SrcBlend", "SRC_ALPHA", 5),
    ("BlendState", "SrcBlend", "SrcAlpha", 5),
    ("BlendState", "DestBlend", "D3D10_BLEND_INV_SRC_ALPHA", 6),
    ("BlendState", "DestBlend", "D3D11_BLEND_ZERO", 1),
    ("BlendState", "RenderTargetWriteMask", "ALL", 15),
    ("DepthStencilState", "DepthWriteMask", "ZERO", 0),
    ("DepthStencilState", "DepthWriteMask", "all", 1),
    ("DepthStencilState", "DepthFunc", "Less_Equal", 4),
    ("DepthStencilState", "DepthFunc", "LessEqual", 4),
    ("RasterizerState", "CullMode", "NONE", 1),
    ("RasterizerState", "CullMode", "D3D10_CULL_BACK", 3),
    ("SamplerState", "Filter", "MIN_MAG_MIP_LINEAR", 0x15),
    ("SamplerState", "Filter", "d3d10_filter_comparison_min_mag_linear_mip_point", 0x94),
    ("SamplerState", "AddressU", "Clamp", 3),
    ("SamplerState", "ComparisonFunc", "LESS_EQUAL", 4),
])
def test_resolve_ident(group, name, ident, expected):
    assert resolve_ident(st(group, name), ident) == expected


def test_resolve_ident_bools_and_unknowns():
    z = st("pass", "ZWriteEnable")
    assert resolve_ident(z, "TRUE") is True
    assert resolve_ident(z, "false") is False
    assert resolve_ident(z, "True") is True
    assert resolve_ident(z, "Yes") is None
    assert resolve_ident(st("pass", "CullMode"), "Back") is None
    assert resolve_ident(st("pass", "CullMode"), "D3DBLEND_ZERO") is None
    assert resolve_ident(st("BlendState", "SrcBlendAlpha"), "SRC_COLOR") is None  # no *_COLOR for alpha
    assert resolve_ident(st("sampler", "MipFilter"), "Anisotropic") is None
    assert resolve_ident(st("pass", "DepthBias"), "One") is None
    assert resolve_ident(st("sampler", "Texture"), "NULL") is None


def test_suggest_value():
    assert suggest_value(st("pass", "SrcBlend"), "SrcAlpa") == "SrcAlpha"
    assert suggest_value(st("pass", "CullMode"), "CCWW") == "CCW"
    assert suggest_value(st("pass", "ZFunc"), "LessEquals") == "LessEqual"
    assert suggest_value(st("pass", "ZFunc"), "D3DCMP_LESSEQUL") == "LessEqual"
    assert suggest_value(st("sampler", "AddressU"), "Clmap") == "Clamp"
    assert suggest_value(st("BlendState", "SrcBlend"), "SRC_ALPA") == "SRC_ALPHA"
    assert suggest_value(st("SamplerState", "Filter"), "MIN_MAG_MIP_LINAER") == "MIN_MAG_MIP_LINEAR"
    assert suggest_value(st("pass", "ZWriteEnable"), "ture") == "true"
    assert suggest_value(st("pass", "CullMode"), "Qwerty") is None
    assert suggest_value(st("pass", "DepthBias"), "Linear") is None


# --------------------------------------------------------------------------- defaults (STATES.md)


def test_d3d9_render_state_defaults():
    d = defaults("pass")
    expected = {
        "ZEnable": 1, "ZWriteEnable": True, "ZFunc": 4, "DepthBias": 0.0, "SlopeScaleDepthBias": 0.0,
        "CullMode": 3, "FillMode": 3, "ShadeMode": 2, "ScissorTestEnable": False, "Clipping": True,
        "ClipPlaneEnable": 0, "MultiSampleAntialias": True, "MultiSampleMask": 0xFFFFFFFF,
        "AntialiasedLineEnable": False, "LastPixel": True, "AlphaBlendEnable": False, "SrcBlend": 2,
        "DestBlend": 1, "BlendOp": 1, "SeparateAlphaBlendEnable": False, "SrcBlendAlpha": 2,
        "DestBlendAlpha": 1, "BlendOpAlpha": 1, "BlendFactor": 0xFFFFFFFF, "ColorWriteEnable": 0x0F,
        "ColorWriteEnable1": 0x0F, "ColorWriteEnable2": 0x0F, "ColorWriteEnable3": 0x0F,
        "SRGBWriteEnable": False, "DitherEnable": False, "AlphaTestEnable": False, "AlphaRef": 0,
        "AlphaFunc": 8, "StencilEnable": False, "StencilFail": 1, "StencilZFail": 1, "StencilPass": 1,
        "StencilFunc": 8, "StencilRef": 0, "StencilMask": 0xFFFFFFFF, "StencilWriteMask": 0xFFFFFFFF,
        "TwoSidedStencilMode": False, "CCW_StencilFail": 1, "CCW_StencilZFail": 1, "CCW_StencilPass": 1,
        "CCW_StencilFunc": 8, "PointSize": 1.0, "PointSize_Min": 1.0, "PointSize_Max": 64.0,
        "PointSpriteEnable": False, "PointScaleEnable": False, "PointScale_A": 1.0, "PointScale_B": 0.0,
        "PointScale_C": 0.0, "Lighting": True, "Ambient": 0, "ColorVertex": True, "LocalViewer": True,
        "NormalizeNormals": False, "SpecularEnable": False, "DiffuseMaterialSource": 1,
        "SpecularMaterialSource": 2, "AmbientMaterialSource": 0, "EmissiveMaterialSource": 0,
        "FogEnable": False, "FogColor": 0, "FogTableMode": 0, "FogVertexMode": 0, "FogStart": 0.0,
        "FogEnd": 1.0, "FogDensity": 1.0, "RangeFogEnable": False, "TextureFactor": 0xFFFFFFFF,
        "VertexBlend": 0, "IndexedVertexBlendEnable": False, "TweenFactor": 0.0,
        "MinTessellationLevel": 1.0, "MaxTessellationLevel": 1.0, "AdaptiveTess_Z": 1.0,
        "EnableAdaptiveTessellation": False, "Wrap0": 0, "Wrap15": 0,
        "VertexShader": None, "PixelShader": None, "Texture": None, "Sampler": None,
        # sampler states addressed by index in a pass
        "MinFilter": 1, "MagFilter": 1, "MipFilter": 0, "AddressU": 1, "AddressW": 1, "BorderColor": 0,
        "MaxAnisotropy": 1, "MipMapLodBias": 0.0, "MaxMipLevel": 0, "SRGBTexture": False,
    }
    for name, value in expected.items():
        assert d[name] == value, name
        assert type(d[name]) is type(value), name
    assert len(d) == len(S.states("pass"))


def test_sampler_and_d3d10_defaults():
    assert defaults("sampler") == {
        "Texture": None, "MinFilter": 1, "MagFilter": 1, "MipFilter": 0, "MaxAnisotropy": 1,
        "AddressU": 1, "AddressV": 1, "AddressW": 1, "BorderColor": 0, "MipMapLodBias": 0.0,
        "MaxMipLevel": 0, "SRGBTexture": False, "ElementIndex": 0, "DMAPOffset": 0, "Filter": 0}
    assert defaults("SamplerState") == {
        "Filter": 0x15, "AddressU": 3, "AddressV": 3, "AddressW": 3, "MipLODBias": 0.0,
        "MaxAnisotropy": 16, "ComparisonFunc": 1, "BorderColor": (0.0, 0.0, 0.0, 0.0),
        "MinLOD": -FLT_MAX, "MaxLOD": FLT_MAX, "Texture": None}
    assert defaults("BlendState") == {
        "AlphaToCoverageEnable": False, "BlendEnable": False, "SrcBlend": 2, "DestBlend": 1,
        "BlendOp": 1, "SrcBlendAlpha": 2, "DestBlendAlpha": 1, "BlendOpAlpha": 1,
        "RenderTargetWriteMask": 0x0F}
    assert defaults("DepthStencilState") == {
        "DepthEnable": True, "DepthWriteMask": 1, "DepthFunc": 2, "StencilEnable": False,
        "StencilReadMask": 0xFF, "StencilWriteMask": 0xFF,
        "FrontFaceStencilFail": 1, "FrontFaceStencilDepthFail": 1, "FrontFaceStencilPass": 1,
        "FrontFaceStencilFunc": 8, "BackFaceStencilFail": 1, "BackFaceStencilDepthFail": 1,
        "BackFaceStencilPass": 1, "BackFaceStencilFunc": 8}
    assert defaults("RasterizerState") == {
        "FillMode": 3, "CullMode": 3, "FrontCounterClockwise": False, "DepthBias": 0,
        "DepthBiasClamp": 0.0, "SlopeScaledDepthBias": 0.0, "DepthClipEnable": True,
        "ScissorEnable": False, "MultisampleEnable": False, "AntialiasedLineEnable": False}


def test_texture_stage_defaults_depend_on_the_stage():
    color_op, alpha_op, tci = st("pass", "ColorOp"), st("pass", "AlphaOp"), st("pass", "TexCoordIndex")
    assert (default_at(color_op, None), default_at(color_op, 0), default_at(color_op, 1)) == (4, 4, 1)
    assert (default_at(alpha_op, 0), default_at(alpha_op, 7)) == (2, 1)
    assert [default_at(tci, i) for i in range(8)] == list(range(8))
    assert default_at(st("pass", "ZFunc"), None) == 4


def test_supported_flags_follow_the_gl_mapping():
    for name in ("LastPixel", "Clipping", "Wrap3", "Lighting", "FogEnable", "ColorOp", "TextureFactor",
                 "PointScaleEnable", "VertexBlend", "ElementIndex", "Texture", "Sampler", "MinFilter"):
        assert not st("pass", name).supported, name
    for name in ("ZEnable", "CullMode", "AlphaTestEnable", "StencilFunc", "ColorWriteEnable",
                 "BlendFactor", "SRGBWriteEnable", "VertexShader", "PixelShader", "PointSpriteEnable"):
        assert st("pass", name).supported, name
    assert not st("sampler", "DMAPOffset").supported
    assert st("sampler", "Filter").supported
    assert all(d.supported for g in ("SamplerState", "BlendState", "DepthStencilState", "RasterizerState")
               for d in S.states(g))
    assert "glDepthFunc" in st("pass", "ZFunc").gl
    assert "GL_SAMPLE_ALPHA_TO_COVERAGE" in st("BlendState", "AlphaToCoverageEnable").gl


# --------------------------------------------------------------------------- check_value


def test_check_value_accepts():
    ok = [
        ("pass", "CullMode", 1), ("pass", "CullMode", 3), ("pass", "ZEnable", True), ("pass", "ZEnable", 2),
        ("pass", "ZWriteEnable", False), ("pass", "ZWriteEnable", 1), ("pass", "ColorWriteEnable", 0),
        ("pass", "ColorWriteEnable", 0x0F), ("pass", "ColorArg2", 0x22), ("pass", "TexCoordIndex", 0x30001),
        ("pass", "DepthBias", -0.0001), ("pass", "DepthBias", 0), ("pass", "StencilRef", 255),
        ("pass", "AlphaRef", 0x80), ("pass", "StencilMask", 0xFFFFFFFF), ("pass", "MaxAnisotropy", 16.0),
        ("pass", "BlendFactor", 0x80FF0000), ("pass", "BlendFactor", (1.0, 0.5, 0, 1)),
        ("pass", "Texture", Ref("tex")), ("pass", "Texture", None), ("pass", "Sampler", Ref("s")),
        ("pass", "VertexShader", ShaderBinding("vs", "vs_3_0", "VS", ())), ("pass", "PixelShader", None),
        ("pass", "AlphaBlendEnable", Ref("bBlend")), ("pass", "LightPosition", (0, 1, 2)),
        ("pass", "WorldTransform", ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))),
        ("sampler", "BorderColor", 0), ("sampler", "MipFilter", 2), ("sampler", "Texture", Ref("t")),
        ("SamplerState", "BorderColor", (0.0, 0.0, 0.0, 1.0)), ("SamplerState", "MaxAnisotropy", 1),
        ("SamplerState", "MinLOD", -FLT_MAX), ("BlendState", "RenderTargetWriteMask", 0x0F),
        ("BlendState", "BlendEnable", True), ("DepthStencilState", "StencilReadMask", 0xFF),
        ("RasterizerState", "DepthBias", -10), ("RasterizerState", "CullMode", 1),
    ]
    for group, name, value in ok:
        assert check_value(st(group, name), value) is None, (group, name, value)


@pytest.mark.parametrize("group,name,value,message", [
    ("pass", "CullMode", 0, "CullMode expects one of None, CW, CCW"),
    ("pass", "CullMode", 4, "CullMode expects one of None, CW, CCW"),
    ("pass", "CullMode", True, "CullMode expects one of None, CW, CCW"),
    ("pass", "CullMode", 1.5, "CullMode expects one of None, CW, CCW"),
    ("pass", "ZEnable", 3, "ZEnable expects one of false, true, UseW"),
    ("pass", "ZWriteEnable", 2, "ZWriteEnable expects true or false"),
    ("pass", "ZWriteEnable", (1, 0), "ZWriteEnable expects true or false"),
    ("pass", "ColorWriteEnable", 0x10, "ColorWriteEnable expects a combination of Red, Green, Blue, Alpha"),
    ("pass", "ColorWriteEnable", -1, "ColorWriteEnable expects a combination of Red, Green, Blue, Alpha"),
    ("pass", "DepthBias", "x", "DepthBias expects a number"),
    ("pass", "DepthBias", True, "DepthBias expects a number"),
    ("pass", "StencilRef", 256, "StencilRef expects an integer from 0 to 255"),
    ("pass", "StencilMask", -1, "StencilMask expects an unsigned integer"),
    ("pass", "StencilMask", 0.5, "StencilMask expects an unsigned integer"),
    ("pass", "Texture", 3, "Texture expects a texture (<name> or NULL)"),
    ("pass", "Sampler", (1, 2), "Sampler expects a sampler (<name> or NULL)"),
    ("pass", "VertexShader", 0, "VertexShader expects a shader (compile <profile> f(...), a shader variable or NULL)"),
    ("pass", "BlendFactor", (1, 2, 3), "BlendFactor expects a color (float4 or 0xAARRGGBB)"),
    ("pass", "BlendFactor", 0x100000000, "BlendFactor expects a color (float4 or 0xAARRGGBB)"),
    ("pass", "MaterialDiffuse", (1, 1, 1), "MaterialDiffuse expects a float4"),
    ("pass", "WorldTransform", 1.0, "WorldTransform expects a matrix"),
    ("sampler", "MipFilter", 3, "MipFilter expects one of None, Point, Linear"),
    ("sampler", "MaxAnisotropy", 0, "MaxAnisotropy expects an integer from 1 to 16"),
    ("sampler", "AddressU", None, "AddressU expects one of Wrap, Mirror, Clamp, Border, MirrorOnce"),
    ("SamplerState", "BorderColor", 0, "BorderColor expects a float4"),
    ("BlendState", "RenderTargetWriteMask", 16, "RenderTargetWriteMask expects a combination of RED, GREEN, BLUE, ALPHA, ALL"),
    ("DepthStencilState", "DepthWriteMask", 2, "DepthWriteMask expects one of ZERO, ALL"),
    ("DepthStencilState", "StencilWriteMask", 0x100, "StencilWriteMask expects an integer from 0 to 255"),
    ("RasterizerState", "FillMode", 1, "FillMode expects one of WIREFRAME, SOLID"),
])
def test_check_value_rejects(group, name, value, message):
    assert check_value(st(group, name), value) == message


# --------------------------------------------------------------------------- value_text


def test_value_text():
    assert value_text(st("pass", "CullMode"), 3) == "CCW"
    assert value_text(st("pass", "CullMode"), 1) == "None"
    assert value_text(st("pass", "SrcBlend"), 5) == "SrcAlpha"
    assert value_text(st("pass", "ZEnable"), 1) == "true"
    assert value_text(st("pass", "ZEnable"), True) == "true"
    assert value_text(st("pass", "ZWriteEnable"), False) == "false"
    assert value_text(st("pass", "ZWriteEnable"), 1) == "true"
    assert value_text(st("pass", "ColorWriteEnable"), 7) == "Red|Green|Blue"
    assert value_text(st("pass", "ColorWriteEnable"), 0x0F) == "Red|Green|Blue|Alpha"
    assert value_text(st("pass", "ColorWriteEnable"), 0) == "0"
    assert value_text(st("pass", "ColorArg2"), 0x22) == "Texture|AlphaReplicate"
    assert value_text(st("pass", "TexCoordIndex"), 0x30001) == "1|CameraSpaceReflectionVector"
    assert value_text(st("pass", "Wrap0"), 3) == "U|V"
    assert value_text(st("pass", "DepthBias"), 0.5) == "0.5"
    assert value_text(st("pass", "DepthBias"), 2.0) == "2"
    assert value_text(st("pass", "StencilRef"), 3) == "3"
    assert value_text(st("pass", "StencilMask"), 0xFFFFFFFF) == "0xFFFFFFFF"
    assert value_text(st("pass", "BlendFactor"), 0x80FF0000) == "0x80FF0000"
    assert value_text(st("pass", "BlendFactor"), (1.0, 0.5, 0.0, 1.0)) == "float4(1, 0.5, 0, 1)"
    assert value_text(st("pass", "Texture"), Ref("tex")) == "<tex>"
    assert value_text(st("pass", "VertexShader"), Ref("shaders", 2)) == "<shaders[2]>"
    assert value_text(st("pass", "Texture"), None) == "NULL"
    assert value_text(st("pass", "VertexShader"),
                      ShaderBinding("vs", "vs_3_0", "mainVS", (1, Ref("Scale")))) == "compile vs_3_0 mainVS(1, Scale)"
    assert value_text(st("pass", "AlphaBlendEnable"), Ref("bBlend")) == "<bBlend>"
    assert value_text(st("BlendState", "RenderTargetWriteMask"), 15) == "ALL"
    assert value_text(st("BlendState", "RenderTargetWriteMask"), 3) == "RED|GREEN"
    assert value_text(st("SamplerState", "Filter"), 0x15) == "MIN_MAG_MIP_LINEAR"
    assert value_text(st("DepthStencilState", "DepthFunc"), 4) == "LESS_EQUAL"
    assert value_text(st("SamplerState", "BorderColor"), (0.0, 0.0, 0.0, 0.0)) == "float4(0, 0, 0, 0)"
    assert value_text(st("pass", "CullMode"), 9) == "9"


def test_resolved_names_round_trip_through_value_text():
    for group in GROUPS:
        for d in S.states(group):
            if d.enum is None:
                continue
            for name, value in d.enum.items():
                assert resolve_ident(d, name) == value, (d.name, name)
                assert resolve_ident(d, value_text(d, value)) == value, (d.name, name)
