"""What the typed IR proves about the sign of a float value, for the emitter's correctness
wrappers: a wrapper that only handles negative or zero operands (pow's) is left out where the
operand cannot be one.

The facts hold for every component and are structural (no data flow: a variable proves
nothing).  "Non-negative" allows NaN, which the wrappers do not treat specially either:
`saturate(x)`, `abs(x)`, `dot(v, v)`, `length(v)` and friends are never negative, but a NaN in
gives a NaN (or an unspecified value) out.  "Positive" is strictly greater than zero, so it
leaves out whatever can underflow to 0 (`exp(x)`, products).
"""

from __future__ import annotations

from . import ir
from . import types as T
from .fold import flatten, fold
from .values import NotConstant

# intrinsics whose result is >= 0 whatever their (float) arguments
_NONNEGATIVE_RESULT = frozenset({"abs", "saturate", "exp", "exp2", "length", "distance", "frac", "step"})


def _const_components(e: ir.Expr) -> list | None:
    """The components of a constant expression (`2`, `1.0 / 2.2`, `-Zero` with a const Zero is
    not: no data flow), or None."""
    if isinstance(e, (ir.VarRef, ir.IntrinsicCall, ir.Call, ir.Assign, ir.IncDec)):
        return None   # (quick answers for the common cases; fold would say the same)
    try:
        return flatten(fold(e, {}), e.type)
    except (NotConstant, TypeError, IndexError, KeyError):
        return None


def _float_operand(e: ir.Convert) -> bool:
    """A conversion from another float type that keeps the value (not double to float, which
    can round a tiny positive value to 0)."""
    kind = T.kind_of(e.operand.type)
    return kind is not None and kind.is_float and kind is not T.Kind.DOUBLE


def _pure(e: ir.Expr) -> bool:
    """An expression that reads the same value each time it is written (dot(v, v) is v . v)."""
    if isinstance(e, (ir.Const, ir.VarRef)):
        return True
    if isinstance(e, (ir.Swizzle, ir.MatrixSwizzle, ir.FieldRef, ir.Convert)):
        return _pure(e.operand if isinstance(e, ir.Convert) else e.base)
    if isinstance(e, ir.Index):
        return _pure(e.base) and _pure(e.index)
    return False


def _same(a: ir.Expr, b: ir.Expr) -> bool:
    return a == b and _pure(a)


def nonnegative(e: ir.Expr) -> bool:
    """Every component of e is >= 0 (or NaN) wherever the code runs."""
    comps = _const_components(e)
    if comps is not None:
        return all(isinstance(c, (int, float)) and not isinstance(c, bool) and c >= 0 for c in comps)
    if positive(e):
        return True
    if isinstance(e, ir.Convert):
        kind = T.kind_of(e.operand.type)
        if kind in T.UNSIGNED_KINDS or kind is T.Kind.BOOL:
            return True
        return _float_operand(e) and nonnegative(e.operand)
    if isinstance(e, (ir.Swizzle, ir.MatrixSwizzle)):
        return nonnegative(e.base)
    if isinstance(e, ir.Unary) and e.op == "+":
        return nonnegative(e.operand)
    if isinstance(e, ir.Binary):
        if e.op == "*" and _same(e.left, e.right) and not isinstance(e.left.type, T.Matrix):
            return True                                  # x * x
        if e.op in ("+", "*", "/"):
            return nonnegative(e.left) and nonnegative(e.right)
        return False
    if isinstance(e, ir.Conditional):
        return nonnegative(e.then) and nonnegative(e.otherwise)
    if isinstance(e, ir.IntrinsicCall):
        a = e.args
        if e.name in _NONNEGATIVE_RESULT:
            return True
        if e.name == "dot":
            return _same(a[0], a[1]) or (nonnegative(a[0]) and nonnegative(a[1]))
        if e.name == "max":
            return nonnegative(a[0]) or nonnegative(a[1])
        if e.name in ("min", "sqrt", "pow", "mad"):
            return all(nonnegative(x) for x in (a[:1] if e.name in ("sqrt", "pow") else a))
        if e.name == "clamp":
            return nonnegative(a[1]) and nonnegative(a[2])
    return False


def positive(e: ir.Expr) -> bool:
    """Every component of e is > 0 (or NaN) wherever the code runs."""
    comps = _const_components(e)
    if comps is not None:
        return all(isinstance(c, (int, float)) and not isinstance(c, bool) and c > 0 for c in comps)
    if isinstance(e, ir.Convert):
        return _float_operand(e) and positive(e.operand)
    if isinstance(e, (ir.Swizzle, ir.MatrixSwizzle)):
        return positive(e.base)
    if isinstance(e, ir.Unary) and e.op == "+":
        return positive(e.operand)
    if isinstance(e, ir.Binary) and e.op == "+":
        return (positive(e.left) and nonnegative(e.right)) or (nonnegative(e.left) and positive(e.right))
    if isinstance(e, ir.Conditional):
        return positive(e.then) and positive(e.otherwise)
    if isinstance(e, ir.IntrinsicCall):
        a = e.args
        if e.name == "max":
            return positive(a[0]) or positive(a[1])
        if e.name == "min":
            return positive(a[0]) and positive(a[1])
        if e.name == "clamp":
            return positive(a[1]) and positive(a[2])
    return False
