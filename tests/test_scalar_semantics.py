"""HLSL scalar semantics GLSL leaves undefined, and the emitter's choice of wrapper: shift
counts masked to their low 5 bits, float to int / uint as Direct3D 10's ftoi / ftou, pow's
documented special cases, f32tof16 / f16tof32 per component.  The values are checked on the
driver by the conformance suite (operators/bitwise, literals/conversions, intrinsics/exponential,
intrinsics/bits); these tests pin what is emitted where a driver cannot tell (Mesa masks shift
counts itself) and where a wrapper is proved unnecessary, and the constant folder's rule."""

from __future__ import annotations

import math
import re

import pytest

from fxc.diagnostics import render_all
from fxc.pipeline import compile_source
from fxc.semantic import intrinsics
from fxc.semantic.types import Kind
from fxc.semantic.values import scalar_cast

DECLS = """
float4 F; float X; float Y; int S; uint U; int4 C; float3 N; float3 H;
struct VOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
VOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VOut o; o.pos = p; o.uv = uv; return o; }
"""


def body_of(statements: str, target: str = "glsl330") -> str:
    """The GLSL body of a ps_5_0 entry point PS(VOut i) made of `statements`."""
    src = (DECLS + "float4 PS(VOut i) : SV_Target {\n" + statements + "\n}\n"
           "technique T { pass { SetVertexShader(CompileShader(vs_5_0, VS()));"
           " SetPixelShader(CompileShader(ps_5_0, PS())); } }")
    r = compile_source(src, "t.fx", target)
    assert r.ok, render_all(r.diags)
    ps = r.passes[0].sources["ps"]
    return ps[ps.index("vec4 PS("):ps.index("void main")]


@pytest.mark.parametrize("hlsl, glsl", [
    ("return S << U;", "S << (U & 31u)"),
    ("return S >> S;", "S >> (S & 31)"),
    ("return C << C;", "C << (C & 31)"),
    ("return U >> S;", "U >> (uint(S) & 31u)"),          # a uint's count is converted to uint
    ("return S << 31;", "(S << 31)"),                     # a constant in 0..31: as written
    ("return S << 33;", "(S << 1)"),                      # other constants: masked here
    ("return S >> -1;", "(S >> 31)"),
    ("return C << int4(0, 32, 33, -31);", "C << ivec4(0, 0, 1, 1)"),
    ("int k = S; k <<= S; return k;", "k <<= (S & 31);"),
    ("int k = S; k >>= 40; return k;", "k >>= 8;"),
])
def test_shift_counts_are_masked_to_five_bits(hlsl, glsl):
    assert glsl in body_of(hlsl)


@pytest.mark.parametrize("hlsl, glsl", [
    ("return (int)X;", "fxc_ftoi(X)"),
    ("return (uint)X;", "fxc_ftou(X)"),
    ("return (int4)F;", "fxc_ftoi(F)"),
    ("return float4((uint2)F.xy, 0, 0);", "fxc_ftou(F.xy)"),
    ("return (int4)X;", "ivec4(fxc_ftoi(X))"),               # converted once, then splat
    ("int k = X; return k;", "int k = fxc_ftoi(X);"),         # implicit conversions too
    ("return float4(int3(F.xy, 1), 0);", "ivec3(fxc_ftoi(F.xy), 1)"),    # and a constructor's float arguments
    ("return D3DCOLORtoUBYTE4(F);", "fxc_ftoi(F.zyxw * 255.001953)"),
    # constants are folded with the same rule
    ("return (int)3e9;", "return vec4(2147483647);"),
    ("return (uint)-7.5;", "return vec4(0u);"),
    ("return (int)(1.0 / 0.0);", "return vec4(2147483647);"),
    ("return (uint)(0.0 / 0.0);", "return vec4(0u);"),
    # a pixel's coordinates are in range: GLSL's conversion is exact
    ("return float4((int2)i.pos.xy, 0, 0);", "ivec2(i.pos.xy)"),
    ("return float4(int3(i.pos.xy, 0), 0);", "ivec3(i.pos.xy, 0)"),
    ("return (int)i.pos.y;", "int(i.pos.y)"),
    ("return (int)i.pos.z;", "fxc_ftoi(i.pos.z)"),           # depth is not a pixel coordinate
    ("i.pos.xy *= 1e20; return float4((int2)i.pos.xy, 0, 0);", "fxc_ftoi(i.pos.xy)"),   # written
])
def test_float_to_int_conversions_follow_ftoi(hlsl, glsl):
    assert glsl in body_of(hlsl)


@pytest.mark.parametrize("hlsl, fn", [
    ("pow(X, Y)", "fxc_pow("),                                    # both special cases
    ("pow(saturate(dot(N, H)), Y)", "fxc_pow_nonneg("),            # x >= 0: only 0^y, y < 0
    ("pow(abs(X), Y)", "fxc_pow_nonneg("),
    ("pow(X * X, Y)", "fxc_pow_nonneg("),
    ("pow(dot(N, N), Y)", "fxc_pow_nonneg("),
    ("pow(length(N), Y)", "fxc_pow_nonneg("),
    ("pow(X, 2.2)", "fxc_pow_posexp("),                            # y > 0: only x < 0
    ("pow(X, abs(Y) + 1)", "fxc_pow_posexp("),
    ("pow(saturate(X), 16)", "pow("),                              # x >= 0, y > 0: bare
    ("pow(max(X, 1e-4), Y)", "pow("),                              # x > 0: bare
    ("pow(saturate(X) + 0.5, Y)", "pow("),
    ("pow(X * Y, Y)", "fxc_pow("),                                 # nothing proved
    ("pow(1.0 - abs(X), Y)", "fxc_pow("),
    ("pow(dot(N, H), Y)", "fxc_pow("),
    ("pow(lerp(1, 0, X), Y)", "fxc_pow("),                         # lerp can leave [a, b]
    ("pow(exp(X), -Y)", "fxc_pow_nonneg("),                        # exp can underflow to 0
])
def test_pow_wrapper_leaves_out_what_is_proved(hlsl, fn):
    body = body_of(f"return {hlsl};")
    call = re.search(r"return vec4\((\w+)\(", body).group(1) + "("
    assert call == fn, body


def test_pow_of_constants_is_folded_with_microsofts_table():
    body = body_of("return float4(pow(-2.0, 2.0), pow(0.0, -1.0), pow(0.0, 3.0), pow(4.0, 0.5));")
    assert "vec4(uintBitsToFloat(0x7fc00000u), uintBitsToFloat(0x7f800000u), 0.0, 2.0)" in body


@pytest.mark.parametrize("x, y, expected", [
    (-2.0, 2.0, math.nan), (-2.0, 0.5, math.nan), (-0.5, 0.0, math.nan), (0.0, -1.0, math.inf),
    (0.0, 2.0, 0.0), (2.0, 0.0, 1.0), (4.0, -0.5, 0.5), (10.0, 400.0, math.inf),
])
def test_folded_pow(x, y, expected):
    got = intrinsics._SCALAR_FOLD["pow"](x, y)
    assert (math.isnan(got) and math.isnan(expected)) or got == expected


@pytest.mark.parametrize("value, kind, expected", [
    (2147483520.0, Kind.INT, 2147483520), (2147483648.0, Kind.INT, 2147483647),
    (1e10, Kind.INT, 2147483647), (-2147483648.0, Kind.INT, -2147483648), (-1e10, Kind.INT, -2147483648),
    (math.inf, Kind.INT, 2147483647), (-math.inf, Kind.INT, -2147483648), (math.nan, Kind.INT, 0),
    (-2.9, Kind.INT, -2), (4294967040.0, Kind.UINT, 4294967040), (4294967296.0, Kind.UINT, 4294967295),
    (-0.5, Kind.UINT, 0), (-1e10, Kind.UINT, 0), (math.nan, Kind.UINT, 0), (math.inf, Kind.UINT, 4294967295),
    (7.9, Kind.UINT, 7), (5e9, Kind.MIN16UINT, 4294967295),
])
def test_folded_float_to_int_clamps_as_ftoi(value, kind, expected):
    assert scalar_cast(value, kind) == expected


def test_integers_still_wrap():
    assert scalar_cast(1 << 32 | 5, Kind.INT) == 5
    assert scalar_cast(-1, Kind.UINT) == 0xFFFFFFFF


@pytest.mark.parametrize("hlsl, glsl", [
    ("return f32tof16(F);", "fxc_f32tof16(F)"),
    ("return float4(f32tof16(F.xyz), f32tof16(X));", "packHalf2x16(vec2(X, 0.0))"),
    ("return float4(f16tof32(uint3(U, U, U)), 0);", "fxc_f16tof32(uvec3(U, U, U))"),
    ("return float4(f16tof32(uint2(U, 1)), f16tof32(U), 0);", "unpackHalf2x16(U).x"),
])
def test_f32tof16_and_f16tof32_take_vectors(hlsl, glsl):
    for target in ("glsl330", "es300", "glsl450"):
        assert glsl in body_of(hlsl, target)
