"""The runtime's texture layer: DDS files decoded as Direct3D reads them (block-compressed and
uncompressed formats, mip chains, cube maps, volumes, broken files), image files and six-image
cube maps, and through GL: texels where Direct3D puts them, every address mode and filter,
stand-ins for missing files, and textures filled by an HLSL function compiled by fxc."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fxc.pipeline import compile_file
from fxc.runtime import dds, images, samplers
from fxc.runtime.dds import TextureData, TextureError
from fxc.runtime.meshes import fullscreen_quad
from fxc.runtime.textures import TextureStore

# --------------------------------------------------------------------------- DDS files by hand

RGB, ALPHAPIXELS, ALPHA, FOURCC, LUMINANCE = 0x40, 0x1, 0x2, 0x4, 0x20000
CUBE_ALL = 0x200 | 0xFC00
VOLUME = 0x200000


def masks(bits, r, g, b, a, flags=RGB):
    return (flags | (ALPHAPIXELS if a and flags & RGB else 0), b"\0\0\0\0", bits, (r, g, b, a))


def fourcc(code):
    return (FOURCC, code if isinstance(code, bytes) else struct.pack("<I", code), 0, (0, 0, 0, 0))


def dds_file(width, height, pixel_format, payload, *, mips=0, caps2=0, depth=0, dx10=None) -> bytes:
    """A DDS file as the DDS_HEADER documentation lays it out (and a DX10 header when given)."""
    pf_flags, code, bits, m = pixel_format
    flags = 0x1 | 0x2 | 0x4 | 0x1000 | (0x20000 if mips else 0) | (0x800000 if depth else 0)
    head = struct.pack("<4s7I44x", b"DDS ", 124, flags, height, width, 0, depth, mips)
    head += struct.pack("<2I4s5I", 32, pf_flags, code, bits, *m)
    head += struct.pack("<4I4x", 0x1000, caps2, 0, 0)
    if dx10 is not None:
        head += struct.pack("<5I", *dx10)
    return head + payload


def bc1_block(c0, c1, idx) -> bytes:
    return struct.pack("<HHI", c0, c1, sum(i << (2 * k) for k, i in enumerate(idx)))


def ramp_block(e0, e1, idx) -> bytes:
    return bytes([e0, e1]) + sum(i << (3 * k) for k, i in enumerate(idx)).to_bytes(6, "little")


def rgb565(c):
    """Microsoft's bit replication of the 5:6:5 endpoints to 8 bits."""
    r, g, b = c >> 11 & 31, c >> 5 & 63, c & 31
    return np.array([r << 3 | r >> 2, g << 2 | g >> 4, b << 3 | b >> 2], float)


def colour_palette(c0, c1, four):
    """BC1: colour_2 = 2/3 colour_0 + 1/3 colour_1 and colour_3 = 1/3 colour_0 + 2/3 colour_1, or
    (when colour_0 <= colour_1 in BC1) colour_2 = (colour_0 + colour_1) / 2 and colour_3 transparent."""
    e0, e1 = rgb565(c0), rgb565(c1)
    if four:
        rows = [[*e0, 255], [*e1, 255], [*(2 * e0 + e1) / 3, 255], [*(e0 + 2 * e1) / 3, 255]]
    else:
        rows = [[*e0, 255], [*e1, 255], [*(e0 + e1) / 2, 255], [0, 0, 0, 0]]
    return np.rint(np.array(rows)).astype(np.uint8)


def ramp_palette(e0, e1):
    """BC3 alpha / BC4: six values between the endpoints when e0 > e1, else four, 0 and 255."""
    if e0 > e1:
        vals = [e0, e1] + [((7 - i) * e0 + i * e1) / 7 for i in range(1, 7)]
    else:
        vals = [e0, e1] + [((5 - i) * e0 + i * e1) / 5 for i in range(1, 5)] + [0, 255]
    return np.rint(np.array(vals)).astype(np.uint8)


IDX2 = [k % 4 for k in range(16)]
IDX3 = [(5 * k + 3) % 8 for k in range(16)]


def as_block(values):
    """16 texel values in block order (row by row from the top-left) as a 4x4 image."""
    return np.asarray(values).reshape(4, 4, *np.asarray(values).shape[1:])


def test_bc1_four_colour_block():
    c0, c1 = 0x7BEF, 0x0841  # colour_0 > colour_1: four opaque colours
    data = dds.decode_dds(dds_file(4, 4, fourcc(b"DXT1"), bc1_block(c0, c1, IDX2)))
    assert data.kind == "2d" and data.dtype == np.uint8
    assert np.array_equal(data.levels[0], as_block(colour_palette(c0, c1, True)[IDX2]))


def test_bc1_three_colours_and_one_bit_alpha():
    c0, c1 = 0x0010, 0x8000  # colour_0 <= colour_1: index 3 is transparent black
    data = dds.decode_dds(dds_file(4, 4, fourcc(b"DXT1"), bc1_block(c0, c1, IDX2)))
    expected = as_block(colour_palette(c0, c1, False)[IDX2])
    assert np.array_equal(data.levels[0], expected)
    assert list(data.levels[0][0, 3]) == [0, 0, 0, 0]


def test_bc2_explicit_alpha_and_four_colours_always():
    c0, c1 = 0x0010, 0x8000  # would be the three-colour mode in BC1
    alpha = sum(k << (4 * k) for k in range(16)).to_bytes(8, "little")
    data = dds.decode_dds(dds_file(4, 4, fourcc(b"DXT3"), alpha + bc1_block(c0, c1, IDX2)))
    expected = colour_palette(c0, c1, True)[IDX2]
    expected[:, 3] = np.arange(16) * 17
    assert np.array_equal(data.levels[0], as_block(expected))


@pytest.mark.parametrize("a0,a1", [(255, 0), (50, 200)])
def test_bc3_interpolated_alpha(a0, a1):
    c0, c1 = 0xF800, 0x001F
    data = dds.decode_dds(dds_file(4, 4, fourcc(b"DXT5"), ramp_block(a0, a1, IDX3) + bc1_block(c0, c1, IDX2)))
    expected = colour_palette(c0, c1, True)[IDX2]
    expected[:, 3] = ramp_palette(a0, a1)[IDX3]
    assert np.array_equal(data.levels[0], as_block(expected))


@pytest.mark.parametrize("code", [b"ATI1", b"BC4U"])
def test_bc4_red_channel(code):
    data = dds.decode_dds(dds_file(4, 4, fourcc(code), ramp_block(200, 40, IDX3)))
    red = ramp_palette(200, 40)[IDX3]
    expected = np.stack([red, 0 * red, 0 * red, 0 * red + 255], -1)  # DXGI: no green/blue, alpha 1
    assert np.array_equal(data.levels[0], as_block(expected))


def test_bc5_red_and_green():
    idx_g = IDX3[::-1]
    data = dds.decode_dds(dds_file(4, 4, fourcc(b"ATI2"), ramp_block(10, 240, IDX3) + ramp_block(255, 0, idx_g)))
    r, g = ramp_palette(10, 240)[IDX3], ramp_palette(255, 0)[idx_g]
    assert np.array_equal(data.levels[0], as_block(np.stack([r, g, 0 * r, 0 * r + 255], -1)))


def test_blocks_are_placed_left_to_right_and_cropped_at_small_mips():
    red, blue = bc1_block(0xF800, 0xF800, [0] * 16), bc1_block(0x001F, 0x001F, [0] * 16)
    level1 = bc1_block(0x07E0, 0x07E0, [0] * 16)  # 4x2 -> one block, cropped
    level2 = bc1_block(0xFFFF, 0xFFFF, [0] * 16)  # 2x1
    level3 = bc1_block(0x0000, 0x0000, [0] * 16)  # 1x1
    data = dds.decode_dds(dds_file(8, 4, fourcc(b"DXT1"), red + blue + level1 + level2 + level3, mips=4))
    assert [lv.shape for lv in data.levels] == [(4, 8, 4), (2, 4, 4), (1, 2, 4), (1, 1, 4)]
    assert (data.levels[0][:, :4] == [255, 0, 0, 255]).all() and (data.levels[0][:, 4:] == [0, 0, 255, 255]).all()
    assert (data.levels[1] == [0, 255, 0, 255]).all() and (data.levels[2] == 255).all()
    assert list(data.levels[3][0, 0]) == [0, 0, 0, 255]


def _half(*v):
    return np.array(v, "<f2").tobytes()


UNCOMPRESSED = [  # (name, pixel format, one texel's bytes, the RGBA Direct3D reads; uint8 unless float)
    ("A8R8G8B8", masks(32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000), bytes([1, 2, 3, 4]), (3, 2, 1, 4)),
    ("X8R8G8B8", masks(32, 0xFF0000, 0xFF00, 0xFF, 0), bytes([1, 2, 3, 4]), (3, 2, 1, 255)),
    ("A8B8G8R8", masks(32, 0xFF, 0xFF00, 0xFF0000, 0xFF000000), bytes([1, 2, 3, 4]), (1, 2, 3, 4)),
    ("X8B8G8R8", masks(32, 0xFF, 0xFF00, 0xFF0000, 0), bytes([1, 2, 3, 4]), (1, 2, 3, 255)),
    ("R5G6B5", masks(16, 0xF800, 0x7E0, 0x1F, 0), struct.pack("<H", 31 << 11 | 32 << 5), (255, 130, 0, 255)),
    ("A1R5G5B5", masks(16, 0x7C00, 0x3E0, 0x1F, 0x8000), struct.pack("<H", 0x8000 | 31 << 5 | 16), (0, 255, 132, 255)),
    ("A4R4G4B4", masks(16, 0xF00, 0xF0, 0xF, 0xF000), struct.pack("<H", 0x8421), (68, 34, 17, 136)),
    ("L8", masks(8, 0xFF, 0, 0, 0, LUMINANCE), bytes([200]), (200, 200, 200, 255)),
    ("A8", masks(8, 0, 0, 0, 0xFF, ALPHA), bytes([77]), (0, 0, 0, 77)),
    ("A8L8", masks(16, 0xFF, 0, 0, 0xFF00, LUMINANCE | ALPHAPIXELS), bytes([10, 20]), (10, 10, 10, 20)),
    ("A8R8G8B8 (D3DFMT 21)", fourcc(21), bytes([1, 2, 3, 4]), (3, 2, 1, 4)),
    ("G16R16", masks(32, 0xFFFF, 0xFFFF0000, 0, 0), struct.pack("<HH", 65535, 32768), (1, 32768 / 65535, 1, 1)),
    ("A16B16G16R16", fourcc(36), struct.pack("<4H", 0, 65535, 32768, 65535), (0, 1, 32768 / 65535, 1)),
    ("A16B16G16R16F", fourcc(113), _half(0.5, -2, 1024, 1), (0.5, -2, 1024, 1)),
    ("A32B32G32R32F", fourcc(116), struct.pack("<4f", 0.25, 1e6, -3, 0.5), (0.25, 1e6, -3, 0.5)),
    ("R16F", fourcc(111), _half(0.25), (0.25, 1, 1, 1)),
    ("R32F", fourcc(114), struct.pack("<f", 3.5), (3.5, 1, 1, 1)),
    ("G16R16F", fourcc(112), _half(0.5, 0.75), (0.5, 0.75, 1, 1)),
    ("G32R32F", fourcc(115), struct.pack("<2f", -1, 2), (-1, 2, 1, 1)),
]


WIDE = {"G16R16", "A16B16G16R16", "A16B16G16R16F", "A32B32G32R32F", "R16F", "R32F", "G16R16F", "G32R32F"}


@pytest.mark.parametrize("name,pf,texel,expected", UNCOMPRESSED, ids=[u[0] for u in UNCOMPRESSED])
def test_uncompressed_formats_read_as_direct3d9_reads_them(name, pf, texel, expected):
    data = dds.decode_dds(dds_file(2, 1, pf, texel * 2))
    level = data.levels[0]
    assert level.shape == (1, 2, 4) and level.dtype == (np.float32 if name in WIDE else np.uint8)
    assert np.allclose(level[0, 0], expected) and np.array_equal(level[0, 0], level[0, 1])


@pytest.mark.parametrize("dxgi,texel,expected", [
    (28, bytes([1, 2, 3, 4]), (1, 2, 3, 4)),                          # R8G8B8A8_UNORM
    (87, bytes([1, 2, 3, 4]), (3, 2, 1, 4)),                          # B8G8R8A8_UNORM
    (41, struct.pack("<f", 0.5), (0.5, 0, 0, 1)),                     # R32_FLOAT: DXGI reads missing colour as 0
    (10, _half(1, 2, 3, 4), (1, 2, 3, 4)),                            # R16G16B16A16_FLOAT
])
def test_dx10_header_formats(dxgi, texel, expected):
    data = dds.decode_dds(dds_file(1, 1, fourcc(b"DX10"), texel, dx10=(dxgi, 3, 0, 1, 0)))
    assert np.allclose(data.levels[0][0, 0], expected)


def test_dx10_cube_and_srgb():
    faces = b"".join(bytes([f, f, f, 255]) for f in range(6))
    data = dds.decode_dds(dds_file(1, 1, fourcc(b"DX10"), faces, dx10=(29, 3, 0x4, 1, 0)))
    assert data.kind == "cube" and data.srgb
    assert [int(f[0, 0, 0]) for f in data.levels[0]] == list(range(6))


def rgba(h, w, seed):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 4), dtype=np.uint8)


def test_mip_chain_2d_and_writer_round_trip(tmp_path):
    levels = [rgba(4, 8, 1), rgba(2, 4, 2), rgba(1, 2, 3), rgba(1, 1, 4)]
    dds.write_dds(tmp_path / "m.dds", TextureData("2d", levels))
    data = dds.read_dds(tmp_path / "m.dds")
    assert data.kind == "2d" and data.size == (8, 4)
    assert all(np.array_equal(a, b) for a, b in zip(data.levels, levels)) and len(data.levels) == 4


def test_cube_map_faces_and_mips(tmp_path):
    levels = [[rgba(4, 4, f) for f in range(6)], [rgba(2, 2, 10 + f) for f in range(6)],
              [rgba(1, 1, 20 + f) for f in range(6)]]
    dds.write_dds(tmp_path / "c.dds", TextureData("cube", levels))
    data = dds.read_dds(tmp_path / "c.dds")
    assert data.kind == "cube" and len(data.levels) == 3
    for got, want in zip(data.levels, levels):
        assert all(np.array_equal(a, b) for a, b in zip(got, want))


def test_volume_texture(tmp_path):
    levels = [np.random.default_rng(5).integers(0, 256, (4, 2, 8, 4), dtype=np.uint8),
              np.random.default_rng(6).integers(0, 256, (2, 1, 4, 4), dtype=np.uint8)]
    dds.write_dds(tmp_path / "v.dds", TextureData("3d", levels))
    data = dds.read_dds(tmp_path / "v.dds")
    assert data.kind == "3d" and data.size == (8, 2, 4)
    assert all(np.array_equal(a, b) for a, b in zip(data.levels, levels))


def test_dxt1_volume_decodes_slice_by_slice():
    slices = [bc1_block(c, c, [0] * 16) for c in (0xF800, 0x07E0)]
    data = dds.decode_dds(dds_file(2, 2, fourcc(b"DXT1"), b"".join(slices), depth=2, caps2=VOLUME))
    assert data.kind == "3d" and data.levels[0].shape == (2, 2, 2, 4)
    assert (data.levels[0][0] == [255, 0, 0, 255]).all() and (data.levels[0][1] == [0, 255, 0, 255]).all()


DXT1_FACE = 256 * 256 // 2


@pytest.mark.parametrize("blob,message", [
    (dds_file(256, 256, fourcc(b"DXT1"), bytes(3 * DXT1_FACE + 100), caps2=CUBE_ALL),
     "DDS header says 6 faces of 256x256 DXT1 but the file ends after 3"),
    (dds_file(8, 8, masks(32, 0xFF, 0xFF00, 0xFF0000, 0xFF000000), bytes(256 + 64 + 3), mips=4),
     "DDS header says 4 mip levels of 8x8 A8B8G8R8 but the file ends after 2"),
    (dds_file(4, 4, fourcc(b"DXT5"), bytes(10)),
     "DDS header says a 4x4 DXT5 image but the file ends after 10 of its 16 bytes"),
    (dds_file(4, 4, fourcc(b"DXT1"), bytes(8 * 3), depth=4, mips=2, caps2=VOLUME),
     "DDS header says 2 mip levels of a 4x4x4 DXT1 volume but the file ends inside the first volume level"),
    (b"PNG\x00" + bytes(200), "not a DDS file (it does not start with 'DDS ')"),
    (b"DDS " + bytes(50), "the file ends inside the DDS header (54 of 128 bytes)"),
    (b"DDS " + struct.pack("<I", 24) + bytes(200), "DDS header size is 24, not 124: the file is corrupt"),
    (dds_file(4, 4, fourcc(b"BC7 "), bytes(16)), "DDS pixel format FourCC 'BC7 ' is not supported"),
    (dds_file(4, 4, fourcc(b"DX10"), bytes(16), dx10=(98, 3, 0, 1, 0)),
     "DXGI format 98 in the DDS DX10 header is not supported"),
    (dds_file(4, 4, fourcc(b"DX10"), bytes(64), dx10=(28, 3, 0, 4, 0)),
     "DDS texture arrays (4 elements) are not supported"),
    (dds_file(4, 4, fourcc(b"DXT1"), bytes(100), caps2=0x200 | 0x400 | 0x800),
     "the DDS cube map has 2 of its 6 faces (+X -X); partial cube maps are not supported"),
    (dds_file(4, 4, fourcc(b"DXT1"), bytes(100), mips=5),
     "DDS header says 5 mip levels, but a 4x4 texture has at most 3"),
    (dds_file(0, 4, fourcc(b"DXT1"), bytes(100)), "DDS header says the image is 0x4"),
])
def test_broken_files_say_what_is_wrong(blob, message):
    with pytest.raises(TextureError) as e:
        dds.decode_dds(blob)
    assert str(e.value) == message


def test_writer_refuses_float_texels():
    with pytest.raises(ValueError):
        dds.encode_dds(TextureData("2d", [np.zeros((1, 1, 4), np.float32)]))


# --------------------------------------------------------------------------- image files


@pytest.mark.parametrize("ext", ["png", "tga", "bmp"])
def test_lossless_images_keep_their_texels_top_row_first(tmp_path, ext):
    img = rgba(5, 7, 9)
    if ext == "bmp":
        img[..., 3] = 255
    Image.fromarray(img[..., :3] if ext == "bmp" else img).save(tmp_path / f"i.{ext}")
    data = images.load(tmp_path / f"i.{ext}", "2d")
    assert data.kind == "2d" and data.dtype == np.uint8
    assert np.array_equal(data.levels[0], img)


def test_jpeg_within_tolerance(tmp_path):
    y, x = np.mgrid[0:16, 0:16]
    img = np.stack([x * 16, y * 16, 255 - x * 8], -1).astype(np.uint8)
    Image.fromarray(img, "RGB").save(tmp_path / "g.jpg", quality=95)
    got = images.load(tmp_path / "g.jpg").levels[0]
    assert np.abs(got[..., :3].astype(int) - img).max() <= 12 and (got[..., 3] == 255).all()


def test_sixteen_bit_grey_png_becomes_float(tmp_path):
    grey = np.array([[0, 65535], [32768, 1000]], np.uint16)
    Image.fromarray(grey).save(tmp_path / "g16.png")  # mode I;16
    got = images.load(tmp_path / "g16.png").levels[0]
    assert got.dtype == np.float32 and np.allclose(got[..., 0], grey / 65535) and (got[..., 3] == 1).all()


def test_resolve_path_reads_windows_spellings(tmp_path):
    (tmp_path / "Media" / "Textures").mkdir(parents=True)
    (tmp_path / "Media" / "Textures" / "Wood.PNG").write_bytes(b"x")
    assert images.resolve_path(tmp_path, "media\\textures\\wood.png") == tmp_path / "Media" / "Textures" / "Wood.PNG"
    assert images.resolve_path(tmp_path, "./Media/none.png") == tmp_path / "Media" / "none.png"


def test_six_images_make_a_cube_map(tmp_path):
    faces = [np.full((2, 2, 4), (40 * f, 255 - 40 * f, f, 255), np.uint8) for f in range(6)]
    for name, face in zip(images.cube_face_names("sky.png"), faces):
        Image.fromarray(face, "RGBA").save(tmp_path / name)
    Image.fromarray(faces[0], "RGBA").save(tmp_path / "sky.png")  # a 2D image of that name is not a cube
    data = images.load_texture("sky.png", "cube", lambda n: images.resolve_path(tmp_path, n))
    assert data.kind == "cube" and all(np.array_equal(a, b) for a, b in zip(data.levels[0], faces))
    assert images.cube_face_names("env\\sky.png")[5] == "env\\sky_negz.png"


def test_missing_files_and_faces_are_named(tmp_path):
    resolve = lambda n: images.resolve_path(tmp_path, n)  # noqa: E731
    with pytest.raises(TextureError, match=r"^file not found; no face images sky_posx.png ... sky_negz.png either$"):
        images.load_texture("sky.png", "cube", resolve)
    Image.fromarray(np.zeros((2, 2, 3), np.uint8)).save(tmp_path / "sky_posx.png")
    with pytest.raises(TextureError, match="face images missing: sky_negx.png, sky_posy.png"):
        images.load_texture("sky.png", "cube", resolve)
    Image.fromarray(np.zeros((2, 2, 3), np.uint8)).save(tmp_path / "flat.png")
    with pytest.raises(TextureError, match="^it is a 2D texture, not a volume texture$"):
        images.load_texture("flat.png", "3d", resolve)
    (tmp_path / "notes.txt").write_text("not an image")
    with pytest.raises(TextureError, match="not an image format"):
        images.load(tmp_path / "notes.txt")


# --------------------------------------------------------------------------- sampler states (no GL)


def state(name, value, text=None):
    return {"name": name, "index": None, "value": value, "text": text or str(value)}


def test_direct3d_defaults_differ_by_api():
    d3d9 = dict(samplers.gl_sampler_parameters([], dx10=False))
    d3d10 = dict(samplers.gl_sampler_parameters([], dx10=True))
    assert (d3d9[samplers.GL_TEXTURE_MIN_FILTER], d3d9[samplers.GL_TEXTURE_MAG_FILTER]) == \
        (samplers.GL_NEAREST, samplers.GL_NEAREST)
    assert d3d9[samplers.GL_TEXTURE_WRAP_S] == samplers.GL_REPEAT
    assert d3d10[samplers.GL_TEXTURE_MIN_FILTER] == samplers.GL_LINEAR_MIPMAP_LINEAR
    assert d3d10[samplers.GL_TEXTURE_WRAP_T] == samplers.GL_CLAMP_TO_EDGE
    shadow9 = dict(samplers.gl_sampler_parameters([], dx10=False, shadow=True))
    assert shadow9[samplers.GL_TEXTURE_COMPARE_FUNC] == 0x203  # LEQUAL: FX Composer's shadow maps
    aniso = dict(samplers.gl_sampler_parameters([state("Filter", 0x55)], dx10=True))
    assert aniso[samplers.GL_TEXTURE_MAX_ANISOTROPY] == 16.0


def test_states_that_cannot_be_honoured_are_named():
    states = [state("Texture", {"ref": "T"}, "<T>"), state("SRGBTexture", True, "TRUE"),
              state("SRGBTexture", False, "FALSE"), state("MinFilter", 7, "GaussianQuad"),
              state("MipMapLodBias", {"ref": "bias"}, "<bias>"), state("ElementIndex", 2), state("MagFilter", 2)]
    assert samplers.unhonoured_states(states) == [
        "SRGBTexture = TRUE is not honoured", "MinFilter = GaussianQuad is drawn as Linear",
        "MipMapLodBias = <bias> refers to a parameter; Direct3D's default is used", "ElementIndex = 2 is not honoured"]


# --------------------------------------------------------------------------- through GL


@pytest.fixture
def ctx():
    from gpu import context

    return context()


VS = """
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; };
V VS(float4 p : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = p; o.uv = uv; return o; }
"""
TECHNIQUE = "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }"
TECHNIQUE10 = """
struct V10 { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
V10 VS10(float4 p : POSITION, float2 uv : TEXCOORD0) { V10 o; o.pos = p; o.uv = uv; return o; }
technique10 T
{ pass P { SetVertexShader(CompileShader(vs_4_0, VS10())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
"""
SAMPLE_2D = """
texture Tex < string ResourceName = "NAME"; >;
sampler2D S = sampler_state { Texture = <Tex>; STATES };
float2 Scale = {1, 1};
float2 Offset = {0, 0};
float Lod = 0;
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2Dlod(S, float4(uv * Scale + Offset, 0, Lod)); }
"""


class Drawn:
    """An effect compiled by fxc, its textures from a TextureStore, drawn on the full-screen quad."""

    def __init__(self, ctx, path: Path):
        self.ctx, self.warnings = ctx, []
        self.result = compile_file(str(path), "glsl330")
        assert self.result.ok, [d.message for d in self.result.diags]
        self.store = TextureStore(ctx, self.result.effect, path.parent, self.warnings.append)
        self.info = self.result.reflection()["techniques"][0]["passes"][0]

    def draw(self, size=(1, 1), **uniforms) -> np.ndarray:
        from gpu import link

        cp, ctx = self.result.passes[0], self.ctx
        prog = link(cp.sources["vs"], cp.sources["ps"])
        for u in self.info["uniforms"]:  # the parameters' initial values, or the test's
            value = uniforms.get(u["parameter"], u["default"])
            if u["glsl"] in prog and value is not None:
                prog[u["glsl"]].value = tuple(value) if isinstance(value, list) else value
        for unit, s in enumerate(self.info["samplers"]):
            self.store.texture(s["texture"], s["glsl_type"]).use(unit)
            self.store.sampler(s).use(unit)
            prog[s["glsl"]].value = unit
        quad = fullscreen_quad()
        bufs = [ctx.buffer(quad.streams[a["semantic"]].astype("f4").tobytes()) for a in self.info["vertex_inputs"]]
        vao = ctx.vertex_array(prog, [(b, f"{quad.streams[a['semantic']].shape[1]}f", a["attribute"])
                                      for b, a in zip(bufs, self.info["vertex_inputs"]) if a["attribute"] in prog])
        target = ctx.texture(size, 4, dtype="f4")
        fbo = ctx.framebuffer([target])
        fbo.use()
        vao.render(5)
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(size[1], size[0], 4).copy()
        for unit in range(len(self.info["samplers"])):
            ctx.clear_samplers(unit, unit + 1)
        for obj in (vao, fbo, target, prog, *bufs):
            obj.release()
        return out

    def release(self):
        self.store.release()


def effect(tmp_path, body: str, **replace) -> Path:
    for k, v in replace.items():
        body = body.replace(k, v)
    path = tmp_path / "t.fx"
    path.write_text(body + (TECHNIQUE10 if "SV_Target" in body else VS + TECHNIQUE))
    return path


GRID = np.array([[[60 * x, 60 * y, 100, 255] for x in range(4)] for y in range(4)], np.uint8)  # row 0 = top


def grid_png(tmp_path) -> str:
    Image.fromarray(GRID, "RGBA").save(tmp_path / "grid.png")
    return "grid.png"


def test_top_left_texel_is_read_at_uv_zero(tmp_path, ctx):
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME=grid_png(tmp_path), STATES=""))
    try:
        assert np.allclose(fx.draw(Scale=(0.0, 0.0), Offset=(0.01, 0.01))[0, 0], GRID[0, 0] / 255)
        assert np.allclose(fx.draw(Scale=(0.0, 0.0), Offset=(0.99, 0.01))[0, 0], GRID[0, 3] / 255)
        assert np.allclose(fx.draw(Scale=(0.0, 0.0), Offset=(0.01, 0.99))[0, 0], GRID[3, 0] / 255)
        img = fx.draw(size=(4, 4))  # the whole texture: the image as stored, row 0 at the top
        assert np.allclose(img, GRID / 255)
    finally:
        fx.release()


def address(i: np.ndarray, n: int, mode: str) -> np.ndarray:
    """Direct3D's texture addressing of texel index i (None: the border colour)."""
    if mode == "wrap":
        return i % n
    if mode == "mirror":
        k = i % (2 * n)
        return np.where(k < n, k, 2 * n - 1 - k)
    if mode == "clamp":
        return np.clip(i, 0, n - 1)
    if mode == "mirroronce":
        return np.clip(np.where(i < 0, -i - 1, i), 0, n - 1)
    return np.where((i < 0) | (i >= n), -1, i)  # border


def texel(img: np.ndarray, iy, ix, mode, border) -> np.ndarray:
    n = img.shape[0]
    ax, ay = address(ix, n, mode), address(iy, n, mode)
    out = img[np.clip(ay, 0, n - 1)[:, None], np.clip(ax, 0, n - 1)[None, :]] / 255
    outside = (ay[:, None] < 0) | (ax[None, :] < 0)
    out[outside] = border
    return out


def expected_sample(img, size, scale, offset, mode, linear, border=(0, 0, 0, 0)):
    """What Direct3D samples at every pixel centre of the quad: point or bilinear filtering."""
    n = img.shape[0]
    u = ((np.arange(size) + 0.5) / size) * scale + offset
    if not linear:
        i = np.floor(u * n).astype(int)
        return texel(img, i, i, mode, border)
    a = u * n - 0.5
    i0 = np.floor(a).astype(int)
    f = a - i0
    out = 0
    for dy, wy in ((0, 1 - f), (1, f)):
        for dx, wx in ((0, 1 - f), (1, f)):
            out = out + texel(img, i0 + dy, i0 + dx, mode, border) * (wy[:, None] * wx[None, :])[..., None]
    return out


MODES = {"wrap": ("Wrap", "WRAP"), "mirror": ("Mirror", "MIRROR"), "clamp": ("Clamp", "CLAMP"),
         "border": ("Border", "BORDER"), "mirroronce": ("MirrorOnce", "MIRROR_ONCE")}


@pytest.mark.parametrize("linear", [False, True], ids=["point", "linear"])
@pytest.mark.parametrize("mode", list(MODES))
def test_d3d9_address_modes_and_mag_filters(tmp_path, ctx, mode, linear):
    f = "Linear" if linear else "Point"
    states = f"MinFilter = {f}; MagFilter = {f}; AddressU = {MODES[mode][0]}; AddressV = {MODES[mode][0]}; " \
             "BorderColor = 0x80FF0000;"
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME=grid_png(tmp_path), STATES=states))
    try:
        got = fx.draw(size=(24, 24), Scale=(3.0, 3.0), Offset=(-1.0, -1.0))
    finally:
        fx.release()
    want = expected_sample(GRID, 24, 3.0, -1.0, mode, linear, border=(1, 0, 0, 128 / 255))
    assert np.abs(got - want).max() < 0.02, mode
    assert not fx.warnings


SAMPLE_DX10 = """
texture2D Tex < string ResourceName = "NAME"; >;
SamplerState S { STATES };
float2 Scale = {1, 1};
float2 Offset = {0, 0};
float Lod = 0;
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return Tex.SampleLevel(S, uv * Scale + Offset, Lod); }
"""


@pytest.mark.parametrize("mode", list(MODES))
def test_d3d10_address_modes_and_border_colour(tmp_path, ctx, mode):
    states = f"Filter = MIN_MAG_MIP_POINT; AddressU = {MODES[mode][1]}; AddressV = {MODES[mode][1]}; " \
             "BorderColor = float4(0, 1, 0, 0.25);"
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_DX10, NAME=grid_png(tmp_path), STATES=states))
    try:
        got = fx.draw(size=(24, 24), Scale=(3.0, 3.0), Offset=(-1.0, -1.0))
    finally:
        fx.release()
    assert np.abs(got - expected_sample(GRID, 24, 3.0, -1.0, mode, False, border=(0, 1, 0, 0.25))).max() < 0.02


def test_default_states_wrap_and_point_sample(tmp_path, ctx):
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME=grid_png(tmp_path), STATES=""))
    try:
        got = fx.draw(size=(24, 24), Scale=(3.0, 3.0), Offset=(-1.0, -1.0))
    finally:
        fx.release()
    assert np.abs(got - expected_sample(GRID, 24, 3.0, -1.0, "wrap", False)).max() < 0.02


def test_min_filter_applies_when_minifying(tmp_path, ctx):
    for f, linear in (("Point", False), ("Linear", True)):
        fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME=grid_png(tmp_path),
                               STATES=f"MinFilter = {f}; MagFilter = Point; MipFilter = None; "
                                      "AddressU = Clamp; AddressV = Clamp;"))
        try:
            got = fx.draw(size=(8, 8), Lod=2.0)  # minified; without a mip filter level 0 is read
        finally:
            fx.release()
        assert np.abs(got - expected_sample(GRID, 8, 1.0, 0.0, "clamp", linear)).max() < 0.02, f


MIPS = [np.full((4, 4, 4), (255, 0, 0, 255), np.uint8), np.full((2, 2, 4), (0, 0, 255, 255), np.uint8),
        np.full((1, 1, 4), (0, 255, 0, 255), np.uint8)]


@pytest.mark.parametrize("states,lod,want", [
    ("MinFilter = Point; MipFilter = None;", 1.0, (1, 0, 0, 1)),           # no mipmapping: level 0
    ("MinFilter = Point; MipFilter = Point;", 0.75, (0, 0, 1, 1)),         # nearest level
    ("MinFilter = Point; MipFilter = Linear;", 0.25, (0.75, 0, 0.25, 1)),  # blend of levels 0 and 1
    ("MinFilter = Point; MipFilter = Linear;", 1.5, (0, 0.5, 0.5, 1)),     # levels 1 and 2
    ("MinFilter = Point; MipFilter = Point; MipMapLodBias = 1.0;", 0.0, (0, 0, 1, 1)),
    ("MinFilter = Point; MipFilter = Point; MaxMipLevel = 2;", 0.0, (0, 1, 0, 1)),
])
def test_mip_filters_read_the_file_s_mip_chain(tmp_path, ctx, states, lod, want):
    dds.write_dds(tmp_path / "mips.dds", TextureData("2d", MIPS))
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME="mips.dds", STATES=states))
    try:
        got = fx.draw(Lod=lod)[0, 0]
    finally:
        fx.release()
    assert np.allclose(got, want, atol=0.02), (states, got)


def test_d3d10_filter_blends_mips(tmp_path, ctx):
    dds.write_dds(tmp_path / "mips.dds", TextureData("2d", MIPS))
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_DX10, NAME="mips.dds", STATES="Filter = MIN_MAG_MIP_LINEAR;"))
    try:
        assert np.allclose(fx.draw(Lod=0.5)[0, 0], (0.5, 0, 0.5, 1), atol=0.02)
    finally:
        fx.release()


def test_a_file_without_mips_gets_a_generated_chain(tmp_path, ctx):
    Image.fromarray(np.tile(np.array([[[255, 255, 255, 255], [0, 0, 0, 255]]], np.uint8), (2, 1, 1)), "RGBA") \
        .save(tmp_path / "stripes.png")  # 2x2: white / black columns; level 1 is their average
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME="stripes.png", STATES="MipFilter = Point;"))
    try:
        assert np.allclose(fx.draw(Lod=1.0)[0, 0], (0.5, 0.5, 0.5, 1), atol=0.02)
    finally:
        fx.release()


# Direct3D's cube faces (+X -X +Y -Y +Z -Z): the axis a face looks along, and the directions of
# its texel columns (left to right) and rows (top to bottom) as seen from the cube's centre
D3D_CUBE_FACES = [((1, 0, 0), (0, 0, -1), (0, -1, 0)), ((-1, 0, 0), (0, 0, 1), (0, -1, 0)),
                  ((0, 1, 0), (1, 0, 0), (0, 0, 1)), ((0, -1, 0), (1, 0, 0), (0, 0, -1)),
                  ((0, 0, 1), (1, 0, 0), (0, -1, 0)), ((0, 0, -1), (-1, 0, 0), (0, -1, 0))]
SAMPLE_CUBE = """
texture Env < string ResourceName = "NAME"; string ResourceType = "CUBE"; >;
samplerCUBE S = sampler_state { Texture = <Env>; };
float3 Dir = {1, 0, 0};
float4 PS(float2 uv : TEXCOORD0) : COLOR { return texCUBElod(S, float4(Dir, 0)); }
"""


def cube_faces():
    """2x2 faces whose texels say (face, column, row)."""
    return [np.array([[[40 * f, 100 * x, 100 * y, 255] for x in range(2)] for y in range(2)], np.uint8)
            for f in range(6)]


def check_cube(fx, faces):
    for f, (axis, right, down) in enumerate(D3D_CUBE_FACES):
        for y in range(2):
            for x in range(2):
                d = np.array(axis) + (x - 0.5) * np.array(right) + (y - 0.5) * np.array(down)
                got = fx.draw(Dir=tuple(float(c) for c in d))[0, 0]
                assert np.allclose(got, faces[f][y, x] / 255, atol=0.01), (f, x, y, got)


def test_cube_map_faces_are_read_along_direct3d_s_axes(tmp_path, ctx):
    faces = cube_faces()
    dds.write_dds(tmp_path / "env.dds", TextureData("cube", [faces]))
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_CUBE, NAME="env.dds"))
    try:
        check_cube(fx, faces)
        assert not fx.warnings
    finally:
        fx.release()


def test_cube_map_from_six_images(tmp_path, ctx):
    faces = cube_faces()
    for name, face in zip(images.cube_face_names("sky.png"), faces):
        Image.fromarray(face, "RGBA").save(tmp_path / name)
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_CUBE, NAME="sky.png"))
    try:
        check_cube(fx, faces)
    finally:
        fx.release()


SAMPLE_3D = """
texture Vol < string ResourceName = "NAME"; string ResourceType = "VOLUME"; >;
sampler3D S = sampler_state { Texture = <Vol>; };
float3 At = {0, 0, 0};
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex3Dlod(S, float4(At, 0)); }
"""


def test_volume_slices(tmp_path, ctx):
    z, y, x = np.mgrid[0:4, 0:2, 0:2]
    vol = np.stack([60 * z, 200 * x, 200 * y, np.full(x.shape, 255)], -1).astype(np.uint8)
    dds.write_dds(tmp_path / "vol.dds", TextureData("3d", [vol]))
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_3D, NAME="vol.dds"))
    try:
        for z in range(4):
            for y in range(2):
                for x in range(2):
                    got = fx.draw(At=((x + 0.5) / 2, (y + 0.5) / 2, (z + 0.5) / 4))[0, 0]
                    assert np.allclose(got, vol[z, y, x] / 255, atol=0.01), (x, y, z)
    finally:
        fx.release()


STAND_IN_COLOURS = np.array([[1, 0, 1, 1], [0, 0, 0, 1]])


def stand_in_only(img: np.ndarray) -> bool:
    px = img.reshape(-1, 4)
    return bool(np.all(np.min(np.abs(px[:, None, :] - STAND_IN_COLOURS[None]).max(-1), 1) < 0.01))


@pytest.mark.parametrize("body,name,warning", [
    (SAMPLE_2D, "textures/missing.dds",
     "texture 'Tex': cannot load 'textures/missing.dds' (file not found); using a stand-in"),
    (SAMPLE_2D, "broken.dds",
     "texture 'Tex': cannot load 'broken.dds' (not a DDS file (it does not start with 'DDS '))"),
    (SAMPLE_CUBE, "flat.dds", "texture 'Env': cannot load 'flat.dds' (it is a 2D texture, not a cube map"),
    (SAMPLE_3D, "flat.dds", "texture 'Vol': cannot load 'flat.dds' (it is a 2D texture, not a volume texture)"),
])
def test_stand_ins_are_magenta_and_black(tmp_path, ctx, body, name, warning):
    (tmp_path / "broken.dds").write_bytes(b"junk" * 40)
    dds.write_dds(tmp_path / "flat.dds", TextureData("2d", [np.zeros((2, 2, 4), np.uint8)]))
    fx = Drawn(ctx, effect(tmp_path, body, NAME=name, STATES=""))
    try:
        if body is SAMPLE_2D:
            img = fx.draw(size=(16, 16))
        elif body is SAMPLE_CUBE:
            img = np.stack([fx.draw(Dir=axis)[0, 0] for axis, _, _ in D3D_CUBE_FACES])
        else:
            img = np.stack([fx.draw(At=(0.1, 0.1, z))[0, 0] for z in (0.1, 0.4, 0.9)])
    finally:
        fx.release()
    assert stand_in_only(img)
    if body is SAMPLE_2D:  # a checkerboard, not a flat colour
        assert {tuple(p) for p in np.round(img.reshape(-1, 4))} == {(1, 0, 1, 1), (0, 0, 0, 1)}
    assert len(fx.warnings) == 1 and fx.warnings[0].startswith(warning), fx.warnings


def test_declared_kind_that_the_sampler_cannot_read(tmp_path, ctx):
    body = SAMPLE_2D.replace('"NAME";', '"grid.png"; string Type = "Volume";')
    grid_png(tmp_path)
    fx = Drawn(ctx, effect(tmp_path, body, STATES=""))
    try:
        assert stand_in_only(fx.draw(size=(8, 8)))
    finally:
        fx.release()
    assert fx.warnings == ["texture 'Tex' is declared VOLUME but sampled as 2D; using a stand-in"]


def test_release_frees_every_gl_object(tmp_path, ctx):
    from gpu import gl

    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME=grid_png(tmp_path), STATES=""))
    fx.draw()
    s = fx.info["samplers"][0]
    tex, sampler = fx.store.texture(s["texture"], s["glsl_type"]), fx.store.sampler(s)
    stand_in = fx.store.stand_in("cube")
    names = (tex.glo, stand_in.glo)
    fx.release()
    GL = gl()
    assert not any(GL.glIsTexture(n) for n in names) and not GL.glIsSampler(sampler._glo)


# --------------------------------------------------------------------------- procedural fills

FILL = """
float Gain = 2.0;
float4 fill2d(float2 p : POSITION, float2 s : PSIZE) : COLOR { return float4(p * Gain, s.x, s.y); }
float4 fill3d(float3 p : POSITION, float3 s : PSIZE) : COLOR { return float4(p, s.z); }
float4 fillcube(float3 d : POSITION) : COLOR { return float4(d, 1); }
float4 fillbyte(float2 p : POSITION) : COLOR { return float4(p, 0.5, 1); }
texture Tex2 < string function = "fill2d"; int width = 8; int height = 4; string Format = "A32B32G32R32F"; >;
texture TexV < string function = "fill3d"; float3 Dimensions = {4, 2, 8}; string TextureType = "3D";
               string Format = "A16B16G16R16F"; int MipLevels = 1; >;
texture TexC < string function = "fillcube"; int width = 2; string ResourceType = "CUBE";
               string Format = "A32B32G32R32F"; >;
texture TexB < string function = "fillbyte"; int width = 4; int height = 4; >;
sampler2D S2 = sampler_state { Texture = <Tex2>; };
sampler3D SV = sampler_state { Texture = <TexV>; };
samplerCUBE SC = sampler_state { Texture = <TexC>; };
sampler2D SB = sampler_state { Texture = <TexB>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR
{ return tex2D(S2, uv) + tex3D(SV, float3(uv, 0.5)) + texCUBE(SC, float3(1, uv)) + tex2D(SB, uv); }
"""


def gl_level(tex, level: int, shape, target=0x0DE1) -> np.ndarray:
    """A mip level as GL holds it (moderngl reads only the levels it made)."""
    from gpu import gl

    GL = gl()
    GL.glBindTexture(target, tex.glo)
    data = GL.glGetTexImage(target, level, GL.GL_RGBA, GL.GL_FLOAT)
    GL.glBindTexture(target, 0)
    return np.frombuffer(np.asarray(data).tobytes(), "f4").reshape(shape)


def fill_store(tmp_path, ctx):
    path = effect(tmp_path, FILL)
    result = compile_file(str(path), "glsl330")
    assert result.ok, [d.message for d in result.diags]
    warnings = []
    return TextureStore(ctx, result.effect, tmp_path, warnings.append), warnings


def test_fill_2d_texel_centres_and_texel_size_per_level(tmp_path, ctx):
    store, warnings = fill_store(tmp_path, ctx)
    try:
        tex = store.texture("Tex2", "sampler2D")
        assert tex.size == (8, 4) and tex.dtype == "f4" and not warnings
        level0 = np.frombuffer(tex.read(), "f4").reshape(4, 8, 4)
        y, x = np.mgrid[0:4, 0:8]
        want = np.stack([(x + 0.5) / 8 * 2, (y + 0.5) / 4 * 2, np.full(x.shape, 1 / 8), np.full(x.shape, 1 / 4)], -1)
        assert np.allclose(level0, want)
        level1 = gl_level(tex, 1, (2, 4, 4))
        assert np.allclose(level1[0, 0], (0.125 * 2, 0.25 * 2, 1 / 4, 1 / 2))  # the level's own texel size
        level3 = gl_level(tex, 3, (1, 1, 4))
        assert np.allclose(level3[0, 0], (1, 1, 1, 1))
    finally:
        store.release()


def test_fill_volume_slices(tmp_path, ctx):
    from gpu import gl

    store, warnings = fill_store(tmp_path, ctx)
    try:
        tex = store.texture("TexV", "sampler3D")
        assert tex.size == (4, 2, 8) and not warnings
        got = np.frombuffer(tex.read(), "f4").reshape(8, 2, 4, 4)
        z, y, x = np.mgrid[0:8, 0:2, 0:4]
        assert np.allclose(got, np.stack([(x + 0.5) / 4, (y + 0.5) / 2, (z + 0.5) / 8, np.full(x.shape, 1 / 8.0)], -1))
        GL = gl()
        GL.glBindTexture(GL.GL_TEXTURE_3D, tex.glo)
        assert GL.glGetTexParameteriv(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAX_LEVEL) == 0  # MipLevels = 1
        GL.glBindTexture(GL.GL_TEXTURE_3D, 0)
    finally:
        store.release()


def test_fill_cube_directions(tmp_path, ctx):
    store, warnings = fill_store(tmp_path, ctx)
    try:
        tex = store.texture("TexC", "samplerCube")
        for f, (axis, right, down) in enumerate(D3D_CUBE_FACES):
            got = np.frombuffer(tex.read(f), "f4").reshape(2, 2, 4)
            for y in range(2):
                for x in range(2):
                    d = np.array(axis) + (x - 0.5) * np.array(right) + (y - 0.5) * np.array(down)
                    assert np.allclose(got[y, x], (*d, 1)), (f, x, y)
        assert not warnings
    finally:
        store.release()


def test_fill_into_bytes_and_sampled_through_gl(tmp_path, ctx):
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D.replace('string ResourceName = "NAME";',
                                                       'string function = "fill"; int width = 4; int height = 4;')
                           + "float4 fill(float2 p : POSITION) : COLOR { return float4(p, 0.25, 1); }\n", STATES=""))
    try:
        img = fx.draw(size=(4, 4))
    finally:
        fx.release()
    y, x = np.mgrid[0:4, 0:4]
    want = np.stack([(x + 0.5) / 4, (y + 0.5) / 4, np.full(x.shape, 0.25), np.ones(x.shape)], -1)
    assert np.abs(img - np.round(want * 255) / 255).max() < 1e-3 and not fx.warnings


def test_fill_that_does_not_compile_is_a_stand_in(tmp_path, ctx):
    body = SAMPLE_2D.replace('string ResourceName = "NAME";', 'string function = "nowhere";')
    fx = Drawn(ctx, effect(tmp_path, body, STATES=""))
    try:
        assert stand_in_only(fx.draw(size=(4, 4)))
    finally:
        fx.release()
    assert fx.warnings == ["texture 'Tex': the fill function 'nowhere' cannot be compiled (texture fill function "
                           "'nowhere' is not defined in the effect); using a stand-in"]


def test_a_missing_file_falls_back_to_the_fill_function(tmp_path, ctx):
    body = SAMPLE_2D.replace('string ResourceName = "NAME";',
                             'string ResourceName = "gone.dds"; string function = "fill"; '
                             'int width = 2; int height = 2;')
    fx = Drawn(ctx, effect(tmp_path, body + "float4 fill(float2 p : POSITION) : COLOR { return 1; }\n", STATES=""))
    try:
        assert np.allclose(fx.draw(size=(2, 2)), 1)
    finally:
        fx.release()
    assert not fx.warnings


def perlin(p: np.ndarray) -> np.ndarray:
    """Ken Perlin's improved noise (2002) at points p (..., 3), after his reference code."""
    from fxc.backend.helpers import _PERLIN_PERMUTATION

    perm = np.array(_PERLIN_PERMUTATION * 2)
    cell = np.floor(p)
    i = cell.astype(int) & 255
    f = p - cell
    w = f * f * f * (f * (f * 6 - 15) + 10)

    def grad(h, d):
        h = h & 15
        u = np.where(h < 8, d[..., 0], d[..., 1])
        v = np.where(h < 4, d[..., 1], np.where((h == 12) | (h == 14), d[..., 0], d[..., 2]))
        return np.where(h & 1, -u, u) + np.where(h & 2, -v, v)

    a, b = perm[i[..., 0]] + i[..., 1], perm[i[..., 0] + 1] + i[..., 1]
    aa, ab, ba, bb = perm[a] + i[..., 2], perm[a + 1] + i[..., 2], perm[b] + i[..., 2], perm[b + 1] + i[..., 2]

    def corner(h, dx, dy, dz):
        return grad(perm[h], f - np.array([dx, dy, dz]))

    def lerp(t, lo, hi):
        return lo + t * (hi - lo)

    x00 = lerp(w[..., 0], corner(aa, 0, 0, 0), corner(ba, 1, 0, 0))
    x10 = lerp(w[..., 0], corner(ab, 0, 1, 0), corner(bb, 1, 1, 0))
    x01 = lerp(w[..., 0], corner(aa + 1, 0, 0, 1), corner(ba + 1, 1, 0, 1))
    x11 = lerp(w[..., 0], corner(ab + 1, 0, 1, 1), corner(bb + 1, 1, 1, 1))
    return lerp(w[..., 2], lerp(w[..., 1], x00, x10), lerp(w[..., 1], x01, x11))


NOISE = """
float4 noisy(float2 p : POSITION) : COLOR
{ return float4(noise(float3(p * 5 - 2, 0.3)), noise(p * 3), noise(p * 8 - 0.5), 1); }
texture Tex < string function = "noisy"; int width = 8; int height = 8; string Format = "R32F"; int MipLevels = 1; >;
sampler2D S = sampler_state { Texture = <Tex>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(S, uv); }
"""


def test_fill_functions_may_call_noise(tmp_path, ctx):
    path = effect(tmp_path, NOISE)
    result = compile_file(str(path), "glsl330")
    assert result.ok, [d.message for d in result.diags]
    warnings = []
    store = TextureStore(ctx, result.effect, tmp_path, warnings.append)
    try:
        got = np.frombuffer(store.texture("Tex", "sampler2D").read(), "f4").reshape(8, 8, 4)
    finally:
        store.release()
    assert not warnings
    y, x = np.mgrid[0:8, 0:8]
    p = np.stack([(x + 0.5) / 8, (y + 0.5) / 8], -1)
    zeros = np.zeros(p.shape[:2] + (1,))
    want_r = perlin(np.concatenate([p * 5 - 2, zeros + 0.3], -1))
    want_g = perlin(np.concatenate([p * 3, zeros], -1))
    assert np.abs(got[..., 0] - want_r).max() < 1e-4 and np.abs(got[..., 1] - want_g).max() < 1e-4
    assert np.ptp(want_r) > 0.3 and np.abs(got[..., :2]).max() <= 1
    assert np.abs(got[..., 2]).max() < 1e-6  # 0 at the lattice points


def test_noise_stays_out_of_pixel_shaders(tmp_path):
    path = effect(tmp_path, "float4 PS(float2 uv : TEXCOORD0) : COLOR { return noise(uv); }\n")
    result = compile_file(str(path), "glsl330")
    assert "'noise' is only available in texture fill shaders" in [d.message for d in result.diags][0]


def test_srgb_files_are_sampled_linear(tmp_path, ctx):
    (tmp_path / "s.dds").write_bytes(dds_file(1, 1, fourcc(b"DX10"), bytes([188, 0, 255, 128]), dx10=(29, 3, 0, 1, 0)))
    fx = Drawn(ctx, effect(tmp_path, SAMPLE_2D, NAME="s.dds", STATES=""))
    try:
        got = fx.draw()[0, 0]
    finally:
        fx.release()
    assert np.allclose(got, (((188 / 255 + 0.055) / 1.055) ** 2.4, 0, 1, 128 / 255), atol=1e-3)


def test_sampler_states_naming_parameters_use_their_initial_values(tmp_path, ctx):
    dds.write_dds(tmp_path / "mips.dds", TextureData("2d", MIPS))
    body = "float Bias = 1.0;\n" + SAMPLE_2D
    fx = Drawn(ctx, effect(tmp_path, body, NAME="mips.dds",
                           STATES="MipFilter = Point; MipMapLodBias = <Bias>; SRGBTexture = TRUE;"))
    try:
        assert np.allclose(fx.draw()[0, 0], (0, 0, 1, 1), atol=0.02)  # level 1
    finally:
        fx.release()
    assert fx.warnings == ["sampler 'S': MipMapLodBias = <Bias> uses the initial value of 'Bias'",
                           "sampler 'S': SRGBTexture = true is not honoured"]


def test_a_fill_mid_pass_leaves_the_pass_state_alone(tmp_path, ctx):
    from gpu import gl

    GL = gl()
    store, warnings = fill_store(tmp_path, ctx)
    target = ctx.texture((3, 5), 4)
    fbo = ctx.framebuffer([target])
    try:
        fbo.use()
        ctx.viewport = (1, 1, 2, 3)
        GL.glEnable(GL.GL_BLEND)
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glColorMaski(0, False, True, False, True)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        tex = store.texture("TexB", "sampler2D")  # drawn now, as a runner asks in the middle of a pass
        got = np.frombuffer(tex.read(), "u1").reshape(4, 4, 4)
        assert list(got[0, 0]) == [32, 32, 128, 255] and not warnings  # (0.125, 0.125, 0.5, 1)
        assert GL.glIsEnabled(GL.GL_BLEND) and GL.glIsEnabled(GL.GL_CULL_FACE)
        assert list(np.asarray(GL.glGetIntegerv(GL.GL_VIEWPORT)).ravel()) == [1, 1, 2, 3]
        assert [bool(m) for m in np.asarray(GL.glGetBooleani_v(GL.GL_COLOR_WRITEMASK, 0)).ravel()] == \
            [False, True, False, True]
        assert int(np.asarray(GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)).ravel()[0]) == fbo.glo
        assert int(np.asarray(GL.glGetIntegerv(GL.GL_POLYGON_MODE)).ravel()[0]) == GL.GL_LINE
    finally:
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glColorMaski(0, True, True, True, True)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        store.release()
        fbo.release()
        target.release()


# --------------------------------------------------------------------------- 1D textures as 2D, level counts

FILL_1D = """
float4 fill1d(float2 p : POSITION, float2 s : PSIZE) : COLOR { return float4(p.x, s.x, 0, 1); }
texture Tex1 < string function = "fill1d"; int width = 8; string Format = "A32B32G32R32F"; >;
sampler1D S1 = sampler_state { Texture = <Tex1>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex1D(S1, uv.x); }
"""


def test_a_1d_texture_as_2d_of_height_1_holds_the_1d_texels_and_levels(tmp_path, ctx):
    from fxc.runtime import glraw

    path = effect(tmp_path, FILL_1D)
    result = compile_file(str(path), "es300")
    assert result.ok, [d.message for d in result.diags]
    s = result.reflection()["techniques"][0]["passes"][0]["samplers"][0]
    assert (s["glsl_type"], s["texture_1d_as_2d"]) == ("sampler2D", True)
    warnings = []
    store = TextureStore(ctx, result.effect, tmp_path, warnings.append)
    try:
        flat = store.texture("Tex1", s["glsl_type"], s["texture_1d_as_2d"])
        row = store.texture("Tex1", "sampler1D")
        assert flat is not row and flat.size == (8, 1) and not warnings
        want = gl_level(row, 0, (8, 4), target=0x0DE0)
        np.testing.assert_allclose(want[:, 0], (np.arange(8) + 0.5) / 8, atol=1e-6)
        np.testing.assert_array_equal(np.frombuffer(flat.read(), "f4").reshape(8, 4), want)
        assert glraw.texture_levels(0, "2d", flat.glo) == glraw.texture_levels(0, "1d", row.glo) == 4
    finally:
        store.release()


def test_texture_levels_counts_the_levels_gl_holds(ctx):
    from fxc.runtime import glraw

    full = ctx.texture((8, 2), 4)
    full.build_mipmaps()
    one = ctx.texture((8, 2), 4)           # never mipmapped: one level, whatever MAX_LEVEL says
    capped = ctx.texture((16, 16), 4)
    capped.build_mipmaps(0, 2)             # levels 0..2 of 5
    try:
        assert [glraw.texture_levels(1, "2d", t.glo) for t in (full, one, capped)] == [4, 1, 3]
    finally:
        for t in (full, one, capped):
            t.release()
