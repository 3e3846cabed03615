"""Keeps the GL materials current while the scene is edited.

Drivers already carry every value into the groups; this handler covers what they
cannot: the numpy corner colours (re-lit when a GL light, the camera or a GL
material changes) and a key that changed (a term became zero, a light was
switched off...), which needs another group.
"""
from __future__ import annotations

import bpy
from bpy.app.handlers import persistent

from ..addon.blender_contract import SCENE_LIGHT_MODEL
from . import materials

_refreshing = False


def _relevant(scene: bpy.types.Scene, depsgraph: bpy.types.Depsgraph) -> bool:
    for update in depsgraph.updates:
        data = update.id.original
        if isinstance(data, bpy.types.Material) and data.legacy_gl.is_gl:
            return True
        if isinstance(data, bpy.types.Object) and (data.legacy_gl_light.is_light or data == scene.camera):
            return True
    return False


@persistent
def on_depsgraph_update(scene: bpy.types.Scene, depsgraph: bpy.types.Depsgraph) -> None:
    # Writing gl_lit updates the meshes, which are not "relevant", so this does not loop;
    # the flag guards against re-entry while refresh() itself triggers evaluation.
    global _refreshing
    if _refreshing or not _relevant(scene, depsgraph):
        return
    _refreshing = True
    try:
        materials.refresh(scene)
    finally:
        _refreshing = False


def keyed_fcurves(action):
    """An action's F-curves (Blender 5 keeps them in layered channelbags)."""
    if action is None:
        return
    if getattr(action, "layers", None):
        for layer in action.layers:
            for strip in layer.strips:
                for channelbag in strip.channelbags:
                    yield from channelbag.fcurves
    elif hasattr(action, "fcurves"):
        yield from action.fcurves


def _set_keyed_value(owner, data_path: str, index: int, value: float) -> None:
    parent_path, _, name = data_path.rpartition(".")
    if name.startswith("[") or "[" in name:  # a custom property or a subscript: leave to the animation system
        return
    parent = owner.path_resolve(parent_path) if parent_path else owner
    prop = parent.bl_rna.properties.get(name)
    if prop is None:
        return
    if getattr(prop, "is_array", False):
        getattr(parent, name)[index] = bool(value) if prop.type == "BOOLEAN" else value
    elif prop.type == "ENUM":
        setattr(parent, name, prop.enum_items[int(round(value))].identifier)
    elif prop.type == "BOOLEAN":
        setattr(parent, name, value >= 0.5)
    elif prop.type == "INT":
        setattr(parent, name, int(round(value)))
    else:
        setattr(parent, name, value)


def _keyed_curves(owner, path_start: str = ""):
    animation = owner.animation_data
    return [curve for curve in keyed_fcurves(animation.action if animation else None)
            if curve.data_path.startswith(path_start)]


def _apply_keyed_gl_values(scene: bpy.types.Scene) -> None:
    """Writes the keyed values of the GL lights, the camera and the GL materials at the
    scene's frame into the datablocks themselves. A render of an animation evaluates the
    keys in its own depsgraph only, but the numpy colours are computed from these. The
    scene's keyed light model is written too: the animation system runs no property update,
    and writing it here runs the one an edit runs, which copies it into the materials that
    follow it (their drivers read those)."""
    for curve in _keyed_curves(scene, SCENE_LIGHT_MODEL + "."):
        _set_keyed_value(scene, curve.data_path, curve.array_index, curve.evaluate(scene.frame_current))
    owners = [obj for obj in bpy.data.objects if obj.legacy_gl_light.is_light or obj == scene.camera]
    owners += [material for material in bpy.data.materials if material.legacy_gl.is_gl]
    for owner in owners:
        curves = _keyed_curves(owner)
        for curve in curves:
            _set_keyed_value(owner, curve.data_path, curve.array_index, curve.evaluate(scene.frame_current))
        if curves and isinstance(owner, bpy.types.Object) and owner.parent is None:
            # The colours read matrix_world, which only the active depsgraph would bring up to date.
            owner.matrix_world = owner.matrix_basis


@persistent
def on_frame_change(scene: bpy.types.Scene, depsgraph: bpy.types.Depsgraph = None) -> None:
    """Before each new frame is evaluated (playback, frame_set, an animation's render): keyed
    GL values (an imported event animation) reach the numpy corners and the keys (a term
    that became zero needs another group) before anything renders them."""
    global _refreshing
    if _refreshing:
        return
    _refreshing = True
    try:
        _apply_keyed_gl_values(scene)
        materials.refresh(scene)
    finally:
        _refreshing = False


def register() -> None:
    if on_depsgraph_update not in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.append(on_depsgraph_update)
    if on_frame_change not in bpy.app.handlers.frame_change_pre:
        bpy.app.handlers.frame_change_pre.append(on_frame_change)


def unregister() -> None:
    if on_frame_change in bpy.app.handlers.frame_change_pre:
        bpy.app.handlers.frame_change_pre.remove(on_frame_change)
    if on_depsgraph_update in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.remove(on_depsgraph_update)
