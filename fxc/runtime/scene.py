"""The default scene: an orbit camera, a light rig and the object's transform.

Matrices are HLSL's row-vector convention (`mul(p, M)`), as effects expect from their host, and
right-handed like FX Composer's viewport: a right-handed look-at and a perspective that maps view
depth to [0, 1] (Direct3D's clip space; the generated vertex shader maps it to GL's).  With the
meshes' counter-clockwise outside faces this makes them Direct3D front faces.
"""

from __future__ import annotations

import math
from dataclasses import field

import numpy as np

from ..dataclass_cache import dataclass


def look_at_rh(eye, target, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """Direct3D's LookAtRH.  Written with floats, not numpy's cross products: it runs for every
    frame's matrix parameters, and numpy's small-array overhead made it most of a draw's CPU time."""
    ex, ey, ez = (float(c) for c in eye)
    zx, zy, zz = ex - float(target[0]), ey - float(target[1]), ez - float(target[2])
    n = math.sqrt(zx * zx + zy * zy + zz * zz)
    zx, zy, zz = zx / n, zy / n, zz / n
    ux, uy, uz = (float(c) for c in up)
    xx, xy, xz = uy * zz - uz * zy, uz * zx - ux * zz, ux * zy - uy * zx
    n = math.sqrt(xx * xx + xy * xy + xz * xz)
    xx, xy, xz = xx / n, xy / n, xz / n
    yx, yy, yz = zy * xz - zz * xy, zz * xx - zx * xz, zx * xy - zy * xx
    return np.array([[xx, yx, zx, 0.0],
                     [xy, yy, zy, 0.0],
                     [xz, yz, zz, 0.0],
                     [-(xx * ex + xy * ey + xz * ez), -(yx * ex + yy * ey + yz * ez), -(zx * ex + zy * ey + zz * ez), 1.0]])


def perspective_rh(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    """Direct3D's PerspectiveFovRH: clip z / w in [0, 1]."""
    ys = 1.0 / math.tan(fov_y / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = ys / aspect, ys
    m[2, 2] = far / (near - far)
    m[2, 3] = -1.0
    m[3, 2] = near * far / (near - far)
    return m


@dataclass
class Light:
    position: tuple = (-2.0, 3.0, 4.0)
    direction: tuple = (0.45, -0.6, -0.66)
    color: tuple = (1.0, 1.0, 1.0)
    intensity: float = 1.0


@dataclass
class Camera:
    """Orbits its target; yaw and pitch in degrees."""

    distance: float = 3.2
    yaw: float = 30.0
    pitch: float = 20.0
    target: tuple = (0.0, 0.0, 0.0)
    fov_y: float = math.radians(45)
    near: float = 0.1
    far: float = 100.0

    @property
    def position(self) -> np.ndarray:
        y, p = math.radians(self.yaw), math.radians(self.pitch)
        offset = np.array([math.sin(y) * math.cos(p), math.sin(p), math.cos(y) * math.cos(p)]) * self.distance
        return np.asarray(self.target, "f8") + offset

    def view(self) -> np.ndarray:
        return look_at_rh(self.position, self.target)

    def projection(self, aspect: float) -> np.ndarray:
        return perspective_rh(self.fov_y, aspect, self.near, self.far)


def three_point_rig() -> list[Light]:
    """A key, a fill and a rim light, for callers who want lights bound to `Object` parameters."""
    return [Light(), Light((3.0, 1.0, -2.0), (-0.8, -0.2, 0.5), (0.6, 0.6, 0.7)),
            Light((0.0, -3.0, 2.0), (0.0, 0.8, -0.6), (0.3, 0.3, 0.35))]


@dataclass
class Scene:
    camera: Camera = field(default_factory=Camera)
    # no rig by default: FX Composer keeps a light parameter's initializer until a light is bound
    lights: list[Light] = field(default_factory=list)
    world: np.ndarray = field(default_factory=lambda: np.eye(4))
    time: float = 0.0
    elapsed: float = 1.0 / 60
    frame: int = 0                   # frames rendered before this one (FXCOMPOSER_RESETPULSE on 0)
    mouse: tuple = (0.0, 0.0)        # 0..1, origin top-left, as NVIDIA's paint effects read it
