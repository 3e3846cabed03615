"""Evaluators: Mesa's float32 Bézier schemes (every branch of its de Casteljau), the library's
entry points (state, queries, errors, display lists, the attribute stack), and Mesa's feedback
of patches of every order pair that picks a different de Casteljau branch.

The scenes eval_bezmesh.c and eval_curves.c are checked against Mesa's feedback and rendered
in both engines by test_import_vs_mesa and test_blender_parity; here the pieces are pinned."""
from __future__ import annotations

from math import comb

import numpy as np
import pytest

from legacy_gl.addon.gl import bezier
from legacy_gl.addon.script.libraries.declarations import header_constant
from legacy_gl.addon.script.runtime.interface import NotModelledError
from test_script_gl import ArrayPointer as Arr, Session

GL = {name: header_constant("gl.h", name) for name in (
    "GL_MAP1_VERTEX_3", "GL_MAP1_COLOR_4", "GL_MAP2_VERTEX_3", "GL_MAP2_VERTEX_4", "GL_MAP2_NORMAL",
    "GL_MAP2_TEXTURE_COORD_2", "GL_AUTO_NORMAL", "GL_COEFF", "GL_ORDER", "GL_DOMAIN", "GL_MAP1_GRID_DOMAIN",
    "GL_MAP2_GRID_SEGMENTS", "GL_MAX_EVAL_ORDER", "GL_EVAL_BIT", "GL_ENABLE_BIT", "GL_POINT", "GL_LINE",
    "GL_FILL", "GL_INVALID_VALUE", "GL_INVALID_ENUM", "GL_COMPILE", "GL_COMPILE_AND_EXECUTE", "GL_TRIANGLES",
    "GL_POINTS")}
ORDER_PAIRS = ((2, 2), (2, 4), (4, 2), (3, 3), (3, 5), (5, 3), (4, 4), (2, 5))


def _net(uorder: int, vorder: int, dim: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, (uorder, vorder, dim)).astype(np.float32)


def _bernstein(n: int, t: np.ndarray) -> np.ndarray:
    return np.stack([comb(n - 1, i) * t ** i * (1 - t) ** (n - 1 - i) for i in range(n)], axis=1)


def _exact(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    net = net.astype(np.float64)
    return np.einsum("si,sj,ijk->sk", _bernstein(net.shape[0], u), _bernstein(net.shape[1], v), net)


def _exact_partials(net: np.ndarray, u: np.ndarray, v: np.ndarray):
    net = net.astype(np.float64)
    n, m = net.shape[:2]
    du = (n - 1) * np.einsum("si,sj,ijk->sk", _bernstein(n - 1, u), _bernstein(m, v), net[1:] - net[:-1])
    dv = (m - 1) * np.einsum("si,sj,ijk->sk", _bernstein(n, u), _bernstein(m - 1, v), net[:, 1:] - net[:, :-1])
    return du, dv


@pytest.mark.parametrize("orders", ORDER_PAIRS)
def test_both_schemes_evaluate_the_patch_and_de_casteljau_its_tangent_directions(orders):
    net = _net(*orders, 3, seed=sum(orders))
    u = np.linspace(-0.25, 1.25, 13, dtype=np.float32)
    v = np.linspace(1.1, -0.1, 13, dtype=np.float32)
    exact = _exact(net, u.astype(np.float64), v.astype(np.float64))
    horner = bezier.horner_patch(net, u, v)
    point, du, dv = bezier.de_casteljau_patch(net, u, v)
    assert horner.dtype == point.dtype == np.float32
    assert np.abs(horner - exact).max() < 2e-5 and np.abs(point - exact).max() < 2e-5
    exact_du, exact_dv = _exact_partials(net, u.astype(np.float64), v.astype(np.float64))
    for ours, theirs in ((du, exact_du), (dv, exact_dv)):      # parallel, same sense (Mesa omits the scale)
        cosine = (ours * theirs).sum(axis=1) / np.linalg.norm(ours, axis=1) / np.linalg.norm(theirs, axis=1)
        assert cosine.min() > 1 - 1e-5, cosine


def test_the_schemes_round_as_float32_code_does():
    """Horner and de Casteljau give different float32 points (Mesa uses the second only for
    GL_AUTO_NORMAL): each must be the float32 scheme itself, not a float64 result rounded."""
    net = _net(4, 4, 3, seed=7)
    u = np.linspace(0.0, 1.0, 41, dtype=np.float32)
    v = np.linspace(0.0, 1.0, 41, dtype=np.float32)[::-1].copy()
    horner = bezier.horner_patch(net, u, v)
    point, _, _ = bezier.de_casteljau_patch(net, u, v)
    rounded = _exact(net, u.astype(np.float64), v.astype(np.float64)).astype(np.float32)
    assert (horner != point).any()
    assert (horner != rounded).any() and (point != rounded).any()


def test_curves_follow_horner_with_mesa_s_binomials():
    points = _net(1, 6, 4, seed=3)[0]
    t = np.linspace(-0.5, 1.5, 9, dtype=np.float32)
    exact = _bernstein(6, t.astype(np.float64)) @ points.astype(np.float64)
    assert np.abs(bezier.horner_curve(list(points), t) - exact).max() < 1e-4
    assert np.array_equal(bezier.horner_curve([points[0]], t), np.tile(points[0], (9, 1)))


def test_auto_normals_of_a_rational_patch_are_the_projected_surface_s():
    net = _net(3, 3, 4, seed=11)
    net[..., 3] = np.abs(net[..., 3]) + 0.5
    u = np.linspace(0.1, 0.9, 5, dtype=np.float32)
    point, du, dv = bezier.de_casteljau_patch(net, u, u[::-1].copy())
    normals = bezier.auto_normals(point, du, dv)
    h = 1e-3
    surface = lambda a, b: _exact(net, a, b)[:, :3] / _exact(net, a, b)[:, 3:]   # noqa: E731
    a, b = u.astype(np.float64), u[::-1].astype(np.float64)
    cross = np.cross(surface(a + h, b) - surface(a - h, b), surface(a, b + h) - surface(a, b - h))
    cross /= np.linalg.norm(cross, axis=1, keepdims=True)
    assert np.abs(normals - cross).max() < 1e-3
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)


# ---- the library -------------------------------------------------------------------------

PATCH = [float(np.float32(x)) for x in np.linspace(-1.0, 1.0, 27)]   # a 3x3 net of 3-vectors


def _session_with_patch() -> Session:
    session = Session()
    session.call("glMap2f", GL["GL_MAP2_VERTEX_3"], 0.0, 1.0, 9, 3, 0.0, 2.0, 3, 3, Arr(PATCH))
    session.call("glEnable", GL["GL_MAP2_VERTEX_3"])
    return session


def test_glgetmap_answers_the_map_as_mesa_keeps_it():
    session = _session_with_patch()
    coefficients, orders, domain, rounded = Arr([0.0] * 27), Arr([0.0] * 2), Arr([0.0] * 4), Arr([0] * 4)
    session.call("glGetMapfv", GL["GL_MAP2_VERTEX_3"], GL["GL_COEFF"], coefficients)
    session.call("glGetMapdv", GL["GL_MAP2_VERTEX_3"], GL["GL_ORDER"], orders)
    session.call("glGetMapfv", GL["GL_MAP2_VERTEX_3"], GL["GL_DOMAIN"], domain)
    session.call("glGetMapiv", GL["GL_MAP2_VERTEX_3"], GL["GL_DOMAIN"], rounded)
    assert coefficients.values == PATCH and orders.values == [3.0, 3.0]
    assert domain.values == [0.0, 1.0, 0.0, 2.0] and rounded.values == [0, 1, 0, 2]
    default = Arr([9.0] * 3)
    session.call("glGetMapfv", GL["GL_MAP1_COLOR_4"], GL["GL_ORDER"], default)
    assert default.values == [1.0, 9.0, 9.0]        # GL's default map: order 1
    grid, segments, most = Arr([9.0] * 2), Arr([9] * 2), Arr([0])
    session.call("glMapGrid2f", 5, 0.0, 1.0, 7, 0.5, 1.0)
    session.call("glGetFloatv", GL["GL_MAP1_GRID_DOMAIN"], grid)
    session.call("glGetIntegerv", GL["GL_MAP2_GRID_SEGMENTS"], segments)
    session.call("glGetIntegerv", GL["GL_MAX_EVAL_ORDER"], most)
    assert grid.values == [0.0, 1.0] and segments.values == [5, 7] and most.values == [30]
    assert session.call("glIsEnabled", GL["GL_MAP2_VERTEX_3"]) == 1
    assert session.call("glIsEnabled", GL["GL_AUTO_NORMAL"]) == 0


@pytest.mark.parametrize("call, code", [
    (("glMap2f", "GL_MAP2_VERTEX_3", 1.0, 1.0, 9, 3, 0.0, 1.0, 3, 3), "GL_INVALID_VALUE"),   # empty domain
    (("glMap2f", "GL_MAP2_VERTEX_3", 0.0, 1.0, 9, 0, 0.0, 1.0, 3, 3), "GL_INVALID_VALUE"),   # order 0
    (("glMap2f", "GL_MAP2_VERTEX_3", 0.0, 1.0, 9, 31, 0.0, 1.0, 3, 3), "GL_INVALID_VALUE"),  # past 30
    (("glMap2f", "GL_MAP2_VERTEX_3", 0.0, 1.0, 9, 3, 0.0, 1.0, 2, 3), "GL_INVALID_VALUE"),   # stride < 3
    (("glMap2f", "GL_MAP1_VERTEX_3", 0.0, 1.0, 9, 3, 0.0, 1.0, 3, 3), "GL_INVALID_ENUM"),    # a 1D target
    (("glMapGrid2f", 0, 0.0, 1.0, 3, 0.0, 1.0), "GL_INVALID_VALUE"),
    (("glEvalMesh1", "GL_FILL", 0, 3), "GL_INVALID_ENUM"),
])
def test_invalid_calls_are_gl_errors_and_change_nothing(call, code):
    session = _session_with_patch()
    name, *args = call
    args = [GL.get(a, a) if isinstance(a, str) else a for a in args]
    session.call(name, *args, *([Arr(PATCH * 2)] if name == "glMap2f" else []))
    assert session.gl.state.errors[-1].code == GL[code]
    orders = Arr([0.0, 0.0])
    session.call("glGetMapfv", GL["GL_MAP2_VERTEX_3"], GL["GL_ORDER"], orders)
    assert orders.values == [3.0, 3.0]


def test_evaluated_attributes_do_not_become_current_and_mesh_counts_follow_mesa():
    session = _session_with_patch()
    session.call("glMap2f", GL["GL_MAP2_NORMAL"], 0.0, 1.0, 9, 3, 0.0, 2.0, 3, 3, Arr(PATCH))
    session.call("glEnable", GL["GL_MAP2_NORMAL"])
    session.call("glNormal3f", 0.0, 1.0, 0.0)
    session.call("glMapGrid2f", 4, 0.0, 1.0, 3, 0.0, 2.0)
    session.call("glEvalMesh2", GL["GL_FILL"], 0, 4, 0, 3)
    session.call("glEvalMesh2", GL["GL_LINE"], 1, 4, 0, 3)
    session.call("glEvalMesh2", GL["GL_POINT"], 0, 4, 2, 3)
    primitives = session.gl.state.primitives
    # GL_FILL: a strip of 2 (n + 1) vertices per row; GL_LINE: rows, then columns; GL_POINT: one
    assert [len(p.positions) for p in primitives] == [10] * 3 + [4] * 4 + [4] * 4 + [10]
    assert session.gl.state.current_normal == (0.0, 1.0, 0.0)
    assert not np.allclose(primitives[0].normals, (0.0, 1.0, 0.0))
    session.call("glDisable", GL["GL_MAP2_VERTEX_3"])
    session.call("glEvalMesh2", GL["GL_FILL"], 0, 4, 0, 3)        # no vertex map: nothing drawn
    assert len(session.gl.state.primitives) == 12


def test_the_grid_is_walked_by_adding_du_in_float32():
    session = Session()
    line = [float(np.float32(x)) for x in (0.0, 0.0, 0.0, 1.0, 0.0, 0.0)]
    session.call("glMap1f", GL["GL_MAP1_VERTEX_3"], 0.0, 1.0, 3, 2, Arr(line))
    session.call("glEnable", GL["GL_MAP1_VERTEX_3"])
    session.call("glMapGrid1f", 10, 0.0, 1.0)
    session.call("glEvalMesh1", GL["GL_POINT"], 3, 10)
    xs = session.gl.state.primitives[-1].positions[:, 0]
    step = np.float32(0.1)
    walked = [np.float32(np.float32(3) * step)]
    for _ in range(7):
        walked.append(np.float32(walked[-1] + step))
    assert xs.tolist() == [float(x) for x in walked]
    assert xs[-1] != np.float32(1.0)        # 0.3 + 7 x 0.1 in float32 is not 1: i / n would be


def test_a_list_keeps_the_points_glmap_had_and_grids_run_as_the_list_runs():
    session = Session()
    points = Arr([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    session.call("glNewList", 1, GL["GL_COMPILE"])
    session.call("glMap1f", GL["GL_MAP1_VERTEX_3"], 0.0, 1.0, 3, 2, points)
    session.call("glEvalMesh1", GL["GL_POINT"], 0, 2)
    session.call("glEndList")
    points.values[3] = 4.0
    session.call("glEnable", GL["GL_MAP1_VERTEX_3"])
    session.call("glMapGrid1f", 2, 0.0, 1.0)
    session.call("glCallList", 1)
    assert session.gl.state.primitives[-1].positions[:, 0].tolist() == [0.0, 0.5, 1.0]


def test_glpopattrib_restores_the_evaluator_enables_and_grids():
    session = _session_with_patch()
    session.call("glPushAttrib", GL["GL_EVAL_BIT"])
    session.call("glDisable", GL["GL_MAP2_VERTEX_3"])
    session.call("glEnable", GL["GL_AUTO_NORMAL"])
    session.call("glMapGrid2f", 6, 0.0, 1.0, 6, 0.0, 1.0)
    session.call("glPopAttrib")
    segments = Arr([0, 0])
    session.call("glGetIntegerv", GL["GL_MAP2_GRID_SEGMENTS"], segments)
    assert segments.values == [1, 1]
    assert session.call("glIsEnabled", GL["GL_MAP2_VERTEX_3"]) == 1
    assert session.call("glIsEnabled", GL["GL_AUTO_NORMAL"]) == 0


def test_what_mesa_does_differently_is_refused():
    session = _session_with_patch()
    session.call("glNewList", 1, GL["GL_COMPILE_AND_EXECUTE"])
    with pytest.raises(NotModelledError, match="GL_COMPILE_AND_EXECUTE"):
        session.call("glEvalMesh2", GL["GL_FILL"], 0, 1, 0, 1)
    session.call("glEndList")
    session.call("glMap2f", GL["GL_MAP2_VERTEX_3"], 0.0, 1.0, 3, 1, 0.0, 1.0, 3, 3, Arr(PATCH))
    session.call("glEnable", GL["GL_AUTO_NORMAL"])
    with pytest.raises(NotModelledError, match="order 1"):
        session.call("glEvalCoord2f", 0.5, 0.5)
    session.call("glBegin", GL["GL_TRIANGLES"])
    with pytest.raises(NotModelledError, match="between glBegin and glEnd"):
        session.call("glEvalMesh2", GL["GL_FILL"], 0, 1, 0, 1)


def test_texture_coordinate_maps_are_kept_and_harmless():
    session = _session_with_patch()
    session.call("glMap2f", GL["GL_MAP2_TEXTURE_COORD_2"], 0.0, 1.0, 4, 2, 0.0, 1.0, 2, 2, Arr(PATCH[:8]))
    session.call("glEnable", GL["GL_MAP2_TEXTURE_COORD_2"])
    assert "ignored" in session.context.log[-1].text
    session.call("glEvalCoord2f", 0.5, 0.5)      # outside glBegin/glEnd: no vertex
    orders = Arr([0.0, 0.0])
    session.call("glGetMapfv", GL["GL_MAP2_TEXTURE_COORD_2"], GL["GL_ORDER"], orders)
    assert orders.values == [2.0, 2.0]


# ---- against Mesa ------------------------------------------------------------------------

PATCHES_PROGRAM = r"""
#include <GL/glut.h>
static GLfloat net[6][6][4];
static const int orders[][2] = {%(orders)s};
void display(void)
{
    GLfloat light[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -8.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    for (int k = 0; k < (int) (sizeof orders / sizeof orders[0]); k++) {
        int uo = orders[k][0], vo = orders[k][1];
        for (int i = 0; i < uo; i++)
            for (int j = 0; j < vo; j++) {
                net[i][j][0] = -0.6f + 1.2f * i / (uo - 1) + 0.05f * ((i * 7 + j * 3 + k) %% 5);
                net[i][j][1] = -0.6f + 1.2f * j / (vo - 1) - 0.04f * ((i * 3 + j * 5 + k) %% 4);
                net[i][j][2] = 0.4f * ((i + 2 * j + k) %% 3) - 0.4f;
                net[i][j][3] = 1.0f + 0.5f * ((i + j + k) %% 2);
            }
        glPushMatrix();
        glTranslatef(-3.0f + 1.6f * (k %% 4), k < 4 ? 1.0f : -1.0f, 0.0f);
        glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
        glMap2f(k %% 2 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3, 0.0f, 1.0f, 24, uo, 0.0f, 1.0f,
                k %% 2 ? 4 : 4, vo, &net[0][0][0]);
        glEnable(k %% 2 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3);
        glMapGrid2f(7, 0.0f, 1.0f, 5, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 7, 0, 5);
        glDisable(GL_MAP2_VERTEX_4);
        glDisable(GL_MAP2_VERTEX_3);
        glPopMatrix();
    }
    glFlush();
}
void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-2.0, 2.0, -1.0, 1.0, 4.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 100);
    glutCreateWindow("patches");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""


def test_auto_normal_patches_of_every_branch_match_mesa_s_feedback(tmp_path):
    """Each order pair takes another branch of Mesa's de Casteljau (and rational maps its
    projected derivatives): the lit colours show the normals, the positions the points."""
    from legacy_gl.addon.reference.harness import reference_feedback
    from legacy_gl.addon.reference.import_check import check_frame
    from legacy_gl.addon.script.importer import import_script
    path = tmp_path / "patches.c"
    path.write_text(PATCHES_PROGRAM % {"orders": ", ".join(f"{{{u}, {v}}}" for u, v in ORDER_PAIRS)})
    frame = import_script(path).frame
    check = check_frame(frame, list(reference_feedback(path, "", 0)))
    print(check.summary())
    assert check.counts_match and check.compared == len(ORDER_PAIRS) * 5 * 14, check.summary()
    assert check.max_position_error <= 1e-5 and check.max_color_error <= 1e-5, check.summary()
