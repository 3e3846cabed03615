"""CSV tables of named GL materials.

The form (documented in the README, "Material tables")::

    # shininess: fraction
    name,ambient_r,ambient_g,ambient_b,diffuse_r,diffuse_g,diffuse_b,specular_r,specular_g,specular_b,shininess
    emerald,0.0215,0.1745,0.0215,0.07568,0.61424,0.07568,0.633,0.727811,0.633,0.6

* One header line, then one material a line; blank lines and lines starting with ``#`` are
  skipped (``# shininess: gl|fraction`` declares the unit, ``# provenance: …`` the source).
* Columns (any order, names case-insensitive): ``name``; ``ambient_r``, ``ambient_g``,
  ``ambient_b`` and optionally ``ambient_a``, likewise ``diffuse_…``, ``specular_…``,
  ``emission_…``; ``shininess`` (unit declared elsewhere), ``shininess_gl`` (0–128) or
  ``shininess_fraction`` (of 128). No alpha column: alpha 1. A part with no columns at all
  takes GL's default for every row (one warning). Unknown, repeated or incomplete colour
  columns refuse the file.
* Numbers are decimals, read as C reads a double constant and converted to GLfloat.
  A row that is not a material (wrong field count, a bad number, shininess out of range, a
  second material of the same name) is reported as ``file:line:column: cause`` and skipped.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from . import shininess_unit
from .entry_parts import COLOUR_PARTS, default_text, build_entry
from .table import GL_MAX_SHININESS, MaterialTable, SourceLocation, TableError

_NUMBER = re.compile(r"^[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?$")
_CHANNELS = ("r", "g", "b", "a")
_SHININESS_COLUMNS = {"shininess": None, "shininess_gl": shininess_unit.GL,
                      "shininess_fraction": shininess_unit.FRACTION}
_PROVENANCE = re.compile(r"^\s*#\s*provenance\s*:\s*(.*?)\s*$", re.IGNORECASE)


def split_fields(line: str) -> list[tuple[str, int]]:
    """(text, 1-based column) of each comma-separated field; double quotes as in RFC 4180
    (one line: a quoted field may hold commas and doubled quotes, not line breaks)."""
    fields, index, length = [], 0, len(line)
    while True:
        column = index + 1
        while index < length and line[index] in " \t":
            index += 1
        if index < length and line[index] == '"':
            text, index = [], index + 1
            while True:
                if index >= length:
                    raise ValueError(column, "a quoted field is not closed")
                if line[index] == '"':
                    if line.startswith('""', index):
                        text.append('"')
                        index += 2
                        continue
                    index += 1
                    break
                text.append(line[index])
                index += 1
            while index < length and line[index] in " \t":
                index += 1
            if index < length and line[index] != ",":
                raise ValueError(index + 1, "text after a quoted field")
            value = "".join(text)
        else:
            end = line.find(",", index)
            end = length if end < 0 else end
            value, index = line[index:end].strip(), end
        fields.append((value, column))
        if index >= length:
            return fields
        index += 1                                   # past the comma


class _Header:
    """Where each column of the header puts its number."""

    def __init__(self, where: SourceLocation, fields: list[tuple[str, int]]):
        self.width = len(fields)
        self.name_column: int | None = None
        self.colour_columns: dict[str, dict[str, int]] = {}     # part -> channel -> field index
        self.shininess_column: int | None = None
        self.shininess_unit: str | None = None
        seen: dict[str, int] = {}
        for index, (text, column) in enumerate(fields):
            key = text.strip().lower()
            at = SourceLocation(where.file, where.line, column)
            if key in seen:
                raise TableError(at, f"column {text!r} appears twice")
            seen[key] = index
            if key == "name":
                self.name_column = index
            elif key in _SHININESS_COLUMNS:
                if self.shininess_column is not None:
                    raise TableError(at, "a second shininess column")
                self.shininess_column, self.shininess_unit = index, _SHININESS_COLUMNS[key]
            elif "_" in key and key.rsplit("_", 1)[0] in COLOUR_PARTS and key.rsplit("_", 1)[1] in _CHANNELS:
                part, channel = key.rsplit("_", 1)
                self.colour_columns.setdefault(part, {})[channel] = index
            else:
                raise TableError(at, f"unknown column {text!r}: the columns are name, "
                                     "ambient_r … ambient_a, diffuse_…, specular_…, emission_… "
                                     "and shininess, shininess_gl or shininess_fraction")
        if self.name_column is None:
            raise TableError(where, "the header has no 'name' column")
        for part, channels in self.colour_columns.items():
            absent = [c for c in _CHANNELS[:3] if c not in channels]
            if absent:
                raise TableError(where, f"{part} has no {', '.join(f'{part}_{c}' for c in absent)} column")
        if not self.colour_columns and self.shininess_column is None:
            raise TableError(where, "the header names no material column")

    def absent_parts(self) -> list[str]:
        return [part for part in COLOUR_PARTS if part not in self.colour_columns] + \
            ([] if self.shininess_column is not None else ["shininess"])


def _number(where: SourceLocation, column_name: str, text: str) -> float:
    if not _NUMBER.match(text):
        raise TableError(where, f"{column_name} {text!r} is not a decimal number")
    return float(text)


def read_table(path: Path, shininess_unit_option: str | None = None) -> MaterialTable:
    """The CSV table in ``path``. Raises ``TableError`` when the file as a whole cannot be read
    (no header, a bad header, an undeclared or contradictory shininess unit)."""
    path = Path(path)
    name = str(path)
    lines = path.read_text(encoding="utf-8-sig").splitlines()
    declared, header, rows, provenance = None, None, [], ""
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        if line.lstrip().startswith("#"):
            try:
                unit = shininess_unit.declaration_in_comment(line)
            except ValueError as error:
                raise TableError(SourceLocation(name, number, 1), str(error)) from None
            declared = shininess_unit.combine(SourceLocation(name, number, 1), declared, unit, "two comment lines")
            provenance_match = _PROVENANCE.match(line)
            if provenance_match:
                provenance = provenance_match.group(1)
            continue
        try:
            fields = split_fields(line)
        except ValueError as error:
            column, cause = error.args
            problem = TableError(SourceLocation(name, number, column), cause)
            if header is None:
                raise problem from None
            rows.append((number, problem))
            continue
        if header is None:
            header = _Header(SourceLocation(name, number), fields)
            header_line = number
        else:
            rows.append((number, fields))
    if header is None:
        raise TableError(SourceLocation(name, 1), "no header line: the first line that is not a comment names "
                                                  "the columns (name, ambient_r, …)")
    unit = shininess_unit.combine(SourceLocation(name, header_line), declared, header.shininess_unit,
                                  "a comment line and the shininess column's name")
    unit = shininess_unit.combine(SourceLocation(name, header_line), unit, shininess_unit_option,
                                  "in the file and by --shininess-unit")
    if header.shininess_column is not None and unit is None and rows:
        raise shininess_unit.undeclared(SourceLocation(name, header_line))
    table = MaterialTable([], provenance=provenance or f"CSV table {path.name}")
    absent = header.absent_parts()
    if absent and rows:
        table.warnings.append(TableError(SourceLocation(name, header_line), "no columns for "
                                         + ", ".join(absent) + ": every material has GL's default ("
                                         + "; ".join(f"{part} {default_text(part)}" for part in absent) + ")"))
    seen: set[str] = set()
    for number, fields in rows:
        if isinstance(fields, TableError):
            table.problems.append(fields)
            continue
        try:
            entry = _row_entry(SourceLocation(name, number), header, fields, unit)
            if entry.name in seen:
                raise TableError(SourceLocation(name, number, fields[header.name_column][1]),
                                 f"a second material named {entry.name!r}")
        except TableError as problem:
            table.problems.append(problem)
            continue
        seen.add(entry.name)
        table.entries.append(entry)
    return table


def _row_entry(where: SourceLocation, header: _Header, fields, unit: str | None):
    if len(fields) != header.width:
        raise TableError(where, f"{len(fields)} fields; the header has {header.width}")

    def at(index: int) -> SourceLocation:
        return SourceLocation(where.file, where.line, fields[index][1])

    material_name, _ = fields[header.name_column]
    if not material_name:
        raise TableError(at(header.name_column), "the name is empty")
    colours = {}
    for part, channels in header.colour_columns.items():
        values = [_number(at(channels[c]), f"{part}_{c}", fields[channels[c]][0]) for c in _CHANNELS[:3]]
        values.append(_number(at(channels["a"]), f"{part}_a", fields[channels["a"]][0]) if "a" in channels else 1.0)
        colours[part] = values
    shininess = None
    if header.shininess_column is not None:
        shininess_where = at(header.shininess_column)
        shininess = _number(shininess_where, "shininess", fields[header.shininess_column][0])
        gl_value, _ = shininess_unit.to_gl(shininess_where, shininess, unit)   # the range, at its column
        if not 0.0 <= gl_value <= GL_MAX_SHININESS:
            raise TableError(shininess_where, f"shininess {shininess} is outside GL's 0–128")
    entry, _ = build_entry(SourceLocation(where.file, where.line), material_name, colours, shininess, unit)
    return entry


def _shortest(value: float) -> str:
    return repr(float(repr(np.float32(value))))


def write_table(table: MaterialTable, path: Path) -> None:
    """The table as CSV in GL units (``# shininess: gl``), every number the shortest decimal
    that reads back as the same float32; atomically. Back faces and unlit entries have no
    CSV form and are refused."""
    path = Path(path)
    for entry in table.entries:
        if entry.back is not None or not entry.lighting:
            raise TableError(entry.source, f"material {entry.name!r} has a separate back or is unlit: "
                                           "CSV holds neither (write .json)")
    columns = ["name"] + [f"{part}_{c}" for part in COLOUR_PARTS for c in _CHANNELS] + ["shininess"]
    lines = ["# shininess: gl"]
    if table.provenance:
        lines.append(f"# provenance: {' '.join(table.provenance.split())}")
    lines.append(",".join(columns))
    for entry in table.entries:
        material = entry.front
        numbers = [_shortest(v) for part in COLOUR_PARTS for v in getattr(material, part)]
        quoted = entry.name if re.fullmatch(r"[^\",#\s][^\",]*[^\",\s]|[^\",#\s]", entry.name) \
            else '"' + entry.name.replace('"', '""') + '"'
        lines.append(",".join([quoted] + numbers + [_shortest(material.shininess)]))
    temporary = path.with_name(path.name + ".partial")
    temporary.write_text("\n".join(lines) + "\n", encoding="utf-8")
    temporary.replace(path)
