"""THE table of render-target formats: a Direct3D format name → how GL stores and samples it.

Render targets name their format with a `Format` annotation (reference/DXSAS.md §3.3), in any
case and optionally prefixed `D3DFMT_`.  Direct3D reads the channels a format lacks as 1 (and an
A8 texture's colour as 0); GL reads them as 0, so each entry carries the texture swizzle that
makes GL sample what Direct3D samples.  X8 formats also keep alpha at 1 when they are drawn into
(`keep_alpha`): the colour mask leaves alpha alone and clears write 1 there.
"""

from __future__ import annotations

from ..dataclass_cache import dataclass


@dataclass(frozen=True)
class Format:
    name: str                 # the canonical D3D spelling
    components: int           # GL components (1..4); depth formats: 1
    dtype: str                # moderngl dtype: f1 unorm8, nu2 unorm16, f2 half, f4 float
    swizzle: str | None = None
    depth: bool = False
    stencil: bool = False
    shadow: bool = False      # NVIDIA *_SHADOWMAP: sampled with a depth comparison
    keep_alpha: bool = False  # X8 formats: alpha reads and stays 1
    depth_bits: int = 0       # 16, 24, 32: fixed-point depth, as Direct3D 9's D formats

    @property
    def bias_step(self) -> float:
        """Direct3D 10's depth-bias unit for the format: 2^-bits for fixed-point depth."""
        return 2.0 ** -self.depth_bits

    @property
    def bytes_per_texel(self) -> int:
        if self.depth:
            return 4
        return self.components * {"f1": 1, "f2": 2, "f4": 4, "nu2": 2}[self.dtype]


FORMATS = {f.name: f for f in (
    Format("A8R8G8B8", 4, "f1"),
    Format("X8R8G8B8", 4, "f1", "RGB1", keep_alpha=True),
    Format("A8B8G8R8", 4, "f1"),
    Format("X8B8G8R8", 4, "f1", "RGB1", keep_alpha=True),
    Format("A16B16G16R16", 4, "nu2"),
    Format("A16B16G16R16F", 4, "f2"),
    Format("A32B32G32R32F", 4, "f4"),
    Format("R16F", 1, "f2", "R111"),
    Format("R32F", 1, "f4", "R111"),
    Format("G16R16F", 2, "f2", "RG11"),
    Format("G32R32F", 2, "f4", "RG11"),
    Format("G16R16", 2, "nu2", "RG11"),
    Format("L8", 1, "f1", "RRR1"),
    Format("A8", 1, "f1", "000R"),
    Format("D24S8", 1, "f4", depth=True, stencil=True, depth_bits=24),
    Format("D24X8", 1, "f4", depth=True, depth_bits=24),
    Format("D16", 1, "f4", depth=True, depth_bits=16),
    Format("D32", 1, "f4", depth=True, depth_bits=32),
    Format("D24S8_SHADOWMAP", 1, "f4", depth=True, stencil=True, shadow=True, depth_bits=24),
    Format("D24X8_SHADOWMAP", 1, "f4", depth=True, shadow=True, depth_bits=24),
    Format("D16_SHADOWMAP", 1, "f4", depth=True, shadow=True, depth_bits=16),
)}

# spellings effects use for the same format
ALIASES = {"A16R16G16B16F": "A16B16G16R16F", "A32R32G32B32F": "A32B32G32R32F"}

DEFAULT_COLOR = FORMATS["A8R8G8B8"]
DEFAULT_DEPTH = FORMATS["D24S8"]


def find_format(text: str) -> Format | None:
    key = text.strip().upper()
    if key.startswith("D3DFMT_"):
        key = key[len("D3DFMT_"):]
    return FORMATS.get(ALIASES.get(key, key))
