"""The GLUT library a script calls, and the one-frame event loop behind glutMainLoop.

The loop replays exactly what the Mesa reference's runtime (``reference/oneframe.c``)
does, so that an import and a reference render see the same program state:

1. it checks the request first: a display callback must be registered, keys need
   a keyboard (or, for special keys, a special) callback, clicks a mouse callback;
2. the window is the size glutInitWindowSize asked for (freeglut's 300 × 300
   otherwise; glutReshapeWindow or glutFullScreen before the loop change it, as
   freeglut applies them while the window appears); freeglut reports the window's
   appearance to a window-status (or visibility) callback; then reshape(width,
   height) runs, or GLUT's default glViewport;
3. each key goes to keyboard(key, x, y) or special(GLUT_KEY_*, x, y), then each
   click is mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, x, y) and the same with GLUT_UP,
   at the window's centre (width / 2, height / 2);
4. display() runs once; its primitives are the ``Frame``.

Idle, timer and motion callbacks are registered and never run (one frame: no
time passes and nothing drags), glutPostRedisplay does nothing and
glutSwapBuffers ends nothing. With ``all_frames`` display() also runs after
the reshape and after each key and each click, one Frame each.

Exiting before the frame (exit() in a callback, main returning before
glutMainLoop) is a ScriptError, as it is a failure for the reference runtime.
Calls that only affect the window system (titles, cursors, menus) are ignored with
a warning; text (bitmap and stroke characters) draws into the frame and is not
modelled (``NotModelledError``, or a warning when approximating); ones that drive
another event loop (sub-windows, overlays, game mode, glutMainLoopEvent) are ScriptErrors.
The frame's clear colour is that of its last glClear(GL_COLOR_BUFFER_BIT), or the
current one without such a clear.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable

from ...scene.coincident import first_coincidence
from ...scene.description import Frame
from .declarations import declared_functions, header_constant
from .gl_library import GLLibrary
from .shape_gl import draw_shape, shapes_module
from ..runtime.interface import ScriptError, ScriptExit, SourcePosition

DEFAULT_WINDOW_SIZE = (300, 300)   # freeglut's, without glutInitWindowSize
SCREEN_SIZE = (1600, 1200)         # the reference's Xvfb screen (reference/xdisplay.py)
GLUT_INDEX, GLUT_DOUBLE, GLUT_STENCIL = 1, 2, 0x20
GLUT_LEFT_BUTTON, GLUT_DOWN, GLUT_UP = 0, 0, 1
GLUT_VISIBLE = 1
# What freeglut reports when the reference runtime's window appears, measured under its Xvfb:
# glutWindowStatusFunc gets GLUT_FULLY_RETAINED for a window placed with glutInitWindowPosition
# and GLUT_PARTIALLY_RETAINED otherwise; glutVisibilityFunc gets GLUT_VISIBLE either way.
GLUT_FULLY_RETAINED, GLUT_PARTIALLY_RETAINED = 1, 2

# The harness's key names (oneframe.c): (special?, code).
NAMED_KEYS = {
    **{f"F{i}": (True, i) for i in range(1, 13)},
    "LEFT": (True, 100), "UP": (True, 101), "RIGHT": (True, 102), "DOWN": (True, 103),
    "PAGE_UP": (True, 104), "PAGE_DOWN": (True, 105), "HOME": (True, 106), "END": (True, 107),
    "INSERT": (True, 108),
    "ESC": (False, 27), "ENTER": (False, 13), "TAB": (False, 9), "BACKSPACE": (False, 8),
    "DELETE": (False, 127), "LT": (False, ord("<")),
}


@dataclass(frozen=True)
class KeyEvent:
    special: bool   # True: special(code, x, y); False: keyboard(code, x, y)
    code: int
    text: str       # as written in the request, for frame labels

    def __str__(self) -> str:
        return self.text


def parse_keys(keys: str) -> list[KeyEvent]:
    """The harness's key syntax: characters, and named keys in angle brackets (<F1>, <ESC>...)."""
    events, i = [], 0
    while i < len(keys):
        if keys[i] != "<":
            for byte in keys[i].encode("utf-8"):  # the C runtime sees the bytes
                events.append(KeyEvent(False, byte, keys[i]))
            i += 1
            continue
        end = keys.find(">", i)
        if end < 0:
            raise ScriptError(f"keys: '<' without a closing '>' in {keys[i:]!r} (write <LT> for '<')")
        name = keys[i + 1:end]
        if name not in NAMED_KEYS:
            raise ScriptError(f"keys: unknown key name <{name}> (known: {', '.join(NAMED_KEYS)})")
        special, code = NAMED_KEYS[name]
        events.append(KeyEvent(special, code, f"<{name}>"))
        i = end + 1
    return events


def _display_bits(mode_bit: int, bits: int) -> Callable:
    return lambda g: bits if g.display_mode & mode_bit else 0


# glutGet parameters the importer answers, as freeglut answers them for the reference's window
# under its Xvfb (measured: llvmpipe's visuals have a 24-bit depth buffer, 32-bit with GLUT_DEPTH).
_GET_BY_NAME = {
    "GLUT_WINDOW_X": lambda g: g.window_position[0], "GLUT_WINDOW_Y": lambda g: g.window_position[1],
    "GLUT_WINDOW_WIDTH": lambda g: g.window_size[0], "GLUT_WINDOW_HEIGHT": lambda g: g.window_size[1],
    "GLUT_WINDOW_BUFFER_SIZE": lambda g: 32 if g.display_mode & 0x8 else 24,
    "GLUT_WINDOW_STENCIL_SIZE": _display_bits(0x20, 8), "GLUT_WINDOW_DEPTH_SIZE": lambda g: 32 if g.display_mode & 0x10 else 24,
    "GLUT_WINDOW_RED_SIZE": lambda g: 8, "GLUT_WINDOW_GREEN_SIZE": lambda g: 8,
    "GLUT_WINDOW_BLUE_SIZE": lambda g: 8, "GLUT_WINDOW_ALPHA_SIZE": _display_bits(0x8, 8),
    "GLUT_WINDOW_DOUBLEBUFFER": _display_bits(0x2, 1), "GLUT_WINDOW_RGBA": lambda g: 1,
    "GLUT_WINDOW_PARENT": lambda g: 0, "GLUT_WINDOW_NUM_CHILDREN": lambda g: 0,
    "GLUT_WINDOW_NUM_SAMPLES": lambda g: 0, "GLUT_WINDOW_STEREO": lambda g: 0,
    "GLUT_SCREEN_WIDTH": lambda g: SCREEN_SIZE[0], "GLUT_SCREEN_HEIGHT": lambda g: SCREEN_SIZE[1],
    "GLUT_INIT_WINDOW_X": lambda g: g.init_position[0], "GLUT_INIT_WINDOW_Y": lambda g: g.init_position[1],
    "GLUT_INIT_WINDOW_WIDTH": lambda g: g.init_size[0], "GLUT_INIT_WINDOW_HEIGHT": lambda g: g.init_size[1],
    "GLUT_INIT_DISPLAY_MODE": lambda g: g.display_mode,
    "GLUT_ELAPSED_TIME": lambda g: 0,       # one frame: no time passes
}
_GET = {header_constant("freeglut_std.h", name): answer for name, answer in _GET_BY_NAME.items()}

# Window-system calls with no effect on the frame: ignored with a warning.
_IGNORED = re.compile(
    r"glutSetWindowTitle|glutSetIconTitle|glutShowWindow|glutHideWindow|"
    r"glutIconifyWindow|glutPushWindow|glutPopWindow|glutFullScreenToggle|"
    r"glutLeaveFullScreen|glutWarpPointer|glutSetCursor|glutPostWindowRedisplay|"
    r"glutDestroyMenu|glutSetMenu|glutAddMenuEntry|glutAddSubMenu|glutChangeTo\w+|"
    r"glutRemoveMenuItem|glutAttachMenu|glutDetachMenu|glutSetMenuFont|glutIgnoreKeyRepeat|"
    r"glutSetKeyRepeat|glutSetOption|glutReportErrors|glutInitDisplayString|glutInitContext\w+|"
    r"glutSetColor|glutCopyColormap|glutForceJoystickFunc|glutSetWindowData|glutSetMenuData")
_ZERO_QUERIES = re.compile(
    r"glutGetModifiers|glutDeviceGet|glutLayerGet|glutBitmapWidth|glutStrokeWidthf?|"
    r"glutBitmapLength|glutStrokeLengthf?|glutBitmapHeight|glutStrokeHeight|glutExtensionSupported|"
    r"glutGetColor|glutGameModeGet|glutVideoResizeGet")
# Text: drawn at the raster position (bitmap) or as lines (stroke), neither modelled.
_TEXT = {"glutBitmapCharacter": "bitmap text draws at the raster position, which is not modelled",
         "glutBitmapString": "bitmap text draws at the raster position, which is not modelled",
         "glutStrokeCharacter": "stroke text (freeglut's font, drawn as lines) is not modelled",
         "glutStrokeString": "stroke text (freeglut's font, drawn as lines) is not modelled"}
# Callbacks that never fire in one frame: registered and kept, never called.
_SILENT_CALLBACKS = re.compile(
    r"glut(Idle|Motion|PassiveMotion|Entry|KeyboardUp|SpecialUp|Joystick|MenuState|MenuStatus|"
    r"SpaceballMotion|SpaceballRotate|SpaceballButton|ButtonBox|Dials|TabletMotion|TabletButton|"
    r"MouseWheel|Position|Close|WMClose|MenuDestroy|MultiEntry|MultiButton|MultiMotion|"
    r"MultiPassive|AppStatus|OverlayDisplay)Func")


def _shape_function_name(glut_name: str) -> str:
    """glutSolidRhombicDodecahedron → solid_rhombic_dodecahedron (the shapes module's names)."""
    return re.sub(r"(?<!^)(?=[A-Z])", "_", glut_name[len("glut"):]).lower()


class GLUTLibrary:
    """GLUT for one script run: window state, callbacks, and the frames glutMainLoop draws."""

    def __init__(self, gl: GLLibrary, keys: list[KeyEvent] = (), clicks: int = 0,
                 all_frames: bool = False) -> None:
        self.gl = gl
        self.keys = list(keys)
        self.clicks = clicks
        self.all_frames = all_frames
        self.initialized = False
        self.display_mode = 0
        self.init_size = DEFAULT_WINDOW_SIZE
        self.init_position = (-1, -1)
        self.window_size = DEFAULT_WINDOW_SIZE
        self.window_position = (0, 0)
        self.window: int | None = None
        self.callbacks: dict[str, Callable | None] = {}
        self.timers: list[tuple[int, Callable, int]] = []
        self.frames: list[Frame] = []
        self.finished = False          # glutMainLoop drew its frames
        self.in_main_loop = False
        self.exit_position: SourcePosition | None = None   # where exit() was called, if known
        self.functions: dict[str, Callable] = {}
        self._build()

    # -- table ---------------------------------------------------------------------------
    def _build(self) -> None:
        table = self.functions
        for header in ("freeglut_std.h", "freeglut.h"):
            for name in declared_functions(header):
                if _IGNORED.fullmatch(name):
                    table[name] = self._ignored(name)
                elif _ZERO_QUERIES.fullmatch(name):
                    table[name] = self._zero_query(name)
                elif _SILENT_CALLBACKS.fullmatch(name):
                    table[name] = self._callback_setter(name[4:-4].lower())
                elif name in _TEXT:
                    table[name] = self._text(name)
                elif re.fullmatch(r"glut(Solid|Wire)\w+", name):
                    table[name] = self._shape(name)
                else:
                    table[name] = self._rejected(name)
        for name in ("Display", "Reshape", "Keyboard", "Special", "Mouse"):
            table[f"glut{name}Func"] = self._callback_setter(name.lower())
        # freeglut keeps one slot for both: glutVisibilityFunc wraps the window-status callback
        table["glutWindowStatusFunc"] = self._callback_setter("windowstatus")
        table["glutVisibilityFunc"] = self._visibility_func
        table["glutDisplayFunc"] = self._display_func
        table.update({
            "glutInit": self._init, "glutInitDisplayMode": self._init_display_mode,
            "glutInitWindowSize": self._init_window_size,
            "glutInitWindowPosition": self._init_window_position,
            "glutCreateWindow": self._create_window, "glutReshapeWindow": self._reshape_window,
            "glutPositionWindow": self._position_window, "glutFullScreen": self._full_screen,
            "glutGetWindow": lambda: self.window or 0, "glutSetWindow": self._set_window,
            "glutCreateMenu": lambda callback: 1, "glutGetMenu": lambda: 1,
            "glutPostRedisplay": lambda: None, "glutSwapBuffers": lambda: None,
            "glutTimerFunc": lambda msecs, callback, value: self.timers.append((msecs, callback, value)),
            "glutGet": self._get, "glutMainLoop": self._main_loop,
        })

    def _ignored(self, name: str) -> Callable:
        def call(*args):
            self.gl.warn_once(f"{name} ignored: it does not change the frame's lighting or geometry")
            return 0
        return call

    def _text(self, name: str) -> Callable:
        text = f"{name}: {_TEXT[name]}"

        def call(*args):
            self.gl.refuse(text)
        return call

    def _zero_query(self, name: str) -> Callable:
        def call(*args):
            self.gl.warn_once(f"{name} answers 0 in the importer")
            return 0
        return call

    def _rejected(self, name: str) -> Callable:
        def call(*args):
            raise ScriptError(f"{name} is not supported by the importer (it needs a window system "
                              f"beyond one window's single frame)")
        return call

    def _callback_setter(self, kind: str) -> Callable:
        def call(callback, *settings):  # glutJoystickFunc also takes a poll interval
            self.callbacks[kind] = callback
        return call

    def _shape(self, name: str) -> Callable:
        shape_name = _shape_function_name(name)

        def call(*args):
            self.gl.check_finite(name, *args)
            draw = getattr(shapes_module(), shape_name, None)
            if draw is None:
                raise ScriptError(f"{name} is not supported by the importer (no freeglut-exact geometry for it)")
            draw_shape(self.gl, draw, *args)
        return call

    # -- initialisation ------------------------------------------------------------------
    def _init(self, argc_pointer, argv) -> None:
        self.initialized = True

    def _init_display_mode(self, mode: int) -> None:
        if mode & GLUT_INDEX:
            raise ScriptError("glutInitDisplayMode: colour-index windows (GLUT_INDEX) are outside what "
                              "Legacy GL Lighting imports; use GLUT_RGB")
        self.display_mode = mode
        self.gl.unmodelled.double_buffered = bool(mode & GLUT_DOUBLE)
        self.gl.unmodelled.stencil_buffer = bool(mode & GLUT_STENCIL)

    def _init_window_size(self, width: int, height: int) -> None:
        # freeglut uses the size only when both are positive
        self.init_size = (width, height) if width > 0 and height > 0 else DEFAULT_WINDOW_SIZE

    def _init_window_position(self, x: int, y: int) -> None:
        self.init_position = (x, y)

    def _create_window(self, title) -> int:
        if not self.initialized:
            raise ScriptError("glutCreateWindow called before glutInit (freeglut stops the program)")
        if self.window is not None:
            raise ScriptError("glutCreateWindow: the importer draws one window; this program creates a second")
        self.window = 1
        self.window_size = self.init_size
        self.window_position = tuple(max(v, 0) for v in self.init_position)
        self.gl.viewport = (0, 0, *self.window_size)  # GL's initial viewport is the window
        return self.window

    def _reshape_window(self, width: int, height: int) -> None:
        if self.in_main_loop:
            self.gl.warn_once("glutReshapeWindow ignored: the frame keeps its window size")
        elif width > 0 and height > 0:
            self.window_size = (width, height)  # applied before the first reshape, as freeglut does

    def _position_window(self, x: int, y: int) -> None:
        if self.in_main_loop:
            self.gl.warn_once("glutPositionWindow ignored: the frame keeps its window")
        else:
            self.window_position = (x, y)

    def _full_screen(self) -> None:
        # Measured with the reference: before the loop the window takes the whole screen
        # (freeglut then reports its position as the negated requested one).
        if self.in_main_loop:
            self.gl.warn_once("glutFullScreen ignored: the frame keeps its window size")
        else:
            self.window_size = SCREEN_SIZE
            self.window_position = (-self.window_position[0], -self.window_position[1])

    def _set_window(self, window: int) -> None:
        if window != self.window:
            raise ScriptError(f"glutSetWindow({window}): no such window")

    def _visibility_func(self, callback) -> None:
        if callback is None:
            self.callbacks["windowstatus"] = None
            return

        def window_status(state: int) -> None:
            callback(GLUT_VISIBLE if state in (1, 2) else 0)  # retained: visible; hidden, covered: not
        window_status.name = getattr(callback, "name", "visibility")
        self.callbacks["windowstatus"] = window_status

    def _display_func(self, callback) -> None:
        if callback is None:
            raise ScriptError("glutDisplayFunc(NULL): a NULL display callback is not permitted "
                              "(freeglut stops the program)")
        self.callbacks["display"] = callback

    def _get(self, what: int) -> int:
        answer = _GET.get(what)
        if answer is None:
            self.gl.warn_once(f"glutGet({what:#x}) is not modelled by the importer; it answers -1 "
                              f"as freeglut does for unknown queries")
            return -1
        return answer(self)

    # -- the event loop ------------------------------------------------------------------
    def _main_loop(self) -> None:
        if self.in_main_loop:
            raise ScriptError("glutMainLoop called from inside the main loop")
        if self.window is None:
            raise ScriptError("glutMainLoop without a window (call glutCreateWindow first)")
        callbacks = self.callbacks
        if callbacks.get("display") is None:
            raise ScriptError("the program registered no display callback (glutDisplayFunc)")
        for event in self.keys:
            kind = "special" if event.special else "keyboard"
            if callbacks.get(kind) is None:
                what = "special-key (glutSpecialFunc)" if event.special else "keyboard (glutKeyboardFunc)"
                raise ScriptError(f"keys were requested but the program registered no {what} callback")
        if self.clicks > 0 and callbacks.get("mouse") is None:
            raise ScriptError("clicks were requested but the program registered no mouse callback")
        self.in_main_loop = True
        width, height = self.window_size
        x, y = width // 2, height // 2
        # freeglut reports the window's mapping while the runtime waits for it to appear
        if callbacks.get("windowstatus") is not None:
            placed = min(self.init_position) >= 0
            self._run("windowstatus", GLUT_FULLY_RETAINED if placed else GLUT_PARTIALLY_RETAINED)
        if callbacks.get("reshape") is not None:
            self._run("reshape", width, height)
        else:
            self.gl.viewport = (0, 0, width, height)  # GLUT's default reshape
        if self.all_frames:
            self._draw_frame("after reshape")
        for event in self.keys:
            if event.special:
                self._run("special", event.code, x, y)
            else:
                self._run("keyboard", event.code, x, y)
            if self.all_frames:
                self._draw_frame(f"after key {event}")
        for click in range(1, self.clicks + 1):
            self._run("mouse", GLUT_LEFT_BUTTON, GLUT_DOWN, x, y)
            self._run("mouse", GLUT_LEFT_BUTTON, GLUT_UP, x, y)
            if self.all_frames:
                self._draw_frame(f"after click {click}")
        if not self.all_frames:
            self._draw_frame(self._label())
        self.finished = True
        raise ScriptExit(0)  # the runtime exits once its frame is written

    def _label(self) -> str:
        parts = []
        if self.keys:
            parts.append("keys " + "".join(str(event) for event in self.keys))
        if self.clicks:
            parts.append(f"{self.clicks} click{'s' if self.clicks != 1 else ''}")
        return "after " + " and ".join(parts) if parts else ""

    def _run(self, kind: str, *args) -> None:
        callback = self.callbacks[kind]
        try:
            callback(*args)
        except ScriptExit as exit_:
            raise ScriptError(f"the program called exit({exit_.status}) in its {kind} callback "
                              f"({getattr(callback, 'name', '?')}) before its frame was drawn",
                              self.exit_position or self.gl.context.position) from None

    def _draw_frame(self, label: str) -> None:
        state = self.gl.state
        state.discard_primitives()   # drawn outside display(): not part of the frame
        self.gl.frame_clear_color = None
        self._run("display")
        if state.inside_begin_end:
            opened = state._open.position
            where = ":".join(str(p) for p in opened) if opened else "?"
            raise ScriptError(f"display() returned with the glBegin at {where} still open (no glEnd)",
                              SourcePosition(*opened) if opened else None)
        gl = self.gl
        frame = Frame(primitives=state.take_primitives(), window_size=self.window_size, viewport=gl.viewport,
                      clear_color=gl.frame_clear_color or gl.clear_color,
                      view=None if gl.view is None else gl.view.copy(), label=label)
        _refuse_coincident_surfaces(gl, frame)
        self.frames.append(frame)


def _refuse_coincident_surfaces(gl: GLLibrary, frame: Frame) -> None:
    """Depth-tested geometry drawn onto coplanar geometry drawn before (``scene.coincident``):
    GL's depth test breaks the tie by drawing order and rounding, which Blender does not have."""
    found = first_coincidence(frame.primitives, frame.viewport, frame.window_size)
    if found is None:
        return
    earlier = ":".join(str(part) for part in found.earlier.position) if found.earlier.position else "?"
    later = found.later.position
    gl.refuse(f"triangles drawn here lie in the plane of triangles drawn at {earlier} and cover the same pixels "
              f"(window pixel {found.pixel[0]}, {found.pixel[1]}), both with the depth test on: GL keeps one by "
              "the depth test's tie (GL_LESS: the first drawn, GL_LEQUAL: the last) or by rounding, which "
              "Blender does not reproduce; coplanar geometry is not modelled",
              SourcePosition(*later) if later else None)
