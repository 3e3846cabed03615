"""Blender's renders against Mesa's frames (issue 4's accuracy bar), Cycles and EEVEE.

1. Calibration: Mesa's own lit triangles (GL feedback) rebuilt as a mesh and rendered
   through the product's camera and render settings match Mesa's frame within 1 level
   at every pixel (light.c, orthographic; tent.c, perspective with gluLookAt).
2. The pipeline without the interpreter: light.c and movelight.c replayed into GLState
   in Python (with the shapes library), built and rendered, against Mesa.
3. GL-exact mode (the node groups, and again with the numpy core's colours baked in)
   for the examples (tent with every combination of 't' and 's',
   movelight after 0, 1 and 5 clicks, light) and every scene in tests/scenes/:
   ≥ 99.9 % of the pixels away from silhouette edges within 1 level, mean ≤ 0.1.
4. Phong mode for the same cases against Mesa running the per-fragment GLSL version of
   the equation (``render_reference(..., phong=True)``): ≥ 99.5 % within 2 levels, mean ≤ 0.5.

All renders of one engine run in one Blender process (EEVEE compiles its shaders
once). Each test prints the within-1 share, the mean difference and the render time.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl import matrices
from legacy_gl.addon.gl.enums import (GL_DEPTH_TEST, GL_DIFFUSE, GL_FRONT, GL_LIGHT0, GL_LIGHTING,
                                      GL_MODELVIEW, GL_POSITION, GL_PROJECTION, GL_SHININESS,
                                      GL_SMOOTH, GL_SPECULAR)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.addon.scene.description import Frame
from legacy_gl.addon.scene.frame_json import frame_to_json
from legacy_gl.addon.script.libraries.shapes import glut_solids, glut_wires
from legacy_gl.cli import batch_render

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SCENES = ROOT / "tests" / "scenes"
ENGINES = ("cycles", "eevee")


def render_batch(jobs: list[dict]) -> list[dict]:
    """The jobs rendered by one Blender process running tests/blender_batch.py."""
    return batch_render.render_batch(jobs, module="blender_batch", python_path=(ROOT / "tests",))
WITHIN_1_BAR, MEAN_BAR = 0.999, 0.1
PHONG_WITHIN_2_BAR, PHONG_MEAN_BAR = 0.995, 0.5


@dataclass(frozen=True)
class Case:
    name: str
    script: Path
    keys: str = ""
    clicks: int = 0


def _header_variants(path: Path) -> list[Case]:
    """The scene as it starts, and with every key its header comment names (plus a click
    where it mentions clicks), so that the keys' features are rendered too."""
    header = path.read_text(errors="replace").split("*/", 1)[0]
    keys = "".join(dict.fromkeys(re.findall(r"'(<[A-Z0-9_]+>|[^'\s\\])'", header)))
    clicks = 1 if "click" in header else 0
    cases = [Case(path.stem, path)]
    if keys or clicks:
        cases.append(Case(f"{path.stem}[{keys}+{clicks}]", path, keys, clicks))
    return cases


GL_EXACT_CASES = (
    [Case("light", EXAMPLES / "light.c")]
    + [Case(f"tent[{keys}]", EXAMPLES / "tent.c", keys) for keys in ("", "t", "s", "ts")]
    + [Case(f"movelight[{clicks}]", EXAMPLES / "movelight.c", clicks=clicks) for clicks in (0, 1, 5)]
    + [case for path in sorted(SCENES.glob("*.c")) for case in _header_variants(path)]
)
CALIBRATION_CASES = (("light", EXAMPLES / "light.c", "window"), ("tent", EXAMPLES / "tent.c", "projection"))


# -- the interpreter-free frames: the examples replayed into GLState by hand ------------
def light_frame() -> Frame:
    gl = GLState()
    gl.glShadeModel(GL_SMOOTH)
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(GL_FRONT, GL_SHININESS, (50.0,))
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 0.0))
    gl.glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 0.0))
    for capability in (GL_LIGHTING, GL_LIGHT0, GL_DEPTH_TEST):
        gl.glEnable(capability)
    gl.glMatrixMode(GL_PROJECTION)
    gl.glOrtho(-1.5, 1.5, -1.5, 1.5, -10.0, 10.0)
    gl.glMatrixMode(GL_MODELVIEW)
    gl.source_position = ("light.c", 36, 5)
    glut_solids.solid_sphere(gl, 1.0, 20, 16)
    return Frame(gl.primitives, (500, 500), (0, 0, 500, 500), (0.0, 0.0, 0.0, 0.0), None)


def movelight_frame(clicks: int) -> Frame:
    gl = GLState()
    for capability in (GL_LIGHTING, GL_LIGHT0, GL_DEPTH_TEST):
        gl.glEnable(capability)
    gl.glMatrixMode(GL_PROJECTION)
    gl.gluPerspective(40.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(GL_MODELVIEW)
    gl.gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    view = gl.modelview.copy()
    gl.glPushMatrix()
    gl.glPushMatrix()
    gl.glRotatef((30 * clicks) % 360, 1.0, 0.0, 0.0)
    gl.glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.5, 1.0))
    gl.glTranslatef(0.0, 0.0, 1.5)
    gl.glDisable(GL_LIGHTING)
    gl.glColor4f(0.0, 1.0, 1.0, 1.0)
    gl.source_position = ("movelight.c", 36, 5)
    glut_wires.wire_cube(gl, 0.1)
    gl.glEnable(GL_LIGHTING)
    gl.glPopMatrix()
    gl.source_position = ("movelight.c", 40, 5)
    glut_solids.solid_torus(gl, 0.275, 0.85, 8, 15)
    gl.glPopMatrix()
    return Frame(gl.primitives, (500, 500), (0, 0, 500, 500), (0.0, 0.0, 0.0, 0.0), view)


FRAME_CASES = (("light", EXAMPLES / "light.c", 0, light_frame), ("movelight[1]", EXAMPLES / "movelight.c", 1,
                                                                  lambda: movelight_frame(1)))


def _feedback_triangles(scene: Path) -> np.ndarray:
    triangles = []
    for primitive in harness.reference_feedback(scene):
        if primitive.kind == "POLYGON":
            corners = primitive.vertices[:, :7]
            triangles += [corners[[0, k, k + 1]] for k in range(1, len(corners) - 1)]
    return np.asarray(triangles)


REFERENCES = {  # kind -> how Mesa draws the case (calibration and frame cases: the plain frame)
    "calibration": lambda script, keys, clicks: harness.render_reference(script, keys, clicks),
    "frame": lambda script, keys, clicks: harness.render_reference(script, keys, clicks),
    "gl-exact": lambda script, keys, clicks: harness.render_reference(script, keys, clicks),
    "gl-exact-baked": lambda script, keys, clicks: harness.render_reference(script, keys, clicks),
    "phong": lambda script, keys, clicks: harness.render_reference(script, keys, clicks, phong=True),
}


def _render_jobs(folder: Path, jobs: list[tuple]) -> dict:
    """One Blender process per engine renders ``jobs`` ((job, key, source) triples);
    {(*key, engine): (Blender's image, or the error, seconds, source)}."""
    results = {}
    for engine in ENGINES:
        batch = [({**job, "engine": engine, "output": str(folder / f"{key[0]}-{key[1]}-{engine}.png")}, key, source)
                 for job, key, source in jobs]
        outcomes = render_batch([job for job, _, _ in batch])
        for (job, key, source), outcome in zip(batch, outcomes):
            image = outcome.get("error") or images.read_png(Path(outcome["output"]))
            results[(*key, engine)] = (image, outcome.get("seconds", float("nan")), source)
    return results


@pytest.fixture(scope="module")
def calibration_renders(tmp_path_factory):
    folder = tmp_path_factory.mktemp("calibration")
    jobs = []
    for name, scene, camera in CALIBRATION_CASES:
        height, width = harness.render_reference(scene).shape[:2]
        data_path = folder / f"feedback-{name}.json"
        data_path.write_text(json.dumps({
            "triangles": np.asarray(_feedback_triangles(scene)).tolist(), "window_size": (width, height),
            "clear_color": (0.0, 0.0, 0.0, 0.0), "viewport": (0, 0, width, height),
            "projection": matrices.perspective(40.0, width / height, 1.0, 20.0).tolist()}))
        jobs.append(({"feedback": str(data_path), "camera": camera, "snap": 256},
                     ("calibration", name), (scene, "", 0)))
    for name, scene, clicks, make_frame in FRAME_CASES:
        frame_path = folder / f"frame-{name}.json"
        frame_path.write_text(json.dumps(frame_to_json(make_frame())))
        jobs.append(({"frame": str(frame_path), "name": scene.name}, ("frame", name), (scene, "", clicks)))
    return _render_jobs(folder, jobs)


def _selected_cases(request) -> set[str]:
    """The names of the cases the session's (selected) tests render: ``-k`` renders only those."""
    return {item.callspec.params["case"].name for item in request.session.items
            if isinstance(getattr(getattr(item, "callspec", None), "params", {}).get("case"), Case)}


@pytest.fixture(scope="module")
def renders(tmp_path_factory, request):
    """The scripts, imported and rendered in GL-exact mode (node groups, and baked colours)
    and in Phong mode (the cases the selected tests need)."""
    folder = tmp_path_factory.mktemp("scripts")
    jobs = []
    selected = _selected_cases(request)
    for case in GL_EXACT_CASES:
        if case.name not in selected:
            continue
        for kind, shading, use_nodes in (("gl-exact", "AUTO", None), ("gl-exact-baked", "AUTO", False),
                                         ("phong", "PHONG", None)):
            jobs.append(({"script": str(case.script), "keys": case.keys, "clicks": case.clicks,
                          "shading": shading, "use_nodes": use_nodes}, (kind, case.name),
                         (case.script, case.keys, case.clicks)))
    return _render_jobs(folder, jobs)


SUMMARY = ROOT / "out" / "parity" / "summary.txt"
_summary_lines: list[str] = []


@pytest.fixture(scope="module", autouse=True)
def summary_file():
    """Writes every measured line to out/parity/summary.txt when the module is done."""
    yield
    if _summary_lines:
        SUMMARY.parent.mkdir(parents=True, exist_ok=True)
        SUMMARY.write_text("\n".join(_summary_lines) + "\n")


def _measure(renders, kind: str, name: str, engine: str) -> tuple[compare.ImageError, np.ndarray, np.ndarray]:
    image, seconds, (script, keys, clicks) = renders[(kind, name, engine)]
    if isinstance(image, str):
        pytest.fail(f"{kind} {name} ({engine}) did not render: {image}")
    reference = REFERENCES[kind](script, keys, clicks)
    error = compare.compare_images(image, reference)
    line = (f"{kind:14s} {name:24s} {engine:6s} within 1: {error.within_1 * 100:8.4f} %  "
            f"within 2: {error.within_2 * 100:8.4f} %  mean {error.mean_abs:.4f}  "
            f"max off edges {error.max_away_from_edges:3d}  render {seconds:6.2f} s")
    _summary_lines.append(line)
    print("\n" + line)
    return error, image, reference


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("name", [name for name, _, _ in CALIBRATION_CASES])
def test_calibration_mesa_triangles_render_within_one_level_everywhere(calibration_renders, name, engine):
    error, image, reference = _measure(calibration_renders, "calibration", name, engine)
    difference = np.abs(image[..., :3].astype(int) - reference.astype(int)).max(axis=2)
    assert difference.max() <= 1, (f"{np.count_nonzero(difference > 1)} pixels differ by more than 1 "
                                   f"level (worst {difference.max()})")
    assert error.mean_abs <= 0.02


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("name", [name for name, *_ in FRAME_CASES])
def test_interpreter_free_frames_match_mesa(calibration_renders, name, engine):
    error, _, _ = _measure(calibration_renders, "frame", name, engine)
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, error.summary()


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("case", GL_EXACT_CASES, ids=lambda case: case.name)
def test_gl_exact_matches_mesa(renders, case, engine):
    error, _, _ = _measure(renders, "gl-exact", case.name, engine)
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, error.summary()


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("case", GL_EXACT_CASES, ids=lambda case: case.name)
def test_gl_exact_with_baked_colours_matches_mesa(renders, case, engine):
    """The same with the numpy core's colours baked at import (no node groups): tells the
    scene's share of an error from the node groups' share."""
    error, _, _ = _measure(renders, "gl-exact-baked", case.name, engine)
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, error.summary()


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("case", GL_EXACT_CASES, ids=lambda case: case.name)
def test_phong_matches_mesa_per_fragment_reference(renders, case, engine):
    error, _, _ = _measure(renders, "phong", case.name, engine)
    assert error.within_2 >= PHONG_WITHIN_2_BAR and error.mean_abs <= PHONG_MEAN_BAR, error.summary()


QUAD_PROGRAM = """#include <GL/glut.h>
void display(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-0.7f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.6f);
    glColor3f(0, 0, 1); glVertex2f(0.6f, 0.8f);
    glColor3f(1, 1, 1); glVertex2f(-0.8f, 0.5f);
    glEnd();
    glFlush();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitWindowSize(120, 120);
    glutCreateWindow("quad");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def test_mesa_rasterises_a_quad_split_along_its_first_diagonal(tmp_path):
    """What the triangulation must give for GL_QUADS: feedback reports a quad as the
    triangles (0, 1, 3), (1, 2, 3), but Mesa's frame is (0, 1, 2), (0, 2, 3): the same four
    lit vertices rendered with each split, only the second matches the frame."""
    scene = tmp_path / "quad.c"
    scene.write_text(QUAD_PROGRAM)
    first, second = [p.vertices[:, :7] for p in harness.reference_feedback(scene) if p.kind == "POLYGON"]
    v0, v1, v3 = first
    v2 = second[1]
    assert np.array_equal(second[[0, 2]], np.stack([v1, v3]))  # (v1, v2, v3)
    splits = {"feedback's": [[v0, v1, v3], [v1, v2, v3]], "first diagonal": [[v0, v1, v2], [v0, v2, v3]]}
    jobs = []
    for name, triangles in splits.items():
        data_path = tmp_path / f"{name}.json"
        data_path.write_text(json.dumps({"triangles": np.array(triangles).tolist(), "window_size": (120, 120),
                                         "clear_color": (0.0, 0.0, 0.0, 0.0)}))
        jobs.append({"feedback": str(data_path), "camera": "window", "snap": 256, "engine": "cycles",
                     "output": str(tmp_path / f"{name}.png")})
    reference = harness.render_reference(scene)
    errors = {name: compare.compare_images(images.read_png(Path(outcome["output"])), reference)
              for name, outcome in zip(splits, render_batch(jobs))}
    for name, error in errors.items():
        print(f"\n{name} split: within 1 {error.within_1 * 100:.2f} %, max {error.max_away_from_edges}")
    assert errors["first diagonal"].within_1 == 1.0
    assert errors["feedback's"].max_away_from_edges > 20


def _lit_program(window: str, reshape: str, extra_init: str = "") -> str:
    """A lit sphere and a quad-free torus under the given window size and reshape body."""
    return f"""#include <GL/glut.h>
void display(void) {{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-0.6f, 0.0f, 0.0f);
    glutSolidSphere(0.5, 24, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.7f, 0.1f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.15, 0.4, 12, 24);
    glPopMatrix();
    glFlush();
}}
void reshape(int w, int h) {{
{reshape}
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}}
int main(int argc, char **argv) {{
    GLfloat position[] = {{0.5f, 1.0f, 2.0f, 1.0f}};
    GLfloat specular[] = {{0.9f, 0.8f, 0.7f, 1.0f}};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize({window});
    glutCreateWindow("camera");
    glClearColor(0.1f, 0.15f, 0.2f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
{extra_init}
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}}
"""


CAMERA_PROGRAMS = {
    # gluPerspective's aspect differs from the window's: the picture is stretched (pixel aspect).
    "stretched perspective": _lit_program("160, 120", """    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 2.2, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);"""),
    # A viewport inside the window, off its centre; the geometry stays inside it.
    "offset viewport": _lit_program("160, 120", """    glViewport(40, 10, 110, 100);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);"""),
    # glOrtho starting behind the eye, with a local viewer: GL's eye is not where the camera is.
    "orthographic through the eye, local viewer": _lit_program("160, 120", """    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.2, 1.2, -5.0, 5.0);""", "    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);"),
}


@pytest.mark.parametrize("use_nodes", [None, False], ids=["node groups", "baked colours"])
def test_camera_cases_match_mesa(tmp_path, use_nodes):
    """Projections the examples do not use, built from the script and rendered against Mesa."""
    jobs, references = [], {}
    for index, (name, source) in enumerate(CAMERA_PROGRAMS.items()):
        scene = tmp_path / f"camera{index}.c"
        scene.write_text(source)
        references[name] = harness.render_reference(scene)
        for engine in ENGINES:
            jobs.append(({"script": str(scene), "engine": engine, "use_nodes": use_nodes,
                          "output": str(tmp_path / f"camera{index}-{engine}.png")}, name))
    failures = []
    for (job, name), outcome in zip(jobs, render_batch([job for job, _ in jobs])):
        if "error" in outcome:
            failures.append(f"{name} ({job['engine']}): {outcome['error']}")
            continue
        error = compare.compare_images(images.read_png(Path(outcome["output"])), references[name])
        line = (f"camera {name:44s} {job['engine']:6s} ({'baked' if use_nodes is False else 'nodes'}) "
                f"within 1: {error.within_1 * 100:8.4f} %  mean {error.mean_abs:.4f}  "
                f"render {outcome['seconds']:.2f} s")
        _summary_lines.append(line)
        print("\n" + line)
        if error.within_1 < WITHIN_1_BAR or error.mean_abs > MEAN_BAR:
            failures.append(f"{name} ({job['engine']}): {error.summary()}")
    assert not failures, "\n".join(failures)
