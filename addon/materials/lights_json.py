"""A small JSON of GL lights, the light model and a camera, to preview an asset with the GL look.

``./legacygl render MODEL.obj --lights LIGHTS.json`` reads it. Every key is optional::

    {"format": "legacy-gl-lights", "version": 1,
     "window": [200, 200],                       # pixels (default 200 × 200)
     "clear_color": [0, 0, 0, 0],
     "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0],   # gluLookAt
                "perspective": {"fovy": 40, "near": 1, "far": 20}},      # gluPerspective (aspect: the window's)
               # or "ortho": {"left": …, "right": …, "bottom": …, "top": …, "near": …, "far": …}
     "light_model": {"ambient": [0.2, 0.2, 0.2, 1], "local_viewer": false, "two_side": false,
                     "separate_specular": false},
     "normalize": true,                          # GL_NORMALIZE (default on)
     "lights": [{"space": "world",               # or "eye": given before gluLookAt
                 "ambient": [0, 0, 0, 1], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1],
                 "position": [0, 0, 1, 0], "spot_direction": [0, 0, -1], "spot_exponent": 0,
                 "spot_cutoff": 180, "constant_attenuation": 1, "linear_attenuation": 0,
                 "quadratic_attenuation": 0}]}

A light's absent keys take GL_LIGHT0's defaults for the first light and GL_LIGHT1–7's for the
others (glLightfv's initial values); ``"lights"`` absent is GL's default light 0 alone; at most 8.
"world" lights are set after gluLookAt (as a program setting them in display() after its view),
"eye" ones before it. Without ``camera`` the renderer frames the model (:func:`framing_camera`).
The values go through ``GLState`` exactly as the equivalent GL calls, so a C program making
those calls (``LightsSetup.c_calls``) lights as this does. Unknown keys, wrong types and values
GL refuses are ``LightsError`` (the caller exits 2).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..gl.enums import (GL_AMBIENT, GL_CONSTANT_ATTENUATION, GL_DIFFUSE, GL_LIGHT0, GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT,
                        GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                        GL_LINEAR_ATTENUATION, GL_MODELVIEW, GL_NO_ERROR, GL_NORMALIZE, GL_POSITION, GL_PROJECTION,
                        GL_QUADRATIC_ATTENUATION, GL_SEPARATE_SPECULAR_COLOR, GL_SINGLE_COLOR, GL_SPECULAR,
                        GL_SPOT_CUTOFF, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, MAX_LIGHTS)
from ..gl.state import GLState, LightModel

FORMAT = "legacy-gl-lights"
VERSION = 1
DEFAULT_WINDOW = (200, 200)
_TOP_KEYS = {"format", "version", "window", "clear_color", "camera", "light_model", "lights", "normalize"}
_CAMERA_KEYS = {"eye", "center", "up", "perspective", "ortho"}
_PERSPECTIVE_KEYS = ("fovy", "near", "far")
_ORTHO_KEYS = ("left", "right", "bottom", "top", "near", "far")
_MODEL_KEYS = {"ambient", "local_viewer", "two_side", "separate_specular"}
# light key -> (GL parameter, component count)
_LIGHT_PARAMETERS = {"ambient": (GL_AMBIENT, 4), "diffuse": (GL_DIFFUSE, 4), "specular": (GL_SPECULAR, 4),
                     "position": (GL_POSITION, 4), "spot_direction": (GL_SPOT_DIRECTION, 3),
                     "spot_exponent": (GL_SPOT_EXPONENT, 1), "spot_cutoff": (GL_SPOT_CUTOFF, 1),
                     "constant_attenuation": (GL_CONSTANT_ATTENUATION, 1),
                     "linear_attenuation": (GL_LINEAR_ATTENUATION, 1),
                     "quadratic_attenuation": (GL_QUADRATIC_ATTENUATION, 1)}


class LightsError(ValueError):
    """``where`` names the offending field, e.g. ``lights[1].position``."""
    def __init__(self, path: str, where: str, message: str):
        super().__init__(f"{path}: {where or 'file'}: {message}")


@dataclass(frozen=True)
class Camera:
    eye: tuple[float, float, float]
    center: tuple[float, float, float]
    up: tuple[float, float, float]
    perspective: tuple[float, float, float] | None = None   # fovy, near, far
    ortho: tuple[float, ...] | None = None                  # left, right, bottom, top, near, far


@dataclass(frozen=True)
class LightsSetup:
    window: tuple[int, int]
    clear_color: tuple[float, float, float, float]
    camera: Camera | None
    model: LightModel
    normalize: bool
    lights: tuple[dict, ...]   # each: "space" and the GL parameters given, as read

    def gl_state(self, camera: Camera) -> GLState:
        """The GL state the calls leave: projection, view and the lights (eye space), as Mesa would."""
        gl = GLState()
        width, height = self.window
        gl.glMatrixMode(GL_PROJECTION)
        if camera.perspective is not None:
            fovy, near, far = camera.perspective
            gl.gluPerspective(fovy, width / height, near, far)
        else:
            gl.glOrtho(*camera.ortho)
        gl.glMatrixMode(GL_MODELVIEW)
        for space in ("eye", "world"):
            if space == "world":
                gl.gluLookAt(*camera.eye, *camera.center, *camera.up)
            for index, light in enumerate(self.lights):
                if light["space"] == space:
                    for key, (parameter, _) in _LIGHT_PARAMETERS.items():
                        if key in light:
                            gl.glLightfv(GL_LIGHT0 + index, parameter, light[key])
        for index in range(MAX_LIGHTS):
            (gl.glEnable if index < len(self.lights) else gl.glDisable)(GL_LIGHT0 + index)
        gl.glEnable(GL_LIGHTING)
        if self.normalize:
            gl.glEnable(GL_NORMALIZE)
        model = self.model
        gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model.ambient)
        gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, int(model.local_viewer))
        gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, int(model.two_side))
        gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                         GL_SEPARATE_SPECULAR_COLOR if model.separate_specular else GL_SINGLE_COLOR)
        return gl

    def c_calls(self, camera: Camera) -> str:
        """The same state as C (GL 1.x calls), for a reference program drawing the model."""
        width, height = self.window
        lines = ["glMatrixMode(GL_PROJECTION);", "glLoadIdentity();"]
        if camera.perspective is not None:
            fovy, near, far = camera.perspective
            lines.append(f"gluPerspective({fovy!r}, {width!r}.0 / {height!r}.0, {near!r}, {far!r});")
        else:
            lines.append("glOrtho({});".format(", ".join(repr(float(v)) for v in camera.ortho)))
        lines += ["glMatrixMode(GL_MODELVIEW);", "glLoadIdentity();"]
        for space in ("eye", "world"):
            if space == "world":
                lines.append("gluLookAt({});".format(", ".join(repr(float(v))
                                                              for v in (*camera.eye, *camera.center, *camera.up))))
            for index, light in enumerate(self.lights):
                if light["space"] != space:
                    continue
                for key, (_, count) in _LIGHT_PARAMETERS.items():
                    if key in light:
                        values = ", ".join(repr(float(v)) for v in light[key])
                        name = "GL_" + key.upper()
                        lines.append(f"{{ GLfloat v[] = {{{values}}}; glLightfv(GL_LIGHT{index}, {name}, v); }}")
        lines += [f"glEnable(GL_LIGHT{index});" for index in range(len(self.lights))]
        if not self.lights:
            lines.append("glDisable(GL_LIGHT0);")
        model = self.model
        lines.append("{ GLfloat v[] = {%s}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v); }"
                     % ", ".join(repr(float(v)) for v in model.ambient))
        lines.append(f"glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, {int(model.local_viewer)});")
        lines.append(f"glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, {int(model.two_side)});")
        if model.separate_specular:
            lines.append("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);")
        if self.normalize:
            lines.append("glEnable(GL_NORMALIZE);")
        return "\n".join(lines)


def framing_camera(low, high) -> Camera:
    """A perspective camera on +Z looking at the box's centre, 40° high, the box inside."""
    low, high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
    centre = (low + high) / 2.0
    radius = max(float(np.linalg.norm(high - low)) / 2.0, 1e-3)
    distance = radius / math.sin(math.radians(20.0)) * 1.05
    eye = centre + np.array([0.0, 0.0, distance])
    return Camera(tuple(map(float, eye)), tuple(map(float, centre)), (0.0, 1.0, 0.0),
                  perspective=(40.0, distance - radius * 1.1, distance + radius * 1.1))


# -- reading ----------------------------------------------------------------------------------
class _Fields:
    def __init__(self, path: Path):
        self.path = str(path)

    def fail(self, where: str, message: str):
        raise LightsError(self.path, where, message)

    def keys(self, value, allowed: set, where: str) -> dict:
        if not isinstance(value, dict):
            self.fail(where, "must be an object")
        unknown = sorted(set(value) - allowed)
        if unknown:
            self.fail(where, f"unknown key{'s' if len(unknown) > 1 else ''} {', '.join(unknown)} "
                             f"(known: {', '.join(sorted(allowed))})")
        return value

    def numbers(self, value, count: int, where: str) -> tuple[float, ...]:
        if count == 1 and not isinstance(value, list):
            value = [value]
        if not isinstance(value, list) or len(value) != count or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value):
            self.fail(where, f"must be {'a finite number' if count == 1 else f'{count} finite numbers'}")
        return tuple(float(v) for v in value)

    def flag(self, value, where: str) -> bool:
        if not isinstance(value, bool):
            self.fail(where, "must be true or false")
        return value


def _camera(fields: _Fields, plain) -> Camera | None:
    if plain is None:
        return None
    plain = fields.keys(plain, _CAMERA_KEYS, "camera")
    points = {key: fields.numbers(plain.get(key, default), 3, f"camera.{key}")
              for key, default in (("eye", [0, 0, 5]), ("center", [0, 0, 0]), ("up", [0, 1, 0]))}
    if ("perspective" in plain) == ("ortho" in plain):
        fields.fail("camera", "needs exactly one of perspective and ortho")
    if "perspective" in plain:
        given = fields.keys(plain["perspective"], set(_PERSPECTIVE_KEYS), "camera.perspective")
        missing = [k for k in _PERSPECTIVE_KEYS if k not in given]
        if missing:
            fields.fail("camera.perspective", f"needs {', '.join(missing)}")
        fovy, near, far = (fields.numbers(given[k], 1, f"camera.perspective.{k}")[0] for k in _PERSPECTIVE_KEYS)
        if not (0.0 < fovy < 180.0 and 0.0 < near < far):
            fields.fail("camera.perspective", "needs 0 < fovy < 180 and 0 < near < far")
        return Camera(**points, perspective=(fovy, near, far))
    given = fields.keys(plain["ortho"], set(_ORTHO_KEYS), "camera.ortho")
    missing = [k for k in _ORTHO_KEYS if k not in given]
    if missing:
        fields.fail("camera.ortho", f"needs {', '.join(missing)}")
    values = tuple(fields.numbers(given[k], 1, f"camera.ortho.{k}")[0] for k in _ORTHO_KEYS)
    if values[0] == values[1] or values[2] == values[3] or values[4] == values[5]:
        fields.fail("camera.ortho", "an empty volume (left = right, bottom = top or near = far)")
    return Camera(**points, ortho=values)


def _light(fields: _Fields, plain, index: int) -> dict:
    where = f"lights[{index}]"
    plain = fields.keys(plain, set(_LIGHT_PARAMETERS) | {"space"}, where)
    light = {"space": plain.get("space", "world")}
    if light["space"] not in ("world", "eye"):
        fields.fail(f"{where}.space", "must be \"world\" or \"eye\"")
    for key, (_, count) in _LIGHT_PARAMETERS.items():
        if key in plain:
            light[key] = fields.numbers(plain[key], count, f"{where}.{key}")
    exponent, cutoff = light.get("spot_exponent", (0.0,))[0], light.get("spot_cutoff", (180.0,))[0]
    if not 0.0 <= exponent <= 128.0:
        fields.fail(f"{where}.spot_exponent", "must be 0 to 128 (GL_INVALID_VALUE otherwise)")
    if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
        fields.fail(f"{where}.spot_cutoff", "must be 0 to 90, or 180 (GL_INVALID_VALUE otherwise)")
    for key in ("constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
        if light.get(key, (0.0,))[0] < 0.0:
            fields.fail(f"{where}.{key}", "must not be negative (GL_INVALID_VALUE otherwise)")
    return light


def lights_from_json(plain, path: Path | str = "lights.json") -> LightsSetup:
    fields = _Fields(Path(path))
    plain = fields.keys(plain, _TOP_KEYS, "")
    if plain.get("format", FORMAT) != FORMAT:
        fields.fail("format", f"must be {FORMAT!r}")
    if plain.get("version", VERSION) != VERSION:
        fields.fail("version", f"this reads version {VERSION}")
    window = plain.get("window", list(DEFAULT_WINDOW))
    if not (isinstance(window, list) and len(window) == 2 and all(
            isinstance(n, int) and not isinstance(n, bool) and 1 <= n <= 16384 for n in window)):
        fields.fail("window", "must be [width, height], whole numbers from 1 to 16384")
    clear = fields.numbers(plain.get("clear_color", [0, 0, 0, 0]), 4, "clear_color")
    model_plain = fields.keys(plain.get("light_model", {}), _MODEL_KEYS, "light_model")
    model = LightModel(
        ambient=fields.numbers(model_plain.get("ambient", list(LightModel().ambient)), 4, "light_model.ambient"),
        **{key: fields.flag(model_plain.get(key, False), f"light_model.{key}")
           for key in ("local_viewer", "two_side", "separate_specular")})
    lights_plain = plain.get("lights", [{}])
    if not isinstance(lights_plain, list) or len(lights_plain) > MAX_LIGHTS:
        fields.fail("lights", f"must be a list of at most {MAX_LIGHTS} lights")
    lights = tuple(_light(fields, light, index) for index, light in enumerate(lights_plain))
    setup = LightsSetup(tuple(window), clear, _camera(fields, plain.get("camera")), model,
                        fields.flag(plain.get("normalize", True), "normalize"), lights)
    gl = setup.gl_state(setup.camera or framing_camera((-1, -1, -1), (1, 1, 1)))
    if gl.errors or gl.pending_error != GL_NO_ERROR:
        fields.fail("", f"GL refuses it: {gl.errors[0] if gl.errors else gl.pending_error}")
    return setup


def read_lights(path: Path) -> LightsSetup:
    """The file's setup; ``LightsError`` for anything malformed (OSError if it cannot be read)."""
    path = Path(path)
    try:
        plain = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as error:
        raise LightsError(str(path), f"line {error.lineno} column {error.colno}", error.msg) from None
    return lights_from_json(plain, path)
