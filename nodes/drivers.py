"""Drivers that feed a lighting group's inputs from the Blender data.

Every group input is named after what it carries ("Light 0 diffuse", "Front
shininess", "Camera Z"...); this module turns such a name into one driver per
component, reading the GL properties, the light empties' world matrices and the
camera's. Blender re-evaluates them whenever a property, a light or the camera
changes, so nothing is regenerated. Every expression is one of Blender's "simple
expressions", which are evaluated without Python (safe with auto-run off).

RNA indexes ``matrix_world[column][row]``: column 2 is the local +Z axis in world
space, column 3 the location.
"""
from __future__ import annotations

from dataclasses import dataclass

import bpy

from ..operators.camera import EYE_OFFSET_PROPERTY

_TRACKS = {"ambient": (0, 4), "diffuse": (1, 4), "specular": (2,), "emission": (3,)}  # enum indices
_FACES = {"Front": (1, 3), "Back": (2, 3)}                                            # FRONT, BACK, BOTH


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


def _light_prop(light: bpy.types.Object, name: str, count: int) -> list[Component]:
    return [Component("v", [Variable("v", light, f"legacy_gl_light.{name}[{c}]")]) for c in range(count)]


def _column(obj: bpy.types.Object, column: int) -> list[Component]:
    return [Component("v", [Variable("v", obj, f"matrix_world[{column}][{row}]")]) for row in range(3)]


def _light_components(light: bpy.types.Object, what: str) -> list[Component]:
    if what in ("ambient", "diffuse", "specular"):
        return _light_prop(light, what, 3)
    if what == "position":
        # For a light of any kind: its location if positional, else its +Z axis.
        return [Component("p * l + (1 - p) * z", [Variable("p", light, "legacy_gl_light.positional"),
                                                   Variable("l", light, f"matrix_world[3][{row}]"),
                                                   Variable("z", light, f"matrix_world[2][{row}]")])
                for row in range(3)]
    if what == "direction":
        return _column(light, 2)
    if what == "w":
        return [Component("p", [Variable("p", light, "legacy_gl_light.positional")])]
    if what == "spot direction":
        # World direction = the object's rotation (its matrix's first three columns) applied to the local one.
        return [Component("m0 * s0 + m1 * s1 + m2 * s2",
                          [Variable(f"m{c}", light, f"matrix_world[{c}][{row}]") for c in range(3)]
                          + [Variable(f"s{c}", light, f"legacy_gl_light.spot_direction[{c}]") for c in range(3)])
                for row in range(3)]
    if what == "spot exponent":
        return [Component("v", [Variable("v", light, "legacy_gl_light.spot_exponent")])]
    if what == "spot cos":
        # GL keeps the cone's cosine as float32 clamped at 0; the socket's float32 rounds it the same way.
        return [Component("max(cos(radians(v)), 0)", [Variable("v", light, "legacy_gl_light.spot_cutoff")])]
    if what == "spot on":
        return [Component("1 if v != 180 else 0", [Variable("v", light, "legacy_gl_light.spot_cutoff")])]
    if what in ("constant", "linear", "quadratic"):
        return [Component("v", [Variable("v", light, f"legacy_gl_light.{what}_attenuation")])]
    raise DriverError(f"no driver for light input {what!r}")


def _material_components(material: bpy.types.Material, face: str, what: str) -> list[Component]:
    side = f"legacy_gl.{face.lower()}"
    if what in ("ambient", "diffuse", "specular", "emission"):
        return [Component("v", [Variable("v", material, f"{side}.{what}[{c}]")]) for c in range(3)]
    if what == "alpha":
        return [Component("v", [Variable("v", material, f"{side}.diffuse[3]")])]
    if what == "shininess":
        return [Component("v", [Variable("v", material, f"{side}.shininess")])]
    if what.endswith(" tracked"):
        faces, modes = _FACES[face], _TRACKS[what.split()[0]]
        test = lambda var, values: "(" + " or ".join(f"{var} == {v}" for v in values) + ")"
        return [Component(f"1 if {test('f', faces)} and {test('m', modes)} else 0",
                          [Variable("f", material, "legacy_gl.color_material_face"),
                           Variable("m", material, "legacy_gl.color_material_mode")])]
    raise DriverError(f"no driver for material input {face} {what!r}")


def _camera_eye(camera: bpy.types.Object) -> list[Component]:
    """GL's eye in world space: the camera's location, moved along its -Z axis by
    ``camera["gl_eye_offset"]`` where the scene builder stood the camera off GL's eye
    (an orthographic near plane at or behind the eye, which Blender cannot start at)."""
    if not camera.get(EYE_OFFSET_PROPERTY):
        return _column(camera, 3)
    return [Component("l - o * z", [Variable("l", camera, f"matrix_world[3][{row}]"),
                                    Variable("z", camera, f"matrix_world[2][{row}]"),
                                    Variable("o", camera, f'["{EYE_OFFSET_PROPERTY}"]')])
            for row in range(3)]

_MATERIAL_FLAGS = {"Lighting on": "lighting", "Two-sided": "two_side", "Local viewer": "local_viewer",
                   "Separate specular": "separate_specular", "Normalize": "normalize"}


def components(name: str, material: bpy.types.Material, lights: list[bpy.types.Object],
               camera: bpy.types.Object | None) -> list[Component] | None:
    """The driver components for the group input ``name``; None for a light slot with no light."""
    words = name.split()
    if words[0] == "Light":
        slot = int(words[1])
        return _light_components(lights[slot], " ".join(words[2:])) if slot < len(lights) else None
    if words[0] in ("Front", "Back"):
        return _material_components(material, words[0], " ".join(words[1:]))
    if name == "Scene ambient":
        return [Component("v", [Variable("v", material, f"legacy_gl.model_ambient[{c}]")]) for c in range(3)]
    if name in _MATERIAL_FLAGS:
        return [Component("v", [Variable("v", material, f"legacy_gl.{_MATERIAL_FLAGS[name]}")])]
    if words[0] == "Camera":
        if camera is None:
            raise DriverError(f"material {material.name!r}: the scene has no camera to light it from")
        return _camera_eye(camera) if words[1] == "position" else _column(camera, 2)
    raise DriverError(f"no driver for group input {name!r}")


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
