"""Parameter values a caller sets (`--set name=value`, `params={...}`), checked against the
parameter's type, and reported against its UIMin/UIMax (FX Composer's sliders do not clamp, so
neither does this: out of range is a warning, a wrong shape is an error)."""

from __future__ import annotations

from ..effect import Effect, Parameter
from ..semantic import types as T


class ParameterError(Exception):
    """A value that does not fit its parameter; the message names both."""


def _scalar_kind(t: T.Type):
    if isinstance(t, T.Array):
        t = t.element
    return getattr(t, "kind", None)


def _parse_one(text: str, kind) -> float | int | bool:
    s = text.strip()
    if kind is T.Kind.BOOL:
        low = s.lower()
        if low in ("true", "1"):
            return True
        if low in ("false", "0"):
            return False
        raise ValueError(f"'{s}' is not true or false")
    if kind in (T.Kind.INT, T.Kind.UINT):
        value = int(s, 0)
        if kind is T.Kind.UINT and value < 0:
            raise ValueError(f"'{s}' is negative")
        return value
    return float(s)


def coerce(param: Parameter, value):
    """A Python value (number, bool, sequence, or the text of --set) in the parameter's shape."""
    t = param.type
    if isinstance(t, (T.Texture, T.Sampler, T.Object)) or _scalar_kind(t) is None:
        raise ParameterError(f"'{param.name}' is a {t}: only numeric and bool parameters can be set")
    kind = _scalar_kind(t)
    want = T.components(t)
    if isinstance(value, str):
        try:
            items = [_parse_one(x, kind) for x in value.split(",")]
        except ValueError as e:
            raise ParameterError(f"'{param.name}' is a {t}: {e}") from None
    elif isinstance(value, (bool, int, float)):
        items = [value]
    else:
        try:
            import numpy as np

            items = [x.item() if hasattr(x, "item") else x for x in np.asarray(value).reshape(-1)]
        except (TypeError, ValueError):
            raise ParameterError(f"'{param.name}' is a {t}: cannot use {value!r}") from None
    if len(items) not in (1, want):
        raise ParameterError(f"'{param.name}' is a {t} and takes {want} value{'s' if want > 1 else ''}, "
                             f"not {len(items)}")
    if len(items) == 1 and want > 1:
        items = items * want
    return items[0] if want == 1 else tuple(items)


def out_of_range(param: Parameter, value) -> str | None:
    values = value if isinstance(value, tuple) else (value,)
    for bound, outside in (("UIMin", lambda v, b: v < b), ("UIMax", lambda v, b: v > b)):
        a = param.annotation(bound)
        if a is not None and isinstance(a.value, (int, float)) and not isinstance(a.value, bool):
            if any(isinstance(v, (int, float)) and outside(v, a.value) for v in values):
                return f"'{param.name}' = {value} is outside {bound} = {a.value}"
    return None


def check_params(effect: Effect, params: dict, warn) -> dict:
    """The caller's values by parameter name, coerced; unknown names and bad shapes raise."""
    out = {}
    for name, value in params.items():
        param = effect.parameter(name)
        if param is None:
            close = [p.name for p in effect.parameters if p.name.lower() == str(name).lower()]
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise ParameterError(f"the effect has no parameter '{name}'{hint}")
        out[param.name] = coerce(param, value)
        problem = out_of_range(param, out[param.name])
        if problem:
            warn(problem)
    return out


def parse_assignments(items: list[str]) -> dict[str, str]:
    """`name=value` texts (the --set option) as a dict of texts; coerced later by check_params."""
    out = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or not name.strip():
            raise ParameterError(f"--set {item}: expected NAME=VALUE")
        out[name.strip()] = text
    return out
