"""A GL ``LightingSetup`` reconstructed from the Blender data, in the camera's eye space.

Blender's camera looks down its local -Z with +Y up, as GL's eye does, so eye
coordinates are the camera's local coordinates (its scale ignored). Light
positions and spot directions are put there from the light empties' world
matrices, as GL would have stored them at glLightfv time.
"""
from __future__ import annotations

from dataclasses import replace

import bpy
import numpy as np

from ..addon.blender_contract import COLOR_MATERIAL_FACES, COLOR_MATERIAL_MODES, EYE_OFFSET_PROPERTY
from ..addon.gl.enums import MAX_LIGHTS
from ..addon.gl.state import LightingSetup, LightModel, LightSource, Material
from ..addon.lighting.key import contributing_lights, lighting_key, LightingKey


class SetupError(ValueError):
    pass


def eye_from_world(camera: bpy.types.Object) -> np.ndarray:
    """World → GL eye coordinates: the camera's frame, moved back to GL's eye along the
    camera's -Z by ``camera[EYE_OFFSET_PROPERTY]`` where the builder stood the camera off it."""
    location, rotation, _ = camera.matrix_world.decompose()
    world_from_eye = np.eye(4)
    world_from_eye[:3, :3] = np.array(rotation.to_matrix())
    world_from_eye[:3, 3] = np.array(location)
    offset = float(camera.get(EYE_OFFSET_PROPERTY, 0.0) or 0.0)
    world_from_eye[:3, 3] -= offset * world_from_eye[:3, 2]
    return np.linalg.inv(world_from_eye)


def _material(face) -> Material:
    return Material(ambient=tuple(face.ambient), diffuse=tuple(face.diffuse), specular=tuple(face.specular),
                    emission=tuple(face.emission), shininess=float(face.shininess))


def light_objects(material: bpy.types.Material) -> list[bpy.types.Object]:
    """The material's GL light empties, by light index; an index used twice is an error."""
    by_index: dict[int, bpy.types.Object] = {}
    for reference in material.legacy_gl.lights:
        light = reference.light
        if light is None or not light.legacy_gl_light.is_light:
            continue
        index = light.legacy_gl_light.index
        if index in by_index:
            raise SetupError(f"material {material.name!r}: GL_LIGHT{index} is both "
                             f"{by_index[index].name!r} and {light.name!r}")
        by_index[index] = light
    return [by_index[i] for i in sorted(by_index)]


def _light_source(light: bpy.types.Object, eye: np.ndarray) -> LightSource:
    props = light.legacy_gl_light
    world = np.array(light.matrix_world)
    rotation = eye[:3, :3]
    if props.positional:
        position = tuple(float(v) for v in eye @ np.append(world[:3, 3], 1.0))[:3] + (1.0,)
    else:
        position = tuple(float(v) for v in rotation @ world[:3, 2]) + (0.0,)
    spot = rotation @ (world[:3, :3] @ np.array(props.spot_direction))
    return LightSource(ambient=tuple(props.ambient), diffuse=tuple(props.diffuse), specular=tuple(props.specular),
                       position=position, spot_direction=tuple(float(v) for v in spot),
                       spot_exponent=float(props.spot_exponent), spot_cutoff=float(props.spot_cutoff),
                       constant_attenuation=float(props.constant_attenuation),
                       linear_attenuation=float(props.linear_attenuation),
                       quadratic_attenuation=float(props.quadratic_attenuation), enabled=bool(props.enabled))


def lighting_setup(material: bpy.types.Material, camera: bpy.types.Object | None) -> tuple[LightingSetup, list]:
    """(setup, the light objects by slot of ``setup.lights``) for one GL material."""
    gl = material.legacy_gl
    eye = eye_from_world(camera) if camera is not None else np.eye(4)
    objects = light_objects(material)
    lights = [LightSource() for _ in range(MAX_LIGHTS)]
    slots: list[bpy.types.Object | None] = [None] * MAX_LIGHTS
    for light in objects:
        index = light.legacy_gl_light.index
        lights[index] = _light_source(light, eye)
        slots[index] = light
    color_material = None
    if gl.color_material_face != "NONE":
        color_material = (COLOR_MATERIAL_FACES[gl.color_material_face],
                          COLOR_MATERIAL_MODES[gl.color_material_mode])
    setup = LightingSetup(lighting=gl.lighting, lights=tuple(lights), front=_material(gl.front),
                          back=_material(gl.back),
                          model=LightModel(ambient=tuple(gl.model_ambient), local_viewer=gl.local_viewer,
                                           two_side=gl.two_side, separate_specular=gl.separate_specular),
                          color_material=color_material, normalize=gl.normalize, rescale_normal=gl.rescale_normal)
    return setup, slots


# Stands for a material that varies per corner: every term may be non-zero somewhere.
_ANY_MATERIAL = Material(ambient=(1.0, 1.0, 1.0, 1.0), diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0),
                         emission=(1.0, 1.0, 1.0, 1.0), shininess=1.0)


def keyed_setup(material: bpy.types.Material, camera=None) -> tuple[LightingSetup, list]:
    """The setup whose key the material's group has: with ``material_per_corner`` every
    material term is taken as used (the corners' values are read from attributes)."""
    setup, slots = lighting_setup(material, camera)
    if material.legacy_gl.material_per_corner:
        setup = replace(setup, front=_ANY_MATERIAL, back=_ANY_MATERIAL)
    return setup, slots


def material_key(material: bpy.types.Material, camera=None) -> tuple[LightingKey, list[bpy.types.Object]]:
    """The material's lighting key and the light objects feeding its slots, in slot order."""
    setup, slots = keyed_setup(material, camera)
    return lighting_key(setup), [slots[i] for i in contributing_lights(setup)] if setup.lighting else []
