"""The classic table of 24 named GL materials: teapots.c's, bundled as ``classic_24.json``.

The numbers are those of the ``renderTeapot`` calls in teapots.c (the OpenGL Programming
Guide's program, also in GLUT's progs), which gives shininess as a fraction that it multiplies
by 128 before glMaterialf; the table holds GL's value (fraction × 128, float32) and keeps the
fraction as written in ``extras["teapots_c_shininess"]``. Colours have alpha 1 and no
emission, as teapots.c leaves them.
"""
from __future__ import annotations

import functools
from pathlib import Path

from .normalised_json import read_table
from .table import MaterialTable

CLASSIC_TABLE_PATH = Path(__file__).with_name("classic_24.json")
SHININESS_FRACTION_KEY = "teapots_c_shininess"
# teapots.c's sheet: four columns of six teapots, drawn in the table's order.
SHEET_COLUMNS, SHEET_ROWS = 4, 6


def sheet_position(index: int) -> tuple[float, float]:
    """Where teapots.c translates the ``index``-th material's teapot: x 2, 6, 10, 14 by column,
    y 17, 14, …, 2 down each column."""
    column, row = divmod(index, SHEET_ROWS)
    return 2.0 + 4.0 * column, 17.0 - 3.0 * row


@functools.lru_cache(maxsize=1)
def _read_classic() -> MaterialTable:
    table = read_table(CLASSIC_TABLE_PATH)
    if table.problems:  # a bundled file that does not read is a packaging fault, not input
        raise RuntimeError("; ".join(map(str, table.problems)))
    return table


def classic_table() -> MaterialTable:
    """The 24 materials, in teapots.c's order (a fresh copy: callers may change its lists)."""
    table = _read_classic()
    return MaterialTable(list(table.entries), table.provenance, [])
