"""glutSolidTeapot / glutWireTeapot (and freeglut's teacup and teaspoon) as freeglut 3.4
tessellates them.

Each Bezier patch (teapot_data; the teapot's 32 after turning and mirroring) is
evaluated on an n × n grid (8 for the solid shapes, 10 for the wire ones) in
float32, in freeglut's order of operations; the normal is the normalised cross
product of the two partial derivatives.  A solid shape is one GL_TRIANGLES draw of
two triangles per grid square; a wire one is line strips along both grid directions.

freeglut computes the normals once, on the first call, from the control points
scaled by that call's size, and only recomputes the vertices when the size
changes; normals of a later call with another size therefore carry the first
size's rounding.  That history is kept per GL context: ``gl.shape_context`` where
``gl`` has one (a per-call wrapper names the lasting context so), else ``gl`` itself.
"""
from __future__ import annotations

import functools
import weakref
from dataclasses import dataclass

import numpy as np

from ....gl.enums import GL_LINE_STRIP, GL_TRIANGLES
from .drawing import Drawing, DrawingBuilder, cached_drawing, float32, fl
from . import teapot_data

SOLID_SUBDIVISIONS = 8
WIRE_SUBDIVISIONS = 10
ROTATED_PATCHES = 6     # with turning: the first six patches go into all four quadrants
LID_TOP_PATCH, BOTTOM_PATCH = 3, 5   # the teapot's patches whose first grid row has no usable derivative


@dataclass(frozen=True)
class TeaSetPiece:
    name: str
    patches: tuple
    control_points: tuple
    z_offset: float          # centres the piece on the origin
    size_divisor: float      # freeglut draws the cup and spoon at size / 2.5
    turned: bool             # first six patches turned into four quadrants, the rest mirrored
    fixed_normals: bool      # the teapot's lid top and bottom centre get set normals


PIECES = {
    "teapot": TeaSetPiece("teapot", teapot_data.TEAPOT_PATCHES, teapot_data.TEAPOT_CONTROL_POINTS,
                          1.575, 1.0, True, True),
    "teacup": TeaSetPiece("teacup", teapot_data.TEACUP_PATCHES, teapot_data.TEACUP_CONTROL_POINTS,
                          1.5121, 2.5, True, False),
    "teaspoon": TeaSetPiece("teaspoon", teapot_data.TEASPOON_PATCHES, teapot_data.TEASPOON_CONTROL_POINTS,
                            -0.0315, 2.5, False, False),
}


@functools.lru_cache(maxsize=None)
def bernstein(subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """(n, 4) cubic Bernstein values and derivatives at s / (n - 1), in float32."""
    values = np.zeros((subdivisions, 4), np.float32)
    derivatives = np.zeros((subdivisions, 4), np.float32)
    three, six = float32(3), float32(6)
    for s in range(subdivisions):
        x = float32(s) / float32(subdivisions - 1)
        inv = float32(1) - x
        inv2, x2 = inv * inv, x * x
        values[s] = (inv * inv2, (three * x) * inv2, (three * x2) * inv, x * x2)
        derivatives[s] = (float32(-3) * inv2, three * inv2 - (six * x) * inv,
                          (six * x) * inv - three * x2, three * x2)
    return values, derivatives


def control_points(piece: TeaSetPiece, patch: int, scale: np.float32) -> np.ndarray:
    """(4, 4, 3) float32 control points of one input patch, turned y-up and scaled."""
    data = np.asarray(piece.control_points, np.float32)[list(piece.patches[patch])].reshape(4, 4, 3)
    half = float32(2)
    points = np.empty((4, 4, 3), np.float32)
    points[..., 0] = data[..., 0] * scale / half
    points[..., 1] = (data[..., 2] - float32(piece.z_offset)) * scale / half
    points[..., 2] = -data[..., 1] * scale / half
    return points


def evaluate_patch(points: np.ndarray, subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """Grid positions and unit normals, (n, n, 3) each, indexed [u, v]."""
    b0, b1 = bernstein(subdivisions)
    n = subdivisions
    position = np.zeros((n, n, 3), np.float32)
    tangent_u = np.zeros((n, n, 3), np.float32)
    tangent_v = np.zeros((n, n, 3), np.float32)
    for i in range(4):
        along_v = np.zeros((n, 3), np.float32)        # sum_j b0[v][j] * cp[i][j], per v
        along_v_derivative = np.zeros((n, 3), np.float32)
        for j in range(4):
            along_v = along_v + b0[:, j, None] * points[i, j][None, :]
            along_v_derivative = along_v_derivative + b1[:, j, None] * points[i, j][None, :]
        position = position + b0[:, i, None, None] * along_v[None, :, :]
        tangent_u = tangent_u + b0[:, i, None, None] * along_v_derivative[None, :, :]
        tangent_v = tangent_v + b1[:, i, None, None] * along_v[None, :, :]
    t1, t2 = tangent_u, tangent_v
    normal = np.empty((n, n, 3), np.float32)
    normal[..., 0] = t1[..., 1] * t2[..., 2] - t1[..., 2] * t2[..., 1]
    normal[..., 1] = t1[..., 2] * t2[..., 0] - t1[..., 0] * t2[..., 2]
    normal[..., 2] = t1[..., 0] * t2[..., 1] - t1[..., 1] * t2[..., 0]
    squared = normal[..., 0] * normal[..., 0] + normal[..., 1] * normal[..., 1] + normal[..., 2] * normal[..., 2]
    length = np.sqrt(squared.astype(np.float64)).astype(np.float32)   # C's double sqrt
    with np.errstate(divide="ignore", invalid="ignore"):
        normal = normal / length[..., None]
    return position, normal


def _copies(piece: TeaSetPiece, values: np.ndarray, patch: int) -> list[np.ndarray]:
    """The patch and its copies: three quarter turns about y, or a mirror in z (rows
    reversed, which keeps the winding); none for a piece that is not turned."""
    x, y, z = values[..., 0], values[..., 1], values[..., 2]
    if not piece.turned:
        return [values]
    if patch < ROTATED_PATCHES:
        return [values, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)]
    mirrored = np.stack([x, y, -z], -1)[::-1]
    return [values, mirrored]


def grids(piece: TeaSetPiece, scale: float, normal_scale: float,
          subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """All patches' grids, (patches * n * n, 3) positions and normals, in freeglut's
    order; normals as computed at ``normal_scale`` (freeglut's first call)."""
    positions, normals = [], []
    for patch in range(len(piece.patches)):
        position, normal = evaluate_patch(control_points(piece, patch, float32(scale)), subdivisions)
        if normal_scale != scale:
            normal = evaluate_patch(control_points(piece, patch, float32(normal_scale)), subdivisions)[1]
        if piece.fixed_normals and patch in (LID_TOP_PATCH, BOTTOM_PATCH):
            normal = normal.copy()
            normal[0] = (0.0, 1.0 if patch == LID_TOP_PATCH else -1.0, 0.0)
        positions += [p.reshape(-1, 3) for p in _copies(piece, position, patch)]
        normals += [n.reshape(-1, 3) for n in _copies(piece, normal, patch)]
    return np.concatenate(positions), np.concatenate(normals)


def patch_count(piece: TeaSetPiece) -> int:
    if not piece.turned:
        return len(piece.patches)
    return sum(4 if p < ROTATED_PATCHES else 2 for p in range(len(piece.patches)))


def solid_indices(patches: int, n: int) -> list[int]:
    indices = []
    for patch in range(patches):
        first = n * n * patch
        for r in range(n - 1):
            for c in range(n - 1):
                upper = first + r * n + c
                lower = upper + n
                indices += [upper, lower, lower + 1, upper, lower + 1, upper + 1]
    return indices


def wire_strips(patch_total: int, n: int) -> list[list[int]]:
    patches = range(patch_total)
    strips = [[n * n * p + r * n + c for r in range(n)] for p in patches for c in range(n)]
    strips += [[n * n * p + r * n + c for c in range(n)] for p in patches for r in range(n)]
    return strips


@cached_drawing
def _drawing(name: str, scale: float, normal_scale: float, wire: bool) -> Drawing:
    piece = PIECES[name]
    n = WIRE_SUBDIVISIONS if wire else SOLID_SUBDIVISIONS
    positions, normals = grids(piece, scale, normal_scale, n)
    builder = DrawingBuilder()
    if wire:
        strips = wire_strips(patch_count(piece), n)
        builder.indexed(positions, normals, [(GL_LINE_STRIP, strip) for strip in strips])
    else:
        builder.indexed(positions, normals, [(GL_TRIANGLES, solid_indices(patch_count(piece), n))])
    return builder.drawing(from_arrays=True)


# Each context's first size per piece, solid and wire (see the module docstring).
_first_sizes: "weakref.WeakKeyDictionary[object, dict[tuple, float]]" = weakref.WeakKeyDictionary()


def _normal_scale(gl, name: str, scale: float, wire: bool) -> float:
    try:
        sizes = _first_sizes.setdefault(getattr(gl, "shape_context", gl), {})
    except TypeError:   # a context that cannot be weakly referenced keeps no history
        return scale
    return sizes.setdefault((name, wire), scale)


def _draw(gl, name: str, size, wire: bool) -> None:
    piece = PIECES[name]
    # (the float division, computed in double and rounded: the same float, and no numpy
    # warning where a huge size is already inf)
    scale = fl(size) if piece.size_divisor == 1.0 else fl(fl(size) / fl(piece.size_divisor))
    _drawing(name, scale, _normal_scale(gl, name, scale, wire), wire).replay(gl)


def _piece_drawer(name: str, wire: bool):
    """The shape function (``draw(gl, size)``) of one piece of the tea set, in one style."""
    def draw(gl, size) -> None:
        _draw(gl, name, size, wire)
    draw.__name__ = f"{'wire' if wire else 'solid'}_{name}"
    return draw


solid_teapot, wire_teapot = _piece_drawer("teapot", False), _piece_drawer("teapot", True)
solid_teacup, wire_teacup = _piece_drawer("teacup", False), _piece_drawer("teacup", True)
solid_teaspoon, wire_teaspoon = _piece_drawer("teaspoon", False), _piece_drawer("teaspoon", True)
