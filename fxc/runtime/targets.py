"""Render targets: the effect's own (RENDERCOLORTARGET / RENDERDEPTHSTENCILTARGET parameters) and
the runtime's intermediates (the back buffer it owns, the `ScriptExternal` scene).

An effect's targets are allocated once per effect and viewport size and cleared once; after that
they keep their contents from frame to frame, because feedback effects (trails, paint buffers,
ping-pong simulations) read last frame's pixels.  Nothing is allocated per pass or per frame.
The runtime's own surfaces come from a pool shared by every runner of a context, so rendering a
thousand effects in a row reuses a handful of back buffers.  Both report what they hold.
"""

from __future__ import annotations

import math

from ..dataclass_cache import dataclass
from ..effect import Effect, Parameter
from . import glraw
from .formats import DEFAULT_COLOR, DEFAULT_DEPTH, Format, find_format

COLOR_SEMANTIC, DEPTH_SEMANTIC = "RENDERCOLORTARGET", "RENDERDEPTHSTENCILTARGET"
MAX_TARGET_SIZE = 16384


class TargetError(Exception):
    """A render target cannot be made; the message names the target and why."""


@dataclass(frozen=True)
class TargetSpec:
    """What an effect asks for: a format and a size rule (ratio of the viewport, or absolute)."""

    name: str
    format: Format
    ratio: tuple[float, float] | None
    dimensions: tuple[int, int] | None
    mip_levels: int

    def size(self, viewport: tuple[int, int]) -> tuple[int, int]:
        if self.dimensions is not None:
            return self.dimensions
        rx, ry = self.ratio or (1.0, 1.0)
        # the rounding is not documented: truncate, at least one texel (reference/DXSAS.md §3.3)
        return max(1, int(viewport[0] * rx)), max(1, int(viewport[1] * ry))

    @property
    def depth(self) -> bool:
        return self.format.depth


def _number_pair(value) -> tuple[float, float] | None:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value), float(value)
    if isinstance(value, tuple) and len(value) >= 2 and all(isinstance(x, (int, float)) for x in value[:2]):
        return float(value[0]), float(value[1])
    return None


def target_spec(param: Parameter, warn) -> TargetSpec | None:
    """The target a parameter declares, or None when it is not a render target."""
    semantic = (param.semantic or "").upper()
    if semantic not in (COLOR_SEMANTIC, DEPTH_SEMANTIC):
        return None
    depth = semantic == DEPTH_SEMANTIC
    fmt = DEFAULT_DEPTH if depth else DEFAULT_COLOR
    anno = param.annotation("Format")
    if anno is not None and isinstance(anno.value, str):
        found = find_format(anno.value)
        if found is None or found.depth != depth:
            kind = "depth-stencil" if depth else "colour"
            warn(f"render target '{param.name}': Format \"{anno.value}\" is not a {kind} format this runtime "
                 f"knows; using {fmt.name}")
        else:
            fmt = found
    ratio = dims = None
    for key in ("ViewportRatio", "ViewPortRatio"):
        a = param.annotation(key)
        if a is not None:
            ratio = _number_pair(a.value)
    a = param.annotation("Dimensions")
    if a is not None:
        pair = _number_pair(a.value)
        dims = (int(pair[0]), int(pair[1])) if pair else None
    w, h = param.annotation("width"), param.annotation("height")
    if dims is None and w is not None and h is not None and isinstance(w.value, (int, float)):
        dims = (int(w.value), int(h.value))
    if dims is not None and not all(0 < d <= MAX_TARGET_SIZE for d in dims):
        raise TargetError(f"render target '{param.name}': Dimensions {dims[0]}x{dims[1]} are outside "
                          f"1..{MAX_TARGET_SIZE}")
    mips = param.annotation("MipLevels") or param.annotation("Levels")
    levels = int(mips.value) if mips is not None and isinstance(mips.value, (int, float)) else 1
    return TargetSpec(param.name, fmt, ratio, dims, levels)


def target_specs(effect: Effect, warn) -> dict[str, TargetSpec]:
    out = {}
    for p in effect.parameters:
        spec = target_spec(p, warn)
        if spec is not None:
            out[p.name] = spec
    return out


def mip_count(size: tuple[int, int], levels: int) -> int:
    full = int(math.log2(max(size))) + 1
    return full if levels <= 0 else min(levels, full)


class Surface:
    """One GL texture a framebuffer can draw into and a sampler can read."""

    def __init__(self, ctx, size: tuple[int, int], fmt: Format, levels: int = 1, label: str = ""):
        self.size, self.format, self.label = size, fmt, label
        self.levels = mip_count(size, levels)
        if size[0] > MAX_TARGET_SIZE or size[1] > MAX_TARGET_SIZE or min(size) < 1:
            raise TargetError(f"render target '{label}': size {size[0]}x{size[1]} is outside 1..{MAX_TARGET_SIZE}")
        try:
            if fmt.depth:
                self.depth_name = glraw.create_depth_texture(size[0], size[1], fmt.depth_bits, fmt.stencil)
                self.texture = ctx.external_texture(self.depth_name, size, 1, 0, "f4")
            else:
                self.depth_name = None
                self.texture = ctx.texture(size, fmt.components, dtype=fmt.dtype)
                if fmt.swizzle:
                    self.texture.swizzle = fmt.swizzle
                if self.levels > 1:
                    self.texture.build_mipmaps(0, self.levels - 1)
        except Exception as e:  # the driver's out-of-memory or unsupported-format error
            raise TargetError(f"render target '{label}': cannot allocate {size[0]}x{size[1]} {fmt.name} ({e})") from None

    @property
    def bytes(self) -> int:
        w, h = self.size
        base = w * h * self.format.bytes_per_texel
        return base if self.levels == 1 else base * 4 // 3

    def refresh_mipmaps(self) -> None:
        if self.levels > 1 and self.depth_name is None:
            self.texture.build_mipmaps(0, self.levels - 1)

    def release(self) -> None:
        if self.depth_name is not None:
            glraw.delete_texture(self.depth_name)
            self.depth_name = None
        else:
            self.texture.release()


class SurfacePool:
    """The runtime's own surfaces, by (size, format): acquired by a runner, given back when it is
    released, reused by the next.  One pool per GL context (kept in `ctx.extra`)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.free: dict[tuple, list[Surface]] = {}
        self.in_use: set[int] = set()
        self.all: list[Surface] = []

    @classmethod
    def of(cls, ctx) -> "SurfacePool":
        extra = ctx.extra if isinstance(ctx.extra, dict) else {}
        if "fxc.pool" not in extra:
            extra["fxc.pool"] = cls(ctx)
            ctx.extra = extra
        return extra["fxc.pool"]

    def acquire(self, size: tuple[int, int], fmt: Format, label: str) -> Surface:
        key = (tuple(size), fmt.name)
        bucket = self.free.get(key)
        if bucket:
            surface = bucket.pop()
        else:
            surface = Surface(self.ctx, tuple(size), fmt, 1, label)
            self.all.append(surface)
        self.in_use.add(id(surface))
        return surface

    def give_back(self, surface: Surface) -> None:
        if id(surface) in self.in_use:
            self.in_use.discard(id(surface))
            self.free.setdefault((surface.size, surface.format.name), []).append(surface)

    def report(self) -> dict:
        return {"surfaces": len(self.all), "bytes": sum(s.bytes for s in self.all), "in_use": len(self.in_use)}

    def release(self) -> None:
        for s in self.all:
            s.release()
        self.all.clear()
        self.free.clear()
        self.in_use.clear()


class EffectTargets:
    """The effect's declared targets for one viewport size; re-made (contents lost, as in FX
    Composer) only when the viewport size changes."""

    def __init__(self, ctx, specs: dict[str, TargetSpec]):
        self.ctx, self.specs = ctx, specs
        self.viewport: tuple[int, int] | None = None
        self.surfaces: dict[str, Surface] = {}
        self.fresh: set[str] = set()   # allocated and not yet cleared

    def ensure(self, viewport: tuple[int, int]) -> None:
        if self.viewport == tuple(viewport):
            return
        self.release()
        self.viewport = tuple(viewport)
        for name, spec in self.specs.items():
            self.surfaces[name] = Surface(self.ctx, spec.size(self.viewport), spec.format, spec.mip_levels, name)
            self.fresh.add(name)

    def get(self, name: str) -> Surface | None:
        return self.surfaces.get(name)

    def report(self) -> dict:
        return {"targets": {n: {"size": list(s.size), "format": s.format.name, "levels": s.levels, "bytes": s.bytes}
                            for n, s in self.surfaces.items()},
                "count": len(self.surfaces), "bytes": sum(s.bytes for s in self.surfaces.values())}

    def release(self) -> None:
        for s in self.surfaces.values():
            s.release()
        self.surfaces.clear()
        self.fresh.clear()
