"""Textures with known texels (Direct3D sampler states become GL parameters in fxc/runtime/samplers.py).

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
2darray    4x4, 2x2, 1x1; 3 slices     (x, y, slice, L)
buffer     16 texels (no levels)       texel i = (i, 0, 0, 1)
2dms       4x4, 4 samples (no levels)  sample s of texel (x, y) = (x, y, s, 1): drawn, not uploaded
=========  ==========================  =========================================================

x is the texel column counted from the left, y the row counted from the TOP (Direct3D's texture
coordinate (0, 0) is the top-left corner of texel (0, 0)); rows are uploaded top row first, which
is the convention the emitted shaders assume (docs/reflection.md).  Integer textures
(``Texture2D<int4>``, ``<uint4>``) hold the same numbers as integers.
"""

from __future__ import annotations

import numpy as np

KINDS = ("1d", "2d", "3d", "cube", "depth", "2darray", "buffer", "2dms")
SLICES = 3          # of the 2D array texture
SAMPLES = 4         # of the multisampled texture


def kind_of(glsl_type: str) -> str:
    """The texture kind a GLSL sampler type reads."""
    t = glsl_type.lower()
    if "shadow" in t:
        return "depth"
    if "buffer" in t:
        return "buffer"
    if "2dms" in t:
        return "2dms"
    if "2darray" in t:
        return "2darray"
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
    """The texel data of every mip level: arrays indexed [z][y][x][c] (3d), [slice][y][x][c]
    (2darray), [y][x][c] (2d), [x][c] (1d, buffer); for cube a list of six [y][x][c] faces per
    level; depth [y][x]; 2dms [y][x][sample][c] (what the GL renderer draws into it)."""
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
    elif kind == "2darray":
        for lv, n in enumerate((4, 2, 1)):
            z, y, x = np.mgrid[0:SLICES, 0:n, 0:n]
            out.append(np.stack([x, y, z, np.full_like(x, lv)], -1).astype("f4"))
    elif kind == "buffer":
        a = np.zeros((16, 4), "f4")
        a[:, 0], a[:, 3] = np.arange(16), 1
        out.append(a)
    elif kind == "2dms":
        y, x, s = np.mgrid[0:4, 0:4, 0:SAMPLES]
        out.append(np.stack([x, y, s, np.ones_like(x)], -1).astype("f4"))   # [y][x][sample][c], for readers
    elif kind == "depth":
        y, x = np.mgrid[0:4, 0:4]
        out.append(((x + 4 * y + 0.5) / 16).astype("f4"))
    else:
        raise ValueError(f"unknown texture kind {kind!r}")
    return out
