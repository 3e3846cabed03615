"""Properties-editor panels: the GL parameters of the active material and GL light, and the scene's import."""
from __future__ import annotations

import bpy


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
        layout.prop(light, "enabled")
        for name in ("ambient", "diffuse", "specular", "positional", "spot_direction", "spot_exponent",
                     "spot_cutoff", "constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
            layout.prop(light, name)


class DATA_PT_legacy_gl_light(_PropertiesEditorPanel, bpy.types.Panel):
    """The same parameters in the Light tab, where a Blender light that is a GL light
    (made so by Apply GL Lighting) shows them to users looking for lights there."""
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


CLASSES = (MATERIAL_PT_legacy_gl, MATERIAL_PT_legacy_gl_apply, OBJECT_PT_legacy_gl_light, DATA_PT_legacy_gl_light,
           SCENE_PT_legacy_gl)


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister() -> None:
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
