"""The Blender camera that sees what GL's projection and viewport put in the window, planned (no bpy here).

GL's eye space and a Blender camera's local space agree (looking down -Z, +Y up),
so the camera object's matrix is the eye → world transform. The projection gives
the frustum (perspective: a matrix with w' = -z; orthographic: w' = 1), the
viewport says which part of the window it fills; the Blender view plane is
widened so that the whole window maps to the same pixels GL's window does.
``operators/camera.py`` makes the camera object from :func:`camera_settings`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# An orthographic GL volume may start at or behind the eye (glOrtho with near <= 0); a
# Blender camera cannot (its clip start is positive), so it is then moved back until the
# near plane is this far in front of it. Otherwise it sits at GL's eye, as local-viewer
# lighting expects.
_ORTHO_STANDOFF = 1.0
_SMALLEST_CLIP_START = 1e-3


class ProjectionError(ValueError):
    """A projection the camera cannot reproduce (neither perspective nor orthographic)."""


@dataclass
class Frustum:
    """The window's extent at distance 1 (perspective) or in eye units (orthographic)."""
    perspective: bool
    left: float
    right: float
    bottom: float
    top: float
    near: float
    far: float


def frustum_from_projection(projection: np.ndarray) -> Frustum:
    """Reads glFrustum/gluPerspective or glOrtho parameters back from the matrix."""
    p = np.asarray(projection, dtype=np.float64)
    if np.allclose(p[3], (0.0, 0.0, -1.0, 0.0)) and p[0, 1] == p[1, 0] == 0 and p[0, 3] == p[1, 3] == 0:
        near = p[2, 3] / (p[2, 2] - 1.0)
        far = p[2, 3] / (p[2, 2] + 1.0)
        # Extents on the plane at distance 1: x_ndc = (p00·x + p02·z) / -z.
        left, right = (p[0, 2] - 1.0) / p[0, 0], (p[0, 2] + 1.0) / p[0, 0]
        bottom, top = (p[1, 2] - 1.0) / p[1, 1], (p[1, 2] + 1.0) / p[1, 1]
        return Frustum(True, left, right, bottom, top, near, far)
    if np.allclose(p[3], (0.0, 0.0, 0.0, 1.0)) and p[0, 1] == p[1, 0] == p[0, 2] == p[1, 2] == 0:
        left, right = (-1.0 - p[0, 3]) / p[0, 0], (1.0 - p[0, 3]) / p[0, 0]
        bottom, top = (-1.0 - p[1, 3]) / p[1, 1], (1.0 - p[1, 3]) / p[1, 1]
        near, far = (p[2, 3] + 1.0) / p[2, 2], (p[2, 3] - 1.0) / p[2, 2]
        return Frustum(False, left, right, bottom, top, near, far)
    raise ProjectionError("the projection is neither a GL perspective frustum nor an orthographic "
                          f"volume (bottom row {tuple(round(v, 6) for v in p[3])})")


def renderable_projection(projection: np.ndarray) -> np.ndarray:
    """A projection a Blender camera can have that puts every point at GL's window x, y and
    depth order. GL allows an orthographic volume whose near plane lies beyond its far one
    (the identity projection is one: glOrtho(-1, 1, -1, 1, 1, -1)): depth then grows
    towards the viewer. Mirroring z (near, far → -near, -far) keeps x, y and the window
    depth of each point once the geometry is mirrored too; the builder places geometry by
    window coordinates through this projection, so it is."""
    frustum = frustum_from_projection(projection)
    if frustum.near <= frustum.far:
        return np.asarray(projection, dtype=np.float64)
    if frustum.perspective:
        raise ProjectionError(f"a perspective frustum whose far plane ({frustum.far:g}) is nearer than "
                              f"its near plane ({frustum.near:g}) cannot be rendered")
    mirrored = np.array(projection, dtype=np.float64)
    mirrored[2, 2] = -mirrored[2, 2]
    return mirrored


def window_frustum(frustum: Frustum, viewport: tuple[int, int, int, int],
                   window_size: tuple[int, int]) -> Frustum:
    """The frustum widened from the viewport to the whole window (same pixels as GL)."""
    x, y, width, height = viewport
    window_width, window_height = window_size
    per_pixel_x = (frustum.right - frustum.left) / width
    per_pixel_y = (frustum.top - frustum.bottom) / height
    return Frustum(frustum.perspective,
                   frustum.left - x * per_pixel_x, frustum.left + (window_width - x) * per_pixel_x,
                   frustum.bottom - y * per_pixel_y, frustum.bottom + (window_height - y) * per_pixel_y,
                   frustum.near, frustum.far)


@dataclass
class CameraSettings:
    perspective: bool
    lens_over_sensor: float   # perspective: lens / sensor width (sensor fit horizontal)
    ortho_scale: float        # orthographic: the window's width in eye units
    shift_x: float            # in units of the view plane's width (Blender's convention)
    shift_y: float
    clip_start: float
    clip_end: float
    eye_offset: float         # how far behind GL's eye the camera sits (orthographic near < 0)
    pixel_aspect: tuple[float, float]  # Blender's pixel_aspect_x, _y: non-uniform GL scaling


def camera_settings(projection: np.ndarray, viewport: tuple[int, int, int, int],
                    window_size: tuple[int, int], clip_range: tuple[float, float] | None = None) -> CameraSettings:
    """``clip_range``: near and far distances replacing GL's (wider, to hold geometry placed
    by drawing order; see draw_order)."""
    frustum = window_frustum(frustum_from_projection(renderable_projection(projection)), viewport, window_size)
    if clip_range is not None:
        frustum.near, frustum.far = clip_range
    width = frustum.right - frustum.left
    height = frustum.top - frustum.bottom
    window_width, window_height = window_size
    # Blender's view plane has the window's proportions times pixel_aspect_y / pixel_aspect_x.
    stretch = (height / width) * (window_width / window_height)
    pixel_aspect = (1.0, stretch) if stretch >= 1.0 else (1.0 / stretch, 1.0)
    shift_x = (frustum.left + frustum.right) / 2.0 / width
    # Shift is in units of the larger view-plane side once pixel aspect is applied; with
    # sensor fit HORIZONTAL both shifts are in units of the width.
    shift_y = (frustum.bottom + frustum.top) / 2.0 / width
    if frustum.perspective:
        return CameraSettings(True, 1.0 / width, 0.0, shift_x, shift_y, frustum.near, frustum.far,
                              0.0, pixel_aspect)
    eye_offset = 0.0 if frustum.near >= _SMALLEST_CLIP_START else _ORTHO_STANDOFF - frustum.near
    return CameraSettings(False, 0.0, width, shift_x, shift_y, frustum.near + eye_offset,
                          frustum.far + eye_offset, eye_offset, pixel_aspect)
