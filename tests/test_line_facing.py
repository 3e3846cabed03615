"""Lit lines have no facing: GL lights them with the front material, also under two-sided lighting.

Mesa's fixed function does (lines and points are always front-facing there), and so does the
per-fragment reference (llvmpipe's gl_FrontFacing is true on lines). The Blender side draws a
line as a thin quad, and a Phong material picks GL's back material from Blender's facing of it,
so every quad must wind as GL's front faces do, whichever way its line runs across the window
(tests/scenes/twoside_lines.c: front and back materials differ, lines in sixteen directions,
under GL_CCW and GL_CW).

The parity suite compares whole images with silhouette edges left out, and a one-pixel line is
all edge; these tests measure on the pixels where both images draw a line.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_CCW, GL_CW, GL_LIGHT0, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING,
                                      GL_LINE_LOOP, GL_LINES, GL_LINE_STRIP, GL_MODELVIEW, GL_PROJECTION)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.reference import harness
from legacy_gl.addon.scene.description import Frame, describe
from legacy_gl.addon.scene.line_geometry import line_and_point_corners, per_fragment_line_corners
from legacy_gl.addon.scene.window import window_coordinates

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "tests" / "scenes" / "twoside_lines.c"
PHONG_WITHIN_2_BAR, PHONG_MEAN_BAR = 0.995, 0.5  # the parity suite's Phong bar


def _lit_lines(front_face: int) -> GLState:
    """Lit, two-sided GL_LINES running in sixteen directions, a strip and a loop."""
    gl = GLState()
    gl.glMatrixMode(GL_PROJECTION)
    gl.gluPerspective(45.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -4.0)
    gl.glEnable(GL_LIGHTING)
    gl.glEnable(GL_LIGHT0)
    gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glFrontFace(front_face)
    angles = 2.0 * np.pi * (np.arange(16) + 0.3) / 16.0
    gl.glBegin(GL_LINES)
    for k, a in enumerate(angles):
        gl.glNormal3f(0.3, 0.2, -1.0 if k % 2 else 1.0)
        gl.glVertex3f(0.1 * np.cos(a), 0.1 * np.sin(a), 0.0)
        gl.glVertex3f(np.cos(a), np.sin(a), 0.2)
    gl.glEnd()
    for mode in (GL_LINE_STRIP, GL_LINE_LOOP):
        gl.glBegin(mode)
        for a in angles[::3]:
            gl.glVertex3f(1.2 * np.cos(a), 1.2 * np.sin(a), -0.3)
        gl.glEnd()
    return gl


def _window_areas(positions: np.ndarray, description) -> np.ndarray:
    """(T,) twice the signed window-space area of each triangle of world ``positions``."""
    world_to_eye = np.linalg.inv(description.eye_to_world)
    eye = np.c_[positions, np.ones(len(positions))] @ world_to_eye.T
    window = window_coordinates(eye, description.projection, description.viewport)[:, :2].reshape(-1, 3, 2)
    a, b, c = window[:, 0], window[:, 1], window[:, 2]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])


@pytest.mark.parametrize("front_face", (GL_CCW, GL_CW), ids=("ccw", "cw"))
def test_line_quads_wind_as_gl_front_faces_whichever_way_the_line_runs(front_face):
    state = _lit_lines(front_face)
    description = describe(Frame(state.primitives, (96, 96), (0, 0, 96, 96), (0.0, 0.0, 0.0, 0.0)))
    assert len(description.unlit_primitives) == 3
    for primitive in description.unlit_primitives:
        for positions in (per_fragment_line_corners(primitive, description).positions,
                          line_and_point_corners(primitive, description)[0]):
            areas = _window_areas(positions, description)
            drawn = np.abs(areas) > 1e-6
            assert drawn.sum() >= len(areas) - 2   # at most a degenerate pair (none here)
            front = areas[drawn] > 0 if front_face == GL_CCW else areas[drawn] < 0
            assert front.all(), f"{(~front).sum()} of {drawn.sum()} triangles wound as GL's back faces"


def _line_pixel_error(image: np.ndarray, reference: np.ndarray) -> tuple[float, float, int]:
    """(share within 2 levels, mean |a-b|, count) over the pixels both images draw (not the
    clear colour); where only one draws, rasterisation differs, not lighting."""
    image, reference = image[..., :3].astype(int), reference[..., :3].astype(int)
    background = reference[0, 0]
    both = (np.abs(image - background).max(axis=-1) > 0) & (np.abs(reference - background).max(axis=-1) > 0)
    difference = np.abs(image - reference)[both]
    return float((difference.max(axis=-1) <= 2).mean()), float(difference.mean()), int(both.sum())


# Lines whose lighting is the same at every fragment (a directional light, diffuse only, one
# normal per line), so the per-vertex and per-fragment equations give one colour and only the
# material each picks can differ: front red, back blue; half the normals face away from the light.
CONSTANT_LINES = r"""
#include <GL/glut.h>
#include <math.h>
static void fan(float x)
{
    glBegin(GL_LINES);
    for (int k = 0; k < 16; k++) {
        float a = 6.2831853f * (k + 0.3f) / 16.0f, side = (k % 2) ? -1.0f : 1.0f;
        glNormal3f(0.6f * side, 0.0f, 0.8f * side);
        glVertex3f(x + 0.1f * cosf(a), 0.1f * sinf(a), 0.0f);
        glVertex3f(x + 0.8f * cosf(a), 0.8f * sinf(a), 0.0f);
    }
    glEnd();
}
void display(void)
{
    GLfloat light[] = {0.6f, 0.0f, 0.8f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glFrontFace(GL_CCW);
    fan(-0.9f);
    glFrontFace(GL_CW);
    fan(0.9f);
    glFlush();
}
int main(int argc, char **argv)
{
    GLfloat red[] = {0.9f, 0.1f, 0.1f, 1.0f}, blue[] = {0.1f, 0.2f, 0.9f, 1.0f};
    GLfloat dark_red[] = {0.2f, 0.0f, 0.0f, 1.0f}, dark_blue[] = {0.0f, 0.0f, 0.2f, 1.0f};
    GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(160, 80);
    glutCreateWindow("constant_lines");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.8, 1.8, -0.9, 0.9, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
    glMaterialfv(GL_FRONT, GL_EMISSION, dark_red);
    glMaterialfv(GL_BACK, GL_EMISSION, dark_blue);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def test_the_phong_reference_lights_lines_with_the_front_material_as_mesa_fixed_function_does(tmp_path):
    scene = tmp_path / "constant_lines.c"
    scene.write_text(CONSTANT_LINES)
    fixed_function = harness.render_reference(scene)
    per_fragment = harness.render_reference(scene, phong=True)
    within_2, mean, count = _line_pixel_error(per_fragment, fixed_function)
    print(f"\nreference, per fragment against fixed function on {count} line pixels: "
          f"within 2 {within_2 * 100:.3f} %, mean {mean:.3f}")
    assert count > 500
    assert within_2 == 1.0
    # and fixed function shows no back material on a line: no pixel is more blue than red
    drawn = fixed_function[..., :3].astype(int)
    assert (drawn[..., 2] <= drawn[..., 0]).all()


@pytest.fixture(scope="module")
def phong_renders(tmp_path_factory):
    from legacy_gl.cli import batch_render
    folder = tmp_path_factory.mktemp("line_facing")
    results = {}
    for engine in ("cycles", "eevee"):
        job = {"script": str(SCENE), "keys": "", "clicks": 0, "shading": "PHONG", "use_nodes": None,
               "engine": engine, "output": str(folder / f"phong-{engine}.png")}
        results[engine] = batch_render.render_batch([job], module="blender_batch",
                                                    python_path=(ROOT / "tests",))[0]
    return results


@pytest.mark.parametrize("engine", ("cycles", "eevee"))
def test_phong_lines_take_the_front_material_as_the_reference_does(phong_renders, engine):
    from legacy_gl.addon.reference import images
    outcome = phong_renders[engine]
    assert "error" not in outcome, outcome.get("error")
    image = images.read_png(Path(outcome["output"]))
    within_2, mean, count = _line_pixel_error(image, harness.render_reference(SCENE, phong=True))
    print(f"\nPhong {engine} against the per-fragment reference on {count} line pixels: "
          f"within 2 {within_2 * 100:.3f} %, mean {mean:.3f}")
    assert count > 1000
    assert within_2 >= PHONG_WITHIN_2_BAR and mean <= PHONG_MEAN_BAR
