"""Direct3D sampler states as GL sampler parameters: the one table of the project (the runtime
and the conformance harness both draw through it), and moderngl Sampler objects built from it.

States not assigned take Direct3D's defaults, which differ by API and from GL's: D3D9 samplers
are POINT / POINT / NONE and WRAP, D3D10 state objects MIN_MAG_MIP_LINEAR and CLAMP
(reference/STATES.md §4, §5.4).  moderngl covers filters, REPEAT / CLAMP_TO_EDGE and anisotropy;
mirror and mirror-once addressing, border colours, LOD bias, LOD clamps and depth comparison are
set through PyOpenGL on the sampler's GL name.  A state the runtime cannot honour is reported
as a warning naming it, never dropped silently.
"""

from __future__ import annotations

import numpy as np

from .context import gl

GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER = 0x2901, 0x812F, 0x812D
GL_MIRRORED_REPEAT, GL_MIRROR_CLAMP_TO_EDGE = 0x8370, 0x8743
GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER = 0x2800, 0x2801
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R = 0x2802, 0x2803, 0x8072
GL_TEXTURE_BORDER_COLOR = 0x1004
GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_LOD_BIAS = 0x813A, 0x813B, 0x8501
GL_TEXTURE_MAX_ANISOTROPY = 0x84FE
GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_REF_TO_TEXTURE = 0x884C, 0x884D, 0x884E

WRAPS = (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R)
# D3DTEXTUREADDRESS / D3D10_TEXTURE_ADDRESS_MODE: WRAP 1, MIRROR 2, CLAMP 3, BORDER 4, MIRRORONCE 5
ADDRESS = {1: GL_REPEAT, 2: GL_MIRRORED_REPEAT, 3: GL_CLAMP_TO_EDGE, 4: GL_CLAMP_TO_BORDER,
           5: GL_MIRROR_CLAMP_TO_EDGE}
# D3D10_COMPARISON_FUNC NEVER 1 ... ALWAYS 8 -> GL_NEVER 0x200 ... GL_ALWAYS 0x207 (same order)
COMPARISON = {i: 0x1FF + i for i in range(1, 9)}
D3D9_LESS_EQUAL = 4   # the comparison of D3D9 shadow-map samplers (FX Composer's *_SHADOWMAP targets)

# States the table maps (lower case) and those that only bind or select (nothing to set)
MAPPED = {"minfilter", "magfilter", "mipfilter", "filter", "addressu", "addressv", "addressw", "bordercolor",
          "mipmaplodbias", "miplodbias", "maxmiplevel", "minlod", "maxlod", "maxanisotropy", "comparisonfunc"}
BINDING = {"texture"}
# D3D9 filters GL has no equivalent of (PyramidalQuad, GaussianQuad, ConvolutionMono): drawn as Linear
_QUAD_FILTERS = frozenset({6, 7, 8})
# D3D9 states without a GL counterpart, with the value that makes them harmless (their default)
_HARMLESS_AT = {"srgbtexture": False, "elementindex": 0, "dmapoffset": 0}
_D3D10_FILTER_BITS = 0xD5   # comparison | anisotropic | min, mag, mip linear


def _state_values(states) -> dict[str, object]:
    """State name -> value; values that are not numbers (a reference where an enumeration was
    meant) are left out, so the state keeps Direct3D's default."""
    out = {}
    for s in states:
        v = s["value"]
        if s.get("index") not in (None, 0) or isinstance(v, dict):
            continue
        if isinstance(v, list) and not all(isinstance(x, (int, float)) for x in v):
            continue
        out[s["name"].lower()] = v
    return out


def _d3dcolor(v) -> tuple[float, float, float, float]:
    if isinstance(v, (list, tuple)):
        return tuple(float(x) for x in (list(v) + [0, 0, 0, 0])[:4])
    v = int(v) & 0xFFFFFFFF  # 0xAARRGGBB
    return ((v >> 16 & 255) / 255, (v >> 8 & 255) / 255, (v & 255) / 255, (v >> 24 & 255) / 255)


def gl_sampler_parameters(states, dx10: bool, shadow: bool = False) -> list[tuple[int, object]]:
    """GL sampler parameters for a Direct3D sampler's states (the reflection's `states`), with
    Direct3D's defaults for every state not assigned: D3D9 samplers POINT / POINT / NONE and WRAP,
    D3D10 state objects MIN_MAG_MIP_LINEAR and CLAMP (reference/STATES.md)."""
    s = _state_values(states)
    if "filter" in s or dx10:
        f = int(s.get("filter", 0x15))
        min_lin, mag_lin, mip_lin = bool(f & 0x10), bool(f & 0x04), bool(f & 0x01)
        aniso = (f & 0x55) == 0x55
        mip = "linear" if mip_lin or aniso else "point"
        max_aniso = float(s.get("maxanisotropy", 16 if dx10 else 1)) if aniso else 1.0
        default_address = 3
    else:
        minf, magf, mipf = int(s.get("minfilter", 1)), int(s.get("magfilter", 1)), int(s.get("mipfilter", 0))
        min_lin, mag_lin = minf >= 2, magf >= 2
        mip = {0: "none", 1: "point"}.get(mipf, "linear")
        max_aniso = float(s.get("maxanisotropy", 1)) if 3 in (minf, magf) else 1.0
        default_address = 1
    if mip == "none":
        min_gl = GL_LINEAR if min_lin else GL_NEAREST
    elif mip == "point":
        min_gl = GL_LINEAR_MIPMAP_NEAREST if min_lin else GL_NEAREST_MIPMAP_NEAREST
    else:
        min_gl = GL_LINEAR_MIPMAP_LINEAR if min_lin else GL_NEAREST_MIPMAP_LINEAR
    out: list[tuple[int, object]] = [(GL_TEXTURE_MIN_FILTER, min_gl), (GL_TEXTURE_MAG_FILTER, GL_LINEAR if mag_lin else GL_NEAREST)]
    for name, pname in (("addressu", GL_TEXTURE_WRAP_S), ("addressv", GL_TEXTURE_WRAP_T), ("addressw", GL_TEXTURE_WRAP_R)):
        out.append((pname, ADDRESS.get(int(s.get(name, default_address)), GL_REPEAT)))
    out.append((GL_TEXTURE_BORDER_COLOR, _d3dcolor(s.get("bordercolor", 0))))
    bias = s.get("mipmaplodbias", s.get("miplodbias", 0.0))
    out.append((GL_TEXTURE_LOD_BIAS, float(bias)))
    if "maxmiplevel" in s:
        out.append((GL_TEXTURE_MIN_LOD, float(s["maxmiplevel"])))
    if "minlod" in s:
        out.append((GL_TEXTURE_MIN_LOD, float(s["minlod"])))
    if "maxlod" in s:
        out.append((GL_TEXTURE_MAX_LOD, float(s["maxlod"])))
    if max_aniso > 1:
        out.append((GL_TEXTURE_MAX_ANISOTROPY, max_aniso))
    if shadow:
        default_func = 1 if dx10 else D3D9_LESS_EQUAL
        out.append((GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE))
        out.append((GL_TEXTURE_COMPARE_FUNC, COMPARISON.get(int(s.get("comparisonfunc", default_func)), 0x200)))
    return out


def unhonoured_states(states) -> list[str]:
    """What of a sampler's states the GL parameters above do not reproduce, one line each."""
    out = []
    for st in states:
        name, low, v = st["name"], st["name"].lower(), st["value"]
        shown = f"{name} = {st.get('text', v)}"
        if low in BINDING:
            continue
        if st.get("index") not in (None, 0):
            out.append(f"{name}[{st['index']}] addresses another sampler stage; it is not applied")
        elif isinstance(v, dict):
            out.append(f"{shown} refers to a parameter; Direct3D's default is used")
        elif low in _HARMLESS_AT:
            if v != _HARMLESS_AT[low]:
                out.append(f"{shown} is not honoured")
        elif low not in MAPPED:
            out.append(f"{shown} is not honoured")
        elif low in ("minfilter", "magfilter") and isinstance(v, int) and (v in _QUAD_FILTERS or v == 0):
            out.append(f"{shown} is drawn as {'Point' if v == 0 else 'Linear'}")
        elif low == "filter" and isinstance(v, int) and v & ~_D3D10_FILTER_BITS:
            out.append(f"{shown} is not honoured (drawn as {v & _D3D10_FILTER_BITS:#04x})")
    return out


def set_parameters(GL, sampler: int, params) -> None:
    """glSamplerParameter* for (pname, value) pairs: tuples as float vectors, floats, ints."""
    for pname, value in params:
        if isinstance(value, tuple):
            GL.glSamplerParameterfv(sampler, pname, np.array(value, "f4"))
        elif isinstance(value, float):
            GL.glSamplerParameterf(sampler, pname, value)
        else:
            GL.glSamplerParameteri(sampler, pname, value)


def is_dx10(sampler_type: str | None) -> bool:
    """A D3D10 state object (SamplerState, SamplerComparisonState), or no sampler at all (a
    texture read by Load or a DX10 method), rather than a D3D9 sampler1D/2D/3D/CUBE."""
    return sampler_type is None or sampler_type.startswith("Sampler")


def build_sampler(ctx, entry: dict, dx10: bool):
    """(a moderngl Sampler for a reflection sampler entry, warnings about what it cannot honour)."""
    shadow = "Shadow" in entry["glsl_type"]
    params = gl_sampler_parameters(entry["states"], dx10, shadow)
    who = f"sampler '{entry.get('sampler') or entry['glsl']}'"
    warnings = [f"{who}: {w}" for w in unhonoured_states(entry["states"])]
    if not _has_mirror_once(ctx) and any(v == GL_MIRROR_CLAMP_TO_EDGE for _, v in params):
        warnings.append(f"{who}: MirrorOnce addressing needs GL 4.4 or ARB_texture_mirror_clamp_to_edge; "
                        "clamped instead")
        params = [(p, GL_CLAMP_TO_EDGE if v == GL_MIRROR_CLAMP_TO_EDGE else v) for p, v in params]
    values = dict(params)
    aniso = float(values.pop(GL_TEXTURE_MAX_ANISOTROPY, 1.0))
    if aniso > max(ctx.max_anisotropy, 1.0):
        warnings.append(f"{who}: MaxAnisotropy {aniso:g} is above the driver's {ctx.max_anisotropy:g}")
    wraps = [values[p] for p in WRAPS]
    sampler = ctx.sampler(filter=(values.pop(GL_TEXTURE_MIN_FILTER), values.pop(GL_TEXTURE_MAG_FILTER)),
                          repeat_x=wraps[0] == GL_REPEAT, repeat_y=wraps[1] == GL_REPEAT,
                          repeat_z=wraps[2] == GL_REPEAT, anisotropy=aniso)
    for p, v in zip(WRAPS, wraps):  # moderngl knows REPEAT and CLAMP_TO_EDGE only
        if v in (GL_REPEAT, GL_CLAMP_TO_EDGE):
            values.pop(p)
    set_parameters(gl(), sampler._glo, values.items())  # moderngl keeps a sampler's GL name private
    return sampler, warnings


def _has_mirror_once(ctx) -> bool:
    return ctx.version_code >= 440 or bool({"GL_ARB_texture_mirror_clamp_to_edge", "GL_EXT_texture_mirror_clamp"}
                                           & set(ctx.extensions))
