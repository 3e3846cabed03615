"""The GL library a script calls: GL 1.x entry points onto a ``GLState``, with display lists.

``GLLibrary(context).functions`` maps every entry point the bundled <GL/gl.h>
declares to a callable the interpreter calls with converted arguments (see
``interface``). Each entry point is one of:

* implemented: lights, materials, light model, colour material, enables, shade
  model, clear colour, viewport, matrices and display lists (here); glBegin/glEnd
  with every vertex, normal and colour variant, and glRect (``gl_drawing``);
  vertex arrays, glInterleavedArrays and the client attribute stack (``gl_arrays``);
  evaluators (``gl_evaluators``);
  glGet*, glIsEnabled, glGetError, glGetString (``gl_queries``); glPushAttrib and
  glPopAttrib (``gl_attrib_stack``). GL errors follow GL (the call is ignored and
  the error recorded, with its source position, in ``state.errors``; the log gets
  a warning);
* state the importer does not model, kept with where it was set and refused at the
  first draw it changes (``gl_unmodelled``: blending, fog, stipple, depth functions...);
* ignored with a warning, refused at the call (``NotModelledError``), or unsupported
  (``gl_entry_points``). ``gl_classification`` is the table of which is which, and why.

Refusals name the call and why (``file:line:column: glFoo: ... is not modelled``). With
``approximate`` each is a warning instead, and the frame is drawn without what it refuses
(queries stay refused: the program would read an answer the importer does not have).

A NaN or infinite matrix, light or material value is a ScriptError (Mesa would
draw garbage from it), a departure from GL, which lets it pass silently.

Display lists (``display_lists``): while a list is compiled, every call that GL
compiles is recorded with its argument values (arrays are read at compile
time, as GL copies them) and, for GL_COMPILE_AND_EXECUTE, also executed. Calls
GL executes immediately (glGet*, glIsEnabled, glGenLists...) are never recorded.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from ...gl import matrices
from ...gl.enums import (GL_AMBIENT, GL_COLOR_INDEXES, GL_DIFFUSE, GL_INVALID_ENUM, GL_INVALID_VALUE,
                         GL_LIGHT_MODEL_AMBIENT, GL_MODELVIEW, GL_POSITION, GL_SHININESS, GL_SPECULAR,
                         GL_SPOT_DIRECTION)
from .declarations import declared_functions
from .display_lists import DisplayLists
from .gl_arrays import VertexArrays
from .gl_attrib_stack import AttribStack
from .gl_drawing import DrawingCalls
from .gl_classification import classify_capability
from .gl_entry_points import TRACKED_MODELLED, capability_kind, unmodelled_entry_point
from .gl_evaluators import Evaluators
from .gl_queries import GLQueries
from .gl_script_state import RecordedMemory, ScriptGLState
from .gl_values import finite
from .gl_unmodelled import UnmodelledState
from ..runtime.interface import LogEntry, NotModelledError, ScriptContext, ScriptError, SourcePosition

# glCallLists' name types (values of <GL/gl.h>).
GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT = 0x1404, 0x1405, 0x1406
GL_2_BYTES, GL_3_BYTES, GL_4_BYTES = 0x1407, 0x1408, 0x1409


class GLLibrary:
    """The GL entry points of one script run, over one ``ScriptGLState``."""

    def __init__(self, context: ScriptContext, list_memory_bytes: int = 256 * 2**20,
                 approximate: bool = False) -> None:
        self.context = context
        self.approximate = approximate          # unmodelled state warns instead of refusing
        self.memory = RecordedMemory(list_memory_bytes)   # display lists and recorded geometry
        self.state = ScriptGLState(context, self.memory)
        self.lists = DisplayLists(self.state, context, self.memory)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.frame_clear_color: tuple | None = None  # the clear colour of the frame's last colour clear
        self.viewport = (0, 0, 300, 300)
        self.view: np.ndarray | None = None      # what gluLookAt set on an identity modelview
        self._warned: set = set()
        self.unmodelled = UnmodelledState(self)
        self.state.draw_check = self.unmodelled.check_draw
        self.drawing = DrawingCalls(self)
        self.attrib_stack = AttribStack(self)
        self.arrays = VertexArrays(self)
        self.evaluators = Evaluators(self)
        self.queries = GLQueries(self)
        self.functions: dict[str, Callable] = {}
        self._build()

    # -- plumbing ------------------------------------------------------------------------
    def warn_once(self, text: str) -> None:
        position = self.context.position
        key = (text, position)
        if key not in self._warned:
            self._warned.add(key)
            self.context.warn(text)

    def warn_at(self, text: str, position) -> None:
        """A warning about the call at ``position`` (a SourcePosition, or None for the current call)."""
        if isinstance(position, tuple):
            position = SourcePosition(*position)
        self.context.log.append(LogEntry("warning", text, position or self.context.position))

    def refuse(self, message: str, position: SourcePosition | None = None, approximable: bool = True) -> None:
        """Stops the import at something that would change the frame and is not modelled;
        approximating, warns instead and the caller goes on without it."""
        if self.approximate and approximable:
            self.warn_once(f"{message}; ignored (approximating)")
            return
        raise NotModelledError(message, position, approximable)

    def emit(self, run: Callable, *args):
        """Runs a GL command, or records it into the list being compiled."""
        lists = self.lists
        if lists.recording is not None:
            lists.record(run, args)
            if not lists.execute_while_recording:
                return None
        return run(*args)

    def load(self, function: str, pointer, count: int, integers: bool = False) -> tuple:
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

    def load_finite(self, function: str, pointer, count: int) -> tuple:
        values = self.load(function, pointer, count)
        if not finite(values):
            raise ScriptError(f"{function}: NaN or infinite value in {list(values)}")
        return values

    def check_finite(self, function: str, *values) -> None:
        if not finite(values):
            raise ScriptError(f"{function}: NaN or infinite argument in {list(values)}")

    def store(self, function: str, pointer, values: list) -> None:
        """Writes ``values`` into a script array (a query's answer)."""
        if pointer is None:
            raise ScriptError(f"{function}: the array argument is NULL")
        pointer.store(values)

    def _build(self) -> None:
        table = self.functions
        for name in declared_functions("gl.h"):
            table[name] = unmodelled_entry_point(name, self)
        table.update(self._state_functions())
        table.update(self._matrix_functions())
        table.update(self.drawing.functions())
        table.update(self._list_functions())
        table.update(self.queries.functions())
        table.update(self.unmodelled.functions())
        table.update(self.arrays.functions())
        table.update(self.evaluators.functions())
        table["glPushAttrib"] = lambda mask: self.emit(self.attrib_stack.push, mask)
        table["glPopAttrib"] = lambda: self.emit(self.attrib_stack.pop)

    # -- state ---------------------------------------------------------------------------
    def _state_functions(self) -> dict[str, Callable]:
        state, emit, load_finite = self.state, self.emit, self.load_finite

        def light_count(pname: int) -> int:
            return 4 if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION) else \
                3 if pname == GL_SPOT_DIRECTION else 1

        def material_count(pname: int) -> int:
            return 1 if pname == GL_SHININESS else 3 if pname == GL_COLOR_INDEXES else 4

        def light_model_count(pname: int) -> int:
            return 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1

        def scalar(name, run):
            def call(a, b, value):
                self.check_finite(name, value)
                emit(run, a, b, value)
            return call

        def vector(name, run, count):
            def call(a, b, pointer):
                emit(run, a, b, load_finite(name, pointer, count(b)))
            return call

        def model_scalar(name, run):
            def call(pname, value):
                self.check_finite(name, value)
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
            self.check_finite("glClearColor", r, g, b, a)
            emit(self._set_clear_color, r, g, b, a)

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
            "glClipPlane": lambda plane, pointer: emit(state.glClipPlane, plane,
                                                       load_finite("glClipPlane", pointer, 4)),
            "glGetClipPlane": self._get_clip_plane,
        }

    def _get_clip_plane(self, plane: int, pointer) -> None:
        """glGetClipPlane: executed at once (never compiled), the eye-space equation as doubles."""
        values = self.state.glGetClipPlane(plane)
        if values is not None:
            self.store("glGetClipPlane", pointer, [float(v) for v in values])

    def _capability(self, cap: int, on: bool, function: str) -> None:
        kind = capability_kind(cap)
        if kind == "refused":
            name, row = classify_capability(cap)
            self.refuse(f"{function}({name}): {row.reason}", approximable=row.approximable)
            return
        if kind == "tracked" and on and cap not in self.unmodelled.enabled and cap not in TRACKED_MODELLED:
            name, row = classify_capability(cap)
            what = "" if row.refused != "draw" else "; a draw it would change is refused"
            self.warn_once(f"{function}({name}) ignored: {row.reason}{what}")
        self.emit(self._set_enabled, cap, on)

    def _set_enabled(self, cap: int, on: bool) -> None:
        state = self.state
        if self.arrays.is_enabled(cap) is not None:  # a client array: Mesa's glEnable takes them too
            self.arrays.client_state("glEnable" if on else "glDisable", cap, on)
            return
        if self.evaluators.is_enabled(cap) is not None:   # GL_AUTO_NORMAL and the drawn maps
            self.evaluators.set_enabled(cap, on, "glEnable" if on else "glDisable")
            return
        if capability_kind(cap) == "tracked":
            if state._outside_begin_end("glEnable" if on else "glDisable") and (cap in self.unmodelled.enabled) != on:
                state.flush_vertices()   # Mesa's FLUSH_VERTICES, before a state change
                self.unmodelled.set_enabled(cap, on)
        else:
            (state.glEnable if on else state.glDisable)(cap)
            if cap in state.enabled or not on:
                self.unmodelled.note_enable(cap, on)

    def _set_clear_color(self, r, g, b, a) -> None:
        if self.state._outside_begin_end("glClearColor"):
            color = tuple(min(max(v, 0.0), 1.0) for v in (r, g, b, a))
            if color != self.clear_color:
                self.state.flush_vertices()
            self.clear_color = color

    def _set_viewport(self, x, y, width, height) -> None:
        if not self.state._outside_begin_end("glViewport"):
            return
        if width < 0 or height < 0:
            self.state._error(GL_INVALID_VALUE, "glViewport", f"negative size {width}x{height}")
            return
        if (x, y, width, height) != self.viewport:
            self.state.flush_vertices()
        self.viewport = (x, y, width, height)

    # -- matrices ------------------------------------------------------------------------
    def _matrix_functions(self) -> dict[str, Callable]:
        state, emit, check = self.state, self.emit, self.check_finite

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
                values = self.load_finite(name, pointer, 16)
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

    # -- display lists -------------------------------------------------------------------
    def _list_functions(self) -> dict[str, Callable]:
        lists, emit = self.lists, self.emit

        def new_list(name, mode):
            lists.new_list(name, mode)
            self.drawing.compile_begin_open = False

        def end_list():
            self.arrays.finish_list()       # Mesa's vertex nodes around compiled array draws
            lists.end_list()

        def call_lists(count, kind, pointer):
            names = self._list_names(count, kind, pointer)
            if names is not None:
                emit(lists.call_lists, names)

        return {
            "glGenLists": lists.gen_lists, "glNewList": new_list, "glEndList": end_list,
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
            data = [int(v) & 0xFF for v in self.load("glCallLists", pointer, count * width)]
            return tuple(sum(data[i * width + k] << (8 * (width - 1 - k)) for k in range(width))
                         for i in range(count))
        values = self.load("glCallLists", pointer, count)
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
