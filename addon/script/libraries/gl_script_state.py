"""The GL state a script's calls change: ``GLState`` as the script library needs it.

It takes the source position of each call from the running script (or from the
display-list entry being replayed), logs every GL error as a warning, has fast
setters for values the interpreter already rounded to float32, and applies
GL_COLOR_MATERIAL's tracked colour only when something reads the material, and hands
each primitive, as it ends, to ``draw_check`` (the unmodelled state's rules, which may
refuse it).
"""
from __future__ import annotations

from ...gl.enums import GL_COLOR_MATERIAL
from ...gl.state import ERROR_NAMES, GLState
from ..runtime.interface import LogEntry, ScriptContext, SourcePosition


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

    draw_check = None  # called with each primitive as it ends (the unmodelled state's rules)

    def glEnd(self) -> None:
        count = len(self.primitives)
        super().glEnd()
        if self.draw_check is not None and len(self.primitives) > count:
            self.draw_check(self.primitives[-1])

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

