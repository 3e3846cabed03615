"""The classic table in Blender: teapots.c's sheet built from the bundled table (no interpreter)
against Mesa running tests/materials/teapot_sheet.c, which writes the values as teapots.c does."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from legacy_gl.addon.materials.classic import classic_table, teapot_sheet_frame
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.addon.scene.frame_json import frame_to_json
from legacy_gl.cli import batch_render

ROOT = Path(__file__).resolve().parents[1]
SHEET = ROOT / "tests" / "materials" / "teapot_sheet.c"
WINDOW = (200, 240)  # the C program's window
WITHIN_1_BAR, MEAN_BAR = 0.999, 0.1
ENGINES = ("cycles", "eevee")


@pytest.fixture(scope="module")
def sheet_renders(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sheet")
    frame_path = folder / "sheet.json"
    frame_path.write_text(json.dumps(frame_to_json(teapot_sheet_frame(classic_table(), WINDOW))))
    jobs = [{"frame": str(frame_path), "name": "classic_24.json", "engine": engine,
             "output": str(folder / f"sheet-{engine}.png")} for engine in ENGINES]
    results = batch_render.render_batch(jobs)
    return {engine: result for engine, result in zip(ENGINES, results)}


@pytest.fixture(scope="module")
def mesa_sheet():
    return harness.render_reference(SHEET)


@pytest.mark.parametrize("engine", ENGINES)
def test_the_sheet_from_the_table_matches_mesa(sheet_renders, mesa_sheet, engine):
    result = sheet_renders[engine]
    assert "error" not in result, result.get("traceback", result.get("error"))
    image = images.read_png(Path(result["output"]))
    error = compare.compare_images(image, mesa_sheet)
    print(f"\nteapot sheet {engine}: within 1 {error.within_1 * 100:.4f} %, mean {error.mean_abs:.4f}, "
          f"max off edges {error.max_away_from_edges}")
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, error.summary()


def test_a_wrong_material_in_the_table_is_seen(tmp_path, mesa_sheet):
    """The comparison can fail: jade's and ruby's places swapped give a sheet Mesa does not draw."""
    table = classic_table()
    table.entries[1], table.entries[4] = table.entries[4], table.entries[1]
    frame_path = tmp_path / "swapped.json"
    frame_path.write_text(json.dumps(frame_to_json(teapot_sheet_frame(table, WINDOW))))
    [result] = batch_render.render_batch([{"frame": str(frame_path), "name": "swapped", "engine": "cycles",
                                           "output": str(tmp_path / "swapped.png")}])
    error = compare.compare_images(images.read_png(Path(result["output"])), mesa_sheet)
    assert error.within_1 < WITHIN_1_BAR
