"""The GL parameters as Blender data, so they can be edited, saved in the .blend and exported.

* ``Object.legacy_gl_light``: on the empty that stands for one GL light. Its world
  location is the light's position (positional lights); its local +Z axis is the
  direction *towards* a directional light (GL's position with w = 0); the spot
  direction is ``spot_direction`` in the object's local axes, so it turns with it.
* ``Material.legacy_gl``: one GL lighting setup (front and back material, the
  light model, colour material, normal handling and the lights it uses).
* ``Scene.legacy_gl``: the import's settings (source script, shading mode).
"""
from __future__ import annotations

import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty,
                       FloatVectorProperty, IntProperty, PointerProperty, StringProperty)

from ..addon.blender_contract import COLOR_MATERIAL_FACE_ITEMS, COLOR_MATERIAL_MODE_ITEMS, SHADING_ITEMS
from ..nodes.group_inputs import FACE, LIGHT, LIGHT_GROUP, MATERIAL, MATERIAL_GROUP


def _tag_owner(self, context) -> None:
    """Edits made from Python must reach the drivers and the update handler too."""
    self.id_data.update_tag()


_UNBOUNDED = {"min": -3.0e38, "max": 3.0e38, "soft_min": 0.0, "soft_max": 1.0}


def _rgba(name: str, default=(0.0, 0.0, 0.0, 1.0)):
    # Not subtype COLOR: GL colours may be negative or over-bright.
    return FloatVectorProperty(name=name, size=4, default=default, update=_tag_owner, **_UNBOUNDED)


# The properties the group inputs' drivers read are named in nodes/group_inputs.py (LIGHT, FACE,
# MATERIAL), so a recipe and the property it reads cannot drift apart.
class LegacyGLLight(bpy.types.PropertyGroup):
    __annotations__ = {
        "is_light": BoolProperty(update=_tag_owner, name="GL light", default=False),
        "index": IntProperty(update=_tag_owner, name="Light index", min=0, max=7, description="n of GL_LIGHTn"),
        "enabled": BoolProperty(update=_tag_owner, name="Enabled", default=True),
        LIGHT.ambient: _rgba("Ambient"),
        LIGHT.diffuse: _rgba("Diffuse"),
        LIGHT.specular: _rgba("Specular"),
        LIGHT.positional: BoolProperty(
            update=_tag_owner, name="Positional", default=False,
            description="w ≠ 0: the light is at the object; otherwise it shines along -Z from infinity"),
        LIGHT.spot_direction: FloatVectorProperty(update=_tag_owner, name="Spot direction", size=3,
                                                  default=(0.0, 0.0, -1.0), description="in the object's local axes"),
        LIGHT.spot_exponent: FloatProperty(update=_tag_owner, name="Spot exponent", min=0.0, max=128.0, default=0.0),
        LIGHT.spot_cutoff: FloatProperty(update=_tag_owner, name="Spot cutoff", min=0.0, max=180.0, default=180.0,
                                         description="0–90 degrees, or 180 for no cone"),
        LIGHT.constant_attenuation: FloatProperty(update=_tag_owner, name="Constant attenuation", min=0.0,
                                                  default=1.0),
        LIGHT.linear_attenuation: FloatProperty(update=_tag_owner, name="Linear attenuation", min=0.0, default=0.0),
        LIGHT.quadratic_attenuation: FloatProperty(update=_tag_owner, name="Quadratic attenuation", min=0.0,
                                                   default=0.0),
    }


class LegacyGLMaterialFace(bpy.types.PropertyGroup):
    __annotations__ = {
        FACE.ambient: _rgba("Ambient", (0.2, 0.2, 0.2, 1.0)),
        FACE.diffuse: _rgba("Diffuse", (0.8, 0.8, 0.8, 1.0)),
        FACE.specular: _rgba("Specular"),
        FACE.emission: _rgba("Emission"),
        FACE.shininess: FloatProperty(update=_tag_owner, name="Shininess", min=0.0, max=128.0, default=0.0),
    }


class LegacyGLLightReference(bpy.types.PropertyGroup):
    light: PointerProperty(name="Light", type=bpy.types.Object)



class LegacyGLMaterial(bpy.types.PropertyGroup):
    __annotations__ = {
        "is_gl": BoolProperty(update=_tag_owner, name="GL material", default=False),
        MATERIAL.lighting: BoolProperty(update=_tag_owner, name="Lighting", default=True, description="GL_LIGHTING"),
        MATERIAL.front: PointerProperty(type=LegacyGLMaterialFace),
        MATERIAL.back: PointerProperty(type=LegacyGLMaterialFace),
        "lights": CollectionProperty(type=LegacyGLLightReference, description="the enabled GL lights"),
        MATERIAL.model_ambient: _rgba("Global ambient", (0.2, 0.2, 0.2, 1.0)),
        MATERIAL.local_viewer: BoolProperty(update=_tag_owner, name="Local viewer", default=False),
        MATERIAL.two_side: BoolProperty(update=_tag_owner, name="Two-sided", default=False),
        MATERIAL.separate_specular: BoolProperty(update=_tag_owner, name="Separate specular", default=False),
        MATERIAL.color_material_face: EnumProperty(update=_tag_owner, name="Colour material",
                                                   items=COLOR_MATERIAL_FACE_ITEMS, default="NONE"),
        MATERIAL.color_material_mode: EnumProperty(update=_tag_owner, name="Tracks", items=COLOR_MATERIAL_MODE_ITEMS,
                                                   default="AMBIENT_AND_DIFFUSE"),
        MATERIAL.normalize: BoolProperty(update=_tag_owner, name="GL_NORMALIZE", default=False),
        "rescale_normal": BoolProperty(update=_tag_owner, name="GL_RESCALE_NORMAL", default=False),
        "shade_model": EnumProperty(update=_tag_owner, name="Shade model",
                                    items=[("SMOOTH", "Smooth", ""), ("FLAT", "Flat", "")], default="SMOOTH"),
        "front_face": EnumProperty(update=_tag_owner, name="Front face",
                                   items=[("CCW", "Counter-clockwise", "GL_CCW"), ("CW", "Clockwise", "GL_CW")],
                                   default="CCW", description="glFrontFace: the winding of GL's front faces"),
        "material_per_corner": BoolProperty(
            update=_tag_owner, name="Material per corner", default=False,
            description="glMaterial changed between vertices: each face corner carries its own material "
                        "(gl_front_* / gl_back_* attributes), which replaces the front and back values here"),
        "group_key": StringProperty(name="Node group key", description="the lighting key of the group it uses"),
    }


class LegacyGLScene(bpy.types.PropertyGroup):
    source: StringProperty(name="Script", subtype="FILE_PATH")
    frame_label: StringProperty(name="Frame")
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="AUTO")


CLASSES = (LegacyGLLight, LegacyGLMaterialFace, LegacyGLLightReference, LegacyGLMaterial, LegacyGLScene)


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    setattr(bpy.types.Object, LIGHT_GROUP, PointerProperty(type=LegacyGLLight))
    setattr(bpy.types.Material, MATERIAL_GROUP, PointerProperty(type=LegacyGLMaterial))
    bpy.types.Scene.legacy_gl = PointerProperty(type=LegacyGLScene)


def unregister() -> None:
    del bpy.types.Scene.legacy_gl
    delattr(bpy.types.Material, MATERIAL_GROUP)
    delattr(bpy.types.Object, LIGHT_GROUP)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
