"""4×4 transforms as GL builds them, stored the way Mesa stores them: in float32.

Matrices are numpy arrays indexed ``[row, column]`` so that ``eye = M @ obj``;
GL's column-major 16-float arrays convert with :func:`from_gl_array`."""
from __future__ import annotations

import math

import numpy as np


def to_float32(matrix: np.ndarray) -> np.ndarray:
    """Rounds to float32 (what GL keeps) but returns float64 for further maths."""
    with np.errstate(over="ignore"):   # beyond float32's range GL keeps ±inf, as this does
        return np.asarray(matrix, dtype=np.float32).astype(np.float64)


def identity() -> np.ndarray:
    return np.eye(4)


def from_gl_array(values) -> np.ndarray:
    """A column-major GL matrix (glLoadMatrix/glMultMatrix order) as [row, column]."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T.copy()


def translation(x: float, y: float, z: float) -> np.ndarray:
    matrix = np.eye(4)
    matrix[:3, 3] = (x, y, z)
    return matrix


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


def rotation(angle_degrees: float, x: float, y: float, z: float) -> np.ndarray:
    """glRotate: a right-handed turn about (x, y, z); a zero axis leaves identity, as in Mesa."""
    length = math.sqrt(x * x + y * y + z * z)
    if length == 0.0 or not math.isfinite(length):
        return np.eye(4)
    x, y, z = x / length, y / length, z / length
    radians = math.radians(angle_degrees)
    c, s = math.cos(radians), math.sin(radians)
    one_c = 1.0 - c
    matrix = np.eye(4)
    matrix[:3, :3] = [
        [x * x * one_c + c, x * y * one_c - z * s, x * z * one_c + y * s],
        [y * x * one_c + z * s, y * y * one_c + c, y * z * one_c - x * s],
        [x * z * one_c - y * s, y * z * one_c + x * s, z * z * one_c + c],
    ]
    return matrix


def ortho(left, right, bottom, top, near, far) -> np.ndarray | None:
    """glOrtho; None where GL raises GL_INVALID_VALUE (a zero-sized volume)."""
    if left == right or bottom == top or near == far:
        return None
    matrix = np.eye(4)
    matrix[0, 0] = 2.0 / (right - left)
    matrix[1, 1] = 2.0 / (top - bottom)
    matrix[2, 2] = -2.0 / (far - near)
    matrix[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                     -(far + near) / (far - near))
    return matrix


def frustum(left, right, bottom, top, near, far) -> np.ndarray | None:
    """glFrustum; None where GL raises GL_INVALID_VALUE."""
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        return None
    matrix = np.zeros((4, 4))
    matrix[0, 0] = 2.0 * near / (right - left)
    matrix[1, 1] = 2.0 * near / (top - bottom)
    matrix[0, 2] = (right + left) / (right - left)
    matrix[1, 2] = (top + bottom) / (top - bottom)
    matrix[2, 2] = -(far + near) / (far - near)
    matrix[2, 3] = -2.0 * far * near / (far - near)
    matrix[3, 2] = -1.0
    return matrix


def perspective(fovy_degrees, aspect, near, far) -> np.ndarray | None:
    """gluPerspective (GLU returns without change on a degenerate volume: None here)."""
    radians = math.radians(fovy_degrees / 2.0)
    sine = math.sin(radians)
    if far == near or sine == 0.0 or aspect == 0.0:
        return None
    cotangent = math.cos(radians) / sine
    matrix = np.zeros((4, 4))
    matrix[0, 0] = cotangent / aspect
    matrix[1, 1] = cotangent
    matrix[2, 2] = -(far + near) / (far - near)
    matrix[2, 3] = -2.0 * near * far / (far - near)
    matrix[3, 2] = -1.0
    return matrix


def look_at(eye, center, up) -> np.ndarray:
    """gluLookAt: the viewing transform putting ``eye`` at the origin looking at ``center``.

    Infinite or huge inputs give ±inf and NaN entries, as GLU's float maths does."""
    with np.errstate(over="ignore", invalid="ignore"):
        eye = np.asarray(eye, dtype=np.float64)
        forward = np.asarray(center, dtype=np.float64) - eye
        forward_length = np.linalg.norm(forward)
        if forward_length:
            forward = forward / forward_length
        side = np.cross(forward, np.asarray(up, dtype=np.float64))
        side_length = np.linalg.norm(side)
        if side_length:
            side = side / side_length
        true_up = np.cross(side, forward)
        matrix = np.eye(4)
        matrix[0, :3], matrix[1, :3], matrix[2, :3] = side, true_up, -forward
        return matrix @ translation(*(-eye))


def normal_matrix(modelview: np.ndarray) -> np.ndarray:
    """The inverse transpose of the modelview's upper-left 3×3 (how GL carries normals).

    A singular modelview has no inverse; like Mesa we then fall back to identity."""
    upper = modelview[:3, :3]
    try:
        return np.linalg.inv(upper).T
    except np.linalg.LinAlgError:
        return np.eye(3)


def inverse_or_identity(matrix: np.ndarray) -> np.ndarray:
    """The 4×4 inverse; identity for a singular matrix (Mesa's fallback, so glClipPlane then
    keeps the equation as given)."""
    try:
        with np.errstate(all="ignore"):
            inverse = np.linalg.inv(matrix)
    except np.linalg.LinAlgError:
        return np.eye(4)
    return inverse if np.isfinite(inverse).all() else np.eye(4)


def rescale_factor(modelview: np.ndarray) -> float:
    """GL_RESCALE_NORMAL's factor: 1/|third row of the inverse upper-left 3×3| (GL 1.2, 2.11.3)."""
    inverse = normal_matrix(modelview).T
    length = math.sqrt(float(inverse[2] @ inverse[2]))
    return 1.0 / length if length else 1.0
