"""The table forms there are readers and writers for, by suffix: one registry, read by the
add-on's ``File › Import › GL material table`` and by the command line's ``convert``."""
from __future__ import annotations

import importlib
import tempfile
from pathlib import Path

from .normalised_json import read_table, write_table
from .table import MaterialTable

# suffix -> "module:function" in this package; a reader takes a Path and returns a MaterialTable.
# Readers of forms whose shininess unit must be declared also take ``shininess_unit_option``.
READERS = {
    ".json": "json_table:read_table",      # normalised or wild, told apart by "format"
    ".csv": "csv_table:read_table",
    ".h": "c_header:read_table",
    ".mtl": "mtl:read_mtl",
    ".usda": "usd_form:read_table",
    ".usdc": "usd_form:read_table",
    ".usd": "usd_form:read_table",
}
# suffix -> "module:function" in this package; a writer takes (MaterialTable, Path).
WRITERS = {
    ".json": "normalised_json:write_table",
    ".csv": "csv_table:write_table",
    ".usda": "usd_form:write_table",
    ".usdc": "usd_form:write_table",
    ".usd": "usd_form:write_table",
}


def _function(registry: dict[str, str], path: Path):
    """The registered function for ``path``'s suffix, or None."""
    reference = registry.get(Path(path).suffix.lower())
    if reference is None:
        return None
    module_name, function_name = reference.split(":")
    return getattr(importlib.import_module(f"{__package__}.{module_name}"), function_name)


def reader_for(path: Path):
    return _function(READERS, path)


def writer_for(path: Path):
    return _function(WRITERS, path)


def read_any(path: Path) -> MaterialTable:
    """The table in ``path`` by its suffix; ``ValueError`` for a suffix no reader knows,
    ``TableError`` for a file that does not read."""
    path = Path(path)
    read = reader_for(path)
    if read is None:
        raise ValueError(f"{path}: no reader for {path.suffix or 'files without a suffix'} "
                         f"(known: {', '.join(sorted(READERS))})")
    return read(path)


def table_to_text(table: MaterialTable) -> str:
    """The normalised JSON as ``write_table`` writes it (float32 exact), as text."""
    with tempfile.TemporaryDirectory(prefix="legacygl-table-") as folder:
        path = Path(folder, "table.json")
        write_table(table, path)
        return path.read_text(encoding="utf-8")


def table_from_text(text: str, name: str = "table.json") -> MaterialTable:
    with tempfile.TemporaryDirectory(prefix="legacygl-table-") as folder:
        path = Path(folder, Path(name).name or "table.json")
        path.write_text(text, encoding="utf-8")
        return read_table(path)

