"""The Blender scene an import builds (bpy in this process, no renders).

Frames are made by driving GLState directly, so these tests need no interpreter:
camera = GL's projection (Blender's own projection matrix compared with GL's), mesh
corner data = the scene description's, lights and materials carry the GL state,
importing twice or beside other objects touches nothing else, a failing import
leaves the file as it was, and the properties survive a save and reload.
"""
from __future__ import annotations

import bpy
import numpy as np
import pytest

from legacy_gl.addon.blender_contract import INVERSE_W_ATTRIBUTE
from legacy_gl.addon.gl import matrices
from legacy_gl.addon.gl.enums import GL_CLIP_PLANE0, GL_QUAD_STRIP
from legacy_gl.addon.gl.enums import (GL_BACK, GL_COLOR_MATERIAL, GL_CULL_FACE, GL_CW, GL_DEPTH_TEST, GL_DIFFUSE, GL_FLAT,
                                      GL_FRONT, GL_LIGHT0, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING,
                                      GL_MODELVIEW, GL_POSITION, GL_PROJECTION, GL_QUADS, GL_SHININESS,
                                      GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION, GL_TRIANGLES,
                                      GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LINEAR_ATTENUATION,
                                      GL_QUADRATIC_ATTENUATION)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.lighting.equation import light_vertices
from legacy_gl.addon.scene import camera_plan
from legacy_gl.addon.scene.description import Frame, describe
from legacy_gl.addon.script.runtime.interface import ScriptError
from legacy_gl.operators import camera as camera_module
from legacy_gl.operators import gl_materials, pipeline, scene_builder
from legacy_gl.operators.scene_builder import build_scene

GL_LIGHT1 = GL_LIGHT0 + 1


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


def _frame(draw, projection=None, window=(64, 48), viewport=None, view=None) -> Frame:
    gl = GLState()
    gl.glMatrixMode(GL_PROJECTION)
    gl.glMultMatrixf(matrices.ortho(-2, 2, -1.5, 1.5, 1, 10).T.ravel() if projection is None
                     else np.asarray(projection).T.ravel())
    gl.glMatrixMode(GL_MODELVIEW)
    if view is not None:
        gl.glMultMatrixf(np.asarray(view).T.ravel())
    draw(gl)
    return Frame(gl.primitives, window, viewport or (0, 0, *window), (0.1, 0.2, 0.3, 0.0), view)


def _lit_quad(gl, z=-5.0, scale=1.0):
    gl.glEnable(GL_LIGHTING)
    gl.glEnable(GL_LIGHT0)
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(GL_FRONT, GL_SHININESS, (20.0,))
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.source_position = ("quad.c", 12, 3)
    gl.glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glNormal3f(0.3 * x, 0.2 * y, scale)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _datablocks() -> dict[str, set[str]]:
    return {name: {block.name for block in getattr(bpy.data, name)}
            for name in ("objects", "meshes", "materials", "cameras", "worlds", "collections", "node_groups")}


# -- camera ----------------------------------------------------------------------------
PROJECTIONS = {
    "perspective": matrices.perspective(40.0, 64 / 48, 1.0, 20.0),
    "off-centre frustum": matrices.frustum(-0.3, 0.5, -0.2, 0.4, 1.5, 30.0),
    "stretched perspective": matrices.perspective(50.0, 2.0, 0.5, 10.0),
    "orthographic": matrices.ortho(-2.0, 3.0, -1.0, 2.0, 0.5, 9.0),
    "orthographic behind the eye": matrices.ortho(-1.5, 1.5, -1.0, 1.0, -10.0, 10.0),
}


@pytest.mark.parametrize("name", PROJECTIONS)
def test_camera_projects_like_gl(scene, name):
    """Blender's own projection matrix for the camera equals GL's (x and y rows, and so every
    pixel), from the camera's point of view; an ortho camera moved back shifts only z."""
    projection = PROJECTIONS[name]
    camera, settings = camera_module.build_camera("camera", projection, np.eye(4), (0, 0, 64, 48), (64, 48))
    scene.collection.objects.link(camera)
    blender = np.array(camera.calc_matrix_camera(bpy.context.evaluated_depsgraph_get(), x=64, y=48,
                                                 scale_x=settings.pixel_aspect[0],
                                                 scale_y=settings.pixel_aspect[1]))
    eye_points = np.array([[0.3, -0.2, -2.0, 1.0], [-1.0, 0.7, -5.0, 1.0], [0.1, 0.1, -1.2, 1.0]])
    camera_points = eye_points.copy()
    camera_points[:, 2] -= settings.eye_offset  # GL's eye is eye_offset in front of the camera
    gl_clip = eye_points @ projection.T
    blender_clip = camera_points @ blender.T
    np.testing.assert_allclose(blender_clip[:, :2] / blender_clip[:, 3:], gl_clip[:, :2] / gl_clip[:, 3:],
                               atol=1e-5)
    assert camera.data.type == ("PERSP" if projection[3, 3] == 0 else "ORTHO")


def test_camera_covers_the_window_around_an_offset_viewport(scene):
    """A viewport smaller than the window: the window's pixels keep GL's mapping."""
    projection = matrices.perspective(40.0, 1.0, 1.0, 20.0)
    camera, settings = camera_module.build_camera("camera", projection, np.eye(4), (10, 20, 40, 40), (64, 80))
    scene.collection.objects.link(camera)
    blender = np.array(camera.calc_matrix_camera(bpy.context.evaluated_depsgraph_get(), x=64, y=80,
                                                 scale_x=settings.pixel_aspect[0],
                                                 scale_y=settings.pixel_aspect[1]))
    point = np.array([0.2, -0.1, -3.0, 1.0])
    gl_ndc = (projection @ point)[:2] / (projection @ point)[3]
    gl_window = (gl_ndc + 1) / 2 * 40 + (10, 20)
    blender_ndc = (blender @ point)[:2] / (blender @ point)[3]
    np.testing.assert_allclose((blender_ndc + 1) / 2 * (64, 80), gl_window, atol=1e-4)


def test_a_projection_that_is_not_gl_is_refused():
    skewed = np.eye(4)
    skewed[3] = (0.0, 0.3, -1.0, 0.0)
    with pytest.raises(camera_plan.ProjectionError, match="neither"):
        camera_plan.frustum_from_projection(skewed)


# -- meshes, lights, materials -----------------------------------------------------------
def test_mesh_corners_carry_gl_data(scene):
    view = matrices.look_at((0.5, 1.0, 4.0), (0.0, 0.0, -5.0), (0.0, 1.0, 0.0))
    def draw(gl):
        # With the depth test, the builder keeps GL's depths (without it, it re-places the
        # triangles in depth to reproduce the drawing order, see addon/scene/draw_order.py).
        gl.glEnable(GL_DEPTH_TEST)
        _lit_quad(gl, scale=2.5)

    description = describe(_frame(draw, view=view))
    built = build_scene(scene, description, "quad.c", use_nodes=False)
    (obj,) = built.objects
    assert obj.name == "quad.c:12" and obj.users_collection[0] == built.collection
    mesh = obj.data
    batch = description.batches[0]
    corners = batch.triangles.reshape(-1)
    # Smooth shading: the two triangles share the quad's two diagonal vertices (one point each).
    assert len(mesh.polygons) == 2 and len(mesh.vertices) == 4 and len(mesh.loops) == 6
    corner_points = np.array([loop.vertex_index for loop in mesh.loops])
    assert list(corners) == [0, 1, 2, 0, 2, 3] and list(corner_points) == list(corners)
    normals = np.array([value.vector for value in mesh.attributes["gl_normal"].data])[corner_points]
    np.testing.assert_allclose(normals, description.world_normals(batch)[corners], atol=1e-6)
    assert np.all(np.abs(np.linalg.norm(normals, axis=1) - 1) > 0.5)  # kept as GL has them: not unit
    positions = np.array([vertex.co for vertex in mesh.vertices])[corner_points]
    np.testing.assert_allclose(positions, description.world_positions(batch)[corners], atol=1e-3)
    assert mesh.attributes["gl_normal"].domain == "POINT"
    assert mesh.color_attributes["gl_color"].data_type == "FLOAT_COLOR"
    # GL's winding: Blender's face normal points at GL's eye for a front-facing triangle.
    eye = np.linalg.inv(view)[:3, 3]
    for polygon in mesh.polygons:
        assert np.dot(np.array(polygon.normal), eye - np.array(polygon.center)) > 0


def test_flat_shading_gives_every_corner_the_provoking_vertex(scene):
    def draw(gl):
        gl.glShadeModel(GL_FLAT)
        gl.glEnable(GL_LIGHTING)
        gl.glEnable(GL_LIGHT0)
        gl.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.5, 0.2, 0.0))
        gl.glBegin(GL_TRIANGLES)
        for index, (x, y) in enumerate(((0, 0), (1, 0), (0, 1), (1, 0), (1, 1), (0, 1))):
            gl.glNormal3f(0.2 * index - 0.5, 0.1 * index, 1.0)
            gl.glVertex3f(x, y, -5.0)
        gl.glEnd()
    description = describe(_frame(draw))
    built = build_scene(scene, description, "flat.c", use_nodes=False)
    mesh = built.objects[0].data
    lit = np.array([value.color for value in mesh.color_attributes["gl_lit"].data]).reshape(-1, 3, 4)
    batch = description.batches[0]
    expected = light_vertices(batch.setup, batch.eye_positions, batch.eye_normals).front[batch.provoking]
    np.testing.assert_allclose(lit, np.repeat(expected[:, None], 3, axis=1), atol=1e-6)
    assert list(batch.provoking) == [2, 5] and not np.allclose(expected[0], expected[1])
    assert built.materials[0].legacy_gl.shade_model == "FLAT"


def test_lights_and_materials_carry_the_gl_state(scene):
    view = matrices.look_at((0.0, 3.0, 0.0), (0.0, 0.0, -5.0), (0.0, 1.0, 0.0))

    def draw(gl):
        gl.glLightfv(GL_LIGHT1, GL_POSITION, (0.0, 0.0, -3.0, 1.0))
        gl.glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))
        gl.glLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, (30.0,))
        gl.glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.5, 0.25, 1.0, 1.0))
        gl.glEnable(GL_LIGHT1)
        gl.glEnable(GL_COLOR_MATERIAL)
        gl.glColorMaterial(GL_FRONT, GL_DIFFUSE)
        _lit_quad(gl)
    description = describe(_frame(draw, view=view))
    built = build_scene(scene, description, "lights.c", use_nodes=False)
    lights = {obj.legacy_gl_light.index: obj for obj in built.lights}
    assert set(lights) == {0, 1}
    eye_to_world = np.linalg.inv(view)
    directional = lights[0]
    assert not directional.legacy_gl_light.positional
    # Set under the viewing transform, so its world direction is the one the script gave.
    expected = eye_to_world[:3, :3] @ np.array(description.batches[0].setup.lights[0].position[:3])
    np.testing.assert_allclose(expected, (1.0, 2.0, 3.0), atol=1e-5)
    np.testing.assert_allclose(np.array(directional.matrix_world.col[2][:3]), expected / np.linalg.norm(expected),
                               atol=1e-6)
    spot = lights[1].legacy_gl_light
    assert spot.positional and spot.spot_cutoff == 30.0 and tuple(spot.diffuse) == (0.5, 0.25, 1.0, 1.0)
    setup_light = description.batches[0].setup.lights[1]
    np.testing.assert_allclose(np.array(lights[1].location), (eye_to_world @ setup_light.position)[:3], atol=1e-5)
    world_spot = np.array(lights[1].matrix_world.to_3x3()) @ np.array(spot.spot_direction)
    np.testing.assert_allclose(world_spot, eye_to_world[:3, :3] @ np.array(setup_light.spot_direction), atol=1e-6)
    (material,) = built.materials
    gl = material.legacy_gl
    assert gl.is_gl and gl.lighting and gl.front.shininess == 20.0 and tuple(gl.front.specular) == (1, 1, 1, 1)
    assert gl.color_material_face == "FRONT" and gl.color_material_mode == "DIFFUSE"
    assert {reference.light for reference in gl.lights} == set(built.lights)


def test_culled_faces_are_left_out_and_two_sided_lighting_has_back_colours(scene):
    def draw(gl):
        gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(GL_CULL_FACE)
        gl.glCullFace(GL_BACK)
        gl.glFrontFace(GL_CW)
        gl.glEnable(GL_LIGHTING)
        gl.glEnable(GL_LIGHT0)
        gl.glBegin(GL_TRIANGLES)
        for x, y in ((0, 0), (1, 0), (0, 1), (0, 0), (0, 1), (1, 0)):  # CCW, then CW on screen
            gl.glVertex3f(x, y, -5.0)
        gl.glEnd()
    built = build_scene(scene, describe(_frame(draw)), "cull.c", use_nodes=False)
    mesh = built.objects[0].data
    assert len(mesh.polygons) == 1  # GL_CW makes the clockwise one the front; the other is culled
    assert np.array(mesh.polygons[0].normal)[2] < 0  # Blender sees it from behind: GL's CW front
    assert "gl_lit_back" in mesh.color_attributes
    tree = built.materials[0].node_tree
    assert any(node.bl_idname == "ShaderNodeNewGeometry" for node in tree.nodes)


def test_world_and_colour_management_leave_gl_values_unchanged(scene):
    build_scene(scene, describe(_frame(_lit_quad)), "quad.c", use_nodes=False)
    background = next(node for node in scene.world.node_tree.nodes if node.type == "BACKGROUND")
    # The clear colour's 8-bit level (GL: clamp, ×255, round), so every engine writes GL's value.
    np.testing.assert_allclose(tuple(background.inputs["Color"].default_value)[:3],
                               (26 / 255, 51 / 255, 77 / 255), atol=1e-7)
    np.testing.assert_allclose(scene.world["gl_clear_color"], (0.1, 0.2, 0.3, 0.0), atol=1e-7)
    view = scene.view_settings
    assert (view.view_transform, view.look, view.exposure, view.gamma) == ("Raw", "None", 0.0, 1.0)
    assert scene.render.dither_intensity == 0.0
    assert (scene.render.resolution_x, scene.render.resolution_y) == (64, 48)


# -- importing beside other things, twice, and failing ----------------------------------
def test_importing_twice_beside_other_objects_touches_nothing_else(scene):
    bpy.ops.mesh.primitive_cube_add(location=(3.0, 2.0, 1.0))
    cube = bpy.context.active_object
    cube_state = (cube.name, tuple(cube.location), cube.data.name, len(cube.data.vertices))
    description = describe(_frame(_lit_quad))
    first = build_scene(scene, description, "quad.c", use_nodes=False)
    second = build_scene(scene, description, "quad.c", use_nodes=False)
    assert first.collection.name != second.collection.name
    assert {c.name for c in scene.collection.children} == {first.collection.name, second.collection.name}
    assert (cube.name, tuple(cube.location), cube.data.name, len(cube.data.vertices)) == cube_state
    assert cube.name in scene.collection.objects
    assert not set(first.objects) & set(second.objects)
    assert scene.camera == second.camera


def test_a_failing_build_leaves_the_file_as_it_was(scene, monkeypatch):
    build_scene(scene, describe(_frame(_lit_quad)), "earlier.c", use_nodes=False)
    before, camera, world = _datablocks(), scene.camera, scene.world

    def broken(*args, **kwargs):
        raise RuntimeError("broken on purpose")
    monkeypatch.setattr(scene_builder, "_write_mesh", broken)
    with pytest.raises(RuntimeError, match="on purpose"):
        build_scene(scene, describe(_frame(_lit_quad)), "later.c", use_nodes=False)
    assert _datablocks() == before
    assert (scene.camera, scene.world) == (camera, world)


def test_a_failing_node_install_is_rolled_back_too(scene, monkeypatch):
    before = _datablocks()

    def broken(material, mode):
        bpy.data.node_groups.new("GL half-built", "ShaderNodeTree")
        raise ValueError("no group today")
    monkeypatch.setattr(scene_builder, "install_node_shading", broken)
    with pytest.raises(ValueError, match="no group"):
        build_scene(scene, describe(_frame(_lit_quad)), "quad.c", use_nodes=True)
    assert _datablocks() == before and scene.camera is None


def test_the_operator_reports_a_script_error_and_changes_nothing(scene, monkeypatch, tmp_path):
    def failing(script, keys="", clicks=0, **options):
        raise ScriptError("unknown function 'glFoo'", None)
    monkeypatch.setattr(scene_builder, "interpret", failing)
    before = _datablocks()
    # In the background an operator's error report is raised (in the UI: the status bar).
    with pytest.raises(RuntimeError, match="unknown function 'glFoo'"):
        bpy.ops.import_scene.legacy_gl(filepath=str(tmp_path / "bad.c"))
    assert _datablocks() == before


def test_the_operator_imports(scene, monkeypatch):
    monkeypatch.setattr(scene_builder, "interpret",
                        lambda script, keys="", clicks=0, **options: describe(_frame(_lit_quad)))
    assert bpy.ops.import_scene.legacy_gl(filepath="/nowhere/quad.c", shading="FLAT") == {"FINISHED"}
    (collection,) = scene.collection.children
    assert collection.name == "quad.c" and scene.legacy_gl.shading == "FLAT"
    assert hasattr(bpy.types, "IMPORT_SCENE_OT_legacy_gl")


def test_the_operator_refuses_unmodelled_state_and_approximates_it_with_warnings(scene, tmp_path, capfd):
    """Blending stops the operator with an ERROR naming the call and the draw, the file as it was;
    with "Approximate unmodelled state" it imports, and every warning is a WARNING report."""
    import re

    from unmodelled_cases import write_program
    program = write_program(tmp_path, "blended")
    case = program.case("blending with other factors")
    where = program.position_of(case, case.refused)
    before = _datablocks()
    with pytest.raises(RuntimeError, match=re.escape(f"{where}: {case.refused} changes the GL_TRIANGLES drawn at")):
        bpy.ops.import_scene.legacy_gl(filepath=str(program.path), keys=program.keys(case))
    assert _datablocks() == before
    capfd.readouterr()
    assert bpy.ops.import_scene.legacy_gl(filepath=str(program.path), keys=program.keys(case),
                                          approximate=True) == {"FINISHED"}
    captured = capfd.readouterr()
    reports = [line for line in (captured.out + captured.err).splitlines() if line.startswith("Warning: ")]
    assert f"Warning: {where}: {case.refused} changes the GL_TRIANGLES drawn at" in "\n".join(reports)
    assert any(line.startswith(f"Warning: {program.path}:") and "glClear ignored" in line for line in reports)
    assert len(scene.collection.children) == 1


def test_properties_survive_saving_and_loading(scene, tmp_path):
    build_scene(scene, describe(_frame(_lit_quad)), "quad.c", use_nodes=False)
    path = tmp_path / "saved.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    bpy.ops.wm.open_mainfile(filepath=str(path))
    material = next(m for m in bpy.data.materials if m.legacy_gl.is_gl)
    assert material.legacy_gl.front.shininess == 20.0
    light = next(obj for obj in bpy.data.objects if obj.legacy_gl_light.is_light)
    assert light.legacy_gl_light.index == 0 and material.legacy_gl.lights[0].light == light
    assert bpy.context.scene.legacy_gl.source == "quad.c"


# -- drawing order without the depth test -------------------------------------------------
def _triangle(gl, colour, z, offset=0.0):
    gl.glColor4f(*colour, 1.0)
    for x, y in ((-1.5, -1.2), (1.5, -1.2), (0.0, 1.2)):
        gl.glVertex3f(x + offset, y, z)


def _render_centre(scene, tmp_path, description) -> tuple:
    from legacy_gl.addon.reference import images
    build_scene(scene, description, "order.c", use_nodes=False)
    pipeline.render_png(scene, "cycles", tmp_path / "order.png")
    return tuple(images.read_png(tmp_path / "order.png")[24, 32, :3])


def _untested(description, batches_in_order):
    """As the description marks geometry drawn with GL_DEPTH_TEST off (see draw_order)."""
    for order, batch in enumerate(batches_in_order):
        batch.depth_test = False
        batch.draw_order = np.arange(len(batch.triangles)) + 10 * order
    return description


def test_without_the_depth_test_later_triangles_cover_earlier_ones(scene, tmp_path):
    def draw(gl):
        gl.glBegin(GL_TRIANGLES)
        _triangle(gl, (1.0, 0.0, 0.0), z=-2.0)   # near, drawn first
        _triangle(gl, (0.0, 0.0, 1.0), z=-8.0)   # far, drawn last: GL shows it
        gl.glEnd()
    description = describe(_frame(draw))
    assert _render_centre(scene, tmp_path, _untested(description, description.batches)) == (0, 0, 255)


def test_with_the_depth_test_the_nearer_triangle_wins(scene, tmp_path):
    def draw(gl):
        gl.glEnable(GL_DEPTH_TEST)
        gl.glBegin(GL_TRIANGLES)
        _triangle(gl, (1.0, 0.0, 0.0), z=-2.0)
        _triangle(gl, (0.0, 0.0, 1.0), z=-8.0)
        gl.glEnd()
    assert _render_centre(scene, tmp_path, describe(_frame(draw))) == (255, 0, 0)


def test_an_untested_overlay_covers_and_an_untested_background_stays_behind(scene, tmp_path):
    def draw(gl):
        gl.glShadeModel(GL_FLAT)  # three batches: background, tested, overlay
        gl.glBegin(GL_TRIANGLES)
        _triangle(gl, (0.0, 1.0, 0.0), z=-2.0)
        gl.glEnd()
        gl.glShadeModel(GL_SMOOTH)
        gl.glBegin(GL_TRIANGLES)
        _triangle(gl, (1.0, 0.0, 0.0), z=-5.0)
        gl.glEnd()
    description = describe(_frame(draw))
    background, tested = description.batches
    _untested(description, [background])
    background.draw_order = np.array([0])
    tested.draw_order = np.array([1])
    assert _render_centre(scene, tmp_path, description) == (255, 0, 0)  # the nearer background stays behind
    pipeline.empty_file()
    scene = bpy.context.scene
    description = describe(_frame(draw))
    first, later = description.batches
    first.draw_order, later.draw_order = np.array([0]), np.array([1])
    later.depth_test = False   # the far one, drawn last untested: an overlay
    assert _render_centre(scene, tmp_path, description) == (255, 0, 0)  # (tested, green would win)


def test_a_vertex_with_w_2_weighs_the_interpolation_as_gl_does(scene, tmp_path):
    """GL interpolates with weights b_i / w_i (clip w); a w = 2 vertex (glVertex4f) pulls its
    colour in less than a screen-linear blend would. The render must follow GL's formula."""
    from legacy_gl.addon.reference import images
    corners = [((-1.8, -1.3, -5.0, 1.0), (1.0, 0.0, 0.0)), ((3.6, -2.6, -10.0, 2.0), (0.0, 1.0, 0.0)),
               ((0.0, 1.3, -5.0, 1.0), (0.0, 0.0, 1.0))]

    def draw(gl):
        gl.glBegin(GL_TRIANGLES)
        for position, colour in corners:
            gl.glColor4f(*colour, 1.0)
            gl.glVertex4f(*position)
        gl.glEnd()
    build_scene(scene, describe(_frame(draw)), "w.c", use_nodes=False)
    pipeline.render_png(scene, "cycles", tmp_path / "w.png")
    picture = images.read_png(tmp_path / "w.png")[..., :3].astype(float)
    # GL: window positions of the corners (ortho -2..2 × -1.5..1.5 over 64 × 48 pixels).
    window = np.array([[(p[0] / p[3] + 2) / 4 * 64, (p[1] / p[3] + 1.5) / 3 * 48] for p, _ in corners])
    inverse_w = np.array([1.0 / p[3] for p, _ in corners])
    colours = np.array([c for _, c in corners])
    checked = 0
    for x, y in ((20.5, 20.5), (30.5, 12.5), (40.5, 8.5), (25.5, 30.5), (35.5, 15.5)):
        matrix = np.array([[*window[:, 0]], [*window[:, 1]], [1.0, 1.0, 1.0]])
        barycentric = np.linalg.solve(matrix, (x, y, 1.0))
        if barycentric.min() < 0.02:
            continue
        weights = barycentric * inverse_w
        expected = weights @ colours / weights.sum() * 255
        linear = barycentric @ colours * 255
        row = 48 - 1 - int(y)  # PNG rows run top-down
        assert np.abs(picture[row, int(x)] - expected).max() <= 1.0, (x, y, picture[row, int(x)], expected)
        assert np.abs(linear - expected).max() > 3  # the case tells the formulas apart
        checked += 1
    assert checked >= 3


def _mesh_corner_colours(mesh, name: str) -> np.ndarray:
    """A colour attribute per corner (a point attribute, shared points, read at each corner's point)."""
    attribute = mesh.attributes[name]
    values = np.empty(len(attribute.data) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    values = values.reshape(-1, 4)
    if attribute.domain == "POINT":
        points = np.empty(len(mesh.loops), dtype=np.int32)
        mesh.loops.foreach_get("vertex_index", points)
        return values[points]
    return values


def _evaluated_corner_colours(obj, name: str) -> np.ndarray:
    return _mesh_corner_colours(obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data, name)


def _baked_corner_colours(obj, name: str) -> np.ndarray:
    return _mesh_corner_colours(obj.data, name)


def test_the_node_groups_light_as_the_import_baked_it(scene):
    """Geometry nodes relight every corner from the Blender data as the numpy core did at
    import (the baked ``gl_lit``): a tiny linear attenuation (drivers must pass 5e-7
    through unchanged, not through a Bézier curve), glMaterial between vertices (each
    corner its own material), a vertex with w = 2 (lit at its undivided x, y, z) and an
    orthographic camera starting behind GL's eye with a local viewer (GL's eye, not the camera)."""
    red, grey = (1.0, 0.1, 0.1, 1.0), (0.5, 0.5, 0.5, 1.0)

    def draw(gl):
        gl.glEnable(GL_LIGHTING)
        gl.glEnable(GL_LIGHT0)
        gl.glEnable(GL_DEPTH_TEST)
        gl.glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1.0, 1.5, 1.0))
        gl.glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 5.0e-7)
        gl.glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.3)
        gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        gl.glMaterialfv(GL_FRONT, GL_SHININESS, (10.0,))
        gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, grey)
        gl.glBegin(GL_QUADS)
        for index, (x, y) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
            if index == 2:
                gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, red)
            gl.glNormal3f(0.2 * x, 0.1 * y, 1.0)
            if index == 1:
                gl.glVertex4f(2.0 * x, 2.0 * y, -0.4, 2.0)
            else:
                gl.glVertex3f(x, y, -0.2)
        gl.glEnd()

    description = describe(_frame(draw, projection=matrices.ortho(-2, 2, -1.5, 1.5, -5, 5)))
    built = build_scene(scene, description, "corners.c", use_nodes=True)
    assert built.camera["gl_eye_offset"] > 0  # the camera stands off GL's eye
    lit_objects = [obj for obj in built.objects if obj.modifiers]
    assert lit_objects and any(m.legacy_gl.material_per_corner for m in built.materials)
    assert any(INVERSE_W_ATTRIBUTE in obj.data.attributes for obj in lit_objects)
    bpy.context.evaluated_depsgraph_get()
    for obj in lit_objects:
        (modifier,) = obj.modifiers
        linear = next(item.identifier for item in modifier.node_group.interface.items_tree
                      if getattr(item, "name", "") == "Light 0 linear")
        assert modifier[linear] == pytest.approx(5.0e-7, rel=1e-6)
        baked = _baked_corner_colours(obj, "gl_lit")
        assert np.ptp(baked[:, 0]) > 0.05  # the corners differ: the test could fail
        np.testing.assert_allclose(_evaluated_corner_colours(obj, "gl_lit"), baked, atol=2e-5)
        np.testing.assert_allclose(_evaluated_corner_colours(obj, "gl_lit_over_w"),
                                   _baked_corner_colours(obj, "gl_lit_over_w"), atol=2e-5)


def test_front_face_is_a_material_property(scene):
    def draw(gl):
        gl.glFrontFace(GL_CW)
        _lit_quad(gl)

    built = build_scene(scene, describe(_frame(draw)), "cw.c", use_nodes=True)
    (material,) = built.materials
    assert material.legacy_gl.front_face == "CW" and "gl_front_face" not in material
    assert not any(node.name.startswith(gl_materials.BAKED_PREFIX) for node in material.node_tree.nodes)


# -- user clip planes -----------------------------------------------------------------------
def _clipped_strip(gl, shade_model=GL_SMOOTH):
    """A lit, two-sided quad strip with colour material and a glMaterial between vertices, cut
    by two planes (one vertex is cut by both, so it mixes all three of its triangle's vertices)."""
    gl.glShadeModel(shade_model)
    gl.glEnable(GL_LIGHTING)
    gl.glEnable(GL_LIGHT0)
    gl.glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, (1.0,))
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(GL_FRONT, GL_SHININESS, (20.0,))
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glColorMaterial(GL_FRONT, GL_DIFFUSE)
    gl.glEnable(GL_COLOR_MATERIAL)
    gl.glClipPlane(GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
    gl.glEnable(GL_CLIP_PLANE0)
    gl.glClipPlane(GL_CLIP_PLANE0 + 1, (-0.2, 1.0, 0.0, 0.5))
    gl.glEnable(GL_CLIP_PLANE0 + 1)
    gl.glBegin(GL_QUAD_STRIP)
    for i in range(5):
        x = -1.5 + 3 * i / 4
        if i == 3:
            gl.glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
        gl.glColor4f(0.5 + 0.1 * i, 0.3, 0.8 - 0.1 * i, 1.0)
        gl.glNormal3f(0.4 * x, 0.1, 1.0)
        gl.glVertex3f(x, -1.0, -5.0)
        gl.glNormal3f(0.4 * x, 0.5, 1.0)
        gl.glVertex3f(x, 1.0, -5.0 + 0.2 * x)
    gl.glEnd()


def test_clipped_corners_mix_their_source_vertices_lighting_live(scene):
    """Per vertex, a corner user clip planes made is coloured by the mix of the lit colours of
    the vertices it was made from (as GL interpolates them), never by its own lighting: baked at
    import, by the geometry-nodes group and by the numpy method alike, and still after a light
    changes (the live path). Source vertices the cut removed live on as degenerate triangles
    (no area, so no engine draws them); flat and Phong meshes need none of it."""
    from legacy_gl.addon.blender_contract import CLIP_SOURCE_ATTRIBUTES, CLIP_WEIGHTS_ATTRIBUTE
    from legacy_gl.addon.scene.clipping import mix
    from legacy_gl.addon.scene.corner_data import lit_vertex_colors
    from legacy_gl.nodes import materials, vertex_colors

    description = describe(_frame(_clipped_strip))
    three_way = False
    for batch in description.batches:
        new = batch.clipped_vertices
        assert new.any()
        three_way |= bool((np.count_nonzero(batch.clip_weights[new] > 0, axis=1) == 3).any())
        # The colours the corners are given: the sources' own lit colours (each with its own
        # material), mixed; lighting the new vertices themselves would be visibly wrong.
        own = np.zeros((len(new), 4))
        for index, setup in enumerate(batch.vertex_setups):
            own[index] = np.clip(light_vertices(setup, batch.eye_positions[[index]], batch.eye_normals[[index]],
                                                batch.colors[[index]]).front, 0, 1)
        front, _ = lit_vertex_colors(batch)
        expected = mix(own, batch.clip_sources[new], batch.clip_weights[new])
        np.testing.assert_allclose(front[new], expected, atol=1e-12)
        assert np.abs(expected - own[new]).max() > 0.01
    assert three_way  # a vertex cut by both planes mixes all three of its triangle's vertices

    built = build_scene(scene, description, "clipped.c", use_nodes=True)
    lit_objects = [o for o in built.objects if o.modifiers]
    assert lit_objects
    bpy.context.evaluated_depsgraph_get()
    baked = {}
    for obj in lit_objects:
        mesh = obj.data
        assert all(name in mesh.attributes for name in (*CLIP_SOURCE_ATTRIBUTES, CLIP_WEIGHTS_ATTRIBUTE))
        assert obj.modifiers[0].node_group.name.endswith("clipped")
        for name in ("gl_lit", "gl_lit_back"):
            np.testing.assert_allclose(_evaluated_corner_colours(obj, name), _baked_corner_colours(obj, name),
                                       atol=2e-5)
        baked[obj.name] = _baked_corner_colours(obj, "gl_lit")
    areas = np.array([p.area for obj in lit_objects for p in obj.data.polygons])
    assert 0 < np.count_nonzero(areas == 0.0) < len(areas) // 2  # the cut-away sources, drawn by no engine

    # Live: a changed light relights the sources; the clipped corners follow, by both methods.
    light = built.lights[0]
    light.legacy_gl_light.diffuse = (0.3, 0.9, 0.2, 1.0)
    light.update_tag()
    bpy.context.view_layer.update()
    for obj in lit_objects:
        material = obj.material_slots[0].material
        nodes_front = _evaluated_corner_colours(obj, "gl_lit")
        assert np.abs(nodes_front - baked[obj.name]).max() > 0.05
        numpy_front, numpy_back, mask = vertex_colors.corner_colors(obj, material, built.camera)
        np.testing.assert_allclose(nodes_front[mask], numpy_front, atol=2e-5)
        np.testing.assert_allclose(_evaluated_corner_colours(obj, "gl_lit_back")[mask], numpy_back, atol=2e-5)
        materials.install_shading(material, "GOURAUD", "NUMPY")
        np.testing.assert_allclose(_baked_corner_colours(obj, "gl_lit")[mask], numpy_front, atol=2e-6)

    for shading in ("FLAT", "PHONG"):
        other = build_scene(scene, description, f"clipped-{shading}.c", shading=shading, use_nodes=True)
        for mesh_object in other.objects:
            assert CLIP_WEIGHTS_ATTRIBUTE not in mesh_object.data.attributes
            assert all(polygon.area > 0 for polygon in mesh_object.data.polygons)
