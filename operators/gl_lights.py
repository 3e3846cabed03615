"""One empty per distinct GL light, carrying its parameters (``Object.legacy_gl_light``).

GL keeps light positions and spot directions in eye space; the empty holds them
in the world: a positional light sits at view⁻¹ · position / w, a directional
light's local +Z points towards it (view⁻¹ applied to its direction), and the
spot direction is stored in the empty's local axes so it turns with the empty.
"""
from __future__ import annotations

import numpy as np

from ..addon.gl.state import LightSource
from ..addon.scene.light_plan import light_placement


def build_light(name: str, index: int, light: LightSource, eye_to_world: np.ndarray):
    """An empty (not linked) standing for GL_LIGHT<index> with ``light``'s parameters."""
    import bpy
    from mathutils import Matrix

    matrix, positional = light_placement(light, eye_to_world)
    obj = bpy.data.objects.new(name, None)
    obj.matrix_world = Matrix(matrix.tolist())
    spot_world = eye_to_world[:3, :3] @ np.asarray(light.spot_direction, dtype=np.float64)
    spot_local = matrix[:3, :3].T @ spot_world
    gl = obj.legacy_gl_light
    gl.is_light = True
    gl.index = index
    gl.enabled = light.enabled
    gl.ambient, gl.diffuse, gl.specular = light.ambient, light.diffuse, light.specular
    gl.positional = positional
    gl.spot_direction = tuple(spot_local)
    gl.spot_exponent = light.spot_exponent
    gl.spot_cutoff = light.spot_cutoff
    gl.constant_attenuation = light.constant_attenuation
    gl.linear_attenuation = light.linear_attenuation
    gl.quadratic_attenuation = light.quadratic_attenuation
    if light.is_spot:
        obj.empty_display_type = "CONE"
    elif positional:
        obj.empty_display_type = "SPHERE"
    else:
        obj.empty_display_type = "SINGLE_ARROW"
    obj.empty_display_size = 0.25 if positional else 1.0
    return obj
