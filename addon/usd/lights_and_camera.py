"""A frame's GL lights as UsdLux prims and its camera as a UsdGeom Camera.

A light: DistantLight for w = 0 (its +Z towards the light, as ``light_plan`` places it),
SphereLight with treatAsPoint otherwise, ShapingAPI's cone angle = GL_SPOT_CUTOFF for a spot
(its -Z along the spot direction); colour and intensity approximate GL's diffuse, and every GL
parameter is kept exactly as ``legacygl:*`` (doubles). The camera sees GL's frustum and
viewport as ``camera_plan`` plans Blender's (apertures in tenths of a scene unit, as Gf reads them).
"""
from __future__ import annotations

import numpy as np

from ..gl.state import LightSource
from ..scene.camera_plan import camera_settings
from ..scene.description import SceneDescription
from ..scene.light_plan import SPOT, light_placement
from .prim_values import set_transform
from .schema import LIGHT_ATTRIBUTES, LIGHT_FIELDS, attribute

_FOCAL_LENGTH = 50.0      # a perspective camera's focal length; only its ratio to the aperture matters
_APERTURE_UNIT = 0.1      # USD's apertures (orthographic) are in tenths of a scene unit


def write_light(usd, stage, path, index: int, light: LightSource, eye_to_world: np.ndarray):
    # light_plan's placement: a DistantLight's +Z towards the light, a spot's -Z along its direction
    # (UsdLux lights shine along -Z, as Blender's do).
    placement = light_placement(light, eye_to_world)
    colour = np.clip(np.asarray(light.diffuse[:3], dtype=np.float64), 0.0, None)
    brightest = float(colour.max())
    if placement.positional:
        lux = usd.UsdLux.SphereLight.Define(stage, path)
        lux.CreateTreatAsPointAttr(True)
        if placement.blender_type == SPOT:
            shaping = usd.UsdLux.ShapingAPI.Apply(lux.GetPrim())
            shaping.CreateShapingConeAngleAttr(float(light.spot_cutoff))
    else:
        lux = usd.UsdLux.DistantLight.Define(stage, path)
    lux.CreateColorAttr(usd.Gf.Vec3f(*(colour / brightest if brightest > 0 else (1.0, 1.0, 1.0))))
    lux.CreateIntensityAttr(brightest)
    set_transform(usd, lux, placement.matrix)
    prim = lux.GetPrim()
    for name, type_name in LIGHT_ATTRIBUTES.items():
        value = index if name == "index" else getattr(light, LIGHT_FIELDS[name])
        sdf_type = getattr(usd.Sdf.ValueTypeNames, type_name[0].upper() + type_name[1:])
        if isinstance(value, tuple):
            value = getattr(usd.Gf, f"Vec{len(value)}d")(*value)
        prim.CreateAttribute(attribute(name), sdf_type, custom=True).Set(value)
    return prim


def write_camera(usd, stage, path, description: SceneDescription, clip_range):
    settings = camera_settings(description.projection, description.viewport, description.window_size, clip_range)
    camera = usd.UsdGeom.Camera.Define(stage, path)
    width, height = description.window_size
    aspect = (height * settings.pixel_aspect[1]) / (width * settings.pixel_aspect[0])
    if settings.perspective:
        camera.CreateProjectionAttr(usd.UsdGeom.Tokens.perspective)
        camera.CreateFocalLengthAttr(_FOCAL_LENGTH)
        horizontal = _FOCAL_LENGTH / settings.lens_over_sensor
    else:
        camera.CreateProjectionAttr(usd.UsdGeom.Tokens.orthographic)
        horizontal = settings.ortho_scale / _APERTURE_UNIT
    camera.CreateHorizontalApertureAttr(horizontal)
    camera.CreateVerticalApertureAttr(horizontal * aspect)
    camera.CreateHorizontalApertureOffsetAttr(settings.shift_x * horizontal)
    camera.CreateVerticalApertureOffsetAttr(settings.shift_y * horizontal)
    camera.CreateClippingRangeAttr(usd.Gf.Vec2f(settings.clip_start, settings.clip_end))
    standoff = np.eye(4)
    standoff[2, 3] = settings.eye_offset
    set_transform(usd, camera, description.eye_to_world @ standoff)
    return camera
