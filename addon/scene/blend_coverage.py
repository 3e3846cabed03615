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


def _edge(a: np.ndarray, b: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])


def _owns_edge(a: np.ndarray, b: np.ndarray) -> bool:
    """For a counter-clockwise triangle (y up): pixel centres exactly on edge a→b belong to it
    where the edge is a left edge (going down) or a bottom one (horizontal, going right)."""
    return bool(b[1] < a[1] or (b[1] == a[1] and b[0] > a[0]))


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
    for triangle in triangles:
        a, b, c = window[triangle]
        area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
        if area == 0.0:
            continue
        front = (area > 0) != (primitive.front_face == GL_CW)
        if primitive.cull_face == GL_FRONT_AND_BACK or (primitive.cull_face == GL_BACK and not front) \
                or (primitive.cull_face == GL_FRONT and front):
            continue
        if area < 0:
            b, c = c, b
        left = max(int(np.floor(min(a[0], b[0], c[0]))), x0)
        right = min(int(np.ceil(max(a[0], b[0], c[0]))), x1)
        bottom = max(int(np.floor(min(a[1], b[1], c[1]))), y0)
        top = min(int(np.ceil(max(a[1], b[1], c[1]))), y1)
        if left >= right or bottom >= top:
            continue
        px, py = np.meshgrid(np.arange(left, right) + 0.5, np.arange(bottom, top) + 0.5)
        inside = np.ones(px.shape, dtype=bool)
        for p, q in ((a, b), (b, c), (c, a)):
            e = _edge(p, q, px, py)
            inside &= (e > 0) | ((e == 0) & _owns_edge(p, q))
        counts[bottom:top, left:right] += inside
    return counts
