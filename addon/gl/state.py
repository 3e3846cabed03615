"""The GL 1.x state machine for everything lighting touches.

Methods are named after the GL entry points they model (``glLightfv``...), so an
interpreter or a test can replay a call list verbatim. Values are kept as GL
keeps them: float32, light positions and spot directions already in eye
coordinates (transformed by the modelview in force at the call). Invalid calls
record GL's error and change nothing, as Mesa does.

GL_COLOR_MATERIAL follows Mesa 22.3, which keeps glColor, glNormal and glMaterial
calls made outside glBegin/glEnd in its vertex template (vbo_exec) and copies them
into the GL state only at a flush (``_copy_to_current``, Mesa's
``vbo_exec_copy_to_current``): a template material is copied over the material even
where GL_COLOR_MATERIAL has started tracking it since, and the current colour reaches
the tracked properties at a flush only when it differs from the colour Mesa last
copied. The flushes are Mesa's: FLUSH_CURRENT (glEnable/glDisable(GL_COLOR_MATERIAL),
glColorMaterial while enabled, colour and material queries) copies and keeps the
template, after which the next FLUSH_VERTICES (any state change; ``flush_vertices``)
copies again and empties it, as does a glBegin that finds attributes but no vertex in
the template. A primitive whose colour is no per-vertex attribute (no glColor since
the template was last emptied) is lit by Mesa's fixed-function program with the
material as held, not with the vertex colour; where the two differ its vertices get
a setup without colour material (``LightingSetup.color_material`` None).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import chain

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


GL_LINEAR_FOG, GL_EXP_FOG, GL_EXP2_FOG = 0x2601, 0x0800, 0x0801   # GL_FOG_MODE's values
FOG_MODE_NAMES = {GL_LINEAR_FOG: "GL_LINEAR", GL_EXP_FOG: "GL_EXP", GL_EXP2_FOG: "GL_EXP2"}


@dataclass(frozen=True)
class Fog:
    """GL's fog parameters (glFog), as Mesa keeps them: float32, the colour clamped to [0, 1].
    A primitive drawn with GL_FOG on carries them (``Primitive.fog``)."""
    mode: int = GL_EXP_FOG
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    color: Vec4 = (0.0, 0.0, 0.0, 0.0)


@dataclass
class Primitive:
    """One glBegin/glEnd: object-space vertices with the state each was given.

    The per-vertex arrays are float32 (the values GL holds) and int32, so that a
    recorded vertex costs ``RECORDED_VERTEX_BYTES``; arithmetic on them promotes to the
    float64 of the matrices."""
    mode: int
    positions: np.ndarray        # (N, 4) float32 object coordinates
    normals: np.ndarray          # (N, 3) float32, raw, as glNormal gave them
    colors: np.ndarray           # (N, 4) float32 current colour at each vertex
    setup_index: np.ndarray      # (N,) int32 index into ``setups``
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
    fog: Fog | None = None       # the fog in force with GL_FOG on (gl_fog); None: off
    blend: str | None = None     # "ALPHA" (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) or "ADD" (GL_ONE, GL_ONE),
    #                              drawn blended (gl_blend); None: written opaque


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


# Recording: vertices gather in Python lists, sealed every VERTEX_CHUNK vertices into
# float32 arrays, so a vertex holds RECORDED_VERTEX_BYTES (position 4, normal 3 and colour 4
# float32, setup index int32). The hooks ``_charge_recording`` (a sealed chunk, a primitive,
# a setup) let the script's state count them against its memory limit.
VERTEX_CHUNK = 4096
_PIECE_SIZES = {GL_POINTS: 1, GL_LINES: 2, GL_TRIANGLES: 3, GL_QUADS: 4}
RECORDED_VERTEX_BYTES = 4 * (4 + 3 + 4) + 4
RECORDED_PRIMITIVE_BYTES = 1024     # the Primitive, its two matrices, array headers
RECORDED_SETUP_BYTES = 640          # an entry of a primitive's setups (a new one per glMaterial between vertices)


class _OpenPrimitive:
    """A glBegin/glEnd being recorded."""
    __slots__ = ("mode", "position", "positions", "normals", "colors", "sealed", "sealed_count",
                 "setups", "setup_starts", "last_setup", "untracked", "uncharged", "room")

    def __init__(self, mode: int, position: tuple | None, untracked: bool) -> None:
        self.mode, self.position = mode, position
        self.positions: list = []       # the chunk being filled: (x, y, z, w) tuples
        self.normals: list = []
        self.colors: list = []
        self.sealed: list = []          # sealed chunks: (positions, normals, colours) flat float32
        self.sealed_count = 0
        # Vertices recorded as arrays at once (``add_arrays``) but not yet charged: the chunk being
        # filled holds them and the lists, and is charged and sealed when it holds VERTEX_CHUNK
        # (``room`` more in the lists), as vertices recorded one by one are.
        self.uncharged = 0
        self.room = VERTEX_CHUNK
        self.setups: list = []
        self.setup_starts: list = []    # the first vertex given each entry of ``setups``
        self.last_setup = None
        # Mesa lights this primitive with the material as held, not with the vertex colour
        # (GL_COLOR_MATERIAL on, the colour no per-vertex attribute, the two different)
        self.untracked = untracked

    @property
    def count(self) -> int:
        return self.sealed_count + len(self.positions)

    def add_setup(self, setup) -> None:
        self.setups.append(setup)
        self.setup_starts.append(self.count)
        self.last_setup = setup

    def seal(self) -> int:
        """Moves the chunk being filled into float32 arrays; returns its vertex count."""
        count = len(self.positions)
        if count:
            with _overflow_is_a_result():
                chunk = tuple(np.fromiter(chain.from_iterable(values), np.float32, count * width)
                              for values, width in ((self.positions, 4), (self.normals, 3), (self.colors, 4)))
            self.sealed.append(chunk)
            self.sealed_count += count
            self.positions, self.normals, self.colors = [], [], []
        return count

    def add_arrays(self, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray) -> int:
        """Appends (N, 4), (N, 3), (N, 4) float32 vertices to the chunk being filled; returns how
        many whole chunks that completes (the caller charges them: as many as N vertices
        recorded one by one would have charged)."""
        filled = self.uncharged + len(self.positions)
        self.seal()
        self.sealed.append((positions.ravel(), normals.ravel(), colors.ravel()))
        self.sealed_count += len(positions)
        chunks, self.uncharged = divmod(filled + len(positions), VERTEX_CHUNK)
        self.room = VERTEX_CHUNK - self.uncharged
        return chunks

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(positions, normals, colours, setup index) of the whole primitive, sealed first;
        the chunks are released as they are copied, so the peak is one copy plus a chunk."""
        self.seal()
        total = self.sealed_count
        out = [np.empty(total * width, dtype=np.float32) for width in (4, 3, 4)]
        offset = 0
        self.sealed.reverse()
        while self.sealed:
            chunk = self.sealed.pop()
            count = chunk[0].size // 4
            for target, values, width in zip(out, chunk, (4, 3, 4)):
                target[offset * width:(offset + count) * width] = values
            offset += count
        starts = np.asarray(self.setup_starts + [total], dtype=np.int64)
        index = np.repeat(np.arange(len(self.setups), dtype=np.int32), np.diff(starts))
        return out[0].reshape(total, 4), out[1].reshape(total, 3), out[2].reshape(total, 4), index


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
        self._setup_cache: LightingSetup | None = None      # the setup a vertex gets now
        self._base_setup: LightingSetup | None = None       # the same with colour material as enabled
        self._untracked_setup: tuple | None = None          # (base, the base without colour material)
        # Mesa's vertex template (vbo_exec) and flush flags, for GL_COLOR_MATERIAL:
        self._mesa_color: Vec4 = (1.0, 1.0, 1.0, 1.0)      # ctx->Current colour: the last copied
        self._pending_materials: dict = {}                  # (side, property) -> a template material
        self._template_color = False                        # glColor since the template was emptied
        self._template_attributes = False                   # any attribute in the template
        self._template_vertex = False                       # a vertex in the template
        self._need_update = False                           # NeedFlush & FLUSH_UPDATE_CURRENT
        self._need_stored = False                           # NeedFlush & FLUSH_STORED_VERTICES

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
        self._base_setup = None

    def _charge_recording(self, nbytes: int) -> None:
        """Recorded geometry is about to hold ``nbytes`` more (a hook: the script's state
        counts it against its memory limit)."""

    # -- Mesa's vertex template and flushes -------------------------------------------------
    def _note_attribute(self) -> None:
        """A glColor, glNormal or glMaterial reached the template."""
        self._need_update = True
        self._template_attributes = True

    def _note_color(self) -> None:
        self._note_attribute()
        if not self._template_color:
            self._template_color = True
            primitive = self._open
            if primitive is not None and primitive.untracked:
                # The colour becomes a per-vertex attribute: Mesa draws the pieces complete so
                # far as they were, and sends the vertices of the incomplete one again with their
                # colours, which they track from here on, as the vertices that follow do. (Where
                # pieces share vertices, in strips, fans, loops and polygons, Mesa lights a copied
                # vertex both ways; here it keeps the way it was recorded.)
                primitive.untracked = False
                self._setup_cache = None
                piece = _PIECE_SIZES.get(primitive.mode)
                if piece:
                    self._track_from(primitive, primitive.count - primitive.count % piece)

    def _track_from(self, primitive: _OpenPrimitive, first: int) -> None:
        """Gives the vertices of ``primitive`` from ``first`` on their setups with colour
        material tracking again."""
        starts, setups = primitive.setup_starts, primitive.setups
        if first >= primitive.count:
            return
        tracking = (self.color_material_face, self.color_material_mode)
        k = len(starts) - 1
        while k > 0 and starts[k] > first:
            k -= 1
        if starts[k] < first:            # the run holding ``first`` splits there
            starts.insert(k + 1, first)
            setups.insert(k + 1, setups[k])
            k += 1
        for j in range(k, len(setups)):
            setups[j] = replace(setups[j], color_material=tracking)
        primitive.last_setup = None

    def _copy_to_current(self) -> None:
        """Mesa's vbo_exec_copy_to_current: the template's materials go to the material (tracked
        or not), then the colour to the tracked properties if it changed."""
        changed = False
        for (side, name), value in self._pending_materials.items():
            material = self.materials[side]
            if getattr(material, name) != value:
                self.materials[side] = replace(material, **{name: value})
                changed = True
        if self._template_color:
            color_changed = self.current_color != self._mesa_color
            self._mesa_color = self.current_color
            if color_changed and GL_COLOR_MATERIAL in self.enabled:
                self._track_color(self.current_color, invalidate=False)
                changed = True
        if changed:
            self._changed()

    def _flush_stored(self) -> None:
        """FLUSH_STORED_VERTICES: copy the template, then empty it."""
        if self._template_attributes or self._template_vertex:
            self._copy_to_current()
        self._pending_materials = {}
        self._template_color = self._template_attributes = self._template_vertex = False
        self._need_update = self._need_stored = False

    def flush_current(self) -> None:
        """Mesa's FLUSH_CURRENT: copy the template, keep it; Mesa then leaves every flush flag
        but FLUSH_UPDATE_CURRENT set, so the next FLUSH_VERTICES copies again and empties it."""
        if self._need_update and self._open is None:
            self._copy_to_current()
            self._need_update = False
            self._need_stored = True

    def flush_vertices(self) -> None:
        """Mesa's FLUSH_VERTICES, which a state change does first."""
        if self._need_stored and self._open is None:
            self._flush_stored()

    def flush_tracked_color(self) -> None:
        """What a query of the material or the current colour flushes (FLUSH_VERTICES, then
        FLUSH_CURRENT)."""
        self.flush_vertices()
        self.flush_current()

    # -- enables --------------------------------------------------------------------------
    def _light_index(self, light: int) -> int | None:
        index = light - GL_LIGHT0
        return index if 0 <= index < MAX_LIGHTS else None

    def _set_capability(self, cap: int, on: bool, function: str) -> None:
        if not self._outside_begin_end(function):
            return
        if cap in _CLIP_PLANES:  # user clip planes: not part of the lighting setup
            if (cap in self.enabled) != on:
                self.flush_vertices()  # Mesa flushes before the change, as for every enable
                (self.enabled.add if on else self.enabled.discard)(cap)
            return
        index = self._light_index(cap)
        if index is not None:
            if self.lights[index].enabled != on:
                self.flush_vertices()
                self.lights[index] = replace(self.lights[index], enabled=on)
        elif cap in _CAPABILITIES:
            if (cap in self.enabled) == on:
                return
            self.flush_vertices()
            if cap == GL_COLOR_MATERIAL:
                self.flush_current()
            (self.enabled.add if on else self.enabled.discard)(cap)
            if cap == GL_COLOR_MATERIAL and on:
                self._track_color(self._mesa_color)  # Mesa applies its current colour at once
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
        if source != self.lights[index]:
            self.flush_vertices()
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
                # ... and keeps the others in its vertex template, copied again at each flush
                self._pending_materials.update({(side, name): value for name, value in kept.items()})
                self._note_attribute()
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
        if (face, mode) == (self.color_material_face, self.color_material_mode):
            return  # Mesa returns before flushing anything
        self.flush_vertices()
        self.color_material_face, self.color_material_mode = face, mode
        if GL_COLOR_MATERIAL in self.enabled:
            self.flush_current()
            self._track_color(self._mesa_color)
        self._changed()

    # -- light model ----------------------------------------------------------------------
    def glLightModelfv(self, pname: int, params, integer: bool = False,
                       function: str = "glLightModelfv") -> None:
        if not self._outside_begin_end(function):
            return
        before = self.light_model
        self._set_light_model(pname, params, integer, function)
        if self.light_model != before:
            self.flush_vertices()  # (Mesa flushes first; the flush reads no light-model state)

    def _set_light_model(self, pname: int, params, integer: bool, function: str) -> None:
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
        if mode != self.shade_model:
            self.flush_vertices()
        self.shade_model = mode

    def glFrontFace(self, mode: int) -> None:
        if not self._outside_begin_end("glFrontFace"):
            return
        if mode not in (GL_CW, GL_CCW):
            self._error(GL_INVALID_ENUM, "glFrontFace", f"invalid mode {mode:#x}")
            return
        if mode != self.front_face:
            self.flush_vertices()
        self.front_face = mode

    def glCullFace(self, mode: int) -> None:
        if not self._outside_begin_end("glCullFace"):
            return
        if mode not in FACES:
            self._error(GL_INVALID_ENUM, "glCullFace", f"invalid mode {mode:#x}")
            return
        if mode != self.cull_face_mode:
            self.flush_vertices()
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
        if mode != self.matrix_mode:
            self.flush_vertices()
        self.matrix_mode = mode

    def _set_top(self, matrix: np.ndarray) -> None:
        self.flush_vertices()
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
        self.flush_vertices()
        stack.append(stack[-1].copy())

    def glPopMatrix(self) -> None:
        if not self._outside_begin_end("glPopMatrix"):
            return
        stack = self.stacks[self.matrix_mode]
        if len(stack) == 1:
            self._error(GL_STACK_UNDERFLOW, "glPopMatrix", "matrix stack has only one matrix")
            return
        self.flush_vertices()
        stack.pop()

    # -- current vertex attributes ----------------------------------------------------------
    def glNormal3f(self, x, y, z) -> None:
        self.current_normal = f32_tuple((x, y, z), 3)
        self._note_attribute()

    glNormal3d = glNormal3f

    def glColor4f(self, r, g, b, a=1.0) -> None:
        # The tracked properties follow at the next flush (outside glBegin/glEnd) or, per
        # vertex, through the vertex colours the lighting reads.
        self.current_color = f32_tuple((r, g, b, a), 4)
        self._note_color()

    glColor3f = glColor4f

    def glVertex4f(self, x, y, z, w=1.0) -> None:
        primitive = self._open
        if primitive is None:
            return  # outside glBegin/glEnd a vertex has no effect (undefined in GL 1.x)
        setup = self.lighting_setup()
        if setup is not primitive.last_setup:
            self._charge_recording(RECORDED_SETUP_BYTES)
            primitive.add_setup(setup)
        primitive.positions.append((x, y, z, w))
        primitive.normals.append(self.current_normal)
        primitive.colors.append(self.current_color)
        if len(primitive.positions) >= primitive.room:
            self._seal_chunk(primitive)

    def glVertex3f(self, x, y, z) -> None:
        self.glVertex4f(x, y, z, 1.0)

    def _seal_chunk(self, primitive: _OpenPrimitive) -> None:
        self._charge_recording((primitive.uncharged + len(primitive.positions)) * RECORDED_VERTEX_BYTES)
        primitive.seal()
        primitive.uncharged, primitive.room = 0, VERTEX_CHUNK

    def glBegin(self, mode: int) -> None:
        if self._open is not None:
            self._error(GL_INVALID_OPERATION, "glBegin", "glBegin inside glBegin/glEnd")
            return
        if mode not in _PRIMITIVES:
            self._error(GL_INVALID_ENUM, "glBegin", f"invalid primitive {mode:#x}")
            return
        self._charge_recording(RECORDED_PRIMITIVE_BYTES)
        if self._template_attributes and not self._template_vertex:
            self._flush_stored()  # Mesa's heuristic: attributes set outside glBegin/glEnd are flushed
        untracked = (GL_COLOR_MATERIAL in self.enabled and not self._template_color
                     and self._material_differs_from_color())
        self._open = _OpenPrimitive(mode, self.source_position, untracked)
        if untracked:
            self._setup_cache = None

    def _material_differs_from_color(self) -> bool:
        color = self.current_color
        return any(getattr(self.materials[side], name) != color
                   for side in FACES[self.color_material_face] for name in self._tracked_properties())

    def glEnd(self) -> None:
        if self._open is None:
            self._error(GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")
            return
        primitive = self._open
        self._charge_recording((primitive.uncharged + len(primitive.positions)) * RECORDED_VERTEX_BYTES)
        positions, normals, colors, setup_index = primitive.arrays()
        self._open = None
        if primitive.untracked:
            self._setup_cache = None
        if len(positions):
            self._template_vertex = True
            self._need_stored = True
        self.primitives.append(Primitive(
            mode=primitive.mode,
            positions=positions,
            normals=normals,
            colors=colors,
            setup_index=setup_index,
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
        self.flush_vertices()  # as Mesa's glClipPlane does first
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
        """The lighting state a vertex gets now, as an immutable value (shared while nothing
        changes)."""
        if self._setup_cache is None:
            setup = self._current_setup()
            if self._open is not None and self._open.untracked and setup.color_material is not None:
                cached = self._untracked_setup
                if cached is None or cached[0] is not setup:
                    cached = self._untracked_setup = (setup, replace(setup, color_material=None))
                setup = cached[1]
            self._setup_cache = setup
        return self._setup_cache

    def _current_setup(self) -> LightingSetup:
        if self._base_setup is None:
            self._base_setup = LightingSetup(
                lighting=GL_LIGHTING in self.enabled,
                lights=tuple(self.lights),
                front=self.materials["front"],
                back=self.materials["back"],
                model=self.light_model,
                color_material=((self.color_material_face, self.color_material_mode)
                                if GL_COLOR_MATERIAL in self.enabled else None),
                normalize=GL_NORMALIZE in self.enabled,
                rescale_normal=GL_RESCALE_NORMAL in self.enabled)
        return self._base_setup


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
