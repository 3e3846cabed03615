"""Properties-editor panels: the GL parameters of the active material and GL light, the scene's
light model and its import."""
from __future__ import annotations

import bpy

from .light_model import SCENE_MODEL


def _face(layout, face, title: str) -> None:
    box = layout.box()
    box.label(text=title)
    for name in ("ambient", "diffuse", "specular", "emission"):
        box.prop(face, name)
    box.prop(face, "shininess")


class _PropertiesEditorPanel:
    """Where the panels live: a tab of the Properties editor (``bl_context``)."""
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"


class MATERIAL_PT_legacy_gl(_PropertiesEditorPanel, bpy.types.Panel):
    bl_label = "Legacy GL"
    bl_context = "material"

    @classmethod
    def poll(cls, context):
        material = context.material
        return material is not None and material.legacy_gl.is_gl

    def draw(self, context):
        gl = context.material.legacy_gl
        layout = self.layout
        if context.material.get("legacy_gl_converted"):
            layout.label(text="Shown as a Principled BSDF; the GL values below are kept")
            layout.operator("material.legacy_gl_restore").active_only = True
        else:
            layout.operator("material.legacy_gl_to_principled").active_only = True
        layout.prop(gl, "lighting")
        layout.prop(gl, "shade_model")
        # The light model is the scene's (Scene properties); shown here only where this
        # material was drawn under another one, whose values it keeps.
        layout.prop(gl, "follows_scene_model")
        if not gl.follows_scene_model:
            column = layout.column(heading="Light model")
            column.prop(gl, "model_ambient")
            column.prop(gl, "local_viewer")
            column.prop(gl, "two_side")
            column.prop(gl, "separate_specular")
        row = layout.row()
        row.prop(gl, "color_material_face")
        row.prop(gl, "color_material_mode")
        row = layout.row()
        row.prop(gl, "normalize")
        row.prop(gl, "rescale_normal")
        _face(layout, gl.front, "Front material")
        _face(layout, gl.back, "Back material")
        box = layout.box()
        box.label(text="Lights")
        for reference in gl.lights:
            box.prop(reference, "light", text="")
        if gl.group_key:
            layout.label(text=f"Node group key: {gl.group_key}")


class MATERIAL_PT_legacy_gl_apply(_PropertiesEditorPanel, bpy.types.Panel):
    """For a material that is not GL: make the selected objects' materials GL (Apply GL Lighting)."""
    bl_label = "Legacy GL"
    bl_context = "material"

    @classmethod
    def poll(cls, context):
        material = context.material
        return material is not None and not material.legacy_gl.is_gl

    def draw(self, context):
        self.layout.operator("object.legacy_gl_apply")


class OBJECT_PT_legacy_gl_light(_PropertiesEditorPanel, bpy.types.Panel):
    bl_label = "Legacy GL light"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.legacy_gl_light.is_light

    def draw(self, context):
        light = context.object.legacy_gl_light
        layout = self.layout
        layout.label(text=f"GL_LIGHT{light.index}")
        if light.imported:
            layout.label(text="These light GL materials; the Blender light's colour and power only mirror them")
        layout.prop(light, "enabled")
        for name in ("ambient", "diffuse", "specular", "positional", "spot_direction", "spot_exponent",
                     "spot_cutoff", "constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
            layout.prop(light, name)


class DATA_PT_legacy_gl_light(_PropertiesEditorPanel, bpy.types.Panel):
    """The same parameters in the Light tab, where users look for a light's settings: every
    imported GL light is a Blender light, and so is one Apply GL Lighting made a GL light."""
    bl_label = "Legacy GL light"
    bl_context = "data"

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.type == "LIGHT" and obj.legacy_gl_light.is_light

    draw = OBJECT_PT_legacy_gl_light.draw


class SCENE_PT_legacy_gl(_PropertiesEditorPanel, bpy.types.Panel):
    bl_label = "Legacy GL"
    bl_context = "scene"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        settings = context.scene.legacy_gl
        if settings.source:
            layout.prop(settings, "source")
            layout.prop(settings, "shading")
        layout.operator("scene.legacy_gl_colour_settings")


class SCENE_PT_legacy_gl_light_model(_PropertiesEditorPanel, bpy.types.Panel):
    """glLightModel for the frame: editing it relights every GL material that follows it."""
    bl_label = "Legacy GL light model"
    bl_context = "scene"

    def draw(self, context):
        layout = self.layout
        model = getattr(context.scene, SCENE_MODEL)
        for name in ("ambient", "local_viewer", "two_side", "separate_specular"):
            layout.prop(model, name)


CLASSES = (MATERIAL_PT_legacy_gl, MATERIAL_PT_legacy_gl_apply, OBJECT_PT_legacy_gl_light, DATA_PT_legacy_gl_light,
           SCENE_PT_legacy_gl, SCENE_PT_legacy_gl_light_model)
