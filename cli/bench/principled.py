"""The method a Blender user would otherwise pick: the scene's GL materials converted to
Principled BSDF (``operators.conversions``) and its GL lights replaced by Blender lights,
by the inverse of README's "A Blender light becomes a GL light" table (Sun S = π for a
directional light; Point/Spot power P = 4π²/quadratic attenuation, or, without one, the
power that matches at the light's distance from the origin; a cone without GL's exponent)."""
from __future__ import annotations

import math

import numpy as np

# Path-traced direct light is noisy at one sample: a user would take more.
CYCLES_SAMPLES = 16
EEVEE_SAMPLES = 16


def _colour_and_scale(diffuse) -> tuple[tuple[float, float, float], float]:
    rgb = np.clip(np.asarray(diffuse[:3], dtype=np.float64), 0.0, None)
    peak = float(rgb.max())
    return (tuple(rgb / peak) if peak > 0 else (1.0, 1.0, 1.0)), peak


def blender_light_for(gl_light_object, collection) -> object | None:
    """A Blender light standing where the GL light's empty stands, or None for a disabled one."""
    import bpy
    from mathutils import Vector
    gl = gl_light_object.legacy_gl_light
    if not gl.enabled:
        return None
    colour, scale = _colour_and_scale(gl.diffuse)
    matrix = gl_light_object.matrix_world.copy()
    if not gl.positional:
        data = bpy.data.lights.new(f"{gl_light_object.name} (Blender)", "SUN")
        data.energy = math.pi * scale
    else:
        spot = gl.spot_cutoff < 180.0
        data = bpy.data.lights.new(f"{gl_light_object.name} (Blender)", "SPOT" if spot else "POINT")
        distance = max(matrix.translation.length, 1e-3)
        power = (4 * math.pi ** 2 / gl.quadratic_attenuation if gl.quadratic_attenuation > 0
                 else 4 * math.pi ** 2 * distance ** 2)
        data.energy = power * scale
        data.shadow_soft_size = 0.0
        if spot:
            data.spot_size = min(math.radians(2 * gl.spot_cutoff), math.pi)
            data.spot_blend = 0.0
            direction = matrix.to_3x3() @ Vector(gl.spot_direction)
            rotation = direction.to_track_quat("-Z", "Y").to_matrix().to_4x4()
            matrix = rotation
            matrix.translation = gl_light_object.matrix_world.translation
    data.color = colour
    obj = bpy.data.objects.new(data.name, data)
    obj.matrix_world = matrix
    collection.objects.link(obj)
    return obj


def convert_scene(built) -> None:
    """Principled BSDF on every GL material of ``built``, Blender lights for its GL lights."""
    from ...operators.conversions import convert_to_principled
    for material in built.materials:
        convert_to_principled(material)
    for empty in built.lights:
        blender_light_for(empty, built.collection)


def configure_samples(scene, engine: str) -> None:
    from ...operators import render_settings
    if engine == "cycles":
        scene.cycles.samples = CYCLES_SAMPLES
        scene.cycles.max_bounces = 2
    else:
        scene.eevee.taa_render_samples = EEVEE_SAMPLES
        # Principled BSDF is lit by the world's probe: Blender's resolution, as a user renders.
        render_settings.configure_world_probe(scene, render_settings.default_world_probe_resolution())
