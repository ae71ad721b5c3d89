"""Translated shaders compute what the HLSL means: values rendered on the GL driver, read back and
compared with numpy, from Microsoft's definitions (not from what fxc happens to emit)."""

from __future__ import annotations

import numpy as np
import pytest

from fxc.diagnostics import render_all
from fxc.pipeline import compile_source
from gpu import render_quad

VS = """
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; };
V QuadVS(float4 pos : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = pos; o.uv = uv; return o; }
"""


def run_ps(body: str, decls: str = "", size=(1, 1), uniforms=None) -> np.ndarray:
    """Renders `float4 PS(...) { body }` over a full-screen quad; returns the RGBA32F pixels."""
    src = VS + decls + f"\nfloat4 PS(float2 uv : TEXCOORD0, float2 vpos : VPOS) : COLOR {{ {body} }}\n" \
        "technique T { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); } }\n"
    r = compile_source(src, "t.fx")
    assert r.ok, render_all(r.diags)
    cp = r.passes[0]
    return render_quad(cp.sources["vs"], cp.sources["ps"], size, uniforms, ("a_POSITION0", "a_TEXCOORD0"))


def value(body: str, decls: str = "", uniforms=None) -> np.ndarray:
    return run_ps(body, decls, (1, 1), uniforms)[0, 0]


def test_texcoord_origin_is_top_left():
    px = run_ps("return float4(uv, 0, 1);", size=(4, 4))
    # pixel centres: (0.125, 0.125) in the top-left pixel, row 0 of the image is the top
    assert np.allclose(px[0, 0, :2], [0.125, 0.125], atol=1e-6)
    assert np.allclose(px[3, 0, :2], [0.125, 0.875], atol=1e-6)
    assert np.allclose(px[0, 3, :2], [0.875, 0.125], atol=1e-6)


def test_vpos_grows_downwards_from_the_top_left_pixel():
    px = run_ps("return float4(vpos, 0, 1);", size=(4, 4))
    for row in range(4):
        for col in range(4):
            assert tuple(px[row, col, :2]) == (col, row)


def test_mul_row_vector_convention_with_uploaded_bytes():
    m = np.arange(16, dtype="f4").reshape(4, 4) / 10.0  # HLSL's M[row][col]
    v = np.array([1, 2, 3, 1], dtype="f4")
    got = value("return mul(float4(1, 2, 3, 1), M);", "float4x4 M;", {"M": tuple(m.flatten())})
    assert np.allclose(got, v @ m, rtol=1e-6)
    got = value("return mul(M, float4(1, 2, 3, 1));", "float4x4 M;", {"M": tuple(m.flatten())})
    assert np.allclose(got, m @ v, rtol=1e-6)
    got = value("return M[1];", "float4x4 M;", {"M": tuple(m.flatten())})
    assert np.allclose(got, m[1])
    got = value("return float4(M._m01, M._12, M._m30, M[2].w);", "float4x4 M;", {"M": tuple(m.flatten())})
    assert np.allclose(got, [m[0, 1], m[0, 1], m[3, 0], m[2, 3]])


def test_matrix_product_and_componentwise_multiply():
    a = np.arange(4, dtype="f4").reshape(2, 2) + 1
    b = np.array([[0.5, -1], [2, 3]], dtype="f4")
    decls = "float2x2 A; float2x2 B;"
    u = {"A": tuple(a.flatten()), "B": tuple(b.flatten())}
    got = value("float2x2 C = mul(A, B); return float4(C[0], C[1]);", decls, u)
    assert np.allclose(got, (a @ b).flatten())
    got = value("float2x2 C = A * B; return float4(C[0], C[1]);", decls, u)
    assert np.allclose(got, (a * b).flatten())


SCALAR_CASES = [
    ("fmod(-7.5, 2)", -1.5), ("fmod(7.5, -2)", 1.5), ("frac(-0.25)", 0.75),
    ("round(2.5)", 2.0), ("round(-2.5)", -2.0), ("round(3.5)", 4.0),
    ("(float)(-7 / 2)", -3.0), ("(float)(-7 % 2)", -1.0), ("(float)(7 % -2)", 1.0),
    ("saturate(1.5)", 1.0), ("sign(-3.0)", -1.0), ("lerp(2.0, 4.0, 0.25)", 2.5),
    ("step(0.5, 0.5)", 1.0), ("(float)(5u >> 1)", 2.0), ("(float)(-8 >> 1)", -4.0),
]


@pytest.mark.parametrize("expr,expected", SCALAR_CASES)
def test_scalar_semantics(expr, expected):
    got = value(f"float r = {expr}; return float4(r, 0, 0, 1);")
    assert got[0] == pytest.approx(expected, abs=1e-6)


VECTOR_INPUTS = {"a": (-7.5, 7.5, -1.5, 0.0), "b": (2.0, -2.0, 2.0, 4.0)}
VECTOR_CASES = [
    ("fmod(a, b)", [-1.5, 1.5, -1.5, 0.0]),
    ("(float4)((int4)a / (int4)b)", [-3.0, -3.0, 0.0, 0.0]),
    ("(float4)((int4)a % (int4)b)", [-1.0, 1.0, -1.0, 0.0]),
    ("round(a)", [-8.0, 8.0, -2.0, 0.0]),
    ("a > b ? a : b", [2.0, 7.5, 2.0, 4.0]),
    ("a < b", [1.0, 0.0, 1.0, 1.0]),
]


@pytest.mark.parametrize("expr,expected", VECTOR_CASES)
def test_vector_semantics_on_uniform_inputs(expr, expected):
    got = value(f"return (float4)({expr});", "float4 a; float4 b;", VECTOR_INPUTS)
    assert np.allclose(got, expected), got


def test_static_globals_and_struct_copies():
    decls = ("struct S { float3 c; float k; };\n"
             "static const float W[3] = { 0.25, 0.5, 0.25 };\n"
             "static float g = 2;\n"
             "S make(float k) { S s; s.c = float3(1, 2, 3) * k; s.k = k; return s; }\n")
    body = ("S s = make(g); S t = s; t.k = 9; float acc = 0;"
            " for (int i = 0; i < 3; i++) acc += W[i] * (i + 1);"
            " return float4(s.c.z, s.k, t.k, acc);")
    assert np.allclose(value(body, decls), [6.0, 2.0, 9.0, 2.0])


def test_out_inout_and_loops_with_legacy_scope():
    decls = "void twice(inout float x, out float y) { y = x; x *= 2; }\n"
    body = ("float a = 3, b = 0; twice(a, b);"
            " int i; for (i = 0; i < 5; i++) { if (i == 3) break; }"
            " int n = 0; for (int j = 0; j < 4; j++) { if (j == 1) continue; n += j; }"
            " return float4(a, b, i, n);")
    assert np.allclose(value(body, decls), [6.0, 3.0, 3.0, 5.0])


def test_switch_with_fallthrough():
    body = ("int k = (int)(uv.x * 0) + 1; float r = 0;"
            " switch (k) { case 0: r = 10; break; case 1: r += 1; case 2: r += 2; break; default: r = -1; }"
            " return float4(r, 0, 0, 1);")
    assert value(body)[0] == 3.0


def test_operands_keep_their_grouping():
    # regressions: mul's operands, swizzled conversions and ldexp/rcp/mad operands are expressions
    m = np.array([[1, 2, 0, 0], [0, 1, 3, 0], [0, 0, 1, 4], [1, 0, 0, 1]], "f4")
    a, b = np.array([0.5, 1.5, 2.5, 1], "f4"), np.array([0.25, 0.5, 0.75, 0], "f4")
    u = {"M": tuple(m.flatten()), "a": tuple(a), "b": tuple(b)}
    got = value("return mul(a - b, M);", "float4x4 M; float4 a; float4 b;", u)
    assert np.allclose(got, (a - b) @ m)
    got = value("float3 t = a + b; float2 s = (float2)(a * b) + t.xy; return float4(s, ldexp(a.x + b.x, 1), ldexp(a.y - b.y, 2));",
                "float4 a; float4 b;", u)
    assert np.allclose(got, [(a * b)[0] + (a + b)[0], (a * b)[1] + (a + b)[1], (a[0] + b[0]) * 2, (a[1] - b[1]) * 4])


def test_alpha_test_state_becomes_a_discard():
    # AlphaTestEnable with AlphaFunc = Greater and AlphaRef = 128: alpha 0.25 is discarded, 0.75 kept
    src = VS + ("float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(1, 1, 1, uv.x < 0.5 ? 0.25 : 0.75); }\n"
                "technique T { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS();"
                " AlphaTestEnable = true; AlphaFunc = Greater; AlphaRef = 128; } }\n")
    r = compile_source(src, "t.fx")
    assert r.ok, render_all(r.diags)
    cp = r.passes[0]
    px = render_quad(cp.sources["vs"], cp.sources["ps"], (4, 1), None, ("a_POSITION0", "a_TEXCOORD0"))
    assert np.allclose(px[0, :2], 0.0)                      # discarded: the cleared value stays
    assert np.allclose(px[0, 2:], [1.0, 1.0, 1.0, 0.75])


def test_casting_a_struct_to_a_vector_takes_its_leading_components_in_order():
    # found by the fuzzer (mut/3001/1701): `(float4)s` was emitted as vec4(s), which GLSL refuses
    decls = "struct S { int2 a; float2x2 m; bool b; };"
    got = value("S s = { int2(1, -2), float2x2(3, 4, 5, 6), true }; return (float4)s + (float)s;", decls)
    assert np.allclose(got, [1 + 1, -2 + 1, 3 + 1, 4 + 1])
