"""JSON material tables: the project's normalised form, and the simple form found in the wild.

``read_table`` tells them apart by the top-level ``format`` key: with
``"format": "legacy-gl-material-table"`` the file is the normalised form
(``normalised_json``); without a ``format`` key it is the wild form::

    {"shininess_unit": "fraction",
     "emerald": {"ambient": [0.0215, 0.1745, 0.0215], "diffuse": [0.07568, 0.61424, 0.07568],
                 "specular": [0.633, 0.727811, 0.633], "shininess": 0.6}}

* Top level: an object mapping material names to objects; the keys whose values are strings
  are the table's own (``shininess_unit``: ``"gl"`` or ``"fraction"``; ``provenance``).
* A material: ``ambient``, ``diffuse``, ``specular``, ``emission`` (three numbers, alpha 1, or
  four) and ``shininess`` (unit declared by ``shininess_unit`` or ``--shininess-unit``), or
  ``shininess_gl`` / ``shininess_fraction``. A part left out takes GL's default (a warning);
  an unknown key, a bad value or a repeated name is reported as ``file:line:column: cause``
  and that material skipped.
"""
from __future__ import annotations

import json
from pathlib import Path

from . import normalised_json, shininess_unit
from .entry_parts import COLOUR_PARTS, build_entry, missing_warning
from .table import MaterialTable, SourceLocation, TableError, is_finite_number

_SHININESS_KEYS = {"shininess": None, "shininess_gl": shininess_unit.GL,
                   "shininess_fraction": shininess_unit.FRACTION}
_TABLE_KEYS = ("shininess_unit", "provenance")
_DECODER = json.JSONDecoder()
_WHITESPACE = " \t\n\r"


class _Text:
    """The file's text, with 1-based line and column of an offset."""

    def __init__(self, name: str, text: str):
        self.name = name
        self.text = text

    def where(self, offset: int) -> SourceLocation:
        line = self.text.count("\n", 0, offset) + 1
        return SourceLocation(self.name, line, offset - (self.text.rfind("\n", 0, offset) + 1) + 1)

    def skip(self, offset: int) -> int:
        while offset < len(self.text) and self.text[offset] in _WHITESPACE:
            offset += 1
        return offset


def _members(source: _Text, offset: int) -> tuple[list[tuple[str, int, object, int]], int]:
    """The members of the object at ``offset``: (key, key offset, value, value offset), in file
    order, duplicates kept; and the offset after the object. Raises TableError on bad JSON."""
    text = source.text
    if not text.startswith("{", offset):
        raise TableError(source.where(offset), "expected an object ({…})")
    members = []
    offset = source.skip(offset + 1)
    if text.startswith("}", offset):
        return members, offset + 1
    while True:
        if not text.startswith('"', offset):
            raise TableError(source.where(offset), "expected a key in double quotes")
        try:
            key, after_key = json.decoder.scanstring(text, offset + 1)
        except json.JSONDecodeError as error:
            raise TableError(source.where(error.pos), error.msg) from None
        colon = source.skip(after_key)
        if not text.startswith(":", colon):
            raise TableError(source.where(colon), "expected ':' after the key")
        value_offset = source.skip(colon + 1)
        try:
            value, end = _DECODER.raw_decode(text, value_offset)
        except json.JSONDecodeError as error:
            raise TableError(source.where(error.pos), error.msg) from None
        members.append((key, offset, value, value_offset))
        offset = source.skip(end)
        if text.startswith("}", offset):
            return members, offset + 1
        if not text.startswith(",", offset):
            raise TableError(source.where(offset), "expected ',' or '}'")
        offset = source.skip(offset + 1)


def _is_number(value) -> bool:
    return is_finite_number(value)


def _colour(where: SourceLocation, part: str, value) -> list:
    if not isinstance(value, list) or len(value) not in (3, 4) or not all(_is_number(v) for v in value):
        raise TableError(where, f"{part} must be three (RGB, alpha 1) or four (RGBA) finite numbers, not "
                                f"{json.dumps(value)[:60]}")
    return [float(v) for v in value] + ([1.0] if len(value) == 3 else [])


def _wild_entry(source: _Text, name: str, key_offset: int, value_offset: int, table_unit: str | None,
                table: MaterialTable):
    where = source.where(key_offset)
    members, _ = _members(source, value_offset)
    colours, shininess, unit, seen = {}, None, table_unit, set()
    for key, offset, value, at in members:
        key_where = source.where(offset)
        if key in seen:
            raise TableError(key_where, f"{key!r} appears twice in {name!r}")
        seen.add(key)
        if key in COLOUR_PARTS:
            colours[key] = _colour(source.where(at), key, value)
        elif key in _SHININESS_KEYS:
            if shininess is not None:
                raise TableError(key_where, f"a second shininess key in {name!r}")
            if not _is_number(value):
                raise TableError(source.where(at), f"{key} must be a number")
            unit = shininess_unit.combine(key_where, unit, _SHININESS_KEYS[key],
                                          "by shininess_unit or --shininess-unit and by the key's name")
            if unit is None:
                raise shininess_unit.undeclared(key_where)
            shininess = value
            gl_value, _ = shininess_unit.to_gl(source.where(at), value, unit)
            if not 0.0 <= gl_value <= 128.0:
                raise TableError(source.where(at), f"shininess {value} is outside GL's 0–128")
        else:
            raise TableError(key_where, f"unknown key {key!r}: a material has ambient, diffuse, specular, "
                                        "emission and shininess (or shininess_gl, shininess_fraction)")
    entry, missing = build_entry(where, name, colours, shininess, unit)
    if missing:
        table.warnings.append(missing_warning(where, name, missing))
    return entry


def read_wild_table(path: Path, shininess_unit_option: str | None = None, text: str | None = None) -> MaterialTable:
    path = Path(path)
    source = _Text(str(path), path.read_text(encoding="utf-8") if text is None else text)
    start = source.skip(0)
    members, end = _members(source, start)
    if source.skip(end) != len(source.text):
        raise TableError(source.where(source.skip(end)), "text after the table's object")
    table_keys = {key: (value, offset) for key, offset, value, _ in members if not isinstance(value, dict)}
    for key, (value, offset) in table_keys.items():
        if key not in _TABLE_KEYS or not isinstance(value, str):
            raise TableError(source.where(offset), f"{key!r} is not a material (an object) nor one of the "
                                                   f"table's keys ({', '.join(_TABLE_KEYS)}, strings)")
    declared = table_keys.get("shininess_unit", (None, 0))
    if declared[0] is not None and declared[0] not in shininess_unit.UNITS:
        raise TableError(source.where(declared[1]), f"shininess_unit {declared[0]!r} is neither "
                                                    "'gl' (0–128) nor 'fraction' (of 128)")
    unit = shininess_unit.combine(source.where(declared[1]), declared[0], shininess_unit_option,
                                  "in the file and by --shininess-unit")
    table = MaterialTable([], provenance=table_keys.get("provenance", (f"JSON table {path.name}",))[0])
    seen: set[str] = set()
    for name, offset, value, value_offset in members:
        if not isinstance(value, dict):
            continue
        try:
            if name in seen:
                raise TableError(source.where(offset), f"a second material named {name!r}")
            entry = _wild_entry(source, name, offset, value_offset, unit, table)
        except TableError as problem:
            table.problems.append(problem)
            continue
        seen.add(name)
        table.entries.append(entry)
    return table


def read_table(path: Path, shininess_unit_option: str | None = None) -> MaterialTable:
    """A JSON table of either form (see the module's doc)."""
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    try:
        plain = json.loads(text)
    except json.JSONDecodeError as error:
        raise TableError(SourceLocation(str(path), error.lineno, error.colno), error.msg) from None
    if isinstance(plain, dict) and "format" in plain:
        if shininess_unit_option not in (None, shininess_unit.GL):
            raise TableError(SourceLocation(str(path), 1), f"a {normalised_json.FORMAT} file holds shininess "
                                                           "in GL units; --shininess-unit fraction contradicts it")
        return normalised_json.read_table(path)
    if not isinstance(plain, dict):
        raise TableError(SourceLocation(str(path), 1), "a JSON material table is an object: "
                                                       "{\"name\": {\"ambient\": […], …}, …}")
    return read_wild_table(path, shininess_unit_option, text)
