"""Drivers that feed a lighting group's inputs from the Blender data.

Every group input is an entry of the table in ``nodes/group_inputs.py`` ("Light 0
diffuse", "Front shininess", "Camera Z"...), whose recipe says what it reads (the GL
properties, the GL lights' world matrices, the camera's) and how, one simple
expression per component; this module makes those drivers. Blender re-evaluates them
whenever a property, a light or the camera changes, so nothing is regenerated. Every
expression is one of Blender's "simple expressions", which are evaluated without
Python (safe with auto-run off).
"""
from __future__ import annotations

from dataclasses import dataclass

import bpy

from . import group_inputs


@dataclass
class Variable:
    name: str
    id: bpy.types.ID
    path: str


@dataclass
class Component:
    expression: str
    variables: list[Variable]


class DriverError(ValueError):
    pass


def components(name: str, material: bpy.types.Material, lights: list[bpy.types.Object],
               camera: bpy.types.Object | None) -> list[Component] | None:
    """The driver components for the group input ``name``; None for a light slot with no light."""
    entry = group_inputs.by_name(name)
    if entry is None or entry.kind.recipe is None:
        raise DriverError(f"no driver for group input {name!r}")
    if entry.kind.owner == group_inputs.CAMERA_OWNER and camera is None:
        raise DriverError(f"material {material.name!r}: the scene has no camera to light it from")
    owner = group_inputs.DataInputs(lights, material, camera).owner(entry)
    if owner is None:
        return None
    return [Component(recipe.expression, [Variable(read.variable, owner, read.data_path) for read in recipe.reads])
            for recipe in entry.recipe(owner)]


def add_driver(owner: bpy.types.ID, path: str, index: int, component: Component) -> None:
    fcurve = owner.driver_add(path, index) if index >= 0 else owner.driver_add(path)
    driver = fcurve.driver
    driver.type = "SCRIPTED"
    for variable in list(driver.variables):
        driver.variables.remove(variable)
    for spec in component.variables:
        variable = driver.variables.new()
        variable.name = spec.name
        variable.type = "SINGLE_PROP"
        target = variable.targets[0]
        target.id_type = "MATERIAL" if isinstance(spec.id, bpy.types.Material) else "OBJECT"
        target.id = spec.id
        target.data_path = spec.path
    driver.expression = component.expression
    for modifier in list(fcurve.modifiers):  # driver_add puts a generator on; the value is the expression
        fcurve.modifiers.remove(modifier)
    # Removing the generator leaves a (0, 0)–(1, 1) Bézier segment, which maps the driver's
    # value through a curve solve: tiny values (an attenuation of 5e-7) came out 0.
    fcurve.keyframe_points.clear()


def remove_drivers(owner: bpy.types.ID, path_prefix: str) -> None:
    animation = owner.animation_data
    if animation is None:
        return
    for fcurve in list(animation.drivers):
        if fcurve.data_path.startswith(path_prefix):
            animation.drivers.remove(fcurve)
