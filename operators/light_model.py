"""The light model (global ambient, local viewer, two-sided, separate specular) as the scene's
GL state: ``Scene.legacy_gl_light_model``, and the materials that follow it.

GL's light model is state for a whole frame, so it lives on the scene. Every GL material still
keeps the model it was drawn under (``Material.legacy_gl.model_ambient``...: the drivers read
those), and ``Material.legacy_gl.follows_scene_model`` says whether it is the scene's: then
editing the scene's model copies it into the material at once (the property update below), and
the drivers relight it. A material drawn under another model keeps its own values, shown in its
panel.

The scene's model is set by the first import into a scene that has no material following a
model yet: the model most of the frame's triangles are drawn under (ties: the later batch's),
so that most of the picture follows the scene's model. A later import into that scene keeps the scene's
model; its materials drawn under another one keep their own.
"""
from __future__ import annotations

from collections import Counter

from ..addon.blender_contract import SCENE_LIGHT_MODEL

# The scene model's property → the material's (Material.legacy_gl) property of the same state.
MODEL_PROPERTIES = (("ambient", "model_ambient"), ("local_viewer", "local_viewer"),
                    ("two_side", "two_side"), ("separate_specular", "separate_specular"))
SCENE_MODEL = SCENE_LIGHT_MODEL  # Scene.legacy_gl_light_model


def _value(group, name: str):
    value = getattr(group, name)
    return tuple(value) if hasattr(value, "__len__") else value


def scene_model(scene) -> tuple:
    model = getattr(scene, SCENE_MODEL)
    return tuple(_value(model, name) for name, _ in MODEL_PROPERTIES)


def material_model(material) -> tuple:
    return tuple(_value(material.legacy_gl, name) for _, name in MODEL_PROPERTIES)


def scene_materials(scene) -> list:
    """The GL materials of the scene's objects (each once, in the objects' order)."""
    found = {}
    for obj in scene.objects:
        for slot in obj.material_slots:
            if slot.material is not None and slot.material.legacy_gl.is_gl:
                found.setdefault(slot.material.as_pointer(), slot.material)
    return list(found.values())


def copy_scene_model(scene, material) -> None:
    """The material's model values become the scene's (the drivers then read them)."""
    gl, model = material.legacy_gl, getattr(scene, SCENE_MODEL)
    for scene_name, material_name in MODEL_PROPERTIES:
        if _value(gl, material_name) != _value(model, scene_name):
            setattr(gl, material_name, getattr(model, scene_name))


def sync_scene_model(scene) -> None:
    """Every material of the scene that follows its model gets the model's current values."""
    for material in scene_materials(scene):
        if material.legacy_gl.follows_scene_model:
            copy_scene_model(scene, material)


def set_scene_model(scene, values: tuple) -> None:
    model = getattr(scene, SCENE_MODEL)
    for (name, _), value in zip(MODEL_PROPERTIES, values):
        if _value(model, name) != value:
            setattr(model, name, value)


def adopt_import(scene, objects: list, materials: list) -> None:
    """After an import into ``scene`` (``objects``: one per batch): its model from the new
    ``materials`` if no other material of the scene follows one, then each new material follows
    it where drawn under it."""
    new = {material.as_pointer() for material in materials}
    followers = [m for m in scene_materials(scene) if m.legacy_gl.follows_scene_model and m.as_pointer() not in new]
    if not followers and materials:
        triangles = Counter()
        for obj in objects:  # one object per batch
            for slot in obj.material_slots:
                if slot.material is not None and slot.material.as_pointer() in new:
                    triangles[material_model(slot.material)] += len(obj.data.polygons)
        models = [material_model(material) for material in materials]
        # max keeps the first of equals: look from the last batch back.
        set_scene_model(scene, max(reversed(models), key=lambda model: triangles[model]))
    chosen = scene_model(scene)
    for material in materials:
        material.legacy_gl.follows_scene_model = material_model(material) == chosen


def saved(scene) -> tuple:
    return scene_model(scene)


def restore(scene, values: tuple) -> None:
    set_scene_model(scene, values)
