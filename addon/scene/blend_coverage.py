"""Which window pixels a filled primitive covers: what decides whether Blender can blend it as
GL does (``gl_blend``).

GL blends each fragment into the frame in drawing order; Blender composites what a ray (Cycles)
or a sorted blended pass (EEVEE) sees. The two agree where at most one blended fragment lands
on a pixel, over what was drawn opaque before it, so the importer needs each blended
primitive's pixels: the pixel centres inside its triangles as GL splits them (window
coordinates snapped to llvmpipe's 1/256-pixel grid, a half-open rule on edges so that
triangles sharing an edge do not both count its pixels), culled faces left out. The test is
conservative: user clip planes are ignored (a cut triangle covers fewer pixels), and a
primitive with a vertex on or behind the eye plane counts as covering the whole viewport.
"""
from __future__ import annotations

import numpy as np

from ..gl.enums import GL_BACK, GL_CW, GL_FRONT, GL_FRONT_AND_BACK
from ..lighting.equation import eye_positions
from .triangulate import rasterised_triangles

SUBPIXEL_STEPS = 256


def coverage(primitive, viewport: tuple[int, int, int, int], window_size: tuple[int, int]) -> np.ndarray:
    """(height, width) int32: how many of the primitive's triangles cover each pixel centre."""
    width, height = window_size
    counts = np.zeros((height, width), dtype=np.int32)
    triangles, _ = rasterised_triangles(primitive.mode, primitive.positions.shape[0])
    if len(triangles) == 0:
        return counts
    drawn = drawn_window_triangles(primitive.positions, primitive.modelview, primitive.projection,
                                   primitive.front_face, primitive.cull_face, triangles, viewport)
    if drawn is None:
        counts[:, :] = 1
        return counts
    window, drawn_triangles = drawn
    _, x, y = covered_pixels(window, triangles[drawn_triangles], window_size, viewport)
    np.add.at(counts, (y, x), 1)
    return counts


def drawn_window_triangles(positions, modelview, projection, front_face: int, cull_face: int | None,
                           triangles: np.ndarray, viewport: tuple[int, int, int, int],
                           with_depth: bool = False) -> tuple[np.ndarray, np.ndarray] | None:
    """The triangles GL rasterises (culled and zero-area ones left out) of object-space
    ``positions`` (N, 4): the window coordinates of the N vertices on llvmpipe's subpixel grid,
    (N, 2), and which of ``triangles`` are drawn (indices into it, in their order). With
    ``with_depth`` the coordinates are (N, 3), the window depth (in [0, 1]) third, and
    triangles with a vertex on or behind the eye plane are left out; without it, None where
    any vertex is."""
    clip = eye_positions(np.asarray(projection, dtype=np.float64) @ modelview, positions)
    in_front = clip[:, 3] > 0.0
    drawn = np.arange(len(triangles))
    if not in_front.all():
        if not with_depth:
            return None
        drawn = np.nonzero(in_front[triangles].all(axis=1))[0]
        clip = np.where(in_front[:, None], clip, 1.0)
    vx, vy, vw, vh = viewport
    ndc = clip[:, :3] / clip[:, 3:4]
    window = np.empty((len(ndc), 3 if with_depth else 2))
    window[:, 0] = (ndc[:, 0] + 1.0) * vw / 2.0 + vx
    window[:, 1] = (ndc[:, 1] + 1.0) * vh / 2.0 + vy
    window[:, :2] = np.round(window[:, :2] * SUBPIXEL_STEPS) / SUBPIXEL_STEPS
    if with_depth:
        window[:, 2] = (ndc[:, 2] + 1.0) / 2.0
    area = signed_areas(window, triangles[drawn])
    front = (area > 0) != (front_face == GL_CW)
    if cull_face is None:
        keep = area != 0.0
    else:
        culled = {GL_FRONT_AND_BACK: np.ones(len(area), dtype=bool), GL_BACK: ~front, GL_FRONT: front}[cull_face]
        keep = (area != 0.0) & ~culled
    return window, (drawn if keep.all() else drawn[keep])


def signed_areas(window: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(T,) twice each triangle's signed window area (positive: counter-clockwise, y up)."""
    a, b, c = window[triangles[:, 0], :2], window[triangles[:, 1], :2], window[triangles[:, 2], :2]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])


def covered_pixels(window: np.ndarray, triangles: np.ndarray, window_size: tuple[int, int],
                   viewport: tuple[int, int, int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pixel centres inside the (T, 3) ``triangles`` of ``window`` coordinates, within the
    viewport and the window: (triangle index, x, y), one entry per covered pixel."""
    width, height = window_size
    vx, vy, vw, vh = viewport
    x0, y0 = max(vx, 0), max(vy, 0)          # fragments outside the viewport are clipped
    x1, y1 = min(vx + vw, width), min(vy + vh, height)
    clockwise = signed_areas(window, triangles) < 0
    corners = window[np.where(clockwise[:, None], triangles[:, [0, 2, 1]], triangles)][:, :, :2]
    low = np.floor(corners.min(axis=1)).astype(np.int64)
    high = np.ceil(corners.max(axis=1)).astype(np.int64)
    low = np.maximum(low, (x0, y0))
    high = np.minimum(high, (x1, y1))
    size = high - low
    visible = np.nonzero((size > 0).all(axis=1))[0]
    small = (size[visible] <= _BATCHED_SIZE).all(axis=1)
    found = [_inside(corners[visible[small]], low[visible[small]], visible[small], (x1, y1))]
    for triangle in visible[~small]:
        found.append(_inside(corners[triangle][None], low[triangle][None], np.array([triangle]), (x1, y1),
                             size[triangle]))
    index, x, y = (np.concatenate(parts) for parts in zip(*found))
    return index, x, y


# For a counter-clockwise triangle (y up), pixel centres exactly on an edge belong to it where the
# edge is a left edge (going down) or a bottom one (horizontal, going right): half-open edges.
_BATCHED_SIZE = 24  # triangles whose box fits in this many pixels square are rasterised together


def _inside(corners: np.ndarray, low: np.ndarray, names: np.ndarray, limit: tuple[int, int],
            extent=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pixel centres inside (N, 3, 2) counter-clockwise triangles, each tested over a box of
    ``extent`` (default _BATCHED_SIZE) pixels from its ``low`` corner, below ``limit`` (x, y):
    (the triangle's name from ``names``, x, y)."""
    if len(corners) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    w, h = (extent if extent is not None else (_BATCHED_SIZE, _BATCHED_SIZE))
    px = low[:, 0, None, None] + np.arange(w)[None, None, :] + 0.5   # (N, 1, w)
    py = low[:, 1, None, None] + np.arange(h)[None, :, None] + 0.5   # (N, h, 1)
    inside = np.ones((len(corners), h, w), dtype=bool)
    for first, second in ((0, 1), (1, 2), (2, 0)):
        p, q = corners[:, first], corners[:, second]
        e = ((q[:, 0] - p[:, 0])[:, None, None] * (py - p[:, 1, None, None])
             - (q[:, 1] - p[:, 1])[:, None, None] * (px - p[:, 0, None, None]))
        owns = (q[:, 1] < p[:, 1]) | ((q[:, 1] == p[:, 1]) & (q[:, 0] > p[:, 0]))
        inside &= (e > 0) | ((e == 0) & owns[:, None, None])
    index, row, column = np.nonzero(inside)
    x, y = low[index, 0] + column, low[index, 1] + row
    kept = (x < limit[0]) & (y < limit[1])
    return names[index[kept]], x[kept], y[kept]
