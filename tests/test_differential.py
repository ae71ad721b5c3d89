"""Differential test against glslang's own HLSL front end: the same shaders, compiled by glslang
(`glslangValidator -D --hlsl-dx9-compatible`, Vulkan SPIR-V loaded through GL_ARB_gl_spirv) and by
fxc (glsl330 on the driver), rendered on identical inputs and compared pixel by pixel.

glslang's SPIR-V keeps Vulkan's clip space (no y flip), so its image is flipped before the
comparison; its DX9 mode does not map a struct member's `POSITION` to the position output, so the
plain HLSL given to it uses SV_Position there.  Cases where the two disagree and Microsoft's
documentation says fxc is right are listed with the reason instead of being compared.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

from fxc.backend.spirv import find_tool
from fxc.diagnostics import render_all
from fxc.pipeline import compile_source
from gpu import has_gl_spirv, render_quad, render_spirv
from test_spirv_execution import CASES as SPIRV_CASES, moderngl_uniforms, source
from test_translation_gpu import SCALAR_CASES, VECTOR_CASES, VECTOR_INPUTS

pytestmark = pytest.mark.skipif(not has_gl_spirv(), reason="the GL driver has no GL_ARB_gl_spirv")

CASES = [c for c in SPIRV_CASES if c[0] != "vpos"] + [
    ("lerp_saturate", "float4 a; float4 b;", "return saturate(lerp(a, b, uv.x) * 1.5);",
     {"a": np.array([0, 0.2, 0.4, 1], "f4"), "b": np.array([1, -0.5, 2, 0], "f4")}),
    ("reflect_refract", "float3 n;", "float3 i = normalize(float3(uv - 0.5, -1));"
     " return float4(reflect(i, normalize(n)) * 0.5 + refract(i, normalize(n), 0.66) * 0.5, 1);",
     {"n": np.array([0.1, 0.2, 1.0], "f4")}),
    ("pow_exp", "float e;", "return float4(pow(uv.x + 0.1, e), exp2(-uv.y * e), log2(uv.x + 1), sqrt(uv.y));",
     {"e": np.float32(2.5)}),
    ("matrix_ops", "float3x3 R;", "float3 v = mul(float3(uv, 1), R); return float4(v, determinant(R));",
     {"R": np.array([[0.5, 0.1, 0], [0.2, 0.9, 0.1], [0, 0.3, 1]], "f4")}),
] + [(f"scalar:{expr}", "", f"float r = {expr}; return float4(r, 0, 0, 1);", {}) for expr, _ in SCALAR_CASES] + [
    (f"vector:{expr}", "float4 a; float4 b;", f"return (float4)({expr});",
     {k: np.array(v, "f4") for k, v in VECTOR_INPUTS.items()}) for expr, _ in VECTOR_CASES]

# Where glslang departs from Microsoft's definitions (fxc's own values are checked against those
# definitions in test_translation_gpu.py); strict: if glslang starts agreeing, this list is stale.
GLSLANG_DISAGREES = {
    "scalar:fmod(-7.5, 2)": "fmod's result has the sign of x (Microsoft); glslang emits GLSL mod, floor-based",
    "scalar:fmod(7.5, -2)": "fmod's result has the sign of x (Microsoft); glslang emits GLSL mod, floor-based",
    "vector:fmod(a, b)": "fmod's result has the sign of x (Microsoft); glslang emits GLSL mod, floor-based",
    "scalar:round(2.5)": "round rounds halfway cases to the nearest even (Microsoft); glslang rounds 2.5 up",
}

# The plain HLSL glslang reads: the same functions with SV_Position as the vertex output
PLAIN_VS = """
struct V { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
V QuadVS(float4 pos : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = pos; o.uv = uv; return o; }
"""


def glslang_modules(decls: str, body: str) -> tuple[bytes, bytes, dict[str, int]] | None:
    """SPIR-V of the plain HLSL from glslang, and the $Global block's offsets; None if rejected."""
    hlsl = "#pragma pack_matrix(row_major)\n" + decls + PLAIN_VS + \
        f"float4 PS(float2 uv : TEXCOORD0) : SV_Target {{ {body} }}\n"
    tool = find_tool("glslangValidator")
    modules = {}
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "shader.hlsl"
        src.write_text(hlsl)
        for entry, stage in (("QuadVS", "vert"), ("PS", "frag")):
            out = Path(tmp) / f"{stage}.spv"
            r = subprocess.run([tool, "-D", "--hlsl-dx9-compatible", "-V", "--auto-map-bindings",
                                "--auto-map-locations", "-e", entry, "-S", stage, str(src), "-o", str(out)],
                               capture_output=True, text=True)
            if r.returncode != 0:
                return None
            modules[stage] = out.read_bytes()
        dis = subprocess.run([find_tool("spirv-dis"), str(Path(tmp) / "frag.spv")], capture_output=True,
                             text=True).stdout
    names = dict(re.findall(r'OpMemberName %_Global (\d+) "(\w+)"', dis))
    offsets = {names[k]: int(v) for k, v in re.findall(r"OpMemberDecorate %_Global (\d+) Offset (\d+)", dis)
               if k in names}
    return modules["vert"], modules["frag"], offsets


def global_block(offsets: dict[str, int], values: dict) -> bytes:
    buf = bytearray(max(offsets.values(), default=0) + 256)
    for name, off in offsets.items():
        v = np.asarray(values[name])
        if v.ndim == 2:  # row_major: each HLSL row one 16-byte register
            for r, row in enumerate(v):
                buf[off + 16 * r: off + 16 * r + 4 * len(row)] = row.astype("f4").tobytes()
        else:
            packed = v.astype("i4" if v.dtype.kind == "i" else "f4").tobytes()
            buf[off: off + len(packed)] = packed
    return bytes(buf)


@pytest.mark.parametrize("name,decls,body,values", [
    pytest.param(*c, marks=pytest.mark.xfail(strict=True, reason=GLSLANG_DISAGREES[c[0]]))
    if c[0] in GLSLANG_DISAGREES else c for c in CASES], ids=[c[0] for c in CASES])
def test_fxc_agrees_with_glslang(name, decls, body, values):
    ours = compile_source(source(decls, body), "t.fx", "glsl330")
    assert ours.ok, render_all(ours.diags)
    cp = ours.passes[0]
    mine = render_quad(cp.sources["vs"], cp.sources["ps"], (4, 4), moderngl_uniforms(values),
                       ("a_POSITION0", "a_TEXCOORD0"))
    theirs = glslang_modules(decls, body)
    if theirs is None:
        pytest.skip("glslang's HLSL front end rejects this shader")
    vs, ps, offsets = theirs
    other = render_spirv(vs, ps, (4, 4), global_block(offsets, values) if offsets else None, (b"QuadVS", b"PS"))
    other = np.flipud(other)  # Vulkan clip space: glslang does not flip y
    assert np.allclose(mine, other, atol=2e-6), (mine, other)
