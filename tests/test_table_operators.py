"""Material tables in Blender: File › Import › GL material table (kept in the .blend), Apply GL
Material from a loaded table, and OBJ + MTL imports that fail without leaving anything behind.
bpy in this process."""
from __future__ import annotations

import shutil

import bpy
import numpy as np
import pytest

from command_line import ROOT
from legacy_gl.addon.materials.classic import CLASSIC_TABLE_PATH, classic_table
from legacy_gl.addon.materials.lights_json import read_lights
from legacy_gl.addon.materials.mtl import read_mtl, shininess_from_roughness
from legacy_gl.addon.materials.table import TableError
from legacy_gl.operators import conversions, pipeline, table_materials
from legacy_gl.operators.table_operators import TABLE_PROPERTY, loaded_tables, table_of

ASSET = ROOT / "tests" / "materials"


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


def _face(face):
    return (tuple(face.ambient), tuple(face.diffuse), tuple(face.specular), tuple(face.emission), face.shininess)


def _entry_face(material):
    return (material.ambient, material.diffuse, material.specular, material.emission, material.shininess)


def _datablocks():
    return {name: sorted(block.name for block in getattr(bpy.data, name))
            for name in ("objects", "meshes", "materials", "collections", "texts", "cameras", "worlds", "images")}


def test_an_imported_table_is_kept_in_the_blend_bit_for_bit(scene, tmp_path):
    assert bpy.ops.import_scene.legacy_gl_material_table(filepath=str(CLASSIC_TABLE_PATH)) == {"FINISHED"}
    [text] = loaded_tables()
    assert text.name == "GL table classic_24.json" and text[TABLE_PROPERTY]
    blend = tmp_path / "tables.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    pipeline.empty_file()
    assert loaded_tables() == []
    bpy.ops.wm.open_mainfile(filepath=str(blend))
    [text] = loaded_tables()
    again = table_of(text)
    assert again.entries == classic_table().entries and again.provenance == classic_table().provenance


def test_an_mtl_table_imports_and_a_malformed_one_changes_nothing(scene, tmp_path):
    assert bpy.ops.import_scene.legacy_gl_material_table(filepath=str(ASSET / "asset.mtl")) == {"FINISHED"}
    assert table_of(loaded_tables()[0]).names() == ["red_plastic", "matte_blue", "flat_yellow"]
    broken = tmp_path / "broken.mtl"
    broken.write_text("newmtl a\nKd 1 0 0\nmap_Kd a.png\n")
    before = _datablocks()
    with pytest.raises(RuntimeError, match=r"broken\.mtl:3:1: map_Kd: textures are not modelled"):
        bpy.ops.import_scene.legacy_gl_material_table(filepath=str(broken))
    assert _datablocks() == before


def test_apply_gl_material_gives_the_selected_objects_the_table_entry(scene):
    bpy.ops.import_scene.legacy_gl_material_table(filepath=str(CLASSIC_TABLE_PATH))
    bpy.ops.object.camera_add(location=(0, -5, 0), rotation=(np.pi / 2, 0, 0))
    scene.camera = bpy.context.object
    bpy.ops.object.light_add(type="SUN", location=(2, -2, 3))
    bpy.ops.mesh.primitive_uv_sphere_add(segments=12, ring_count=6)
    sphere = bpy.context.object
    bpy.ops.mesh.primitive_cube_add(location=(3, 0, 0))
    cube = bpy.context.object
    sphere.select_set(True)
    identifier = "GL table classic_24.json\x1fgold"
    assert bpy.ops.object.legacy_gl_apply_table_material(material=identifier) == {"FINISHED"}
    gold = classic_table().entry("gold").front
    for obj in (sphere, cube):
        [slot] = obj.material_slots
        gl = slot.material.legacy_gl
        assert slot.material.name == "GL gold" and gl.is_gl and gl.lighting
        assert _face(gl.front) == _entry_face(gold)  # float32 properties: exact
        assert [ref.light.name for ref in gl.lights] == ["Sun"]
        assert conversions.POSITION_ATTRIBUTE in obj.data.attributes


def test_apply_without_a_loaded_table_is_refused(scene):
    bpy.ops.mesh.primitive_cube_add()
    with pytest.raises(RuntimeError, match="no GL material table loaded"):
        bpy.ops.object.legacy_gl_apply_table_material()


def test_the_obj_import_gives_each_slot_its_mtl_material(scene):
    result = bpy.ops.import_scene.legacy_gl_obj(filepath=str(ASSET / "asset.obj"),
                                                lights_path=str(ASSET / "asset_lights.json"))
    assert result == {"FINISHED"}
    table = read_mtl(ASSET / "asset.mtl")
    [obj] = [o for o in scene.objects if o.type == "MESH"]
    assert [slot.material.name for slot in obj.material_slots] == table.names()
    for slot in obj.material_slots:
        entry = table.entry(slot.material.name)
        gl = slot.material.legacy_gl
        assert _face(gl.front) == _entry_face(entry.front) and gl.lighting == entry.lighting
        assert len(gl.lights) == len(read_lights(ASSET / "asset_lights.json").lights)
    assert not table.entry("flat_yellow").lighting


@pytest.mark.parametrize("mtl, cause", [("newmtl red_plastic\nKd 1 0 0\nTf spectral x\nbump b.png\n",
                                         r"asset\.mtl:4:1: bump"),
                                        ("newmtl red_plastic\nnewmtl matte_blue\n", r"asset\.obj:\d+:8: usemtl flat_yellow: no MTL")])
def test_a_bad_mtl_leaves_nothing_half_imported(scene, tmp_path, mtl, cause):
    shutil.copy(ASSET / "asset.obj", tmp_path / "asset.obj")
    (tmp_path / "asset.mtl").write_text(mtl)
    before = _datablocks()
    with pytest.raises(TableError, match=cause):
        table_materials.import_obj(scene, tmp_path / "asset.obj", read_lights(ASSET / "asset_lights.json"))
    assert _datablocks() == before
    assert list(scene.collection.children) == [] and scene.camera is None


def test_the_readers_blender_roughness_formula_is_apply_gl_lightings():
    for roughness in np.linspace(0.0, 1.0, 41):
        assert shininess_from_roughness(roughness) == conversions.shininess_from_roughness(roughness)
