"""USD (``.usda``, ``.usdc``, ``.usd``) as a table form: ``addon/usd/table_usd.py``, with the
``pxr`` this process has (usd-core's, or Blender's inside Blender), imported when used."""
from __future__ import annotations

from pathlib import Path

from .table import MaterialTable


def read_table(path: Path) -> MaterialTable:
    from ..usd.table_usd import read_table as read_usd
    return read_usd(path)


def write_table(table: MaterialTable, path: Path) -> None:
    from ..usd.table_usd import write_table as write_usd
    write_usd(table, path)
