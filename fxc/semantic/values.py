"""Constant values shared by the folder and the intrinsic table: component casts and maps."""

from __future__ import annotations

import math
import struct
from typing import Callable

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
    """Converts one component as HLSL does (float to int truncates toward zero)."""
    if kind is Kind.BOOL:
        return bool(v)
    if kind.is_int:
        if isinstance(v, float):
            if math.isnan(v) or math.isinf(v):
                raise NotConstant()
            v = int(v)  # truncation toward zero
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


