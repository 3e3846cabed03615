"""File › Import by the conventions of Blender's glTF and FBX importers: several files, each into its
own collection; a failing one reported as file:line:column and leaving nothing behind; drag and drop
through a FileHandler; a draw() with property split and sub-panels. bpy in this process."""
from __future__ import annotations

import shutil
from types import SimpleNamespace

import bpy
import pytest

from command_line import ROOT
from legacy_gl.operators import pipeline
from legacy_gl.operators.import_operator import IMPORT_SCENE_OT_legacy_gl, IO_FH_legacy_gl


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


@pytest.fixture
def scripts(tmp_path):
    shutil.copy(ROOT / "examples" / "light.c", tmp_path / "light.c")
    shutil.copy(ROOT / "examples" / "tent.c", tmp_path / "tent.c")
    shutil.copy(ROOT / "tests" / "scripts" / "hostile" / "assertion.c", tmp_path / "broken.c")
    return tmp_path


def test_several_files_import_each_into_its_own_collection(scene, scripts):
    result = bpy.ops.import_scene.legacy_gl(directory=str(scripts), files=[{"name": "light.c"}, {"name": "tent.c"}])
    assert result == {"FINISHED"}
    assert sorted(c.name for c in scene.collection.children) == ["light.c", "tent.c"]
    assert all(len(c.objects) >= 3 for c in scene.collection.children)  # mesh, camera, GL light


def test_a_failing_file_is_reported_with_its_position_and_the_others_still_import(scene, scripts):
    # In the background an operator's error report is raised (in the UI: the report area).
    with pytest.raises(RuntimeError, match=r"broken\.c:6:31: assertion failed"):
        bpy.ops.import_scene.legacy_gl(directory=str(scripts),
                                       files=[{"name": "light.c"}, {"name": "broken.c"}, {"name": "tent.c"}])
    assert sorted(c.name for c in scene.collection.children) == ["light.c", "tent.c"]
    assert not any("broken" in block.name for block in [*bpy.data.objects, *bpy.data.materials, *bpy.data.meshes])


def test_only_failing_files_cancel_and_change_nothing(scene, scripts):
    before = {block.name for block in [*bpy.data.objects, *bpy.data.collections, *bpy.data.materials]}
    with pytest.raises(RuntimeError, match=r"broken\.c:6:31"):
        bpy.ops.import_scene.legacy_gl(directory=str(scripts), files=[{"name": "broken.c"}])
    assert {block.name for block in [*bpy.data.objects, *bpy.data.collections, *bpy.data.materials]} == before


def test_a_single_filepath_still_imports(scene, scripts):
    assert bpy.ops.import_scene.legacy_gl(filepath=str(scripts / "light.c")) == {"FINISHED"}
    assert [c.name for c in scene.collection.children] == ["light.c"]


def test_dropping_a_c_file_on_the_viewport_or_outliner_imports_it():
    assert getattr(bpy.types, "IO_FH_legacy_gl", None) is not None  # registered with Blender
    assert IO_FH_legacy_gl.bl_import_operator == "import_scene.legacy_gl"
    assert IO_FH_legacy_gl.bl_file_extensions == ".c"
    area = lambda kind, mode="VIEW_LAYER": SimpleNamespace(type=kind, spaces=SimpleNamespace(
        active=SimpleNamespace(display_mode=mode)))
    assert IO_FH_legacy_gl.poll_drop(SimpleNamespace(area=area("VIEW_3D")))
    assert IO_FH_legacy_gl.poll_drop(SimpleNamespace(area=area("OUTLINER")))
    assert not IO_FH_legacy_gl.poll_drop(SimpleNamespace(area=area("OUTLINER", "SCENES")))
    assert not IO_FH_legacy_gl.poll_drop(SimpleNamespace(area=area("PROPERTIES")))
    assert not IO_FH_legacy_gl.poll_drop(SimpleNamespace(area=None))


class RecordingLayout:
    """Stands in for a UILayout in background mode: records what draw() puts where."""
    def __init__(self, path=()):
        self.path, self.drawn, self.use_property_split, self.use_property_decorate = path, [], False, True

    def panel(self, idname, default_closed=False):
        header, body = RecordingLayout(self.path + (idname, "header")), RecordingLayout(self.path + (idname,))
        header.drawn = body.drawn = self.drawn
        return header, body

    def label(self, text=""):
        self.drawn.append((self.path, "label", text))

    def prop(self, owner, name, **options):
        self.drawn.append((self.path, "prop", name))


def test_the_options_are_drawn_split_in_sub_panels():
    layout = RecordingLayout()
    IMPORT_SCENE_OT_legacy_gl.draw(SimpleNamespace(layout=layout), bpy.context)
    assert layout.use_property_split and not layout.use_property_decorate
    drawn = {name: path for path, kind, name in layout.drawn if kind == "prop"}
    assert all(path for path in drawn.values()), "every option sits in a sub-panel"
    assert {text for _, kind, text in layout.drawn if kind == "label"} == {"Events", "Shading"}
    # Every option a user can set is drawn (the hidden ones are the file browser's).
    visible = {name for name, prop in bpy.ops.import_scene.legacy_gl.get_rna_type().properties.items()
               if not prop.is_hidden}
    assert set(drawn) == visible
