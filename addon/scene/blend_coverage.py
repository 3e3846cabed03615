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
    count = primitive.positions.shape[0]
    triangles, _ = rasterised_triangles(primitive.mode, count)
    if len(triangles) == 0:
        return counts
    eye = eye_positions(primitive.modelview, np.asarray(primitive.positions, dtype=np.float64))
    clip = eye @ np.asarray(primitive.projection, dtype=np.float64).T
    if np.any(clip[:, 3] <= 0.0):
        counts[:, :] = 1
        return counts
    vx, vy, vw, vh = viewport
    ndc = clip[:, :2] / clip[:, 3:4]
    window = np.stack([(ndc[:, 0] + 1.0) * vw / 2.0 + vx, (ndc[:, 1] + 1.0) * vh / 2.0 + vy], axis=1)
    window = np.round(window * SUBPIXEL_STEPS) / SUBPIXEL_STEPS
    x0, y0 = max(vx, 0), max(vy, 0)          # fragments outside the viewport are clipped
    x1, y1 = min(vx + vw, width), min(vy + vh, height)
    corners = window[triangles]                                   # (T, 3, 2)
    a, b, c = corners[:, 0], corners[:, 1], corners[:, 2]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    front = (area > 0) != (primitive.front_face == GL_CW)
    culled = {None: np.zeros(len(area), dtype=bool), GL_FRONT_AND_BACK: np.ones(len(area), dtype=bool),
              GL_BACK: ~front, GL_FRONT: front}[primitive.cull_face]
    keep = (area != 0.0) & ~culled
    corners = corners[keep]
    flip = area[keep] < 0                                         # make every triangle counter-clockwise
    corners[flip] = corners[flip][:, [0, 2, 1]]
    low = np.floor(corners.min(axis=1)).astype(np.int64)
    high = np.ceil(corners.max(axis=1)).astype(np.int64)
    low = np.maximum(low, (x0, y0))
    high = np.minimum(high, (x1, y1))
    size = high - low
    visible = (size > 0).all(axis=1)
    corners, low, size = corners[visible], low[visible], size[visible]
    small = (size <= _BATCHED_SIZE).all(axis=1)
    _add_batched(counts, corners[small], low[small])
    for triangle, origin, extent in zip(corners[~small], low[~small], size[~small]):
        _add_batched(counts, triangle[None], origin[None], extent)
    return counts


# For a counter-clockwise triangle (y up), pixel centres exactly on an edge belong to it where the
# edge is a left edge (going down) or a bottom one (horizontal, going right): half-open edges.
_BATCHED_SIZE = 24  # triangles whose box fits in this many pixels square are rasterised together


def _add_batched(counts: np.ndarray, corners: np.ndarray, low: np.ndarray, extent=None) -> None:
    """Adds the pixel centres inside (N, 3, 2) counter-clockwise triangles, each tested over a
    box of ``extent`` (default _BATCHED_SIZE) pixels from its ``low`` corner."""
    if len(corners) == 0:
        return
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
    height, width = counts.shape
    index, row, column = np.nonzero(inside)
    x, y = low[index, 0] + column, low[index, 1] + row
    kept = (x < width) & (y < height)
    np.add.at(counts, (y[kept], x[kept]), 1)
