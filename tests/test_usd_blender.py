"""Two USD builds: files usd-core writes (this process, no bpy) are read by Blender's own pxr in a
bpy process, and the other way round, with the same float32 bits."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from legacy_gl.addon.materials.normalised_json import write_table as write_json
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.usd import pxr_modules
from legacy_gl.addon.usd.scene_usd import read_scene, write_scene
from legacy_gl.addon.usd.table_usd import read_table, write_table
from legacy_gl.addon.usd.validation import validation_errors
from command_line import ROOT
from test_usd import _bits, _random_table

USD = pxr_modules.modules()


def _in_blender(*arguments) -> dict:
    done = subprocess.run([sys.executable, str(ROOT / "tests/usd_in_blender.py"), *map(str, arguments)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-3000:]
    [line] = [line for line in done.stdout.splitlines() if line.startswith("RESULT ")]
    answer = json.loads(line[len("RESULT "):])
    assert tuple(answer["version"]) != tuple(USD.Usd.GetVersion()), "Blender's pxr is another build"
    assert "/bpy/" in answer["pxr"]
    return answer


def _convert_without_bpy(*arguments) -> None:
    """``convert`` in a fresh process that never imports bpy (usd-core's pxr), checked there."""
    code = ("import sys; from legacy_gl.cli.main import main; code = main(sys.argv[1:]); "
            "assert 'bpy' not in sys.modules and sys.modules['pxr'].__file__.find('/bpy/') < 0; sys.exit(code)")
    done = subprocess.run([sys.executable, "-c", code, "convert", *map(str, arguments)], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-3000:]


def test_usd_core_writes_and_blender_s_pxr_reads_the_same_bits(tmp_path):
    table = _random_table(30, seed=11)
    write_json(table, tmp_path / "t.json")
    for suffix in (".usda", ".usdc"):
        _convert_without_bpy(tmp_path / "t.json", "-o", tmp_path / f"t{suffix}")
        answer = _in_blender("read-table", tmp_path / f"t{suffix}")
        assert answer["problems"] == []
        assert answer["bits"] == {entry.name: _bits(entry).tolist() for entry in table.entries}
    _convert_without_bpy(ROOT / "tests/scenes/clipteapot.c", "-o", tmp_path / "s.usdc")
    frame = import_script(str(ROOT / "tests/scenes/clipteapot.c")).frame
    answer = _in_blender("read-scene", tmp_path / "s.usdc")
    description = describe(frame)
    assert answer["name"] == "clipteapot.c" and answer["batches"] == len(description.batches)
    assert answer["triangles"] == sum(len(b.triangles) for b in description.batches)
    answer = _in_blender("validate", tmp_path / "s.usdc")
    assert answer["problems"] == []


def test_blender_s_pxr_writes_and_usd_core_reads_the_same_bits(tmp_path):
    table = _random_table(30, seed=12)
    write_json(table, tmp_path / "t.json")
    _in_blender("write-table", tmp_path / "t.json", tmp_path / "t.usda")
    again = read_table(tmp_path / "t.usda")
    assert again.entries == table.entries
    assert all((_bits(a) == _bits(b)).all() for a, b in zip(table.entries, again.entries))
    _in_blender("write-scene", ROOT / "tests/scenes/twoside.c", tmp_path / "s.usdc")
    assert validation_errors(USD, tmp_path / "s.usdc") == []
    frame, _ = read_scene(tmp_path / "s.usdc")
    original = describe(import_script(str(ROOT / "tests/scenes/twoside.c")).frame)
    for a, b in zip(original.batches, describe(frame).batches):
        assert a.setup == b.setup and np.array_equal(a.eye_positions, b.eye_positions)


@pytest.mark.parametrize("engine", ["cycles", "eevee"])
def test_a_scene_rendered_from_its_usd_matches_it_rendered_from_its_script_and_mesa(tmp_path, engine):
    from legacy_gl.addon.reference.compare import compare_images
    from legacy_gl.addon.reference.harness import render_reference
    from legacy_gl.addon.reference.images import read_png
    script = ROOT / "tests/scenes/twoside.c"
    done = subprocess.run([sys.executable, "-m", "legacy_gl.cli", "convert", str(script), "-o",
                           str(tmp_path / "twoside.usdc")], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    _in_blender("render-pair", script, tmp_path / "twoside.usdc", tmp_path, engine)
    from_script, from_usd = read_png(tmp_path / "script.png"), read_png(tmp_path / "usd.png")
    mesa = render_reference(script)
    for error in (compare_images(from_usd, from_script), compare_images(from_usd, mesa)):
        assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()


def test_blender_s_own_usd_exporter_and_importer_carry_the_gl_parameters_through_our_hook(tmp_path):
    script = ROOT / "tests/scenes/spotlights.c"
    write_scene(import_script(str(script)).frame, tmp_path / "ours.usda", "spotlights.c")
    exported = _in_blender("blender-export", tmp_path / "ours.usda", tmp_path / "blender.usdc")
    ours = read_table(tmp_path / "ours.usda")
    theirs = read_table(tmp_path / "blender.usdc")  # Blender wrote it; our shader is on its materials
    assert validation_errors(USD, tmp_path / "blender.usdc") == []
    faces = {tuple(_bits(entry).tolist()) for entry in ours.entries}
    assert {tuple(_bits(entry).tolist()) for entry in theirs.entries} == faces
    assert {tuple(bits) for bits in exported["bits"].values()} == faces
    stage = USD.Usd.Stage.Open(str(tmp_path / "blender.usdc"))
    materials = [USD.UsdShade.Material(p) for p in stage.Traverse() if p.IsA(USD.UsdShade.Material)]
    assert materials and all(m.ComputeSurfaceSource("legacygl")[0].GetIdAttr().Get() == "LegacyGL_Material"
                             for m in materials)
    imported = _in_blender("blender-import", tmp_path / "blender.usdc")
    assert {tuple(bits) for bits in imported["bits"].values()} == faces


@pytest.mark.parametrize("name, meshes, size", [("examples/light.c", 1, 500),
                                                ("examples/movelight.c", 2, 500),   # + its lines
                                                ("tests/materials/asset.obj", 3, 160)])
def test_blender_s_stock_importer_shows_the_gl_look_from_display_color(tmp_path, name, meshes, size):
    """Without the add-on: Blender's own USD importer, each mesh shaded by its displayColor; an
    OBJ asset against Mesa running the GL program that draws it (make_asset.py's asset.c)."""
    from legacy_gl.addon.reference.compare import compare_images
    from legacy_gl.addon.reference.harness import render_reference
    from legacy_gl.addon.reference.images import read_png
    from legacy_gl.addon.usd.obj_frame import obj_frame
    source = ROOT / name
    if source.suffix == ".obj":
        frame = obj_frame(source, source.with_name("asset_lights.json"))[0]
        script = source.with_suffix(".c")
    else:
        frame, script = import_script(str(source)).frame, source
    write_scene(frame, tmp_path / "scene.usdc", source.name)
    answer = _in_blender("stock-render", tmp_path / "scene.usdc", tmp_path / "stock.png", size, size)
    assert answer["meshes"] == meshes
    error = compare_images(read_png(tmp_path / "stock.png"), render_reference(script))
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()


def test_file_export_writes_with_blender_s_pxr_what_the_command_line_writes(tmp_path):
    script = ROOT / "tests/scenes/colormaterial.c"
    warnings = _in_blender("our-export", script, tmp_path / "exported.usda")
    assert not any("edited in Blender" in w for w in warnings["unedited"])
    assert any("edited in Blender" in w for w in warnings["edited"])  # an edit is not exported silently
    assert validation_errors(USD, tmp_path / "exported.usda") == []
    write_scene(import_script(str(script)).frame, tmp_path / "cli.usda", "colormaterial.c")
    assert read_table(tmp_path / "exported.usda").entries == read_table(tmp_path / "cli.usda").entries
    exported, name = read_scene(tmp_path / "exported.usda")
    assert name == "colormaterial.c"
    for a, b in zip(describe(exported).batches, describe(read_scene(tmp_path / "cli.usda")[0]).batches):
        assert a.setup == b.setup and np.array_equal(a.eye_positions, b.eye_positions)


def test_file_import_of_a_table_makes_its_gl_materials_bit_for_bit(tmp_path):
    table = _random_table(8, seed=21)
    write_table(table, tmp_path / "t.usdc")
    answer = _in_blender("table-import", tmp_path / "t.usdc")
    assert sorted(answer["bits"]) == sorted(entry.name for entry in table.entries)
    for entry in table.entries:
        assert answer["bits"][entry.name] == _bits(entry).tolist()
        assert answer["lighting"][entry.name] == entry.lighting
