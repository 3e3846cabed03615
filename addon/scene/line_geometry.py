"""Points and lines as Blender can render them: thin quads covering GL's fragments.

A renderer samples surfaces, so each one-pixel-wide GL line becomes a quad one
pixel across its minor axis (x-major lines: ±0.5 pixel in y), which covers the
pixel centres GL's diamond-exit rule picks; a size-1 point becomes a one-pixel
square around it. The quads are built in window coordinates and taken back to
world space at each end's depth, so the depth test against the surfaces holds.
Each quad winds as GL's front faces do (glFrontFace): GL lights points and lines with the
front material. Colours are lit (or not) as GL does for points and lines; flat shading gives a
segment its second vertex's colour (GL's provoking vertex for lines); a fogged one carries its
ends' fog coordinates, interpolated per fragment whatever the shade model. User clip planes
cut segments to their inside part (a new end's colour interpolated, as GL does) and drop
points outside (clipping.py).
"""
from __future__ import annotations

import numpy as np

from ..gl.enums import GL_CW, GL_FLAT, GL_POINTS
from ..gl.state import Primitive
from ..lighting.equation import eye_normals, eye_positions, shade_primitive
from ..lighting.fog import fog_coordinates
from .camera_plan import renderable_projection
from .clipping import clip_segments, lerp, planes_in_force, points_kept
from .corner_data import CornerData, unproject, with_secondary
from .description import SceneDescription
from .triangulate import line_segments
from .window import window_coordinates


def _quad_triangles(corners: np.ndarray) -> np.ndarray:
    """(Q, 4, k) quad corners in order around → (2Q·3, k) triangle corners."""
    return corners[:, [0, 1, 2, 0, 2, 3]].reshape(-1, corners.shape[2])


def line_and_point_corners(primitive: Primitive, description: SceneDescription, depth: float | None = None,
                           smooth: bool = False) -> tuple[np.ndarray, np.ndarray] | None:
    """World positions (C, 3) and colours (C, 4) of the triangles standing for a point or
    line primitive; None when it draws nothing. ``depth``: a window depth replacing GL's
    (drawing order without the depth test, see draw_order). ``smooth``: ignore flat shading."""
    quads = _quads(primitive, description, depth, smooth)
    if quads is None:
        return None
    world, origin, t = quads
    lit = shade_primitive(primitive)
    colours = with_secondary(lit.front, lit.front_secondary)
    return world, lerp(colours, origin, t)


def line_and_point_fog_coordinates(primitive: Primitive, description: SceneDescription,
                                   depth: float | None = None) -> np.ndarray | None:
    """(C,) the fog coordinate at each corner of the primitive's quads (same corners as
    ``line_and_point_corners``): |z_eye| of the ends, interpolated along the segment as GL
    interpolates it per fragment (also under flat shading), a point's own; None when it draws nothing."""
    quads = _quads(primitive, description, depth, smooth=True)
    if quads is None:
        return None
    _, origin, t = quads
    return lerp(fog_coordinates(eye_positions(primitive.modelview, primitive.positions)), origin, t)


def line_and_point_inverse_w(primitive: Primitive, description: SceneDescription,
                             depth: float | None = None) -> np.ndarray | None:
    """(C,) 1 / clip w at each corner of the primitive's quads where ``depth`` flattens it (see
    corner_data.interpolation_weights: Blender then interpolates linearly on screen, GL over
    1 / clip w), None where Blender's own interpolation is GL's or it draws nothing."""
    if depth is None:
        return None
    quads = _quads(primitive, description, depth, smooth=True)
    if quads is None:
        return None
    _, origin, t = quads
    eye = eye_positions(primitive.modelview, primitive.positions)
    clip_w = eye @ np.asarray(primitive.projection, dtype=np.float64)[3]
    return 1.0 / lerp(clip_w[:, None], origin, t)[:, 0]


def per_fragment_line_corners(primitive: Primitive, description: SceneDescription, depth: float | None = None
                              ) -> CornerData | None:
    """A lit line primitive as corner data for Phong mode: every corner carries its end's
    lighting position, normal and colour, interpolated along the line like a per-fragment
    program's varyings (the shade model is ignored, as Phong mode defines)."""
    if primitive.mode == GL_POINTS or not primitive.setups[primitive.setup_index[0]].lighting:
        return None
    quads = _quads(primitive, description, depth, smooth=True)
    if quads is None:
        return None
    world, origin, t = quads
    eye = eye_positions(primitive.modelview, primitive.positions)
    normals = np.empty((len(eye), 3))
    for index, setup in enumerate(primitive.setups):
        rows = primitive.setup_index == index
        normals[rows] = eye_normals(setup, primitive.modelview, primitive.normals[rows])
    to_world = description.eye_to_world
    lit_positions = (np.c_[eye[:, :3], np.ones(len(eye))] @ to_world.T)[:, :3]  # x, y, z undivided by w
    lit = shade_primitive(primitive)
    colours = with_secondary(lit.front, lit.front_secondary)
    return CornerData(positions=world, lit_positions=lerp(lit_positions, origin, t),
                      normals=lerp(normals @ to_world[:3, :3].T, origin, t),
                      colors=lerp(np.asarray(primitive.colors, dtype=np.float64), origin, t),
                      lit=lerp(colours, origin, t), lit_back=None, triangle_count=len(world) // 3,
                      inverse_w=line_and_point_inverse_w(primitive, description, depth),
                      fog_coordinates=None if primitive.fog is None
                      else line_and_point_fog_coordinates(primitive, description, depth))


def _wound_as_front(quads: np.ndarray, origin: np.ndarray, t: np.ndarray, front_face: int
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The (Q, 4, 3) window quads (and what their corners carry) in the winding GL calls front
    under ``front_face``. GL has no facing for points and lines: Mesa lights them with the front
    material, normal as given, also under two-sided lighting, and its per-fragment programs see
    them front-facing; a material that reads Blender's facing (Phong mode) then sees the front
    too, whichever way the line runs across the window."""
    x, y = quads[:, :, 0], quads[:, :, 1]
    twice_area = (x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y).sum(axis=1)
    wrong = twice_area < 0 if front_face != GL_CW else twice_area > 0
    reverse = [0, 3, 2, 1]  # walked the other way round from the same corner: the same diagonal, 0-2
    quads, origin, t = quads.copy(), origin.copy(), t.copy()
    quads[wrong] = quads[wrong][:, reverse]
    origin[wrong] = origin[wrong][:, reverse]
    t[wrong] = t[wrong][:, reverse]
    return quads, origin, t


def _quads(primitive: Primitive, description: SceneDescription, depth: float | None, smooth: bool = False
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(C, 3) world positions of the triangles covering the primitive's fragments, and what
    each corner carries: the values at origin[:, 0] + t (origin[:, 1] - origin[:, 0]) of the
    primitive's vertices ((C, 2) and (C,); its own end, or where a user clip plane cut the
    segment); None when it draws nothing. ``smooth``: ignore flat shading (each corner its own
    end; flat, every corner the segment's provoking vertex, GL's second, even where a clip
    plane cut it away)."""
    count = primitive.positions.shape[0]
    projection = np.asarray(primitive.projection, dtype=np.float64)
    eye = eye_positions(primitive.modelview, primitive.positions)
    planes = planes_in_force(primitive, eye, description.mixes_depth_test)
    if primitive.mode == GL_POINTS:
        kept = np.flatnonzero(np.ones(count, dtype=bool) if planes is None else points_kept(eye, planes))
        if len(kept) == 0:
            return None
        ends_eye = eye[kept][:, None, :]                       # (P, 1, 4)
        origin = np.repeat(np.stack([kept, kept], axis=1)[:, None, :], 4, axis=1)
        t = np.zeros((len(kept), 4))
    else:
        pairs = line_segments(primitive.mode, count)
        if len(pairs) and planes is not None:
            cut = clip_segments(eye, pairs, planes)
            pairs, t0, t1 = cut.pairs, cut.t0, cut.t1
        else:
            t0 = t1 = np.zeros(len(pairs))
        if len(pairs) == 0:
            return None
        ends_eye = np.stack([lerp(eye, pairs, t0), lerp(eye, pairs[:, ::-1], t1)], axis=1)  # (S, 2, 4)
        if primitive.shade_model == GL_FLAT and not smooth:
            origin = np.repeat(np.stack([pairs[:, 1], pairs[:, 1]], axis=1)[:, None, :], 4, axis=1)
            t = np.zeros((len(pairs), 4))
        else:
            start, end = pairs, pairs[:, ::-1]
            origin = np.stack([start, end, end, start], axis=1)
            t = np.stack([t0, t1, t1, t0], axis=1)
    flat_eye = ends_eye.reshape(-1, 4)
    if (flat_eye @ projection.T)[:, 3].min(initial=1.0) <= 0:
        return None  # crosses the eye plane: GL would clip it; not modelled
    window = window_coordinates(flat_eye, projection, description.viewport).reshape(ends_eye.shape[:2] + (3,))
    if primitive.mode == GL_POINTS:
        offsets = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
        quads = np.repeat(window, 4, axis=1)
        quads[:, :, :2] += offsets
    else:
        start, end = window[:, 0], window[:, 1]
        x_major = np.abs(end[:, 0] - start[:, 0]) >= np.abs(end[:, 1] - start[:, 1])
        across = np.where(x_major[:, None], [[0.0, 0.5]], [[0.5, 0.0]])
        quads = np.stack([start, end, end, start], axis=1)
        quads[:, 0, :2] -= across
        quads[:, 1, :2] -= across
        quads[:, 2, :2] += across
        quads[:, 3, :2] += across
    quads, origin, t = _wound_as_front(quads, origin, t, primitive.front_face)
    flat_window = quads.reshape(-1, 3)
    if depth is not None:
        flat_window[:, 2] = depth
    # Back through the camera's projection: an overlay drawn under another one lands where GL put it.
    eye_corners = unproject(flat_window, renderable_projection(description.projection), description.viewport)
    world = (np.c_[eye_corners, np.ones(len(eye_corners))] @ description.eye_to_world.T)[:, :3]
    return (_quad_triangles(world.reshape(-1, 4, 3)), _quad_triangles(origin),
            _quad_triangles(t[:, :, None])[:, 0])
