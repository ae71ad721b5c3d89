"""SPIR-V is executed, not only validated: on a driver with GL_ARB_gl_spirv (Mesa's llvmpipe has
it), the SPIR-V of a pass renders what the glsl330 path renders, with its uniforms filled through
the std140 offsets the reflection gives."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from fxc.backend import spirv
from fxc.diagnostics import render_all
from fxc.pipeline import compile_source
from gpu import has_gl_spirv, render_quad, render_spirv

pytestmark = pytest.mark.skipif(not has_gl_spirv(), reason="the GL driver has no GL_ARB_gl_spirv")

VS = """
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; };
V QuadVS(float4 pos : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = pos; o.uv = uv; return o; }
"""

M = np.arange(16, dtype="f4").reshape(4, 4) / 7.0
CASES = [
    ("uv", "", "return float4(uv, 1 - uv.x, 1);", {}),
    ("vpos", "", "return float4(vpos / 4, 0, 1);", {}),
    ("mul", "float4x4 M;", "return mul(float4(uv, 1, 1), M);", {"M": M}),
    ("mul_mv", "float4x4 M; float4 tint;", "return mul(M, float4(uv, 0.5, 1)) * tint;",
     {"M": M, "tint": np.array([1, 0.5, 0.25, 1], "f4")}),
    ("math", "float k;", "return float4(fmod(uv.x * k, 0.3), frac(-uv.y * k), round(uv.x * 5) / 5, sign(uv.x - 0.5));",
     {"k": np.float32(3.7)}),
    ("ints", "int n;", "int3 q = (int3)(float3(uv, 0.5) * 9) - n; return float4(q / 2, q.x % 3) / 4;",
     {"n": np.int32(4)}),
    ("select", "float2 mid;", "bool2 b = uv > mid; float2 s = b ? uv : 1 - uv; return float4(s, b.x && b.y, 1);",
     {"mid": np.array([0.4, 0.6], "f4")}),
    ("loops", "float4 w[3];", "float4 acc = 0; for (int i = 0; i < 3; i++) acc += w[i] * (i + uv.x); return acc;",
     {"w": np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], "f4")}),
]


def source(decls: str, body: str) -> str:
    return VS + decls + f"\nfloat4 PS(float2 uv : TEXCOORD0, float2 vpos : VPOS) : COLOR {{ {body} }}\n" \
        "technique T { pass P { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 PS(); } }\n"


def std140_block(uniforms: list[dict], values: dict) -> bytes:
    """The uniform block's bytes from the reflection's offsets: matrices as HLSL rows, each row
    one vec4-aligned column of the GLSL matrix (DESIGN.md's convention)."""
    size = max((u["offset"] + 256 for u in uniforms), default=16)
    buf = bytearray(size)
    for u in uniforms:
        v = np.asarray(values[u["parameter"]])
        off = u["offset"]
        if u["array_size"]:
            for k, row in enumerate(v):
                packed = row.astype("f4" if row.dtype.kind == "f" else "i4").tobytes()
                buf[off + 16 * k: off + 16 * k + len(packed)] = packed
        elif v.ndim == 2:
            for r, row in enumerate(v):
                buf[off + 16 * r: off + 16 * r + 4 * len(row)] = row.astype("f4").tobytes()
        else:
            packed = v.astype("i4" if v.dtype.kind == "i" else "f4").tobytes()
            buf[off: off + len(packed)] = packed
    return bytes(buf)


def moderngl_uniforms(values: dict) -> dict:
    out = {}
    for k, v in values.items():
        v = np.asarray(v)
        if v.ndim == 0:
            out[k] = v.item()
        elif v.ndim == 2 and v.shape[0] == v.shape[1]:  # a matrix, HLSL rows as its bytes
            out[k] = tuple(float(x) for x in v.flatten())
        elif v.ndim == 2:
            out[k] = [tuple(float(x) for x in row) for row in v]
        else:
            out[k] = tuple(v.tolist())
    return out


@pytest.mark.parametrize("name,decls,body,values", CASES, ids=[c[0] for c in CASES])
def test_spirv_renders_like_glsl330(name, decls, body, values):
    src = source(decls, body)
    gl330 = compile_source(src, "t.fx", "glsl330")
    assert gl330.ok, render_all(gl330.diags)
    cp = gl330.passes[0]
    expected = render_quad(cp.sources["vs"], cp.sources["ps"], (4, 4), moderngl_uniforms(values),
                           ("a_POSITION0", "a_TEXCOORD0"))

    g450 = compile_source(src, "t.fx", "glsl450")
    assert g450.ok, render_all(g450.diags)
    cp450 = g450.passes[0]
    modules = {}
    for stage, text in cp450.sources.items():
        module, log = spirv.compile_glsl(text, stage, target_env="opengl")
        assert module is not None, log
        ok, log = spirv.validate(module)
        assert ok, log
        modules[stage] = module
    uniforms = g450.reflection()["techniques"][0]["passes"][0]["uniforms"]
    got = render_spirv(modules["vs"], modules["ps"], (4, 4), std140_block(uniforms, values) if uniforms else None)
    assert np.allclose(got, expected, atol=1e-6), (got, expected)
    assert np.any(expected != 0)
