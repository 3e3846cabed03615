"""GL display lists for the script importer: compile calls with their values, replay them.

A list is a tuple of entries ``(run, args, position)``: ``run`` is the GL library's
executor for the call (it takes values, never script pointers, because GL copies
array arguments when the list is compiled), ``args`` those values, and
``position`` the source position of the call, so that a primitive drawn from a
list names the line inside the list that drew it.

GL rules followed (GL 1.5 section 5.4, as Mesa implements them): glGenLists
reserves names that glIsList then reports as lists; glNewList inside a list, or
glEndList outside one, is GL_INVALID_OPERATION; a list being compiled replaces
the old one only at glEndList; glCallList of a name without a list does
nothing; calls nest at most ``MAX_LIST_NESTING`` (64) deep, deeper calls do
nothing; glCallLists adds the list base in force when it executes.

Runaway scripts: each executed entry is charged to the step budget (a list
calling itself twice per level would otherwise run 2^64 entries), and the lists
(an estimate per entry) count against the GL library's memory limit, which the
geometry recorded by glBegin/glEnd shares (``RecordedMemory``); compiling past it
is a ScriptError.
"""
from __future__ import annotations

from typing import Callable

from ...gl.enums import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from ..runtime.interface import ScriptContext, ScriptError
from .gl_script_state import RecordedMemory

GL_COMPILE = 0x1300
GL_COMPILE_AND_EXECUTE = 0x1301
MAX_LIST_NESTING = 64
MAX_GENERATED_NAMES = 1_000_000
_ENTRY_BYTES = 64          # one recorded call, before its arguments
_VALUE_BYTES = 24          # one argument value


def _entry_size(args: tuple) -> int:
    size = _ENTRY_BYTES
    for value in args:
        size += _VALUE_BYTES * (len(value) if isinstance(value, tuple) else 1)
    return size


class DisplayLists:
    """The lists of one GL context, and the one being compiled."""

    def __init__(self, state, context: ScriptContext, memory: RecordedMemory) -> None:
        self._state = state                      # a GLState: errors and source positions
        self._context = context
        self.memory = memory
        self.lists: dict[int, tuple] = {}
        self._sizes: dict[int, int] = {}
        self.recording: list | None = None       # the entries of the list being compiled
        self.recording_name = 0
        self.recording_mode = 0
        self._recording_bytes = 0
        self.execute_while_recording = False
        self.base = 0
        self._depth = 0

    # -- compiling -----------------------------------------------------------------------
    def record(self, run: Callable, args: tuple) -> None:
        """Adds one call to the list being compiled (the caller checked ``recording``)."""
        size = _entry_size(args)
        self.memory.charge(size, "display lists", f"list {self.recording_name} is being compiled")
        self._recording_bytes += size
        self.recording.append((run, args, self._state.source_position))

    def new_list(self, name: int, mode: int) -> None:
        state = self._state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, "glNewList", "not allowed between glBegin and glEnd")
        elif name == 0:
            state._error(GL_INVALID_VALUE, "glNewList", "list name 0")
        elif mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            state._error(GL_INVALID_ENUM, "glNewList", f"invalid mode {mode:#x}")
        elif self.recording is not None:
            state._error(GL_INVALID_OPERATION, "glNewList",
                         f"list {self.recording_name} is still being compiled (no glEndList)")
        else:
            self.recording, self.recording_name, self.recording_mode = [], name, mode
            self.execute_while_recording = mode == GL_COMPILE_AND_EXECUTE
            self._recording_bytes = 0  # charged as recorded

    def end_list(self) -> None:
        state = self._state
        if state.inside_begin_end:
            state._error(GL_INVALID_OPERATION, "glEndList", "not allowed between glBegin and glEnd")
            return
        if self.recording is None:
            state._error(GL_INVALID_OPERATION, "glEndList", "no list is being compiled (glNewList)")
            return
        name = self.recording_name
        self.memory.release(self._sizes.get(name, 0))  # the list it replaces
        self.lists[name] = tuple(self.recording)
        self._sizes[name] = self._recording_bytes
        self.recording, self.recording_name, self.recording_mode = None, 0, 0
        self.execute_while_recording = False
        self._recording_bytes = 0

    # -- names ---------------------------------------------------------------------------
    def gen_lists(self, count: int) -> int:
        if count < 0:
            self._state._error(GL_INVALID_VALUE, "glGenLists", f"negative range {count}")
            return 0
        if count == 0:
            return 0
        if count > MAX_GENERATED_NAMES:
            raise ScriptError(f"glGenLists({count:,}) asks for more than the importer's limit of "
                              f"{MAX_GENERATED_NAMES:,} list names")
        first = 1
        while True:
            taken = [n for n in range(first, first + count) if n in self.lists]
            if not taken:
                break
            first = taken[-1] + 1
        for i in range(count):
            self.lists[first + i] = ()
            self._sizes[first + i] = 0
        return first

    def delete_lists(self, first: int, count: int) -> None:
        if count < 0:
            self._state._error(GL_INVALID_VALUE, "glDeleteLists", f"negative range {count}")
            return
        candidates = range(first, first + count) if count < len(self.lists) else list(self.lists)
        for name in candidates:
            if first <= name < first + count and name in self.lists:
                del self.lists[name]
                self.memory.release(self._sizes.pop(name, 0))

    def is_list(self, name: int) -> bool:
        return name in self.lists

    # -- executing -----------------------------------------------------------------------
    def call_list(self, name: int) -> None:
        entries = self.lists.get(name)
        if not entries or self._depth >= MAX_LIST_NESTING:
            return
        self._context.charge(len(entries))
        state = self._state
        saved = state._position_override
        self._depth += 1
        try:
            for run, args, position in entries:
                state._position_override = position
                run(*args)
        except ScriptError as error:
            if error.position is None and "(in display list" not in error.message:
                error.message += f" (in display list {name})"
                error.args = (error.message,)
            raise
        finally:
            self._depth -= 1
            state._position_override = saved

    def call_lists(self, names: tuple) -> None:
        """glCallLists after the names were read: the base applies at execution."""
        for offset in names:
            self.call_list(self.base + offset)

    def list_base(self, base: int) -> None:
        self.base = base
