"""GL primitives → triangles, split the way Mesa's draw module splits them.

The split decides which diagonal Gouraud interpolation runs along, and the
provoking vertex decides a flat-shaded triangle's colour (GL 1.5, table 2.7:
the last vertex of each triangle, quad and strip step; the first of a polygon).
Vertex order is kept so that the winding, and so the facing, stays GL's.
tests/test_triangulate.py checks every type with 0 to 12 vertices against Mesa's
feedback (corners, in order) and, under GL_FLAT, its rendered colours (provoking
vertex); Mesa agrees with every split below.

One split differs between what Mesa reports and what it draws: feedback gives a
quad as (0, 1, 3), (1, 2, 3), but llvmpipe rasterises it along the other diagonal,
(0, 1, 2), (0, 2, 3) (tests/test_blender_parity.py shows it on a rendered frame).
``triangulate`` is the split feedback reports; ``rasterised_triangles`` the one
the frame shows, which is what Blender must draw — but for a draw Mesa clips (a vertex
outside a user clip plane, or beyond the near or far plane): its draw module sends that
through the clipping pipeline, which splits quads as feedback does (``describe`` then uses
``triangulate``; ``clipping.goes_through_mesa_clipper``).
"""
from __future__ import annotations

import numpy as np

from ..gl.enums import (GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_POLYGON, GL_QUAD_STRIP, GL_QUADS,
                        GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES)

FILLED_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON)


def triangulate(mode: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3) vertex indices of the triangles GL draws for ``count`` vertices, and (T,)
    the provoking vertex of each. Modes that draw no area (points, lines) give none.
    Index arithmetic on whole arrays (a million-vertex strip costs milliseconds)."""
    count = max(int(count), 0)
    if mode == GL_TRIANGLES:
        first = np.arange(0, 3 * (count // 3), 3, dtype=np.int64)
        return first[:, None] + np.arange(3, dtype=np.int64), first + 2
    if mode == GL_TRIANGLE_STRIP:
        # Triangle i is (i, i+1, i+2), its first two swapped on odd i so that every one winds alike.
        i = np.arange(max(count - 2, 0), dtype=np.int64)
        odd = i & 1
        return np.stack([i + odd, i + 1 - odd, i + 2], axis=1), i + 2
    if mode == GL_TRIANGLE_FAN:
        i = np.arange(1, max(count - 1, 1), dtype=np.int64)
        return np.stack([np.zeros_like(i), i, i + 1], axis=1), i + 1
    if mode == GL_QUADS:
        i = np.arange(0, 4 * (count // 4), 4, dtype=np.int64)
        pairs = np.stack([i, i + 1, i + 3, i + 1, i + 2, i + 3], axis=1)
        return pairs.reshape(-1, 3), np.repeat(i + 3, 2)
    if mode == GL_QUAD_STRIP:
        # quad (i, i+1, i+3, i+2), provoking vertex i+3
        i = np.arange(0, 2 * (max(count - 2, 0) // 2), 2, dtype=np.int64)
        pairs = np.stack([i + 2, i, i + 3, i, i + 1, i + 3], axis=1)
        return pairs.reshape(-1, 3), np.repeat(i + 3, 2)
    if mode == GL_POLYGON:
        i = np.arange(1, max(count - 1, 1), dtype=np.int64)
        return np.stack([i, i + 1, np.zeros_like(i)], axis=1), np.zeros_like(i)
    return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)


def rasterised_triangles(mode: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Like ``triangulate``, but split as llvmpipe draws: quads along their 0–2 diagonal."""
    triangles, provoking = triangulate(mode, count)
    if mode == GL_QUADS and len(triangles):
        first = np.arange(0, 4 * (len(triangles) // 2), 4)
        triangles = np.stack([first, first + 1, first + 2, first, first + 2, first + 3], axis=1).reshape(-1, 3)
    return triangles, provoking


def line_segments(mode: int, count: int) -> np.ndarray:
    """(S, 2) vertex index pairs of the segments GL draws for a line primitive (none for others)."""
    if mode == GL_LINES:
        return np.arange(count - count % 2).reshape(-1, 2)
    if mode in (GL_LINE_STRIP, GL_LINE_LOOP) and count >= 2:
        pairs = np.stack([np.arange(count - 1), np.arange(1, count)], axis=1)
        if mode == GL_LINE_LOOP:
            pairs = np.vstack([pairs, [[count - 1, 0]]])
        return pairs
    return np.zeros((0, 2), dtype=np.int64)
