"""The terminator in a render: Blender against Mesa on THREE_LIGHTS with the sun at (1, 1, 1, 0).

At shininess 3 a vertex on the sun's terminator gates up to 0.2 of specular on the rounding of
n·L, and Mesa and Blender's node group round differently (tests/test_terminator.py measures
why no rule can agree with Mesa there). The import warns of those vertices; this test holds the
warning to the image: every pixel more than 1 level from Mesa's lies on a triangle touching a
warned vertex, and everywhere else the render meets the GL-exact bar (≥ 99.9 % of the pixels
away from silhouettes within 1 level), in Cycles and EEVEE, at the program's 120 × 120.
"""
from __future__ import annotations

import bpy
import numpy as np
import pytest

from legacy_gl.addon.gl.enums import GL_CCW
from legacy_gl.addon.lighting.equation import eye_positions
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.scene.window import window_coordinates
from legacy_gl.addon.script.importer import import_script
from legacy_gl.operators import pipeline

from test_terminator import terminator_program

MARGIN = 1.5  # pixels around a triangle that its colours reach (filtering, rasterisation)


def warned_footprint(program, shape: tuple[int, int]) -> tuple[np.ndarray, list[str]]:
    """bool (H, W): pixels on or within MARGIN of a triangle with a warned terminator vertex
    (image rows top-down, as read_png gives them); and the terminator warnings."""
    from legacy_gl.addon.lighting.terminator import primitive_terminator
    result = import_script(program)
    frame = result.frame
    warned_eye = np.concatenate([
        eye_positions(primitive.modelview, np.array([[*vertex.object_position, 1.0]]))
        for primitive in frame.primitives for vertex in primitive_terminator(primitive)])
    height, width = shape
    rows, columns = np.mgrid[0:height, 0:width]
    centres = np.stack([columns + 0.5, height - rows - 0.5], axis=-1).reshape(-1, 2)
    footprint = np.zeros(len(centres), dtype=bool)
    for batch in describe(frame).batches:
        warned = np.array([np.abs(warned_eye - eye).max(axis=1).min() < 1e-6 for eye in batch.eye_positions])
        window = window_coordinates(batch.eye_positions, batch.projection, frame.viewport)[:, :2]
        front = 1.0 if batch.front_face == GL_CCW else -1.0
        for triangle in batch.triangles[warned[batch.triangles].any(axis=1)]:
            corners = window[triangle]
            orientation = np.sign(np.cross(corners[1] - corners[0], corners[2] - corners[0]))
            if orientation != front:  # back-facing (hidden behind the sphere's front) or degenerate
                continue
            inside = np.ones(len(centres), dtype=bool)
            for a, b in ((0, 1), (1, 2), (2, 0)):
                edge = corners[b] - corners[a]
                distance = orientation * np.cross(edge, centres - corners[a]) / np.linalg.norm(edge)
                inside &= distance >= -MARGIN
            footprint |= inside
    warnings = [entry.text for entry in result.warnings() if "terminator" in entry.text]
    return footprint.reshape(height, width), warnings


@pytest.mark.parametrize("engine", ("cycles", "eevee"))
def test_off_by_more_than_a_level_only_around_the_warned_vertices(tmp_path, engine):
    program = terminator_program(tmp_path, 3.0)
    pipeline.empty_file()
    assert bpy.ops.import_scene.legacy_gl(filepath=str(program)) == {"FINISHED"}
    pipeline.render_png(bpy.context.scene, engine, tmp_path / "render.png")
    error = compare.compare_images(images.read_png(tmp_path / "render.png"), harness.render_reference(program))
    footprint, warnings = warned_footprint(program, error.edges.shape)
    assert warnings
    worst = error.abs_difference.max(axis=2)
    away = ~error.edges
    outside = away & ~footprint
    print(f"\n{engine}: {error.summary()}\n  {footprint.sum()} pixels around warned vertices, max there "
          f"{worst[away & footprint].max(initial=0)}; outside: within 1 {np.mean(worst[outside] <= 1) * 100:.3f} %, "
          f"max {worst[outside].max()}")
    assert not ((worst > 1) & outside).any()
    assert np.mean(worst[outside] <= 1) >= 0.999
    assert footprint.mean() < 0.2  # the warning names a few vertices, not the sphere
