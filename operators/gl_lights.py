"""One Blender light object per distinct GL light, carrying its parameters (``Object.legacy_gl_light``).

The object is a ``SUN`` for a directional light, a ``POINT`` for a positional one and a
``SPOT`` for a positional one with a cone, placed and turned as ``addon/scene/light_plan.py``
plans (a Sun and a Spot shine along their local −Z). The node groups' drivers read the
object's world matrix and its GL properties, so they, not Blender's lighting, light the GL
materials; the Blender light only shows the light to the artist (colour and power mirror GL's
diffuse) and lights nothing of ours: GL materials are emission only, and the light is hidden
from camera rays (``tests/test_blender_lights.py`` renders the energy ×100 and gets the same
image bit for bit, in Cycles and EEVEE).
"""
from __future__ import annotations

import math

import numpy as np

from ..addon.gl.state import LightSource
from ..addon.scene.light_plan import POINT, SPOT, blender_light_type, light_placement, spot_size

# A Sun of strength S gives a white diffuse surface S/π in Cycles, a Point of power P one
# unit away P/(4π²) (measured, see operators/conversions.py): these factors make the Blender
# light look as bright as GL's diffuse (for a Point, one unit away without attenuation).
_SUN_STRENGTH_PER_DIFFUSE = math.pi
_POINT_POWER_PER_DIFFUSE = 4.0 * math.pi ** 2


def mirror_gl_parameters(obj) -> None:
    """The Blender light's type, colour, power and cone as the artist's view of the GL light
    ``obj.legacy_gl_light`` (an imported light: Apply GL Lighting's lights keep their own)."""
    gl, light = obj.legacy_gl_light, obj.data
    kind = blender_light_type(gl.positional, gl.spot_cutoff)
    if light.type != kind:
        light.type = kind
        light = obj.data  # the same ID, now of the new type's class (SpotLight has spot_size)
    diffuse = np.clip(np.asarray(gl.diffuse[:3], dtype=np.float64), 0.0, None)
    brightest = float(diffuse.max())
    light.color = tuple(diffuse / brightest) if brightest > 0.0 else (1.0, 1.0, 1.0)
    scale = _POINT_POWER_PER_DIFFUSE if kind in (POINT, SPOT) else _SUN_STRENGTH_PER_DIFFUSE
    light.energy = brightest * scale if gl.enabled else 0.0
    if kind == SPOT:
        light.spot_size = spot_size(gl.spot_cutoff)
        light.spot_blend = 0.0   # GL's cone has a hard edge; its exponent is in the GL properties
        light.show_cone = True


def _hide_from_the_camera(obj) -> None:
    """A GL frame never shows a light itself. With the render settings here no camera ray met
    one (measured: a Point in view, camera-visible, rendered ×100 bit for bit the same), but a
    user's settings might show one; every other ray keeps the light, so it still lights the
    artist's own (non-GL) objects. GL materials are emission only and take no light from it."""
    obj.visible_camera = False


def build_light(name: str, index: int, light: LightSource, eye_to_world: np.ndarray):
    """A light object (not linked) standing for GL_LIGHT<index> with ``light``'s parameters."""
    import bpy
    from mathutils import Matrix

    placement = light_placement(light, eye_to_world)
    data = bpy.data.lights.new(name, placement.blender_type)
    obj = bpy.data.objects.new(name, data)
    obj.matrix_world = Matrix(placement.matrix.tolist())
    gl = obj.legacy_gl_light
    gl.is_light = True
    gl.index = index
    gl.enabled = light.enabled
    gl.ambient, gl.diffuse, gl.specular = light.ambient, light.diffuse, light.specular
    gl.positional = placement.positional
    gl.spot_direction = tuple(placement.spot_local)
    gl.spot_exponent = light.spot_exponent
    gl.spot_cutoff = light.spot_cutoff
    gl.constant_attenuation = light.constant_attenuation
    gl.linear_attenuation = light.linear_attenuation
    gl.quadratic_attenuation = light.quadratic_attenuation
    gl.imported = True  # last: from now on an edit redraws the Blender light; this one draws it
    _hide_from_the_camera(obj)
    return obj
