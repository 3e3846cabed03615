"""Where a GL light's Blender light object stands in the world, and what kind it is, planned without bpy.

GL keeps light positions and spot directions in eye space; the light object holds them in
the world, oriented as Blender draws its lights (a Sun and a Spot shine along local −Z):

* directional (w = 0): a ``SUN`` whose local +Z points towards the light (view⁻¹ applied to
  GL's direction), so it shines along −Z; it stands at a fixed distance for drawing only.
* positional, no cone (cutoff 180): a ``POINT`` at view⁻¹ · position / w, unrotated, so the
  drivers read its location and its (identity) axes exactly.
* positional with a cone: a ``SPOT`` there, turned so that its −Z is GL's spot direction.

The spot direction is kept in the object's local axes (so it turns with the object); for a
Spot it is ≈ (0, 0, −|d|), for a Sun it keeps whatever GL holds. The scene builder places the
objects so, and the node groups' input table (``nodes/group_inputs.py``) reads the same plan.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..gl.state import LightSource

_DIRECTIONAL_DISTANCE = 5.0  # where a directional light's Sun is drawn (it has no position)
SUN, POINT, SPOT = "SUN", "POINT", "SPOT"  # Blender's light types (bpy.types.Light.type)


@dataclass(frozen=True)
class LightPlacement:
    matrix: np.ndarray          # (4, 4) world matrix of the light object
    positional: bool
    blender_type: str           # SUN, POINT or SPOT
    spot_local: np.ndarray      # GL's spot direction in the object's local axes


def _rotation_with_z(direction: np.ndarray) -> np.ndarray:
    """A rotation whose third column is the unit ``direction``."""
    z = direction / np.linalg.norm(direction)
    helper = np.array((1.0, 0.0, 0.0)) if abs(z[0]) < 0.9 else np.array((0.0, 1.0, 0.0))
    x = _cross(helper, z)
    x /= np.linalg.norm(x)
    return np.stack([x, _cross(z, x), z], axis=1)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """np.cross's value for two 3-vectors, without its overhead (lit once per random state)."""
    return np.array((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]))


def blender_light_type(positional: bool, spot_cutoff: float) -> str:
    """The Blender light drawn for a GL light: GL's cone applies to positional lights only."""
    if not positional:
        return SUN
    return POINT if spot_cutoff == 180.0 else SPOT


def light_placement(light: LightSource, eye_to_world: np.ndarray) -> LightPlacement:
    """The world matrix, kind and local spot direction of the light object for ``light``."""
    position = np.asarray(light.position, dtype=np.float64)
    rotation = eye_to_world[:3, :3]
    spot_world = rotation @ np.asarray(light.spot_direction, dtype=np.float64)
    matrix = np.eye(4)
    positional = bool(position[3] != 0.0)
    kind = blender_light_type(positional, float(light.spot_cutoff))
    if positional:
        matrix[:3, 3] = (eye_to_world @ position)[:3] / position[3]
        if kind == SPOT and np.linalg.norm(spot_world) > 0.0:
            matrix[:3, :3] = _rotation_with_z(-spot_world)
    else:
        direction = rotation @ position[:3]
        if np.linalg.norm(direction) == 0.0:
            direction = rotation @ np.array((0.0, 0.0, 1.0))  # GL lights nothing from (0,0,0,0); any axis
        matrix[:3, :3] = _rotation_with_z(direction)
        matrix[:3, 3] = matrix[:3, 2] * _DIRECTIONAL_DISTANCE
    return LightPlacement(matrix, positional, kind, matrix[:3, :3].T @ spot_world)


def spot_size(spot_cutoff: float) -> float:
    """Blender's cone angle (radians) drawn for GL's cutoff (degrees): 2 · cutoff, clamped to
    Blender's range [1°, 180°] (GL's 0° cone, which lights only its axis, is drawn as 1°)."""
    return float(np.radians(min(max(2.0 * spot_cutoff, 1.0), 180.0)))
