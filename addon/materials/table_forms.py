"""The table forms the add-on itself can load (``File › Import › GL material table``), by suffix.

The command line's ``convert`` has its own registry (``cli/commands/convert.py``), which the
add-on cannot import (the command line is not packaged); a form added there belongs here too.
"""
from __future__ import annotations

import importlib
import tempfile
from pathlib import Path

from .normalised_json import read_table, write_table
from .table import MaterialTable

# suffix -> "module:function"; a reader takes a Path and returns a MaterialTable.
READERS = {
    ".json": "legacy_gl.addon.materials.normalised_json:read_table",
    ".mtl": "legacy_gl.addon.materials.mtl:read_mtl",
}


def read_any(path: Path) -> MaterialTable:
    """The table in ``path`` by its suffix; ``ValueError`` for a suffix no reader knows,
    ``TableError`` for a file that does not read."""
    path = Path(path)
    reference = READERS.get(path.suffix.lower())
    if reference is None:
        raise ValueError(f"{path}: no reader for {path.suffix or 'files without a suffix'} "
                         f"(known: {', '.join(sorted(READERS))})")
    module_name, function_name = reference.split(":")
    module_name = module_name.replace("legacy_gl.addon.materials", __package__, 1)  # also when packaged
    return getattr(importlib.import_module(module_name), function_name)(path)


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

