"""DDS files (DirectDraw Surface), read into RGBA arrays with numpy, and a small RGBA8 writer.

Effects name `.dds` textures more than any other kind, and their formats are Direct3D's, so the
reader is written against the DDS layout itself: the 124-byte DDS_HEADER and its pixel format
(bit masks, a FourCC, or a D3DFORMAT number standing in the FourCC), the DX10 extension header
(a DXGI format), mip chains, cube maps (all six faces, +X -X +Y -Y +Z -Z, each with its mips)
and volume textures.  Block-compressed formats (BC1/DXT1 with its 1-bit alpha, BC2/DXT3,
BC3/DXT5, BC4/ATI1, BC5/ATI2) are decoded on the CPU, block by block in vectorised numpy.

Every texel ends up RGBA, rows top row first (Direct3D's texture coordinate (0, 0) is the
top-left texel).  Channels a format lacks read as Direct3D reads them: D3D9 formats give 1 for a
missing colour channel (A8 gives colour 0), DXGI formats 0; a missing alpha is 1.  8-bit formats
stay uint8, everything wider (16-bit unorm, 10-bit, half and single floats) becomes float32.
"""

from __future__ import annotations

import struct
from pathlib import Path

from ..dataclass_cache import dataclass

import numpy as np


class TextureError(Exception):
    """A texture file cannot be used; the message says what is wrong with it."""


@dataclass
class TextureData:
    """Decoded texels: per mip level an HxWx4 array (2d), six of them (cube, +X -X +Y -Y +Z -Z),
    or a DxHxWx4 array (3d); all levels share one dtype (uint8 or float32)."""

    kind: str                 # "2d" | "cube" | "3d"
    levels: list
    srgb: bool = False        # the texels are sRGB-encoded (a DXGI *_SRGB format)

    @property
    def dtype(self) -> np.dtype:
        first = self.levels[0][0] if self.kind == "cube" else self.levels[0]
        return first.dtype

    @property
    def size(self) -> tuple[int, ...]:
        """(width, height) of level 0; (width, height, depth) for 3d."""
        first = self.levels[0][0] if self.kind == "cube" else self.levels[0]
        return tuple(first.shape[2::-1]) if self.kind == "3d" else (first.shape[1], first.shape[0])


# --------------------------------------------------------------------------- formats


@dataclass(frozen=True)
class Format:
    """How the bytes of one surface become RGBA texels.

    layout  "chan": an array of `scalar` (u1 u2 f2 f4) per channel, channels named by `channels`
            (R G B A, L = luminance, X = unused), `masks` those of the D3D9 pixel format that
            names it; "mask": `bits`-bit texels with R G B A `masks` (a mask of 0 is a missing
            channel; `channels` "L" makes R the luminance); "bc1" ... "bc5": 4x4 blocks."""

    name: str
    layout: str
    bits: int                 # per texel ("chan", "mask") or per 4x4 block (bc)
    channels: str = ""
    scalar: str = ""
    masks: tuple[int, int, int, int] = (0, 0, 0, 0)
    dxgi: bool = False        # missing colour channels read 0 (DXGI), not 1 (D3D9)
    srgb: bool = False

    def surface_bytes(self, w: int, h: int) -> int:
        if self.layout.startswith("bc"):
            return -(-w // 4) * -(-h // 4) * self.bits // 8
        return w * h * self.bits // 8


def _chan(name, channels, scalar, dxgi=False, srgb=False, masks=(0, 0, 0, 0)) -> Format:
    return Format(name, "chan", len(channels) * np.dtype(scalar).itemsize * 8, channels, scalar, masks, dxgi, srgb)


def _mask(name, bits, r, g, b, a, dxgi=False, lum=False) -> Format:
    return Format(name, "mask", bits, "L" if lum else "", masks=(r, g, b, a), dxgi=dxgi)


def _bc(name, n, dxgi=True, srgb=False) -> Format:
    return Format(name, f"bc{n}", 64 if n in (1, 4) else 128, dxgi=dxgi, srgb=srgb)


FORMATS = {f.name: f for f in (
    # D3D9 (D3DFORMAT) names; the masks are those the DDS pixel format carries for them
    _mask("R8G8B8", 24, 0xFF0000, 0xFF00, 0xFF, 0),
    _chan("A8R8G8B8", "BGRA", "u1", masks=(0xFF0000, 0xFF00, 0xFF, 0xFF000000)),
    _chan("X8R8G8B8", "BGRX", "u1", masks=(0xFF0000, 0xFF00, 0xFF, 0)),
    _chan("A8B8G8R8", "RGBA", "u1", masks=(0xFF, 0xFF00, 0xFF0000, 0xFF000000)),
    _chan("X8B8G8R8", "RGBX", "u1", masks=(0xFF, 0xFF00, 0xFF0000, 0)),
    _mask("R5G6B5", 16, 0xF800, 0x7E0, 0x1F, 0),
    _mask("X1R5G5B5", 16, 0x7C00, 0x3E0, 0x1F, 0),
    _mask("A1R5G5B5", 16, 0x7C00, 0x3E0, 0x1F, 0x8000),
    _mask("A4R4G4B4", 16, 0xF00, 0xF0, 0xF, 0xF000),
    _mask("X4R4G4B4", 16, 0xF00, 0xF0, 0xF, 0),
    _mask("A2B10G10R10", 32, 0x3FF, 0xFFC00, 0x3FF00000, 0xC0000000),
    _mask("A2R10G10B10", 32, 0x3FF00000, 0xFFC00, 0x3FF, 0xC0000000),
    _chan("G16R16", "RG", "<u2", masks=(0xFFFF, 0xFFFF0000, 0, 0)),
    _chan("A16B16G16R16", "RGBA", "<u2"),
    _chan("L8", "L", "u1", masks=(0xFF, 0, 0, 0)),
    _chan("A8", "A", "u1", masks=(0, 0, 0, 0xFF)),
    _chan("A8L8", "LA", "u1", masks=(0xFF, 0, 0, 0xFF00)),
    _mask("A4L4", 8, 0xF, 0, 0, 0xF0, lum=True),
    _chan("L16", "L", "<u2", masks=(0xFFFF, 0, 0, 0)),
    _chan("R16F", "R", "<f2"),
    _chan("G16R16F", "RG", "<f2"),
    _chan("A16B16G16R16F", "RGBA", "<f2"),
    _chan("R32F", "R", "<f4"),
    _chan("G32R32F", "RG", "<f4"),
    _chan("A32B32G32R32F", "RGBA", "<f4"),
    _bc("DXT1", 1, dxgi=False), _bc("DXT2", 2, dxgi=False), _bc("DXT3", 2, dxgi=False),
    _bc("DXT4", 3, dxgi=False), _bc("DXT5", 3, dxgi=False),
    _bc("ATI1", 4), _bc("ATI2", 5),   # DX10-era formats under FourCCs: DXGI's missing channels
    # DXGI names (the DX10 header)
    _chan("R32G32B32A32_FLOAT", "RGBA", "<f4", True),
    _chan("R32G32B32_FLOAT", "RGB", "<f4", True),
    _chan("R16G16B16A16_FLOAT", "RGBA", "<f2", True),
    _chan("R16G16B16A16_UNORM", "RGBA", "<u2", True),
    _chan("R32G32_FLOAT", "RG", "<f4", True),
    _mask("R10G10B10A2_UNORM", 32, 0x3FF, 0xFFC00, 0x3FF00000, 0xC0000000, dxgi=True),
    _chan("R8G8B8A8_UNORM", "RGBA", "u1", True),
    _chan("R8G8B8A8_UNORM_SRGB", "RGBA", "u1", True, True),
    _chan("R16G16_FLOAT", "RG", "<f2", True),
    _chan("R16G16_UNORM", "RG", "<u2", True),
    _chan("R32_FLOAT", "R", "<f4", True),
    _chan("R8G8_UNORM", "RG", "u1", True),
    _chan("R16_FLOAT", "R", "<f2", True),
    _chan("R16_UNORM", "R", "<u2", True),
    _chan("R8_UNORM", "R", "u1", True),
    _chan("A8_UNORM", "A", "u1", True),
    _bc("BC1_UNORM", 1), _bc("BC1_UNORM_SRGB", 1, srgb=True),
    _bc("BC2_UNORM", 2), _bc("BC2_UNORM_SRGB", 2, srgb=True),
    _bc("BC3_UNORM", 3), _bc("BC3_UNORM_SRGB", 3, srgb=True),
    _bc("BC4_UNORM", 4), _bc("BC5_UNORM", 5),
    _mask("B5G6R5_UNORM", 16, 0xF800, 0x7E0, 0x1F, 0, dxgi=True),
    _mask("B5G5R5A1_UNORM", 16, 0x7C00, 0x3E0, 0x1F, 0x8000, dxgi=True),
    _chan("B8G8R8A8_UNORM", "BGRA", "u1", True),
    _chan("B8G8R8X8_UNORM", "BGRX", "u1", True),
    _chan("B8G8R8A8_UNORM_SRGB", "BGRA", "u1", True, True),
    _chan("B8G8R8X8_UNORM_SRGB", "BGRX", "u1", True, True),
    _mask("B4G4R4A4_UNORM", 16, 0xF00, 0xF0, 0xF, 0xF000, dxgi=True),
)}

# D3D9 layouts by the DDS pixel format that describes them: (bits, R, G, B, A masks, luminance)
_BY_MASKS = {(f.bits, *f.masks, f.channels.startswith("L")): f.name for f in FORMATS.values()
             if not f.dxgi and any(f.masks)}
FOURCC = {"DXT1": "DXT1", "DXT2": "DXT2", "DXT3": "DXT3", "DXT4": "DXT4", "DXT5": "DXT5",
          "ATI1": "ATI1", "BC4U": "ATI1", "ATI2": "ATI2", "BC5U": "ATI2"}
# D3DFORMAT numbers that writers put in dwFourCC (the float formats always come this way)
D3DFMT = {20: "R8G8B8", 21: "A8R8G8B8", 22: "X8R8G8B8", 23: "R5G6B5", 24: "X1R5G5B5", 25: "A1R5G5B5",
          26: "A4R4G4B4", 28: "A8", 30: "X4R4G4B4", 31: "A2B10G10R10", 32: "A8B8G8R8", 33: "X8B8G8R8",
          34: "G16R16", 35: "A2R10G10B10", 36: "A16B16G16R16", 50: "L8", 51: "A8L8", 52: "A4L4", 81: "L16",
          111: "R16F", 112: "G16R16F", 113: "A16B16G16R16F", 114: "R32F", 115: "G32R32F", 116: "A32B32G32R32F"}
DXGI = {2: "R32G32B32A32_FLOAT", 6: "R32G32B32_FLOAT", 10: "R16G16B16A16_FLOAT", 11: "R16G16B16A16_UNORM",
        16: "R32G32_FLOAT", 24: "R10G10B10A2_UNORM", 28: "R8G8B8A8_UNORM", 29: "R8G8B8A8_UNORM_SRGB",
        34: "R16G16_FLOAT", 35: "R16G16_UNORM", 41: "R32_FLOAT", 49: "R8G8_UNORM", 54: "R16_FLOAT",
        56: "R16_UNORM", 61: "R8_UNORM", 65: "A8_UNORM", 71: "BC1_UNORM", 72: "BC1_UNORM_SRGB",
        74: "BC2_UNORM", 75: "BC2_UNORM_SRGB", 77: "BC3_UNORM", 78: "BC3_UNORM_SRGB", 80: "BC4_UNORM",
        83: "BC5_UNORM", 85: "B5G6R5_UNORM", 86: "B5G5R5A1_UNORM", 87: "B8G8R8A8_UNORM",
        88: "B8G8R8X8_UNORM", 91: "B8G8R8A8_UNORM_SRGB", 93: "B8G8R8X8_UNORM_SRGB", 115: "B4G4R4A4_UNORM"}

# DDS_HEADER flags and caps
DDSD_MIPMAPCOUNT, DDSD_DEPTH = 0x20000, 0x800000
DDPF_ALPHAPIXELS, DDPF_ALPHA, DDPF_FOURCC, DDPF_RGB, DDPF_LUMINANCE = 0x1, 0x2, 0x4, 0x40, 0x20000
DDSCAPS2_CUBEMAP, DDSCAPS2_VOLUME = 0x200, 0x200000
CUBE_FACES = (0x400, 0x800, 0x1000, 0x2000, 0x4000, 0x8000)  # +X -X +Y -Y +Z -Z
FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")
DX10_TEXTURE3D, DX10_MISC_TEXTURECUBE = 4, 0x4


def _pixel_format(pf_flags: int, fourcc: bytes, bits: int, masks: tuple[int, int, int, int]) -> Format:
    if pf_flags & DDPF_FOURCC:
        code = int.from_bytes(fourcc, "little")
        name = D3DFMT.get(code) or FOURCC.get(fourcc.decode("latin-1"))
        if name is None:
            shown = fourcc.decode("latin-1") if all(32 <= c < 127 for c in fourcc) else str(code)
            raise TextureError(f"DDS pixel format FourCC '{shown}' is not supported")
        return FORMATS[name]
    if pf_flags & (DDPF_RGB | DDPF_LUMINANCE | DDPF_ALPHA) and bits in (8, 16, 24, 32):
        r, g, b, a = masks
        if not pf_flags & (DDPF_ALPHAPIXELS | DDPF_ALPHA):
            a = 0
        lum = bool(pf_flags & DDPF_LUMINANCE)
        if lum or pf_flags & DDPF_ALPHA and not pf_flags & DDPF_RGB:
            g = b = 0
            r = r if lum else 0
        known = _BY_MASKS.get((bits, r, g, b, a, lum))
        return FORMATS[known] if known else _mask(f"{bits}-bit masks {r:#x} {g:#x} {b:#x} {a:#x}", bits, r, g, b, a,
                                                  lum=lum)
    raise TextureError(f"DDS pixel format with flags {pf_flags:#x} ({bits} bits per texel) is not supported")


# --------------------------------------------------------------------------- decoding


def _fill(out_dtype, present: set[str], dxgi: bool) -> dict[str, float]:
    """The value of each channel a format lacks, in the output's units."""
    one = 255 if out_dtype == np.uint8 else 1.0
    colour = 0 if dxgi or not present & set("RGBL") else one
    return {c: (one if c == "A" else colour) for c in "RGBA"}


def _assemble(values: dict[str, np.ndarray], shape, out_dtype, dxgi: bool) -> np.ndarray:
    if "L" in values:
        values = {**values, "R": values["L"], "G": values["L"], "B": values["L"]}
    fill = _fill(out_dtype, set(values), dxgi)
    out = np.empty((*shape, 4), out_dtype)
    for k, c in enumerate("RGBA"):
        out[..., k] = values[c] if c in values else fill[c]
    return out


def _decode_chan(f: Format, buf, w: int, h: int) -> np.ndarray:
    a = np.frombuffer(buf, f.scalar, w * h * len(f.channels)).reshape(h, w, len(f.channels))
    if f.scalar == "u1":
        out_dtype, scale = np.uint8, None
    else:
        out_dtype, scale = np.float32, (65535.0 if f.scalar == "<u2" else None)
    values = {}
    for k, c in enumerate(f.channels):
        if c != "X":
            v = a[..., k].astype(out_dtype)
            values[c] = v / scale if scale else v
    return _assemble(values, (h, w), out_dtype, f.dxgi)


def _decode_mask(f: Format, buf, w: int, h: int) -> np.ndarray:
    n = f.bits // 8
    raw = np.frombuffer(buf, np.uint8, w * h * n).reshape(h, w, n).astype(np.uint32)
    texel = sum(raw[..., k] << (8 * k) for k in range(n))
    widths = [bin(m).count("1") for m in f.masks]
    out_dtype = np.uint8 if max(widths) <= 8 else np.float32
    values = {}
    for c, m, width in zip("LGBA" if f.channels == "L" else "RGBA", f.masks, widths):
        if not m:
            continue
        shift = (m & -m).bit_length() - 1
        v = (texel & m) >> shift
        top = (1 << width) - 1
        values[c] = ((v * 255 + top // 2) // top).astype(np.uint8) if out_dtype == np.uint8 else \
            (v / top).astype(np.float32)
    return _assemble(values, (h, w), out_dtype, f.dxgi)


def _blocks(buf, w: int, h: int, size: int) -> np.ndarray:
    bw, bh = -(-w // 4), -(-h // 4)
    return np.frombuffer(buf, np.uint8, bw * bh * size).reshape(bw * bh, size)


def _untile(texels: np.ndarray, w: int, h: int) -> np.ndarray:
    """(blocks, 16, C) in block order -> (h, w, C): each block's texels row by row from its top-left."""
    bw, bh = -(-w // 4), -(-h // 4)
    c = texels.shape[-1]
    img = texels.reshape(bh, bw, 4, 4, c).transpose(0, 2, 1, 3, 4).reshape(bh * 4, bw * 4, c)
    return img[:h, :w]


def _indices(block_bytes: np.ndarray, bits: int) -> np.ndarray:
    """The 16 little-endian `bits`-bit indices packed in each row of block_bytes."""
    word = np.zeros(len(block_bytes), np.uint64)
    for k in range(block_bytes.shape[1]):
        word |= block_bytes[:, k].astype(np.uint64) << np.uint64(8 * k)
    shifts = np.arange(16, dtype=np.uint64) * np.uint64(bits)
    return ((word[:, None] >> shifts) & np.uint64((1 << bits) - 1)).astype(np.intp)


def _colour_block(b: np.ndarray, four_colours: bool) -> np.ndarray:
    """BC1 colour blocks (8 bytes each) -> (n, 16, 4) RGBA: endpoints in R5G6B5, two colours
    interpolated at 1/3 and 2/3, or (BC1 when colour0 <= colour1) one at 1/2 and transparent black."""
    c0 = b[:, 0].astype(np.int32) | b[:, 1].astype(np.int32) << 8
    c1 = b[:, 2].astype(np.int32) | b[:, 3].astype(np.int32) << 8

    def rgb(c):
        r, g, bl = c >> 11 & 31, c >> 5 & 63, c & 31
        return np.stack([r << 3 | r >> 2, g << 2 | g >> 4, bl << 3 | bl >> 2], -1)

    e0, e1 = rgb(c0), rgb(c1)
    four = (c0 > c1)[:, None] | four_colours
    p2 = np.where(four, (2 * e0 + e1 + 1) // 3, (e0 + e1 + 1) // 2)
    p3 = np.where(four, (e0 + 2 * e1 + 1) // 3, 0)
    palette = np.stack([e0, e1, p2, p3], 1)
    alpha = np.full((len(b), 4, 1), 255, np.int32)
    alpha[:, 3, 0] = np.where(four[:, 0], 255, 0)
    palette = np.concatenate([palette, alpha], -1)
    idx = _indices(b[:, 4:8], 2)
    return np.take_along_axis(palette, idx[..., None], 1).astype(np.uint8)


def _ramp_block(b: np.ndarray) -> np.ndarray:
    """BC4 blocks (8 bytes: two endpoints, 16 3-bit indices) -> (n, 16) values: six values
    between the endpoints when e0 > e1, else four and the constants 0 and 255 (BC3 alpha, BC4, BC5)."""
    e0, e1 = b[:, 0].astype(np.int32), b[:, 1].astype(np.int32)
    eight = (e0 > e1)[:, None]
    i = np.arange(1, 7)
    six = ((7 - i) * e0[:, None] + i * e1[:, None] + 3) // 7
    j = np.arange(1, 5)
    four = ((5 - j) * e0[:, None] + j * e1[:, None] + 2) // 5
    four = np.concatenate([four, np.zeros((len(b), 1), np.int32), np.full((len(b), 1), 255, np.int32)], 1)
    palette = np.concatenate([e0[:, None], e1[:, None], np.where(eight, six, four)], 1)
    return np.take_along_axis(palette, _indices(b[:, 2:8], 3), 1).astype(np.uint8)


def _decode_bc(f: Format, buf, w: int, h: int) -> np.ndarray:
    n = int(f.layout[2])
    b = _blocks(buf, w, h, f.bits // 8)
    if n == 1:
        texels = _colour_block(b, False)
    elif n == 2:
        texels = _colour_block(b[:, 8:], True)
        nibbles = _indices(b[:, :8], 4)
        texels[..., 3] = (nibbles * 17).astype(np.uint8)
    elif n == 3:
        texels = _colour_block(b[:, 8:], True)
        texels[..., 3] = _ramp_block(b[:, :8])
    else:
        values = {"R": _untile(_ramp_block(b)[..., None], w, h)[..., 0]}
        if n == 5:
            values["G"] = _untile(_ramp_block(b[:, 8:])[..., None], w, h)[..., 0]
        return _assemble(values, (h, w), np.uint8, f.dxgi)
    return _untile(texels, w, h)


_DECODERS = {"chan": _decode_chan, "mask": _decode_mask}


def decode_surface(f: Format, buf, w: int, h: int) -> np.ndarray:
    """One w x h surface of format f -> (h, w, 4) RGBA."""
    return _DECODERS.get(f.layout, _decode_bc)(f, buf, w, h)


# --------------------------------------------------------------------------- files


@dataclass(frozen=True)
class Header:
    width: int
    height: int
    depth: int          # 1 unless a volume
    levels: int
    kind: str           # 2d | cube | 3d
    format: Format
    offset: int         # where the texels start


def max_levels(*dims: int) -> int:
    return max(dims).bit_length()


def parse_header(data: bytes) -> Header:
    if len(data) < 4 or data[:4] != b"DDS ":
        raise TextureError("not a DDS file (it does not start with 'DDS ')")
    if len(data) < 128:
        raise TextureError(f"the file ends inside the DDS header ({len(data)} of 128 bytes)")
    size, flags, height, width, _pitch, depth, mips = struct.unpack_from("<7I", data, 4)
    pf_size, pf_flags = struct.unpack_from("<2I", data, 76)
    fourcc = data[84:88]
    bits, *masks = struct.unpack_from("<5I", data, 88)
    _caps, caps2 = struct.unpack_from("<2I", data, 108)
    if size != 124:
        raise TextureError(f"DDS header size is {size}, not 124: the file is corrupt")
    if pf_size != 32:
        raise TextureError(f"DDS pixel format size is {pf_size}, not 32: the file is corrupt")
    if width == 0 or height == 0:
        raise TextureError(f"DDS header says the image is {width}x{height}")
    offset = 128
    kind = "cube" if caps2 & DDSCAPS2_CUBEMAP else "3d" if caps2 & DDSCAPS2_VOLUME else "2d"
    if pf_flags & DDPF_FOURCC and fourcc == b"DX10":
        if len(data) < 148:
            raise TextureError("the file ends inside the DDS DX10 header extension")
        dxgi, dimension, misc, array = struct.unpack_from("<4I", data, 128)
        offset = 148
        name = DXGI.get(dxgi)
        if name is None:
            raise TextureError(f"DXGI format {dxgi} in the DDS DX10 header is not supported")
        fmt = FORMATS[name]
        kind = "cube" if misc & DX10_MISC_TEXTURECUBE else "3d" if dimension == DX10_TEXTURE3D else "2d"
        if array > 1:
            raise TextureError(f"DDS texture arrays ({array} {'cubes' if kind == 'cube' else 'elements'}) "
                               "are not supported")
    else:
        fmt = _pixel_format(pf_flags, fourcc, bits, tuple(masks))
        if kind == "cube":
            present = [f for f, bit in zip(FACE_NAMES, CUBE_FACES) if caps2 & bit]
            if len(present) != 6:
                raise TextureError(f"the DDS cube map has {len(present)} of its 6 faces "
                                   f"({' '.join(present) or 'none'}); partial cube maps are not supported")
    if kind != "3d":
        depth = 1
    elif not flags & DDSD_DEPTH and depth == 0:
        depth = 1
    if kind == "3d" and depth == 0:
        raise TextureError("DDS header says the volume has depth 0")
    if kind == "cube" and width != height:
        raise TextureError(f"DDS cube map faces are {width}x{height}; cube faces must be square")
    levels = max(1, mips) if flags & DDSD_MIPMAPCOUNT or mips > 1 else 1
    most = max_levels(width, height, depth)
    if levels > most:
        raise TextureError(f"DDS header says {levels} mip levels, but a {_dims(width, height, depth, kind)} "
                           f"texture has at most {most}")
    return Header(width, height, depth, levels, kind, fmt, offset)


def _dims(w: int, h: int, d: int, kind: str) -> str:
    return f"{w}x{h}x{d}" if kind == "3d" else f"{w}x{h}"


class _Reader:
    """Hands out the bytes of consecutive surfaces, counting what was complete when data ran out."""

    def __init__(self, data: bytes, offset: int, header: Header):
        self.data, self.pos, self.h = memoryview(data), offset, header

    def take(self, n: int, done: int, unit: str) -> memoryview:
        if self.pos + n > len(self.data):
            h = self.h
            mips = f" with {h.levels} mip levels" if h.levels > 1 else ""
            what = {"face": f"6 faces of {h.width}x{h.height} {h.format.name}{mips}",
                    "level": f"{h.levels} mip levels of {h.width}x{h.height} {h.format.name}",
                    "volume level": f"{h.levels} mip levels of a {h.width}x{h.height}x{h.depth} "
                                    f"{h.format.name} volume",
                    "image": f"a {h.width}x{h.height} {h.format.name} image"}[unit]
            after = f"after {done}" if done else f"inside the first {unit}" if unit != "image" else \
                f"after {len(self.data) - self.pos} of its {n} bytes"
            raise TextureError(f"DDS header says {what} but the file ends {after}")
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out


def read_dds(path: str | Path) -> TextureData:
    """Decodes a DDS file; OSError when it cannot be read, TextureError when it is not usable."""
    return decode_dds(Path(path).read_bytes())


def decode_dds(data: bytes) -> TextureData:
    h = parse_header(data)
    f, reader = h.format, _Reader(data, h.offset, h)
    sizes = [(max(1, h.width >> k), max(1, h.height >> k), max(1, h.depth >> k)) for k in range(h.levels)]
    if h.kind == "cube":
        faces = []
        for face in range(6):
            faces.append([decode_surface(f, reader.take(f.surface_bytes(w, hh), face, "face"), w, hh)
                          for w, hh, _ in sizes])
        levels = [[faces[face][k] for face in range(6)] for k in range(h.levels)]
    elif h.kind == "3d":
        levels = []
        for k, (w, hh, d) in enumerate(sizes):
            n = f.surface_bytes(w, hh)
            buf = reader.take(n * d, k, "volume level")
            levels.append(np.stack([decode_surface(f, buf[z * n:(z + 1) * n], w, hh) for z in range(d)]))
    else:
        unit = "level" if h.levels > 1 else "image"
        levels = [decode_surface(f, reader.take(f.surface_bytes(w, hh), k, unit), w, hh)
                  for k, (w, hh, _) in enumerate(sizes)]
    return TextureData(h.kind, levels, f.srgb)


# --------------------------------------------------------------------------- writing


def encode_dds(data: TextureData) -> bytes:
    """An uncompressed RGBA8 DDS (A8B8G8R8 masks) of a 2d, cube or 3d TextureData of uint8 texels."""
    if data.dtype != np.uint8:
        raise ValueError("encode_dds writes RGBA8 texels only (uint8 data)")
    w, h = data.size[:2]
    d = data.size[2] if data.kind == "3d" else 0
    flags = 0x1 | 0x2 | 0x4 | 0x8 | 0x1000 | (DDSD_MIPMAPCOUNT if len(data.levels) > 1 else 0) | \
        (DDSD_DEPTH if d else 0)
    caps = 0x1000 | (0x400008 if len(data.levels) > 1 else 0) | (0x8 if data.kind != "2d" else 0)
    caps2 = {"2d": 0, "cube": DDSCAPS2_CUBEMAP | sum(CUBE_FACES), "3d": DDSCAPS2_VOLUME}[data.kind]
    header = struct.pack("<4s7I44x", b"DDS ", 124, flags, h, w, w * 4, d, len(data.levels))
    header += struct.pack("<2I4s5I", 32, DDPF_RGB | DDPF_ALPHAPIXELS, b"\0\0\0\0", 32,
                          0xFF, 0xFF00, 0xFF0000, 0xFF000000)
    header += struct.pack("<4I4x", caps, caps2, 0, 0)
    if data.kind == "cube":
        body = b"".join(np.ascontiguousarray(data.levels[k][face]).tobytes()
                        for face in range(6) for k in range(len(data.levels)))
    else:
        body = b"".join(np.ascontiguousarray(level).tobytes() for level in data.levels)
    return header + body


def write_dds(path: str | Path, data: TextureData) -> None:
    Path(path).write_bytes(encode_dds(data))
