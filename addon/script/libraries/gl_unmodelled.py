"""State the importer does not model, kept with where it was set, and refused at the first draw
it changes.

Whether such a call changes the frame depends on its arguments and on what is on when
something is drawn (``gl_classification`` has the rules, by family): glDepthFunc(GL_GREATER)
changes nothing while the depth test is off, glBlendFunc nothing while GL_BLEND is off,
glLineStipple nothing but lines. So each setter here records its value (only when it is
not GL's default) with the source position of the call that set it (a display-list
entry's own position when a list replays it), and warns once at that call; every draw
(``check_draw``: a glBegin/glEnd primitive, so glRect and the GLUT and GLU shapes too)
asks the rules whether the state in force changes it. The first that does is a
``NotModelledError``:

    scene.c:12:5: glBlendFunc(GL_SRC_ALPHA, GL_ONE) changes the GL_TRIANGLES drawn at
    scene.c:20:5 (GL_BLEND enabled at scene.c:11:5): blending with these factors is not modelled

The leading position is the call that set the state, the one to change; the draw it
changes follows. With ``GLLibrary.approximate`` the same text is a warning (once per
setting) and the frame is drawn without the state. glClear is checked here too (a clear
after a draw in the frame, or one the masks or the scissor box limit), and the pixel
drawing calls whose arguments decide whether they draw (glBitmap, glDrawPixels,
glCopyPixels) and glRenderMode live here.

Fog and two blend factor pairs are modelled, but their state lives here too (their
attribute groups and draw-time checks are these): a draw with GL_FOG on carries the fog
(``gl_fog``), one blended with GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA or GL_ONE/GL_ONE its factors,
where ``gl_blend``'s conditions hold (one blended layer per pixel, nothing opaque after it).

The capabilities GLState does not keep (``gl_classification``'s harmless and draw-time
ones, and GL_FOG and GL_BLEND) are ``enabled``: capability → where it was enabled; GL_DITHER and GL_MULTISAMPLE are
on from the start. glPushAttrib/glPopAttrib save and restore ``settings`` and ``enabled``
by attribute group (``SETTING_GROUPS``, ``CAPABILITY_GROUPS``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ...gl.enums import (GL_BACK, GL_CULL_FACE, GL_DEPTH_TEST, GL_FRONT, GL_FRONT_AND_BACK, GL_INVALID_ENUM,
                         GL_INVALID_VALUE, GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_POINTS)
from .declarations import header_constant
from .gl_classification import capability_name, classify
from .gl_blend import MODELLED_FACTORS, BlendedFrame
from .gl_fog import FOG_COORD_SETTING, fog_functions, fog_in_force
from ..runtime.interface import NotModelledError, SourcePosition


def _gl(name: str) -> int:
    return header_constant("gl.h", name)


GL_ONE, GL_ZERO = _gl("GL_ONE"), _gl("GL_ZERO")
GL_FUNC_ADD, GL_FUNC_SUBTRACT = _gl("GL_FUNC_ADD"), _gl("GL_FUNC_SUBTRACT")
GL_LESS, GL_LEQUAL, GL_ALWAYS = _gl("GL_LESS"), _gl("GL_LEQUAL"), _gl("GL_ALWAYS")
GL_COPY = _gl("GL_COPY")
GL_POINT, GL_LINE, GL_FILL = _gl("GL_POINT"), _gl("GL_LINE"), _gl("GL_FILL")
GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT = _gl("GL_COLOR_BUFFER_BIT"), _gl("GL_DEPTH_BUFFER_BIT")
GL_RENDER, GL_SELECT, GL_FEEDBACK = _gl("GL_RENDER"), _gl("GL_SELECT"), _gl("GL_FEEDBACK")
BLEND, FOG, ALPHA_TEST = _gl("GL_BLEND"), _gl("GL_FOG"), _gl("GL_ALPHA_TEST")
SCISSOR_TEST, COLOR_LOGIC_OP, STENCIL_TEST = _gl("GL_SCISSOR_TEST"), _gl("GL_COLOR_LOGIC_OP"), _gl("GL_STENCIL_TEST")
POINT_SMOOTH, LINE_SMOOTH = _gl("GL_POINT_SMOOTH"), _gl("GL_LINE_SMOOTH")
LINE_STIPPLE, POLYGON_STIPPLE = _gl("GL_LINE_STIPPLE"), _gl("GL_POLYGON_STIPPLE")
POLYGON_OFFSET_FILL = _gl("GL_POLYGON_OFFSET_FILL")
DITHER, MULTISAMPLE = _gl("GL_DITHER"), _gl("GL_MULTISAMPLE")
ON_BY_DEFAULT = (DITHER, MULTISAMPLE)
# The capabilities a draw's rules read: with none of them on and no setting recorded, a
# draw needs no look.
DRAW_CAPABILITIES = frozenset({BLEND, FOG, ALPHA_TEST, SCISSOR_TEST, COLOR_LOGIC_OP, STENCIL_TEST,
                               POINT_SMOOTH, LINE_SMOOTH, LINE_STIPPLE, POLYGON_STIPPLE, POLYGON_OFFSET_FILL})

_FUNCTIONS = {_gl(f"GL_{n}"): f"GL_{n}" for n in ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL",
                                                   "GEQUAL", "ALWAYS")}
_BLEND_FACTORS = {_gl(f"GL_{n}"): f"GL_{n}" for n in (
    "ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR", "SRC_ALPHA",
    "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA", "SRC_ALPHA_SATURATE", "CONSTANT_COLOR",
    "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA")}
_BLEND_EQUATIONS = {_gl(f"GL_{n}"): f"GL_{n}" for n in ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT",
                                                         "MIN", "MAX")}
_LOGIC_OPS = {_gl(f"GL_{n}"): f"GL_{n}" for n in (
    "CLEAR", "AND", "AND_REVERSE", "COPY", "AND_INVERTED", "NOOP", "XOR", "OR", "NOR", "EQUIV", "INVERT",
    "OR_REVERSE", "COPY_INVERTED", "OR_INVERTED", "NAND", "SET")}
_POLYGON_MODES = {GL_POINT: "GL_POINT", GL_LINE: "GL_LINE", GL_FILL: "GL_FILL"}
_FACES = {GL_FRONT: "GL_FRONT", GL_BACK: "GL_BACK", GL_FRONT_AND_BACK: "GL_FRONT_AND_BACK"}
_BUFFERS = {_gl(f"GL_{n}"): f"GL_{n}" for n in (
    "NONE", "FRONT_LEFT", "FRONT_RIGHT", "BACK_LEFT", "BACK_RIGHT", "FRONT", "BACK", "LEFT", "RIGHT",
    "FRONT_AND_BACK", "AUX0", "AUX1", "AUX2", "AUX3")}
# The draw buffers that include the one the frame is read from (the back-left buffer of a
# double-buffered window, the front-left one of a single-buffered one).
_HOLDS_FRAME = {True: {_gl(n) for n in ("GL_BACK", "GL_BACK_LEFT", "GL_LEFT", "GL_FRONT_AND_BACK")},
                False: {_gl(n) for n in ("GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_FRONT_AND_BACK")}}
_MODE_NAMES = {value: f"GL_{name}" for value, name in (
    (0, "POINTS"), (1, "LINES"), (2, "LINE_LOOP"), (3, "LINE_STRIP"), (4, "TRIANGLES"), (5, "TRIANGLE_STRIP"),
    (6, "TRIANGLE_FAN"), (7, "QUADS"), (8, "QUAD_STRIP"), (9, "POLYGON"))}
SOLID_STIPPLE = (0xFF,) * 128
# What the warning at a setting call says, where its family's reason is too general.
_WARNINGS = {
    "glPointSize": "points are imported 1 pixel in size",
    "glLineWidth": "lines are imported 1 pixel wide",
    "glPolygonMode": "only filled polygons are imported (wireframe and point modes are not modelled)",
    "glPolygonOffset": "polygon offsets are not modelled",
}

# glPushAttrib's groups (GL 1.5 table 6.x) for the settings and the capabilities kept here.
_ATTRIB = {name: _gl(f"GL_{name}_BIT") for name in (
    "POINT", "LINE", "POLYGON", "POLYGON_STIPPLE", "FOG", "DEPTH_BUFFER", "STENCIL_BUFFER", "VIEWPORT",
    "ENABLE", "COLOR_BUFFER", "SCISSOR", "EVAL", "MULTISAMPLE")}
SETTING_GROUPS = {
    "blend_func": "COLOR_BUFFER", "blend_equation": "COLOR_BUFFER", "blend_color": "COLOR_BUFFER",
    "alpha_func": "COLOR_BUFFER", "logic_op": "COLOR_BUFFER", "color_mask": "COLOR_BUFFER",
    "draw_buffer": "COLOR_BUFFER", "depth_func": "DEPTH_BUFFER", "depth_mask": "DEPTH_BUFFER",
    "clear_depth": "DEPTH_BUFFER", "depth_range": "VIEWPORT", "point_size": "POINT", "line_width": "LINE",
    "line_stipple": "LINE", "polygon_mode_front": "POLYGON", "polygon_mode_back": "POLYGON",
    "polygon_offset": "POLYGON", "polygon_stipple": "POLYGON_STIPPLE", "scissor": "SCISSOR",
    "stencil_func": "STENCIL_BUFFER", "fog": "FOG", FOG_COORD_SETTING: "FOG",
}
CAPABILITY_GROUPS = {
    "COLOR_BUFFER": ("GL_ALPHA_TEST", "GL_BLEND", "GL_DITHER", "GL_INDEX_LOGIC_OP", "GL_COLOR_LOGIC_OP"),
    "FOG": ("GL_FOG",), "POINT": ("GL_POINT_SMOOTH",), "LINE": ("GL_LINE_SMOOTH", "GL_LINE_STIPPLE"),
    "POLYGON": ("GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                "GL_POLYGON_OFFSET_POINT"),
    "SCISSOR": ("GL_SCISSOR_TEST",), "STENCIL_BUFFER": ("GL_STENCIL_TEST",),
    "EVAL": ("GL_AUTO_NORMAL",) + tuple(f"GL_MAP{d}_{n}" for d in (1, 2) for n in (
        "COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4",
        "VERTEX_3", "VERTEX_4")),
    "MULTISAMPLE": ("GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
                    "GL_SAMPLE_COVERAGE", "GL_SAMPLE_COVERAGE_INVERT"),
}


@dataclass(frozen=True)
class Setting:
    call: str                          # the call as messages name it: glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    value: object
    position: SourcePosition | None    # where it was called


def _where(position) -> str:
    if position is None:
        return "?"
    if isinstance(position, tuple):
        position = SourcePosition(*position)
    return str(position)


def _position(position) -> SourcePosition | None:
    return SourcePosition(*position) if isinstance(position, tuple) else position


def _name(table: dict, value: int) -> str:
    return table.get(value, f"{value:#x}")


def _number(value: float) -> str:
    return f"{value:g}"


def _mask(value: int) -> str:
    value &= 0xFFFFFFFF
    return str(value) if value < 256 else f"{value:#x}"


class UnmodelledState:
    """The unmodelled settings and capabilities of one ``GLLibrary``, and their draw-time rules."""

    def __init__(self, library) -> None:
        self.library = library
        self.state = library.state
        self.settings: dict[str, Setting] = {}             # only those away from GL's default
        self.enabled: dict[int, SourcePosition | None] = dict.fromkeys(ON_BY_DEFAULT)
        self.enabled_at: dict[int, SourcePosition | None] = {}  # GLState's capabilities: where enabled
        self.stencil_buffer = False                       # GLUT_STENCIL asked for one
        self.double_buffered = False                      # GLUT_DOUBLE
        self.polygon_stipple = SOLID_STIPPLE
        self._approximated: set = set()
        self.blending = BlendedFrame()                    # the frame's blended pixels (gl_blend)

    # -- recording ---------------------------------------------------------------------
    def _set(self, key: str, call: str, value, harmless: bool) -> None:
        """Records ``value`` for ``key``, with where it is set; forgets it where it cannot change
        the frame (GL's default, or a value llvmpipe draws the same way)."""
        if harmless:
            self.settings.pop(key, None)
        else:
            self.settings[key] = Setting(call, value, _position(self.state.source_position))

    def _value(self, key: str, default):
        setting = self.settings.get(key)
        return default if setting is None else setting.value

    def note_enable(self, cap: int, on: bool) -> None:
        """GLState's capabilities: remembers where one was enabled (for the messages)."""
        if on:
            self.enabled_at[cap] = _position(self.state.source_position)
        else:
            self.enabled_at.pop(cap, None)

    def set_enabled(self, cap: int, on: bool) -> None:
        if on:
            if cap not in self.enabled:
                self.enabled[cap] = _position(self.state.source_position)
        else:
            self.enabled.pop(cap, None)

    def warn_setting(self, name: str, call: str, changed: bool) -> None:
        """The warning at a call that sets unmodelled state (only when it leaves GL's default)."""
        if changed:
            reason = _WARNINGS.get(name) or classify(name).reason
            self.library.warn_once(f"{call} ignored: {reason}; a draw it would change is refused")

    # -- the draw-time check ------------------------------------------------------------
    def check_draw(self, primitive) -> None:
        """Refuses (or, approximating, warns about) the first unmodelled state that changes
        ``primitive`` (a GLState Primitive just ended)."""
        mode = primitive.mode
        drawn = f"the {_name(_MODE_NAMES, mode)} drawn at {_where(primitive.position)}"
        blend = self._modelled_blend()
        earlier = self.blending.blended_before(self.state.primitives)
        if blend is None and earlier is not None:
            self._refuse(self.blending.first_setting, f"drawing without blending after blended geometry (the "
                                  f"{_name(_MODE_NAMES, earlier.mode)} drawn at {_where(earlier.position)})", None, drawn)
        if not self.settings and self.enabled.keys().isdisjoint(DRAW_CAPABILITIES):
            return
        kind = "points" if mode == GL_POINTS else "lines" if mode in (GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP) \
            else "polygons"
        if FOG in self.enabled:  # fog is modelled (gl_fog): the primitive carries it
            primitive.fog = fog_in_force(self)
        found = self._rule(kind)
        if found is not None:
            setting, what, enabled = found
            self._refuse(setting, what, enabled, drawn)
        if blend is not None:  # blending modelled where no pixel gets two blended fragments (gl_blend)
            primitive.blend = blend
            twice = self.blending.add(self.state.primitives, primitive, self.library.viewport,
                                      self.settings["blend_func"])
            if twice is not None:
                self._refuse(self.settings["blend_func"], f"blending over blended fragments (window pixel "
                             f"{twice[0]}, {twice[1]} is covered twice)", BLEND, drawn)

    def _modelled_blend(self) -> str | None:
        """The modelled factor pair in force with GL_BLEND on (gl_blend.ALPHA or ADD), or None."""
        if BLEND not in self.enabled or self._value("blend_equation", GL_FUNC_ADD) != GL_FUNC_ADD:
            return None
        return MODELLED_FACTORS.get(self._value("blend_func", (GL_ONE, GL_ZERO)))

    def _enabled_note(self, cap: int) -> str:
        if cap in self.enabled:
            position = self.enabled[cap]
        elif cap in self.state.enabled:
            position = self.enabled_at.get(cap)
        else:
            return ""
        where = f" at {_where(position)}" if position is not None else ""
        return f"{capability_name(cap)} enabled{where}"

    def _enable_setting(self, cap: int) -> Setting:
        return Setting(f"glEnable({capability_name(cap)})", True, self.enabled.get(cap))

    def _rule(self, kind: str):
        """(the setting, what is not modelled, the capability whose enabling it needs) or None."""
        enabled, settings, state = self.enabled, self.settings, self.state
        if FOG in enabled:
            if FOG_COORD_SETTING in settings:
                return settings[FOG_COORD_SETTING], "fog from glFogCoord's coordinates", FOG
        if BLEND in enabled:
            factors = self._value("blend_func", (GL_ONE, GL_ZERO))
            equation = self._value("blend_equation", GL_FUNC_ADD)
            if factors != (GL_ONE, GL_ZERO):
                if factors not in MODELLED_FACTORS:
                    return settings["blend_func"], "blending with these factors", BLEND
                if equation != GL_FUNC_ADD:
                    return settings["blend_equation"], "blending with this equation", BLEND
                if kind != "polygons":
                    return settings["blend_func"], f"blending {kind}", BLEND
            elif equation not in (GL_FUNC_ADD, GL_FUNC_SUBTRACT):
                return settings["blend_equation"], "blending", BLEND
        if ALPHA_TEST in enabled and "alpha_func" in settings and settings["alpha_func"].value[0] != GL_ALWAYS:
            return settings["alpha_func"], "the alpha test", ALPHA_TEST
        if COLOR_LOGIC_OP in enabled and "logic_op" in settings:
            return settings["logic_op"], "the logic operation", COLOR_LOGIC_OP
        if SCISSOR_TEST in enabled and "scissor" in settings and not self._scissor_holds_viewport():
            return settings["scissor"], "the scissor test", SCISSOR_TEST
        if STENCIL_TEST in enabled and self.stencil_buffer and "stencil_func" in settings \
                and settings["stencil_func"].value[0] != GL_ALWAYS:
            return settings["stencil_func"], "the stencil test", STENCIL_TEST
        if "color_mask" in settings and not all(settings["color_mask"].value[:3]):
            return settings["color_mask"], "the colour mask", None
        if "draw_buffer" in settings and not self._draw_buffer_holds_frame():
            return settings["draw_buffer"], "drawing to a buffer other than the frame's", None
        if GL_DEPTH_TEST in state.enabled:
            for key, what in (("depth_func", "the depth function"), ("depth_mask", "the depth mask"),
                              ("depth_range", "the depth range"), ("clear_depth", "the depth clear value")):
                if key in settings:
                    return settings[key], what, GL_DEPTH_TEST
        if kind == "points":
            if "point_size" in settings:
                return settings["point_size"], "the point size", None
            if POINT_SMOOTH in enabled:
                return self._enable_setting(POINT_SMOOTH), "point antialiasing", None
        elif kind == "lines":
            if "line_width" in settings:
                return settings["line_width"], "the line width", None
            if LINE_SMOOTH in enabled:
                return self._enable_setting(LINE_SMOOTH), "line antialiasing", None
            if LINE_STIPPLE in enabled and "line_stipple" in settings:
                return settings["line_stipple"], "line stippling", LINE_STIPPLE
        else:
            drawn_faces = self._drawn_faces()
            for face in drawn_faces:
                key = f"polygon_mode_{face}"
                if key in settings:
                    return settings[key], "drawing polygons as outlines or points", None
            if drawn_faces:
                if POLYGON_STIPPLE in enabled and "polygon_stipple" in settings:
                    return settings["polygon_stipple"], "polygon stippling", POLYGON_STIPPLE
                if POLYGON_OFFSET_FILL in enabled and GL_DEPTH_TEST in state.enabled and "polygon_offset" in settings:
                    return settings["polygon_offset"], "the polygon offset", POLYGON_OFFSET_FILL
        return None

    def _drawn_faces(self) -> tuple[str, ...]:
        state = self.state
        if GL_CULL_FACE not in state.enabled:
            return ("front", "back")
        return {GL_FRONT: ("back",), GL_BACK: ("front",)}.get(state.cull_face_mode, ())

    def _scissor_holds_viewport(self) -> bool:
        x, y, width, height = self.settings["scissor"].value
        vx, vy, vw, vh = self.library.viewport
        return x <= vx and y <= vy and x + width >= vx + vw and y + height >= vy + vh

    def _draw_buffer_holds_frame(self) -> bool:
        return self.settings["draw_buffer"].value in _HOLDS_FRAME[self.double_buffered]

    def _refuse(self, setting: Setting, what: str, enabled_cap: int | None, drawn: str) -> None:
        note = self._enabled_note(enabled_cap) if enabled_cap is not None else ""
        message = f"{setting.call} changes {drawn}{f' ({note})' if note else ''}: {what} is not modelled"
        library = self.library
        if library.approximate:
            key = (setting.call, setting.position)
            if key not in self._approximated:
                self._approximated.add(key)
                library.warn_at(f"{message}; drawn without it (approximating)", setting.position)
            return
        raise NotModelledError(message, setting.position)

    # -- entry points -----------------------------------------------------------------------
    def functions(self) -> dict[str, Callable]:
        library, emit, state = self.library, self.library.emit, self.state

        def setter(name: str, run: Callable, describe: Callable, changed: Callable) -> Callable:
            def call(*args):
                self.warn_setting(name, describe(*args), changed(*args))
                emit(run, *args)
            return call

        def polygon_stipple(pointer):
            mask = tuple(int(v) & 0xFF for v in library.load("glPolygonStipple", pointer, 128, integers=True))
            self.warn_setting("glPolygonStipple", "glPolygonStipple", mask != SOLID_STIPPLE)
            emit(self._polygon_stipple, mask)

        def get_polygon_stipple(pointer):
            if state._outside_begin_end("glGetPolygonStipple"):
                library.store("glGetPolygonStipple", pointer, list(self.polygon_stipple))

        always = lambda *args: True  # noqa: E731
        return {
            "glBlendFunc": setter("glBlendFunc", self._blend_func,
                                  lambda s, d: f"glBlendFunc({_name(_BLEND_FACTORS, s)}, {_name(_BLEND_FACTORS, d)})",
                                  lambda s, d: (s, d) != (GL_ONE, GL_ZERO) and (s, d) not in MODELLED_FACTORS),
            "glBlendEquation": setter("glBlendEquation", self._blend_equation,
                                      lambda e: f"glBlendEquation({_name(_BLEND_EQUATIONS, e)})",
                                      lambda e: e != GL_FUNC_ADD),
            "glBlendColor": setter("glBlendColor", self._blend_color,
                                   lambda *c: f"glBlendColor({', '.join(map(_number, c))})", always),
            "glDepthFunc": setter("glDepthFunc", self._depth_func, lambda f: f"glDepthFunc({_name(_FUNCTIONS, f)})",
                                  lambda f: f not in (GL_LESS, GL_LEQUAL)),
            "glDepthMask": setter("glDepthMask", self._depth_mask,
                                  lambda m: f"glDepthMask({'GL_TRUE' if m else 'GL_FALSE'})", lambda m: not m),
            "glDepthRange": setter("glDepthRange", self._depth_range,
                                   lambda n, f: f"glDepthRange({_number(n)}, {_number(f)})",
                                   lambda n, f: (min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0)) != (0.0, 1.0)),
            "glClearDepth": setter("glClearDepth", self._clear_depth, lambda d: f"glClearDepth({_number(d)})",
                                   lambda d: min(max(d, 0.0), 1.0) != 1.0),
            "glColorMask": setter("glColorMask", self._color_mask,
                                  lambda *m: f"glColorMask({', '.join('GL_TRUE' if v else 'GL_FALSE' for v in m)})",
                                  lambda *m: not all(m)),
            "glAlphaFunc": setter("glAlphaFunc", self._alpha_func,
                                  lambda f, r: f"glAlphaFunc({_name(_FUNCTIONS, f)}, {_number(r)})",
                                  lambda f, r: f != GL_ALWAYS),
            "glLogicOp": setter("glLogicOp", self._logic_op, lambda o: f"glLogicOp({_name(_LOGIC_OPS, o)})",
                                lambda o: o != GL_COPY),
            "glScissor": setter("glScissor", self._scissor, lambda x, y, w, h: f"glScissor({x}, {y}, {w}, {h})",
                                always),
            "glStencilFunc": setter("glStencilFunc", self._stencil_func,
                                    lambda f, r, m: f"glStencilFunc({_name(_FUNCTIONS, f)}, {r}, {_mask(m)})",
                                    lambda f, r, m: f != GL_ALWAYS),
            "glPolygonOffset": setter("glPolygonOffset", self._polygon_offset,
                                      lambda f, u: f"glPolygonOffset({_number(f)}, {_number(u)})",
                                      lambda f, u: (f, u) != (0.0, 0.0)),
            "glPolygonMode": setter("glPolygonMode", self._polygon_mode,
                                    lambda f, m: f"glPolygonMode({_name(_FACES, f)}, {_name(_POLYGON_MODES, m)})",
                                    lambda f, m: m != GL_FILL),
            "glPointSize": setter("glPointSize", self._point_size, lambda s: f"glPointSize({_number(s)})",
                                  lambda s: s != 1.0),
            "glLineWidth": setter("glLineWidth", self._line_width, lambda w: f"glLineWidth({_number(w)})",
                                  lambda w: w != 1.0),
            "glLineStipple": setter("glLineStipple", self._line_stipple,
                                    lambda f, p: f"glLineStipple({f}, {p & 0xFFFF:#06x})",
                                    lambda f, p: p & 0xFFFF != 0xFFFF),
            "glPolygonStipple": polygon_stipple,
            "glGetPolygonStipple": get_polygon_stipple,
            "glDrawBuffer": setter("glDrawBuffer", self._draw_buffer,
                                   lambda b: f"glDrawBuffer({_name(_BUFFERS, b)})",
                                   lambda b: b not in _HOLDS_FRAME[self.double_buffered]),
            **fog_functions(self),
            "glClear": self._clear_call,
            "glBitmap": self._bitmap, "glDrawPixels": self._draw_pixels, "glCopyPixels": self._copy_pixels,
            "glRenderMode": self._render_mode,
        }

    # -- executors (run when the call executes: directly, or from a display list) --------
    def _blend_func(self, source, destination) -> None:
        if source not in _BLEND_FACTORS or destination not in _BLEND_FACTORS:
            self.state._error(GL_INVALID_ENUM, "glBlendFunc", f"invalid factor {source:#x}, {destination:#x}")
        elif self.state._outside_begin_end("glBlendFunc"):
            self._set("blend_func", f"glBlendFunc({_BLEND_FACTORS[source]}, {_BLEND_FACTORS[destination]})",
                      (source, destination), (source, destination) == (GL_ONE, GL_ZERO))

    def _blend_equation(self, equation) -> None:
        if equation not in _BLEND_EQUATIONS:
            self.state._error(GL_INVALID_ENUM, "glBlendEquation", f"invalid equation {equation:#x}")
        elif self.state._outside_begin_end("glBlendEquation"):
            self._set("blend_equation", f"glBlendEquation({_BLEND_EQUATIONS[equation]})", equation, equation == GL_FUNC_ADD)

    def _blend_color(self, *colour) -> None:
        if self.state._outside_begin_end("glBlendColor"):
            colour = tuple(min(max(v, 0.0), 1.0) for v in colour)
            self._set("blend_color", f"glBlendColor({', '.join(map(_number, colour))})", colour, colour == (0.0,) * 4)

    def _depth_func(self, function) -> None:
        if function not in _FUNCTIONS:
            self.state._error(GL_INVALID_ENUM, "glDepthFunc", f"invalid function {function:#x}")
        elif self.state._outside_begin_end("glDepthFunc"):
            # GL_LEQUAL differs from GL_LESS only between equal depths, which the import
            # orders for neither: both pass.
            self._set("depth_func", f"glDepthFunc({_FUNCTIONS[function]})", function,
                      function in (GL_LESS, GL_LEQUAL))

    def _depth_mask(self, mask) -> None:
        if self.state._outside_begin_end("glDepthMask"):
            self._set("depth_mask", "glDepthMask(GL_FALSE)", bool(mask), bool(mask))

    def _depth_range(self, near, far) -> None:
        if self.state._outside_begin_end("glDepthRange"):
            value = (min(max(near, 0.0), 1.0), min(max(far, 0.0), 1.0))
            self._set("depth_range", f"glDepthRange({_number(value[0])}, {_number(value[1])})", value, value == (0.0, 1.0))

    def _clear_depth(self, depth) -> None:
        if self.state._outside_begin_end("glClearDepth"):
            depth = min(max(depth, 0.0), 1.0)
            self._set("clear_depth", f"glClearDepth({_number(depth)})", depth, depth == 1.0)

    def _color_mask(self, *mask) -> None:
        if self.state._outside_begin_end("glColorMask"):
            mask = tuple(bool(v) for v in mask)
            self._set("color_mask", f"glColorMask({', '.join('GL_TRUE' if v else 'GL_FALSE' for v in mask)})",
                      mask, all(mask[:3]))

    def _alpha_func(self, function, reference) -> None:
        if function not in _FUNCTIONS:
            self.state._error(GL_INVALID_ENUM, "glAlphaFunc", f"invalid function {function:#x}")
        elif self.state._outside_begin_end("glAlphaFunc"):
            reference = min(max(reference, 0.0), 1.0)
            self._set("alpha_func", f"glAlphaFunc({_FUNCTIONS[function]}, {_number(reference)})",
                      (function, reference), function == GL_ALWAYS)

    def _logic_op(self, op) -> None:
        if op not in _LOGIC_OPS:
            self.state._error(GL_INVALID_ENUM, "glLogicOp", f"invalid operation {op:#x}")
        elif self.state._outside_begin_end("glLogicOp"):
            self._set("logic_op", f"glLogicOp({_LOGIC_OPS[op]})", op, op == GL_COPY)

    def _scissor(self, x, y, width, height) -> None:
        if width < 0 or height < 0:
            self.state._error(GL_INVALID_VALUE, "glScissor", f"negative size {width}x{height}")
        elif self.state._outside_begin_end("glScissor"):
            self._set("scissor", f"glScissor({x}, {y}, {width}, {height})", (x, y, width, height), False)

    def _stencil_func(self, function, reference, mask) -> None:
        if function not in _FUNCTIONS:
            self.state._error(GL_INVALID_ENUM, "glStencilFunc", f"invalid function {function:#x}")
        elif self.state._outside_begin_end("glStencilFunc"):
            self._set("stencil_func", f"glStencilFunc({_FUNCTIONS[function]}, {reference}, {_mask(mask)})",
                      (function, reference, mask), function == GL_ALWAYS)

    def _polygon_offset(self, factor, units) -> None:
        if self.state._outside_begin_end("glPolygonOffset"):
            self._set("polygon_offset", f"glPolygonOffset({_number(factor)}, {_number(units)})",
                      (factor, units), (factor, units) == (0.0, 0.0))

    def _polygon_mode(self, face, mode) -> None:
        if face not in _FACES or mode not in _POLYGON_MODES:
            self.state._error(GL_INVALID_ENUM, "glPolygonMode", f"invalid face or mode {face:#x}, {mode:#x}")
        elif self.state._outside_begin_end("glPolygonMode"):
            call = f"glPolygonMode({_FACES[face]}, {_POLYGON_MODES[mode]})"
            for side in {GL_FRONT: ("front",), GL_BACK: ("back",), GL_FRONT_AND_BACK: ("front", "back")}[face]:
                self._set(f"polygon_mode_{side}", call, mode, mode == GL_FILL)

    def _point_size(self, size) -> None:
        if not size > 0.0:
            self.state._error(GL_INVALID_VALUE, "glPointSize", f"size {size:g} is not positive")
        elif self.state._outside_begin_end("glPointSize"):
            self._set("point_size", f"glPointSize({_number(size)})", size, size == 1.0)

    def _line_width(self, width) -> None:
        if not width > 0.0:
            self.state._error(GL_INVALID_VALUE, "glLineWidth", f"width {width:g} is not positive")
        elif self.state._outside_begin_end("glLineWidth"):
            self._set("line_width", f"glLineWidth({_number(width)})", width, width == 1.0)

    def _line_stipple(self, factor, pattern) -> None:
        if self.state._outside_begin_end("glLineStipple"):
            factor, pattern = min(max(factor, 1), 256), pattern & 0xFFFF
            # a solid pattern draws every pixel whatever the factor
            self._set("line_stipple", f"glLineStipple({factor}, {pattern:#06x})", (factor, pattern),
                      pattern == 0xFFFF)

    def _polygon_stipple(self, mask: tuple) -> None:
        if self.state._outside_begin_end("glPolygonStipple"):
            self.polygon_stipple = mask
            self._set("polygon_stipple", "glPolygonStipple", mask, mask == SOLID_STIPPLE)

    def _draw_buffer(self, buffer) -> None:
        if buffer not in _BUFFERS:
            self.state._error(GL_INVALID_ENUM, "glDrawBuffer", f"invalid buffer {buffer:#x}")
        elif self.state._outside_begin_end("glDrawBuffer"):
            self._set("draw_buffer", f"glDrawBuffer({_BUFFERS[buffer]})", buffer, buffer in _HOLDS_FRAME[self.double_buffered])

    # -- glClear ------------------------------------------------------------------------------
    def _clear_call(self, mask) -> None:
        self.library.warn_once("glClear ignored: the imported frame starts cleared to its clear colour "
                               "(a clear after a draw in the frame is refused)")
        self.library.emit(self._clear, mask)

    def _clear(self, mask) -> None:
        state, settings = self.state, self.settings
        if not state._outside_begin_end("glClear"):
            return
        colour, depth = mask & GL_COLOR_BUFFER_BIT, mask & GL_DEPTH_BUFFER_BIT
        if not (colour or depth):
            return
        position = _position(state.source_position)
        call = "glClear(" + " | ".join(name for bit, name in ((colour, "GL_COLOR_BUFFER_BIT"),
                                                              (depth, "GL_DEPTH_BUFFER_BIT")) if bit) + ")"
        here = Setting(call, mask, position)
        drawn = state.primitives
        if colour and drawn:
            return self._refuse(here, "clearing the colour buffer after drawing into the frame", None,
                                f"the frame drawn since {_where(drawn[0].position)}")
        if depth and any(p.depth_test for p in drawn):
            tested = next(p for p in drawn if p.depth_test)
            return self._refuse(here, "clearing the depth buffer after a depth-tested draw in the frame", None,
                                f"the depth of the frame drawn since {_where(tested.position)}")
        limits = []
        if colour and "color_mask" in settings and not all(settings["color_mask"].value[:3]):
            limits.append((settings["color_mask"], "the colour mask", None))
        if colour and "draw_buffer" in settings and not self._draw_buffer_holds_frame():
            limits.append((settings["draw_buffer"], "clearing a buffer other than the frame's", None))
        if SCISSOR_TEST in self.enabled and "scissor" in settings and not self._scissor_holds_viewport():
            limits.append((settings["scissor"], "the scissor test", SCISSOR_TEST))
        if depth and "depth_mask" in settings:
            limits.append((settings["depth_mask"], "the depth mask", None))
        if limits:
            setting, what, cap = limits[0]
            return self._refuse(setting, what, cap, f"the {call} at {_where(position)}")
        if colour:
            self.library.frame_clear_color = self.library.clear_color

    # -- pixel drawing and the render mode ----------------------------------------------------
    def _pixels(self, name: str, width: int, height: int, draws_what: str) -> None:
        if width < 0 or height < 0:
            self.state._error(GL_INVALID_VALUE, name, f"negative size {width}x{height}")
        elif width == 0 or height == 0:
            self.library.warn_once(f"{name} ignored: a {width}x{height} {draws_what} draws nothing")
        else:
            self.library.refuse(f"{name}: {classify(name).reason}")

    def _bitmap(self, width, height, xorig, yorig, xmove, ymove, bitmap) -> None:
        self._pixels("glBitmap", width, height, "bitmap")

    def _draw_pixels(self, width, height, format_, type_, pixels) -> None:
        self._pixels("glDrawPixels", width, height, "image")

    def _copy_pixels(self, x, y, width, height, type_) -> None:
        self._pixels("glCopyPixels", width, height, "copy")

    def _render_mode(self, mode) -> int:
        if mode == GL_RENDER:  # the mode the frame is drawn in: nothing to report
            self.state._outside_begin_end("glRenderMode")
            return 0
        if mode not in (GL_SELECT, GL_FEEDBACK):
            self.state._error(GL_INVALID_ENUM, "glRenderMode", f"invalid mode {mode:#x}")
            return 0
        self.library.refuse(f"glRenderMode({'GL_SELECT' if mode == GL_SELECT else 'GL_FEEDBACK'}): "
                            f"{classify('glRenderMode').reason}", approximable=False)
        return 0

    # -- the attribute stack ----------------------------------------------------------------
    def save(self) -> tuple:
        return dict(self.settings), dict(self.enabled), dict(self.enabled_at), self.polygon_stipple

    def restore(self, saved: tuple, mask: int, state_capabilities=()) -> None:
        """glPopAttrib: puts back the groups in ``mask`` (``state_capabilities``: GLState's
        capabilities the pop restores, whose enabling positions come back too)."""
        settings, enabled, enabled_at, stipple = saved
        for key, group in SETTING_GROUPS.items():
            if mask & _ATTRIB[group]:
                if key in settings:
                    self.settings[key] = settings[key]
                else:
                    self.settings.pop(key, None)
        if mask & _ATTRIB["POLYGON_STIPPLE"]:
            self.polygon_stipple = stipple
        caps = set()
        if mask & _ATTRIB["ENABLE"]:
            caps |= set(self.enabled) | set(enabled)
        for group, names in CAPABILITY_GROUPS.items():
            if mask & _ATTRIB[group]:
                caps |= {_gl(name) for name in names}
        for cap in caps:
            if cap in enabled:
                self.enabled[cap] = enabled[cap]
            else:
                self.enabled.pop(cap, None)
        for cap in state_capabilities:
            if cap in enabled_at:
                self.enabled_at[cap] = enabled_at[cap]
            else:
                self.enabled_at.pop(cap, None)

