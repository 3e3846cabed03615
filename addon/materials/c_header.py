"""C headers of GL materials, read through the project's own C interpreter (never compiled).

The header is preprocessed and parsed as a script is (``addon/script/c``), then checked to be
data only: typedefs, struct and enum declarations, prototypes and global variables whose
initialisers are plain constants (numbers, strings, ``+ - * /``, casts, braces and
designators). A function definition, a call, a reference to another name, ``sizeof`` or any
other construct refuses the whole file (``file:line:column: cause``), so no code of the file
runs: the interpreter then evaluates only the globals' initialisers (C's own conversions:
``0.6`` is a double made GLfloat, ``0.6f`` a float, ``1/3`` an int) and nothing else.
``<GL/gl.h>``'s types are known even if the header does not include it.

Naming rule (documented in the README, "Material tables"):

* ``PREFIX_PART`` with PART one of ``ambient``, ``diffuse``, ``specular``, ``emission``,
  ``shininess`` (or ``ambient_and_diffuse``, both at once) makes part PART of material
  ``PREFIX`` — the whole name before the part: ``gold_ambient`` → ``gold``,
  ``mat_gold_ambient`` → ``mat_gold``, light.c's ``mat_specular`` → ``mat``. Colours are
  floating arrays of 4 (what ``glMaterialfv`` reads); shininess a number or an array of 1.
* A struct variable whose members are parts (and optionally ``name``, a string) is one
  material, named by its ``name`` member or else the variable; an array of such structs is
  one material per element, named by ``name`` or else ``VARIABLE_INDEX``.
* Parts a material lacks take GL's defaults (a warning). A variable that fits no material
  (a lone ``colour[4]``, an int colour array, a part of the wrong size, an unknown member) is
  reported with its position and skipped, as is a second material of the same name.
"""
from __future__ import annotations

import re
from pathlib import Path

from pycparser import c_ast, c_parser
from pycparser.c_parser import ParseError

from ..script.c import preprocess as preprocessing
from ..script.c.compiler import Compiler
from ..script.c.ctypes_model import ArrayType, FloatType, IntType, PointerType, StructType
from ..script.c.program import Limits, Program, parse, run_with_big_stack, _parse_error_position
from ..script.runtime.interface import ScriptContext, ScriptError, SourcePosition
from ..script.runtime.memory import Ptr
from . import shininess_unit
from .entry_parts import COLOUR_PARTS, build_entry, missing_warning
from .table import MaterialTable, SourceLocation, TableError

PART_SUFFIXES = ("ambient_and_diffuse",) + COLOUR_PARTS + ("shininess",)   # longest first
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
def _declared_unit(path: Path, text: str) -> str | None:
    unit = None
    for number, line in enumerate(text.splitlines(), start=1):
        where = SourceLocation(str(path), number, 1)
        try:
            found = shininess_unit.declaration_in_comment(line)
        except ValueError as error:
            raise TableError(where, str(error)) from None
        unit = shininess_unit.combine(where, unit, found, "two comment lines")
    return unit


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
class _CString(str):
    """A C string (a char pointer to a literal, or a char array)."""


def _value(block, offset: int, ctype):
    if isinstance(ctype, ArrayType):
        if isinstance(ctype.element, IntType) and ctype.element.size == 1:
            chars = [block[offset + i] & 0xFF for i in range(ctype.length or 0)]
            return _CString(bytes(chars).split(b"\0", 1)[0].decode("utf-8", "replace"))
        step = ctype.element.slots
        return [_value(block, offset + i * step, ctype.element) for i in range(ctype.length or 0)]
    if isinstance(ctype, StructType):
        return {member.name: _value(block, offset + member.offset, member.type) for member in ctype.members}
    slot = block[offset]
    if isinstance(ctype, PointerType):
        if isinstance(slot, Ptr) and isinstance(ctype.target, IntType) and ctype.target.size == 1:
            data = slot.mem[slot.off:]
            end = data.index(0) if 0 in data else len(data)
            return _CString(bytes(c & 0xFF for c in data[:end]).decode("utf-8", "replace"))
        return None if slot is None else ("pointer", ctype)
    return (slot, ctype)                         # a scalar, with its C type


def _global(var, namespace):
    if var.kind == "gblock":
        return _value(namespace[var.py], 0, var.type)
    return _value([namespace[var.py]], 0, var.type)


# ----- C values as material parts -----
def _is_floating_scalar(value) -> bool:
    return isinstance(value, tuple) and isinstance(value[1], FloatType)


def _is_number(value) -> bool:
    return isinstance(value, tuple) and isinstance(value[1], (FloatType, IntType))


def _part(where: SourceLocation, label: str, part: str, value):
    """A colour as four floats or a shininess as one number, from a C value; raises otherwise."""
    if part == "shininess":
        if isinstance(value, list) and len(value) == 1:
            value = value[0]
        if not _is_number(value):
            raise TableError(where, f"{label} is not a number or an array of one number")
        return value[0]
    if not isinstance(value, list) or not all(_is_number(v) for v in value):
        raise TableError(where, f"{label} is not an array of numbers")
    if not all(_is_floating_scalar(v) for v in value):
        raise TableError(where, f"{label} is an integer array: glMaterialiv would map its values to −1…1 "
                                "and glMaterialfv cannot take it; not read (make it GLfloat)")
    if len(value) != 4:
        raise TableError(where, f"{label} has {len(value)} numbers; glMaterialfv reads 4 (declare it [4]: "
                                "C fills the rest with 0)")
    return [v[0] for v in value]


def _add_part(where: SourceLocation, parts: dict, label: str, part: str, value) -> None:
    targets = ("ambient", "diffuse") if part == "ambient_and_diffuse" else (part,)
    for target in targets:
        if target in parts:
            raise TableError(where, f"{label} gives {target} a second time")
        parts[target] = _part(where, label, part, value)


def _struct_parts(where: SourceLocation, label: str, value: dict) -> tuple[dict, str | None]:
    parts, name = {}, None
    for member, member_value in value.items():
        if member == "name":
            if not isinstance(member_value, _CString) and member_value is not None:
                raise TableError(where, f"{label}.name is not a string")
            name = member_value or None
        elif member in PART_SUFFIXES:
            _add_part(where, parts, f"{label}.{member}", member, member_value)
        else:
            raise TableError(where, f"{label} has member {member!r}, which is no material part "
                                    f"({', '.join(PART_SUFFIXES)}, name)")
    return parts, name


def _is_material_struct(value) -> bool:
    return isinstance(value, dict) and any(member in PART_SUFFIXES for member in value)


def _split_name(variable: str) -> tuple[str, str] | None:
    for part in PART_SUFFIXES:
        if variable.endswith("_" + part) and len(variable) > len(part) + 1:
            return variable[:-len(part) - 1], part
    return None


def _element_locations(declaration, count: int, name: str) -> list[SourceLocation]:
    init = declaration.init
    items = init.exprs if isinstance(init, c_ast.InitList) else []
    here = _coord(declaration, name)
    return [(_coord(items[i], name) if i < len(items) else here) for i in range(count)]


def read_table(path: Path, shininess_unit_option: str | None = None) -> MaterialTable:
    """The materials a C header defines (see the module's doc for the naming rule). Raises
    ``TableError`` when the file as a whole cannot be read (not C, not data only, an undeclared
    or contradictory shininess unit)."""
    path = Path(path)
    name = str(path)
    try:
        text = preprocessing.read_source(path, name, None)
    except ScriptError as error:
        raise TableError(_location(error.position), error.message) from None
    unit = shininess_unit.combine(SourceLocation(name, 1), _declared_unit(path, text), shininess_unit_option,
                                  "in the file and by --shininess-unit")
    declarations, variables, namespace = _interpret(path)
    table = MaterialTable([], provenance=f"C header {path.name}")
    found: list[tuple[str, SourceLocation, dict]] = []       # (material, where, parts) in file order
    by_prefix: dict[str, tuple[SourceLocation, dict]] = {}
    seen_variables, broken = set(), set()                      # broken: materials with an unreadable part
    for declaration in declarations:
        variable = declaration.name
        if variable in seen_variables:
            continue                                          # a tentative definition repeated
        seen_variables.add(variable)
        where = _coord(declaration, name)
        try:
            value = _global(variables[variable], namespace)
            if _is_material_struct(value):
                parts, material = _struct_parts(where, variable, value)
                found.append((material or variable, where, parts))
            elif isinstance(value, list) and value and all(_is_material_struct(v) for v in value):
                for index, (element, at) in enumerate(zip(value, _element_locations(declaration, len(value), name))):
                    try:
                        parts, material = _struct_parts(at, f"{variable}[{index}]", element)
                    except TableError as problem:
                        table.problems.append(problem)
                        continue
                    found.append((material or f"{variable}_{index}", at, parts))
            elif _split_name(variable) is not None:
                prefix, part = _split_name(variable)
                if prefix not in by_prefix:
                    by_prefix[prefix] = (where, {})
                    found.append((prefix, where, by_prefix[prefix][1]))
                _add_part(where, by_prefix[prefix][1], variable, part, value)
            else:
                raise TableError(where, f"{variable!r} fits no material: name it PREFIX_ambient, …_diffuse, "
                                        "…_specular, …_emission or …_shininess, or make it a struct of those")
        except TableError as problem:
            table.problems.append(problem)
            if _split_name(variable) is not None:
                broken.add(_split_name(variable)[0])
    if unit is None and any("shininess" in parts for _, _, parts in found):
        raise shininess_unit.undeclared(SourceLocation(name, 1))
    names = set()
    for material, where, parts in found:
        if material in broken and material in by_prefix and by_prefix[material][1] is parts:
            table.problems.append(TableError(where, f"material {material!r} skipped: one of its parts "
                                                    "could not be read (reported above)"))
            continue
        try:
            if material in names:
                raise TableError(where, f"a second material named {material!r}")
            colours = {part: parts[part] for part in COLOUR_PARTS if part in parts}
            entry, missing = build_entry(where, material, colours, parts.get("shininess"), unit)
        except TableError as problem:
            table.problems.append(problem)
            continue
        if missing:
            table.warnings.append(missing_warning(where, material, missing))
        names.add(material)
        table.entries.append(entry)
    return table
