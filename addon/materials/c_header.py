"""C headers of GL materials, read through the project's own C interpreter (never compiled).

``c_data`` evaluates the header's global initialisers, refusing a header that is not data
only; this module turns those globals into materials by the naming rule below, and reads the
declared shininess unit from the header's comment lines.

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

from pathlib import Path

from ..script.c import preprocess as preprocessing
from ..script.runtime.interface import ScriptError
from . import shininess_unit
from .c_data import CGlobal, CNumber, CString, read_globals
from .entry_parts import COLOUR_PARTS, build_entry, missing_warning
from .table import MaterialTable, SourceLocation, TableError

PART_SUFFIXES = ("ambient_and_diffuse",) + COLOUR_PARTS + ("shininess",)   # longest first


def _location(position) -> SourceLocation:
    return SourceLocation(position.file, position.line, position.column) if position else SourceLocation("")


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



def _is_floating_scalar(value) -> bool:
    return isinstance(value, CNumber) and value.floating


def _is_number(value) -> bool:
    return isinstance(value, CNumber)


def _part(where: SourceLocation, label: str, part: str, value):
    """A colour as four floats or a shininess as one number, from a C value; raises otherwise."""
    if part == "shininess":
        if isinstance(value, list) and len(value) == 1:
            value = value[0]
        if not _is_number(value):
            raise TableError(where, f"{label} is not a number or an array of one number")
        return value.value
    if not isinstance(value, list) or not all(_is_number(v) for v in value):
        raise TableError(where, f"{label} is not an array of numbers")
    if not all(_is_floating_scalar(v) for v in value):
        raise TableError(where, f"{label} is an integer array: glMaterialiv would map its values to −1…1 "
                                "and glMaterialfv cannot take it; not read (make it GLfloat)")
    if len(value) != 4:
        raise TableError(where, f"{label} has {len(value)} numbers; glMaterialfv reads 4 (declare it [4]: "
                                "C fills the rest with 0)")
    return [v.value for v in value]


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
            if not isinstance(member_value, CString) and member_value is not None:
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


def _element_locations(variable: CGlobal, count: int) -> list[SourceLocation]:
    items = variable.item_locations
    return [items[i] if i < len(items) else variable.where for i in range(count)]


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
    table = MaterialTable([], provenance=f"C header {path.name}")
    found: list[tuple[str, SourceLocation, dict]] = []       # (material, where, parts) in file order
    by_prefix: dict[str, tuple[SourceLocation, dict]] = {}
    broken = set()                                            # materials with a part that could not be read
    for variable in read_globals(path):
        where, value = variable.where, variable.value
        try:
            if _is_material_struct(value):
                parts, material = _struct_parts(where, variable.name, value)
                found.append((material or variable.name, where, parts))
            elif isinstance(value, list) and value and all(_is_material_struct(v) for v in value):
                for index, (element, at) in enumerate(zip(value, _element_locations(variable, len(value)))):
                    try:
                        parts, material = _struct_parts(at, f"{variable.name}[{index}]", element)
                    except TableError as problem:
                        table.problems.append(problem)
                        continue
                    found.append((material or f"{variable.name}_{index}", at, parts))
            elif _split_name(variable.name) is not None:
                prefix, part = _split_name(variable.name)
                if prefix not in by_prefix:
                    by_prefix[prefix] = (where, {})
                    found.append((prefix, where, by_prefix[prefix][1]))
                _add_part(where, by_prefix[prefix][1], variable.name, part, value)
            else:
                raise TableError(where, f"{variable.name!r} fits no material: name it PREFIX_ambient, …_diffuse, "
                                        "…_specular, …_emission or …_shininess, or make it a struct of those")
        except TableError as problem:
            table.problems.append(problem)
            if _split_name(variable.name) is not None:
                broken.add(_split_name(variable.name)[0])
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
