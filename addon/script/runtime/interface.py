"""The contract between the C interpreter and the libraries a script calls.

The interpreter (the ``c`` package: ``compiler`` writes the Python, ``program`` runs
it) knows C; the libraries (GL, GLU and GLUT in ``libraries``, libc and libm in
``runtime.libc``) know what the calls do. They meet here:

* A library is a mapping ``name -> callable``. The interpreter calls it with
  Python values already converted to the prototype's parameter types (the
  prototypes live in the bundled headers): ``int``/``float`` for scalars (a
  ``float`` parameter arrives rounded to float32), ``Pointer`` for pointer and
  array arguments, ``CFunction`` for function pointers, and ``None`` for NULL.
* A library reports a problem by raising ``ScriptError`` without a position;
  the interpreter adds the file, line and column of the call it was running.
  A call that cannot change the frame and is ignored is reported with
  ``ScriptContext.warn``; one that would change it and is not modelled raises
  ``NotModelledError`` (a ScriptError), or, when the import approximates, warns.
* ``ScriptExit`` is how ``exit()`` (and GLUT, once its frames are drawn) ends
  the program.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Protocol


# The key under which the libraries hand the interpreter the GL library's ``VertexLoop`` (no C
# name can be it): vectorised loops record their vertex calls through it.
VERTEX_LOOP = "<vertex loop>"


@dataclass(frozen=True)
class SourcePosition:
    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class ScriptError(Exception):
    """A script the importer cannot run: the message names the position and the cause."""

    def __init__(self, message: str, position: SourcePosition | None = None):
        super().__init__(message)
        self.message = message
        self.position = position

    def __str__(self) -> str:
        return f"{self.position}: {self.message}" if self.position else self.message


class NotModelledError(ScriptError):
    """State or a call that changes the frame and that the importer does not model
    (``libraries.gl_classification``): the import stops, exit status 2, unless it was asked to
    approximate. ``approximable``: whether approximating may go on without it."""

    def __init__(self, message: str, position: SourcePosition | None = None, approximable: bool = True):
        super().__init__(message, position)
        self.approximable = approximable


class ScriptExit(Exception):
    """The script called exit(), or the event loop has drawn its last frame."""

    def __init__(self, status: int = 0):
        super().__init__(status)
        self.status = status


class Pointer(Protocol):
    """A C pointer into an array, a struct member or a string, as libraries see it."""

    def load(self, count: int) -> list:
        """``count`` consecutive elements from the pointer on (ScriptError when out of bounds)."""

    def store(self, values) -> None:
        """Writes consecutive elements from the pointer on (glGetFloatv, sprintf...)."""

    def load_string(self) -> str:
        """The NUL-terminated char string at the pointer."""


class CFunction(Protocol):
    """A script function handed to a library (a GLUT callback); calling it runs it."""
    name: str

    def __call__(self, *args): ...


@dataclass
class LogEntry:
    kind: str                     # "print" (printf output) or "warning"
    text: str
    position: SourcePosition | None


@dataclass
class ScriptContext:
    """What libraries share with the interpreter while one script runs."""
    position: SourcePosition | None = None        # the call being made, kept current by the interpreter
    log: list[LogEntry] = field(default_factory=list)
    charge: Callable[[int], None] = lambda steps: None  # adds to the step budget (big library calls)

    def warn(self, text: str) -> None:
        self.log.append(LogEntry("warning", text, self.position))

    def print(self, text: str) -> None:
        self.log.append(LogEntry("print", text, self.position))
