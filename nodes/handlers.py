"""Keeps the GL materials current while the scene is edited.

Drivers already carry every value into the groups; this handler covers what they
cannot: the numpy corner colours (re-lit when a GL light, the camera or a GL
material changes) and a key that changed (a term became zero, a light was
switched off...), which needs another group.
"""
from __future__ import annotations

import bpy
from bpy.app.handlers import persistent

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


def register() -> None:
    if on_depsgraph_update not in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.append(on_depsgraph_update)


def unregister() -> None:
    if on_depsgraph_update in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.remove(on_depsgraph_update)
