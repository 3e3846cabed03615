"""A C file's global data, evaluated by the project's own C interpreter — never compiled, and
refused if it is anything but data (for C material headers, ``c_header``).

The file is preprocessed and parsed as a script is (``addon/script/c``); ``<GL/gl.h>``'s types
are known even if it does not include it. Everything it declares itself (the bundled headers
are ours and unchecked) must be data: typedefs, struct and enum declarations, prototypes and
global variables whose initialisers are plain constants (numbers, strings, ``+ - * /``, casts,
braces and designators). A function definition, a call, a reference to another name or
object, ``sizeof``, ``?:``, the comma operator or an uninitialised definition refuses the
whole file (``TableError`` at its ``file:line:column``), so no code of the file runs: the
interpreter evaluates only the globals' initialisers (``Program.run_initialisers``), with C's
own conversions (``0.6`` a double made GLfloat, ``0.6f`` the nearest float, ``1/3`` an int).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from pycparser import c_ast, c_parser
from pycparser.c_parser import ParseError

from ..script.c import preprocess as preprocessing
from ..script.c.compiler import Compiler
from ..script.c.ctypes_model import ArrayType, FloatType, IntType, PointerType, StructType
from ..script.c.program import Limits, Program, parse, run_with_big_stack, _parse_error_position
from ..script.runtime.interface import ScriptContext, ScriptError, SourcePosition
from ..script.runtime.memory import Ptr
from .table import SourceLocation, TableError

_GL_TYPES = re.compile(r"\btypedef\s+float\s+GLfloat\s*;")
_ALLOWED_UNARY = {"+", "-"}
_ALLOWED_BINARY = {"+", "-", "*", "/"}
_LIMITS = Limits(step_budget=1_000_000, memory_bytes=64 * 2**20)


def _location(position) -> SourceLocation:
    return SourceLocation(position.file, position.line, position.column) if position else SourceLocation("")


def _coord(node, name: str) -> SourceLocation:
    coord = getattr(node, "coord", None)
    if coord is None:                          # pycparser gives some lists none: their first item's
        for _, child in node.children() if node is not None else ():
            if _coord(child, name).line:
                return _coord(child, name)
        return SourceLocation(name, 0)
    file = preprocessing.user_file_name(coord.file, name) if coord.file else name
    return SourceLocation(file, coord.line or 0, coord.column or 0)


# ----- reading the file as data only -----
_IMPLICIT_GL_H: dict = {}          # the bundled gl.h preprocessed, by its file's stamp


def _preprocessed(path: Path):
    source = preprocessing.preprocess_script(path)
    if _GL_TYPES.search(source.text):
        return source
    gl_h = preprocessing.HEADERS_DIR / "GL" / "gl.h"
    key = ("implicit <GL/gl.h>", gl_h.stat().st_mtime_ns, gl_h.stat().st_size)
    if key not in _IMPLICIT_GL_H:
        _IMPLICIT_GL_H.clear()
        _IMPLICIT_GL_H[key] = preprocessing.preprocess_script(gl_h).body_text
    return preprocessing.PreprocessedScript(source.name, key, _IMPLICIT_GL_H[key], source.body_text)


def _last_token_read(text: str, name: str) -> SourcePosition | None:
    """Where a fresh parse of ``text`` stopped, for pycparser's errors that carry no position
    ("?: Invalid declaration"): the last token it consumed (pycparser 3's token stream)."""
    parser = c_parser.CParser()
    try:
        parser.parse(text, filename=name)
    except ParseError:
        stream = getattr(parser, "_tokens", None)
        consumed = getattr(stream, "_buffer", [])[:getattr(stream, "_index", 0)]
        token = next((t for t in reversed(consumed) if t is not None), None)
        if token is not None and getattr(token, "lineno", 0):
            file = preprocessing.user_file_name(token.filename or name, name)
            return SourcePosition(file, token.lineno, getattr(token, "column", 0) or 0)
    except Exception:       # only ever a better position; the error itself is reported anyway
        return None
    return None


def _is_bundled(node) -> bool:
    """Whether a top-level item comes from the bundled headers (which are ours, and unchecked);
    an item without a position is checked as the header's own."""
    coord = getattr(node, "coord", None)
    if coord is None or not coord.file:
        return False
    if coord.file.startswith("<"):
        return True
    try:
        return Path(coord.file).resolve().is_relative_to(preprocessing.HEADERS_DIR)
    except (OSError, ValueError):
        return False


def _refuse(node, name: str, cause: str) -> TableError:
    return TableError(_coord(node, name), cause + ": a material header holds only data with plain "
                                                  "initialisers (nothing in it is run)")


def _check_initialiser(node, name: str) -> None:
    """Raises unless ``node`` is a plain constant initialiser."""
    if isinstance(node, c_ast.InitList):
        for item in node.exprs:
            _check_initialiser(item, name)
    elif isinstance(node, c_ast.NamedInitializer):
        for designator in node.name:
            if not isinstance(designator, (c_ast.ID, c_ast.Constant)):
                raise _refuse(designator, name, "a designator that is not a member name or a number")
        _check_initialiser(node.expr, name)
    elif isinstance(node, c_ast.Constant):
        return
    elif isinstance(node, c_ast.UnaryOp) and node.op in _ALLOWED_UNARY:
        _check_initialiser(node.expr, name)
    elif isinstance(node, c_ast.BinaryOp) and node.op in _ALLOWED_BINARY:
        _check_initialiser(node.left, name)
        _check_initialiser(node.right, name)
    elif isinstance(node, c_ast.Cast):
        _check_initialiser(node.expr, name)
    elif isinstance(node, c_ast.FuncCall):
        called = node.name.name if isinstance(node.name, c_ast.ID) else "a function"
        raise _refuse(node, name, f"the initialiser calls {called}")
    elif isinstance(node, c_ast.ID):
        raise _refuse(node, name, f"the initialiser refers to {node.name!r}, not a number")
    elif isinstance(node, (c_ast.ArrayRef, c_ast.StructRef)):
        raise _refuse(node, name, "the initialiser refers to another object, not a number")
    else:
        what = f"operator {node.op!r}" if hasattr(node, "op") else type(node).__name__
        raise _refuse(node, name, f"the initialiser uses {what}")


def _data_declarations(ast, name: str) -> list[c_ast.Decl]:
    """The header's own initialised variables, in file order; raises on anything that is code."""
    variables = []
    initialised = {item.name for item in ast.ext if isinstance(item, c_ast.Decl) and item.init is not None}
    for item in ast.ext:
        if _is_bundled(item):
            continue
        if isinstance(item, (c_ast.Typedef, c_ast.Pragma)):
            continue
        if isinstance(item, c_ast.FuncDef):
            raise _refuse(item, name, f"{item.decl.name!r} is a function definition")
        if not isinstance(item, c_ast.Decl):
            raise _refuse(item, name, f"a {type(item).__name__}")
        if item.name is None or isinstance(item.type, c_ast.FuncDecl):
            continue                               # a struct or enum declaration, a prototype
        if item.init is None:
            if "extern" in item.storage or item.name in initialised:
                continue                           # declares; the definition with its values is elsewhere
            raise _refuse(item, name, f"{item.name!r} has no initialiser")
        _check_initialiser(item.init, name)
        variables.append(item)
    return variables


def _interpret(path: Path):
    """(the data declarations, the compiler's global names, the initialised namespace)."""
    name = str(path)

    def work():
        source = _preprocessed(path)
        try:
            ast = parse(source)
        except ParseError as error:
            position, detail = _parse_error_position(str(error), name)
            if not position.line:
                position = _last_token_read(source.text, name) or position
                for unknown in ("?: ", f"{name}: "):
                    detail = detail[len(unknown):] if detail.startswith(unknown) else detail
                detail = f"near here: {detail}"
            if "end of input" in detail.lower():
                last_line = max(1, path.read_bytes().count(b"\n"))
                position, detail = SourcePosition(name, last_line, 1), "at the end of the file (a ';' or '}' missing?)"
            raise ScriptError(f"syntax error {detail}".strip(), position) from None
        declarations = _data_declarations(ast, name)
        compiler = Compiler(set(), _LIMITS, name)
        unit = compiler.compile(ast)
        program = Program(unit, compile(unit.source, "<legacy-gl-script>", "exec"), _LIMITS, path.stem)
        namespace = program.run_initialisers(ScriptContext())
        return declarations, compiler.global_scope.vars, namespace

    try:
        return run_with_big_stack(work, 200)
    except ScriptError as error:
        raise TableError(_location(error.position) if error.position else SourceLocation(name, 1),
                         error.message) from None
    except TableError:
        raise
    except (RecursionError, MemoryError, SyntaxError, ValueError):
        raise TableError(SourceLocation(name, 1), "the header nests too deeply or is too large") from None
    except Exception as error:        # a fault of the interpreter: still a positioned refusal
        raise TableError(SourceLocation(name, 1), f"internal error in the interpreter: "
                                                  f"{type(error).__name__}: {error}") from None


# ----- C values as Python ones -----
class CString(str):
    """A C string (a char pointer to a literal, or a char array)."""


class CNumber(NamedTuple):
    value: float | int
    floating: bool                 # float or double (else an integer type)


@dataclass(frozen=True)
class CGlobal:
    """One initialised global: numbers are ``CNumber``, arrays lists, structs dicts of members,
    strings ``CString``, other pointers None (NULL) or ``"pointer"``."""
    name: str
    where: SourceLocation
    value: object
    item_locations: tuple[SourceLocation, ...]     # of the initialiser's top-level items (arrays)


def _value(block, offset: int, ctype):
    if isinstance(ctype, ArrayType):
        if isinstance(ctype.element, IntType) and ctype.element.size == 1:
            chars = [block[offset + i] & 0xFF for i in range(ctype.length or 0)]
            return CString(bytes(chars).split(b"\0", 1)[0].decode("utf-8", "replace"))
        step = ctype.element.slots
        return [_value(block, offset + i * step, ctype.element) for i in range(ctype.length or 0)]
    if isinstance(ctype, StructType):
        return {member.name: _value(block, offset + member.offset, member.type) for member in ctype.members}
    slot = block[offset]
    if isinstance(ctype, PointerType):
        if isinstance(slot, Ptr) and isinstance(ctype.target, IntType) and ctype.target.size == 1:
            data = slot.mem[slot.off:]
            end = data.index(0) if 0 in data else len(data)
            return CString(bytes(c & 0xFF for c in data[:end]).decode("utf-8", "replace"))
        return None if slot is None else "pointer"
    return CNumber(slot, isinstance(ctype, FloatType))


def _global(var, namespace):
    if var.kind == "gblock":
        return _value(namespace[var.py], 0, var.type)
    return _value([namespace[var.py]], 0, var.type)


def _item_locations(declaration, name: str) -> tuple[SourceLocation, ...]:
    init = declaration.init
    return tuple(_coord(item, name) for item in init.exprs) if isinstance(init, c_ast.InitList) else ()


def read_globals(path: Path) -> list[CGlobal]:
    """The file's own initialised globals in file order (a repeated one once). Raises
    ``TableError`` when the file is not C the interpreter reads, or is not data only."""
    path = Path(path)
    name = str(path)
    declarations, variables, namespace = _interpret(path)
    found, seen = [], set()
    for declaration in declarations:
        if declaration.name in seen:
            continue
        seen.add(declaration.name)
        found.append(CGlobal(declaration.name, _coord(declaration, name),
                             _global(variables[declaration.name], namespace), _item_locations(declaration, name)))
    return found
