"""Depth-tested geometry drawn onto coplanar geometry (``addon/scene/coincident.py``): GL breaks
the tie by the depth function and drawing order, Blender cannot, so the import refuses it; and
geometry that only touches, or that culling or a disabled depth test keeps apart, goes through."""
from __future__ import annotations

import pytest

from legacy_gl.addon.reference import compare, harness
from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.script.runtime.interface import NotModelledError

from command_line import legacygl

PROGRAM = r"""
#include <GL/glut.h>
static void quad(float x0, float y0, float x1, float y1) {
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(x0, y0, 0.0f); glVertex3f(x1, y0, 0.0f); glVertex3f(x1, y1, 0.0f); glVertex3f(x0, y1, 0.0f);
    glEnd();
}
static void colour(float r, float g, float b) {
    GLfloat c[] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
}
static void display(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    $DRAW
    glFlush();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(80, 80);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION); glOrtho(-1.5, 1.5, -1.5, 1.5, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""

RED, BLUE = "colour(0.9f, 0.1f, 0.1f);", "colour(0.1f, 0.2f, 0.9f);"
SPHERE = "glutSolidSphere(1.0, 16, 12);"
QUAD = "quad(-1.0f, -1.0f, 1.0f, 1.0f);"
# The same square as two triangles split along the other diagonal: coplanar, not the same triangles.
OTHER_SPLIT = ("glBegin(GL_TRIANGLES); glNormal3f(0.0f, 0.0f, 1.0f);"
               "glVertex3f(-1.0f, 1.0f, 0.0f); glVertex3f(-1.0f, -1.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f);"
               "glVertex3f(-1.0f, 1.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f); glVertex3f(1.0f, 1.0f, 0.0f);"
               "glEnd();")


def write(tmp_path, name: str, *draw: str):
    path = tmp_path / f"{name}.c"
    path.write_text(PROGRAM.replace("$DRAW", "\n    ".join(draw)))
    return path


def refusal(path) -> NotModelledError:
    with pytest.raises(NotModelledError) as raised:
        import_script(path)
    return raised.value


def begin_line(draw: str, index: int) -> int:
    """Where the ``index``-th item of $DRAW, ``draw``, calls glBegin (in quad() for QUAD)."""
    if draw == QUAD:
        return next(number for number, line in enumerate(PROGRAM.splitlines(), 1) if "glBegin(GL_QUADS)" in line)
    return item_line(index)


def item_line(index: int) -> int:
    """The line (1-based) of the ``index``-th item of $DRAW in a written program."""
    return next(number for number, line in enumerate(PROGRAM.splitlines(), 1) if "$DRAW" in line) + index


@pytest.mark.parametrize("first, second", [(SPHERE, SPHERE), (QUAD, QUAD), (QUAD, OTHER_SPLIT)])
def test_the_second_coplanar_draw_is_refused_where_mesa_keeps_the_first(tmp_path, first, second):
    red_first = write(tmp_path, "red_first", RED, first, BLUE, second)
    blue_first = write(tmp_path, "blue_first", BLUE, first, RED, second)
    # GL's frame depends on the order alone (GL_LESS keeps the first drawn where depths tie): a
    # Blender scene of the same two surfaces has no order, so it cannot match both.
    images = [harness.render_reference(path) for path in (red_first, blue_first)]
    assert compare.compare_images(images[0], images[1]).within_1 < 0.9
    for path in (red_first, blue_first):
        error = refusal(path)
        assert error.position.line == begin_line(second, 3)              # the second surface's draw
        assert f"{path.name}:{begin_line(first, 1)}:" in str(error)      # names the first one's
        assert "depth test" in str(error)


def test_the_refusal_is_exit_status_2_with_its_position_and_approximate_warns(tmp_path):
    path = write(tmp_path, "twice", RED, SPHERE, BLUE, SPHERE)
    result = legacygl("import", str(path))
    assert result.returncode == 2
    assert result.stderr.startswith(f"legacygl import: {path}:{item_line(3)}:")
    approximated = import_script(path, approximate=True)
    assert any("coplanar geometry is not modelled" in entry.text for entry in approximated.warnings())


@pytest.mark.parametrize("draw", [
    # a floor of separate quads that share edges, and two cubes side by side sharing a face's plane
    [f"quad({x:.1f}f, {y:.1f}f, {x + 0.5:.1f}f, {y + 0.5:.1f}f);" for x in (-1.0, -0.5, 0.0, 0.5)
     for y in (-1.0, -0.5, 0.0, 0.5)],
    ["glPushMatrix(); glTranslatef(-0.5f, 0.0f, 0.0f); glutSolidCube(0.8); glPopMatrix();",
     "glPushMatrix(); glTranslatef(0.5f, 0.0f, 0.0f); glutSolidCube(0.8); glPopMatrix();"],
    # the same square twice, the second with the depth test off: drawn over, in drawing order
    [RED, QUAD, "glDisable(GL_DEPTH_TEST);", BLUE, QUAD, "glEnable(GL_DEPTH_TEST);"],
    # the same square wound both ways with back faces culled: GL draws only one of them
    ["glEnable(GL_CULL_FACE);", RED, QUAD, BLUE, "glFrontFace(GL_CW);", QUAD, "glFrontFace(GL_CCW);"],
    # a square just in front of another (a separation the depth buffer resolves)
    [RED, QUAD, BLUE, "glTranslatef(0.0f, 0.0f, 0.01f);", QUAD],
])
def test_surfaces_that_only_touch_or_are_kept_apart_import(tmp_path, draw):
    path = write(tmp_path, "apart", *draw)
    result = import_script(path)
    assert not any("coplanar" in entry.text for entry in result.warnings())
    assert result.frame.primitives
