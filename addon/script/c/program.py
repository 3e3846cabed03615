"""Compiling and running a script: the interpreter's public API.

``compile_script(path, limits=..., library_names=...)`` preprocesses (``preprocess``),
parses (pycparser), checks and compiles (``compiler``) the script to Python source,
which is compiled once with ``compile()``. ``Program.run(libraries, context, entry)``
executes it in a fresh namespace whose ``__builtins__`` is empty and which holds only
the runtime helpers of ``memory``, the positions and constants of the compiled unit,
and the library callables; it runs in a thread with a large stack, so deep but legal
recursion works, and C's own depth counter gives the recursion error.

Libraries: ``libraries`` maps names to callables (see ``interface``); a name the
script uses that is missing there is taken from ``libc.LIBC``. ``compile_script`` adds
``LIBC``'s names to ``library_names``, so callers need not list them.

Additions to the API the other modules code against (all additive):

* ``Program.source`` — the generated Python source (debugging, tests);
* ``Program.steps_used`` — steps the last run took (the benchmark reports steps/s);
* ``preprocess.preprocess_script``/``parse`` — the two front-end steps on their own; the
  output of a script's leading ``#include <...>`` lines (the bundled headers) is cached,
  so an import costs tens of milliseconds, not the headers' preprocessing each time.

Memory: ``Limits.memory_bytes`` counts what arrays, structs and malloc'd blocks cost as
the interpreter holds them (the larger of the C size and 8 bytes per element), so a
script cannot make the importer's process grow past about the limit; the GL library
counts its display lists and the vertices and primitives it records against a limit
of the same size (``gl_script_state.RecordedMemory``).

Every failure is a ``ScriptError`` with a position: the interpreter's own checks carry
the faulting construct's position; a library's ScriptError without one gets the
library call's; any other exception (a bug) becomes "internal error in <function>"
(a library) or "internal error in the interpreter", positioned by mapping the
generated Python line back to the C statement.
"""
from __future__ import annotations

import sys
import threading
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Collection, Mapping

from pycparser import c_ast, c_parser
from pycparser.c_parser import ParseError

from ..runtime import libc, memory
from .compiler import Compiler, CompiledUnit
from .ctypes_model import FloatType, IntType, StructType
from ..runtime import vector_loop
from ..runtime.interface import VERTEX_LOOP, ScriptContext, ScriptError, ScriptExit, SourcePosition
from ..runtime.memory import FuncRef, MemoryBudget, Ptr, round_to_float32
from .preprocess import PreprocessedScript, preprocess_script

GENERATED_FILE = "<legacy-gl-script>"
VECTOR_LOOP_MINIMUM = 64   # iterations below which numpy's per-call cost exceeds the scalar loop's
STACK_BYTES = 512 * 2**20
_RUNTIME_FILES = {Path(memory.__file__).resolve(), Path(__file__).resolve(), Path(libc.__file__).resolve()}


@dataclass
class Limits:
    step_budget: int = 50_000_000
    recursion_depth: int = 2_000          # C call depth
    memory_bytes: int = 256 * 2**20       # all arrays/structs together


def run_with_big_stack(function: Callable, recursion_depth: int):
    """Runs ``function()`` in a thread with a large stack and returns its result or raises its exception."""
    outcome: dict = {}

    def target():
        try:
            outcome["value"] = function()
        except BaseException as error:   # re-raised in the caller's thread
            outcome["error"] = error

    old_limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old_limit, 4 * recursion_depth + 2000))
    old_size = threading.stack_size()
    try:
        for stack_bytes in (STACK_BYTES, STACK_BYTES // 8):   # a smaller stack where the system refuses a big one
            try:
                threading.stack_size(stack_bytes)
                thread = threading.Thread(target=target, name="legacy-gl-script")
                thread.start()
                break
            except (RuntimeError, ValueError, MemoryError):
                if stack_bytes != STACK_BYTES:
                    raise
    finally:
        threading.stack_size(old_size)
    thread.join()
    sys.setrecursionlimit(old_limit)
    if "error" in outcome:
        raise outcome["error"]
    return outcome.get("value")


def _parse_error_position(message: str, default_file: str) -> tuple[SourcePosition, str]:
    # pycparser: "file:line:column: before: token"
    parts = message.split(":")
    try:
        if len(parts) >= 4:
            return SourcePosition(parts[0], int(parts[1]), int(parts[2])), ":".join(parts[3:]).strip()
        if len(parts) >= 3:
            return SourcePosition(parts[0], int(parts[1]), 0), ":".join(parts[2:]).strip()
    except ValueError:
        pass
    return SourcePosition(default_file, 0, 0), message


_PREFIX_ASTS: dict = {}


def parse(source: PreprocessedScript) -> c_ast.FileAST:
    """pycparser over the preprocessed script. The headers' part (the shared prefix) is parsed
    once and its AST reused; the script's own part is parsed after a declaration of each
    typedef name the headers made (pycparser must know them), which is then dropped."""
    if not source.prefix_key:
        return c_parser.CParser().parse(source.body_text, filename=source.name)
    cached = _PREFIX_ASTS.get(source.prefix_key)
    if cached is None:
        prefix = c_parser.CParser().parse(source.prefix_text, filename="<headers>")
        typedefs = [item.name for item in prefix.ext if isinstance(item, c_ast.Typedef)]
        cached = (prefix.ext, typedefs)
        if len(_PREFIX_ASTS) > 32:
            _PREFIX_ASTS.clear()
        _PREFIX_ASTS[source.prefix_key] = cached
    prefix_ext, typedefs = cached
    seed = "".join(f"typedef int {name};" for name in typedefs)
    body = c_parser.CParser().parse(seed + "\n" + source.body_text, filename=source.name)
    return c_ast.FileAST(list(prefix_ext) + body.ext[len(typedefs):])


def compile_script(path: Path, *, limits: Limits = Limits(), library_names: Collection[str] = ()) -> "Program":
    path = Path(path)
    name = str(path)

    def work():
        source = preprocess_script(path)
        try:
            ast = parse(source)
        except ParseError as error:
            position, detail = _parse_error_position(str(error), name)
            if Path(position.file).resolve() == path.resolve():
                position = SourcePosition(name, position.line, position.column)
            if "end of input" in detail.lower():
                last_line = max(1, path.read_bytes().count(b"\n"))
                position, detail = SourcePosition(name, last_line, 1), "at the end of the file (unclosed brace?)"
            raise ScriptError(f"syntax error {detail}".strip(), position) from None
        except RecursionError:
            raise ScriptError("the script nests too deeply to parse", SourcePosition(name, 0, 0)) from None
        except (AssertionError, IndexError, AttributeError, TypeError) as error:  # pycparser's own failures
            raise ScriptError(f"syntax error ({type(error).__name__}: {error})", SourcePosition(name, 0, 0)) from None
        compiler = Compiler(set(library_names) | set(libc.LIBC), limits, name)
        try:
            unit = compiler.compile(ast)
        except RecursionError:
            raise ScriptError("an expression or statement nests too deeply",
                              compiler.pos(None)) from None
        except ScriptError:
            raise
        except Exception as error:   # a bug in the compiler: still a positioned error, not a traceback
            raise ScriptError(f"internal error in the interpreter: {type(error).__name__}: {error}",
                              compiler.pos(None)) from None
        try:
            code = compile(unit.source, GENERATED_FILE, "exec")
        except (SyntaxError, RecursionError, MemoryError, ValueError) as error:
            line = getattr(error, "lineno", None)
            position = None
            if line and 0 < line <= len(unit.line_positions):
                position = unit.line_positions[line - 1]
            raise ScriptError("an expression is too complex for the interpreter (too deeply nested)",
                              position or SourcePosition(name, 0, 0)) from None
        return Program(unit, code, limits, path.stem or "script")

    return run_with_big_stack(work, 200)


def make_converter(t) -> Callable:
    """Converts a Python value from a library to C type ``t`` (for callbacks' arguments)."""
    if isinstance(t, IntType):
        def to_int(v):
            if isinstance(v, str) and len(v) == 1:
                v = ord(v)
            return t.wrap(int(v))
        return to_int
    if isinstance(t, FloatType):
        return (lambda v: round_to_float32(float(v))) if t.size == 4 else (lambda v: float(v))
    if isinstance(t, StructType):
        return lambda v: list(v)
    return lambda v: v


def _args_converter(name: str, params) -> Callable:
    converters = [make_converter(p) for p in params]
    count = len(converters)

    def convert(args):
        if len(args) < count:
            raise ScriptError(f"'{name}' takes {count} argument{'s' if count != 1 else ''}, "
                              f"the library passed {len(args)}")
        return [c(a) for c, a in zip(converters, args)]
    return convert


class Program:
    """A compiled script; ``run`` may be called more than once (each run starts afresh)."""

    def __init__(self, unit: CompiledUnit, code, limits: Limits, name: str):
        self.unit = unit
        self.code = code
        self.limits = limits
        self.name = name
        self.steps_used = 0           # steps the last run took (for the benchmark)

    @property
    def source(self) -> str:
        """The generated Python source (for debugging and the tests)."""
        return self.unit.source

    def run(self, libraries: Mapping[str, Callable], context: ScriptContext, entry: str = "main") -> int:
        if entry not in self.unit.functions:
            raise ScriptError(f"the script has no function '{entry}'", SourcePosition(self.name, 0, 0))
        return run_with_big_stack(lambda: self._run(libraries, context, entry), self.limits.recursion_depth)

    def run_initialisers(self, context: ScriptContext) -> dict:
        """Runs only the globals' initialisers (``_init``), no function of the script, and returns
        the namespace holding them (``g_x``, ``b_x``): for data-only files such as C material
        headers, whose reader has checked that the initialisers call nothing."""
        ns = self._namespace({}, context, MemoryBudget(self.limits.memory_bytes))
        exec(self.code, ns)
        ns["_init"]()
        return ns

    # ----- the namespace -----
    def _namespace(self, libraries, context: ScriptContext, budget: MemoryBudget) -> dict:
        limits = self.limits
        ns: dict = {"__builtins__": {}}

        def out_of_steps(position):
            raise ScriptError(f"step budget of {limits.step_budget:,} steps exhausted (an endless loop?)", position)

        def enter_fail(position):
            if ns["_steps"] < 0:
                out_of_steps(position)
            # name the call that went too deep: the caller's generated line maps to its C statement
            callee = sys._getframe(1)
            caller = callee.f_back
            name = callee.f_code.co_name[2:]
            if caller is not None and caller.f_code.co_filename == GENERATED_FILE \
                    and 0 < caller.f_lineno <= len(self.unit.line_positions):
                position = self.unit.line_positions[caller.f_lineno - 1] or position
            raise ScriptError(f"recursion deeper than {limits.recursion_depth:,} calls (unbounded recursion?) "
                              f"calling '{name}'", position)

        def charge_steps(steps):
            ns["_steps"] -= int(steps)
            if ns["_steps"] < 0:
                out_of_steps(context.position)

        def library_call(position, function, *args):
            context.position = position
            return function(*args)

        def function_call(f, position):
            if type(f) is FuncRef:
                return f.call
            memory.call_null(f, position)

        def result_int(value, bits, signed):
            if isinstance(value, float):
                value = int(value)
            value = int(value) & ((1 << bits) - 1)
            if signed and value >= 1 << (bits - 1):
                value -= 1 << bits
            return value

        def out_of_bounds(index, length, position):
            memory.index_error(index, length, position)

        def set_slot(block, index, value):
            block[index] = value
            return value

        def set_slice(block, index, values):
            block[index:index + len(values)] = values
            return values

        vertex_loop = libraries.get(VERTEX_LOOP)
        if vertex_loop is not None and not vertex_loop.serves(libraries):
            vertex_loop = None

        def run_vector_loop(loop, start, bound, invariants):
            """A vectorised loop (``compile_vector_loop``) run over its whole index range: its final
            index once its GL calls are recorded, or None, and the scalar loop runs instead."""
            if vertex_loop is None:
                return None
            count = vector_loop.iterations(start, bound, loop.inclusive)
            if count is None or count < VECTOR_LOOP_MINIMUM:
                return None
            steps = loop.steps_per_iteration * (count + 1)   # the scalar loop tests its condition count + 1 times
            vertex_calls = sum(1 for statement in loop.body if statement[:2] == ("call", "vertex"))
            if ns["_steps"] < steps or not vertex_loop.ready(count * vertex_calls):
                return None
            try:
                calls = vector_loop.evaluate(loop, start, count, invariants)
            except (vector_loop.Fallback, MemoryError):
                return None
            context.position = ns[next(position for kind, position, _ in calls if kind == "vertex")]
            vertex_loop.record([(kind, arrays) for kind, _, arrays in calls], count)
            context.position = ns[loop.last_position]
            ns["_steps"] -= steps
            return start + count

        ns.update({
            "_vloop": run_vector_loop,
            "_steps": limits.step_budget, "_depth": 0, "_ctx": context,
            "_Ptr": Ptr, "_padd": memory.ptr_add, "_pld": memory.ptr_load, "_pst": memory.ptr_store,
            "_pslice": memory.ptr_slice, "_pstslice": memory.ptr_store_slice,
            "_slice": lambda block, index, n: block[index:index + n], "_setslice": set_slice, "_sets": set_slot,
            "_oob": out_of_bounds, "_f32": memory.float32_rounder(), "_f2i": memory.float_to_int, "_idiv": memory.int_div,
            "_imod": memory.int_mod, "_fdiv": memory.float_div, "_float": float, "_copy": list,
            "_peq": memory.pointer_equal, "_pcmp": memory.ptr_compare, "_pdiff": memory.ptr_diff,
            "_fcall": function_call, "_lcall": library_call, "_ri": result_int,
            "_out_of_steps": out_of_steps, "_enter_fail": enter_fail,
            "_charge": budget.charge, "_release": budget.release,
            "_NAN": float("nan"), "_INF": float("inf"),
        })
        for k, position in enumerate(self.unit.positions):
            ns[f"P_{k}"] = position
        for k, constant in enumerate(self.unit.constants):
            ns[f"C_{k}"] = constant
        for k, data in enumerate(self.unit.strings):
            ns[f"SB_{k}"] = memory.string_block(data)
        for name in self.unit.libraries_used:
            function = libraries.get(name) if name in libraries else libc.LIBC.get(name)
            if function is None:
                function = self._missing_library(name)
            ns[f"L_{name}"] = function
            ftype = self.unit.library_types.get(name)
            params = ftype.params if ftype is not None and ftype.prototyped else ()
            ns[f"LF_{name}"] = FuncRef(name, function, _args_converter(name, params) if params else list, context)
        context.charge = charge_steps
        return ns

    @staticmethod
    def _missing_library(name: str) -> Callable:
        def missing(*args):
            raise ScriptError(f"library function '{name}' is not provided by the importer")
        return missing

    def _run(self, libraries, context: ScriptContext, entry: str) -> int:
        budget = MemoryBudget(self.limits.memory_bytes)
        ns = self._namespace(libraries, context, budget)
        state = libc.RunState(context, budget, self.limits)
        token = libc.begin_run(state)
        try:
            exec(self.code, ns)
            for name, info in self.unit.functions.items():
                ns[f"F_{name}"] = FuncRef(name, ns[f"f_{name}"], _args_converter(name, info.type.params), context)
            ns["_init"]()
            info = self.unit.functions[entry]
            args = []
            if len(info.type.params) >= 1:
                args.append(1)
            if len(info.type.params) >= 2:
                program_name = memory.string_block(self.name.encode("utf-8", "replace"))
                args.append(Ptr([Ptr(program_name, 0, 1), None], 0, 8))
            args += [0] * (len(info.type.params) - len(args))
            result = ns[f"f_{entry}"](*args)
            return int(result) if isinstance(result, (int, float)) else 0
        except ScriptExit as exit_:
            return int(exit_.status)
        except ScriptError as error:
            if error.position is None:
                error.position = context.position
            raise
        except RecursionError:
            raise ScriptError(f"recursion too deep for the interpreter (limit {self.limits.recursion_depth:,} "
                              "calls)", self._fault_position(sys.exc_info()[2], context)) from None
        except MemoryError:
            raise ScriptError("out of memory (the script's data is too large)",
                              self._fault_position(sys.exc_info()[2], context)) from None
        except Exception as error:
            raise self._internal_error(error, context) from None
        finally:
            self.steps_used = self.limits.step_budget - ns["_steps"]
            libc.end_run(token)

    def _fault_position(self, tb, context) -> SourcePosition | None:
        position = None
        for frame, line in traceback.walk_tb(tb):
            if frame.f_code.co_filename == GENERATED_FILE and 0 < line <= len(self.unit.line_positions):
                position = self.unit.line_positions[line - 1] or position
        return position or context.position

    def _internal_error(self, error: Exception, context) -> ScriptError:
        tb = error.__traceback__
        frames = list(traceback.walk_tb(tb))
        innermost = frames[-1][0].f_code.co_filename if frames else ""
        position = self._fault_position(tb, context)
        ours = innermost == GENERATED_FILE or Path(innermost).resolve() in _RUNTIME_FILES if innermost else True
        detail = f"{type(error).__name__}: {error}"
        if ours:
            if isinstance(error, TypeError) and innermost == GENERATED_FILE:
                # e.g. memcpy between a pointer array and a float array, then arithmetic on a pointer
                return ScriptError("a value of the wrong kind is used here (memory copied between different "
                                   f"types, or a pointer used as a number): {error}", position)
            return ScriptError(f"internal error in the interpreter: {detail}", position)
        position_id = None
        for k, p in enumerate(self.unit.positions):
            if p == context.position:
                position_id = k
                break
        name = self.unit.call_names.get(position_id, "a library function")
        return ScriptError(f"internal error in {name}: {detail}", context.position or position)
