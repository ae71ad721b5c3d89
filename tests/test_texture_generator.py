"""effects/textures/generate.py: the committed demo textures are what the
generator makes, and they follow effects/README.md's conventions.

Full generation takes ~15 s (the ray-traced photo, the earth's 3-D noise and the
cube map dominate), so the cheap maps are regenerated whole and compared pixel
for pixel, the expensive ones by a few rows each; the complete file list is
checked by a run of main() at tiny sizes."""

import importlib.util
import re
import struct
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
TEXTURES = ROOT / "effects" / "textures"
README = ROOT / "effects" / "README.md"

# maps regenerated whole (about 2 s together)
CHEAP = ["brick_color.png", "brick_height.png", "brick_normal.png", "brick_cone.png",
         "rock_color.png", "rock_height.png", "rock_normal.png"]

# pixels of the regenerated images that may differ from the committed ones
# (0: bit-exact; raise a little only if another platform's libm rounds a
# transcendental function differently)
MAX_DIFFERING_FRACTION = 0.0


def _load_generator():
    spec = importlib.util.spec_from_file_location("fxc_demo_texture_generator",
                                                  TEXTURES / "generate.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


gen = _load_generator()


def readme_texture_files():
    text = README.read_text(encoding="utf-8")
    section = text.split("## Textures the effects expect", 1)[1]
    table = section.split("\n\n", 2)[1]
    return re.findall(r"^\| `([^`]+)` \|", table, flags=re.M)


def png(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.int64)


def committed(name):
    return png(TEXTURES / name)


def assert_same_pixels(new, old, what):
    new = np.asarray(new).astype(np.int64)
    old = np.asarray(old).astype(np.int64)
    assert new.shape == old.shape, what
    differing = np.count_nonzero(np.any(new != old, axis=-1) if new.ndim == 3 else new != old)
    total = new.shape[0] * new.shape[1]
    assert differing <= MAX_DIFFERING_FRACTION * total, \
        "%s: %d of %d pixels differ from the committed file (max diff %d); " \
        "rerun python effects/textures/generate.py" % (what, differing, total,
                                                       np.abs(new - old).max())


def parse_dds_cube(data):
    """Independent reader: header fields and the 6 faces as RGB arrays."""
    assert data[:4] == b"DDS "
    (size, flags, height, width, pitch, depth, mips) = struct.unpack_from("<7I", data, 4)
    pf = struct.unpack_from("<8I", data, 4 + 72)
    caps, caps2 = struct.unpack_from("<2I", data, 4 + 104)
    hdr = dict(size=size, flags=flags, height=height, width=width, pitch=pitch,
               mips=mips, pf=pf, caps=caps, caps2=caps2)
    n = width
    px = np.frombuffer(data, np.uint8, offset=128)
    assert px.size == 6 * n * n * 4, "6 faces of one mip level, 4 bytes a texel"
    px = px.reshape(6, n, n, 4)
    return hdr, [px[f][..., [2, 1, 0]].astype(np.int64) for f in range(6)]


@pytest.fixture(scope="module")
def cheap_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("textures")
    assert gen.main(["--out", str(out), "--only", ",".join(CHEAP), "--quiet"]) == 0
    return out


@pytest.fixture(scope="module")
def float_maps():
    return {"brick": gen.brick_maps(gen.TILE), "rock": gen.rock_maps(gen.TILE)}


# --- (a) the file list -------------------------------------------------------

def test_readme_table_is_the_generator_file_list():
    names = readme_texture_files()
    assert len(names) == 10
    assert sorted(names) == sorted(gen.FILES)
    for name in names:
        assert (TEXTURES / name).is_file(), name


def test_main_writes_every_readme_file(tmp_path, monkeypatch):
    # the whole pipeline at tiny sizes: every file is written and decodes
    monkeypatch.setattr(gen, "TILE", 32)
    monkeypatch.setattr(gen, "EARTH_SIZE", (32, 16))
    monkeypatch.setattr(gen, "CUBE_SIZE", 8)
    monkeypatch.setattr(gen, "PHOTO_SIZE", 16)
    assert gen.main(["--out", str(tmp_path), "--quiet"]) == 0
    for name in readme_texture_files():
        path = tmp_path / name
        assert path.is_file(), name
        if name.endswith(".png"):
            Image.open(path).load()
        else:
            hdr, faces = parse_dds_cube(path.read_bytes())
            assert len(faces) == 6 and hdr["width"] == 8


def test_sizes_and_total():
    sizes = {"earth.png": (512, 256), "photo.png": (512, 512)}
    total = 0
    for name in gen.FILES:
        path = TEXTURES / name
        total += path.stat().st_size
        if name.endswith(".png"):
            assert Image.open(path).size == sizes.get(name, (256, 256)), name
    assert total < 3 * 1024 * 1024


# --- (b) committed == regenerated ---------------------------------------------

@pytest.mark.parametrize("name", CHEAP)
def test_cheap_maps_match_committed(cheap_dir, name):
    assert_same_pixels(png(cheap_dir / name), committed(name), name)


def test_earth_rows_match_committed():
    rows = [0, 20, 63, 127, 128, 190, 240, 255]
    assert_same_pixels(gen.to_u8(gen.earth_map(512, 256, rows=rows)),
                       committed("earth.png")[rows], "earth.png")


def test_photo_rows_match_committed():
    rows = [0, 97, 141, 290, 349, 420, 511]
    assert_same_pixels(gen.to_u8(gen.photo_image(512, rows=rows)),
                       committed("photo.png")[rows], "photo.png")


def test_envmap_rows_match_committed():
    hdr, faces = parse_dds_cube((TEXTURES / "envmap.dds").read_bytes())
    rows = [0, 40, 64, 127]
    for f in range(6):
        assert_same_pixels(gen.cube_face(f, hdr["width"], rows=rows), faces[f][rows],
                           "envmap.dds face %d" % f)


def test_dds_writer_round_trip():
    faces = [np.full((4, 4, 3), (10 * f, 20 * f, 30 + f), np.uint8) for f in range(6)]
    hdr, back = parse_dds_cube(gen.dds_cube_bytes(faces))
    for f in range(6):
        assert np.array_equal(back[f], faces[f])


# --- (c) properties -------------------------------------------------------------

def decode_normals(rgb):
    return rgb.astype(np.float64) / 255.0 * 2.0 - 1.0


def central_normals(height, s):
    """README: n = normalize(-s dH/dx, -s dH/dy, 1), y = image row, wrap-around."""
    h = height.astype(np.float64)
    dhdx = (np.roll(h, -1, 1) - np.roll(h, 1, 1)) / 2.0
    dhdy = (np.roll(h, -1, 0) - np.roll(h, 1, 0)) / 2.0
    n = np.dstack([-s * dhdx, -s * dhdy, np.ones_like(h)])
    return n / np.linalg.norm(n, axis=2, keepdims=True)


@pytest.mark.parametrize("kind,scale", [("brick", gen.BRICK_NORMAL_SCALE),
                                        ("rock", gen.ROCK_NORMAL_SCALE)])
def test_normal_maps_follow_height(kind, scale, float_maps):
    stored = committed(kind + "_normal.png")
    n = decode_normals(stored)
    length = np.linalg.norm(n, axis=2)
    assert np.abs(length - 1.0).max() < np.sqrt(3) / 255.0 + 1e-6   # 8-bit rounding
    assert n[..., 2].min() > 0.0
    # exact: from the float height before its 8-bit rounding
    h_float = float_maps[kind][0]
    expect = np.clip(np.rint((central_normals(h_float, scale) * 0.5 + 0.5) * 255), 0, 255)
    assert np.abs(expect - stored).max() <= 1
    # and close to the formula applied to the committed 8-bit height
    h8 = committed(kind + "_height.png")[..., 0] / 255.0
    assert np.array_equal(np.rint(h_float * 255), h8 * 255)
    approx = central_normals(h8, scale)
    err = np.abs(approx - n).max(axis=2)
    # height rounding (+-0.5/255 per sample) moves -s dH by at most s * 0.5/255
    assert err.max() < scale * 0.5 / 255.0 + 2.0 / 255.0
    assert err.mean() < scale * 0.25 / 255.0 + 1.0 / 255.0


def test_normal_map_orientation_on_a_brick_edge():
    # left edge of a brick: height rises with x -> normal leans to -x;
    # top edge (smaller row): height rises with the row -> normal leans to -y
    h = committed("brick_height.png")[..., 0] / 255.0
    n = decode_normals(committed("brick_normal.png"))
    dx = np.roll(h, -1, 1) - np.roll(h, 1, 1)
    dy = np.roll(h, -1, 0) - np.roll(h, 1, 0)
    assert np.all(n[dx > 0.3][:, 0] < 0) and np.all(n[dx < -0.3][:, 0] > 0)
    assert np.all(n[dy > 0.3][:, 1] < 0) and np.all(n[dy < -0.3][:, 1] > 0)


def seam_ratio(a, axis):
    """Mean |difference| across the wrap-around seam / the same across the
    two lines next to it on either side (a seam stands out from its neighbours;
    a feature that merely crosses the seam does not)."""
    a = a.astype(np.float64)
    if a.ndim == 3:
        a = a.mean(axis=2)
    d = np.abs(np.roll(a, -1, axis) - a).mean(axis=1 - axis)   # d[-1]: last -> first line
    return d[-1] / np.mean([d[-3], d[-2], d[0], d[1]])


TILEABLE = ["brick_color.png", "brick_height.png", "brick_normal.png", "brick_cone.png",
            "rock_color.png", "rock_height.png", "rock_normal.png"]


@pytest.mark.parametrize("name", TILEABLE)
def test_maps_are_tileable(name):
    # (the normal maps' seams are also checked exactly, by the wrap-around
    # formula in test_normal_maps_follow_height)
    img = committed(name)
    for axis in (0, 1):
        assert seam_ratio(img, axis) < 1.5, (name, axis)


def test_earth_wraps_in_longitude():
    assert seam_ratio(committed("earth.png"), 1) < 1.5


@pytest.mark.parametrize("name", ["brick_color.png", "rock_height.png"])
def test_seam_measure_detects_a_non_tileable_map(name):
    img = committed(name)
    assert seam_ratio(img[:, :200], 1) > 2.0
    assert seam_ratio(img[:200], 0) > 2.0


def test_height_range():
    for name in ("brick_height.png", "rock_height.png"):
        h = committed(name)
        assert h[..., 0].min() == 0 and h[..., 0].max() == 255, name
        assert np.array_equal(h[..., 0], h[..., 1]), name
    brick = committed("brick_height.png")[..., 0]
    assert np.mean(brick > 200) > 0.5           # mostly brick tops
    assert np.mean(brick < 60) > 0.1            # mortar joints


def brute_cone(h, row, col):
    """README: largest c, no texel inside the upward cone of radius
    c * (height rise) (texture units) from the apex at (row, col); clamp 1."""
    n = h.shape[0]
    dy = (np.arange(n)[:, None] - row + n // 2) % n - n // 2
    dx = (np.arange(n)[None, :] - col + n // 2) % n - n // 2
    r = np.hypot(dx, dy) / n
    rise = h - h[row, col]
    higher = rise > 0
    if not higher.any():
        return 1.0
    return min(1.0, float((r[higher] / rise[higher]).min()))


def test_cone_map():
    cone = committed("brick_cone.png")
    h8 = committed("brick_height.png")[..., 0]
    assert np.array_equal(cone[..., 0], h8)
    assert np.all(cone[..., 2] == 0)
    g = cone[..., 1]
    assert g.min() >= 0 and g.max() == 255      # 0..1, flat tops clamp to 1
    h = h8 / 255.0
    n = h.shape[0]
    # texels spread over the map, plus mortar, bevel and top texels
    picks = [(r, c) for r in range(5, n, 37) for c in range(3, n, 41)]
    rng = np.arange(n * n).reshape(n, n)
    for lo, hi in ((0, 60), (60, 200), (200, 250), (250, 256)):
        idx = rng[(h8 >= lo) & (h8 < hi)]
        picks += [divmod(int(i), n) for i in idx[:: max(1, len(idx) // 6)][:6]]
    for row, col in picks:
        c = brute_cone(h, row, col)
        assert g[row, col] == int(np.floor(c * 255.0 + 1e-9)), (row, col, c, g[row, col])


def test_cone_ratio_is_conservative_on_a_small_map():
    # a random tileable-by-wrapping height field: every stored ratio leaves
    # every higher texel outside (on or beyond the boundary of) the cone
    h = np.round(gen.hash01(7, *np.mgrid[0:24, 0:24]) ** 2 * 255) / 255.0
    c = gen.cone_ratios(h)
    for row in range(0, 24, 5):
        for col in range(0, 24, 3):
            assert c[row, col] == pytest.approx(brute_cone(h, row, col), abs=1e-12)


# direction -> (face, u, v) per Direct3D's cube map addressing (major axis ma,
# sc and tc per face, u = (sc/|ma| + 1)/2, v = (tc/|ma| + 1)/2, v down the face)
def d3d_cube_lookup(d):
    x, y, z = d
    ax = np.abs(d)
    if ax[0] >= ax[1] and ax[0] >= ax[2]:
        face, sc, tc, ma = (0, -z, -y, ax[0]) if x > 0 else (1, z, -y, ax[0])
    elif ax[1] >= ax[2]:
        face, sc, tc, ma = (2, x, z, ax[1]) if y > 0 else (3, x, -z, ax[1])
    else:
        face, sc, tc, ma = (4, x, -y, ax[2]) if z > 0 else (5, -x, -y, ax[2])
    return face, (sc / ma + 1) / 2, (tc / ma + 1) / 2


def test_envmap_cube():
    data = (TEXTURES / "envmap.dds").read_bytes()
    hdr, faces = parse_dds_cube(data)
    n = hdr["width"]
    assert hdr["size"] == 124 and hdr["height"] == n == 128
    assert hdr["flags"] & 0x1007 == 0x1007 and hdr["pitch"] == 4 * n
    assert hdr["pf"] == (32, 0x41, 0, 32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)
    assert hdr["caps"] & 0x1008 == 0x1008
    assert hdr["caps2"] == 0x200 | 0x400 | 0x800 | 0x1000 | 0x2000 | 0x4000 | 0x8000
    assert len(data) == 128 + 6 * n * n * 4
    # sky above, ground below
    up, down = faces[2][n // 2, n // 2], faces[3][n // 2, n // 2]
    assert up[2] > up[0] + 60                      # blue zenith
    assert up.sum() != down.sum() and down[2] < down[0] + 30
    # the sun is where Direct3D's addressing puts SUN_DIR
    f, u, v = d3d_cube_lookup(gen.SUN_DIR)
    r, c = int(v * n), int(u * n)
    assert faces[f][r, c].min() >= 250, (f, r, c, faces[f][r, c])
    # shared edges of neighbouring faces match (orientation of every face)
    edges = [
        (faces[0][:, 0], faces[4][:, -1]),       # +X left   = +Z right
        (faces[4][:, 0], faces[1][:, -1]),       # +Z left   = -X right
        (faces[1][:, 0], faces[5][:, -1]),       # -X left   = -Z right
        (faces[5][:, 0], faces[0][:, -1]),       # -Z left   = +X right
        (faces[2][-1, :], faces[4][0, :]),       # +Y bottom = +Z top
        (faces[2][0, ::-1], faces[5][0, :]),     # +Y top    = -Z top (reversed)
        (faces[2][:, -1], faces[0][0, ::-1]),    # +Y right  = +X top (reversed)
        (faces[2][:, 0], faces[1][0, :]),        # +Y left   = -X top
        (faces[3][0, :], faces[4][-1, :]),       # -Y top    = +Z bottom
        (faces[3][-1, ::-1], faces[5][-1, :]),   # -Y bottom = -Z bottom (reversed)
        (faces[3][:, -1], faces[0][-1, :]),      # -Y right  = +X bottom
        (faces[3][:, 0], faces[1][-1, ::-1]),    # -Y left   = -X bottom (reversed)
    ]
    for i, (a, b) in enumerate(edges):
        good = np.abs(a - b).mean()
        flipped = np.abs(a - b[::-1]).mean()
        assert good < 12 and good < flipped, (i, good, flipped)
