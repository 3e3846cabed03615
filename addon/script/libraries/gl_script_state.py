"""The GL state a script's calls change: ``GLState`` as the script library needs it.

It takes the source position of each call from the running script (or from the
display-list entry being replayed), logs every GL error as a warning, has fast
setters for values the interpreter already rounded to float32, counts the geometry
it records (each sealed chunk of vertices, each primitive, each new setup in a
primitive) against the GL library's memory limit, which display lists share, and
hands each primitive, as it ends, to ``draw_check`` (the unmodelled state's rules,
which may refuse it).
"""
from __future__ import annotations

from ...gl.state import ERROR_NAMES, RECORDED_SETUP_BYTES, GLState
from ..runtime.interface import LogEntry, ScriptContext, ScriptError, SourcePosition


class RecordedMemory:
    """What the GL library holds for a script, display lists and recorded geometry
    together, against one limit (``Limits.memory_bytes``)."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.used = 0

    def charge(self, nbytes: int, what: str, detail: str = "") -> None:
        if nbytes > self.limit - self.used:
            detail = f"{detail}; " if detail else ""
            raise ScriptError(f"{what} exceed the importer's memory limit of {self.limit:,} bytes ({detail}display "
                              f"lists and recorded geometry together hold {self.used:,})")
        self.used += nbytes

    def release(self, nbytes: int) -> None:
        self.used -= nbytes


class ScriptGLState(GLState):
    """GLState with the source position taken from the running script, and fast setters
    for values that arrive already rounded to float32."""

    def __init__(self, context: ScriptContext, memory: RecordedMemory | None = None) -> None:
        self._context = context
        self._position_override: tuple | None = None
        self.memory = memory if memory is not None else RecordedMemory(256 * 2**20)
        self.recorded_bytes = 0           # what ``primitives`` holds (released when discarded)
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

    # -- memory -----------------------------------------------------------------------------
    def _charge_recording(self, nbytes: int) -> None:
        if nbytes:
            self.memory.charge(nbytes, "the vertices and primitives recorded")
            self.recorded_bytes += nbytes

    def discard_primitives(self) -> None:
        """Drops what was recorded so far (drawing outside display()) and its charge."""
        self.primitives = []
        self.memory.release(self.recorded_bytes)
        self.recorded_bytes = 0

    def take_primitives(self) -> list:
        """Hands the recorded primitives over (to a frame, which keeps them and their charge)."""
        primitives, self.primitives = self.primitives, []
        self.recorded_bytes = 0
        return primitives

    # -- fast setters (values already float32) ------------------------------------------
    def normal_f32(self, x, y, z) -> None:
        self.current_normal = (x, y, z)
        if not self._need_update:
            self._note_attribute()

    def color_f32(self, r, g, b, a) -> None:
        self.current_color = (r, g, b, a)
        if not self._need_update or not self._template_color:
            self._note_color()

    draw_check = None  # called with each primitive as it ends (the unmodelled state's rules)

    def glEnd(self) -> None:
        count = len(self.primitives)
        super().glEnd()
        if self.draw_check is not None and len(self.primitives) > count:
            self.draw_check(self.primitives[-1])

    def vertex(self, x, y, z, w) -> None:
        primitive = self._open
        if primitive is None:
            return  # outside glBegin/glEnd a vertex has no effect
        setup = self._setup_cache
        if setup is None:
            setup = self.lighting_setup()
        if setup is not primitive.last_setup:
            self._charge_recording(RECORDED_SETUP_BYTES)
            primitive.add_setup(setup)
        positions = primitive.positions
        positions.append((x, y, z, w))
        primitive.normals.append(self.current_normal)
        primitive.colors.append(self.current_color)
        if len(positions) >= primitive.room:
            self._seal_chunk(primitive)
