"""The Blender camera object, made from the planned settings (``addon/scene/camera_plan.py``).

The object's matrix is GL's eye → world transform, moved back along its -Z by the
settings' eye offset, which it keeps in the ``EYE_OFFSET_PROPERTY`` custom property.
"""
from __future__ import annotations

import numpy as np

from ..addon.blender_contract import EYE_OFFSET_PROPERTY
from ..addon.scene.camera_plan import camera_settings


def build_camera(name: str, projection: np.ndarray, view: np.ndarray,
                 viewport: tuple[int, int, int, int], window_size: tuple[int, int],
                 clip_range: tuple[float, float] | None = None):
    """A camera object (not linked to any collection) and the settings it was given."""
    import bpy
    from mathutils import Matrix

    settings = camera_settings(projection, viewport, window_size, clip_range)
    camera = bpy.data.cameras.new(name)
    camera.sensor_fit = "HORIZONTAL"
    if settings.perspective:
        camera.type = "PERSP"
        camera.lens_unit = "MILLIMETERS"
        camera.sensor_width = 36.0
        camera.lens = 36.0 * settings.lens_over_sensor
    else:
        camera.type = "ORTHO"
        camera.ortho_scale = settings.ortho_scale
    camera.shift_x = settings.shift_x
    camera.shift_y = settings.shift_y
    camera.clip_start = settings.clip_start
    camera.clip_end = settings.clip_end
    obj = bpy.data.objects.new(name, camera)
    eye_to_world = np.linalg.inv(np.asarray(view, dtype=np.float64))
    standoff = np.eye(4)
    standoff[2, 3] = settings.eye_offset
    obj.matrix_world = Matrix((eye_to_world @ standoff).tolist())
    obj[EYE_OFFSET_PROPERTY] = settings.eye_offset
    return obj, settings
