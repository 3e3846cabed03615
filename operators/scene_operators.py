"""Scene-wide operators: what a scene needs to show GL's values unchanged.

An import sets these itself; a GL object appended into another file, or a scene made
elsewhere, gets them here (Scene properties › Legacy GL › Use GL Colour Settings).
"""
from __future__ import annotations

import bpy

from . import render_settings


class SCENE_OT_legacy_gl_colour_settings(bpy.types.Operator):
    """Raw view, no look, exposure 0, gamma 1 and no dither: Blender then writes GL's clamped values as they are"""
    bl_idname = "scene.legacy_gl_colour_settings"
    bl_label = "Use GL Colour Settings"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def execute(self, context):
        render_settings.configure_colour_management(context.scene)
        context.scene.render.dither_intensity = 0.0
        self.report({"INFO"}, f"Scene {context.scene.name!r} shows GL's colours unchanged")
        return {"FINISHED"}


CLASSES = (SCENE_OT_legacy_gl_colour_settings,)
