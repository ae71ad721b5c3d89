"""GLSL helper functions for HLSL operations GLSL spells differently or not at all.

Each helper is written once per GLSL type it is used with, and only when used: sign-correct
`fmod`, C integer division and remainder, `lit`, `sincos`, `clip`, `modf`, `frexp`, ... Their
definitions follow Microsoft's documentation of the intrinsics.
"""

from __future__ import annotations


def _zero(t: str) -> str:
    return "0.0" if t == "float" else f"{t}(0.0)" if t.startswith("vec") else "0" if t == "int" \
        else f"{t}(0)"


def _bvec(t: str) -> str:
    if t in ("float", "int", "uint", "bool", "double"):
        return "bool"
    return "bvec" + t[-1]


def _ivec(t: str) -> str:
    if t in ("float", "int", "uint", "bool", "double"):
        return "int"
    return "ivec" + t[-1]


def helper(name: str, t: str, extra: str = "") -> tuple[str, str]:
    """(GLSL function name, its definition) for helper `name` on GLSL type t."""
    z = _zero(t)
    defs = {  # built lazily: only the requested entry is formatted for t

        "fmod": lambda: (f"fxc_fmod", f"{t} fxc_fmod({t} a, {t} b)\n{{\n    return a - b * trunc(a / b);\n}}"),
        "idiv": lambda: ("fxc_idiv", f"{t} fxc_idiv({t} a, {t} b)\n{{\n    {t} q = abs(a) / abs(b);\n"
                             f"    return q * sign(a) * sign(b);\n}}"),
        "imod": lambda: ("fxc_imod", f"{t} fxc_imod({t} a, {t} b)\n{{\n    return a - b * fxc_idiv(a, b);\n}}"),
        "clip": lambda: ("fxc_clip", f"void fxc_clip({t} x)\n{{\n    if ({'x < 0.0' if t == 'float' else 'any(lessThan(x, ' + z + '))'})\n"
                             "        discard;\n}"),
        "sincos": lambda: ("fxc_sincos", f"void fxc_sincos({t} x, out {t} s, out {t} c)\n{{\n    s = sin(x);\n"
                                 "    c = cos(x);\n}"),
        "modf": lambda: ("fxc_modf", f"{t} fxc_modf({t} x, out {t} ip)\n{{\n    return modf(x, ip);\n}}"),
        "frexp": lambda: ("fxc_frexp", f"{t} fxc_frexp({t} x, out {t} e)\n{{\n    {_ivec(t)} ie;\n"
                               f"    {t} m = frexp(x, ie);\n    e = {t}(ie);\n    return m;\n}}"),
        "lit": lambda: ("fxc_lit", "vec4 fxc_lit(float n_dot_l, float n_dot_h, float m)\n{\n"
                           "    float spec = (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : pow(n_dot_h, m);\n"
                           "    return vec4(1.0, max(n_dot_l, 0.0), spec, 1.0);\n}"),
        "isfinite": lambda: ("fxc_isfinite", f"{_bvec(t)} fxc_isfinite({t} x)\n{{\n"
                     + ("    return !isinf(x) && !isnan(x);\n}" if t == "float" else
                        f"    return not({_bvec(t)}(uvec{t[-1]}(isinf(x)) | uvec{t[-1]}(isnan(x))));\n}}")),
        "sign": lambda: ("fxc_sign", f"{_ivec(t)} fxc_sign({t} x)\n{{\n    return {_ivec(t)}(sign(x));\n}}"),
        "dot": lambda: ("fxc_dot", f"{extra} fxc_dot({t} a, {t} b)\n{{\n    {t} p = a * b;\n    return "
                + (" + ".join(f"p[{k}]" for k in range(int(t[-1]))) if t[-1].isdigit() else "p") + ";\n}"),
        "splat_matrix": lambda: ("fxc_splat_" + t, f"{t} fxc_splat_{t}(float x)\n{{\n    return {t}("
                         + ", ".join("x" for _ in range(_mat_components(t))) + ");\n}"),
    }
    return defs[name]()


def _mat_components(t: str) -> int:
    dims = t[3:]
    if "x" in dims:
        c, r = dims.split("x")
        return int(c) * int(r)
    return int(dims) ** 2
