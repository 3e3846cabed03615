"""Importing a GLUT-era C scene script: the frame (or frames) one run of it draws.

``import_script(path, keys, clicks, all_frames, limits, approximate)`` compiles the script with
the interpreter (``program``), runs ``main`` with the libc, GL, GLU and GLUT
libraries, and returns what glutMainLoop's one-frame event loop drew (see
``glut_library`` for the event order, which is the Mesa reference runtime's).

Everything that goes wrong is a ``ScriptError`` naming the file, line and column:
the script's own faults, the calls outside the imported subset, an exit before
the frame, a bad ``keys`` request; and, as ``NotModelledError``, state or calls that
would change the frame and are not modelled (``libraries.gl_classification``: blending,
fog, stipple, bitmaps...), named at the call that set them and the draw they change.
With ``approximate`` those are warnings and the frame is drawn without them. GL errors
the script causes (an invalid enum, glEnd without glBegin...) are not errors: GL ignores
such calls and so does the import, recording each in ``ImportResult.gl_errors`` and as
a warning in ``log``. Calls ignored because they cannot change the frame are warnings too.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..gl.state import GLErrorRecord
from ..scene.description import Frame
from .libraries.gl_library import GLLibrary
from .libraries.glu_library import GLULibrary
from .libraries.glut_library import GLUTLibrary, parse_keys
from .runtime.interface import VERTEX_LOOP, LogEntry, ScriptContext, ScriptError, SourcePosition


@dataclass
class ImportResult:
    path: Path
    frames: list[Frame]             # one, or with all_frames one per event (and after reshape)
    log: list[LogEntry] = field(default_factory=list)           # printf output and warnings
    gl_errors: list[GLErrorRecord] = field(default_factory=list)  # GL errors, with positions

    @property
    def frame(self) -> Frame:
        return self.frames[-1]

    def warnings(self) -> list[LogEntry]:
        return [entry for entry in self.log if entry.kind == "warning"]

    def printed_lines(self) -> list[str]:
        """What the script printed (printf, puts...), one entry per output line."""
        return [entry.text for entry in self.log if entry.kind == "print"]


def _libraries(context: ScriptContext, gl: GLLibrary, glut: GLUTLibrary) -> dict:
    """The GL, GLU and GLUT functions, and libc's exit noting where it was called (the program
    takes the rest of libc from ``LIBC`` itself)."""
    from .runtime.libc import LIBC
    libraries = {**gl.functions, **GLULibrary(gl).functions, **glut.functions}
    libc_exit = LIBC["exit"]

    def exit_noting_where(*args):
        glut.exit_position = context.position  # callbacks restore the position as they unwind
        return libc_exit(*args)
    libraries["exit"] = exit_noting_where
    libraries[VERTEX_LOOP] = gl.drawing.vertex_loop  # vectorised loops record through it
    return libraries


def import_script(path, keys: str = "", clicks: int = 0, all_frames: bool = False,
                  limits=None, approximate: bool = False) -> ImportResult:
    """Runs the script's one frame (after ``keys`` and ``clicks``) and returns it."""
    from .c.program import Limits, compile_script
    path = Path(path)
    where = SourcePosition(str(path), 1, 1)
    try:
        events = parse_keys(keys)
    except ScriptError as error:
        raise ScriptError(error.message, where) from None
    if not isinstance(clicks, int) or clicks < 0:
        raise ScriptError(f"clicks must be a count of 0 or more, not {clicks!r}", where)
    limits = limits or Limits()
    context = ScriptContext()
    gl = GLLibrary(context, list_memory_bytes=limits.memory_bytes, approximate=approximate)
    glut = GLUTLibrary(gl, events, clicks, all_frames)
    libraries = _libraries(context, gl, glut)
    program = compile_script(path, limits=limits, library_names=frozenset(libraries))
    status = program.run(libraries, context)
    if not glut.finished:
        if glut.in_main_loop:  # a callback returned through the loop without a frame
            raise ScriptError("the program's frame was not drawn", where)
        raise ScriptError(f"the program ended (status {status}) before glutMainLoop drew its frame",
                          glut.exit_position or where)
    context.log += _terminator_warnings(glut.frames)
    return ImportResult(path=path, frames=glut.frames, log=context.log, gl_errors=list(gl.state.errors))


def _terminator_warnings(frames: list[Frame]) -> list[LogEntry]:
    """One warning per draw call (a source position) with vertices whose specular only rounding
    decides (see ``lighting.terminator``), each vertex and light once across frames."""
    from ..lighting.terminator import merged_vertices, primitive_terminator, primitives_to_check, terminator_warning
    by_draw: dict[tuple | None, list] = {}
    for frame in frames:
        for primitive, check in zip(frame.primitives, primitives_to_check(frame.primitives)):
            found = primitive_terminator(primitive) if check else []
            by_draw.setdefault(primitive.position, []).extend(found)
    entries = []
    for position, vertices in by_draw.items():
        text = terminator_warning(merged_vertices(vertices))
        if text is not None:
            entries.append(LogEntry("warning", text, None if position is None else SourcePosition(*position)))
    return entries
