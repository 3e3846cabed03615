"""The bundled classic table against teapots.c's values as the sheet program writes them."""
from pathlib import Path

import numpy as np

from legacy_gl.addon.materials.classic import CLASSIC_TABLE_PATH, SHININESS_FRACTION_KEY, classic_table, sheet_position
from legacy_gl.addon.materials.normalised_json import read_table
from legacy_gl.addon.script.importer import import_script

ROOT = Path(__file__).resolve().parents[1]
SHEET = ROOT / "tests" / "materials" / "teapot_sheet.c"
NAMES = ["emerald", "jade", "obsidian", "pearl", "ruby", "turquoise", "brass", "bronze", "chrome", "copper",
         "gold", "silver"] + [f"{colour} {kind}" for kind in ("plastic", "rubber")
                              for colour in ("black", "cyan", "green", "red", "white", "yellow")]


def _sheet_materials():
    """(translation x, y, front material) of each teapot the sheet program draws, in order."""
    frame = import_script(str(SHEET)).frame
    seen = []
    for primitive in frame.primitives:
        key = (float(primitive.modelview[0, 3]), float(primitive.modelview[1, 3]))
        if not seen or seen[-1][0] != key:
            seen.append((key, primitive.setups[primitive.setup_index[0]].front))
    return seen


def test_the_table_has_the_24_materials_in_teapots_c_order():
    table = classic_table()
    assert table.names() == NAMES
    assert "teapots.c" in table.provenance and "128" in table.provenance and "Kilgard" in table.provenance


def test_the_table_holds_what_the_sheet_program_gives_gl_bit_for_bit():
    """The interpreter runs the C program's glMaterial calls (the values as teapots.c writes
    them, shine * 128.0 in C); the table must hold the same float32 values."""
    drawn = _sheet_materials()
    table = classic_table()
    assert len(drawn) == 24
    for index, (entry, (position, material)) in enumerate(zip(table.entries, drawn)):
        assert position == sheet_position(index), entry.name
        assert entry.front == material, entry.name
        assert entry.front.shininess == np.float32(np.float32(entry.extra(SHININESS_FRACTION_KEY)) * 128.0)


def test_known_drift_is_absent_and_the_copy_in_examples_is_the_same():
    emerald = classic_table().entry("emerald").front
    assert emerald.ambient[0] == np.float32(0.0215)  # some copies online write 0.0125
    assert read_table(ROOT / "examples" / "materials" / "classic_24.json").entries == \
        read_table(CLASSIC_TABLE_PATH).entries
