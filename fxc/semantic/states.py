"""THE state tables: every state an effect may assign, with its values, default and GL meaning.

One table serves every stage.  The checker looks names and bare value identifiers up here and
validates folded values; reflection names resolved values with `value_text`; the runtime starts
from `defaults` and reads `gl`/`supported`.  No other module spells a Direct3D enumeration value,
so adding a state or a value is adding a row.

The facts come from shared/reference/STATES.md (D3DRENDERSTATETYPE, D3DSAMPLERSTATETYPE and the
D3D10 state-object structs, with their defaults and GL equivalents).  Numeric values are the ones
of d3d9types.h / d3d10.h.  Value names are matched case-insensitively, with or without their C
prefix (`D3DBLEND_SRCALPHA`, `D3D10_BLEND_SRC_ALPHA`) and with underscores ignored, so the D3D9
spelling of a concept (`LessEqual`, `MirrorOnce`) also finds its D3D10 twin (`LESS_EQUAL`,
`MIRROR_ONCE`); the canonical spellings are FX Composer's (`SrcAlpha`, `CCW`) for D3D9 and the
d3d10.h names without prefix (`SRC_ALPHA`) for D3D10.

Indices: fxc accepts every indexable state without `[n]` and means index 0, so `index_required`
is False throughout; `max_index` bounds the index where one is written.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from ..dataclass_cache import dataclass
from ..diagnostics import closest
from ..effect import Ref, ShaderBinding

GROUPS = ("pass", "sampler", "SamplerState", "BlendState", "DepthStencilState", "RasterizerState")

FLT_MAX = 3.402823466e38


def _key(name: str) -> str:
    return name.upper().replace("_", "")


class ValueNames(Mapping):
    """The value names of one enumeration: canonical spelling -> numeric value.

    Several names may share a value (`U` and `Coord0` of D3DWRAP); the first one listed is the
    canonical name of that value.  `prefixes` are the C spellings' prefixes that may precede a
    name; `free_bits` are bits a flags value may carry beyond the named ones (the coordinate index
    in the low bits of TexCoordIndex).
    """

    __slots__ = ("_names", "prefixes", "free_bits", "_by_key", "_by_value")

    def __init__(self, names: dict[str, int], prefixes: tuple[str, ...] = (), free_bits: int = 0):
        self._names = dict(names)
        self.prefixes = tuple(p.upper() for p in prefixes)
        self.free_bits = free_bits
        self._by_key = {_key(n): v for n, v in names.items()}
        self._by_value: dict[int, str] = {}
        for n, v in names.items():
            self._by_value.setdefault(v, n)

    def __getitem__(self, name: str) -> int:
        return self._names[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __hash__(self) -> int:
        return hash(tuple(self._names.items()))

    def __repr__(self) -> str:
        return f"ValueNames({self._names!r})"

    def lookup(self, ident: str) -> int | None:
        """The value of a name as an effect writes it (any case, prefixed or not)."""
        up = ident.upper()
        if _key(up) in self._by_key:
            return self._by_key[_key(up)]
        for p in self.prefixes:
            if up.startswith(p) and _key(up[len(p):]) in self._by_key:
                return self._by_key[_key(up[len(p):])]
        return None

    def canonical(self) -> dict[str, int]:
        """One name per value, in table order."""
        return {n: v for v, n in self._by_value.items()}

    def name_of(self, value: int) -> str | None:
        return self._by_value.get(value)

    @property
    def mask(self) -> int:
        bits = self.free_bits
        for v in self._names.values():
            bits |= v
        return bits


# --------------------------------------------------------------------------- D3D9 enumerations

ZBUFFERTYPE = ValueNames({"false": 0, "true": 1, "UseW": 2}, ("D3DZB",))
FILLMODE = ValueNames({"Point": 1, "Wireframe": 2, "Solid": 3}, ("D3DFILL",))
SHADEMODE = ValueNames({"Flat": 1, "Gouraud": 2, "Phong": 3}, ("D3DSHADE",))
BLEND = ValueNames({
    "Zero": 1, "One": 2, "SrcColor": 3, "InvSrcColor": 4, "SrcAlpha": 5, "InvSrcAlpha": 6,
    "DestAlpha": 7, "InvDestAlpha": 8, "DestColor": 9, "InvDestColor": 10, "SrcAlphaSat": 11,
    "BothSrcAlpha": 12, "BothInvSrcAlpha": 13, "BlendFactor": 14, "InvBlendFactor": 15,
    "SrcColor2": 16, "InvSrcColor2": 17,
}, ("D3DBLEND",))
BLENDOP = ValueNames({"Add": 1, "Subtract": 2, "RevSubtract": 3, "Min": 4, "Max": 5}, ("D3DBLENDOP",))
CMPFUNC = ValueNames({
    "Never": 1, "Less": 2, "Equal": 3, "LessEqual": 4, "Greater": 5, "NotEqual": 6,
    "GreaterEqual": 7, "Always": 8,
}, ("D3DCMP",))
CULL = ValueNames({"None": 1, "CW": 2, "CCW": 3}, ("D3DCULL",))
# The operations of D3DSTENCILOP; vkd3d's fx_2_0 writer uses D3DSTENCILCAPS bits instead (STATES.md §3.4).
STENCILOP = ValueNames({
    "Keep": 1, "Zero": 2, "Replace": 3, "IncrSat": 4, "DecrSat": 5, "Invert": 6, "Incr": 7, "Decr": 8,
}, ("D3DSTENCILOP",))
COLORWRITE = ValueNames({"Red": 1, "Green": 2, "Blue": 4, "Alpha": 8}, ("D3DCOLORWRITEENABLE",))
CLIPPLANES = ValueNames({f"ClipPlane{i}": 1 << i for i in range(6)}, ("D3D",))
WRAP = ValueNames({"U": 1, "V": 2, "W": 4, "Coord0": 1, "Coord1": 2, "Coord2": 4, "Coord3": 8},
                  ("D3DWRAP",))
FOGMODE = ValueNames({"None": 0, "Exp": 1, "Exp2": 2, "Linear": 3}, ("D3DFOG",))
MATERIALSOURCE = ValueNames({"Material": 0, "Color1": 1, "Color2": 2}, ("D3DMCS",))
VERTEXBLEND = ValueNames({
    "Disable": 0, "1Weights": 1, "2Weights": 2, "3Weights": 3, "Tweening": 255, "0Weights": 256,
}, ("D3DVBF",))
PATCHEDGE = ValueNames({"Discrete": 0, "Continuous": 1}, ("D3DPATCHEDGE",))
DEGREE = ValueNames({"Linear": 1, "Quadratic": 2, "Cubic": 3, "Quintic": 5}, ("D3DDEGREE",))
DEBUGMONITOR = ValueNames({"Enable": 0, "Disable": 1}, ("D3DDMT",))
TEXTUREOP = ValueNames({
    "Disable": 1, "SelectArg1": 2, "SelectArg2": 3, "Modulate": 4, "Modulate2x": 5,
    "Modulate4x": 6, "Add": 7, "AddSigned": 8, "AddSigned2x": 9, "Subtract": 10, "AddSmooth": 11,
    "BlendDiffuseAlpha": 12, "BlendTextureAlpha": 13, "BlendFactorAlpha": 14,
    "BlendTextureAlphaPM": 15, "BlendCurrentAlpha": 16, "PreModulate": 17,
    "ModulateAlpha_AddColor": 18, "ModulateColor_AddAlpha": 19, "ModulateInvAlpha_AddColor": 20,
    "ModulateInvColor_AddAlpha": 21, "BumpEnvMap": 22, "BumpEnvMapLuminance": 23,
    "DotProduct3": 24, "MultiplyAdd": 25, "Lerp": 26,
}, ("D3DTOP",))
# D3DTA_*: an argument selector (0-6) or'ed with modifier bits.
TEXTUREARG = ValueNames({
    "Diffuse": 0, "Current": 1, "Texture": 2, "TFactor": 3, "Specular": 4, "Temp": 5,
    "Constant": 6, "Complement": 0x10, "AlphaReplicate": 0x20,
}, ("D3DTA",))
# D3DTSS_TCI_*: a texture-coordinate index (low bits) or'ed with a generation mode.
TEXCOORDINDEX = ValueNames({
    "PassThru": 0, "CameraSpaceNormal": 0x10000, "CameraSpacePosition": 0x20000,
    "CameraSpaceReflectionVector": 0x30000, "SphereMap": 0x40000,
}, ("D3DTSS_TCI",), free_bits=0xFFFF)
TEXTURETRANSFORM = ValueNames({
    "Disable": 0, "Count1": 1, "Count2": 2, "Count3": 3, "Count4": 4, "Projected": 256,
}, ("D3DTTFF",))
LIGHTTYPE = ValueNames({"Point": 1, "Spot": 2, "Directional": 3}, ("D3DLIGHT",))
TEXTUREFILTER = ValueNames({
    "None": 0, "Point": 1, "Linear": 2, "Anisotropic": 3, "PyramidalQuad": 6, "GaussianQuad": 7,
    "ConvolutionMono": 8,
}, ("D3DTEXF",))
MIPFILTER = ValueNames({"None": 0, "Point": 1, "Linear": 2}, ("D3DTEXF",))
TEXTUREADDRESS = ValueNames({"Wrap": 1, "Mirror": 2, "Clamp": 3, "Border": 4, "MirrorOnce": 5},
                            ("D3DTADDRESS",))

# --------------------------------------------------------------------------- D3D10 enumerations

_BLEND10 = {
    "ZERO": 1, "ONE": 2, "SRC_COLOR": 3, "INV_SRC_COLOR": 4, "SRC_ALPHA": 5, "INV_SRC_ALPHA": 6,
    "DEST_ALPHA": 7, "INV_DEST_ALPHA": 8, "DEST_COLOR": 9, "INV_DEST_COLOR": 10,
    "SRC_ALPHA_SAT": 11, "BLEND_FACTOR": 14, "INV_BLEND_FACTOR": 15, "SRC1_COLOR": 16,
    "INV_SRC1_COLOR": 17, "SRC1_ALPHA": 18, "INV_SRC1_ALPHA": 19,
}
BLEND10 = ValueNames(_BLEND10, ("D3D10_BLEND", "D3D11_BLEND"))
# SrcBlendAlpha / DestBlendAlpha take no *_COLOR factor.
BLEND10_ALPHA = ValueNames({n: v for n, v in _BLEND10.items() if not n.endswith("_COLOR")},
                           ("D3D10_BLEND", "D3D11_BLEND"))
BLENDOP10 = ValueNames({"ADD": 1, "SUBTRACT": 2, "REV_SUBTRACT": 3, "MIN": 4, "MAX": 5},
                       ("D3D10_BLEND_OP", "D3D11_BLEND_OP"))
COLORWRITE10 = ValueNames({"RED": 1, "GREEN": 2, "BLUE": 4, "ALPHA": 8, "ALL": 15},
                          ("D3D10_COLOR_WRITE_ENABLE", "D3D11_COLOR_WRITE_ENABLE"))
CMPFUNC10 = ValueNames({
    "NEVER": 1, "LESS": 2, "EQUAL": 3, "LESS_EQUAL": 4, "GREATER": 5, "NOT_EQUAL": 6,
    "GREATER_EQUAL": 7, "ALWAYS": 8,
}, ("D3D10_COMPARISON", "D3D11_COMPARISON"))
STENCILOP10 = ValueNames({
    "KEEP": 1, "ZERO": 2, "REPLACE": 3, "INCR_SAT": 4, "DECR_SAT": 5, "INVERT": 6, "INCR": 7,
    "DECR": 8,
}, ("D3D10_STENCIL_OP", "D3D11_STENCIL_OP"))
DEPTHWRITEMASK10 = ValueNames({"ZERO": 0, "ALL": 1}, ("D3D10_DEPTH_WRITE_MASK", "D3D11_DEPTH_WRITE_MASK"))
FILLMODE10 = ValueNames({"WIREFRAME": 2, "SOLID": 3}, ("D3D10_FILL", "D3D11_FILL"))
CULL10 = ValueNames({"NONE": 1, "FRONT": 2, "BACK": 3}, ("D3D10_CULL", "D3D11_CULL"))
TEXTUREADDRESS10 = ValueNames({"WRAP": 1, "MIRROR": 2, "CLAMP": 3, "BORDER": 4, "MIRROR_ONCE": 5},
                              ("D3D10_TEXTURE_ADDRESS", "D3D11_TEXTURE_ADDRESS"))
# Bits: 0x01 mip linear, 0x04 mag linear, 0x10 min linear, 0x40 anisotropic, 0x80 comparison.
_FILTERS = {
    "MIN_MAG_MIP_POINT": 0x00, "MIN_MAG_POINT_MIP_LINEAR": 0x01,
    "MIN_POINT_MAG_LINEAR_MIP_POINT": 0x04, "MIN_POINT_MAG_MIP_LINEAR": 0x05,
    "MIN_LINEAR_MAG_MIP_POINT": 0x10, "MIN_LINEAR_MAG_POINT_MIP_LINEAR": 0x11,
    "MIN_MAG_LINEAR_MIP_POINT": 0x14, "MIN_MAG_MIP_LINEAR": 0x15, "ANISOTROPIC": 0x55,
}
FILTER10 = ValueNames(
    _FILTERS | {"COMPARISON_" + n: 0x80 | v for n, v in _FILTERS.items()} | {"TEXT_1BIT": 0x80000000},
    ("D3D10_FILTER", "D3D11_FILTER"))

# --------------------------------------------------------------------------- the states

_IDENTITY = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))
_ZERO4 = (0.0, 0.0, 0.0, 0.0)
_ZERO4X4 = (_ZERO4,) * 4

# Rows: (name, kind, default, value names, max_index, GL equivalent, supported by the runtime).
# Kinds beyond the scalar ones: "float3" (a light position/direction) and "matrix" (rows of a
# transform or shader-constant block) serve the fixed-function states only.

_D3D9_RENDER = (
    # depth, cull, fill
    ("ZEnable", "enum", 1, ZBUFFERTYPE, None, "GL_DEPTH_TEST (UseW acts as true)", True),
    ("ZWriteEnable", "bool", True, None, None, "glDepthMask", True),
    ("ZFunc", "enum", 4, CMPFUNC, None, "glDepthFunc", True),
    ("DepthBias", "float", 0.0, None, None, "glPolygonOffset units = DepthBias / depth resolution", True),
    ("SlopeScaleDepthBias", "float", 0.0, None, None, "glPolygonOffset factor", True),
    ("CullMode", "enum", 3, CULL, None, "GL_CULL_FACE + glCullFace (D3D front faces are clockwise)", True),
    ("FillMode", "enum", 3, FILLMODE, None, "glPolygonMode GL_POINT / GL_LINE / GL_FILL", True),
    ("ShadeMode", "enum", 2, SHADEMODE, None, "Flat: flat varyings, first-vertex provoking", True),
    ("ScissorTestEnable", "bool", False, None, None, "GL_SCISSOR_TEST", True),
    ("Clipping", "bool", True, None, None, "always on in GL", False),
    ("ClipPlaneEnable", "flags", 0, CLIPPLANES, None, "GL_CLIP_DISTANCEi + gl_ClipDistance[i]", True),
    ("MultiSampleAntialias", "bool", True, None, None, "GL_MULTISAMPLE", True),
    ("MultiSampleMask", "uint", 0xFFFFFFFF, None, None, "GL_SAMPLE_MASK + glSampleMaski", True),
    ("AntialiasedLineEnable", "bool", False, None, None, "GL_LINE_SMOOTH", True),
    ("LastPixel", "bool", True, None, None, "no GL equivalent", False),
    # blending and colour writes
    ("AlphaBlendEnable", "bool", False, None, None, "GL_BLEND", True),
    ("SrcBlend", "enum", 2, BLEND, None, "glBlendFuncSeparate source factor", True),
    ("DestBlend", "enum", 1, BLEND, None, "glBlendFuncSeparate destination factor", True),
    ("BlendOp", "enum", 1, BLENDOP, None, "glBlendEquationSeparate", True),
    ("SeparateAlphaBlendEnable", "bool", False, None, None, "false: alpha uses SrcBlend/DestBlend/BlendOp", True),
    ("SrcBlendAlpha", "enum", 2, BLEND, None, "glBlendFuncSeparate source alpha factor", True),
    ("DestBlendAlpha", "enum", 1, BLEND, None, "glBlendFuncSeparate destination alpha factor", True),
    ("BlendOpAlpha", "enum", 1, BLENDOP, None, "glBlendEquationSeparate alpha", True),
    ("BlendFactor", "color", 0xFFFFFFFF, None, None, "glBlendColor", True),
    ("ColorWriteEnable", "flags", 0x0F, COLORWRITE, None, "glColorMaski(0, ...); D3D9 Clear ignores it", True),
    ("ColorWriteEnable1", "flags", 0x0F, COLORWRITE, None, "glColorMaski(1, ...)", True),
    ("ColorWriteEnable2", "flags", 0x0F, COLORWRITE, None, "glColorMaski(2, ...)", True),
    ("ColorWriteEnable3", "flags", 0x0F, COLORWRITE, None, "glColorMaski(3, ...)", True),
    ("SRGBWriteEnable", "bool", False, None, None, "GL_FRAMEBUFFER_SRGB + sRGB attachment", True),
    ("DitherEnable", "bool", False, None, None, "GL_DITHER (on by default in GL)", True),
    # alpha test
    ("AlphaTestEnable", "bool", False, None, None, "discard in the pixel shader (emulated)", True),
    ("AlphaRef", "uint", 0, None, None, "reference alpha = AlphaRef / 255 in the injected test", True),
    ("AlphaFunc", "enum", 8, CMPFUNC, None, "comparison of the injected alpha test", True),
    # stencil
    ("StencilEnable", "bool", False, None, None, "GL_STENCIL_TEST", True),
    ("StencilFail", "enum", 1, STENCILOP, None, "glStencilOpSeparate sfail", True),
    ("StencilZFail", "enum", 1, STENCILOP, None, "glStencilOpSeparate dpfail", True),
    ("StencilPass", "enum", 1, STENCILOP, None, "glStencilOpSeparate dppass", True),
    ("StencilFunc", "enum", 8, CMPFUNC, None, "glStencilFuncSeparate func", True),
    ("StencilRef", "int", 0, None, None, "glStencilFuncSeparate ref", True),
    ("StencilMask", "uint", 0xFFFFFFFF, None, None, "glStencilFuncSeparate mask", True),
    ("StencilWriteMask", "uint", 0xFFFFFFFF, None, None, "glStencilMaskSeparate", True),
    ("TwoSidedStencilMode", "bool", False, None, None, "true: GL_BACK uses the CCW_Stencil* states", True),
    ("CCW_StencilFail", "enum", 1, STENCILOP, None, "glStencilOpSeparate(GL_BACK) sfail", True),
    ("CCW_StencilZFail", "enum", 1, STENCILOP, None, "glStencilOpSeparate(GL_BACK) dpfail", True),
    ("CCW_StencilPass", "enum", 1, STENCILOP, None, "glStencilOpSeparate(GL_BACK) dppass", True),
    ("CCW_StencilFunc", "enum", 8, CMPFUNC, None, "glStencilFuncSeparate(GL_BACK) func", True),
    # points
    ("PointSize", "float", 1.0, None, None, "glPointSize / gl_PointSize", True),
    ("PointSize_Min", "float", 1.0, None, None, "clamp gl_PointSize in the vertex stage", True),
    ("PointSize_Max", "float", 64.0, None, None, "clamp gl_PointSize in the vertex stage", True),
    ("PointSpriteEnable", "bool", False, None, None, "TEXCOORDn inputs from gl_PointCoord", True),
    ("PointScaleEnable", "bool", False, None, None, "fixed-function point attenuation", False),
    ("PointScale_A", "float", 1.0, None, None, "fixed-function point attenuation", False),
    ("PointScale_B", "float", 0.0, None, None, "fixed-function point attenuation", False),
    ("PointScale_C", "float", 0.0, None, None, "fixed-function point attenuation", False),
    # fixed-function lighting
    ("Lighting", "bool", True, None, None, "fixed-function lighting", False),
    ("Ambient", "color", 0, None, None, "fixed-function lighting", False),
    ("ColorVertex", "bool", True, None, None, "fixed-function lighting", False),
    ("LocalViewer", "bool", True, None, None, "fixed-function lighting", False),
    ("NormalizeNormals", "bool", False, None, None, "fixed-function lighting", False),
    ("SpecularEnable", "bool", False, None, None, "fixed-function lighting", False),
    ("DiffuseMaterialSource", "enum", 1, MATERIALSOURCE, None, "fixed-function lighting", False),
    ("SpecularMaterialSource", "enum", 2, MATERIALSOURCE, None, "fixed-function lighting", False),
    ("AmbientMaterialSource", "enum", 0, MATERIALSOURCE, None, "fixed-function lighting", False),
    ("EmissiveMaterialSource", "enum", 0, MATERIALSOURCE, None, "fixed-function lighting", False),
    # fixed-function fog
    ("FogEnable", "bool", False, None, None, "fixed-function fog", False),
    ("FogColor", "color", 0, None, None, "fixed-function fog", False),
    ("FogTableMode", "enum", 0, FOGMODE, None, "fixed-function fog", False),
    ("FogVertexMode", "enum", 0, FOGMODE, None, "fixed-function fog", False),
    ("FogStart", "float", 0.0, None, None, "fixed-function fog", False),
    ("FogEnd", "float", 1.0, None, None, "fixed-function fog", False),
    ("FogDensity", "float", 1.0, None, None, "fixed-function fog", False),
    ("RangeFogEnable", "bool", False, None, None, "fixed-function fog", False),
    # fixed-function texture blending
    ("TextureFactor", "color", 0xFFFFFFFF, None, None, "fixed-function texture blending", False),
    # vertex blending, tessellation
    ("VertexBlend", "enum", 0, VERTEXBLEND, None, "fixed-function vertex blending", False),
    ("IndexedVertexBlendEnable", "bool", False, None, None, "fixed-function vertex blending", False),
    ("TweenFactor", "float", 0.0, None, None, "fixed-function vertex tweening", False),
    ("PatchEdgeStyle", "enum", 0, PATCHEDGE, None, "D3D9 N-patches; no GL equivalent", False),
    ("PositionDegree", "enum", 3, DEGREE, None, "D3D9 N-patches; no GL equivalent", False),
    ("NormalDegree", "enum", 1, DEGREE, None, "D3D9 N-patches; no GL equivalent", False),
    ("MinTessellationLevel", "float", 1.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("MaxTessellationLevel", "float", 1.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("AdaptiveTess_X", "float", 0.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("AdaptiveTess_Y", "float", 0.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("AdaptiveTess_Z", "float", 1.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("AdaptiveTess_W", "float", 0.0, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("EnableAdaptiveTessellation", "bool", False, None, None, "D3D9 adaptive tessellation; no GL equivalent", False),
    ("NPatchMode", "float", 0.0, None, None, "D3D9 N-patches; no GL equivalent", False),
    # misc
    *((f"Wrap{i}", "flags", 0, WRAP, None, "cylindrical texture wrap; no GL equivalent", False) for i in range(16)),
    ("DebugMonitorToken", "enum", 0, DEBUGMONITOR, None, "debug monitor; ignored", False),
    ("FVF", "uint", 0, None, None, "fixed-function vertex format; ignored", False),
    # fixed-function transforms, material, lights
    ("WorldTransform", "matrix", _IDENTITY, None, 255, "fixed-function transform", False),
    ("ViewTransform", "matrix", _IDENTITY, None, None, "fixed-function transform", False),
    ("ProjectionTransform", "matrix", _IDENTITY, None, None, "fixed-function transform", False),
    ("TextureTransform", "matrix", _IDENTITY, None, 7, "fixed-function transform", False),
    ("MaterialDiffuse", "float4", _ZERO4, None, None, "fixed-function material", False),
    ("MaterialAmbient", "float4", _ZERO4, None, None, "fixed-function material", False),
    ("MaterialSpecular", "float4", _ZERO4, None, None, "fixed-function material", False),
    ("MaterialEmissive", "float4", _ZERO4, None, None, "fixed-function material", False),
    ("MaterialPower", "float", 0.0, None, None, "fixed-function material", False),
    # defaults: the light D3D9 uses for an enabled light never set
    ("LightType", "enum", 3, LIGHTTYPE, 7, "fixed-function light", False),
    ("LightDiffuse", "float4", (1.0, 1.0, 1.0, 0.0), None, 7, "fixed-function light", False),
    ("LightSpecular", "float4", _ZERO4, None, 7, "fixed-function light", False),
    ("LightAmbient", "float4", _ZERO4, None, 7, "fixed-function light", False),
    ("LightPosition", "float3", (0.0, 0.0, 0.0), None, 7, "fixed-function light", False),
    ("LightDirection", "float3", (0.0, 0.0, 1.0), None, 7, "fixed-function light", False),
    ("LightRange", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightFalloff", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightAttenuation0", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightAttenuation1", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightAttenuation2", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightTheta", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightPhi", "float", 0.0, None, 7, "fixed-function light", False),
    ("LightEnable", "bool", False, None, 7, "fixed-function light", False),
    # texture stages (defaults of stage 0; see default_at)
    ("ColorOp", "enum", 4, TEXTUREOP, 7, "fixed-function texture stage", False),
    ("ColorArg0", "flags", 1, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("ColorArg1", "flags", 2, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("ColorArg2", "flags", 1, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("AlphaOp", "enum", 2, TEXTUREOP, 7, "fixed-function texture stage", False),
    ("AlphaArg0", "flags", 1, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("AlphaArg1", "flags", 2, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("AlphaArg2", "flags", 1, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("ResultArg", "flags", 1, TEXTUREARG, 7, "fixed-function texture stage", False),
    ("BumpEnvMat00", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("BumpEnvMat01", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("BumpEnvMat10", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("BumpEnvMat11", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("BumpEnvLScale", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("BumpEnvLOffset", "float", 0.0, None, 7, "fixed-function bump mapping", False),
    ("TexCoordIndex", "flags", 0, TEXCOORDINDEX, 7, "fixed-function texture stage", False),
    ("TextureTransformFlags", "flags", 0, TEXTURETRANSFORM, 7, "fixed-function texture stage", False),
    ("Constant", "color", 0, None, 7, "fixed-function texture stage", False),
    ("Texture", "texture", None, None, 7, "fixed-function texture stage binding", False),
    ("Sampler", "sampler", None, None, 15, "binds a sampler to register sN (asm shaders)", False),
    # shaders and their constant registers (asm shaders)
    ("VertexShader", "shader", None, None, None, "the pass program's vertex stage", True),
    ("PixelShader", "shader", None, None, None, "the pass program's fragment stage", True),
    ("VertexShaderConstantF", "float4", _ZERO4, None, 255, "constant register of asm shaders", False),
    ("VertexShaderConstantB", "bool", False, None, 15, "constant register of asm shaders", False),
    ("VertexShaderConstantI", "float4", _ZERO4, None, 15, "constant register of asm shaders", False),
    ("VertexShaderConstant", "matrix", _ZERO4X4, None, 255, "constant registers of asm shaders", False),
    ("VertexShaderConstant1", "float4", _ZERO4, None, 255, "constant register of asm shaders", False),
    ("VertexShaderConstant2", "matrix", _ZERO4X4, None, 255, "constant registers of asm shaders", False),
    ("VertexShaderConstant3", "matrix", _ZERO4X4, None, 255, "constant registers of asm shaders", False),
    ("VertexShaderConstant4", "matrix", _ZERO4X4, None, 255, "constant registers of asm shaders", False),
    ("PixelShaderConstantF", "float4", _ZERO4, None, 223, "constant register of asm shaders", False),
    ("PixelShaderConstantB", "bool", False, None, 15, "constant register of asm shaders", False),
    ("PixelShaderConstantI", "float4", _ZERO4, None, 15, "constant register of asm shaders", False),
    ("PixelShaderConstant", "matrix", _ZERO4X4, None, 223, "constant registers of asm shaders", False),
    ("PixelShaderConstant1", "float4", _ZERO4, None, 223, "constant register of asm shaders", False),
    ("PixelShaderConstant2", "matrix", _ZERO4X4, None, 223, "constant registers of asm shaders", False),
    ("PixelShaderConstant3", "matrix", _ZERO4X4, None, 223, "constant registers of asm shaders", False),
    ("PixelShaderConstant4", "matrix", _ZERO4X4, None, 223, "constant registers of asm shaders", False),
)

_D3D9_SAMPLER = (
    ("Texture", "texture", None, None, None, "texture bound to the sampler's unit", True),
    ("MinFilter", "enum", 1, TEXTUREFILTER, None, "GL_TEXTURE_MIN_FILTER with MipFilter", True),
    ("MagFilter", "enum", 1, TEXTUREFILTER, None, "GL_TEXTURE_MAG_FILTER: Point -> NEAREST, else LINEAR", True),
    ("MipFilter", "enum", 0, MIPFILTER, None, "mipmap part of GL_TEXTURE_MIN_FILTER", True),
    ("MaxAnisotropy", "uint", 1, None, None, "GL_TEXTURE_MAX_ANISOTROPY", True),
    ("AddressU", "enum", 1, TEXTUREADDRESS, None, "GL_TEXTURE_WRAP_S", True),
    ("AddressV", "enum", 1, TEXTUREADDRESS, None, "GL_TEXTURE_WRAP_T", True),
    ("AddressW", "enum", 1, TEXTUREADDRESS, None, "GL_TEXTURE_WRAP_R", True),
    ("BorderColor", "color", 0, None, None, "GL_TEXTURE_BORDER_COLOR", True),
    ("MipMapLodBias", "float", 0.0, None, None, "GL_TEXTURE_LOD_BIAS", True),
    ("MaxMipLevel", "uint", 0, None, None, "GL_TEXTURE_MIN_LOD = MaxMipLevel", True),
    ("SRGBTexture", "bool", False, None, None, "sRGB internal format or decode in the shader", True),
    ("ElementIndex", "uint", 0, None, None, "multi-element textures; ignored", False),
    ("DMAPOffset", "uint", 0, None, None, "displacement maps; ignored", False),
)
# The D3D10 `Filter` also appears in D3D9 sampler_state blocks (NV shadowMap.fxh); it expands to
# MinFilter/MagFilter/MipFilter.  Its default is the D3D10 name of D3D9's Point/Point filters.
_D3D9_SAMPLER_FILTER = ("Filter", "enum", 0x00, FILTER10, None, "expands to MinFilter/MagFilter/MipFilter", True)

# In a pass, the sampler states address sampler register n: `MinFilter[0] = Linear;`.
_PASS = _D3D9_RENDER + tuple(
    (name, kind, default, values, 15, gl, False)
    for name, kind, default, values, _, gl, _ in _D3D9_SAMPLER if name != "Texture"
)

_SAMPLER_STATE = (
    ("Filter", "enum", 0x15, FILTER10, None, "GL min/mag filters (+ compare mode for COMPARISON_*)", True),
    ("AddressU", "enum", 3, TEXTUREADDRESS10, None, "GL_TEXTURE_WRAP_S", True),
    ("AddressV", "enum", 3, TEXTUREADDRESS10, None, "GL_TEXTURE_WRAP_T", True),
    ("AddressW", "enum", 3, TEXTUREADDRESS10, None, "GL_TEXTURE_WRAP_R", True),
    ("MipLODBias", "float", 0.0, None, None, "GL_TEXTURE_LOD_BIAS", True),
    ("MaxAnisotropy", "uint", 16, None, None, "GL_TEXTURE_MAX_ANISOTROPY (anisotropic filters only)", True),
    ("ComparisonFunc", "enum", 1, CMPFUNC10, None, "GL_TEXTURE_COMPARE_FUNC", True),
    ("BorderColor", "float4", _ZERO4, None, None, "GL_TEXTURE_BORDER_COLOR", True),
    ("MinLOD", "float", -FLT_MAX, None, None, "GL_TEXTURE_MIN_LOD", True),
    ("MaxLOD", "float", FLT_MAX, None, None, "GL_TEXTURE_MAX_LOD", True),
    ("Texture", "texture", None, None, None, "texture bound to the sampler's unit", True),
)

_BLEND_STATE = (
    ("AlphaToCoverageEnable", "bool", False, None, None, "GL_SAMPLE_ALPHA_TO_COVERAGE", True),
    ("BlendEnable", "bool", False, None, 7, "glEnablei(GL_BLEND, i)", True),
    # One set for all targets in fx_4_0; per-target arrays in fx_5_0.
    ("SrcBlend", "enum", 2, BLEND10, 7, "glBlendFuncSeparate source factor", True),
    ("DestBlend", "enum", 1, BLEND10, 7, "glBlendFuncSeparate destination factor", True),
    ("BlendOp", "enum", 1, BLENDOP10, 7, "glBlendEquationSeparate", True),
    ("SrcBlendAlpha", "enum", 2, BLEND10_ALPHA, 7, "glBlendFuncSeparate source alpha factor", True),
    ("DestBlendAlpha", "enum", 1, BLEND10_ALPHA, 7, "glBlendFuncSeparate destination alpha factor", True),
    ("BlendOpAlpha", "enum", 1, BLENDOP10, 7, "glBlendEquationSeparate alpha", True),
    ("RenderTargetWriteMask", "flags", 0x0F, COLORWRITE10, 7, "glColorMaski(i, ...)", True),
)

_DEPTH_STENCIL_STATE = (
    ("DepthEnable", "bool", True, None, None, "GL_DEPTH_TEST", True),
    ("DepthWriteMask", "enum", 1, DEPTHWRITEMASK10, None, "glDepthMask", True),
    ("DepthFunc", "enum", 2, CMPFUNC10, None, "glDepthFunc (D3D10 default LESS, D3D9 LessEqual)", True),
    ("StencilEnable", "bool", False, None, None, "GL_STENCIL_TEST", True),
    ("StencilReadMask", "uint", 0xFF, None, None, "glStencilFuncSeparate mask", True),
    ("StencilWriteMask", "uint", 0xFF, None, None, "glStencilMaskSeparate", True),
    ("FrontFaceStencilFail", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_FRONT) sfail", True),
    ("FrontFaceStencilDepthFail", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_FRONT) dpfail", True),
    ("FrontFaceStencilPass", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_FRONT) dppass", True),
    ("FrontFaceStencilFunc", "enum", 8, CMPFUNC10, None, "glStencilFuncSeparate(GL_FRONT) func", True),
    ("BackFaceStencilFail", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_BACK) sfail", True),
    ("BackFaceStencilDepthFail", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_BACK) dpfail", True),
    ("BackFaceStencilPass", "enum", 1, STENCILOP10, None, "glStencilOpSeparate(GL_BACK) dppass", True),
    ("BackFaceStencilFunc", "enum", 8, CMPFUNC10, None, "glStencilFuncSeparate(GL_BACK) func", True),
)

_RASTERIZER_STATE = (
    ("FillMode", "enum", 3, FILLMODE10, None, "glPolygonMode", True),
    ("CullMode", "enum", 3, CULL10, None, "GL_CULL_FACE + glCullFace", True),
    ("FrontCounterClockwise", "bool", False, None, None, "glFrontFace", True),
    ("DepthBias", "int", 0, None, None, "glPolygonOffset units", True),
    ("DepthBiasClamp", "float", 0.0, None, None, "glPolygonOffsetClamp (GL 4.6), else ignored", True),
    ("SlopeScaledDepthBias", "float", 0.0, None, None, "glPolygonOffset factor", True),
    ("DepthClipEnable", "bool", True, None, None, "false: GL_DEPTH_CLAMP", True),
    ("ScissorEnable", "bool", False, None, None, "GL_SCISSOR_TEST", True),
    ("MultisampleEnable", "bool", False, None, None, "GL_MULTISAMPLE", True),
    ("AntialiasedLineEnable", "bool", False, None, None, "GL_LINE_SMOOTH", True),
)

_ROWS = {
    "pass": _PASS,
    "sampler": _D3D9_SAMPLER + (_D3D9_SAMPLER_FILTER,),
    "SamplerState": _SAMPLER_STATE,
    "BlendState": _BLEND_STATE,
    "DepthStencilState": _DEPTH_STENCIL_STATE,
    "RasterizerState": _RASTERIZER_STATE,
}

# Other spellings found in the MS docs and in vkd3d's tables (STATES.md §5.2, §5.3, §6).
_ALIASES = {
    "pass": {"SRBTexture": "SRGBTexture", "TextCoordIndex": "TexCoordIndex",
             "EnableAdaptiveTesselation": "EnableAdaptiveTessellation"},
    "sampler": {"SRBTexture": "SRGBTexture"},
    "SamplerState": {},
    "BlendState": {},
    "DepthStencilState": {"FrontFaceStencilZFail": "FrontFaceStencilDepthFail",
                          "BackFaceStencilZFail": "BackFaceStencilDepthFail"},
    "RasterizerState": {"ZClipEnable": "DepthClipEnable", "AntializedLineEnable": "AntialiasedLineEnable"},
}

# Integer states narrower than a dword: (group, name) -> (lowest, highest).
_RANGES = {
    ("pass", "AlphaRef"): (0, 255),
    ("pass", "StencilRef"): (0, 255),
    ("pass", "MaxAnisotropy"): (1, 16),
    ("sampler", "MaxAnisotropy"): (1, 16),
    ("SamplerState", "MaxAnisotropy"): (1, 16),
    ("DepthStencilState", "StencilReadMask"): (0, 255),
    ("DepthStencilState", "StencilWriteMask"): (0, 255),
}
_KIND_RANGES = {"int": (-(1 << 31), (1 << 31) - 1), "uint": (0, (1 << 32) - 1)}

# Texture-stage defaults that differ by stage (stages 0-7): stage 0 modulates, later stages are
# disabled, and each stage reads its own coordinate set.
_STAGE_DEFAULTS = {
    "ColorOp": (4, 1, 1, 1, 1, 1, 1, 1),
    "AlphaOp": (2, 1, 1, 1, 1, 1, 1, 1),
    "TexCoordIndex": (0, 1, 2, 3, 4, 5, 6, 7),
}


@dataclass(frozen=True)
class StateDef:
    name: str                  # canonical spelling
    group: str
    kind: str                  # bool int uint float float3 float4 color enum flags matrix texture sampler shader
    default: object            # the Direct3D default (numeric value for enums and flags)
    enum: Mapping[str, int] | None
    max_index: int | None      # None: not indexable
    index_required: bool
    gl: str
    supported: bool


def _build() -> tuple[dict[str, tuple[StateDef, ...]], dict[str, dict[str, StateDef]]]:
    tables: dict[str, tuple[StateDef, ...]] = {}
    lookup: dict[str, dict[str, StateDef]] = {}
    for group in GROUPS:
        defs = tuple(StateDef(name, group, kind, default, values, max_index, False, gl, supported)
                     for name, kind, default, values, max_index, gl, supported in _ROWS[group])
        by_name = {d.name.lower(): d for d in defs}
        assert len(by_name) == len(defs), group
        for alias, target in _ALIASES[group].items():
            by_name[alias.lower()] = by_name[target.lower()]
        tables[group], lookup[group] = defs, by_name
    return tables, lookup


_TABLES, _LOOKUP = _build()


# --------------------------------------------------------------------------- lookups


def _group(group: str) -> dict[str, StateDef]:
    try:
        return _LOOKUP[group]
    except KeyError:
        raise ValueError(f"unknown state group {group!r}; expected one of {GROUPS}") from None


def states(group: str) -> tuple[StateDef, ...]:
    """Every state of a group, in table order."""
    _group(group)
    return _TABLES[group]


def find_state(group: str, name: str) -> StateDef | None:
    """The state `name` (any case, documented variant spellings too) of a group."""
    return _group(group).get(name.lower())


def suggest_state(group: str, name: str) -> str | None:
    """The canonical name of the state closest to `name`, for "did you mean"."""
    table = _group(group)
    match = closest(name.lower(), table)
    return table[match].name if match else None


def resolve_ident(state: StateDef, ident: str) -> object | None:
    """A bare identifier written as the value of `state` -> the value it stands for, or None."""
    if state.kind == "bool":
        return {"TRUE": True, "FALSE": False}.get(ident.upper())
    if state.enum is not None:
        return state.enum.lookup(ident)
    return None


def suggest_value(state: StateDef, ident: str) -> str | None:
    """The canonical value name closest to `ident`, for "did you mean"."""
    if state.kind == "bool":
        names, prefixes = ("true", "false"), ()
    elif state.enum is not None:
        names, prefixes = tuple(state.enum.canonical()), state.enum.prefixes
    else:
        return None
    up = ident.upper()
    up = next((up[len(p):] for p in prefixes if up.startswith(p)), up)
    keys = {_key(n): n for n in names}
    match = closest(_key(up), keys)
    return keys[match] if match else None


def check_index(state: StateDef, index: int | None) -> str | None:
    """An error message when `State[index]` is not valid, else None (no index means 0)."""
    if index is None:
        return None
    if state.max_index is None:
        return f"{state.name} takes no index"
    if not 0 <= index <= state.max_index:
        return f"{state.name} index must be between 0 and {state.max_index}"
    return None


def default_at(state: StateDef, index: int | None) -> object:
    """The default of `State[index]` (texture stages differ by stage)."""
    per_stage = _STAGE_DEFAULTS.get(state.name) if state.group == "pass" else None
    if per_stage and index is not None and 0 <= index < len(per_stage):
        return per_stage[index]
    return state.default


def defaults(group: str) -> dict[str, object]:
    """Canonical name -> default for every state of a group (index 0 of indexed states)."""
    return {d.name: d.default for d in states(group)}


# --------------------------------------------------------------------------- values


def _is_number(v: object) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _as_int(v: object) -> int | None:
    """An integer value (bools are 0/1; integral floats cast as D3D does), else None."""
    if isinstance(v, int):
        return int(v)
    if isinstance(v, float) and v.is_integer():
        return int(v)
    return None


def _is_vector(v: object, n: int) -> bool:
    return isinstance(v, tuple) and len(v) == n and all(_is_number(x) for x in v)


def _is_matrix(v: object) -> bool:
    if isinstance(v, tuple) and v and all(isinstance(r, tuple) for r in v):
        return len(v) <= 4 and all(1 <= len(r) <= 4 and all(_is_number(x) for x in r) for r in v)
    return isinstance(v, tuple) and 1 <= len(v) <= 16 and all(_is_number(x) for x in v)


def _names_list(names: ValueNames) -> str:
    return ", ".join(names.canonical())


def check_value(state: StateDef, value) -> str | None:
    """An error message when `value` (folded, or a Ref) cannot be assigned to `state`, else None.

    A Ref to a parameter is accepted for every state: D3DX reads the parameter when the pass
    begins.  NULL (None) is accepted for the object kinds only.
    """
    kind, name = state.kind, state.name
    if isinstance(value, Ref):
        return None
    if kind in ("texture", "sampler", "shader"):
        if value is None or (kind == "shader" and isinstance(value, ShaderBinding)):
            return None
        what = {"texture": "a texture (<name> or NULL)", "sampler": "a sampler (<name> or NULL)",
                "shader": "a shader (compile <profile> f(...), a shader variable or NULL)"}[kind]
        return f"{name} expects {what}"
    if kind == "bool":
        ok = isinstance(value, bool) or (_is_number(value) and value in (0, 1))
        return None if ok else f"{name} expects true or false"
    if kind in ("int", "uint"):
        lo, hi = _RANGES.get((state.group, name), _KIND_RANGES[kind])
        n = _as_int(value)
        if n is not None and lo <= n <= hi:
            return None
        if (lo, hi) == _KIND_RANGES[kind]:
            return f"{name} expects {'an unsigned integer' if kind == 'uint' else 'an integer'}"
        return f"{name} expects an integer from {lo} to {hi}"
    if kind == "float":
        return None if _is_number(value) else f"{name} expects a number"
    if kind in ("float3", "float4"):
        return None if _is_vector(value, int(kind[-1])) else f"{name} expects a {kind}"
    if kind == "matrix":
        return None if _is_matrix(value) else f"{name} expects a matrix"
    if kind == "color":
        n = _as_int(value) if not isinstance(value, bool) else None
        if _is_vector(value, 4) or (n is not None and 0 <= n <= 0xFFFFFFFF):
            return None
        return f"{name} expects a color (float4 or 0xAARRGGBB)"
    names = state.enum
    n = _as_int(value)
    if kind == "enum":
        # true/false only where the enumeration names them (ZEnable)
        bool_ok = not isinstance(value, bool) or names.lookup(str(value)) is not None
        if n is not None and bool_ok and names.name_of(n) is not None:
            return None
        return f"{name} expects one of {_names_list(names)}"
    # flags
    if n is not None and not isinstance(value, bool) and n >= 0 and n & ~names.mask == 0:
        return None
    return f"{name} expects a combination of {_names_list(names)}"


def _num(v: float | int) -> str:
    if isinstance(v, int):
        return str(v)
    r = repr(float(v))
    return r[:-2] if r.endswith(".0") else r


def _plain(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Ref):
        return v.name if v.index is None else f"{v.name}[{v.index}]"
    if isinstance(v, tuple):
        return "{" + ", ".join(_plain(x) for x in v) + "}"
    if _is_number(v):
        return _num(v)
    return "NULL" if v is None else str(v)


def _flags_text(names: ValueNames, value: int) -> str:
    exact = names.name_of(value)
    if exact is not None:
        return exact
    parts, rest = [], value
    for name, bits in sorted(names.canonical().items(), key=lambda item: -item[1]):
        if bits and rest & bits == bits:
            parts.append((bits, name))
            rest &= ~bits
    if not parts:
        return str(value)
    if rest:
        parts.append((rest, str(rest)))
    return "|".join(name for _, name in sorted(parts))


def value_text(state: StateDef, value) -> str:
    """How a reader names a resolved value: "CCW", "Red|Green|Blue", "true", "0.5", "<tex>"."""
    if isinstance(value, Ref):
        return f"<{_plain(value)}>"
    if value is None:
        return "NULL"
    if isinstance(value, ShaderBinding):
        return f"compile {value.profile} {value.entry}({', '.join(_plain(a) for a in value.args)})"
    kind = state.kind
    if kind == "bool" and _is_number(value):
        return "true" if value else "false"
    if kind in ("enum", "flags") and _as_int(value) is not None:
        n = _as_int(value)
        if kind == "flags":
            return _flags_text(state.enum, n)
        name = state.enum.name_of(n)
        return name if name is not None else str(n)
    if kind == "color" and isinstance(value, int) and not isinstance(value, bool):
        return f"0x{value:08X}"
    if kind == "uint" and isinstance(value, int) and value > 0xFFFF:
        return f"0x{value:X}"
    if isinstance(value, tuple) and kind in ("float3", "float4", "color"):
        return f"float{len(value)}({', '.join(_plain(x) for x in value)})"
    return _plain(value)
