"""GL's triangle split (addon/scene/triangulate.py) against Mesa's.

tests/scenes/shapes/triangulate.c draws every filled primitive type with 0 to 12
vertices, smooth and flat, each vertex with a colour that names it.  Feedback gives
the triangles Mesa emits, corner by corner; the rendered frame gives, under
GL_FLAT, the colour each triangle was filled with, so the provoking vertex.
(Feedback reports the unflattened per-vertex colours even under GL_FLAT, so the
flat colour can only be seen in the frame.)

What Mesa does, and triangulate.py now says (the lead's first version already
agreed; these tests pin it): strips swap the first two corners of every odd
triangle, (i+1, i, i+2); quads split as (0, 1, 3), (1, 2, 3); quad strips as
(i+2, i, i+3), (i, i+1, i+3); polygons fan from their first vertex as (i, i+1, 0);
leftover vertices are dropped; the provoking vertex is the last of each triangle,
quad and strip step and the first of a polygon.
"""
from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_POLYGON, GL_QUAD_STRIP, GL_QUADS, GL_TRIANGLE_FAN,
                                      GL_TRIANGLE_STRIP, GL_TRIANGLES)
from legacy_gl.addon.reference.harness import reference_feedback, render_reference
from legacy_gl.addon.scene.triangulate import triangulate

SCENE = Path(__file__).resolve().parent / "scenes" / "shapes" / "triangulate.c"
MODES = {GL_TRIANGLES: "GL_TRIANGLES", GL_TRIANGLE_STRIP: "GL_TRIANGLE_STRIP",
         GL_TRIANGLE_FAN: "GL_TRIANGLE_FAN", GL_QUADS: "GL_QUADS", GL_QUAD_STRIP: "GL_QUAD_STRIP",
         GL_POLYGON: "GL_POLYGON"}
COUNTS = range(13)
FLAT, SMOOTH = 1, 0


def vertex_of(color) -> int:
    """The scene gives vertex k the red k / 16."""
    return int(round(color[0] * 16))


@functools.cache
def mesa_cases() -> dict[tuple[int, int, int], list[np.ndarray]]:
    """(shade, mode, count) -> the feedback polygons Mesa emitted for that glBegin/glEnd."""
    cases: dict[tuple[int, int, int], list[np.ndarray]] = {}
    current = None
    for primitive in reference_feedback(SCENE):
        if primitive.kind == "PASS_THROUGH":
            code = int(primitive.value)
            current = cases.setdefault((code // 10000, code % 10000 // 100, code % 100), [])
        else:
            assert primitive.kind == "POLYGON", primitive.kind
            current.append(primitive.vertices)
    return cases


@functools.cache
def mesa_frame() -> np.ndarray:
    return render_reference(SCENE)


def test_the_scene_covers_every_case():
    assert set(mesa_cases()) == {(shade, mode, count) for shade in (SMOOTH, FLAT)
                                 for mode in MODES for count in COUNTS}


@pytest.mark.parametrize("shade", [SMOOTH, FLAT], ids=["smooth", "flat"])
@pytest.mark.parametrize("mode", list(MODES), ids=list(MODES.values()))
def test_triangles_and_corner_order_match_mesa(mode, shade):
    for count in COUNTS:
        polygons = mesa_cases()[shade, mode, count]
        assert all(len(p) == 3 for p in polygons), f"{MODES[mode]} {count}: Mesa emitted a non-triangle"
        mesa = [tuple(vertex_of(v[3:]) for v in polygon) for polygon in polygons]
        ours = [tuple(t) for t in triangulate(mode, count)[0].tolist()]
        assert ours == mesa, f"{MODES[mode]} with {count} vertices"


def _inside_margin(corners: np.ndarray, point: np.ndarray) -> float:
    """The point's smallest distance to the triangle's edge lines (negative outside)."""
    distances = []
    area = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    for a, b in ((0, 1), (1, 2), (2, 0)):
        edge = corners[b] - corners[a]
        distances.append(np.sign(area) * np.cross(edge, point - corners[a]) / np.linalg.norm(edge))
    return min(distances)


@pytest.mark.parametrize("mode", list(MODES), ids=list(MODES.values()))
def test_flat_colour_comes_from_the_provoking_vertex(mode):
    frame = mesa_frame()
    height = frame.shape[0]
    sampled = total = 0
    for count in COUNTS:
        polygons = mesa_cases()[FLAT, mode, count]
        _, provoking = triangulate(mode, count)
        assert len(provoking) == len(polygons)
        for polygon, expected in zip(polygons, provoking.tolist()):
            total += 1
            corners = polygon[:, :2]
            centre = corners.mean(axis=0)
            column, row = int(centre[0]), height - 1 - int(centre[1])
            pixel_centre = np.array([column + 0.5, height - row - 0.5])
            if _inside_margin(corners, pixel_centre) < 0.75:
                continue  # too thin to sample safely
            sampled += 1
            red = frame[row, column, 0] / 255.0
            assert int(round(red * 16)) == expected, (
                f"{MODES[mode]} with {count} vertices: a triangle took vertex "
                f"{round(red * 16)}'s colour, not the provoking vertex {expected}'s")
    assert sampled >= 0.9 * total > 0


def test_modes_without_area_give_no_triangles():
    from legacy_gl.addon.gl.enums import GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_POINTS
    for mode in (GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP):
        triangles, provoking = triangulate(mode, 6)
        assert triangles.shape == (0, 3) and provoking.shape == (0,)
