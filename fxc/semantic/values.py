"""Constant values shared by the folder and the intrinsic table: component casts and maps."""

from __future__ import annotations

import math
import struct
from collections.abc import Callable

from . import types as T
from .types import Kind


class NotConstant(Exception):
    """The expression's value is not known before the shader runs."""


def _f32(x: float) -> float:
    try:
        return struct.unpack("f", struct.pack("f", x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def scalar_cast(v, kind: Kind):
    """Converts one component as HLSL does: float to int as Direct3D 10's ftoi / ftou do
    (truncation toward zero of the value clamped to [-2147483648.999, 2147483647.999], or
    [0, 4294967295.999] for uint; NaN is 0), integers to integers by their low 32 bits."""
    if kind is Kind.BOOL:
        return bool(v)
    if kind.is_int:
        if isinstance(v, float):
            lo, hi = (0, 0xFFFFFFFF) if kind in T.UNSIGNED_KINDS else (-(1 << 31), (1 << 31) - 1)
            return 0 if math.isnan(v) else hi if v >= hi else lo if v <= lo else int(v)
        v = int(v)
        if kind in T.UNSIGNED_KINDS:
            return v & 0xFFFFFFFF
        v &= 0xFFFFFFFF
        return v - (1 << 32) if v >= 1 << 31 else v
    if kind is Kind.DOUBLE:
        return float(v)
    return _f32(float(v))


def componentwise(fn: Callable, t: T.Type, *values):
    """Applies a scalar function component-wise to values of one numeric shape."""
    if isinstance(t, T.Scalar):
        return fn(*values)
    if isinstance(t, T.Vector):
        return tuple(fn(*cs) for cs in zip(*values))
    if isinstance(t, T.Matrix):
        return tuple(tuple(fn(*cs) for cs in zip(*rows)) for rows in zip(*values))
    raise NotConstant()


