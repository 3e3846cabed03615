"""Corners of one GL vertex share a mesh point (``corner_data.shared_points``), so the
geometry-nodes lighting runs once per vertex instead of once per corner.

Exactness: the lit colours of every corner, as the evaluated mesh holds them (a point's
colour read at each of its corners), are bit-identical to those of the corner path (a
point per corner, as before), on scenes with strips, fans, two-sided lighting, colour
material, per-vertex materials, user clip planes and flat shading; the numpy method lights
the shared points as the geometry nodes do.
"""
from __future__ import annotations

from pathlib import Path

import bpy
import numpy as np
import pytest

from legacy_gl.addon.blender_contract import (COLOR_ATTRIBUTE, INVERSE_W_ATTRIBUTE, LIT_ATTRIBUTE, LIT_ATTRIBUTES,
                                             LIT_BACK_ATTRIBUTE, NORMAL_ATTRIBUTE)
from legacy_gl.addon.scene import corner_data as corner_data_module
from legacy_gl.addon.scene.corner_data import shared_points
from legacy_gl.nodes import materials as node_materials
from legacy_gl.operators import pipeline, scene_builder

ROOT = Path(__file__).resolve().parents[1]
SCENES = [ROOT / "examples" / "light.c", ROOT / "examples" / "movelight.c", ROOT / "examples" / "tent.c",
          ROOT / "tests" / "scenes" / "arrays_strips.c", ROOT / "tests" / "scenes" / "twoside.c",
          ROOT / "tests" / "scenes" / "colormaterial.c", ROOT / "tests" / "scenes" / "clipsphere.c",
          ROOT / "tests" / "scenes" / "spotlights.c", ROOT / "tests" / "scenes" / "arrays_mesh.c",
          ROOT / "tests" / "scenes" / "lightspaces.c", ROOT / "tests" / "scenes" / "fog_linear.c"]


def _per_corner(mesh, name: str) -> np.ndarray | None:
    attribute = mesh.attributes.get(name)
    if attribute is None:
        return None
    values = np.empty(len(attribute.data) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    values = values.reshape(-1, 4)
    if attribute.domain == "POINT":
        points = np.empty(len(mesh.loops), dtype=np.int32)
        mesh.loops.foreach_get("vertex_index", points)
        return values[points]
    assert attribute.domain == "CORNER"
    return values


def _lit_corners(path: Path, shared: bool, method: str = "GEOMETRY_NODES", shading: str = "AUTO") -> list:
    """Per lit object: (points, corners, gl_lit per corner, gl_lit_back per corner or None)."""
    pipeline.empty_file()
    original = corner_data_module.shared_points
    if not shared:
        corner_data_module.shared_points = lambda *_: None
    try:
        built = scene_builder.import_into(bpy.context.scene, path, shading=shading, approximate=True)
    finally:
        corner_data_module.shared_points = original
    if method != "GEOMETRY_NODES":
        for material in built.materials:
            node_materials.install_shading(material, material[node_materials.MODE_PROPERTY], method)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    result = []
    for obj in built.objects:
        if obj.type != "MESH" or NORMAL_ATTRIBUTE not in obj.data.attributes:
            continue
        mesh = obj.evaluated_get(depsgraph).data
        result.append((len(mesh.vertices), len(mesh.loops), _per_corner(mesh, LIT_ATTRIBUTE),
                       _per_corner(mesh, LIT_BACK_ATTRIBUTE)))
    return result


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_shared_points_light_every_corner_bit_identically(path):
    shared, per_corner = _lit_corners(path, shared=True), _lit_corners(path, shared=False)
    assert len(shared) == len(per_corner) and shared
    for (points, corners, lit, back), (corner_points, corner_count, corner_lit, corner_back) in zip(shared, per_corner):
        assert corners == corner_count and corner_points == corner_count and points <= corners
        np.testing.assert_array_equal(lit, corner_lit)
        assert (back is None) == (corner_back is None)
        if back is not None:
            np.testing.assert_array_equal(back, corner_back)


@pytest.mark.parametrize("path", [ROOT / "examples" / "light.c", ROOT / "examples" / "movelight.c"],
                         ids=lambda p: p.stem)
def test_smooth_strips_light_each_vertex_once(path):
    per_corner, shared = _lit_corners(path, shared=False), _lit_corners(path, shared=True)
    points, corners = sum(item[0] for item in shared), sum(item[1] for item in shared)
    assert points < corners / 2  # strips and meshes repeat vertices: a point for several corners
    depsgraph = bpy.context.evaluated_depsgraph_get()
    for obj in bpy.context.scene.objects:  # the shared build: its group lit the points
        if obj.modifiers:
            assert obj.evaluated_get(depsgraph).data.attributes[LIT_ATTRIBUTE].domain == "POINT"
    assert sum(item[0] for item in per_corner) == corners


def test_flat_shading_keeps_a_point_per_corner():
    for points, corners, _, _ in _lit_corners(ROOT / "examples" / "light.c", shared=True, shading="FLAT"):
        assert points == corners


def test_numpy_method_lights_shared_points_as_the_nodes_do():
    path = ROOT / "examples" / "light.c"
    nodes = _lit_corners(path, shared=True)
    numpy = _lit_corners(path, shared=True, method="NUMPY")
    assert len(nodes) == len(numpy) and nodes[0][0] < nodes[0][1]
    for (_, _, lit, _), (_, _, numpy_lit, _) in zip(nodes, numpy):
        assert np.abs(lit - numpy_lit).max() < 2e-4  # float32 nodes against the float64 core


def test_the_numpy_method_lights_each_shared_point_once_with_the_per_corner_result():
    from legacy_gl.nodes import vertex_colors
    path = ROOT / "examples" / "light.c"
    per_corner = _lit_corners(path, shared=False, method="NUMPY")
    shared = _lit_corners(path, shared=True, method="NUMPY")
    for (_, _, corner_lit, _), (_, _, lit, _) in zip(per_corner, shared):
        np.testing.assert_array_equal(lit, corner_lit)
    for obj in bpy.context.scene.objects:
        if obj.type != "MESH" or NORMAL_ATTRIBUTE not in obj.data.attributes:
            continue
        material = obj.material_slots[0].material
        _, _, lit_corners = vertex_colors.corner_colors(obj, material, bpy.context.scene.camera)
        points = np.empty(len(obj.data.loops), dtype=np.int32)
        obj.data.loops.foreach_get("vertex_index", points)
        assert len(lit_corners) == len(np.unique(points[lit_corners])) == len(obj.data.vertices)


def test_a_degenerate_strip_triangle_gets_points_of_its_own():
    # Triangles (0, 1, 2), (1, 1, 2) (a strip's joint naming vertex 1 twice) and (2, 1, 3).
    points = shared_points(np.array([0, 1, 2, 1, 1, 2, 2, 1, 3]), 4)
    triangles = points.reshape(-1, 3)
    assert list(triangles[0]) == [0, 1, 2] and list(triangles[2]) == [2, 1, 3]
    assert len(set(triangles[1].tolist())) == 3 and set(triangles[1].tolist()).isdisjoint(range(4))


RATIONAL_STRIP = r"""
#include <GL/glut.h>
void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    GLfloat light_position[] = { 1.0, 2.0, 3.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    GLfloat red[] = { 0.9, 0.1, 0.1, 1.0 };
    GLfloat blue[] = { 0.1, 0.2, 0.9, 1.0 };
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        if (i % 4 == 0)  /* a batch per setup; a batch's corners of the other setup: per-corner materials */
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, i ? red : blue);
        glNormal3f(0.1 * i, 0.3, 1.0);
        float x = -1.5 + 0.4 * i, y = (i % 2) ? 0.8 : -0.8;
        if (i % 4 == 1)
            glVertex4f(2.0 * x, 2.0 * y, -8.0, 2.0);
        else
            glVertex3f(x, y, -4.0);
    }
    glEnd();
    glFlush();
}
void init(void)
{
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
}
void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(120, 100);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""


def test_w_other_than_1_and_per_vertex_materials_on_shared_points(tmp_path):
    path = tmp_path / "rational_strip.c"
    path.write_text(RATIONAL_STRIP)
    colours, counts = {}, {}
    for shared in (True, False):
        lit = _lit_corners(path, shared=shared)
        counts[shared] = [(points, corners) for points, corners, _, _ in lit]
        objects = [obj for obj in bpy.context.scene.objects if obj.type == "MESH"]
        meshes = [obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data for obj in objects]
        assert all(INVERSE_W_ATTRIBUTE in mesh.attributes for mesh in meshes)
        assert any(obj.active_material.legacy_gl.material_per_corner for obj in objects)
        colours[shared] = [{name: _per_corner(mesh, name) for name in LIT_ATTRIBUTES} for mesh in meshes]
    # Two batches (one per setup) of 2 and 4 strip triangles over 4 and 6 vertices.
    assert counts[True] == [(4, 6), (6, 12)] and counts[False] == [(6, 6), (12, 12)]
    for shared, per_corner in zip(colours[True], colours[False]):
        for name in LIT_ATTRIBUTES:  # front, back, and both over w
            assert shared[name] is not None, name
            np.testing.assert_array_equal(shared[name], per_corner[name])
        assert not np.array_equal(shared[LIT_ATTRIBUTE], shared[LIT_BACK_ATTRIBUTE])


def test_an_input_written_per_corner_later_moves_the_lighting_back_to_corners():
    """A GL input rewritten on corners (a table's face colours, say) may differ between the
    corners of a point: the lighting then runs per corner, on the same values, to the same bits."""
    (before,) = _lit_corners(ROOT / "examples" / "light.c", shared=True)
    (obj,) = [obj for obj in bpy.context.scene.objects if obj.type == "MESH"]
    mesh = obj.data
    colours = _per_corner(mesh, COLOR_ATTRIBUTE)
    mesh.attributes.remove(mesh.attributes[COLOR_ATTRIBUTE])
    mesh.color_attributes.new(COLOR_ATTRIBUTE, "FLOAT_COLOR", "CORNER").data.foreach_set("color", colours.ravel())
    material = obj.active_material
    node_materials.install_shading(material, material[node_materials.MODE_PROPERTY])
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    assert evaluated.attributes[LIT_ATTRIBUTE].domain == "CORNER"
    np.testing.assert_array_equal(_per_corner(evaluated, LIT_ATTRIBUTE), before[2])


def test_the_numpy_method_lights_in_blocks_as_it_lights_at_once(monkeypatch):
    from legacy_gl.nodes import vertex_colors
    _lit_corners(ROOT / "examples" / "light.c", shared=True, method="NUMPY")
    obj = next(o for o in bpy.context.scene.objects if o.type == "MESH" and NORMAL_ATTRIBUTE in o.data.attributes)
    material, camera = obj.material_slots[0].material, bpy.context.scene.camera
    monkeypatch.setattr(vertex_colors, "LIGHTING_BLOCK", 1 << 30)
    whole = vertex_colors.corner_colors(obj, material, camera)
    monkeypatch.setattr(vertex_colors, "LIGHTING_BLOCK", 11)  # many blocks, the last one short
    assert len(whole[2]) > 11 * 3 and len(whole[2]) % 11
    blocks = vertex_colors.corner_colors(obj, material, camera)
    np.testing.assert_array_equal(blocks[0], whole[0])
    np.testing.assert_array_equal(blocks[2], whole[2])
