"""The GL parameters as Blender data, so they can be edited, saved in the .blend and exported.

* ``Object.legacy_gl_light``: on the Blender light (Sun, Point or Spot) that stands for one
  GL light. Its world location is the light's position (positional lights); its local +Z
  axis is the direction *towards* a directional light (GL's position with w = 0: a Sun
  shines along −Z); the spot direction is ``spot_direction`` in the object's local axes, so
  it turns with it. An imported light's Blender type, colour, power and cone follow these
  values (``gl_lights.mirror_gl_parameters``); they light nothing of ours.
* ``Material.legacy_gl``: one GL lighting setup (front and back material, the
  light model it was drawn under, colour material, normal handling and the lights it uses).
* ``Scene.legacy_gl_light_model``: the frame's light model; the materials that follow it
  (``follows_scene_model``) take its values whenever it is edited (``operators/light_model.py``).
* ``Scene.legacy_gl``: the import's settings (source script, shading mode).
"""
from __future__ import annotations

import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty,
                       FloatVectorProperty, IntProperty, PointerProperty, StringProperty)

from ..addon.blender_contract import COLOR_MATERIAL_FACE_ITEMS, COLOR_MATERIAL_MODE_ITEMS, SHADING_ITEMS
from ..nodes.group_inputs import FACE, LIGHT, LIGHT_GROUP, MATERIAL, MATERIAL_GROUP
from . import gl_lights, light_model


def _tag_owner(self, context) -> None:
    """Edits made from Python must reach the drivers and the update handler too."""
    self.id_data.update_tag()


def _light_changed(self, context) -> None:
    """An imported light's Blender light shows the edited GL values (type, colour, cone)."""
    _tag_owner(self, context)
    obj = self.id_data
    if self.imported and getattr(obj, "type", None) == "LIGHT":
        gl_lights.mirror_gl_parameters(obj)


def _scene_model_changed(self, context) -> None:
    light_model.sync_scene_model(self.id_data)


def _follows_changed(self, context) -> None:
    """Following the scene's model again takes its current values."""
    _tag_owner(self, context)
    scene = getattr(context, "scene", None)
    if self.follows_scene_model and scene is not None and self.id_data in light_model.scene_materials(scene):
        light_model.copy_scene_model(scene, self.id_data)


_UNBOUNDED = {"min": -3.0e38, "max": 3.0e38, "soft_min": 0.0, "soft_max": 1.0}


def _rgba(name: str, default=(0.0, 0.0, 0.0, 1.0), update=_tag_owner):
    # Not subtype COLOR: GL colours may be negative or over-bright.
    return FloatVectorProperty(name=name, size=4, default=default, update=update, **_UNBOUNDED)


# The properties the group inputs' drivers read are named in nodes/group_inputs.py (LIGHT, FACE,
# MATERIAL), so a recipe and the property it reads cannot drift apart.
class LegacyGLLight(bpy.types.PropertyGroup):
    __annotations__ = {
        "is_light": BoolProperty(update=_light_changed, name="GL light", default=False),
        "imported": BoolProperty(update=_light_changed, name="Imported", default=False,
                                 description="made by an import: the Blender light mirrors these GL values"),
        "index": IntProperty(update=_light_changed, name="Light index", min=0, max=7, description="n of GL_LIGHTn"),
        "enabled": BoolProperty(update=_light_changed, name="Enabled", default=True),
        LIGHT.ambient: _rgba("Ambient", update=_light_changed),
        LIGHT.diffuse: _rgba("Diffuse", update=_light_changed),
        LIGHT.specular: _rgba("Specular", update=_light_changed),
        LIGHT.positional: BoolProperty(
            update=_light_changed, name="Positional", default=False,
            description="w ≠ 0: the light is at the object; otherwise it shines along -Z from infinity"),
        LIGHT.spot_direction: FloatVectorProperty(update=_light_changed, name="Spot direction", size=3,
                                                  default=(0.0, 0.0, -1.0), description="in the object's local axes"),
        LIGHT.spot_exponent: FloatProperty(update=_light_changed, name="Spot exponent", min=0.0, max=128.0, default=0.0),
        LIGHT.spot_cutoff: FloatProperty(update=_light_changed, name="Spot cutoff", min=0.0, max=180.0, default=180.0,
                                         description="0–90 degrees, or 180 for no cone"),
        LIGHT.constant_attenuation: FloatProperty(update=_light_changed, name="Constant attenuation", min=0.0,
                                                  default=1.0),
        LIGHT.linear_attenuation: FloatProperty(update=_light_changed, name="Linear attenuation", min=0.0, default=0.0),
        LIGHT.quadratic_attenuation: FloatProperty(update=_light_changed, name="Quadratic attenuation", min=0.0,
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
        "follows_scene_model": BoolProperty(
            update=_follows_changed, name="Scene's light model", default=False,
            description="drawn under the scene's light model: editing the scene's model edits this material's"),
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


class LegacyGLLightModel(bpy.types.PropertyGroup):
    """glLightModel for the whole frame (GL's defaults until an import sets it)."""
    __annotations__ = {
        "ambient": FloatVectorProperty(name="Global ambient", size=4, default=(0.2, 0.2, 0.2, 1.0),
                                       update=_scene_model_changed, **_UNBOUNDED),
        "local_viewer": BoolProperty(update=_scene_model_changed, name="Local viewer", default=False),
        "two_side": BoolProperty(update=_scene_model_changed, name="Two-sided", default=False),
        "separate_specular": BoolProperty(update=_scene_model_changed, name="Separate specular", default=False),
    }


class LegacyGLScene(bpy.types.PropertyGroup):
    source: StringProperty(name="Script", subtype="FILE_PATH")
    frame_label: StringProperty(name="Frame")
    shading: EnumProperty(name="Shading", items=SHADING_ITEMS, default="AUTO")


CLASSES = (LegacyGLLight, LegacyGLMaterialFace, LegacyGLLightReference, LegacyGLMaterial, LegacyGLLightModel,
           LegacyGLScene)


def register() -> None:
    """After ``registration`` has registered CLASSES: the pointers to them."""
    setattr(bpy.types.Object, LIGHT_GROUP, PointerProperty(type=LegacyGLLight))
    setattr(bpy.types.Material, MATERIAL_GROUP, PointerProperty(type=LegacyGLMaterial))
    bpy.types.Scene.legacy_gl = PointerProperty(type=LegacyGLScene)
    setattr(bpy.types.Scene, light_model.SCENE_MODEL, PointerProperty(type=LegacyGLLightModel))


def unregister() -> None:
    delattr(bpy.types.Scene, light_model.SCENE_MODEL)
    del bpy.types.Scene.legacy_gl
    delattr(bpy.types.Material, MATERIAL_GROUP)
    delattr(bpy.types.Object, LIGHT_GROUP)
