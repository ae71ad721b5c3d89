"""Gather over a sweep of coordinates, on the GPU, against Microsoft's definition written in numpy:
es300's texel-by-texel emulation (fxc/backend/gather.py) and glsl330's textureGather, for every
address mode on each axis, offsets, a Texture2DArray's slice and an integer texture.

The conformance cases (tests/conformance/textures/gather.fx) read the harness's textures, whose
red component is x alone; here the texture is the test's own, 5 x 3 (neither square nor a power of
two), red = x + 8 y (+ 64 slice), so that every texel of the footprint names itself.  Each pixel
gathers at its own footprint corner t (texel space, t's fractions 0.25 and 0.75: away from the
points where rounding could pick another footprint) and writes t and the slice coordinate to a
second target, from which the expected values are computed."""

from __future__ import annotations

import numpy as np
import pytest

from fxc.backend.gather import ADDRESS
from fxc.diagnostics import render_all
from fxc.pipeline import compile_source

W, H, SLICES = 5, 3, 3
BORDER = (0.5, 0.25, 0.75, 1.0)
MODES = {"wrap": "WRAP", "mirror": "MIRROR", "clamp": "CLAMP", "border": "BORDER", "mirror_once": "MIRROR_ONCE"}
SIZE = (32, 24)   # t.x from -5.75 to 9.75 (three widths), t.y from -5.75 to 5.75 (four heights)

EFFECT = """Texture2D{element} Tex; Texture2DArray Arr;
SamplerState S {{ Filter = MIN_MAG_MIP_POINT; AddressU = {u}; AddressV = {v}; BorderColor = float4(0.5, 0.25, 0.75, 1); }};
float4 VS(float4 p : POSITION) : SV_Position {{ return p; }}
void PS(float4 pos : SV_Position, out float4 gathered : SV_Target0, out float4 where : SV_Target1)
{{
    float2 t = floor(pos.xy) * 0.5 - 6.0 + 0.25;
    float2 uv = (t + 0.5) / float2({w}, {h});
    float z = fmod(floor(pos.x), 7) * 0.7 - 1.1;
    gathered = float4({read});
    where = float4(t, z, 0);
}}
technique X {{ pass P {{ SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(CompileShader(ps_5_0, PS())); }} }}
"""


def address(i: np.ndarray, n: int, mode: str) -> tuple[np.ndarray, np.ndarray]:
    """(the texel coordinate a mode makes of integer coordinate i, whether it is inside)."""
    inside = (i >= 0) & (i < n)
    if mode == "wrap":
        return i % n, inside
    if mode == "mirror":
        m = i % (2 * n)
        return np.where(m < n, m, 2 * n - 1 - m), inside
    if mode == "mirror_once":
        return np.minimum(np.where(i < 0, -1 - i, i), n - 1), inside
    return np.clip(i, 0, n - 1), inside


def expected(texels: np.ndarray, t: np.ndarray, offset, modes) -> np.ndarray:
    """Microsoft's Gather: (u0, v0) = floor(uv * size - 0.5) + offset, red of (u0, v1), (u1, v1),
    (u1, v0), (u0, v0), each through the address modes; BORDER outside is the border colour."""
    i0 = np.floor(t).astype(int) + np.asarray(offset)
    out = []
    for ku, kv in ((0, 1), (1, 1), (1, 0), (0, 0)):
        u, u_in = address(i0[..., 0] + ku, W, modes[0])
        v, v_in = address(i0[..., 1] + kv, H, modes[1])
        value = texels[v, u]
        out.append(np.where((u_in | (modes[0] != "border")) & (v_in | (modes[1] != "border")), value, BORDER[0]))
    return np.stack(out, -1)


def _texture(ctx, array: bool, dtype: str, modes):
    """The test's texture, its wrap modes and border colour set as the sampler states say (glsl330's
    textureGather reads them; es300's emulation reads the states written into the shader)."""
    from gpu import gl
    from fxc.runtime import samplers as SP

    y, x = np.mgrid[0:H, 0:W]
    red = np.stack([x + 8 * y + 64 * s for s in range(SLICES)]) if array else x + 8 * y
    data = np.stack([red, np.full_like(red, 7), np.full_like(red, 9), np.ones_like(red)], -1).astype(dtype)
    tex = ctx.texture_array((W, H, SLICES), 4, data.tobytes(), dtype=dtype) if array else \
        ctx.texture((W, H), 4, data.tobytes(), dtype=dtype)
    GL = gl()
    target = GL.GL_TEXTURE_2D_ARRAY if array else GL.GL_TEXTURE_2D
    GL.glBindTexture(target, tex.glo)
    for pname in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(target, pname, GL.GL_NEAREST)
    code = {name: k for k, name in ADDRESS.items()}   # D3D's numbers, which the runtime maps to GL's
    for pname, mode in ((GL.GL_TEXTURE_WRAP_S, modes[0]), (GL.GL_TEXTURE_WRAP_T, modes[1])):
        GL.glTexParameteri(target, pname, SP.ADDRESS[code[mode]])
    GL.glTexParameterfv(target, GL.GL_TEXTURE_BORDER_COLOR, np.array(BORDER, "f4"))
    GL.glBindTexture(target, 0)
    return tex, (red[..., None] if not array else red)


CASES = [  # (AddressU, AddressV, offset): every mode on each axis, beside another
    ("wrap", "mirror", (0, 0)), ("mirror", "clamp", (-3, 2)), ("clamp", "border", (0, 0)),
    ("border", "mirror_once", (2, -1)), ("mirror_once", "wrap", (0, 0)), ("border", "border", (-1, -2)),
]


def _run(target: str, modes, read: str, element: str = "", array: bool = False, dtype: str = "f4"):
    from gpu import context, render_textured

    src = EFFECT.format(element=element, u=MODES[modes[0]], v=MODES[modes[1]], w=W, h=H, read=read)
    r = compile_source(src, "t.fx", target)
    assert r.ok, render_all(r.diags)
    rp = r.reflection()["techniques"][0]["passes"][0]
    ps = r.passes[0].sources["ps"]
    assert ("textureGather" in ps) == (target != "es300"), ps
    tex, texels = _texture(context(), array, dtype, modes)
    try:
        out = render_textured(r.passes[0].sources["vs"], ps,
                              [(a["attribute"], a["semantic"]) for a in rp["vertex_inputs"]],
                              [(s["glsl"], s["unit"], tex) for s in rp["samplers"]], SIZE, colors=2)
    finally:
        tex.release()
    where = out["COLOR1"]
    assert len(np.unique(where[..., 0])) == SIZE[0] and len(np.unique(where[..., 1])) == SIZE[1]   # one t a pixel
    return out["COLOR0"], where, texels


@pytest.mark.parametrize("target", ["es300", "glsl330"])
@pytest.mark.parametrize("u, v, offset", CASES, ids=[f"{u}-{v}" for u, v, _ in CASES])
def test_gather_footprint_and_address_modes(target, u, v, offset):
    read = "Tex.Gather(S, uv)" if offset == (0, 0) else f"Tex.Gather(S, uv, int2{offset})"
    got, where, texels = _run(target, (u, v), read)
    want = expected(texels[..., 0], where[..., :2], offset, (u, v))
    bad = np.argwhere(np.any(got != want, -1))
    assert not len(bad), f"{len(bad)} pixels differ, first t = {where[tuple(bad[0])][:2]}: got " \
                         f"{got[tuple(bad[0])]}, expected {want[tuple(bad[0])]}"


@pytest.mark.parametrize("target", ["es300", "glsl330"])
def test_gather_reads_the_slice_of_a_texture_array(target):
    """The slice: z rounded to nearest even, clamped to the array (z here is never a half)."""
    modes = ("mirror", "wrap")
    got, where, texels = _run(target, modes, "Arr.Gather(S, float3(uv, z), int2(1, 1))", array=True)
    slices = np.clip(np.round(where[..., 2]), 0, SLICES - 1).astype(int)
    want = np.zeros_like(got)
    for s in range(SLICES):
        want[slices == s] = expected(texels[s], where[..., :2], (1, 1), modes)[slices == s]
    assert set(np.unique(slices)) == {0, 1, 2}
    assert np.array_equal(got, want)


@pytest.mark.parametrize("target", ["es300", "glsl330"])
def test_gather_on_an_integer_texture(target):
    modes = ("mirror_once", "mirror")
    got, where, texels = _run(target, modes, "Tex.Gather(S, uv, int2(-2, 1))", element="<int4>", dtype="i4")
    assert np.array_equal(got, expected(texels[..., 0], where[..., :2], (-2, 1), modes))
