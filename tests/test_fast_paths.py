"""The speed work's fast paths give what the paths they short-cut give, bit for bit.

* the terminator screen (``terminator.primitives_to_check``): the import's warnings with the
  screen equal the warnings with every primitive checked, on scenes with and without
  terminator vertices.
* vectorised loops (``c.compile_vector_loop``, ``runtime.vector_loop``, ``gl_vertex_loop``): every
  recorded array (positions, normals, colours, setups), the log and every error (message and
  position) equal the scalar loop's, on loops that exercise each operation, the normal of the
  previous iteration, chunk boundaries with vertices recorded one by one before and after, and
  the step budget, the memory limit and faults, where the fast path must hand over to the scalar
  loop; and the loops meant to run vectorised do.
* corners per vertex (``corner_data.SharedCornerData``): the fields written on the mesh points
  from the per-vertex values equal the per-corner arrays taken to the points (that the per-corner
  arrays are the ones before is ``tests/benchmarks/description_digest.py``'s to show).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from legacy_gl.addon.lighting import terminator
from legacy_gl.addon.script import importer
from legacy_gl.addon.script.c import program
from legacy_gl.addon.script.runtime import vector_loop
from legacy_gl.addon.script.runtime.interface import ScriptError
from test_terminator import terminator_program

ROOT = Path(__file__).resolve().parents[1]
SCENES = [ROOT / "examples" / "light.c", ROOT / "examples" / "movelight.c", ROOT / "tests" / "scenes" / "twoside.c",
          ROOT / "tests" / "scenes" / "spotlights.c", ROOT / "tests" / "scenes" / "localviewer.c",
          ROOT / "tests" / "scenes" / "scales.c", ROOT / "tests" / "scenes" / "directional.c"]


def _warnings(path) -> list[tuple]:
    return [(entry.text, entry.position) for entry in importer.import_script(path).warnings()]


def _screened_and_not(monkeypatch, path) -> tuple[list, list]:
    screened = _warnings(path)
    with monkeypatch.context() as patch:
        patch.setattr(terminator, "primitives_to_check", lambda primitives: [True] * len(primitives))
        unscreened = _warnings(path)
    return screened, unscreened


@pytest.mark.parametrize("path", SCENES, ids=lambda path: path.name)
def test_terminator_screen_keeps_every_warning(monkeypatch, path):
    screened, unscreened = _screened_and_not(monkeypatch, path)
    assert screened == unscreened


@pytest.mark.parametrize("shininess", [0.0, 3.0])
def test_terminator_screen_passes_the_vertices_on_the_terminator(monkeypatch, tmp_path, shininess):
    path = terminator_program(tmp_path, shininess)
    screened, unscreened = _screened_and_not(monkeypatch, path)
    assert any("on the terminator" in text for text, _ in unscreened)
    assert screened == unscreened
    primitives = importer.import_script(path).frame.primitives
    flagged = terminator.primitives_to_check(primitives)
    assert 0 < sum(flagged) and all(flagged[k] for k, p in enumerate(primitives) if terminator.primitive_terminator(p))


# ----- vectorised loops ---------------------------------------------------------------------
PROGRAM = r"""#include <GL/glut.h>
%(globals)s
static void display(void)
{
    int i, j;
    float step = 2.0f / 7, base = -0.75f;
    double wide = 1.0 / 3.0;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    %(display)s
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""

STRIP = """glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j < %(count)s; j++) {
        %(body)s
    }
    glEnd();"""

ARITHMETIC = """float x = base + (j / 2) * step;
        float y = (j & 1) ? 0.5f : -0.5f;
        int k = (j * 7 - 3) % 5 + (j ^ 6) - (j | 1) + ~j + -j;
        double d = wide * x + k / 3 - (j % 4 == 1 || j > 90 && !(j & 2));
        float z = (float) (d * 0.001) + 0.1f * (x * x - y * y) / (1.0f + j);
        glNormal3f(-0.2f * x, k * 0.01f, (float) d);
        glVertex3f(x, y, z);"""

CASES = {
    "arithmetic": {"display": STRIP % {"count": 100, "body": ARITHMETIC}},
    "strips of a grid": {"display": """for (i = 0; i < 20; i++) {
        float y0 = -1.0f + i * step, y1 = y0 + step;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 299; ++j) {
            float x = -1.0f + (j / 2) * 0.01f;
            float y = (j & 1) ? y1 : y0;
            glNormal3f(-0.6f * x, 0.6f * y, 1.0f);
            glVertex3f(x, y, 0.3f * (x * x - y * y));
        }
        glEnd();
    }"""},
    "normal after the vertex, two vertices an iteration": {"display": STRIP % {"count": "limit + 3", "body": """
        float x = j * 0.01f;
        glVertex2f(x, 0.25f);
        glVertex3f(x, -0.25f, 0.1f);
        glNormal3f(x, 1.0f, 0.5);"""}, "globals": "int limit = 125;"},
    "chunks, with vertices one by one around the loop": {"display": """glBegin(GL_POINTS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < 1000; j++) glVertex3f(j * 0.001f, 0.0f, 0.0f);
    for (j = -4000; j < 9000; j += 1) {
        float t = j * 0.0001f;
        glNormal3f(t, t * t, 1.0f);
        glVertex3f(t, -t, 0.5f * t);
    }
    for (j = 0; j < 50; j++) glVertex3f(0.0f, j * 0.01f, 0.0f);
    for (j = 0; j < 4096; j++) glVertex2f(j * 0.0002f, 0.5f);
    glEnd();"""},
    "double variants": {"display": STRIP % {"count": "limit", "body": """
        double t = j * wide - 1.0e-3 * j * j;
        glNormal3d(t, 1.0 / (j + 1), 0.5);
        glVertex3d(t, t * t, 3.4028235e38 * (j == 150));
        glVertex2d(wide * j, 1.0 - t);"""}, "globals": "int limit = 200;"},
    "outside glBegin/glEnd": {"display": """for (j = 0; j < 200; j++) { glNormal3f(0.0f, 1.0f, 0.0f); glVertex2f(j * 0.01f, 0.0f); }
    glBegin(GL_POINTS); glVertex2f(0.0f, 0.0f); glEnd();"""},
    "display list": {"display": """glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    for (j = 0; j < 200; j++) glVertex2f(j * 0.01f, 0.0f);
    glEnd();
    glEndList();
    glCallList(1);"""},
    "float to int stays scalar": {"display": STRIP % {"count": 100, "body": """
        int k = j * 0.5f;
        glVertex3f(k * 0.01f, 0.0f, 0.0f);"""}},
    "integer division by zero": {"display": STRIP % {"count": 100, "body": """
        int k = 100 / (j - 70);
        glVertex3f(k * 0.01f, 0.0f, 0.0f);"""}},
    "float division by zero": {"display": STRIP % {"count": 100, "body": """
        float x = 1.0f / (j - 70);
        glVertex3f(x, 0.0f, 0.0f);"""}},
}
VECTORISED = {"arithmetic": 1, "double variants": 1, "strips of a grid": 20, "normal after the vertex, two vertices an iteration": 1,
              "chunks, with vertices one by one around the loop": 3, "float division by zero": 1}


def _outcome(path, limits=None):
    try:
        result = importer.import_script(path, limits=limits)
    except ScriptError as error:
        return ("error", error.message, error.position)
    frames = [[(p.mode, p.positions.tobytes(), p.normals.tobytes(), p.colors.tobytes(), p.setup_index.tobytes(),
                p.setups, p.position) for p in frame.primitives] for frame in result.frames]
    return ("frames", frames, [(entry.kind, entry.text, entry.position) for entry in result.log])


def _vector_and_scalar(monkeypatch, path, limits=None, block=None) -> tuple[tuple, tuple, int]:
    """The outcome with vectorised loops (evaluated ``block`` iterations at a time, if given), the
    outcome with the scalar loops alone, and how many loops ran vectorised."""
    runs = []
    evaluate = vector_loop.evaluate

    def counted(*args):  # the loops run vectorised (an evaluation handing over raises instead)
        calls = evaluate(*args)
        runs.append(args[2])
        return calls
    with monkeypatch.context() as patch:
        patch.setattr(vector_loop, "evaluate", counted)
        if block:
            patch.setattr(vector_loop, "BLOCK", block)
        vectorised = _outcome(path, limits)
    with monkeypatch.context() as patch:
        patch.setattr(program, "VECTOR_LOOP_MINIMUM", 2**40)
        scalar = _outcome(path, limits)
    return vectorised, scalar, len(runs)


@pytest.mark.parametrize("block", [None, 37])
@pytest.mark.parametrize("case", list(CASES))
def test_vectorised_loops_record_what_the_scalar_loop_records(monkeypatch, tmp_path, case, block):
    """``block`` 37: each loop evaluated in pieces (as a loop of over 65,536 iterations is)."""
    path = tmp_path / "loop.c"
    path.write_text(PROGRAM % {"globals": "", **CASES[case]})
    vectorised, scalar, runs = _vector_and_scalar(monkeypatch, path, block=block)
    assert vectorised == scalar
    assert runs == VECTORISED.get(case, 0)
    assert (vectorised[0] == "error") == ("by zero" in case)


def test_the_bench_scene_vectorised_is_the_scalar_scene(monkeypatch, tmp_path):
    from legacy_gl.cli.bench.scenes import generated_scene
    path = generated_scene(tmp_path, 20_000, 8, "positional+attenuation").path
    vectorised, scalar, runs = _vector_and_scalar(monkeypatch, path)
    assert vectorised == scalar and runs > 0


@pytest.mark.parametrize("steps, memory", [(60_000, None), (None, 300_000), (None, 700_000)])
def test_budgets_run_out_where_the_scalar_loop_runs_them_out(monkeypatch, tmp_path, steps, memory):
    """The step budget and the memory limit, exhausted inside a vectorised loop (the fast path hands
    over) or by the vertices after it (its charges were the scalar loop's): the same error."""
    path = tmp_path / "loop.c"
    path.write_text(PROGRAM % {"globals": "", **CASES["chunks, with vertices one by one around the loop"]})
    limits = program.Limits(**{key: value for key, value in (("step_budget", steps), ("memory_bytes", memory))
                               if value is not None})
    vectorised, scalar, _ = _vector_and_scalar(monkeypatch, path, limits)
    assert vectorised[0] == "error" and vectorised == scalar


# ----- corners per vertex ---------------------------------------------------------------------
@pytest.mark.parametrize("name", ["light.c", "twoside.c", "fog_linear.c", "localviewer.c"])
def test_shared_corners_write_points_as_the_corner_arrays_give_them(name):
    """Where corners share points, a field written on the points from the per-vertex values is
    the per-corner array (gathered as before) taken to the points, for every per-vertex field."""
    from legacy_gl.addon.scene.corner_data import SharedCornerData, corner_data
    from legacy_gl.addon.scene.description import describe
    path = ROOT / ("examples" if name == "light.c" else "tests/scenes") / name
    description = describe(importer.import_script(path).frame)
    shared = 0
    for batch in description.batches:
        corners = corner_data(batch, description, flat=False)
        if not isinstance(corners, SharedCornerData):
            continue
        shared += 1
        for field in SharedCornerData.PER_VERTEX:
            per_corner = getattr(corners, field)
            on_points = corners.point_values(field)
            assert (per_corner is None) == (on_points is None)
            if per_corner is not None:
                assert on_points.tobytes() == corners.to_points(per_corner).tobytes()
                assert per_corner.shape[0] == 3 * corners.triangle_count
    assert shared
