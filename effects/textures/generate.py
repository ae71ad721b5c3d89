#!/usr/bin/env python3
"""Generate the textures of the demo effects (see ../README.md, "Textures").

    python effects/textures/generate.py                  # writes next to this script
    python effects/textures/generate.py --out DIR        # writes into DIR
    python effects/textures/generate.py --only earth.png,photo.png

Everything is procedural: numpy + Pillow only, no external images. The output
is deterministic: all randomness comes from an integer hash of lattice
coordinates and a per-texture seed (no numpy random generator is used), so the
same pixels come out on every platform and numpy version (PNG *bytes* may differ
between zlib versions, the decoded pixels do not).

Conventions (shared with the shaders, see ../README.md):

* images are stored the Direct3D way: row 0 = top = v 0;
* height in red (here: greyscale PNGs, so red = grey), 1 = highest;
* normal maps: n = normalize(-s dH/dx, -s dH/dy, 1), x = column, y = row (down
  the image), dH by wrap-around central differences in texels, H in 0..1 from
  the float height *before* 8-bit rounding; stored round((n * 0.5 + 0.5) * 255).
  s = default depth scale of the demo that uses the map x texture width, so the
  shading normals match the parallax / relief displacement:
  brick s = 0.08 * 256 (relief / cone step DepthScale), rock s = 0.04 * 256
  (offset parallax ParallaxScale);
* cone ratio (green of brick_cone.png) computed from the *stored* 8-bit height
  (what the shader reads), wrap-around distances in texture units, depth scale 1,
  clamped to 1 and rounded *down* to 8 bits (a smaller ratio stays conservative);
* envmap.dds: uncompressed A8R8G8B8 cube map, faces +X -X +Y -Y +Z -Z, y up,
  each face seen from the centre of the cube looking along its axis, texel
  (u, v) of face  +X: (-z, -y)  -X: (+z, -y)  +Y: (+x, +z)  -Y: (+x, -z)
  +Z: (+x, -y)  -Z: (-x, -y)  (u right, v down; Direct3D's cube layout).
"""

import argparse
import os
import struct
import sys
import time

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))

TILE = 256                       # brick / rock maps
EARTH_SIZE = (512, 256)          # width, height
PHOTO_SIZE = 512
CUBE_SIZE = 128

BRICK_NORMAL_SCALE = 0.08 * TILE
ROCK_NORMAL_SCALE = 0.04 * TILE

# ---------------------------------------------------------------------------
# hashing and noise
# ---------------------------------------------------------------------------

_M32 = 0xFFFFFFFF


def _mix32(h):
    """Avalanche a uint32 array (xor-shift-multiply finaliser)."""
    h = h.astype(np.uint32)
    h ^= h >> np.uint32(16)
    h *= np.uint32(0x7FEB352D)
    h ^= h >> np.uint32(15)
    h *= np.uint32(0x846CA68B)
    h ^= h >> np.uint32(16)
    return h


def hash_ints(seed, *coords):
    """uint32 hash of integer coordinate arrays (broadcast) and a seed."""
    h = np.full(np.broadcast(*coords).shape if coords else (), (seed * 0x9E3779B1) & _M32,
                dtype=np.uint32)
    h = _mix32(h ^ np.uint32(0x5BD1E995))
    for i, c in enumerate(coords):
        c = (np.asarray(c).astype(np.int64) & _M32).astype(np.uint32)
        h = _mix32(h ^ (c * np.uint32((0x27D4EB2F + 0x165667B1 * i) & _M32)))
    return h


def hash01(seed, *coords):
    """Hash to a float in [0, 1)."""
    return hash_ints(seed, *coords).astype(np.float64) / 4294967296.0


def _fade(t):
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def gnoise2(x, y, seed, period=None):
    """2-D gradient noise, about -0.7..0.7; lattice wraps every `period` cells."""
    x0 = np.floor(x)
    y0 = np.floor(y)
    fx = x - x0
    fy = y - y0
    ix = x0.astype(np.int64)
    iy = y0.astype(np.int64)
    dots = []
    for dy in (0, 1):
        for dx in (0, 1):
            cx = ix + dx
            cy = iy + dy
            if period is not None:
                cx = cx % period
                cy = cy % period
            a = hash01(seed, cx, cy) * (2.0 * np.pi)
            dots.append(np.cos(a) * (fx - dx) + np.sin(a) * (fy - dy))
    u = _fade(fx)
    v = _fade(fy)
    top = dots[0] + u * (dots[1] - dots[0])
    bot = dots[2] + u * (dots[3] - dots[2])
    out = top + v * (bot - top)
    return out


def gnoise3(x, y, z, seed):
    """3-D gradient noise, about -0.8..0.8 (gradients: the 12 cube edges)."""
    grads = np.array([[1, 1, 0], [-1, 1, 0], [1, -1, 0], [-1, -1, 0],
                      [1, 0, 1], [-1, 0, 1], [1, 0, -1], [-1, 0, -1],
                      [0, 1, 1], [0, -1, 1], [0, 1, -1], [0, -1, -1],
                      [1, 1, 0], [-1, 1, 0], [0, -1, 1], [0, -1, -1]], dtype=np.float64)
    x0 = np.floor(x)
    y0 = np.floor(y)
    z0 = np.floor(z)
    fx, fy, fz = x - x0, y - y0, z - z0
    ix, iy, iz = x0.astype(np.int64), y0.astype(np.int64), z0.astype(np.int64)
    d = {}
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                g = grads[hash_ints(seed, ix + dx, iy + dy, iz + dz) & np.uint32(15)]
                d[dx, dy, dz] = (g[..., 0] * (fx - dx) + g[..., 1] * (fy - dy)
                                 + g[..., 2] * (fz - dz))
    u, v, w = _fade(fx), _fade(fy), _fade(fz)

    def lerp(a, b, t):
        return a + t * (b - a)

    x00 = lerp(d[0, 0, 0], d[1, 0, 0], u)
    x10 = lerp(d[0, 1, 0], d[1, 1, 0], u)
    x01 = lerp(d[0, 0, 1], d[1, 0, 1], u)
    x11 = lerp(d[0, 1, 1], d[1, 1, 1], u)
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w)


def fbm_tile(u, v, base, octaves, seed, gain=0.5, ridged=False):
    """Tileable fractal noise of tile coordinates u, v in [0, 1) (period 1).

    `base` lattice cells per tile at the first octave, doubling each octave.
    Normalised so the amplitudes sum to 1 (result about -0.7..0.7, or 0..1
    when ridged)."""
    total = np.zeros(np.broadcast(u, v).shape)
    amp = 1.0
    norm = 0.0
    for k in range(octaves):
        f = base * (2 ** k)
        n = gnoise2(u * f, v * f, seed + 101 * k, period=f)
        if ridged:
            n = (1.0 - np.abs(n) * 1.6) ** 2
        total += amp * n
        norm += amp
        amp *= gain
    return total / norm


def fbm3(p, freq, octaves, seed, gain=0.5):
    """Fractal 3-D noise at points p[..., 3]."""
    total = np.zeros(p.shape[:-1])
    amp = 1.0
    norm = 0.0
    for k in range(octaves):
        f = freq * (2 ** k)
        total += amp * gnoise3(p[..., 0] * f + 17.3 * k, p[..., 1] * f - 5.1 * k,
                               p[..., 2] * f + 9.7 * k, seed + 101 * k)
        norm += amp
        amp *= gain
    return total / norm


def worley_tile(u, v, cells, seed):
    """Tileable cellular noise: (F1, F2, id of the nearest cell), distances in
    cell units; `cells` cells per tile along each axis."""
    x = u * cells
    y = v * cells
    cx = np.floor(x).astype(np.int64)
    cy = np.floor(y).astype(np.int64)
    f1 = np.full(x.shape, 9.0)
    f2 = np.full(x.shape, 9.0)
    ident = np.zeros(x.shape, dtype=np.int64)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            nx = cx + dx
            ny = cy + dy
            wx = nx % cells
            wy = ny % cells
            px = nx + 0.1 + 0.8 * hash01(seed, wx, wy)
            py = ny + 0.1 + 0.8 * hash01(seed + 1, wx, wy)
            d = np.hypot(px - x, py - y)
            closer = d < f1
            f2 = np.where(closer, f1, np.minimum(f2, d))
            ident = np.where(closer, wy * cells + wx, ident)
            f1 = np.where(closer, d, f1)
    return f1, f2, ident


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def to_u8(a):
    return np.clip(np.rint(np.asarray(a) * 255.0), 0, 255).astype(np.uint8)


def tile_grid(n):
    """Texel-centre tile coordinates (u, v) of an n x n map, v = row."""
    c = (np.arange(n) + 0.5) / n
    return np.meshgrid(c, c)


# ---------------------------------------------------------------------------
# normal and cone maps
# ---------------------------------------------------------------------------

def normal_map(height, scale):
    """n = normalize(-s dH/dx, -s dH/dy, 1), wrap-around central differences."""
    dx = (np.roll(height, -1, axis=1) - np.roll(height, 1, axis=1)) * 0.5
    dy = (np.roll(height, -1, axis=0) - np.roll(height, 1, axis=0)) * 0.5
    n = np.stack([-scale * dx, -scale * dy, np.ones_like(height)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return n


def cone_ratios(height, chunk=48):
    """Cone ratio of every texel of a tileable height map (values 0..1).

    c(p) = min over texels q higher than p of  r(p, q) / (h(q) - h(p)), r the
    wrap-around distance in texture units, clamped to 1. Offsets are visited by
    increasing distance; a texel drops out once the next distance r satisfies
    r > c(p) * (max(h) - h(p)), because then no farther texel can lower c(p)."""
    n = height.shape[0]
    assert height.shape == (n, n)
    h = height.astype(np.float64).ravel()
    hmax = h.max()
    c = np.ones_like(h)
    half = n // 2
    oy, ox = np.mgrid[-half:n - half, -half:n - half]
    oy = oy.ravel()
    ox = ox.ravel()
    dist = np.hypot(ox, oy) / n
    keep = (dist > 0) & (dist <= hmax - h.min())
    order = np.argsort(dist[keep], kind="stable")
    oy, ox, dist = oy[keep][order], ox[keep][order], dist[keep][order]
    rows = np.arange(n * n) // n
    cols = np.arange(n * n) % n
    active = np.arange(n * n)
    for start in range(0, len(dist), chunk):
        reach = c[active] * (hmax - h[active])
        active = active[reach >= dist[start]]
        if active.size == 0:
            break
        sl = slice(start, start + chunk)
        qr = (rows[active][None, :] + oy[sl, None]) % n
        qc = (cols[active][None, :] + ox[sl, None]) % n
        dh = h[qr * n + qc] - h[active][None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(dh > 0, dist[sl, None] / dh, np.inf)
        c[active] = np.minimum(c[active], ratio.min(axis=0))
    return c.reshape(n, n)


def quantize_cone(c):
    """8-bit cone ratio, rounded down (conservative)."""
    return np.floor(np.clip(c, 0.0, 1.0) * 255.0 + 1e-9).astype(np.uint8)


# ---------------------------------------------------------------------------
# brick wall
# ---------------------------------------------------------------------------

BRICK_COURSES = 8                # courses per tile
BRICKS_PER_COURSE = 3
MORTAR_HALF = 3.0                # texels
BEVEL = 5.0                      # texels
BRICK_X0 = 17.0                  # joint offsets: no joint on the tile border
BRICK_Y0 = 13.0


def brick_layout(n=TILE):
    """Per texel: signed distance to the brick outline (texels, > 0 inside),
    course and brick index, position relative to the brick's centre (texels)."""
    ch = n / BRICK_COURSES
    bl = n / BRICKS_PER_COURSE
    y, x = np.mgrid[0:n, 0:n] + 0.5
    yy = y - BRICK_Y0
    course = np.floor(yy / ch)
    ly = yy - course * ch
    shift = np.where(course % 2 == 1, bl * 0.5, 0.0)
    xx = x - BRICK_X0 - shift
    brick = np.floor(xx / bl)
    lx = xx - brick * bl
    course = course.astype(np.int64) % BRICK_COURSES
    brick = brick.astype(np.int64) % BRICKS_PER_COURSE
    # rounded rectangle, corner radius = bevel
    ax = bl * 0.5 - MORTAR_HALF
    ay = ch * 0.5 - MORTAR_HALF
    qx = np.abs(lx - bl * 0.5) - (ax - BEVEL)
    qy = np.abs(ly - ch * 0.5) - (ay - BEVEL)
    outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0)) + np.minimum(np.maximum(qx, qy), 0)
    inside = BEVEL - outside
    return inside, course, brick, lx - bl * 0.5, ly - ch * 0.5


def brick_maps(n=TILE):
    """(height float 0..1, colour float RGB) of the tileable brick wall."""
    u, v = tile_grid(n)
    inside, course, brick, bx, by = brick_layout(n)
    bid = course * BRICKS_PER_COURSE + brick
    # chipped, irregular edges
    chip = fbm_tile(u, v, 16, 4, seed=11)
    t = inside + 2.2 * chip - 0.6 * np.maximum(fbm_tile(u, v, 8, 3, seed=12), 0) * 4.0
    # brick top: per-brick height and tilt, mild surface undulation, pits
    top = 0.965 + 0.035 * hash01(21, bid)
    tilt_x = (hash01(22, bid) - 0.5) * 0.0008
    tilt_y = (hash01(23, bid) - 0.5) * 0.0016
    top = top - 0.012 + tilt_x * bx + tilt_y * by
    surf = 0.025 * fbm_tile(u, v, 16, 5, seed=24)
    f1, _, pid = worley_tile(u, v, 24, seed=25)
    pit_r = 0.12 + 0.1 * hash01(26, pid)
    pits = np.where(hash01(27, pid) < 0.35, smoothstep(pit_r, pit_r * 0.4, f1), 0.0)
    top = top + surf - 0.12 * pits
    # rounded bevel
    tb = np.clip(t / BEVEL, 0.0, 1.0)
    profile = 1.0 - (1.0 - tb) ** 2
    # mortar: low, grainy, slightly raked (lowest in the middle of the joint)
    grain = fbm_tile(u, v, 64, 2, seed=31)
    mortar = 0.1 + 0.06 * grain + 0.05 * smoothstep(-MORTAR_HALF * 2, 0.0, t)
    height = np.where(t > 0, mortar + (top - mortar) * profile, mortar)
    height = np.maximum(height, mortar)
    height = (height - height.min()) / (height.max() - height.min())

    # colour
    base_choices = np.array([[0.56, 0.22, 0.14], [0.62, 0.29, 0.17], [0.50, 0.19, 0.13],
                             [0.66, 0.36, 0.22], [0.44, 0.17, 0.12], [0.58, 0.26, 0.18]])
    base = base_choices[hash_ints(41, bid) % np.uint32(len(base_choices))]
    base = base * (0.9 + 0.2 * hash01(42, bid))[..., None]
    blotch = fbm_tile(u, v, 8, 4, seed=43)
    speck = fbm_tile(u, v, 64, 2, seed=44)
    col = base * (1.0 + 0.35 * blotch[..., None])
    col = col * (1.0 + 0.25 * speck[..., None])
    dark_spots = smoothstep(0.25, 0.4, fbm_tile(u, v, 32, 2, seed=45))
    col = col * (1.0 - 0.35 * dark_spots[..., None])
    light_spots = smoothstep(0.3, 0.45, fbm_tile(u, v, 32, 2, seed=46))
    col = col + (np.array([0.75, 0.62, 0.5]) - col) * (0.5 * light_spots[..., None])
    soot = smoothstep(0.0, 0.5, fbm_tile(u, v, 4, 3, seed=47))
    col = col * (1.0 - 0.25 * soot[..., None])
    # pits and worn edges a little darker
    col = col * (1.0 - 0.3 * pits[..., None]) * (0.8 + 0.2 * profile[..., None])
    mortar_col = np.array([0.60, 0.58, 0.53]) * (0.85 + 0.4 * grain[..., None])
    mortar_col = mortar_col * (1.0 - 0.2 * smoothstep(0.0, -2.0 * MORTAR_HALF, t))[..., None]
    w = smoothstep(-0.5, 1.0, t)[..., None]
    color = mortar_col * (1.0 - w) + col * w
    return height, np.clip(color, 0.0, 1.0)


# ---------------------------------------------------------------------------
# rock
# ---------------------------------------------------------------------------

def rock_maps(n=TILE):
    """(height float 0..1, colour float RGB) of a tileable rough rock surface."""
    u, v = tile_grid(n)
    # warp the coordinates for less grid-like features
    wu = (u + 0.06 * fbm_tile(u, v, 3, 4, seed=51)) % 1.0
    wv = (v + 0.06 * fbm_tile(u, v, 3, 4, seed=52)) % 1.0
    big = fbm_tile(wu, wv, 3, 7, seed=53, gain=0.55)
    ridges = fbm_tile(wu, wv, 6, 4, seed=54, ridged=True)
    f1, f2, cid = worley_tile(wu, wv, 4, seed=55)
    # a few cracks between the plates, of varying width, some fading out
    width = 0.025 + 0.05 * smoothstep(-0.3, 0.4, fbm_tile(u, v, 6, 3, seed=61))
    crack = smoothstep(width, 0.0, f2 - f1) * smoothstep(-0.35, 0.0, fbm_tile(u, v, 4, 3, seed=62))
    plates = 0.15 * (hash01(56, cid) - 0.5) + 0.25 * (0.3 - f1 * f1)
    grit = fbm_tile(u, v, 32, 3, seed=65)
    height = 0.6 * big + 0.3 * ridges + plates + 0.06 * grit - 0.3 * crack
    height = (height - height.min()) / (height.max() - height.min())

    mineral = smoothstep(-0.25, 0.3, fbm_tile(u, v, 4, 4, seed=57))
    c1 = np.array([0.46, 0.45, 0.43])
    c2 = np.array([0.56, 0.48, 0.38])
    col = c1 * (1 - mineral[..., None]) + c2 * mineral[..., None]
    tint = 0.85 + 0.3 * hash01(63, cid)
    col = col * tint[..., None] * (0.55 + 0.65 * height[..., None])
    mottle = fbm_tile(u, v, 12, 3, seed=64)
    col = col * (1.0 + 0.3 * mottle[..., None])
    speck = fbm_tile(u, v, 64, 2, seed=58)
    col = col * (1.0 + 0.35 * speck[..., None])
    lichen = smoothstep(0.28, 0.42, fbm_tile(u, v, 16, 3, seed=59)) * smoothstep(0.45, 0.7, height)
    col = col + (np.array([0.58, 0.58, 0.34]) - col) * (0.6 * lichen[..., None])
    rust = smoothstep(0.2, 0.5, fbm_tile(u, v, 8, 3, seed=60))
    col = col * (1 - 0.3 * rust[..., None]) + np.array([0.45, 0.25, 0.12]) * (0.3 * rust[..., None])
    col = col * (1.0 - 0.45 * crack[..., None])
    return height, np.clip(col, 0.0, 1.0)


# ---------------------------------------------------------------------------
# earth
# ---------------------------------------------------------------------------

def _earth_elevation(lat, lon):
    p = np.stack([np.cos(lat) * np.cos(lon), np.sin(lat), np.cos(lat) * np.sin(lon)], axis=-1)
    # warped fractal elevation
    warp = np.stack([fbm3(p, 1.2, 3, seed=71 + i) for i in range(3)], axis=-1)
    q = p + 0.35 * warp
    elev = fbm3(q, 1.3, 8, seed=75) + 0.25 * fbm3(q, 0.6, 2, seed=76)
    lat_deg = np.degrees(lat)
    elev = elev + 0.45 * smoothstep(-60.0, -74.0, lat_deg + 25.0 * fbm3(p, 2.5, 5, seed=84))
    return p, elev


def _lat_lon(width, height, rows):
    lon = ((np.arange(width) + 0.5) / width) * 2.0 * np.pi - np.pi
    lat = np.pi / 2 - ((np.asarray(rows) + 0.5) / height) * np.pi
    lon, lat = np.meshgrid(lon, lat)
    return lat, lon


def _earth_levels():
    """Sea level (70 % of the surface under water) and the elevation range,
    from a coarse 128 x 64 grid, so any subset of rows can be rendered alone."""
    lat, lon = _lat_lon(128, 64, np.arange(64))
    _, elev = _earth_elevation(lat, lon)
    area = np.cos(lat).ravel()
    order = np.argsort(elev.ravel(), kind="stable")
    cum = np.cumsum(area[order])
    sea = elev.ravel()[order][np.searchsorted(cum, 0.70 * cum[-1])]
    return sea, elev.min(), elev.max()


def earth_map(width=EARTH_SIZE[0], height=EARTH_SIZE[1], rows=None):
    """Equirectangular colour map of an earth-like planet (north at the top);
    `rows`: only those image rows."""
    rows = np.arange(height) if rows is None else np.asarray(rows)
    lat, lon = _lat_lon(width, height, rows)
    p, elev = _earth_elevation(lat, lon)
    lat_deg = np.degrees(lat)
    sea, emin, emax = _earth_levels()
    land = elev > sea
    e_land = np.clip((elev - sea) / (emax - sea), 0, 1)
    e_sea = np.clip((sea - elev) / (sea - emin), 0, 1)

    # ocean
    shallow = np.array([0.10, 0.33, 0.45])
    deep = np.array([0.02, 0.06, 0.20])
    t = smoothstep(0.0, 0.12, e_sea + 0.04 * fbm3(p, 8.0, 3, seed=83))[..., None]
    mid = np.array([0.03, 0.12, 0.30])
    ocean = shallow * (1 - t) + mid * t
    t2 = smoothstep(0.1, 0.5, e_sea)[..., None]
    ocean = ocean * (1 - t2) + deep * t2
    ocean = ocean * (0.94 + 0.08 * fbm3(p, 6.0, 3, seed=77)[..., None])

    # land biomes from temperature and moisture
    alat = np.abs(lat_deg)
    temp = 1.0 - alat / 75.0 - 1.4 * e_land + 0.12 * fbm3(p, 3.0, 3, seed=78)
    moist = 0.55 + 0.8 * fbm3(p, 2.2, 5, seed=79)
    moist = moist - 0.45 * np.exp(-((alat - 24.0) / 9.0) ** 2)       # subtropical deserts
    moist = moist + 0.25 * np.exp(-(alat / 10.0) ** 2)                # wet tropics
    desert = np.array([0.80, 0.68, 0.47])
    steppe = np.array([0.62, 0.58, 0.36])
    grass = np.array([0.36, 0.48, 0.20])
    forest = np.array([0.15, 0.33, 0.11])
    jungle = np.array([0.07, 0.27, 0.07])
    tundra = np.array([0.46, 0.44, 0.36])
    rock = np.array([0.42, 0.36, 0.30])
    snow = np.array([0.94, 0.95, 0.97])
    m = np.clip(moist, 0, 1)[..., None]
    dry = desert * (1 - smoothstep(0.15, 0.35, m)) + steppe * smoothstep(0.15, 0.35, m)
    wet = grass * (1 - smoothstep(0.45, 0.7, m)) + forest * smoothstep(0.45, 0.7, m)
    lc = dry * (1 - smoothstep(0.3, 0.5, m)) + wet * smoothstep(0.3, 0.5, m)
    tropical = smoothstep(0.62, 0.8, temp)[..., None] * smoothstep(0.55, 0.75, m)
    lc = lc * (1 - tropical) + jungle * tropical
    cold = smoothstep(0.3, 0.12, temp)[..., None]
    lc = lc * (1 - cold) + tundra * cold
    mountain = smoothstep(0.25, 0.5, e_land)[..., None]
    lc = lc * (1 - mountain) + rock * mountain
    lc = lc * (0.9 + 0.15 * fbm3(p, 12.0, 3, seed=80)[..., None])
    ice = smoothstep(0.1, 0.04, temp + 0.05 * fbm3(p, 8.0, 2, seed=81))[..., None]
    lc = lc * (1 - ice) + snow * ice

    # coast: thin lighter rim in the water; sea ice near the poles
    coast = smoothstep(0.03, 0.0, e_sea)[..., None] * (~land)[..., None]
    ocean = ocean * (1 - 0.5 * coast) + shallow * 1.3 * (0.5 * coast)
    seaice = smoothstep(75.5, 77.5, alat + 12.0 * fbm3(p, 4.0, 4, seed=82))[..., None]
    ocean = ocean * (1 - seaice) + snow * 0.95 * seaice
    color = np.where(land[..., None], lc, ocean)
    return np.clip(color, 0, 1)


# ---------------------------------------------------------------------------
# environment (sky, sun, horizon, ground) and cube map
# ---------------------------------------------------------------------------

SUN_DIR = np.array([0.62, 0.42, 0.66]) / np.linalg.norm([0.62, 0.42, 0.66])

# (azimuth from +X towards +Z in degrees, half width in degrees, elevation top in
# degrees, colour): buildings of a small town on the horizon
_BUILDINGS = [(-95, 4.0, 14.0, (0.55, 0.52, 0.50)), (-87, 3.0, 20.0, (0.35, 0.38, 0.45)),
              (-80, 5.0, 9.0, (0.62, 0.50, 0.42)), (-72, 2.5, 26.0, (0.30, 0.32, 0.38)),
              (-66, 4.0, 12.0, (0.58, 0.56, 0.52)), (-104, 3.0, 7.0, (0.48, 0.38, 0.32))]


def env_radiance(d):
    """Colour (0..1, 8-bit display space) of the environment seen along d[..., 3]."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    az = np.degrees(np.arctan2(z, x))
    el = np.degrees(np.arcsin(np.clip(y, -1, 1)))
    ring = np.stack([np.cos(np.radians(az)), np.sin(np.radians(az)), np.zeros_like(az)], -1)

    # sky
    zenith = np.array([0.16, 0.33, 0.70])
    horizon = np.array([0.72, 0.80, 0.88])
    t = np.clip(y, 0, 1) ** 0.45
    sky = horizon * (1 - t[..., None]) + zenith * t[..., None]
    cosang = np.clip(d @ SUN_DIR, -1, 1)
    ang = np.degrees(np.arccos(cosang))
    glow = 0.5 * np.exp(-ang / 7.0) + 0.25 * np.exp(-ang / 30.0)
    sky = sky + glow[..., None] * np.array([1.0, 0.85, 0.55])
    # clouds on a plane above the viewer
    yc = np.maximum(y, 0.02)
    cp = np.stack([x / yc, np.zeros_like(x), z / yc], -1) * 0.35
    cl = fbm3(cp, 1.0, 5, seed=91)
    cover = smoothstep(0.05, 0.35, cl) * smoothstep(0.02, 0.2, y)
    cloud = np.array([0.97, 0.97, 0.98]) - 0.25 * smoothstep(0.2, 0.5, cl)[..., None]
    sky = sky * (1 - cover[..., None] * 0.9) + cloud * (cover[..., None] * 0.9)
    sun = smoothstep(2.6, 2.2, ang)
    sky = sky * (1 - sun[..., None]) + sun[..., None]

    # mountains on the horizon (elevation profile in degrees)
    prof = 3.0 + 9.0 * np.clip(fbm3(ring * 2.0, 1.0, 5, seed=92) + 0.35, 0, None)
    d90 = (az - 90.0 + 180.0) % 360.0 - 180.0
    prof = prof + 16.0 * np.exp(-(d90 / 14.0) ** 2) * (1.0 + 0.25 * fbm3(ring * 12.0, 1.0, 3, seed=96))
    near_prof = 1.5 + 4.0 * np.clip(fbm3(ring * 4.0, 1.0, 4, seed=93) + 0.1, 0, None)
    far = np.array([0.45, 0.52, 0.62])
    snowcap = smoothstep(11.0, 13.0, el + 2.0 * fbm3(d * 20.0, 1.0, 3, seed=97))
    far_col = far * (1 - snowcap[..., None]) + np.array([0.9, 0.92, 0.95]) * snowcap[..., None]
    near_col = np.array([0.22, 0.32, 0.20]) * (0.85 + 0.3 * fbm3(ring * 30.0 + el[..., None]
                                                                * 0.05, 1.0, 2, seed=94)[..., None])
    col = sky
    col = np.where(((el >= 0) & (el < prof))[..., None], far_col, col)
    # town: buildings with rows of windows
    for a, hw, top, c in _BUILDINGS:
        da = (az - a + 180.0) % 360.0 - 180.0
        inb = (np.abs(da) < hw) & (el >= 0) & (el < top)
        win = ((np.floor(el / 1.6) % 2 == 1) & (np.floor((da + hw) / 0.9) % 2 == 1)
               & (el < top - 1.0) & (np.abs(da) < hw - 0.5))
        bc = np.where(win[..., None], np.array([0.18, 0.2, 0.26]), np.array(c))
        col = np.where(inb[..., None], bc, col)
    # red and white lighthouse
    da = (az - 160.0 + 180.0) % 360.0 - 180.0
    tower = (np.abs(da) < 1.6 - el * 0.02) & (el >= 0) & (el < 22.0)
    stripes = np.floor(el / 3.5) % 2 == 0
    tcol = np.where(stripes[..., None], np.array([0.80, 0.12, 0.10]), np.array([0.92, 0.92, 0.9]))
    lamp = (np.abs(da) < 1.2) & (el >= 22.0) & (el < 24.5)
    col = np.where(tower[..., None], tcol, col)
    col = np.where(lamp[..., None], np.array([1.0, 0.95, 0.6]), col)
    col = np.where(((el >= 0) & (el < near_prof))[..., None], near_col, col)

    # ground: paved plaza (grid of tiles) in a meadow, seen from 1 unit above
    yg = np.minimum(y, -1e-3)
    gx = x / -yg
    gz = z / -yg
    gp = np.stack([gx, np.zeros_like(gx), gz], -1)
    meadow = np.array([0.25, 0.40, 0.14]) * (0.8 + 0.4 * fbm3(gp * 0.15, 1.0, 4, seed=95)[..., None])
    tx = np.floor(gx / 1.5)
    tz = np.floor(gz / 1.5)
    checker = ((tx + tz) % 2 == 0)
    tile = np.where(checker[..., None], np.array([0.72, 0.70, 0.64]), np.array([0.36, 0.34, 0.33]))
    fx = gx / 1.5 - tx
    fz = gz / 1.5 - tz
    seam = (np.minimum(np.minimum(fx, 1 - fx), np.minimum(fz, 1 - fz)) < 0.04)
    tile = np.where(seam[..., None], np.array([0.2, 0.2, 0.2]), tile)
    # a round blue pool on the plaza, in front (-Z side)
    pool = np.hypot(gx - 1.0, gz + 4.5) < 2.2
    tile = np.where(pool[..., None], np.array([0.10, 0.38, 0.58]), tile)
    plaza = (np.abs(gx) < 9.0) & (np.abs(gz) < 9.0)
    ground = np.where(plaza[..., None], tile, meadow)
    # distance haze towards the horizon
    dist = np.hypot(gx, gz)
    haze = smoothstep(5.0, 40.0, dist)[..., None]
    ground = ground * (1 - haze) + np.array([0.55, 0.60, 0.62]) * haze
    col = np.where((y < 0)[..., None], ground, col)
    return np.clip(col, 0, 1)


# face: (direction of the face centre, direction of +u, direction of +v)
CUBE_FACES = [
    ("+X", (1, 0, 0), (0, 0, -1), (0, -1, 0)),
    ("-X", (-1, 0, 0), (0, 0, 1), (0, -1, 0)),
    ("+Y", (0, 1, 0), (1, 0, 0), (0, 0, 1)),
    ("-Y", (0, -1, 0), (1, 0, 0), (0, 0, -1)),
    ("+Z", (0, 0, 1), (1, 0, 0), (0, -1, 0)),
    ("-Z", (0, 0, -1), (-1, 0, 0), (0, -1, 0)),
]


def cube_face_dirs(face, n=CUBE_SIZE):
    """Unnormalised direction of every texel centre of a cube face (n, n, 3)."""
    _, ma, su, sv = CUBE_FACES[face]
    c = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    sc, tc = np.meshgrid(c, c)
    return (np.array(ma, float) + sc[..., None] * np.array(su, float)
            + tc[..., None] * np.array(sv, float))


def cube_face(face, n=CUBE_SIZE, rows=None):
    """One face (uint8 RGB, 2x2 supersampled); `rows`: only those rows."""
    rows = np.arange(n) if rows is None else np.asarray(rows)
    _, ma, su, sv = CUBE_FACES[face]
    acc = np.zeros((len(rows), n, 3))
    for oy in (-0.25, 0.25):
        for ox in (-0.25, 0.25):
            sc, tc = np.meshgrid((np.arange(n) + 0.5 + ox) / n * 2.0 - 1.0,
                                 (rows + 0.5 + oy) / n * 2.0 - 1.0)
            d = (np.array(ma, float) + sc[..., None] * np.array(su, float)
                 + tc[..., None] * np.array(sv, float))
            acc += env_radiance(d)
    return to_u8(acc / 4.0)


def cube_faces(n=CUBE_SIZE):
    """The 6 faces, in Direct3D order +X -X +Y -Y +Z -Z."""
    return [cube_face(f, n) for f in range(6)]


def dds_cube_bytes(faces):
    """A DDS file: uncompressed A8R8G8B8 cube map, one mip level, 6 faces."""
    n = faces[0].shape[0]
    DDSD = 0x1 | 0x2 | 0x4 | 0x8 | 0x1000 | 0x20000   # caps height width pitch pixfmt mipcount
    pixfmt = struct.pack("<8I", 32, 0x41, 0, 32, 0x00FF0000, 0x0000FF00, 0x000000FF, 0xFF000000)
    header = struct.pack("<7I", 124, DDSD, n, n, n * 4, 0, 1) + b"\0" * 44 + pixfmt
    header += struct.pack("<5I", 0x1008, 0x200 | 0xFC00, 0, 0, 0)
    assert len(header) == 124
    body = bytearray()
    for f in faces:
        bgra = np.empty((n, n, 4), np.uint8)
        bgra[..., 0] = f[..., 2]
        bgra[..., 1] = f[..., 1]
        bgra[..., 2] = f[..., 0]
        bgra[..., 3] = 255
        body += bgra.tobytes()
    return b"DDS " + header + bytes(body)


def read_dds_cube(data):
    """Inverse of dds_cube_bytes (only that format): list of 6 RGB arrays."""
    assert data[:4] == b"DDS "
    size, flags, h, w = struct.unpack_from("<4I", data, 4)
    caps2 = struct.unpack_from("<I", data, 4 + 108)[0]
    assert size == 124 and caps2 & 0xFE00 == 0xFE00
    px = np.frombuffer(data, np.uint8, offset=128).reshape(6, h, w, 4)
    return [px[i][..., [2, 1, 0]].copy() for i in range(6)]


# ---------------------------------------------------------------------------
# photo: a small ray-traced still life
# ---------------------------------------------------------------------------

def photo_image(n=PHOTO_SIZE, rows=None):
    """The test photograph (float RGB); `rows`: only those image rows.
    Rendered in bands of 64 rows to bound the memory use (every pixel is
    computed on its own, so the bands do not change the result)."""
    rows = np.arange(n) if rows is None else np.asarray(rows)
    photo = _Photo()
    return np.concatenate([photo.render(n, rows[i:i + 64]) for i in range(0, len(rows), 64)])


class _Photo:
    """Room corner: table with a gingham cloth, glossy balls and a mug, a wall
    with a window (blinds, sky, hills, sun) and a framed picture."""

    WALL_Z = 3.0
    WINDOW = (0.55, 2.35, 1.05, 2.55)          # x0 x1 y0 y1 (opening)
    FRAME_W = 0.08
    PICTURE = (-2.05, -0.75, 1.05, 1.95)
    LAMP = np.array([-2.8, 3.6, -1.6])
    SPHERES = [  # centre, radius, colour, glossiness
        (np.array([-0.75, 0.42, 0.95]), 0.42, np.array([0.62, 0.06, 0.05]), 0.9),
        (np.array([0.45, 0.27, 0.2]), 0.27, np.array([0.05, 0.14, 0.50]), 0.9),
        (np.array([1.15, 0.15, -0.45]), 0.15, np.array([0.25, 0.50, 0.10]), 0.0),
        (np.array([-0.05, 0.10, -0.75]), 0.10, np.array([0.80, 0.72, 0.40]), 0.6),
    ]
    MUG = (np.array([1.2, 0.0, 1.5]), 0.26, 0.62)   # base centre, radius, height

    def _hit_spheres(self, o, d, tmax):
        t_best = tmax.copy()
        which = np.full(t_best.shape, -1)
        for i, (c, r, _, _) in enumerate(self.SPHERES):
            oc = o - c
            b = np.sum(oc * d, -1)
            cc = np.sum(oc * oc, -1) - r * r
            disc = b * b - cc
            ok = disc > 0
            t = -b - np.sqrt(np.where(ok, disc, 0))
            hit = ok & (t > 1e-4) & (t < t_best)
            t_best = np.where(hit, t, t_best)
            which = np.where(hit, i, which)
        return t_best, which

    def _hit_mug(self, o, d, tmax):
        c, r, hgt = self.MUG
        ox, oz = o[..., 0] - c[0], o[..., 2] - c[2]
        a = d[..., 0] ** 2 + d[..., 2] ** 2
        b = ox * d[..., 0] + oz * d[..., 2]
        cc = ox * ox + oz * oz - r * r
        disc = b * b - a * cc
        ok = (disc > 0) & (a > 1e-12)
        t = (-b - np.sqrt(np.where(ok, disc, 0))) / np.where(a > 1e-12, a, 1)
        y = o[..., 1] + t * d[..., 1]
        side = ok & (t > 1e-4) & (t < tmax) & (y > 0) & (y < hgt)
        # top (coffee surface slightly below the rim, seen through the opening)
        tt = (hgt - 0.05 - o[..., 1]) / np.where(np.abs(d[..., 1]) > 1e-9, d[..., 1], 1e-9)
        px = o[..., 0] + tt * d[..., 0] - c[0]
        pz = o[..., 2] + tt * d[..., 2] - c[2]
        top = (tt > 1e-4) & (tt < tmax) & (px * px + pz * pz < (r - 0.025) ** 2)
        top = top & ~(side & (t < tt) & (y < hgt - 0.05))
        # rim ring (top of the wall)
        tr = (hgt - o[..., 1]) / np.where(np.abs(d[..., 1]) > 1e-9, d[..., 1], 1e-9)
        rx = o[..., 0] + tr * d[..., 0] - c[0]
        rz = o[..., 2] + tr * d[..., 2] - c[2]
        rr = rx * rx + rz * rz
        rim = (tr > 1e-4) & (tr < tmax) & (rr < r * r) & (rr > (r - 0.025) ** 2)
        return side, t, top & ~rim, tt, rim, tr

    def _occlusion(self, p, l_dir, l_dist):
        """1 where the segment p -> light is free, 0 where blocked."""
        _, which = self._hit_spheres(p, l_dir, l_dist)
        blocked = which >= 0
        side, _, top, _, rim, _ = self._hit_mug(p, l_dir, l_dist)
        blocked |= side | top | rim
        return (~blocked).astype(np.float64)

    def outdoor(self, d):
        """What is seen through the window (display-space colour): meadow,
        wooded hills, sky with clouds and the sun (the house stands on a rise,
        so the horizon is 4 degrees below eye level)."""
        x, y, z = d[..., 0], d[..., 1], d[..., 2]
        el = np.degrees(np.arcsin(np.clip(y, -1, 1))) + 4.0
        az = np.degrees(np.arctan2(x, z))
        t = smoothstep(0.0, 25.0, el)[..., None]
        sky = np.array([0.80, 0.87, 0.95]) * (1 - t) + np.array([0.45, 0.64, 0.90]) * t
        dsun = np.hypot(az - 14.5, el - 7.6)
        sky = sky + (0.3 * np.exp(-dsun / 3.0))[..., None] * np.array([1.0, 0.9, 0.7])
        cx = az * 0.08
        cy = 8.0 / np.maximum(el, 0.5)
        cl = fbm3(np.stack([cx, cy, cx * 0], -1), 1.0, 4, seed=121)
        cover = smoothstep(0.05, 0.35, cl) * smoothstep(4.0, 9.0, el)
        sky = sky * (1 - 0.85 * cover[..., None]) + 0.93 * 0.85 * cover[..., None]
        sun = smoothstep(1.4, 1.1, dsun)[..., None]
        sky = sky * (1 - sun) + sun
        line = np.stack([az * 0.06, az * 0, az * 0 + 0.5], -1)
        hill = 2.0 + 3.5 * (fbm3(line, 1.0, 4, seed=122) + 0.5)
        shade = 0.85 + 0.3 * fbm3(np.stack([az * 0.8, el * 0.8, az * 0], -1), 1.0, 3, seed=123)
        hill_col = np.array([0.24, 0.36, 0.22]) * (1 - smoothstep(0.0, 4.0, el) * 0.2)[..., None] \
            * shade[..., None]
        hill_col = hill_col * 0.8 + np.array([0.55, 0.62, 0.70]) * 0.2            # aerial haze
        col = np.where((el < hill)[..., None], hill_col, sky)
        trees = 0.3 + 1.4 * np.abs(fbm3(np.stack([az * 0.9, az * 0, az * 0], -1), 1.0, 3, seed=124))
        col = np.where((el < trees)[..., None], np.array([0.12, 0.22, 0.10]) * shade[..., None], col)
        meadow = np.array([0.35, 0.50, 0.18]) * shade[..., None]
        col = np.where((el < 0.0)[..., None], meadow, col)
        return col

    def render(self, n, rows=None):
        rows = np.arange(n) if rows is None else np.asarray(rows)
        ss = 2                                        # 2 x 2 samples per pixel
        m = n * ss
        eye = np.array([0.05, 1.35, -3.7])
        target = np.array([0.0, 0.85, 1.0])
        fwd = target - eye
        fwd /= np.linalg.norm(fwd)
        right = np.cross(np.array([0.0, 1.0, 0.0]), fwd)
        right /= np.linalg.norm(right)
        up = np.cross(fwd, right)
        half = np.tan(np.radians(44.0) / 2)
        sub_rows = (rows[:, None] * ss + np.arange(ss)[None, :]).ravel()
        sx, sy = np.meshgrid((np.arange(m) + 0.5) / m * 2 - 1, (sub_rows + 0.5) / m * 2 - 1)
        d = fwd + (sx * half)[..., None] * right - (sy * half)[..., None] * up
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        o = np.broadcast_to(eye, d.shape)
        img = self.shade(o, d, depth=0)
        img = img.reshape(len(rows), ss, n, ss, 3).mean(axis=(1, 3))
        # vignette and a little grain
        yy, xx = np.meshgrid(rows, np.arange(n), indexing="ij")
        r2 = ((xx + 0.5) / n - 0.5) ** 2 + ((yy + 0.5) / n - 0.5) ** 2
        img = img * (1.0 - 0.35 * r2)[..., None]
        grain = (hash01(131, xx, yy) + hash01(132, xx, yy) - 1.0) * (1.6 / 255.0)
        img = img + grain[..., None]
        return np.clip(img, 0, 1)

    def shade(self, o, d, depth):
        shape = d.shape[:-1]
        inf = np.full(shape, np.inf)
        # primary hits
        down = d[..., 1] < -1e-9
        t_table = np.where(down, -o[..., 1] / np.where(down, d[..., 1], -1.0), np.inf)
        ahead = d[..., 2] > 1e-9
        t_wall = np.where(ahead, (self.WALL_Z - o[..., 2]) / np.where(ahead, d[..., 2], 1.0), np.inf)
        t_env = np.minimum(t_table, t_wall)
        t_sph, which = self._hit_spheres(o, d, t_env)
        side, t_side, top, t_top, rim, t_rim = self._hit_mug(o, d, np.minimum(t_env, t_sph))
        t_mug = np.where(side, t_side, inf)
        t_mug = np.where(top & (t_top < t_mug), t_top, t_mug)
        t_mug = np.where(rim & (t_rim < t_mug), t_rim, t_mug)
        t = np.minimum(np.minimum(t_env, t_sph), t_mug)
        p = o + d * np.where(np.isfinite(t), t, 0)[..., None]
        kind = np.full(shape, 0)                                   # 0 wall 1 table 2 sphere 3 mug
        kind = np.where(t_table <= t_wall, 1, kind)
        kind = np.where((which >= 0) & (t_sph <= t_mug), 2, kind)
        kind = np.where(np.isfinite(t_mug) & (t_mug < t_sph), 3, kind)

        nrm = np.zeros(d.shape)
        nrm[..., 2] = -1.0
        albedo = np.zeros(d.shape)
        gloss = np.zeros(shape)
        emit = np.zeros(d.shape)

        # wall: plaster, window, picture
        wx, wy = p[..., 0], p[..., 1]
        is_wall = kind == 0
        wall_alb = np.zeros(d.shape)
        wall_alb[is_wall] = np.array([0.66, 0.60, 0.50]) * (
            0.95 + 0.06 * fbm3(p[is_wall] * 3, 1.0, 3, seed=141))[..., None]
        x0, x1, y0, y1 = self.WINDOW
        fw = self.FRAME_W
        in_open = (wx > x0) & (wx < x1) & (wy > y0) & (wy < y1)
        in_frame = (wx > x0 - fw) & (wx < x1 + fw) & (wy > y0 - fw) & (wy < y1 + fw) & ~in_open
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2 + 0.2
        mullion = in_open & ((np.abs(wx - mx) < 0.025) | (np.abs(wy - my) < 0.025))
        blind_zone = in_open & (wy > y1 - 0.55)
        slat = blind_zone & ((wy * 22.0) % 1.0 < 0.62)
        glass = in_open & ~mullion & ~slat
        wall_alb = np.where((in_frame | mullion)[..., None], np.array([0.86, 0.85, 0.82]), wall_alb)
        wall_alb = np.where(slat[..., None], np.array([0.80, 0.76, 0.66]) *
                            (0.75 + 0.25 * ((wy * 22.0) % 1.0 / 0.62))[..., None], wall_alb)
        px0, px1, py0, py1 = self.PICTURE
        in_pic = (wx > px0) & (wx < px1) & (wy > py0) & (wy < py1)
        pf = 0.06
        pic_in = (wx > px0 + pf) & (wx < px1 - pf) & (wy > py0 + pf) & (wy < py1 - pf)
        mat = 0.08
        art = (wx > px0 + pf + mat) & (wx < px1 - pf - mat) & (wy > py0 + pf + mat) & (wy < py1 - pf - mat)
        pic_alb = np.where(pic_in[..., None], np.array([0.88, 0.86, 0.80]), np.array([0.16, 0.09, 0.05]))
        # the painting: sunset bands, a dark sun disc and a sea
        ty = (wy - (py0 + pf + mat)) / ((py1 - pf - mat) - (py0 + pf + mat))
        tx = (wx - (px0 + pf + mat)) / ((px1 - pf - mat) - (px0 + pf + mat))
        band = np.clip(np.floor(ty * 6), 0, 5).astype(int)
        bands = np.array([[0.10, 0.20, 0.40], [0.15, 0.30, 0.50], [0.85, 0.35, 0.15],
                          [0.90, 0.55, 0.20], [0.92, 0.75, 0.35], [0.60, 0.55, 0.70]])
        art_col = bands[band]
        disc = np.hypot((tx - 0.62) * 1.6, ty - 0.55) < 0.16
        art_col = np.where(disc[..., None], np.array([0.95, 0.85, 0.55]), art_col)
        pic_alb = np.where(art[..., None], art_col, pic_alb)
        wall_alb = np.where(in_pic[..., None], pic_alb, wall_alb)
        albedo = np.where(is_wall[..., None], wall_alb, albedo)
        emit_mask = is_wall & glass
        if depth == 0:
            emit[emit_mask] = self.outdoor(d[emit_mask])
        else:
            emit[emit_mask] = np.array([0.85, 0.9, 0.97])

        # table: wood planks, gingham cloth
        is_table = kind == 1
        tx_, tz_ = p[..., 0], p[..., 2]
        plank = np.floor(tx_ / 0.45)
        cloth = (tx_ > -1.55) & (tx_ < 1.0) & (tz_ > -1.25) & (tz_ < 1.6)
        is_wood = is_table & ~cloth
        grainv = np.zeros(shape)
        grainv[is_wood] = np.sin((tz_[is_wood] * 1.5 + 3.0 * fbm3(
            p[is_wood] * np.array([4.0, 0, 0.6]), 1.0, 3, seed=151) + plank[is_wood] * 1.7) * 9.0)
        wood = np.array([0.45, 0.27, 0.13]) * (0.8 + 0.12 * grainv + 0.1 * hash01(152, plank))[..., None]
        gap = ((tx_ / 0.45) % 1.0) < 0.012
        wood = np.where(gap[..., None], np.array([0.12, 0.07, 0.04]), wood)
        cu = np.floor((tx_ + 1.55) / 0.11)
        cv = np.floor((tz_ + 1.25) / 0.11)
        red = np.array([0.62, 0.07, 0.07])
        white = np.array([0.85, 0.83, 0.80])
        mixed = (cu % 2 == 0).astype(float) + (cv % 2 == 0).astype(float)
        cl_col = (white * (2 - mixed)[..., None] + red * mixed[..., None]) / 2.0
        weave = 0.92 + 0.08 * np.sin(tx_ * 400) * np.sin(tz_ * 400)
        cl_col = cl_col * weave[..., None]
        table_alb = np.where(cloth[..., None], cl_col, wood)
        albedo = np.where(is_table[..., None], table_alb, albedo)
        nrm = np.where(is_table[..., None], np.array([0.0, 1.0, 0.0]), nrm)
        gloss = np.where(is_table & ~cloth, 0.25, gloss)

        # spheres
        for i, (c, r, col, g) in enumerate(self.SPHERES):
            m = (kind == 2) & (which == i)
            nrm = np.where(m[..., None], (p - c) / r, nrm)
            albedo = np.where(m[..., None], col, albedo)
            gloss = np.where(m, g, gloss)

        # mug: white ceramic with a blue band, coffee inside
        is_mug = kind == 3
        c, r, hgt = self.MUG
        on_side = is_mug & side & (t_mug == t_side)
        on_top = is_mug & ~on_side & top & (t_mug == t_top)
        sn = p - c
        sn[..., 1] = 0
        sn /= np.maximum(np.linalg.norm(sn, axis=-1, keepdims=True), 1e-9)
        band = (p[..., 1] > 0.33) & (p[..., 1] < 0.43)
        mug_alb = np.where(band[..., None], np.array([0.10, 0.22, 0.55]), np.array([0.85, 0.84, 0.80]))
        mug_alb = np.where(on_top[..., None], np.array([0.12, 0.06, 0.03]), mug_alb)
        albedo = np.where(is_mug[..., None], mug_alb, albedo)
        nrm = np.where(on_side[..., None], sn, nrm)
        nrm = np.where((is_mug & ~on_side)[..., None], np.array([0.0, 1.0, 0.0]), nrm)
        gloss = np.where(is_mug, 0.7, gloss)

        # lighting: lamp (soft shadows, 6 samples) + window fill + ambient
        lit = np.zeros(shape)
        base = p + nrm * 1e-3
        offsets = [np.array(v) * 0.35 for v in [(0, 0, 0), (1, 0, 0), (-0.5, 0.87, 0),
                                                (-0.5, -0.87, 0), (0, 0.5, 0.87), (0, -0.5, -0.87)]]
        for off in offsets:
            lv = self.LAMP + off - base
            ld = np.linalg.norm(lv, axis=-1, keepdims=True)
            lv = lv / ld
            lit += self._occlusion(base, lv, ld[..., 0])
        lit /= len(offsets)
        lv = self.LAMP - p
        l = lv / np.linalg.norm(lv, axis=-1, keepdims=True)
        ndl = np.clip(np.sum(nrm * l, -1), 0, 1)
        ndl = ndl * np.minimum(25.0 / np.sum(lv * lv, -1), 1.3)       # lamp fall-off
        win_c = np.array([(x0 + x1) / 2, (y0 + y1) / 2, self.WALL_Z])
        wv = win_c - p
        wd = np.linalg.norm(wv, axis=-1, keepdims=True)
        wl = wv / np.maximum(wd, 1e-6)
        ndw = np.clip(np.sum(nrm * wl, -1), 0, 1) * np.clip(2.0 / (wd[..., 0] ** 2 + 1), 0, 1)
        # contact shadows (ambient occlusion) of the balls and the mug
        ao = np.ones(shape)
        for c, r, _, _ in self.SPHERES:
            v = c - p
            dist = np.linalg.norm(v, axis=-1)
            cosv = np.clip(np.sum(nrm * v, -1) / np.maximum(dist, 1e-6), 0, 1)
            ao *= 1 - np.clip(cosv * (r / np.maximum(dist, r)) ** 2, 0, 1) * 0.9
        mc = self.MUG[0] + np.array([0, 0.25, 0])
        v = mc - p
        dist = np.linalg.norm(v, axis=-1)
        cosv = np.clip(np.sum(nrm * v, -1) / np.maximum(dist, 1e-6), 0, 1)
        ao *= 1 - np.clip(cosv * (0.3 / np.maximum(dist, 0.3)) ** 2, 0, 1) * 0.8
        # darker towards the corner where the table meets the wall
        ao *= np.where(is_wall, 0.75 + 0.25 * smoothstep(0.0, 0.6, p[..., 1]), 1.0)
        ao *= np.where(is_table, 0.8 + 0.2 * smoothstep(0.0, 0.8, self.WALL_Z - p[..., 2]), 1.0)
        diffuse = (0.72 * lit * ndl + 0.3 * ndw + 0.17) * ao
        col = albedo * diffuse[..., None]

        # specular: lamp highlight (very bright, small) and mirror reflection
        h = l - d
        h /= np.linalg.norm(h, axis=-1, keepdims=True)
        ndh = np.clip(np.sum(nrm * h, -1), 0, 1)
        spec = lit * gloss * (3.0 * ndh ** 400 + 0.25 * ndh ** 30)
        col = col + spec[..., None] * np.array([1.0, 0.97, 0.9])
        if depth == 0:
            refl = gloss > 0.5
            if np.any(refl):
                idx = np.nonzero(refl)
                pr = (p + nrm * 1e-3)[idx]
                dr = d[idx] - 2 * np.sum(d[idx] * nrm[idx], -1, keepdims=True) * nrm[idx]
                rc = self.shade(pr, dr, depth=1)
                cosi = np.clip(-np.sum(d[idx] * nrm[idx], -1), 0, 1)
                fres = (0.06 + 0.94 * (1 - cosi) ** 5) * gloss[idx]
                col[idx] = (col[idx] * (1 - fres[..., None])
                            + rc * (fres[..., None] + 0.1 * gloss[idx][..., None]))
        col = np.where(emit_mask[..., None], emit, col)
        return col


# ---------------------------------------------------------------------------
# output
# ---------------------------------------------------------------------------

def _save_png(path, array):
    mode = "L" if array.ndim == 2 else "RGB"
    Image.fromarray(array, mode).save(path, optimize=True)


def build(name, cache):
    """uint8 image array (or bytes for the DDS) of one output file, at the
    module's sizes (TILE, EARTH_SIZE, CUBE_SIZE, PHOTO_SIZE)."""
    if name == "earth.png":
        return to_u8(earth_map(*EARTH_SIZE))
    if name.startswith("brick_"):
        if "brick" not in cache:
            cache["brick"] = brick_maps(TILE)
        h, col = cache["brick"]
        if name == "brick_color.png":
            return to_u8(col)
        if name == "brick_height.png":
            return to_u8(h)
        if name == "brick_normal.png":
            return to_u8(normal_map(h, BRICK_NORMAL_SCALE) * 0.5 + 0.5)
        if name == "brick_cone.png":
            h8 = to_u8(h)
            cone = quantize_cone(cone_ratios(h8 / 255.0))
            return np.stack([h8, cone, np.zeros_like(h8)], axis=-1)
    if name.startswith("rock_"):
        if "rock" not in cache:
            cache["rock"] = rock_maps(TILE)
        h, col = cache["rock"]
        if name == "rock_color.png":
            return to_u8(col)
        if name == "rock_height.png":
            return to_u8(h)
        if name == "rock_normal.png":
            return to_u8(normal_map(h, ROCK_NORMAL_SCALE) * 0.5 + 0.5)
    if name == "envmap.dds":
        return dds_cube_bytes(cube_faces(CUBE_SIZE))
    if name == "photo.png":
        return to_u8(photo_image(PHOTO_SIZE))
    raise KeyError(name)


FILES = ["earth.png", "brick_color.png", "brick_height.png", "brick_normal.png",
         "brick_cone.png", "rock_color.png", "rock_height.png", "rock_normal.png",
         "envmap.dds", "photo.png"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=HERE, help="output directory (default: next to this script)")
    ap.add_argument("--only", default="", help="comma-separated subset of: " + ", ".join(FILES))
    ap.add_argument("-q", "--quiet", action="store_true")
    args = ap.parse_args(argv)
    names = [s.strip() for s in args.only.split(",") if s.strip()] or FILES
    for nm in names:
        if nm not in FILES:
            ap.error("unknown file %r" % nm)
    os.makedirs(args.out, exist_ok=True)
    cache = {}
    for nm in names:
        t0 = time.perf_counter()
        data = build(nm, cache)
        path = os.path.join(args.out, nm)
        if isinstance(data, bytes):
            with open(path, "wb") as f:
                f.write(data)
        else:
            _save_png(path, data)
        if not args.quiet:
            print("%-18s %8d bytes  %5.2f s" % (nm, os.path.getsize(path), time.perf_counter() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
