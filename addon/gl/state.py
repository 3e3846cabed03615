"""The GL 1.x state machine for everything lighting touches.

Methods are named after the GL entry points they model (``glLightfv``...), so an
interpreter or a test can replay a call list verbatim. Values are kept as GL
keeps them: float32, light positions and spot directions already in eye
coordinates (transformed by the modelview in force at the call). Invalid calls
record GL's error and change nothing, as Mesa does.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from . import matrices
from .enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_CCW, GL_COLOR_INDEXES, GL_COLOR_MATERIAL,
                    GL_CONSTANT_ATTENUATION, GL_CULL_FACE, GL_CW, GL_DEPTH_TEST, GL_DIFFUSE, GL_EMISSION, GL_FLAT,
                    GL_FRONT, GL_FRONT_AND_BACK, GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LIGHT0,
                    GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
                    GL_LIGHT_MODEL_TWO_SIDE, GL_LINEAR_ATTENUATION, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP,
                    GL_MODELVIEW, GL_NORMALIZE, GL_NO_ERROR, GL_POINTS, GL_POLYGON, GL_POSITION, GL_PROJECTION,
                    GL_QUADRATIC_ATTENUATION, GL_QUADS, GL_QUAD_STRIP, GL_RESCALE_NORMAL, GL_SEPARATE_SPECULAR_COLOR,
                    GL_SHININESS, GL_SINGLE_COLOR, GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION,
                    GL_SPOT_EXPONENT, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_TEXTURE, GL_TRIANGLES, GL_TRIANGLE_FAN,
                    GL_TRIANGLE_STRIP, MAX_LIGHTS, MODELVIEW_STACK_DEPTH, PROJECTION_STACK_DEPTH, TEXTURE_STACK_DEPTH)
from .enums import GL_CLIP_PLANE0, MAX_CLIP_PLANES

Vec4 = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]

_INT_TO_UNIT = 1.0 / 2147483647.0  # GL maps integer colour components linearly onto [-1, 1]


def _overflow_is_a_result() -> np.errstate:
    """Beyond float32's range Mesa's float maths gives ±inf (and inf × 0 gives NaN): a result,
    not a fault, so numpy must not warn about it."""
    return np.errstate(over="ignore", invalid="ignore")


def round_to_float32(value) -> float:
    """A value as GL stores it (float32; ±inf beyond its range), handed back as a Python float."""
    with _overflow_is_a_result():
        return float(np.float32(value))


def f32_tuple(values, count: int) -> tuple:
    with _overflow_is_a_result():
        return tuple(float(v) for v in np.asarray(values[:count], dtype=np.float64).astype(np.float32))


@dataclass(frozen=True)
class LightSource:
    """One light's parameters; position and spot direction in eye coordinates."""
    ambient: Vec4 = (0.0, 0.0, 0.0, 1.0)
    diffuse: Vec4 = (0.0, 0.0, 0.0, 1.0)
    specular: Vec4 = (0.0, 0.0, 0.0, 1.0)
    position: Vec4 = (0.0, 0.0, 1.0, 0.0)
    spot_direction: Vec3 = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0
    enabled: bool = False

    @property
    def is_directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def is_spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def spot_cos_cutoff(self) -> float:
        """The cone's cosine as Mesa keeps it: float32, clamped at 0."""
        return max(round_to_float32(math.cos(self.spot_cutoff * math.pi / 180.0)), 0.0)

    @property
    def is_attenuated(self) -> bool:
        return (self.constant_attenuation, self.linear_attenuation,
                self.quadratic_attenuation) != (1.0, 0.0, 0.0)


@dataclass(frozen=True)
class Material:
    ambient: Vec4 = f32_tuple((0.2, 0.2, 0.2, 1.0), 4)  # float32, as GL holds them
    diffuse: Vec4 = f32_tuple((0.8, 0.8, 0.8, 1.0), 4)
    specular: Vec4 = (0.0, 0.0, 0.0, 1.0)
    emission: Vec4 = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass(frozen=True)
class LightModel:
    ambient: Vec4 = f32_tuple((0.2, 0.2, 0.2, 1.0), 4)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False


@dataclass(frozen=True)
class LightingSetup:
    """Everything the lighting equation reads, frozen at one moment of drawing."""
    lighting: bool = False
    lights: tuple[LightSource, ...] = ()
    front: Material = Material()
    back: Material = Material()
    model: LightModel = LightModel()
    color_material: tuple[int, int] | None = None  # (face, mode) while GL_COLOR_MATERIAL is on
    normalize: bool = False
    rescale_normal: bool = False

    @property
    def enabled_lights(self) -> tuple[tuple[int, LightSource], ...]:
        return tuple((i, light) for i, light in enumerate(self.lights) if light.enabled)


def default_lights() -> list[LightSource]:
    white = (1.0, 1.0, 1.0, 1.0)
    return [LightSource(diffuse=white, specular=white)] + [LightSource() for _ in range(MAX_LIGHTS - 1)]


@dataclass
class GLErrorRecord:
    code: int
    function: str
    message: str
    position: tuple | None  # (file, line, column) of the call, when the caller set one

    def __str__(self) -> str:
        where = ""
        if self.position:
            where = ":".join(str(part) for part in self.position if part is not None) + ": "
        return f"{where}{self.function}: {ERROR_NAMES.get(self.code, hex(self.code))}: {self.message}"


ERROR_NAMES = {GL_INVALID_ENUM: "GL_INVALID_ENUM", GL_INVALID_VALUE: "GL_INVALID_VALUE",
               GL_INVALID_OPERATION: "GL_INVALID_OPERATION", GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW",
               GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW"}


@dataclass
class Primitive:
    """One glBegin/glEnd: object-space vertices with the state each was given."""
    mode: int
    positions: np.ndarray        # (N, 4) object coordinates
    normals: np.ndarray          # (N, 3) raw, as glNormal gave them
    colors: np.ndarray           # (N, 4) current colour at each vertex
    setup_index: np.ndarray      # (N,) index into ``setups``
    setups: list[LightingSetup]
    modelview: np.ndarray
    projection: np.ndarray
    shade_model: int
    front_face: int
    cull_face: int | None        # the culled face while GL_CULL_FACE is on
    position: tuple | None       # where glBegin was called
    depth_test: bool = False     # GL_DEPTH_TEST enabled at glEnd
    # (P, 4) the eye-space user clip planes enabled at glEnd, in plane order; None: none enabled
    clip_planes: np.ndarray | None = None


_LIGHT_VECTOR_PARAMS = {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular"}
_LIGHT_SCALAR_PARAMS = {GL_SPOT_EXPONENT: "spot_exponent", GL_SPOT_CUTOFF: "spot_cutoff",
                        GL_CONSTANT_ATTENUATION: "constant_attenuation",
                        GL_LINEAR_ATTENUATION: "linear_attenuation",
                        GL_QUADRATIC_ATTENUATION: "quadratic_attenuation"}
_MATERIAL_COLOR_PARAMS = {GL_AMBIENT: ("ambient",), GL_DIFFUSE: ("diffuse",),
                          GL_SPECULAR: ("specular",), GL_EMISSION: ("emission",),
                          GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}
FACES = {GL_FRONT: ("front",), GL_BACK: ("back",), GL_FRONT_AND_BACK: ("front", "back")}
# The material properties glColorMaterial's mode makes track the current colour.
TRACKED_PROPERTIES = {GL_AMBIENT: ("ambient",), GL_DIFFUSE: ("diffuse",), GL_SPECULAR: ("specular",),
                      GL_EMISSION: ("emission",), GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}
_CAPABILITIES = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                 GL_CULL_FACE, GL_DEPTH_TEST}
_CLIP_PLANES = frozenset(range(GL_CLIP_PLANE0, GL_CLIP_PLANE0 + MAX_CLIP_PLANES))
_PRIMITIVES = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
               GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON}
_STACK_DEPTHS = {GL_MODELVIEW: MODELVIEW_STACK_DEPTH, GL_PROJECTION: PROJECTION_STACK_DEPTH,
                 GL_TEXTURE: TEXTURE_STACK_DEPTH}


@dataclass
class _OpenPrimitive:
    mode: int
    position: tuple | None
    positions: list = field(default_factory=list)
    normals: list = field(default_factory=list)
    colors: list = field(default_factory=list)
    setup_index: list = field(default_factory=list)
    setups: list = field(default_factory=list)


class GLState:
    """GL 1.x lighting, transform and primitive state, with the spec's defaults."""

    def __init__(self) -> None:
        self.lights: list[LightSource] = default_lights()
        self.materials = {"front": Material(), "back": Material()}
        self.light_model = LightModel()
        self.enabled: set[int] = set()
        self.color_material_face = GL_FRONT_AND_BACK
        self.color_material_mode = GL_AMBIENT_AND_DIFFUSE
        self.shade_model = GL_SMOOTH
        self.front_face = GL_CCW
        self.cull_face_mode = GL_BACK
        self.matrix_mode = GL_MODELVIEW
        self.stacks = {mode: [matrices.identity()] for mode in _STACK_DEPTHS}
        # glClipPlane's equations in eye coordinates (float32), GL's default (0, 0, 0, 0)
        self.clip_plane_equations: list[Vec4] = [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES
        self.current_color: Vec4 = (1.0, 1.0, 1.0, 1.0)
        self.current_normal: Vec3 = (0.0, 0.0, 1.0)
        self.errors: list[GLErrorRecord] = []
        self.pending_error = GL_NO_ERROR  # what glGetError reports next
        self.source_position: tuple | None = None  # set by the caller before each call
        self.primitives: list[Primitive] = []
        self._open: _OpenPrimitive | None = None
        self._setup_cache: LightingSetup | None = None

    # -- errors ---------------------------------------------------------------------------
    def _error(self, code: int, function: str, message: str) -> None:
        self.errors.append(GLErrorRecord(code, function, message, self.source_position))
        if self.pending_error == GL_NO_ERROR:
            self.pending_error = code

    def _outside_begin_end(self, function: str) -> bool:
        if self._open is not None:
            self._error(GL_INVALID_OPERATION, function, "not allowed between glBegin and glEnd")
            return False
        return True

    def glGetError(self) -> int:
        code, self.pending_error = self.pending_error, GL_NO_ERROR
        return code

    def _changed(self) -> None:
        self._setup_cache = None

    # -- enables --------------------------------------------------------------------------
    def _light_index(self, light: int) -> int | None:
        index = light - GL_LIGHT0
        return index if 0 <= index < MAX_LIGHTS else None

    def _set_capability(self, cap: int, on: bool, function: str) -> None:
        if not self._outside_begin_end(function):
            return
        if cap in _CLIP_PLANES:  # user clip planes: not part of the lighting setup
            (self.enabled.add if on else self.enabled.discard)(cap)
            return
        index = self._light_index(cap)
        if index is not None:
            self.lights[index] = replace(self.lights[index], enabled=on)
        elif cap in _CAPABILITIES:
            was_on = cap in self.enabled
            (self.enabled.add if on else self.enabled.discard)(cap)
            if cap == GL_COLOR_MATERIAL and on and not was_on:
                self._track_color(self.current_color)  # GL applies the current colour at once
        else:
            self._error(GL_INVALID_ENUM, function, f"unknown capability {cap:#x}")
            return
        self._changed()

    def glEnable(self, cap: int) -> None:
        self._set_capability(cap, True, "glEnable")

    def glDisable(self, cap: int) -> None:
        self._set_capability(cap, False, "glDisable")

    def glIsEnabled(self, cap: int) -> bool:
        index = self._light_index(cap)
        if index is not None:
            return self.lights[index].enabled
        return cap in self.enabled

    # -- lights ---------------------------------------------------------------------------
    def glLightfv(self, light: int, pname: int, params, integer: bool = False,
                  function: str = "glLightfv") -> None:
        if not self._outside_begin_end(function):
            return
        index = self._light_index(light)
        if index is None:
            self._error(GL_INVALID_ENUM, function, f"unknown light {light:#x}")
            return
        source = self.lights[index]
        modelview = self.stacks[GL_MODELVIEW][-1]
        if pname in _LIGHT_VECTOR_PARAMS:
            values = [v * _INT_TO_UNIT for v in params[:4]] if integer else params
            source = replace(source, **{_LIGHT_VECTOR_PARAMS[pname]: f32_tuple(values, 4)})
        elif pname == GL_POSITION:
            with _overflow_is_a_result():
                eye = modelview @ np.asarray(f32_tuple(params, 4), dtype=np.float64)
            source = replace(source, position=f32_tuple(eye, 4))
        elif pname == GL_SPOT_DIRECTION:
            with _overflow_is_a_result():
                eye = modelview[:3, :3] @ np.asarray(f32_tuple(params, 3), dtype=np.float64)
            source = replace(source, spot_direction=f32_tuple(eye, 3))
        elif pname in _LIGHT_SCALAR_PARAMS:
            value = round_to_float32(params[0])
            problem = _invalid_light_scalar(pname, value)
            if problem:
                self._error(GL_INVALID_VALUE, function, problem)
                return
            source = replace(source, **{_LIGHT_SCALAR_PARAMS[pname]: value})
        else:
            self._error(GL_INVALID_ENUM, function, f"unknown light parameter {pname:#x}")
            return
        self.lights[index] = source
        self._changed()

    def glLightf(self, light: int, pname: int, param: float) -> None:
        if pname not in _LIGHT_SCALAR_PARAMS and self._light_index(light) is not None:
            self._error(GL_INVALID_ENUM, "glLightf", f"parameter {pname:#x} takes a vector (use glLightfv)")
            return
        self.glLightfv(light, pname, [param], function="glLightf")

    def glLightiv(self, light: int, pname: int, params) -> None:
        self.glLightfv(light, pname, params, integer=True, function="glLightiv")

    def glLighti(self, light: int, pname: int, param: int) -> None:
        if pname not in _LIGHT_SCALAR_PARAMS and self._light_index(light) is not None:
            self._error(GL_INVALID_ENUM, "glLighti", f"parameter {pname:#x} takes a vector (use glLightiv)")
            return
        self.glLightfv(light, pname, [param], function="glLighti")

    # -- materials ------------------------------------------------------------------------
    def glMaterialfv(self, face: int, pname: int, params, integer: bool = False,
                     function: str = "glMaterialfv") -> None:
        # Allowed between glBegin and glEnd: the change applies from the next vertex on.
        if face not in FACES:
            self._error(GL_INVALID_ENUM, function, f"invalid face {face:#x}")
            return
        if pname in _MATERIAL_COLOR_PARAMS:
            values = f32_tuple([v * _INT_TO_UNIT for v in params[:4]] if integer else params, 4)
            updates = {name: values for name in _MATERIAL_COLOR_PARAMS[pname]}
        elif pname == GL_SHININESS:
            value = round_to_float32(params[0])
            if not (0.0 <= value <= 128.0):
                self._error(GL_INVALID_VALUE, function, f"shininess {value:g} outside [0, 128]")
                return
            updates = {"shininess": value}
        elif pname == GL_COLOR_INDEXES:
            return  # colour-index lighting: no effect in RGBA mode
        else:
            self._error(GL_INVALID_ENUM, function, f"unknown material parameter {pname:#x}")
            return
        for side in FACES[face]:
            # Mesa ignores glMaterial for properties that GL_COLOR_MATERIAL is tracking.
            kept = {name: value for name, value in updates.items()
                    if not self._is_tracked(side, name)}
            if kept:
                self.materials[side] = replace(self.materials[side], **kept)
        self._changed()

    def glMaterialf(self, face: int, pname: int, param: float) -> None:
        if pname != GL_SHININESS:
            self._error(GL_INVALID_ENUM, "glMaterialf", f"parameter {pname:#x} takes a vector (use glMaterialfv)")
            return
        self.glMaterialfv(face, pname, [param], function="glMaterialf")

    def glMaterialiv(self, face: int, pname: int, params) -> None:
        self.glMaterialfv(face, pname, params, integer=pname != GL_SHININESS, function="glMaterialiv")

    def glMateriali(self, face: int, pname: int, param: int) -> None:
        if pname != GL_SHININESS:
            self._error(GL_INVALID_ENUM, "glMateriali", f"parameter {pname:#x} takes a vector (use glMaterialiv)")
            return
        self.glMaterialfv(face, pname, [param], function="glMateriali")

    # -- colour material ------------------------------------------------------------------
    def _tracked_properties(self) -> tuple[str, ...]:
        return TRACKED_PROPERTIES[self.color_material_mode]

    def _is_tracked(self, side: str, name: str) -> bool:
        return (GL_COLOR_MATERIAL in self.enabled and side in FACES[self.color_material_face]
                and name in self._tracked_properties())

    def _track_color(self, color: Vec4, invalidate: bool = True) -> None:
        for side in FACES[self.color_material_face]:
            self.materials[side] = replace(
                self.materials[side], **{name: color for name in self._tracked_properties()})
        if invalidate:
            self._changed()

    def glColorMaterial(self, face: int, mode: int) -> None:
        if not self._outside_begin_end("glColorMaterial"):
            return
        if face not in FACES:
            self._error(GL_INVALID_ENUM, "glColorMaterial", f"invalid face {face:#x}")
            return
        if mode not in TRACKED_PROPERTIES:
            self._error(GL_INVALID_ENUM, "glColorMaterial", f"invalid mode {mode:#x}")
            return
        self.color_material_face, self.color_material_mode = face, mode
        if GL_COLOR_MATERIAL in self.enabled:
            self._track_color(self.current_color)
        self._changed()

    # -- light model ----------------------------------------------------------------------
    def glLightModelfv(self, pname: int, params, integer: bool = False,
                       function: str = "glLightModelfv") -> None:
        if not self._outside_begin_end(function):
            return
        if pname == GL_LIGHT_MODEL_AMBIENT:
            values = [v * _INT_TO_UNIT for v in params[:4]] if integer else params
            self.light_model = replace(self.light_model, ambient=f32_tuple(values, 4))
        elif pname == GL_LIGHT_MODEL_LOCAL_VIEWER:
            self.light_model = replace(self.light_model, local_viewer=params[0] != 0)
        elif pname == GL_LIGHT_MODEL_TWO_SIDE:
            self.light_model = replace(self.light_model, two_side=params[0] != 0)
        elif pname == GL_LIGHT_MODEL_COLOR_CONTROL:
            control = round_to_float32(params[0])  # compared exactly, as Mesa does: 0x81F9 + 0.5 is no enum
            if control not in (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR):
                self._error(GL_INVALID_ENUM, function, f"invalid colour control {params[0]!r}")
                return
            self.light_model = replace(self.light_model,
                                       separate_specular=control == GL_SEPARATE_SPECULAR_COLOR)
        else:
            self._error(GL_INVALID_ENUM, function, f"unknown light model parameter {pname:#x}")
            return
        self._changed()

    def glLightModelf(self, pname: int, param: float) -> None:
        if pname == GL_LIGHT_MODEL_AMBIENT:
            self._error(GL_INVALID_ENUM, "glLightModelf", "GL_LIGHT_MODEL_AMBIENT takes a vector")
            return
        self.glLightModelfv(pname, [param], function="glLightModelf")

    def glLightModeliv(self, pname: int, params) -> None:
        self.glLightModelfv(pname, params, integer=True, function="glLightModeliv")

    def glLightModeli(self, pname: int, param: int) -> None:
        if pname == GL_LIGHT_MODEL_AMBIENT:
            self._error(GL_INVALID_ENUM, "glLightModeli", "GL_LIGHT_MODEL_AMBIENT takes a vector")
            return
        self.glLightModelfv(pname, [param], function="glLightModeli")

    # -- shading and faces ----------------------------------------------------------------
    def glShadeModel(self, mode: int) -> None:
        if not self._outside_begin_end("glShadeModel"):
            return
        if mode not in (GL_FLAT, GL_SMOOTH):
            self._error(GL_INVALID_ENUM, "glShadeModel", f"invalid mode {mode:#x}")
            return
        self.shade_model = mode

    def glFrontFace(self, mode: int) -> None:
        if not self._outside_begin_end("glFrontFace"):
            return
        if mode not in (GL_CW, GL_CCW):
            self._error(GL_INVALID_ENUM, "glFrontFace", f"invalid mode {mode:#x}")
            return
        self.front_face = mode

    def glCullFace(self, mode: int) -> None:
        if not self._outside_begin_end("glCullFace"):
            return
        if mode not in FACES:
            self._error(GL_INVALID_ENUM, "glCullFace", f"invalid mode {mode:#x}")
            return
        self.cull_face_mode = mode

    # -- matrices -------------------------------------------------------------------------
    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[GL_MODELVIEW][-1]

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[GL_PROJECTION][-1]

    def glMatrixMode(self, mode: int) -> None:
        if not self._outside_begin_end("glMatrixMode"):
            return
        if mode not in _STACK_DEPTHS:
            self._error(GL_INVALID_ENUM, "glMatrixMode", f"invalid mode {mode:#x}")
            return
        self.matrix_mode = mode

    def _set_top(self, matrix: np.ndarray) -> None:
        self.stacks[self.matrix_mode][-1] = matrices.to_float32(matrix)

    def _multiply(self, function: str, matrix: np.ndarray | None, problem: str = "") -> None:
        if not self._outside_begin_end(function):
            return
        if matrix is None:
            self._error(GL_INVALID_VALUE, function, problem or "degenerate volume")
            return
        with _overflow_is_a_result():
            product = self.stacks[self.matrix_mode][-1] @ matrix
        self._set_top(product)

    def glLoadIdentity(self) -> None:
        if self._outside_begin_end("glLoadIdentity"):
            self._set_top(matrices.identity())

    def glLoadMatrixf(self, values) -> None:
        if self._outside_begin_end("glLoadMatrixf"):
            self._set_top(matrices.from_gl_array(f32_tuple(values, 16)))

    glLoadMatrixd = glLoadMatrixf

    def glMultMatrixf(self, values) -> None:
        self._multiply("glMultMatrixf", matrices.from_gl_array(f32_tuple(values, 16)))

    glMultMatrixd = glMultMatrixf

    def glTranslatef(self, x, y, z) -> None:
        self._multiply("glTranslatef", matrices.translation(round_to_float32(x), round_to_float32(y),
                                                            round_to_float32(z)))

    glTranslated = glTranslatef

    def glScalef(self, x, y, z) -> None:
        self._multiply("glScalef", matrices.scaling(round_to_float32(x), round_to_float32(y), round_to_float32(z)))

    glScaled = glScalef

    def glRotatef(self, angle, x, y, z) -> None:
        self._multiply("glRotatef", matrices.rotation(round_to_float32(angle), round_to_float32(x),
                                                      round_to_float32(y), round_to_float32(z)))

    glRotated = glRotatef

    def glOrtho(self, left, right, bottom, top, near, far) -> None:
        self._multiply("glOrtho", matrices.ortho(left, right, bottom, top, near, far))

    def glFrustum(self, left, right, bottom, top, near, far) -> None:
        self._multiply("glFrustum", matrices.frustum(left, right, bottom, top, near, far),
                       "near and far must be positive, and the volume not empty")

    def gluPerspective(self, fovy, aspect, near, far) -> None:
        matrix = matrices.perspective(fovy, aspect, near, far)
        if matrix is not None:  # GLU silently ignores a degenerate volume
            self._multiply("gluPerspective", matrix)

    def gluLookAt(self, ex, ey, ez, cx, cy, cz, ux, uy, uz) -> None:
        self._multiply("gluLookAt", matrices.look_at((ex, ey, ez), (cx, cy, cz), (ux, uy, uz)))

    def gluOrtho2D(self, left, right, bottom, top) -> None:
        self._multiply("gluOrtho2D", matrices.ortho(left, right, bottom, top, -1.0, 1.0))

    def glPushMatrix(self) -> None:
        if not self._outside_begin_end("glPushMatrix"):
            return
        stack = self.stacks[self.matrix_mode]
        if len(stack) >= _STACK_DEPTHS[self.matrix_mode]:
            self._error(GL_STACK_OVERFLOW, "glPushMatrix", f"matrix stack is full ({len(stack)} deep)")
            return
        stack.append(stack[-1].copy())

    def glPopMatrix(self) -> None:
        if not self._outside_begin_end("glPopMatrix"):
            return
        stack = self.stacks[self.matrix_mode]
        if len(stack) == 1:
            self._error(GL_STACK_UNDERFLOW, "glPopMatrix", "matrix stack has only one matrix")
            return
        stack.pop()

    # -- current vertex attributes ----------------------------------------------------------
    def glNormal3f(self, x, y, z) -> None:
        self.current_normal = f32_tuple((x, y, z), 3)

    glNormal3d = glNormal3f

    def glColor4f(self, r, g, b, a=1.0) -> None:
        self.current_color = f32_tuple((r, g, b, a), 4)
        if GL_COLOR_MATERIAL in self.enabled:
            # The snapshot may keep the old tracked values: lighting reads tracked
            # properties from each vertex's colour, so per-vertex colours cost no snapshots.
            self._track_color(self.current_color, invalidate=False)

    glColor3f = glColor4f

    def glVertex4f(self, x, y, z, w=1.0) -> None:
        if self._open is None:
            return  # outside glBegin/glEnd a vertex has no effect (undefined in GL 1.x)
        primitive = self._open
        setup = self.lighting_setup()
        if not primitive.setups or primitive.setups[-1] is not setup:
            primitive.setups.append(setup)
        primitive.positions.append((x, y, z, w))
        primitive.normals.append(self.current_normal)
        primitive.colors.append(self.current_color)
        primitive.setup_index.append(len(primitive.setups) - 1)

    def glVertex3f(self, x, y, z) -> None:
        self.glVertex4f(x, y, z, 1.0)

    def glBegin(self, mode: int) -> None:
        if self._open is not None:
            self._error(GL_INVALID_OPERATION, "glBegin", "glBegin inside glBegin/glEnd")
            return
        if mode not in _PRIMITIVES:
            self._error(GL_INVALID_ENUM, "glBegin", f"invalid primitive {mode:#x}")
            return
        self._open = _OpenPrimitive(mode, self.source_position)

    def glEnd(self) -> None:
        if self._open is None:
            self._error(GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")
            return
        primitive, self._open = self._open, None
        count = len(primitive.positions)
        self.primitives.append(Primitive(
            mode=primitive.mode,
            positions=np.asarray(primitive.positions, dtype=np.float32).reshape(count, 4).astype(np.float64),
            normals=np.asarray(primitive.normals, dtype=np.float64).reshape(count, 3),
            colors=np.asarray(primitive.colors, dtype=np.float64).reshape(count, 4),
            setup_index=np.asarray(primitive.setup_index, dtype=np.int64),
            setups=primitive.setups,
            modelview=self.modelview.copy(),
            projection=self.projection.copy(),
            shade_model=self.shade_model,
            front_face=self.front_face,
            cull_face=self.cull_face_mode if GL_CULL_FACE in self.enabled else None,
            position=primitive.position,
            depth_test=GL_DEPTH_TEST in self.enabled))
        self.primitives[-1].clip_planes = self.enabled_clip_planes()

    # -- user clip planes -------------------------------------------------------------------
    def glClipPlane(self, plane: int, equation) -> None:
        """Stores the plane in eye coordinates: the equation (as float32, as Mesa keeps it) times
        the inverse of the modelview in force (a point is kept where plane · eye >= 0). A singular
        modelview leaves the equation as given, as Mesa's inverse then falls back to identity."""
        if not self._outside_begin_end("glClipPlane"):
            return
        index = plane - GL_CLIP_PLANE0
        if not 0 <= index < MAX_CLIP_PLANES:
            self._error(GL_INVALID_ENUM, "glClipPlane", f"unknown clip plane {plane:#x}")
            return
        values = np.asarray(f32_tuple(equation, 4), dtype=np.float64)
        with _overflow_is_a_result():
            self.clip_plane_equations[index] = f32_tuple(values @ matrices.inverse_or_identity(self.modelview), 4)

    def glGetClipPlane(self, plane: int) -> Vec4 | None:
        """The plane's eye-space equation; None (and GL_INVALID_ENUM) for an unknown plane."""
        if not self._outside_begin_end("glGetClipPlane"):
            return None
        index = plane - GL_CLIP_PLANE0
        if not 0 <= index < MAX_CLIP_PLANES:
            self._error(GL_INVALID_ENUM, "glGetClipPlane", f"unknown clip plane {plane:#x}")
            return None
        return self.clip_plane_equations[index]

    def enabled_clip_planes(self) -> np.ndarray | None:
        """(P, 4) the enabled planes' eye-space equations in plane order, or None when none is on."""
        planes = [self.clip_plane_equations[cap - GL_CLIP_PLANE0] for cap in sorted(self.enabled & _CLIP_PLANES)]
        return np.asarray(planes, dtype=np.float64).reshape(-1, 4) if planes else None

    @property
    def inside_begin_end(self) -> bool:
        return self._open is not None

    # -- snapshot -------------------------------------------------------------------------
    def lighting_setup(self) -> LightingSetup:
        """The lighting state now, as an immutable value (shared while nothing changes)."""
        if self._setup_cache is None:
            self._setup_cache = LightingSetup(
                lighting=GL_LIGHTING in self.enabled,
                lights=tuple(self.lights),
                front=self.materials["front"],
                back=self.materials["back"],
                model=self.light_model,
                color_material=((self.color_material_face, self.color_material_mode)
                                if GL_COLOR_MATERIAL in self.enabled else None),
                normalize=GL_NORMALIZE in self.enabled,
                rescale_normal=GL_RESCALE_NORMAL in self.enabled)
        return self._setup_cache


def _invalid_light_scalar(pname: int, value: float) -> str:
    """GL's range rules for scalar light parameters; '' when the value is allowed."""
    if pname == GL_SPOT_EXPONENT and not (0.0 <= value <= 128.0):
        return f"spot exponent {value:g} outside [0, 128]"
    if pname == GL_SPOT_CUTOFF and not (0.0 <= value <= 90.0 or value == 180.0):
        return f"spot cutoff {value:g} is neither in [0, 90] nor 180"
    if pname in (GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION) \
            and not value >= 0.0:
        return f"attenuation {value:g} is negative"
    return ""
