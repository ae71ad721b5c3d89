"""Texture files into TextureData: PNG, JPEG, TGA, BMP (Pillow) and DDS (dds.py); no GL here.

A texture parameter names its file by `ResourceName`, relative to the effect, often written on
Windows: `resolve_path` turns back-slashes into slashes and matches every path component
case-insensitively.

Cube maps come from a DDS cube map, or from six images next to the named file: for a CUBE
texture named `sky.png` that does not exist or is not a cube map, the faces are
`sky_posx.png, sky_negx.png, sky_posy.png, sky_negy.png, sky_posz.png, sky_negz.png`
(Direct3D's face order +X -X +Y -Y +Z -Z; each face an image seen from the cube's centre, top
row first, as Direct3D lays out cube faces).  Volume textures come from DDS volumes only.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from .dds import TextureData, TextureError, read_dds

__all__ = ["TextureData", "TextureError", "FACE_SUFFIXES", "cube_face_names", "load", "load_texture",
           "resolve_path"]

FACE_SUFFIXES = ("_posx", "_negx", "_posy", "_negy", "_posz", "_negz")
KIND_NAMES = {"2d": "a 2D texture", "cube": "a cube map", "3d": "a volume texture"}
# Pillow modes whose texels are wider than 8 bits: the divisor that maps them to 0..1
_WIDE_MODES = {"I;16": 65535.0, "I;16B": 65535.0, "I;16L": 65535.0, "I": 65535.0, "F": 1.0}


def resolve_path(base_dir: Path, name: str) -> Path:
    """base_dir / name, back-slashes read as slashes, each component matched case-insensitively
    when the exact spelling does not exist (the path as written when nothing matches)."""
    path = Path(base_dir)
    for part in name.replace("\\", "/").split("/"):
        if part in ("", "."):
            continue
        exact = path / part
        if not exact.exists() and path.is_dir():
            low = part.lower()
            exact = next((p for p in sorted(path.iterdir()) if p.name.lower() == low), exact)
        path = exact
    return path


def cube_face_names(name: str) -> list[str]:
    """The six face files of a cube map named `name` (sky.png -> sky_posx.png, ...)."""
    dot = name.rfind(".")
    stem, ext = (name[:dot], name[dot:]) if dot > max(name.rfind("/"), name.rfind("\\")) else (name, "")
    return [stem + s + ext for s in FACE_SUFFIXES]


def _pillow(path: Path) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as img:
            img.load()
            if img.mode in _WIDE_MODES:
                grey = np.asarray(img, np.float32) / _WIDE_MODES[img.mode]
                return np.concatenate([np.repeat(grey[..., None], 3, -1), np.ones((*grey.shape, 1), np.float32)], -1)
            return np.asarray(img.convert("RGBA"), np.uint8).copy()  # rows top row first
    except UnidentifiedImageError:
        raise TextureError(f"'{path.suffix or path.name}' is not an image format fxc reads "
                           "(PNG, JPEG, TGA, BMP, DDS)") from None


def load(path: Path, kind: str | None = None) -> TextureData:
    """One texture file; kind (2d, cube, 3d), when given, is what the caller must get."""
    if not path.is_file():
        raise TextureError("file not found")
    with open(path, "rb") as fh:
        is_dds = fh.read(4) == b"DDS " or path.suffix.lower() == ".dds"
    data = read_dds(path) if is_dds else TextureData("2d", [_pillow(path)])
    if kind is not None and data.kind != kind:
        raise TextureError(f"it is {KIND_NAMES[data.kind]}, not {KIND_NAMES[kind]}")
    return data


def _cube_from_faces(paths: list[Path]) -> TextureData:
    faces = [load(p, "2d").levels[0] for p in paths]
    size = faces[0].shape[:2]
    for p, f in zip(paths, faces):
        if f.shape[:2] != size or size[0] != size[1]:
            raise TextureError(f"cube face '{p.name}' is {f.shape[1]}x{f.shape[0]}; the six faces must be "
                               f"square and of one size ({size[1]}x{size[0]} for the first)")
    if any(f.dtype != np.uint8 for f in faces):
        faces = [f.astype(np.float32) / 255 if f.dtype == np.uint8 else f for f in faces]
    return TextureData("cube", [faces])


def load_texture(name: str, kind: str, resolve: Callable[[str], Path]) -> TextureData:
    """The texture `name` (a ResourceName) of the kind asked for; a cube map that the named file
    does not hold is looked for as six face images (module docstring).  TextureError says why
    nothing usable was found; OSError propagates from files that exist but cannot be read."""
    try:
        return load(resolve(name), kind)
    except TextureError as e:
        if kind != "cube":
            raise
        names = cube_face_names(name)
        faces = [resolve(n) for n in names]
        missing = [n for n, p in zip(names, faces) if not p.is_file()]
        if len(missing) == 6:
            raise TextureError(f"{e}; no face images {names[0]} ... {names[-1]} either") from None
        if missing:
            raise TextureError(f"{e}; face images missing: {', '.join(missing)}") from None
        return _cube_from_faces(faces)
