"""THE table of SAS semantics the runtime binds, and the light annotations FX Composer read.

Semantics match case-insensitively.  Each matrix semantic has its Inverse, Transpose and
InverseTranspose forms (`WorldViewProjectionInverseTranspose`, ...); `Object = "PointLight0"`
style annotations pick a light of the rig, and the semantic of such a parameter (Position,
Direction, Diffuse / Color, ...) picks what of it.
"""

from __future__ import annotations

import re

import numpy as np

from .scene import Scene

# the base matrices, as functions of (scene, aspect)
_BASE = {
    "WORLD": lambda s, a: s.world,
    "VIEW": lambda s, a: s.camera.view(),
    "PROJECTION": lambda s, a: s.camera.projection(a),
    "WORLDVIEW": lambda s, a: s.world @ s.camera.view(),
    "VIEWPROJECTION": lambda s, a: s.camera.view() @ s.camera.projection(a),
    "WORLDVIEWPROJECTION": lambda s, a: s.world @ s.camera.view() @ s.camera.projection(a),
}
_FORMS = {"": lambda m: m, "INVERSE": np.linalg.inv, "TRANSPOSE": np.transpose,
          "INVERSETRANSPOSE": lambda m: np.linalg.inv(m).T}
# spellings effects use for the same thing
_ALIASES = {"WORLDVIEWPROJ": "WORLDVIEWPROJECTION", "VIEWPROJ": "VIEWPROJECTION", "PROJ": "PROJECTION",
            "WORLDINVERSETRANSPOSE": "WORLDINVERSETRANSPOSE", "VIEWI": "VIEWINVERSE",
            "WORLDIT": "WORLDINVERSETRANSPOSE", "WORLDVIEWIT": "WORLDVIEWINVERSETRANSPOSE",
            "VIEWIT": "VIEWINVERSETRANSPOSE"}


def matrix_for(semantic: str, scene: Scene, aspect: float) -> np.ndarray | None:
    """The matrix a SAS matrix semantic stands for, or None when it is not one."""
    key = semantic.upper()
    key = _ALIASES.get(key, key)
    for form in ("INVERSETRANSPOSE", "INVERSE", "TRANSPOSE", ""):
        if key.endswith(form) and key[: len(key) - len(form)] in _BASE:
            return _FORMS[form](_BASE[key[: len(key) - len(form)]](scene, aspect))
    return None


_LIGHT_OBJECT = re.compile(r"(?:point|spot|directional|dir)?light(\d*)\Z", re.I)


def light_value(semantic: str | None, object_name: str, scene: Scene):
    """A light parameter (`Object = "PointLight0"`, semantic Position/Direction/Color)."""
    m = _LIGHT_OBJECT.match(object_name.strip())
    if not m:
        return None
    index = int(m.group(1) or 0)
    if index >= len(scene.lights):
        return None
    light = scene.lights[index]
    s = (semantic or "").upper()
    if s in ("POSITION", "LIGHTPOSITION"):
        return np.array([*light.position, 1.0])
    if s in ("DIRECTION", "LIGHTDIRECTION"):
        return np.array([*light.direction, 0.0])
    if s in ("DIFFUSE", "COLOR", "SPECULAR", "LIGHTCOLOR"):
        return np.array([*light.color, 1.0]) * light.intensity
    return None


def scalar_for(semantic: str, scene: Scene, size: tuple[int, int]):
    """Time, viewport, camera, reset and mouse semantics (reference/DXSAS.md §2.3); None when the
    semantic is not one of them.  The mouse never presses: renders are deterministic."""
    s = semantic.upper()
    if s in ("TIME", "TIMENOW"):
        return scene.time
    if s in ("ELAPSEDTIME", "TIMEELAPSED"):
        return scene.elapsed
    if s in ("VIEWPORTPIXELSIZE", "VIEWPORTSIZE", "RENDERTARGETDIMENSIONS"):
        return np.array(size, "f8")
    if s in ("CAMERAPOSITION", "VIEWPOSITION", "EYEPOSITION", "WORLD_CAMERA_POSITION"):
        return np.array([*scene.camera.position, 1.0])
    if s == "FXCOMPOSER_RESETPULSE":
        return scene.frame == 0
    if s == "MOUSEPOSITION":
        return np.array([*scene.mouse, 0.0])
    if s == "LEFTMOUSEDOWN":
        return np.array([*scene.mouse, 0.0, 0.0])
    return None
