"""Where a GL light's empty stands in the world, planned without bpy.

GL keeps light positions and spot directions in eye space; the empty holds them
in the world: a positional light sits at view⁻¹ · position / w, a directional
light's local +Z points towards it (view⁻¹ applied to its direction). The scene
builder places empties so, and the node groups' input table
(``nodes/group_inputs.py``) reads the same placement for a GL setup.
"""
from __future__ import annotations

import numpy as np

from ..gl.state import LightSource

_DIRECTIONAL_DISTANCE = 5.0  # where a directional light's arrow is drawn (it has no position)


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


def light_placement(light: LightSource, eye_to_world: np.ndarray) -> tuple[np.ndarray, bool]:
    """(4, 4) world matrix of the light's empty, and whether the light is positional."""
    position = np.asarray(light.position, dtype=np.float64)
    rotation = eye_to_world[:3, :3]
    matrix = np.eye(4)
    if position[3] != 0.0:
        matrix[:3, 3] = (eye_to_world @ position)[:3] / position[3]
        return matrix, True
    direction = rotation @ position[:3]
    if np.linalg.norm(direction) == 0.0:
        direction = rotation @ np.array((0.0, 0.0, 1.0))  # GL lights nothing from (0,0,0,0); any axis
    matrix[:3, :3] = _rotation_with_z(direction)
    matrix[:3, 3] = matrix[:3, 2] * _DIRECTIONAL_DISTANCE
    return matrix, False
