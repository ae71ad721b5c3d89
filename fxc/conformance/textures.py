"""Textures with known texels, and Direct3D sampler states as GL sampler parameters.

Every texel says where it is, so a sampled value names the texel, the mip level, the face or the
blend of texels a filter made (the values are documented in docs/conformance.md):

=========  ==========================  =========================================================
kind       levels (size)               texel at level L
=========  ==========================  =========================================================
1d         4, 2, 1                     (x, 0, L, 1)
2d         4x4, 2x2, 1x1               (x, y, L, 1)
3d         4x4x4, 2x2x2, 1x1x1         (x, y, z, L)
cube       2x2, 1x1 per face           (face, x, y, L), faces +X -X +Y -Y +Z -Z = 0..5
depth      4x4                         depth (x + 4 y + 0.5) / 16 (comparison samplers)
=========  ==========================  =========================================================

x is the texel column counted from the left, y the row counted from the TOP (Direct3D's texture
coordinate (0, 0) is the top-left corner of texel (0, 0)); rows are uploaded top row first, which
is the convention the emitted shaders assume (docs/reflection.md).  Integer textures
(``Texture2D<int4>``, ``<uint4>``) hold the same numbers as integers.
"""

from __future__ import annotations

import numpy as np

KINDS = ("1d", "2d", "3d", "cube", "depth")


def kind_of(glsl_type: str) -> str:
    """The texture kind a GLSL sampler type reads."""
    t = glsl_type.lower()
    if "shadow" in t:
        return "depth"
    if "cube" in t:
        return "cube"
    if "3d" in t:
        return "3d"
    if "1d" in t:
        return "1d"
    return "2d"


def element_kind(glsl_type: str) -> str:
    """f, i or u: the texel component type of a GLSL sampler type."""
    return {"i": "i", "u": "u"}.get(glsl_type[:1], "f")


def levels(kind: str) -> list:
    """The texel data of every mip level: arrays indexed [z][y][x][c] (3d), [y][x][c] (2d),
    [x][c] (1d); for cube a list of six [y][x][c] faces per level; depth [y][x]."""
    out = []
    if kind == "1d":
        for lv, n in enumerate((4, 2, 1)):
            a = np.zeros((n, 4), "f4")
            a[:, 0] = np.arange(n)
            a[:, 2], a[:, 3] = lv, 1
            out.append(a)
    elif kind == "2d":
        for lv, n in enumerate((4, 2, 1)):
            y, x = np.mgrid[0:n, 0:n]
            out.append(np.stack([x, y, np.full_like(x, lv), np.ones_like(x)], -1).astype("f4"))
    elif kind == "3d":
        for lv, n in enumerate((4, 2, 1)):
            z, y, x = np.mgrid[0:n, 0:n, 0:n]
            out.append(np.stack([x, y, z, np.full_like(x, lv)], -1).astype("f4"))
    elif kind == "cube":
        for lv, n in enumerate((2, 1)):
            faces = []
            for f in range(6):
                y, x = np.mgrid[0:n, 0:n]
                faces.append(np.stack([np.full_like(x, f), x, y, np.full_like(x, lv)], -1).astype("f4"))
            out.append(faces)
    elif kind == "depth":
        y, x = np.mgrid[0:4, 0:4]
        out.append(((x + 4 * y + 0.5) / 16).astype("f4"))
    else:
        raise ValueError(f"unknown texture kind {kind!r}")
    return out


# --------------------------------------------------------------------------- sampler states

GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER = 0x2901, 0x812F, 0x812D
GL_MIRRORED_REPEAT, GL_MIRROR_CLAMP_TO_EDGE = 0x8370, 0x8743
GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER = 0x2800, 0x2801
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R = 0x2802, 0x2803, 0x8072
GL_TEXTURE_BORDER_COLOR = 0x1004
GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_LOD_BIAS = 0x813A, 0x813B, 0x8501
GL_TEXTURE_MAX_ANISOTROPY = 0x84FE
GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_REF_TO_TEXTURE = 0x884C, 0x884D, 0x884E

# D3DTEXTUREADDRESS / D3D10_TEXTURE_ADDRESS_MODE: WRAP 1, MIRROR 2, CLAMP 3, BORDER 4, MIRRORONCE 5
ADDRESS = {1: GL_REPEAT, 2: GL_MIRRORED_REPEAT, 3: GL_CLAMP_TO_EDGE, 4: GL_CLAMP_TO_BORDER,
           5: GL_MIRROR_CLAMP_TO_EDGE}
# D3D10_COMPARISON_FUNC NEVER 1 ... ALWAYS 8 -> GL_NEVER 0x200 ... GL_ALWAYS 0x207 (same order)
COMPARISON = {i: 0x1FF + i for i in range(1, 9)}


def _state_values(states) -> dict[str, object]:
    """State name -> value; values that are not numbers (a reference where an enumeration was
    meant) are left out, so the state keeps Direct3D's default."""
    out = {}
    for s in states:
        v = s["value"]
        if s.get("index") not in (None, 0) or isinstance(v, dict):
            continue
        if isinstance(v, list) and not all(isinstance(x, (int, float)) for x in v):
            continue
        out[s["name"].lower()] = v
    return out


def _d3dcolor(v) -> tuple[float, float, float, float]:
    if isinstance(v, (list, tuple)):
        return tuple(float(x) for x in (list(v) + [0, 0, 0, 0])[:4])
    v = int(v) & 0xFFFFFFFF  # 0xAARRGGBB
    return ((v >> 16 & 255) / 255, (v >> 8 & 255) / 255, (v & 255) / 255, (v >> 24 & 255) / 255)


def gl_sampler_parameters(states, dx10: bool, shadow: bool = False) -> list[tuple[int, object]]:
    """GL sampler parameters for a Direct3D sampler's states (the reflection's `states`), with
    Direct3D's defaults for every state not assigned: D3D9 samplers POINT / POINT / NONE and WRAP,
    D3D10 state objects MIN_MAG_MIP_LINEAR and CLAMP (reference/STATES.md)."""
    s = _state_values(states)
    if "filter" in s or dx10:
        f = int(s.get("filter", 0x15))
        min_lin, mag_lin, mip_lin = bool(f & 0x10), bool(f & 0x04), bool(f & 0x01)
        aniso = (f & 0x55) == 0x55 and (f & 0x40)
        mip = "linear" if mip_lin or aniso else "point"
        if aniso:
            min_lin = mag_lin = True
        default_address = 3
    else:
        minf, magf, mipf = int(s.get("minfilter", 1)), int(s.get("magfilter", 1)), int(s.get("mipfilter", 0))
        min_lin, mag_lin = minf >= 2, magf >= 2
        mip = {0: "none", 1: "point"}.get(mipf, "linear")
        default_address = 1
    if mip == "none":
        min_gl = GL_LINEAR if min_lin else GL_NEAREST
    elif mip == "point":
        min_gl = GL_LINEAR_MIPMAP_NEAREST if min_lin else GL_NEAREST_MIPMAP_NEAREST
    else:
        min_gl = GL_LINEAR_MIPMAP_LINEAR if min_lin else GL_NEAREST_MIPMAP_LINEAR
    out: list[tuple[int, object]] = [(GL_TEXTURE_MIN_FILTER, min_gl), (GL_TEXTURE_MAG_FILTER, GL_LINEAR if mag_lin else GL_NEAREST)]
    for name, pname in (("addressu", GL_TEXTURE_WRAP_S), ("addressv", GL_TEXTURE_WRAP_T), ("addressw", GL_TEXTURE_WRAP_R)):
        out.append((pname, ADDRESS.get(int(s.get(name, default_address)), GL_REPEAT)))
    out.append((GL_TEXTURE_BORDER_COLOR, _d3dcolor(s.get("bordercolor", 0))))
    bias = s.get("mipmaplodbias", s.get("miplodbias", 0.0))
    out.append((GL_TEXTURE_LOD_BIAS, float(bias)))
    if "maxmiplevel" in s:
        out.append((GL_TEXTURE_MIN_LOD, float(s["maxmiplevel"])))
    if "minlod" in s:
        out.append((GL_TEXTURE_MIN_LOD, float(s["minlod"])))
    if "maxlod" in s:
        out.append((GL_TEXTURE_MAX_LOD, float(s["maxlod"])))
    if shadow:
        out.append((GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE))
        out.append((GL_TEXTURE_COMPARE_FUNC, COMPARISON.get(int(s.get("comparisonfunc", 1)), 0x200)))
    return out
