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
the frame shows, which is what Blender must draw.
"""
from __future__ import annotations

import numpy as np

from ..gl.enums import (GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_POLYGON, GL_QUAD_STRIP, GL_QUADS,
                        GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES)

FILLED_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON)


def triangulate(mode: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3) vertex indices of the triangles GL draws for ``count`` vertices, and (T,)
    the provoking vertex of each. Modes that draw no area (points, lines) give none."""
    triangles: list[tuple[int, int, int]] = []
    provoking: list[int] = []
    if mode == GL_TRIANGLES:
        for i in range(0, count - 2, 3):
            triangles.append((i, i + 1, i + 2))
            provoking.append(i + 2)
    elif mode == GL_TRIANGLE_STRIP:
        for i in range(count - 2):
            triangles.append((i, i + 1, i + 2) if i % 2 == 0 else (i + 1, i, i + 2))
            provoking.append(i + 2)
    elif mode == GL_TRIANGLE_FAN:
        for i in range(1, count - 1):
            triangles.append((0, i, i + 1))
            provoking.append(i + 1)
    elif mode == GL_QUADS:
        for i in range(0, count - 3, 4):
            triangles += [(i, i + 1, i + 3), (i + 1, i + 2, i + 3)]
            provoking += [i + 3, i + 3]
    elif mode == GL_QUAD_STRIP:
        for i in range(0, count - 3, 2):
            # quad (i, i+1, i+3, i+2), provoking vertex i+3
            triangles += [(i + 2, i, i + 3), (i, i + 1, i + 3)]
            provoking += [i + 3, i + 3]
    elif mode == GL_POLYGON:
        for i in range(1, count - 1):
            triangles.append((i, i + 1, 0))
            provoking.append(0)
    return (np.asarray(triangles, dtype=np.int64).reshape(-1, 3),
            np.asarray(provoking, dtype=np.int64))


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
