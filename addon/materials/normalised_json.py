"""The project's one JSON form of a material table, read back float32 bit for bit.

Schema (version 1)::

    {"format": "legacy-gl-material-table", "version": 1, "provenance": "…",
     "materials": [{"name": "emerald",
                    "front": {"ambient": [r,g,b,a], "diffuse": […], "specular": […],
                              "emission": […], "shininess": 76.8},
                    "back": null | {same keys as front},
                    "lighting": true,
                    "extras": {"mtl_Ns": 96.0, …},
                    "source": {"file": "teapots.c", "line": 12}}]}

Numbers are written as the shortest decimal that reads back as the same float32, so a table
written and read again has identical bits. Reading validates every field and reports a bad entry
as ``file:line: cause`` (the line of the entry in the JSON file) and skips it.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from ..gl.state import Material
from .table import MaterialTable, SourceLocation, TableEntry, TableError, gl_material

FORMAT = "legacy-gl-material-table"
VERSION = 1
_MATERIAL_KEYS = ("ambient", "diffuse", "specular", "emission", "shininess")
_NUMBER_LIST = re.compile(r"\[\s*((?:-?[0-9.eE+-]+,?\s*)+)\]")  # an RGBA written one number a line
_ENTRY_KEYS = {"name", "front", "back", "lighting", "extras", "source"}


def _short(value: float) -> float:
    """The shortest decimal that is the same float32 (what GL holds), as a Python float."""
    return float(repr(np.float32(value)))


def _material_to_json(material: Material) -> dict:
    plain = {key: [_short(v) for v in getattr(material, key)] for key in _MATERIAL_KEYS[:4]}
    plain["shininess"] = _short(material.shininess)
    return plain


def table_to_json(table: MaterialTable) -> dict:
    materials = []
    for entry in table.entries:
        extras = dict(entry.extras)  # originals as read, at their own precision
        materials.append({
            "name": entry.name,
            "front": _material_to_json(entry.front),
            "back": None if entry.back is None else _material_to_json(entry.back),
            "lighting": entry.lighting,
            "extras": extras,
            "source": {"file": entry.source.file, "line": entry.source.line},
        })
    return {"format": FORMAT, "version": VERSION, "provenance": table.provenance, "materials": materials}


def write_table(table: MaterialTable, path: Path) -> None:
    """Write atomically: a failed write leaves no half-written file."""
    path = Path(path)
    temporary = path.with_name(path.name + ".partial")
    text = json.dumps(table_to_json(table), indent=1, ensure_ascii=False)
    text = _NUMBER_LIST.sub(lambda match: "[" + ", ".join(match.group(1).split()).replace(",,", ",") + "]", text)
    temporary.write_text(text + "\n", encoding="utf-8")
    temporary.replace(path)


def _entry_lines(text: str, count: int) -> list[int]:
    """1-based line of each entry of "materials" (the line of its "name" key), for messages."""
    lines = [number for number, line in enumerate(text.splitlines(), start=1) if '"name"' in line]
    return (lines + [0] * count)[:count]


def _material_from_json(where: SourceLocation, plain, side: str) -> Material:
    if not isinstance(plain, dict) or set(plain) != set(_MATERIAL_KEYS):
        raise TableError(where, f"{side} must have exactly the keys {', '.join(_MATERIAL_KEYS)}")
    return gl_material(where, *(plain[key] for key in _MATERIAL_KEYS))


def _entry_from_json(where: SourceLocation, plain) -> TableEntry:
    if not isinstance(plain, dict):
        raise TableError(where, "a material entry must be an object")
    unknown = set(plain) - _ENTRY_KEYS
    if unknown or "name" not in plain or "front" not in plain:
        raise TableError(where, f"an entry needs name and front, and may have {', '.join(sorted(_ENTRY_KEYS))}"
                         + (f"; unknown: {', '.join(sorted(unknown))}" if unknown else ""))
    name = plain["name"]
    if not isinstance(name, str) or not name:
        raise TableError(where, "name must be a non-empty string")
    front = _material_from_json(where, plain["front"], "front")
    back = None if plain.get("back") is None else _material_from_json(where, plain["back"], "back")
    lighting = plain.get("lighting", True)
    if not isinstance(lighting, bool):
        raise TableError(where, "lighting must be true or false")
    extras = plain.get("extras", {})
    if not isinstance(extras, dict) or not all(
            isinstance(v, (int, float, str)) and not isinstance(v, bool) for v in extras.values()):
        raise TableError(where, "extras must map names to numbers or strings")
    source = plain.get("source") or {}
    if not isinstance(source, dict) or not isinstance(source.get("file", ""), str) \
            or not isinstance(source.get("line", 0), int):
        raise TableError(where, "source must be {\"file\": string, \"line\": integer}")
    origin = SourceLocation(source.get("file", where.file), source.get("line", where.line))
    return TableEntry(name, front, back, lighting, tuple(sorted(extras.items())), origin)


def read_table(path: Path) -> MaterialTable:
    """The table in ``path``; entries that fail validation are in ``problems``, not guessed.

    Raises ``TableError`` when the file as a whole is not a table of this format.
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    try:
        plain = json.loads(text)
    except json.JSONDecodeError as error:
        raise TableError(SourceLocation(str(path), error.lineno, error.colno), error.msg) from None
    if not isinstance(plain, dict) or plain.get("format") != FORMAT:
        raise TableError(SourceLocation(str(path), 1), f"not a {FORMAT} file")
    if plain.get("version") != VERSION:
        raise TableError(SourceLocation(str(path), 1), f"version {plain.get('version')!r}; this reads {VERSION}")
    materials = plain.get("materials")
    if not isinstance(materials, list):
        raise TableError(SourceLocation(str(path), 1), "materials must be a list")
    table = MaterialTable([], provenance=str(plain.get("provenance", "")))
    seen = set()
    for line, item in zip(_entry_lines(text, len(materials)), materials):
        where = SourceLocation(str(path), line)
        try:
            entry = _entry_from_json(where, item)
            if entry.name in seen:
                raise TableError(where, f"a second material named {entry.name!r}")
        except TableError as problem:
            table.problems.append(problem)
            continue
        seen.add(entry.name)
        table.entries.append(entry)
    return table
