"""An imported scene behaves as a Blender file does: undo and redo across an import and an edit,
save and reopen (the handlers come back, the render is identical), and append into another file,
which renders GL-exact there once the colour settings are set. Renders are Cycles against Mesa."""
from __future__ import annotations

import bpy
import numpy as np
import pytest

from command_line import ROOT
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.nodes import handlers
from legacy_gl.operators import pipeline, render_settings

LIGHT = ROOT / "examples" / "light.c"


@pytest.fixture(scope="module")
def mesa_light():
    return harness.render_reference(LIGHT)


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


def _render(scene, path) -> np.ndarray:
    pipeline.render_png(scene, "cycles", path)
    return images.read_png(path)


def _assert_gl_exact(image, reference) -> None:
    error = compare.compare_images(image, reference)
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()


def _gl_material():
    return next(m for m in bpy.data.materials if m.legacy_gl.is_gl)


def test_undo_and_redo_across_an_import_and_an_edit(scene, tmp_path, mesa_light):
    bpy.ops.ed.undo_push(message="empty")
    assert bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT)) == {"FINISHED"}
    bpy.ops.ed.undo_push(message="import")
    imported = _render(bpy.context.scene, tmp_path / "imported.png")
    _gl_material().legacy_gl.front.shininess = 5.0
    bpy.ops.ed.undo_push(message="edit")
    edited = _render(bpy.context.scene, tmp_path / "edited.png")
    assert compare.compare_images(edited, imported).within_1 < 0.99  # the edit shows

    bpy.ops.ed.undo()
    assert _gl_material().legacy_gl.front.shininess == 50.0
    _assert_gl_exact(_render(bpy.context.scene, tmp_path / "undone-edit.png"), mesa_light)
    bpy.ops.ed.undo()
    assert not bpy.data.objects and not any(m.legacy_gl.is_gl for m in bpy.data.materials)
    bpy.ops.ed.redo()
    bpy.ops.ed.redo()
    assert _gl_material().legacy_gl.front.shininess == 5.0
    assert np.array_equal(_render(bpy.context.scene, tmp_path / "redone.png"), edited)


@pytest.mark.parametrize("method", ["GEOMETRY_NODES", "NUMPY"])
def test_save_quit_and_reopen_keeps_the_handlers_and_the_render(scene, tmp_path, method):
    bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT))
    material = _gl_material()
    if method == "NUMPY":
        from legacy_gl.nodes import materials
        materials.install_shading(material, mode="GOURAUD", method="NUMPY")
    before = _render(bpy.context.scene, tmp_path / "before.png")
    path = tmp_path / "light.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    bpy.ops.wm.read_factory_settings(use_empty=True)  # as close to quitting as one process gets
    bpy.ops.wm.open_mainfile(filepath=str(path))
    assert handlers.on_depsgraph_update in bpy.app.handlers.depsgraph_update_post
    assert handlers.on_frame_change in bpy.app.handlers.frame_change_pre
    assert np.array_equal(_render(bpy.context.scene, tmp_path / "after.png"), before)
    # ...and the reopened file is live: moving the light relights it.
    light = next(o for o in bpy.data.objects if o.legacy_gl_light.is_light)
    light.rotation_euler.z += 0.5
    bpy.context.view_layer.update()
    moved = _render(bpy.context.scene, tmp_path / "moved.png")
    assert compare.compare_images(moved, before).within_1 < 0.99


def test_an_appended_gl_object_keeps_its_parameters_and_renders_gl_exact(scene, tmp_path, mesa_light):
    bpy.ops.import_scene.legacy_gl(filepath=str(LIGHT))
    source = tmp_path / "source.blend"
    original = {name: tuple(getattr(_gl_material().legacy_gl.front, name))
                for name in ("ambient", "diffuse", "specular", "emission")}
    bpy.ops.wm.save_as_mainfile(filepath=str(source))
    width, height = bpy.context.scene.render.resolution_x, bpy.context.scene.render.resolution_y

    pipeline.empty_file()
    with bpy.data.libraries.load(str(source), link=False) as (data_from, data_to):
        data_to.collections = ["light.c"]
    target = bpy.context.scene
    for collection in data_to.collections:
        target.collection.children.link(collection)
    material = _gl_material()
    assert {name: tuple(getattr(material.legacy_gl.front, name)) for name in original} == original
    assert material.legacy_gl.front.shininess == 50.0

    # A new file's colour settings are Blender's, not GL's: the operator sets them.
    assert target.view_settings.view_transform != "Raw"
    assert bpy.ops.scene.legacy_gl_colour_settings() == {"FINISHED"}
    assert target.view_settings.view_transform == "Raw" and target.render.dither_intensity == 0.0
    target.camera = next(o for o in bpy.data.objects if o.type == "CAMERA")
    render_settings.configure_output(target, width, height)
    _assert_gl_exact(_render(target, tmp_path / "appended.png"), mesa_light)
