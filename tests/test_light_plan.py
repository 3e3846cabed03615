"""Where a GL light's Blender light stands and what kind it is (``addon/scene/light_plan.py``),
without bpy: the placement the scene builder and the node groups' input table both read."""
from __future__ import annotations

import math

import numpy as np
import pytest

from legacy_gl.addon.gl import matrices
from legacy_gl.addon.gl.state import LightSource
from legacy_gl.addon.scene.light_plan import POINT, SPOT, SUN, light_placement, spot_size
from legacy_gl.nodes.group_inputs import light_data

# A view turned and moved off the origin, as gluLookAt leaves it: world = view⁻¹ · eye.
VIEW = matrices.look_at((1.0, 2.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
EYE_TO_WORLD = np.linalg.inv(VIEW)
LIGHTS = {
    "directional": LightSource(position=(1.0, 0.8, 1.3, 0.0)),
    "directional with spot values": LightSource(position=(0.0, 1.0, 0.0, 0.0), spot_cutoff=45.0,
                                                spot_direction=(0.3, -1.0, 0.2)),
    "point": LightSource(position=(2.0, -1.0, 3.0, 2.0)),
    "spot": LightSource(position=(0.0, 2.0, 1.0, 1.0), spot_cutoff=30.0, spot_direction=(0.0, -1.0, -0.4)),
    "spot along +Z": LightSource(position=(0.0, 0.0, 1.0, 1.0), spot_cutoff=10.0, spot_direction=(0.0, 0.0, 2.0)),
}
KINDS = {"directional": SUN, "directional with spot values": SUN, "point": POINT, "spot": SPOT, "spot along +Z": SPOT}


def _unit(vector) -> np.ndarray:
    vector = np.asarray(vector, dtype=np.float64)
    return vector / np.linalg.norm(vector)


@pytest.mark.parametrize("name", list(LIGHTS))
def test_the_placement_is_blender_s_drawing_of_gl_s_light(name):
    light = LIGHTS[name]
    placement = light_placement(light, EYE_TO_WORLD)
    matrix, rotation = placement.matrix, placement.matrix[:3, :3]
    assert placement.blender_type == KINDS[name]
    np.testing.assert_allclose(rotation.T @ rotation, np.eye(3), atol=1e-12)  # a rotation: Blender keeps it
    assert np.linalg.det(rotation) == pytest.approx(1.0)
    world_spot = EYE_TO_WORLD[:3, :3] @ np.array(light.spot_direction)
    # What the drivers read, the world matrix times the local spot direction, is GL's direction.
    np.testing.assert_allclose(rotation @ placement.spot_local, world_spot, atol=1e-12)
    if placement.blender_type == SUN:  # +Z towards the light: a Sun shines along -Z
        np.testing.assert_allclose(matrix[:3, 2], _unit(EYE_TO_WORLD[:3, :3] @ np.array(light.position[:3])),
                                   atol=1e-12)
        assert not placement.positional
        return
    assert placement.positional
    np.testing.assert_allclose(matrix[:3, 3], (EYE_TO_WORLD @ np.array(light.position))[:3] / light.position[3],
                               atol=1e-12)
    if placement.blender_type == POINT:  # unrotated: the drivers read its axes exactly
        assert np.array_equal(rotation, np.eye(3))
    else:  # a Spot shines along its -Z: GL's spot direction
        np.testing.assert_allclose(-matrix[:3, 2], _unit(world_spot), atol=1e-12)


def test_the_input_table_reads_the_same_placement():
    """``light_data`` (the numpy backend's stand-in for the light object) is the plan at GL's eye."""
    for light in LIGHTS.values():
        placement = light_placement(light, np.eye(4))
        data = light_data(light)
        assert np.allclose(np.array(data.matrix_world).T, placement.matrix, atol=1e-6)
        assert np.allclose(data.legacy_gl_light.spot_direction, placement.spot_local, atol=1e-6)
        assert data.legacy_gl_light.positional == float(placement.positional)


def test_the_cone_is_twice_the_cutoff_within_blender_s_range():
    assert spot_size(30.0) == pytest.approx(math.radians(60.0))
    assert spot_size(90.0) == pytest.approx(math.pi)
    assert spot_size(0.0) == pytest.approx(math.radians(1.0))  # GL's 0° cone: Blender's least, 1°
