"""The GL library's queries: glGet{Boolean,Integer,Float,Double}v, glGetLight*,
glGetMaterial*, glIsEnabled, glGetError and glGetString, answered from the modelled
state (a parameter the importer does not model is GL_INVALID_ENUM, as GL answers an
unknown one)."""
from __future__ import annotations

from typing import Callable

import numpy as np

from ...gl.enums import (GL_AMBIENT, GL_BACK, GL_CONSTANT_ATTENUATION, GL_DIFFUSE, GL_EMISSION, GL_FRONT,
                         GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_LIGHT0, GL_LIGHT_MODEL_AMBIENT,
                         GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                         GL_LINEAR_ATTENUATION, GL_MODELVIEW, GL_POSITION, GL_PROJECTION, GL_QUADRATIC_ATTENUATION,
                         GL_SEPARATE_SPECULAR_COLOR, GL_SHADE_MODEL, GL_SHININESS, GL_SINGLE_COLOR, GL_SPECULAR,
                         GL_SPOT_CUTOFF, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_TEXTURE, MAX_CLIP_PLANES, MAX_LIGHTS,
                         MODELVIEW_STACK_DEPTH, PROJECTION_STACK_DEPTH)
from .display_lists import MAX_LIST_NESTING
from .gl_entry_points import STATE_CAPABILITIES, capability_kind, is_light
from .gl_fog import fog_in_force
from .gl_values import c_string, round_to_float32

GL_STRINGS = {0x1F00: "Legacy GL Lighting", 0x1F01: "Legacy GL Lighting script importer",  # vendor, renderer
              0x1F02: "1.3 Legacy GL Lighting", 0x1F03: ""}                                # version, extensions
_LIGHT_FIELDS = {GL_AMBIENT: ("ambient", "color"), GL_DIFFUSE: ("diffuse", "color"),
                 GL_SPECULAR: ("specular", "color"), GL_POSITION: ("position", "float"),
                 GL_SPOT_DIRECTION: ("spot_direction", "float"),
                 GL_SPOT_EXPONENT: ("spot_exponent", "float"), GL_SPOT_CUTOFF: ("spot_cutoff", "float"),
                 GL_CONSTANT_ATTENUATION: ("constant_attenuation", "float"),
                 GL_LINEAR_ATTENUATION: ("linear_attenuation", "float"),
                 GL_QUADRATIC_ATTENUATION: ("quadratic_attenuation", "float")}
_MATERIAL_FIELDS = {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                    GL_EMISSION: "emission", GL_SHININESS: "shininess"}


# How a queried (value, kind) pair becomes the type each glGet variant returns.
def as_float(value, kind):
    return round_to_float32(float(value))


def as_double(value, kind):
    return float(value)


def as_int(value, kind):
    if value != value:
        return 0
    if kind == "color":  # colours map linearly onto the integer range
        value = value * 2147483647.0
    return int(max(-2**31, min(2**31 - 1, round(max(-3e9, min(3e9, value))))))


def as_bool(value, kind):
    return int(value != 0)


class GLQueries:
    """The query entry points of one ``GLLibrary``."""

    def __init__(self, library) -> None:
        self._library = library
        self.state = library.state

    def functions(self) -> dict[str, Callable]:
        state = self.state

        def getter(name, convert):
            def call(pname, pointer):
                values = self.query(pname, name)
                if values is not None:
                    store(name, pointer, [convert(v, kind) for v, kind in values])
            return call

        def parameter_getter(name, values_of, convert):
            """glGetLight* and glGetMaterial*: (light or face, pname, array)."""
            def call(which, pname, pointer):
                values = values_of(which, pname, name)
                if values is not None:
                    store(name, pointer, [convert(v, kind) for v, kind in values])
            return call

        store = self._library.store
        light, material = self.light_values, self.material_values
        return {
            "glGetFloatv": getter("glGetFloatv", as_float), "glGetDoublev": getter("glGetDoublev", as_double),
            "glGetIntegerv": getter("glGetIntegerv", as_int), "glGetBooleanv": getter("glGetBooleanv", as_bool),
            "glGetLightfv": parameter_getter("glGetLightfv", light, as_float),
            "glGetLightiv": parameter_getter("glGetLightiv", light, as_int),
            "glGetMaterialfv": parameter_getter("glGetMaterialfv", material, as_float),
            "glGetMaterialiv": parameter_getter("glGetMaterialiv", material, as_int),
            "glGetError": state.glGetError,
            "glIsEnabled": self.is_enabled,
            "glGetString": self.get_string,
        }

    def get_string(self, name: int):
        text = GL_STRINGS.get(name)
        if text is None:
            self.state._error(GL_INVALID_ENUM, "glGetString", f"invalid name {name:#x}")
            return None
        return c_string(text)

    def is_enabled(self, cap: int) -> int:
        client = self._library.arrays.is_enabled(cap)    # the vertex arrays' client state
        if client is not None:
            return int(client)
        evaluator = self._library.evaluators.is_enabled(cap)
        if evaluator is not None:
            return int(evaluator)
        kind = capability_kind(cap)
        if kind == "tracked":
            return int(cap in self._library.unmodelled.enabled)
        if kind == "refused":  # enabling one is refused: it is never on
            return 0
        if is_light(cap) or cap in STATE_CAPABILITIES:
            return int(self.state.glIsEnabled(cap))
        self.state._error(GL_INVALID_ENUM, "glIsEnabled", f"unknown capability {cap:#x}")
        return 0

    def query(self, pname: int, function: str) -> list[tuple[float, str]] | None:
        """glGet's values for ``pname`` as (value, kind) pairs; None (and GL_INVALID_ENUM)
        for a parameter the importer does not model."""
        state, library, lists = self.state, self._library, self._library.lists
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, function, "not allowed between glBegin and glEnd")
            return None

        def matrix(m):
            return [(v, "float") for v in np.asarray(m).T.reshape(16)]

        def fog():
            return fog_in_force(library.unmodelled)

        def blend_factors():
            setting = library.unmodelled.settings.get("blend_func")
            return (1, 0) if setting is None else setting.value  # GL_ONE, GL_ZERO

        if is_light(pname) or pname in STATE_CAPABILITIES or capability_kind(pname) == "tracked":
            return [(self.is_enabled(pname), "bool")]
        table = {
            0x0BA6: lambda: matrix(state.modelview),                        # GL_MODELVIEW_MATRIX
            0x0BA7: lambda: matrix(state.projection),                       # GL_PROJECTION_MATRIX
            0x0BA8: lambda: matrix(state.stacks[GL_TEXTURE][-1]),          # GL_TEXTURE_MATRIX
            0x0BA2: lambda: [(v, "int") for v in library.viewport],            # GL_VIEWPORT
            0x0B00: lambda: [(v, "color") for v in state.current_color],    # GL_CURRENT_COLOR
            0x0B02: lambda: [(v, "float") for v in state.current_normal],   # GL_CURRENT_NORMAL
            0x0C22: lambda: [(v, "color") for v in library.clear_color],       # GL_COLOR_CLEAR_VALUE
            0x0BA0: lambda: [(state.matrix_mode, "int")],                   # GL_MATRIX_MODE
            GL_SHADE_MODEL: lambda: [(state.shade_model, "int")],
            0x0B46: lambda: [(state.front_face, "int")],                    # GL_FRONT_FACE
            0x0B45: lambda: [(state.cull_face_mode, "int")],                # GL_CULL_FACE_MODE
            0x0D31: lambda: [(MAX_LIGHTS, "int")],                          # GL_MAX_LIGHTS
            0x0D32: lambda: [(MAX_CLIP_PLANES, "int")],                     # GL_MAX_CLIP_PLANES
            0x0BA3: lambda: [(len(state.stacks[GL_MODELVIEW]), "int")],     # GL_MODELVIEW_STACK_DEPTH
            0x0BA4: lambda: [(len(state.stacks[GL_PROJECTION]), "int")],    # GL_PROJECTION_STACK_DEPTH
            0x0D36: lambda: [(MODELVIEW_STACK_DEPTH, "int")],               # GL_MAX_MODELVIEW_STACK_DEPTH
            0x0D38: lambda: [(PROJECTION_STACK_DEPTH, "int")],              # GL_MAX_PROJECTION_STACK_DEPTH
            GL_LIGHT_MODEL_AMBIENT: lambda: [(v, "color") for v in state.light_model.ambient],
            GL_LIGHT_MODEL_LOCAL_VIEWER: lambda: [(int(state.light_model.local_viewer), "int")],
            GL_LIGHT_MODEL_TWO_SIDE: lambda: [(int(state.light_model.two_side), "int")],
            GL_LIGHT_MODEL_COLOR_CONTROL: lambda: [(GL_SEPARATE_SPECULAR_COLOR if state.light_model.separate_specular
                                                    else GL_SINGLE_COLOR, "int")],
            0x0B55: lambda: [(state.color_material_face, "int")],           # GL_COLOR_MATERIAL_FACE
            0x0B56: lambda: [(state.color_material_mode, "int")],           # GL_COLOR_MATERIAL_PARAMETER
            0x0B32: lambda: [(lists.base, "int")],                     # GL_LIST_BASE
            0x0B33: lambda: [(lists.recording_name, "int")],           # GL_LIST_INDEX
            0x0B30: lambda: [(lists.recording_mode, "int")],           # GL_LIST_MODE
            0x0B31: lambda: [(MAX_LIST_NESTING, "int")],                    # GL_MAX_LIST_NESTING
            0x0B65: lambda: [(fog().mode, "int")],                          # GL_FOG_MODE
            0x0B62: lambda: [(fog().density, "float")],                     # GL_FOG_DENSITY
            0x0B63: lambda: [(fog().start, "float")],                       # GL_FOG_START
            0x0B64: lambda: [(fog().end, "float")],                         # GL_FOG_END
            0x0B66: lambda: [(v, "color") for v in fog().color],            # GL_FOG_COLOR
            0x0BE1: lambda: [(blend_factors()[0], "int")],                  # GL_BLEND_SRC
            0x0BE0: lambda: [(blend_factors()[1], "int")],                  # GL_BLEND_DST
        }
        produce = table.get(pname)
        if produce is None:
            arrays = library.arrays.query(pname)          # the vertex arrays' client state
            if arrays is not None:
                return arrays
            evaluators = library.evaluators.query(pname)  # the evaluators' enables and grids
            if evaluators is not None:
                return evaluators
            state._error(GL_INVALID_ENUM, function, f"parameter {pname:#x} is not one the importer models")
            return None
        if pname in (0x0B00, 0x0B02):
            state.flush_current()  # Mesa's glGet flushes the current values first (EXTRA_FLUSH_CURRENT)
        return produce()

    def light_values(self, light: int, pname: int, function: str):
        state = self.state
        index = light - GL_LIGHT0
        if not 0 <= index < MAX_LIGHTS:
            state._error(GL_INVALID_ENUM, function, f"unknown light {light:#x}")
            return None
        if pname not in _LIGHT_FIELDS:
            state._error(GL_INVALID_ENUM, function, f"unknown light parameter {pname:#x}")
            return None
        attribute, kind = _LIGHT_FIELDS[pname]
        value = getattr(state.lights[index], attribute)
        return [(v, kind) for v in (value if isinstance(value, tuple) else (value,))]

    def material_values(self, face: int, pname: int, function: str):
        state = self.state
        side = {GL_FRONT: "front", GL_BACK: "back"}.get(face)
        if side is None:
            state._error(GL_INVALID_ENUM, function, f"invalid face {face:#x} (GL_FRONT or GL_BACK)")
            return None
        if pname not in _MATERIAL_FIELDS:
            state._error(GL_INVALID_ENUM, function, f"unknown material parameter {pname:#x}")
            return None
        state.flush_tracked_color()
        value = getattr(state.materials[side], _MATERIAL_FIELDS[pname])
        if isinstance(value, tuple):
            return [(v, "color") for v in value]
        return [(value, "float")]
