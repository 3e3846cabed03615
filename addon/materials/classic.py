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


def teapot_sheet_frame(table: MaterialTable | None = None, window: tuple[int, int] = (200, 240)):
    """teapots.c's frame drawn with ``table``'s materials (default the classic table), by name and
    order, without the interpreter: GL_LIGHT0 directional from (0, 3, 3), light model ambient 0.2,
    GL_CW front faces (the teapot's), GL_NORMALIZE, glOrtho over 16 units of the narrower side, a
    glutSolidTeapot(1.0) per material with its front material (tests/materials/teapot_sheet.c
    draws the same)."""
    from ..gl.enums import (GL_AMBIENT, GL_CW, GL_DEPTH_TEST, GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_LIGHT0,
                            GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT, GL_MODELVIEW, GL_NORMALIZE, GL_POSITION,
                            GL_PROJECTION, GL_SHININESS, GL_SPECULAR)
    from ..gl.state import GLState
    from ..scene.description import Frame
    from ..script.libraries.shapes.teapot import solid_teapot

    table = table or classic_table()
    width, height = window
    gl = GLState()
    gl.glLightfv(GL_LIGHT0, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 3.0, 3.0, 0.0))
    gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glFrontFace(GL_CW)
    for capability in (GL_LIGHTING, GL_LIGHT0, GL_NORMALIZE, GL_DEPTH_TEST):
        gl.glEnable(capability)
    gl.glMatrixMode(GL_PROJECTION)
    if width <= height:
        gl.glOrtho(0.0, 16.0, 0.0, 16.0 * float(height) / float(width), -10.0, 10.0)
    else:
        gl.glOrtho(0.0, 16.0 * float(width) / float(height), 0.0, 16.0, -10.0, 10.0)
    gl.glMatrixMode(GL_MODELVIEW)
    for index, entry in enumerate(table.entries):
        gl.glPushMatrix()
        gl.glTranslatef(*sheet_position(index), 0.0)
        for parameter, value in ((GL_AMBIENT, entry.front.ambient), (GL_DIFFUSE, entry.front.diffuse),
                                 (GL_SPECULAR, entry.front.specular), (GL_EMISSION, entry.front.emission)):
            gl.glMaterialfv(GL_FRONT, parameter, value)
        gl.glMaterialfv(GL_FRONT, GL_SHININESS, (entry.front.shininess,))
        gl.source_position = (entry.source.file or "table", entry.source.line, index + 1)
        solid_teapot(gl, 1.0)
        gl.glPopMatrix()
    return Frame(gl.primitives, (width, height), (0, 0, width, height), (0.0, 0.0, 0.0, 0.0), None)
