"""Geometry drawn without the depth test under perspective: the importer flattens each
triangle (and line) to one window depth that says its drawing order (draw_order), so Blender
interpolates across it linearly on screen; the corners then carry 1 / clip w
(corner_data.interpolation_weights) and an attribute a is read as (a / w) / (1 / w), GL's
perspective-correct interpolation. (The images against Mesa: test_blender_parity's draworder.c.)

These tests rebuild, from the corner data alone, what Blender's screen-linear interpolation
gives at points inside a flattened triangle, and compare it with GL's interpolation computed
from the original vertices (window barycentrics weighted by each vertex's 1 / clip w).
"""
from __future__ import annotations

import numpy as np

from legacy_gl.addon.gl.enums import GL_DEPTH_TEST, GL_LINES, GL_MODELVIEW, GL_PROJECTION, GL_SMOOTH, GL_TRIANGLES
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.scene.camera_plan import renderable_projection
from legacy_gl.addon.scene.corner_data import corner_data
from legacy_gl.addon.scene.description import Frame, describe
from legacy_gl.addon.scene.draw_order import plan_depths
from legacy_gl.addon.scene.line_geometry import line_and_point_inverse_w
from legacy_gl.addon.scene.window import window_coordinates

SIZE = (120, 100)
SLANTED = (((-1.0, -0.8, -1.5), (1.0, 0.1, 0.1)), ((0.6, -0.8, -1.7), (0.1, 1.0, 0.2)),
           ((-0.5, 2.0, -12.0), (0.1, 0.2, 1.0)))


def _description(depth_test: bool, mode=GL_TRIANGLES, vertices=SLANTED):
    gl = GLState()
    gl.glShadeModel(GL_SMOOTH)
    gl.glMatrixMode(GL_PROJECTION)
    gl.gluPerspective(55.0, SIZE[0] / SIZE[1], 1.0, 20.0)
    gl.glMatrixMode(GL_MODELVIEW)
    if depth_test:
        gl.glEnable(GL_DEPTH_TEST)
    gl.glBegin(mode)
    for position, colour in vertices:
        gl.glColor3f(*colour)
        gl.glVertex3f(*position)
    gl.glEnd()
    return describe(Frame(gl.primitives, SIZE, (0, 0, *SIZE), (0.0, 0.0, 0.0, 0.0), None))


def _barycentric(points: np.ndarray, triangle: np.ndarray) -> np.ndarray:
    """(N, 3) barycentric coordinates of 2-D points in a 2-D triangle."""
    a, b, c = triangle
    matrix = np.array([[b[0] - a[0], c[0] - a[0]], [b[1] - a[1], c[1] - a[1]]])
    beta_gamma = np.linalg.solve(matrix, (points - a).T).T
    return np.c_[1.0 - beta_gamma.sum(axis=1), beta_gamma]


def _inside_points(triangle: np.ndarray) -> np.ndarray:
    weights = np.array([[0.6, 0.2, 0.2], [0.1, 0.1, 0.8], [0.2, 0.7, 0.1], [1 / 3, 1 / 3, 1 / 3], [0.45, 0.1, 0.45]])
    return weights @ triangle


def _blender_reading(description, corners, points, rational: bool) -> np.ndarray:
    """The colour Blender shows at window ``points`` of the (one) flattened triangle: its
    attributes interpolated linearly on screen, then (a / w) over (1 / w) where ``rational``."""
    world = np.c_[corners.positions, np.ones(len(corners.positions))]
    eye = world @ np.linalg.inv(description.eye_to_world).T
    window = window_coordinates(eye, renderable_projection(description.projection), description.viewport)
    assert np.ptp(window[:3, 2]) < 1e-9               # flattened: one depth, so screen-linear
    weights = _barycentric(points, window[:3, :2])
    if not rational:
        return weights @ corners.lit[:3, :3]
    inverse_w = corners.inverse_w[:3]
    return (weights @ (corners.lit[:3, :3] * inverse_w[:, None])) / (weights @ inverse_w)[:, None]


def _gl_interpolation(batch, description, points) -> np.ndarray:
    """GL's colour at window ``points``: window barycentrics weighted by 1 / clip w."""
    eye = np.asarray(batch.eye_positions, dtype=np.float64)
    window = window_coordinates(eye, batch.projection, description.viewport)
    clip_w = eye @ np.asarray(batch.projection)[3]
    weights = _barycentric(points, window[:3, :2]) / clip_w[:3]
    weights /= weights.sum(axis=1, keepdims=True)
    return weights @ np.clip(batch.colors[:3, :3], 0.0, 1.0)


def test_a_flattened_slanted_triangle_interpolates_as_gl_does():
    description = _description(depth_test=False)
    batch, = description.batches
    plan = plan_depths(description)
    corners = corner_data(batch, description, flat=False, triangle_depths=plan.triangle_depths[id(batch)])
    eye = np.asarray(batch.eye_positions, dtype=np.float64)
    points = _inside_points(window_coordinates(eye, batch.projection, description.viewport)[:3, :2])
    expected = _gl_interpolation(batch, description, points)
    # Within 1e-4 (0.03 of a level): the mesh's corners sit on GL's 1/256-pixel grid, GL's window ones do not.
    np.testing.assert_allclose(_blender_reading(description, corners, points, rational=True), expected, atol=1e-4)
    # Without the weights the screen-linear reading is far off (what the importer drew before).
    assert np.abs(_blender_reading(description, corners, points, rational=False) - expected).max() > 0.2


def test_depth_tested_geometry_needs_no_weights():
    description = _description(depth_test=True)
    batch, = description.batches
    assert corner_data(batch, description, flat=False).inverse_w is None


def test_a_flattened_line_carries_its_ends_inverse_clip_w():
    description = _description(depth_test=False, mode=GL_LINES, vertices=SLANTED[:1] + SLANTED[2:])
    line, = description.unlit_primitives
    plan = plan_depths(description)
    depth = plan.unlit_depths[id(line)]
    eye = np.c_[np.asarray(line.positions, dtype=np.float64)[:, :3], np.ones(2)] @ np.asarray(line.modelview).T
    clip_w = eye @ np.asarray(line.projection)[3]
    weights = line_and_point_inverse_w(line, description, depth)
    assert len(weights) == 6 and np.ptp(weights) > 0
    assert set(np.round(1.0 / weights, 9)) == set(np.round(clip_w, 9))   # each corner its own end's
    assert line_and_point_inverse_w(line, description, None) is None


def test_untested_geometry_beyond_the_near_and_far_planes_is_clipped_there():
    """No camera clips geometry at drawing-order depths, so the importer clips it at GL's near
    and far planes (clipping.planes_in_force); depth-tested geometry is left to the camera.
    (Against Mesa's feedback and frame: draworder_planes.c in test_import_vs_mesa and the parity test.)"""
    reaching = (((-0.3, -0.3, -0.5), (1.0, 0.0, 0.0)), ((0.8, -0.6, -3.0), (0.0, 1.0, 0.0)),
                ((0.5, 0.8, -30.0), (0.0, 0.0, 1.0)))
    for depth_test, clipped in ((True, False), (False, True)):
        description = _description(depth_test=depth_test, vertices=reaching)
        batch, = description.batches
        clip = np.asarray(batch.eye_positions) @ np.asarray(batch.projection).T
        inside = np.abs(clip[:, 2]) <= clip[:, 3] * (1 + 1e-12)
        used = np.unique(batch.triangles)
        assert inside[used].all() == clipped
    assert _description(depth_test=False).batches[0].clip_sources is None   # inside both: not cut


def test_quads_a_draw_clips_are_split_as_mesas_clipping_pipeline_splits_them():
    """llvmpipe draws a quad along its 0–2 diagonal, but a draw its clipper cuts (here at the far
    plane) goes through Mesa's draw pipeline, split along 1–3 as feedback reports (triangulate).
    (Against Mesa's frame: draworder_planes.c's floor and clipteapot.c 's' in the parity test.)"""
    from legacy_gl.addon.gl.enums import GL_QUADS
    from legacy_gl.addon.scene.triangulate import rasterised_triangles
    inside = tuple(((x, y, -4.0 - y), (0.5, 0.5, 0.5)) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)))
    reaching = inside[:2] + (((1.0, 1.0, -30.0), (0.5, 0.5, 0.5)),) + inside[3:]   # vertex 2 past the far plane
    batch, = _description(depth_test=False, mode=GL_QUADS, vertices=inside).batches
    assert {tuple(t) for t in batch.triangles} == {tuple(t) for t in rasterised_triangles(GL_QUADS, 4)[0]}
    batch, = _description(depth_test=False, mode=GL_QUADS, vertices=reaching).batches
    assert (0, 1, 3) in {tuple(t) for t in batch.triangles}   # the 1-3 split's uncut half, whole


def test_depth_tested_geometry_is_clipped_too_where_the_frame_mixes_the_depth_test():
    """Drawing-order bands widen the camera's clip range past GL's planes (draw_order), so in such
    a frame the importer clips depth-tested geometry at GL's near and far planes as well."""
    gl = GLState()
    gl.glMatrixMode(GL_PROJECTION)
    gl.gluPerspective(55.0, SIZE[0] / SIZE[1], 1.0, 20.0)
    gl.glMatrixMode(GL_MODELVIEW)
    gl.glEnable(GL_DEPTH_TEST)
    gl.glBegin(GL_TRIANGLES)
    for (x, y, z), colour in (((-1.0, -0.8, -3.0), (1, 0, 0)), ((1.0, -0.8, -3.0), (0, 1, 0)),
                              ((0.0, 1.0, -30.0), (0, 0, 1))):
        gl.glColor3f(*colour)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    tested_only = describe(Frame(list(gl.primitives), SIZE, (0, 0, *SIZE), (0.0, 0.0, 0.0, 0.0), None))
    gl.glDisable(GL_DEPTH_TEST)
    gl.glBegin(GL_TRIANGLES)
    for x, y in ((-0.2, -0.2), (0.2, -0.2), (0.0, 0.2)):
        gl.glVertex3f(x, y, -2.0)
    gl.glEnd()
    mixed = describe(Frame(gl.primitives, SIZE, (0, 0, *SIZE), (0.0, 0.0, 0.0, 0.0), None))
    assert tested_only.batches[0].clip_sources is None                 # the camera clips it
    tested = next(batch for batch in mixed.batches if batch.depth_test)
    assert tested.clip_sources is not None and len(tested.triangles) == 2  # cut at the far plane
