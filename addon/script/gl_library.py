"""The GL library a script calls: GL 1.x entry points onto a ``GLState``, with display lists.

``GLLibrary(context).functions`` maps every entry point the bundled <GL/gl.h>
declares to a callable the interpreter calls with converted arguments (see
``interface``). Each entry point is one of:

* implemented: lights, materials, light model, colour material, enables, shade
  model, clear colour, viewport, matrices, glBegin/glEnd with every vertex,
  normal and colour variant, glRect, display lists, front face, cull face,
  glGetError, glGet{Boolean,Integer,Float,Double}v, glGetLight*, glGetMaterial*,
  glIsEnabled, and glPushAttrib/glPopAttrib for the groups holding modelled state
  (current, enable, lighting, polygon, transform, viewport, colour and depth
  buffer enables; 16 deep, as Mesa). GL errors follow GL (the call is ignored and the error recorded,
  with its source position, in ``state.errors``; the log gets a warning);
* ignored with a warning in the import log: calls that change neither lighting
  nor geometry (glClear, glFlush, glHint, glDepthFunc, glLineWidth, glTexCoord...);
* rejected with a ScriptError that names the call and why: textures, pixel
  reads and copies, selection, feedback, accumulation, stencil, evaluators,
  vertex arrays, clip planes, the imaging subset, and anything else declared
  but not modelled.

Two departures from GL, both errors GL would let pass silently: a nested glBegin,
and a vertex, normal, colour, matrix, light or material value that is NaN or
infinite, are ScriptErrors (Mesa would draw garbage from them).

Display lists (``display_lists``): while a list is compiled, every call that GL
compiles is recorded with its argument values (arrays are read at compile
time, as GL copies them) and, for GL_COMPILE_AND_EXECUTE, also executed. Calls
GL executes immediately (glGet*, glIsEnabled, glGenLists...) are never recorded.

Speed: the vertex, normal and colour entry points are closures that test one
attribute (is a list being compiled?) and call the state's fast setters; GL's
float parameters arrive already rounded to float32, so they are stored as given.
"""
from __future__ import annotations

import math
import re
import struct
from dataclasses import replace
from functools import lru_cache
from pathlib import Path
from typing import Callable

import numpy as np

from ..gl import matrices
from ..gl.enums import *  # noqa: F403 - GL's vocabulary
from ..gl.enums import MAX_LIGHTS
from ..gl.state import ERROR_NAMES, GLState
from .display_lists import MAX_LIST_NESTING, DisplayLists
from .interface import LogEntry, ScriptContext, ScriptError, SourcePosition

HEADERS = Path(__file__).resolve().parent / "headers" / "GL"

# Enumerants beyond lighting (values of <GL/gl.h>).
GL_FILL = 0x1B02
GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D = 0x0DE0, 0x0DE1, 0x806F
GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q = 0x0C60, 0x0C61, 0x0C62, 0x0C63
GL_TEXTURE_CUBE_MAP = 0x8513
GL_CLIP_PLANE0 = 0x3000
GL_FOG = 0x0B60
GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT = 0x1404, 0x1405, 0x1406
GL_2_BYTES, GL_3_BYTES, GL_4_BYTES = 0x1407, 0x1408, 0x1409
GL_CURRENT_BIT, GL_POLYGON_BIT, GL_LIGHTING_BIT, GL_DEPTH_BUFFER_BIT = 0x1, 0x8, 0x40, 0x100
GL_VIEWPORT_BIT, GL_TRANSFORM_BIT, GL_ENABLE_BIT, GL_COLOR_BUFFER_BIT = 0x800, 0x1000, 0x2000, 0x4000
MAX_ATTRIB_STACK_DEPTH = 16   # Mesa's GL_MAX_ATTRIB_STACK_DEPTH
# Capabilities that change neither lighting nor geometry: enabling one is a warning.
_COSMETIC_CAPABILITIES = {
    0x0B10: "GL_POINT_SMOOTH", 0x0B20: "GL_LINE_SMOOTH", 0x0B24: "GL_LINE_STIPPLE",
    0x0B41: "GL_POLYGON_SMOOTH", 0x0B42: "GL_POLYGON_STIPPLE", 0x0BC0: "GL_ALPHA_TEST",
    0x0BD0: "GL_DITHER", 0x0BE2: "GL_BLEND", 0x0BF1: "GL_INDEX_LOGIC_OP", 0x0BF2: "GL_COLOR_LOGIC_OP",
    0x0C11: "GL_SCISSOR_TEST", 0x0B90: "GL_STENCIL_TEST", 0x0B60: "GL_FOG",
    0x2A01: "GL_POLYGON_OFFSET_LINE", 0x2A02: "GL_POLYGON_OFFSET_POINT", 0x8037: "GL_POLYGON_OFFSET_FILL",
    0x0D80: "GL_AUTO_NORMAL", 0x809D: "GL_MULTISAMPLE", 0x809E: "GL_SAMPLE_ALPHA_TO_COVERAGE",
    0x809F: "GL_SAMPLE_ALPHA_TO_ONE", 0x80A0: "GL_SAMPLE_COVERAGE",
    **{0x0D90 + i: f"GL_MAP1_{n}" for i, n in enumerate(
        ("COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
         "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4"))},
    **{0x0DB0 + i: f"GL_MAP2_{n}" for i, n in enumerate(
        ("COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
         "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4"))},
}
_TEXTURE_CAPABILITIES = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
                         GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q}
_STATE_CAPABILITIES = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                       GL_CULL_FACE, GL_DEPTH_TEST}

TEXTURES = "textures are outside what Legacy GL Lighting imports"
_REJECTED_FAMILIES = [
    (r"glTex(Gen|Env|Parameter|Image|SubImage)\w*|glGetTex\w*|glCopyTex\w*|glCompressedTex\w*|"
     r"glGetCompressedTexImage|gl(Gen|Delete|Bind|Prioritize)Textures?|glAreTexturesResident|"
     r"glIsTexture|gl(Client)?ActiveTexture", TEXTURES),
    (r"gl(Read|Draw|Copy)Pixels", "reading, drawing and copying pixels is outside what Legacy GL Lighting imports"),
    (r"glSelectBuffer|glRenderMode|glInitNames|glLoadName|glPushName|glPopName",
     "selection mode is outside what Legacy GL Lighting imports"),
    (r"glFeedbackBuffer|glPassThrough", "feedback mode is outside what Legacy GL Lighting imports"),
    (r"glAccum|glClearAccum", "the accumulation buffer is outside what Legacy GL Lighting imports"),
    (r"glStencil\w+|glClearStencil", "the stencil buffer is outside what Legacy GL Lighting imports"),
    (r"glMap[12][fd]|glGetMap\w+|glEvalCoord\w+|glMapGrid\w+|glEvalPoint\w+|glEvalMesh\w+",
     "evaluators are outside what Legacy GL Lighting imports"),
    (r"gl(Vertex|Normal|Color|Index|TexCoord|EdgeFlag)Pointer|glGetPointerv|glArrayElement|"
     r"glDraw(Range)?(Arrays|Elements)|glInterleavedArrays",
     "vertex arrays are outside what Legacy GL Lighting imports (draw with glBegin/glEnd)"),
    (r"gl(Get)?ClipPlane", "user clip planes are outside what Legacy GL Lighting imports"),
    (r"gl\w*(ColorTable|ColorSubTable|Histogram|Minmax|Convolution\w*|SeparableFilter\w*)\w*",
     "the imaging subset is outside what Legacy GL Lighting imports"),
]
_IGNORED = {
    "glClearIndex": "colour-index mode is not imported", "glClear": "", "glIndexMask": "",
    "glColorMask": "", "glAlphaFunc": "", "glBlendFunc": "blending is not imported",
    "glLogicOp": "", "glPointSize": "", "glLineWidth": "", "glLineStipple": "",
    "glPolygonOffset": "", "glPolygonStipple": "", "glGetPolygonStipple": "", "glEdgeFlag": "",
    "glEdgeFlagv": "", "glScissor": "", "glDrawBuffer": "", "glReadBuffer": "", "glHint": "",
    "glClearDepth": "", "glDepthFunc": "", "glDepthMask": "",
    "glDepthRange": "the depth range is not imported (depth is [0, 1])",
    "glFinish": "", "glFlush": "", "glPushClientAttrib": "", "glPopClientAttrib": "",
    "glEnableClientState": "", "glDisableClientState": "",
    "glBitmap": "bitmaps are not imported", "glPixelZoom": "", "glPixelStoref": "", "glPixelStorei": "",
    "glPixelTransferf": "", "glPixelTransferi": "", "glPixelMapfv": "", "glPixelMapuiv": "",
    "glPixelMapusv": "", "glGetPixelMapfv": "", "glGetPixelMapuiv": "", "glGetPixelMapusv": "",
    "glFogf": "fog is not imported", "glFogi": "fog is not imported", "glFogfv": "fog is not imported",
    "glFogiv": "fog is not imported", "glBlendEquation": "blending is not imported",
    "glBlendColor": "blending is not imported", "glSampleCoverage": "",
}
_IGNORED_PATTERN = re.compile(r"glIndex[dfisub]+v?|glTexCoord\d[dfis]v?|glMultiTexCoord\d[dfis]v?|"
                              r"glRasterPos\d[dfis]v?")

_pack3 = struct.Struct("3f")
_pack4 = struct.Struct("4f")


def round3(x, y, z) -> tuple:
    """Three values as float32, the way C converts double to float (overflow → ±inf)."""
    try:
        return _pack3.unpack(_pack3.pack(x, y, z))
    except OverflowError:
        return tuple(float(v) for v in np.array((x, y, z), dtype=np.float64).astype(np.float32))


def round4(x, y, z, w) -> tuple:
    try:
        return _pack4.unpack(_pack4.pack(x, y, z, w))
    except OverflowError:
        return tuple(float(v) for v in np.array((x, y, z, w), dtype=np.float64).astype(np.float32))


def _f32(value: float) -> float:
    return round3(value, 0.0, 0.0)[0]


# GL's integer → float component mappings, as Mesa computes them (float32 arithmetic).
_F255, _F65535 = _f32(1.0 / 255.0), _f32(1.0 / 65535.0)
_UBYTE_TO_FLOAT = [_f32(i / 255.0) for i in range(256)]


def _byte_to_float(b: int) -> float:
    return _f32(_f32(2.0 * b + 1.0) * _F255)


def _short_to_float(s: int) -> float:
    return _f32(_f32(2.0 * s + 1.0) * _F65535)


def _ushort_to_float(s: int) -> float:
    return _f32(s * _F65535)


def _int_to_float(i: int) -> float:
    return _f32(_f32(2.0 * _f32(i) + 1.0) * (1.0 / 4294967294.0))


def _uint_to_float(u: int) -> float:
    return _f32(u * (1.0 / 4294967295.0))


COMPONENT_TO_FLOAT: dict[str, Callable[[object], float]] = {
    "f": float, "d": _f32, "b": _byte_to_float, "ub": lambda u: _UBYTE_TO_FLOAT[u & 0xFF],
    "s": _short_to_float, "us": _ushort_to_float, "i": _int_to_float, "ui": _uint_to_float,
}


GL_STRINGS = {0x1F00: "Legacy GL Lighting", 0x1F01: "Legacy GL Lighting script importer",  # vendor, renderer
              0x1F02: "1.3 Legacy GL Lighting", 0x1F03: ""}                                # version, extensions


def c_string(text: str):
    """A NUL-terminated string in script memory, as a library returns ``const GLubyte *``."""
    from .memory import Ptr, string_block
    return Ptr(string_block(text.encode("ascii")), 0, 1)


@lru_cache(maxsize=None)
def declared_functions(header: str) -> tuple[str, ...]:
    """The entry points a bundled header declares, in order."""
    text = (HEADERS / header).read_text()
    return tuple(re.findall(r"^[A-Za-z][^\n(]*?\b(\w+)\((?:[^()]|\([^()]*\))*\);$", text, re.M))


@lru_cache(maxsize=None)
def _header_constants(header: str) -> dict[str, int]:
    text = (HEADERS / header).read_text()
    return {name: int(value, 0) for name, value in
            re.findall(r"^#define\s+(\w+)\s+(0x[0-9A-Fa-f]+|\d+)\s*$", text, re.M)}


def header_constant(header: str, name: str) -> int:
    """The value a bundled header gives ``name`` (so that tables need no second copy)."""
    return _header_constants(header)[name]


def _finite(values) -> bool:
    for value in values:
        if value != value or value in (math.inf, -math.inf):
            return False
    return True


def _float_overflow_allowed(method: Callable) -> Callable:
    """``method`` with numpy's overflow and inf × 0 warnings off: a script's huge transform
    overflows to ±inf (and then NaN) in Mesa's float maths too, a result and no fault."""
    def call(self, *args, **kwargs):
        with np.errstate(over="ignore", invalid="ignore"):
            return method(self, *args, **kwargs)
    call.__name__ = call.__qualname__ = method.__name__
    call.__doc__ = method.__doc__
    return call


class ScriptGLState(GLState):
    """GLState with the source position taken from the running script, and fast setters
    for values that arrive already rounded to float32."""

    def __init__(self, context: ScriptContext) -> None:
        self._context = context
        self._position_override: tuple | None = None
        self._tracked_color_pending = False
        super().__init__()

    @property
    def source_position(self) -> tuple | None:
        """Where the current call is: the display-list entry being replayed, or the
        interpreter's current call."""
        if self._position_override is not None:
            return self._position_override
        position = self._context.position
        return (position.file, position.line, position.column) if position else None

    @source_position.setter
    def source_position(self, value) -> None:
        self._position_override = value

    def _error(self, code: int, function: str, message: str) -> None:
        super()._error(code, function, message)
        record = self.errors[-1]
        where = SourcePosition(*record.position) if record.position else None
        self._context.log.append(LogEntry(
            "warning", f"GL error {ERROR_NAMES.get(code, hex(code))} in {function}: {message} "
                       f"(the call is ignored, as GL does)", where))

    # -- fast setters (values already float32) ------------------------------------------
    def normal_f32(self, x, y, z) -> None:
        self.current_normal = (x, y, z)

    def color_f32(self, r, g, b, a) -> None:
        # With GL_COLOR_MATERIAL on, lighting reads the tracked properties from each vertex's
        # colour, so the material itself is brought up to date only when something reads it.
        self.current_color = (r, g, b, a)
        self._tracked_color_pending = True

    def flush_tracked_color(self) -> None:
        """Applies the current colour to the materials GL_COLOR_MATERIAL tracks."""
        if self._tracked_color_pending:
            self._tracked_color_pending = False
            if GL_COLOR_MATERIAL in self.enabled:
                self._track_color(self.current_color, invalidate=False)

    def lighting_setup(self):
        if self._setup_cache is None:
            self.flush_tracked_color()
        return super().lighting_setup()

    def _set_capability(self, cap: int, on: bool, function: str) -> None:
        self.flush_tracked_color()
        super()._set_capability(cap, on, function)

    def glColorMaterial(self, face: int, mode: int) -> None:
        self.flush_tracked_color()
        super().glColorMaterial(face, mode)

    def glMaterialfv(self, *args, **kwargs) -> None:
        self.flush_tracked_color()
        super().glMaterialfv(*args, **kwargs)

    def vertex(self, x, y, z, w) -> None:
        primitive = self._open
        if primitive is None:
            return  # outside glBegin/glEnd a vertex has no effect
        setup = self._setup_cache
        if setup is None:
            setup = self.lighting_setup()
        setups = primitive.setups
        if not setups or setups[-1] is not setup:
            setups.append(setup)
        primitive.positions.append((x, y, z, w))
        primitive.normals.append(self.current_normal)
        primitive.colors.append(self.current_color)
        primitive.setup_index.append(len(setups) - 1)


# the calls that build or apply the current matrices
for _name in ("glLightfv", "glScalef", "glTranslatef", "glRotatef", "glLoadMatrixf", "glMultMatrixf",
              "glOrtho", "glFrustum", "gluPerspective", "gluLookAt", "gluOrtho2D"):
    setattr(ScriptGLState, _name, _float_overflow_allowed(getattr(GLState, _name)))
del _name


class GLLibrary:
    """The GL entry points of one script run, over one ``ScriptGLState``."""

    def __init__(self, context: ScriptContext, list_memory_bytes: int = 256 * 2**20) -> None:
        self.context = context
        self.state = ScriptGLState(context)
        self.lists = DisplayLists(self.state, context, list_memory_bytes)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.viewport = (0, 0, 300, 300)
        self.view: np.ndarray | None = None      # what gluLookAt set on an identity modelview
        self.cosmetic_enabled: set[int] = {0x0BD0}  # GL_DITHER is on by default
        self._compile_begin_open = False         # GL_COMPILE: the list has an open glBegin
        self._attrib_stack: list[dict] = []
        self._warned: set = set()
        self.functions: dict[str, Callable] = {}
        self._build()

    # -- plumbing ------------------------------------------------------------------------
    def warn_once(self, text: str) -> None:
        position = self.context.position
        key = (text, position)
        if key not in self._warned:
            self._warned.add(key)
            self.context.warn(text)

    def emit(self, run: Callable, *args):
        """Runs a GL command, or records it into the list being compiled."""
        lists = self.lists
        if lists.recording is not None:
            lists.record(run, args)
            if not lists.execute_while_recording:
                return None
        return run(*args)

    def _load(self, function: str, pointer, count: int, integers: bool = False) -> tuple:
        """``count`` numbers from a script array (GL copies array arguments at the call)."""
        if pointer is None:
            raise ScriptError(f"{function}: the array argument is NULL")
        if not hasattr(pointer, "load"):
            raise ScriptError(f"{function}: expects an array, not {pointer!r}")
        values = tuple(pointer.load(count))
        for value in values:
            if type(value) is not int and (integers or type(value) is not float):
                kind = "an integer" if integers else "a number"
                raise ScriptError(f"{function}: the array holds {value!r} where {kind} is expected "
                                  f"(is it an array of the type the call names?)")
        return values

    def _load_finite(self, function: str, pointer, count: int) -> tuple:
        values = self._load(function, pointer, count)
        if not _finite(values):
            raise ScriptError(f"{function}: NaN or infinite value in {list(values)}")
        return values

    def _check_finite(self, function: str, *values) -> None:
        if not _finite(values):
            raise ScriptError(f"{function}: NaN or infinite argument in {list(values)}")

    def _build(self) -> None:
        table = self.functions
        for header in ("gl.h",):
            for name in declared_functions(header):
                table[name] = self._unsupported(name)
        for name in table:
            if name in _IGNORED or _IGNORED_PATTERN.fullmatch(name):
                table[name] = self._ignored(name, _IGNORED.get(name, ""))
            for pattern, reason in _REJECTED_FAMILIES:
                if re.fullmatch(pattern, name):
                    table[name] = self._rejected(name, reason)
        table.update(self._state_functions())
        table.update(self._matrix_functions())
        table.update(self._drawing_functions())
        table.update(self._list_functions())
        table.update(self._query_functions())
        table["glGetString"] = self.get_string
        table["glPushAttrib"] = lambda mask: self.emit(self.push_attrib, mask)
        table["glPopAttrib"] = lambda: self.emit(self.pop_attrib)

    def _unsupported(self, name: str) -> Callable:
        def call(*args):
            raise ScriptError(f"{name} is not supported by the importer (outside the GL 1.x "
                              f"lighting and geometry subset)")
        return call

    def _rejected(self, name: str, reason: str) -> Callable:
        def call(*args):
            raise ScriptError(f"{name}: {reason}")
        return call

    def _ignored(self, name: str, reason: str) -> Callable:
        text = f"{name} ignored: {reason or 'it changes neither lighting nor geometry'}"

        def call(*args):
            self.warn_once(text)
            return 0
        return call

    # -- state ---------------------------------------------------------------------------
    def _state_functions(self) -> dict[str, Callable]:
        state, emit, load_finite = self.state, self.emit, self._load_finite

        def light_count(pname: int) -> int:
            return 4 if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION) else \
                3 if pname == GL_SPOT_DIRECTION else 1

        def material_count(pname: int) -> int:
            return 1 if pname == GL_SHININESS else 3 if pname == GL_COLOR_INDEXES else 4

        def light_model_count(pname: int) -> int:
            return 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1

        def scalar(name, run):
            def call(a, b, value):
                self._check_finite(name, value)
                emit(run, a, b, value)
            return call

        def vector(name, run, count):
            def call(a, b, pointer):
                emit(run, a, b, load_finite(name, pointer, count(b)))
            return call

        def model_scalar(name, run):
            def call(pname, value):
                self._check_finite(name, value)
                emit(run, pname, value)
            return call

        def model_vector(name, run):
            def call(pname, pointer):
                emit(run, pname, load_finite(name, pointer, light_model_count(pname)))
            return call

        def enable(cap):
            self._capability(cap, True, "glEnable")

        def disable(cap):
            self._capability(cap, False, "glDisable")

        def clear_color(r, g, b, a):
            self._check_finite("glClearColor", r, g, b, a)
            emit(self._set_clear_color, r, g, b, a)

        def polygon_mode(face, mode):
            if mode != GL_FILL:
                self.warn_once("glPolygonMode ignored: only filled polygons are imported "
                               "(wireframe and point modes are not modelled)")

        return {
            "glLightf": scalar("glLightf", state.glLightf), "glLighti": scalar("glLighti", state.glLighti),
            "glLightfv": vector("glLightfv", state.glLightfv, light_count),
            "glLightiv": vector("glLightiv", state.glLightiv, light_count),
            "glMaterialf": scalar("glMaterialf", state.glMaterialf),
            "glMateriali": scalar("glMateriali", state.glMateriali),
            "glMaterialfv": vector("glMaterialfv", state.glMaterialfv, material_count),
            "glMaterialiv": vector("glMaterialiv", state.glMaterialiv, material_count),
            "glLightModelf": model_scalar("glLightModelf", state.glLightModelf),
            "glLightModeli": model_scalar("glLightModeli", state.glLightModeli),
            "glLightModelfv": model_vector("glLightModelfv", state.glLightModelfv),
            "glLightModeliv": model_vector("glLightModeliv", state.glLightModeliv),
            "glColorMaterial": lambda face, mode: emit(state.glColorMaterial, face, mode),
            "glShadeModel": lambda mode: emit(state.glShadeModel, mode),
            "glFrontFace": lambda mode: emit(state.glFrontFace, mode),
            "glCullFace": lambda mode: emit(state.glCullFace, mode),
            "glEnable": enable, "glDisable": disable,
            "glClearColor": clear_color,
            "glViewport": lambda x, y, w, h: emit(self._set_viewport, x, y, w, h),
            "glPolygonMode": polygon_mode,
        }

    def _capability(self, cap: int, on: bool, function: str) -> None:
        if cap in _TEXTURE_CAPABILITIES:
            raise ScriptError(f"{function}({_capability_name(cap)}): {TEXTURES}")
        if GL_CLIP_PLANE0 <= cap < GL_CLIP_PLANE0 + 6:
            raise ScriptError(f"{function}(GL_CLIP_PLANE{cap - GL_CLIP_PLANE0}): user clip planes are "
                              f"outside what Legacy GL Lighting imports")
        if cap in _COSMETIC_CAPABILITIES and on and cap != 0x0BD0:
            self.warn_once(f"{function}({_COSMETIC_CAPABILITIES[cap]}) ignored: it changes neither "
                           f"lighting nor geometry")
        self.emit(self._set_enabled, cap, on)

    def _set_enabled(self, cap: int, on: bool) -> None:
        state = self.state
        if cap in _COSMETIC_CAPABILITIES:
            if state._outside_begin_end("glEnable" if on else "glDisable"):
                (self.cosmetic_enabled.add if on else self.cosmetic_enabled.discard)(cap)
        else:
            (state.glEnable if on else state.glDisable)(cap)

    def _set_clear_color(self, r, g, b, a) -> None:
        if self.state._outside_begin_end("glClearColor"):
            self.clear_color = tuple(min(max(v, 0.0), 1.0) for v in (r, g, b, a))

    def _set_viewport(self, x, y, width, height) -> None:
        if not self.state._outside_begin_end("glViewport"):
            return
        if width < 0 or height < 0:
            self.state._error(GL_INVALID_VALUE, "glViewport", f"negative size {width}x{height}")
            return
        self.viewport = (x, y, width, height)

    # -- matrices ------------------------------------------------------------------------
    def _matrix_functions(self) -> dict[str, Callable]:
        state, emit, check = self.state, self.emit, self._check_finite

        def three(name, run):
            def call(x, y, z):
                check(name, x, y, z)
                emit(run, x, y, z)
            return call

        def rotate(name):
            def call(angle, x, y, z):
                check(name, angle, x, y, z)
                emit(state.glRotatef, angle, x, y, z)
            return call

        def six(name, run):
            def call(left, right, bottom, top, near, far):
                check(name, left, right, bottom, top, near, far)
                emit(run, left, right, bottom, top, near, far)
            return call

        def matrix(name, run, transpose=False):
            def call(pointer):
                values = self._load_finite(name, pointer, 16)
                if transpose:
                    values = tuple(values[4 * (i % 4) + i // 4] for i in range(16))
                emit(run, values)
            return call

        return {
            "glMatrixMode": lambda mode: emit(state.glMatrixMode, mode),
            "glLoadIdentity": lambda: emit(state.glLoadIdentity),
            "glPushMatrix": lambda: emit(state.glPushMatrix),
            "glPopMatrix": lambda: emit(state.glPopMatrix),
            "glLoadMatrixf": matrix("glLoadMatrixf", state.glLoadMatrixf),
            "glLoadMatrixd": matrix("glLoadMatrixd", state.glLoadMatrixf),
            "glMultMatrixf": matrix("glMultMatrixf", state.glMultMatrixf),
            "glMultMatrixd": matrix("glMultMatrixd", state.glMultMatrixf),
            "glLoadTransposeMatrixf": matrix("glLoadTransposeMatrixf", state.glLoadMatrixf, True),
            "glLoadTransposeMatrixd": matrix("glLoadTransposeMatrixd", state.glLoadMatrixf, True),
            "glMultTransposeMatrixf": matrix("glMultTransposeMatrixf", state.glMultMatrixf, True),
            "glMultTransposeMatrixd": matrix("glMultTransposeMatrixd", state.glMultMatrixf, True),
            "glTranslatef": three("glTranslatef", state.glTranslatef),
            "glTranslated": three("glTranslated", state.glTranslatef),
            "glScalef": three("glScalef", state.glScalef), "glScaled": three("glScaled", state.glScalef),
            "glRotatef": rotate("glRotatef"), "glRotated": rotate("glRotated"),
            "glOrtho": six("glOrtho", state.glOrtho), "glFrustum": six("glFrustum", state.glFrustum),
        }

    def look_at(self, *args) -> None:
        """gluLookAt's executor: also notes the viewing transform for the Blender camera."""
        state = self.state
        on_identity = (state.matrix_mode == GL_MODELVIEW and not state.inside_begin_end
                       and np.array_equal(state.modelview, matrices.identity()))
        state.gluLookAt(*args)
        if on_identity:
            self.view = state.modelview.copy()

    # -- drawing -------------------------------------------------------------------------
    def _drawing_functions(self) -> dict[str, Callable]:
        state, lists = self.state, self.lists
        vertex, normal, color = state.vertex, state.normal_f32, state.color_f32
        record = lists.record
        table: dict[str, Callable] = {}

        def begin(mode):
            if lists.recording is not None:
                if self._compile_begin_open and not lists.execute_while_recording:
                    raise ScriptError("glBegin inside glBegin/glEnd (the display list being compiled "
                                      "already has an open glBegin)")
                self._compile_begin_open = True
                record(self.begin, (mode,))
                if not lists.execute_while_recording:
                    return
            self.begin(mode)

        def end():
            if lists.recording is not None:
                self._compile_begin_open = False
                record(self.end, ())
                if not lists.execute_while_recording:
                    return
            self.end()

        table["glBegin"], table["glEnd"] = begin, end

        # glVertex: the hot path. Four fixed-arity closures per component type.
        def vertex2(convert):
            if convert is float:
                def call(x, y):
                    if lists.recording is None:
                        vertex(x, y, 0.0, 1.0)
                    else:
                        self.emit(vertex, x, y, 0.0, 1.0)
            else:
                def call(x, y):
                    self.emit(vertex, float(x), float(y), 0.0, 1.0)
            return call

        def vertex3(convert):
            if convert is float:
                def call(x, y, z):
                    if lists.recording is None:
                        vertex(x, y, z, 1.0)
                    else:
                        self.emit(vertex, x, y, z, 1.0)
            else:
                def call(x, y, z):
                    self.emit(vertex, float(x), float(y), float(z), 1.0)
            return call

        def vertex4(convert):
            def call(x, y, z, w):
                if lists.recording is None:
                    vertex(float(x), float(y), float(z), float(w))
                else:
                    self.emit(vertex, float(x), float(y), float(z), float(w))
            return call

        def vertex_array(name, count):
            integers = name[-2] in "is"

            def call(pointer):
                values = [float(v) for v in self._load(name, pointer, count, integers)]
                values += [0.0, 1.0][len(values) - 2:] if count < 4 else []
                self.emit(vertex, *values)
            return call

        for suffix in ("f", "d", "i", "s"):
            convert = float if suffix in "fd" else int
            table[f"glVertex2{suffix}"] = vertex2(convert)
            table[f"glVertex3{suffix}"] = vertex3(convert)
            table[f"glVertex4{suffix}"] = vertex4(convert)
            for count in (2, 3, 4):
                table[f"glVertex{count}{suffix}v"] = vertex_array(f"glVertex{count}{suffix}v", count)

        # glNormal3: float arrives as float32; others convert as GL does.
        def normal3(suffix):
            if suffix == "f":
                def call(x, y, z):
                    if lists.recording is None:
                        normal(x, y, z)
                    else:
                        self.emit(normal, x, y, z)
            elif suffix == "d":
                def call(x, y, z):
                    self.emit(normal, *round3(x, y, z))
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(x, y, z):
                    self.emit(normal, convert(x), convert(y), convert(z))
            return call

        def normal_array(suffix):
            name = f"glNormal3{suffix}v"
            convert = COMPONENT_TO_FLOAT[suffix] if suffix not in "fd" else None

            def call(pointer):
                x, y, z = self._load(name, pointer, 3, integers=convert is not None)
                self.emit(normal, *(round3(x, y, z) if convert is None else map(convert, (x, y, z))))
            return call

        for suffix in ("f", "d", "b", "s", "i"):
            table[f"glNormal3{suffix}"] = normal3(suffix)
            table[f"glNormal3{suffix}v"] = normal_array(suffix)

        # glColor: {3,4} × every component type, GL's integer → float mapping.
        def color3(suffix):
            if suffix == "f":
                def call(r, g, b):
                    if lists.recording is None:
                        color(r, g, b, 1.0)
                    else:
                        self.emit(color, r, g, b, 1.0)
            elif suffix == "d":
                def call(r, g, b):
                    self.emit(color, *round3(r, g, b), 1.0)
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(r, g, b):
                    self.emit(color, convert(r), convert(g), convert(b), 1.0)
            return call

        def color4(suffix):
            if suffix == "f":
                def call(r, g, b, a):
                    if lists.recording is None:
                        color(r, g, b, a)
                    else:
                        self.emit(color, r, g, b, a)
            elif suffix == "d":
                def call(r, g, b, a):
                    self.emit(color, *round4(r, g, b, a))
            else:
                convert = COMPONENT_TO_FLOAT[suffix]

                def call(r, g, b, a):
                    self.emit(color, convert(r), convert(g), convert(b), convert(a))
            return call

        def color_array(suffix, count):
            name = f"glColor{count}{suffix}v"
            convert = COMPONENT_TO_FLOAT[suffix] if suffix not in "fd" else None

            def call(pointer):
                values = self._load(name, pointer, count, integers=convert is not None)
                values = (round4(*values, 1.0)[:count] if count == 3 else round4(*values)) \
                    if convert is None else tuple(convert(v) for v in values)
                self.emit(color, *values, *((1.0,) if count == 3 else ()))
            return call

        for suffix in ("f", "d", "b", "ub", "s", "us", "i", "ui"):
            table[f"glColor3{suffix}"] = color3(suffix)
            table[f"glColor4{suffix}"] = color4(suffix)
            table[f"glColor3{suffix}v"] = color_array(suffix, 3)
            table[f"glColor4{suffix}v"] = color_array(suffix, 4)

        # glRect: a quad in the z = 0 plane (Mesa draws it as GL_QUADS).
        def rect(name):
            def call(x1, y1, x2, y2):
                self._check_finite(name, x1, y1, x2, y2)
                self.emit(self.rect, float(x1), float(y1), float(x2), float(y2))
            return call

        def rect_array(name):
            def call(first, second):
                (x1, y1), (x2, y2) = self._load(name, first, 2), self._load(name, second, 2)
                self.emit(self.rect, float(x1), float(y1), float(x2), float(y2))
            return call

        for suffix in ("f", "d", "i", "s"):
            table[f"glRect{suffix}"] = rect(f"glRect{suffix}")
            table[f"glRect{suffix}v"] = rect_array(f"glRect{suffix}v")
        return table

    def begin(self, mode: int) -> None:
        state = self.state
        if state.inside_begin_end:
            where = ":".join(str(p) for p in state._open.position) if state._open.position else "?"
            raise ScriptError(f"glBegin inside glBegin/glEnd (the primitive begun at {where} has no glEnd yet)")
        state.glBegin(mode)

    def end(self) -> None:
        state = self.state
        count = len(state.primitives)
        state.glEnd()
        if len(state.primitives) > count:
            primitive = state.primitives[-1]
            for label, values in (("vertex", primitive.positions), ("normal", primitive.normals),
                                  ("colour", primitive.colors)):
                if values.size and not np.isfinite(values).all():
                    row = int(np.nonzero(~np.isfinite(values).all(axis=1))[0][0])
                    del state.primitives[-1]
                    raise ScriptError(f"glEnd: {label} {row} of this primitive is NaN or infinite "
                                      f"({values[row].tolist()}); the primitive is not drawn")

    def rect(self, x1, y1, x2, y2) -> None:
        state = self.state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, "glRect", "not allowed between glBegin and glEnd")
            return
        state.glBegin(GL_QUADS)
        for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
            state.vertex(x, y, 0.0, 1.0)
        state.glEnd()

    def get_string(self, name: int):
        text = GL_STRINGS.get(name)
        if text is None:
            self.state._error(GL_INVALID_ENUM, "glGetString", f"invalid name {name:#x}")
            return None
        return c_string(text)

    # -- attribute stack -----------------------------------------------------------------
    def push_attrib(self, mask: int) -> None:
        """glPushAttrib for the state the importer models (GL 1.5 table 6.x, by group)."""
        state = self.state
        if not state._outside_begin_end("glPushAttrib"):
            return
        if len(self._attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
            state._error(GL_STACK_OVERFLOW, "glPushAttrib", f"attribute stack is full ({MAX_ATTRIB_STACK_DEPTH} deep)")
            return
        state.flush_tracked_color()
        saved = {"mask": mask, "enabled": set(state.enabled), "cosmetic": set(self.cosmetic_enabled),
                 "light_enables": [light.enabled for light in state.lights]}
        if mask & GL_CURRENT_BIT:
            saved["current"] = (state.current_color, state.current_normal)
        if mask & GL_LIGHTING_BIT:
            saved["lighting"] = (list(state.lights), dict(state.materials), state.light_model,
                                 state.color_material_face, state.color_material_mode, state.shade_model)
        if mask & GL_POLYGON_BIT:
            saved["polygon"] = (state.cull_face_mode, state.front_face)
        if mask & GL_TRANSFORM_BIT:
            saved["transform"] = state.matrix_mode
        if mask & GL_VIEWPORT_BIT:
            saved["viewport"] = self.viewport
        if mask & GL_COLOR_BUFFER_BIT:
            saved["color_buffer"] = self.clear_color
        self._attrib_stack.append(saved)

    def pop_attrib(self) -> None:
        state = self.state
        if not state._outside_begin_end("glPopAttrib"):
            return
        if not self._attrib_stack:
            state._error(GL_STACK_UNDERFLOW, "glPopAttrib", "attribute stack is empty")
            return
        saved = self._attrib_stack.pop()
        mask = saved["mask"]
        state.flush_tracked_color()
        if "current" in saved:
            state.current_color, state.current_normal = saved["current"]
        if "lighting" in saved:
            lights, materials, state.light_model, state.color_material_face, \
                state.color_material_mode, state.shade_model = saved["lighting"]
            state.lights, state.materials = list(lights), dict(materials)
        if "polygon" in saved:
            state.cull_face_mode, state.front_face = saved["polygon"]
        if "transform" in saved:
            state.matrix_mode = saved["transform"]
        if "viewport" in saved:
            self.viewport = saved["viewport"]
        if "color_buffer" in saved:
            self.clear_color = saved["color_buffer"]
        # enable flags: every group restores those of its own capabilities
        restored = set()
        if mask & GL_ENABLE_BIT:
            restored |= _STATE_CAPABILITIES | set(_COSMETIC_CAPABILITIES)
        if mask & GL_LIGHTING_BIT:
            restored |= {GL_LIGHTING, GL_COLOR_MATERIAL}
        if mask & GL_POLYGON_BIT:
            restored |= {GL_CULL_FACE}
        if mask & GL_TRANSFORM_BIT:
            restored |= {GL_NORMALIZE, GL_RESCALE_NORMAL}
        if mask & GL_DEPTH_BUFFER_BIT:
            restored |= {GL_DEPTH_TEST}
        if mask & GL_COLOR_BUFFER_BIT:
            restored |= {0x0BC0, 0x0BE2, 0x0BD0, 0x0BF1, 0x0BF2}   # alpha test, blend, dither, logic ops
        for cap in restored:
            target, was_on = (self.cosmetic_enabled, cap in saved["cosmetic"]) if cap in _COSMETIC_CAPABILITIES \
                else (state.enabled, cap in saved["enabled"])
            (target.add if was_on else target.discard)(cap)
        if mask & (GL_ENABLE_BIT | GL_LIGHTING_BIT):
            state.lights = [replace(light, enabled=on) for light, on in zip(state.lights, saved["light_enables"])]
        state._changed()

    # -- display lists -------------------------------------------------------------------
    def _list_functions(self) -> dict[str, Callable]:
        lists, emit = self.lists, self.emit

        def new_list(name, mode):
            lists.new_list(name, mode)
            self._compile_begin_open = False

        def call_lists(count, kind, pointer):
            names = self._list_names(count, kind, pointer)
            if names is not None:
                emit(lists.call_lists, names)

        return {
            "glGenLists": lists.gen_lists, "glNewList": new_list, "glEndList": lists.end_list,
            "glDeleteLists": lists.delete_lists, "glIsList": lambda name: int(lists.is_list(name)),
            "glCallList": lambda name: emit(lists.call_list, name), "glCallLists": call_lists,
            "glListBase": lambda base: emit(lists.list_base, base),
        }

    def _list_names(self, count: int, kind: int, pointer) -> tuple | None:
        """glCallLists' offsets, read as ``kind`` (the script's array holds that C type)."""
        state = self.state
        if count < 0:
            state._error(GL_INVALID_VALUE, "glCallLists", f"negative count {count}")
            return None
        widths = {GL_2_BYTES: 2, GL_3_BYTES: 3, GL_4_BYTES: 4}
        if kind not in (GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                        GL_UNSIGNED_INT, GL_FLOAT, *widths):
            state._error(GL_INVALID_ENUM, "glCallLists", f"invalid type {kind:#x}")
            return None
        if count == 0:
            return ()
        if kind in widths:
            width = widths[kind]
            data = [int(v) & 0xFF for v in self._load("glCallLists", pointer, count * width)]
            return tuple(sum(data[i * width + k] << (8 * (width - 1 - k)) for k in range(width))
                         for i in range(count))
        values = self._load("glCallLists", pointer, count)
        if kind == GL_FLOAT:
            return tuple(int(v) for v in values)
        bits = {GL_BYTE: 8, GL_UNSIGNED_BYTE: 8, GL_SHORT: 16, GL_UNSIGNED_SHORT: 16}.get(kind, 32)
        mask = (1 << bits) - 1
        signed = kind in (GL_BYTE, GL_SHORT, GL_INT)
        names = []
        for value in values:
            value = int(value) & mask
            names.append(value - (1 << bits) if signed and value >> (bits - 1) else value)
        return tuple(names)

    # -- queries -------------------------------------------------------------------------
    def _query_functions(self) -> dict[str, Callable]:
        state = self.state

        def getter(name, convert):
            def call(pname, pointer):
                values = self.query(pname, name)
                if values is None:
                    return
                if pointer is None:
                    raise ScriptError(f"{name}: the array argument is NULL")
                pointer.store([convert(v, kind) for v, kind in values])
            return call

        def as_float(value, kind):
            return _f32(float(value))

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

        def light_getter(name, convert):
            def call(light, pname, pointer):
                values = self._light_values(light, pname, name)
                if values is not None:
                    self._store(name, pointer, [convert(v, k) for v, k in values])
            return call

        def material_getter(name, convert):
            def call(face, pname, pointer):
                values = self._material_values(face, pname, name)
                if values is not None:
                    self._store(name, pointer, [convert(v, k) for v, k in values])
            return call

        return {
            "glGetFloatv": getter("glGetFloatv", as_float), "glGetDoublev": getter("glGetDoublev", as_double),
            "glGetIntegerv": getter("glGetIntegerv", as_int), "glGetBooleanv": getter("glGetBooleanv", as_bool),
            "glGetLightfv": light_getter("glGetLightfv", as_float),
            "glGetLightiv": light_getter("glGetLightiv", as_int),
            "glGetMaterialfv": material_getter("glGetMaterialfv", as_float),
            "glGetMaterialiv": material_getter("glGetMaterialiv", as_int),
            "glGetError": state.glGetError,
            "glIsEnabled": self.is_enabled,
        }

    def _store(self, name: str, pointer, values: list) -> None:
        if pointer is None:
            raise ScriptError(f"{name}: the array argument is NULL")
        pointer.store(values)

    def is_enabled(self, cap: int) -> int:
        if cap in _COSMETIC_CAPABILITIES:
            return int(cap in self.cosmetic_enabled)
        if cap in _TEXTURE_CAPABILITIES or GL_CLIP_PLANE0 <= cap < GL_CLIP_PLANE0 + 6:
            return 0
        if state_cap(cap) or cap in _STATE_CAPABILITIES:
            return int(self.state.glIsEnabled(cap))
        self.state._error(GL_INVALID_ENUM, "glIsEnabled", f"unknown capability {cap:#x}")
        return 0

    def query(self, pname: int, function: str) -> list[tuple[float, str]] | None:
        """glGet's values for ``pname`` as (value, kind) pairs; None (and GL_INVALID_ENUM)
        for a parameter the importer does not model."""
        state = self.state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, function, "not allowed between glBegin and glEnd")
            return None

        def matrix(m):
            return [(v, "float") for v in np.asarray(m).T.reshape(16)]

        if state_cap(pname) or pname in _STATE_CAPABILITIES or pname in _COSMETIC_CAPABILITIES:
            return [(self.is_enabled(pname), "bool")]
        table = {
            0x0BA6: lambda: matrix(state.modelview),                        # GL_MODELVIEW_MATRIX
            0x0BA7: lambda: matrix(state.projection),                       # GL_PROJECTION_MATRIX
            0x0BA8: lambda: matrix(state.stacks[GL_TEXTURE][-1]),          # GL_TEXTURE_MATRIX
            0x0BA2: lambda: [(v, "int") for v in self.viewport],            # GL_VIEWPORT
            0x0B00: lambda: [(v, "color") for v in state.current_color],    # GL_CURRENT_COLOR
            0x0B02: lambda: [(v, "float") for v in state.current_normal],   # GL_CURRENT_NORMAL
            0x0C22: lambda: [(v, "color") for v in self.clear_color],       # GL_COLOR_CLEAR_VALUE
            0x0BA0: lambda: [(state.matrix_mode, "int")],                   # GL_MATRIX_MODE
            GL_SHADE_MODEL: lambda: [(state.shade_model, "int")],
            0x0B46: lambda: [(state.front_face, "int")],                    # GL_FRONT_FACE
            0x0B45: lambda: [(state.cull_face_mode, "int")],                # GL_CULL_FACE_MODE
            0x0D31: lambda: [(MAX_LIGHTS, "int")],                          # GL_MAX_LIGHTS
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
            0x0B32: lambda: [(self.lists.base, "int")],                     # GL_LIST_BASE
            0x0B33: lambda: [(self.lists.recording_name, "int")],           # GL_LIST_INDEX
            0x0B30: lambda: [(self.lists.recording_mode, "int")],           # GL_LIST_MODE
            0x0B31: lambda: [(MAX_LIST_NESTING, "int")],                    # GL_MAX_LIST_NESTING
        }
        produce = table.get(pname)
        if produce is None:
            state._error(GL_INVALID_ENUM, function, f"parameter {pname:#x} is not one the importer models")
            return None
        return produce()

    def _light_values(self, light: int, pname: int, function: str):
        state = self.state
        index = light - GL_LIGHT0
        if not 0 <= index < MAX_LIGHTS:
            state._error(GL_INVALID_ENUM, function, f"unknown light {light:#x}")
            return None
        source = state.lights[index]
        fields = {GL_AMBIENT: ("ambient", "color"), GL_DIFFUSE: ("diffuse", "color"),
                  GL_SPECULAR: ("specular", "color"), GL_POSITION: ("position", "float"),
                  GL_SPOT_DIRECTION: ("spot_direction", "float"),
                  GL_SPOT_EXPONENT: ("spot_exponent", "float"), GL_SPOT_CUTOFF: ("spot_cutoff", "float"),
                  GL_CONSTANT_ATTENUATION: ("constant_attenuation", "float"),
                  GL_LINEAR_ATTENUATION: ("linear_attenuation", "float"),
                  GL_QUADRATIC_ATTENUATION: ("quadratic_attenuation", "float")}
        if pname not in fields:
            state._error(GL_INVALID_ENUM, function, f"unknown light parameter {pname:#x}")
            return None
        attribute, kind = fields[pname]
        value = getattr(source, attribute)
        return [(v, kind) for v in (value if isinstance(value, tuple) else (value,))]

    def _material_values(self, face: int, pname: int, function: str):
        state = self.state
        side = {GL_FRONT: "front", GL_BACK: "back"}.get(face)
        if side is None:
            state._error(GL_INVALID_ENUM, function, f"invalid face {face:#x} (GL_FRONT or GL_BACK)")
            return None
        fields = {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                  GL_EMISSION: "emission", GL_SHININESS: "shininess"}
        if pname not in fields:
            state._error(GL_INVALID_ENUM, function, f"unknown material parameter {pname:#x}")
            return None
        state.flush_tracked_color()
        value = getattr(state.materials[side], fields[pname])
        if isinstance(value, tuple):
            return [(v, "color") for v in value]
        return [(value, "float")]


def state_cap(cap: int) -> bool:
    """Whether ``cap`` is a light (GL_LIGHT0..7)."""
    return 0 <= cap - GL_LIGHT0 < MAX_LIGHTS


def _capability_name(cap: int) -> str:
    names = {GL_TEXTURE_1D: "GL_TEXTURE_1D", GL_TEXTURE_2D: "GL_TEXTURE_2D", GL_TEXTURE_3D: "GL_TEXTURE_3D",
             GL_TEXTURE_CUBE_MAP: "GL_TEXTURE_CUBE_MAP", GL_TEXTURE_GEN_S: "GL_TEXTURE_GEN_S",
             GL_TEXTURE_GEN_T: "GL_TEXTURE_GEN_T", GL_TEXTURE_GEN_R: "GL_TEXTURE_GEN_R",
             GL_TEXTURE_GEN_Q: "GL_TEXTURE_GEN_Q"}
    return names.get(cap, f"{cap:#x}")
