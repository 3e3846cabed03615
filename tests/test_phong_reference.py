"""The per-fragment (Phong) reference: the GL equation evaluated per fragment by the
GLSL program phong.h installs, against the fixed-function reference and against the
same equation computed here in numpy at every interior pixel centre.

Each test scene is generated from one list of GL calls, written once as C for Mesa
and replayed on ``GLState`` here, so the numpy side knows exactly what was drawn."""
from __future__ import annotations

import argparse
import functools
import hashlib
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl import enums
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.lighting.equation import eye_normals, eye_positions, light_vertices
from legacy_gl.addon.reference.harness import render_reference
from legacy_gl.addon.scene.window import window_coordinates

SIZE = 96  # square window, glOrtho(-1, 1, -1, 1, -2, 2)

# ---- scenes from call lists -----------------------------------------------------------


def _c_argument(value) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, float):
        return f"{value!r}f"
    return str(value)


def _c_call(call: tuple) -> str:
    name, *arguments = call
    vector = next((a for a in arguments if isinstance(a, (tuple, list))), None)
    if vector is None:
        return f"    {name}({', '.join(map(_c_argument, arguments))});"
    values = ", ".join(f"{float(v)!r}f" for v in vector)
    scalars = [_c_argument(a) for a in arguments if not isinstance(a, (tuple, list))]
    return f"    {{ GLfloat v[] = {{{values}}}; {name}({', '.join(scalars + ['v'])}); }}"


SCENE_TEMPLATE = """\
#include <GL/glut.h>
void display(void)
{{
    glClear(GL_COLOR_BUFFER_BIT);
{display}
    glFlush();
}}
int main(int argc, char **argv)
{{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize({size}, {size});
    glutCreateWindow("phong-test");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
{init}
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}}
"""


def _python_argument(value):
    if isinstance(value, str) and value.startswith("GL_LIGHT") and value[8:].isdigit():
        return enums.GL_LIGHT0 + int(value[8:])
    return getattr(enums, value) if isinstance(value, str) else value


def replay_in_python(calls: list[tuple]) -> GLState:
    state = GLState()
    state.glMatrixMode(enums.GL_PROJECTION)
    state.glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    state.glMatrixMode(enums.GL_MODELVIEW)
    for name, *arguments in calls:
        getattr(state, name)(*map(_python_argument, arguments))
    return state


@functools.cache
def _render(source: str, phong: bool, folder: Path) -> np.ndarray:
    # A name from the content: the harness's binary cache then serves later runs too.
    path = folder / f"phong_test_{hashlib.sha256(source.encode()).hexdigest()[:12]}.c"
    path.write_text(source)
    image = render_reference(path, phong=phong)
    image.setflags(write=False)
    return image


@pytest.fixture(scope="module")
def scene_folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("phong")


def render(folder: Path, init: list[tuple], display: list[tuple] | str, phong: bool) -> np.ndarray:
    body = display if isinstance(display, str) else "\n".join(map(_c_call, display))
    source = SCENE_TEMPLATE.format(size=SIZE, init="\n".join(map(_c_call, init)), display=body)
    return _render(source, phong, folder)


# ---- the numpy per-fragment equation ----------------------------------------------------


def per_fragment_expected(calls: list[tuple]) -> tuple[np.ndarray, np.ndarray]:
    """(levels (H, W, 3) float, interior mask (H, W)) for a frame of one triangle: the
    GL equation per pixel centre from interpolated eye position, normal and colour."""
    state = replay_in_python(calls)
    (primitive,) = state.primitives
    (setup,) = primitive.setups
    assert primitive.positions.shape[0] == 3
    eye = eye_positions(primitive.modelview, primitive.positions)
    normals = eye_normals(setup, primitive.modelview, primitive.normals)
    window = window_coordinates(eye, primitive.projection, (0, 0, SIZE, SIZE))[:, :2]

    rows, columns = np.mgrid[0:SIZE, 0:SIZE]
    centres = np.stack([columns + 0.5, SIZE - 1 - rows + 0.5], axis=-1).reshape(-1, 2)
    a, b, c = window
    matrix = np.array([b - a, c - a]).T
    lam12 = np.linalg.solve(matrix, (centres - a).T).T
    screen_weights = np.column_stack([1 - lam12.sum(axis=1), lam12])
    interior = np.all(screen_weights > 0.03, axis=1)
    # GL interpolates perspective-correctly: screen weights divided by each corner's clip w.
    clip_w = (eye @ primitive.projection.T)[:, 3]
    weights = screen_weights / clip_w
    weights /= weights.sum(axis=1, keepdims=True)

    frag_eye = weights @ eye
    frag_normal = weights @ normals
    if setup.normalize:
        length = np.linalg.norm(frag_normal, axis=1, keepdims=True)
        frag_normal = np.where(length > 0, frag_normal / np.where(length > 0, length, 1), 0)
    frag_color = weights @ primitive.colors
    if not setup.lighting:
        colour = np.clip(frag_color[:, :3], 0, 1)
    else:
        lit = light_vertices(setup, frag_eye, frag_normal, frag_color)
        area = (b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0]
        back = setup.model.two_side and ((area > 0) != (primitive.front_face == enums.GL_CCW))
        colour = (lit.back if back else lit.front)[:, :3]
        secondary = lit.back_secondary if back else lit.front_secondary
        if secondary is not None:
            colour = np.clip(colour + secondary, 0, 1)
    return (colour * 255.0).reshape(SIZE, SIZE, 3), interior.reshape(SIZE, SIZE)


# ---- the scene variants ------------------------------------------------------------------

BASE_INIT = [
    ("glEnable", "GL_LIGHTING"),
    ("glEnable", "GL_LIGHT0"),
    ("glLightfv", "GL_LIGHT0", "GL_POSITION", (0.2, 0.3, 0.6, 1.0)),
    ("glLightfv", "GL_LIGHT0", "GL_DIFFUSE", (0.8, 0.7, 0.6, 1.0)),
    ("glLightfv", "GL_LIGHT0", "GL_SPECULAR", (0.9, 0.9, 0.9, 1.0)),
    ("glMaterialfv", "GL_FRONT_AND_BACK", "GL_SPECULAR", (0.6, 0.6, 0.6, 1.0)),
    ("glMaterialf", "GL_FRONT_AND_BACK", "GL_SHININESS", 30.0),
    ("glMaterialfv", "GL_BACK", "GL_DIFFUSE", (0.2, 0.4, 0.9, 1.0)),
    ("glMaterialfv", "GL_BACK", "GL_AMBIENT", (0.2, 0.4, 0.9, 1.0)),
    ("glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", (0.3, 0.3, 0.3, 1.0)),
]


def triangle(normals=((0.0, 0.0, 1.0), (0.5, 0.0, 1.0), (0.0, 0.6, 0.8)),
             colours=((1.0, 0.2, 0.2, 1.0), (0.2, 1.0, 0.2, 1.0), (0.2, 0.2, 1.0, 1.0)),
             clockwise=False, scale=1.0) -> list[tuple]:
    corners = [(-0.9, -0.9, 0.2), (0.9, -0.8, -0.3), (-0.2, 0.9, 0.0)]
    order = [0, 2, 1] if clockwise else [0, 1, 2]
    calls = [("glScalef", scale, scale, scale)] if scale != 1.0 else []
    calls.append(("glBegin", "GL_TRIANGLES"))
    for i in order:
        calls.append(("glColor4f", *colours[i]))
        calls.append(("glNormal3f", *normals[i]))
        calls.append(("glVertex3f", *(coordinate / scale for coordinate in corners[i])))
    return calls + [("glEnd",)]


LONG_NORMALS = ((0.0, 0.0, 1.6), (0.7, 0.0, 1.3), (0.0, 0.3, 0.5))
VARIANTS = {
    "base": (BASE_INIT, triangle()),
    "second light, directional": (BASE_INIT + [
        ("glEnable", "GL_LIGHT1"),
        ("glLightfv", "GL_LIGHT1", "GL_POSITION", (-1.0, 0.5, 0.5, 0.0)),
        ("glLightfv", "GL_LIGHT1", "GL_DIFFUSE", (0.1, 0.5, 0.2, 1.0))], triangle()),
    "spot light": (BASE_INIT + [
        ("glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 25.0),
        ("glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", 3.0),
        ("glLightfv", "GL_LIGHT0", "GL_SPOT_DIRECTION", (-0.3, -0.3, -1.0))], triangle()),
    "attenuation": (BASE_INIT + [
        ("glLightf", "GL_LIGHT0", "GL_LINEAR_ATTENUATION", 0.8),
        ("glLightf", "GL_LIGHT0", "GL_QUADRATIC_ATTENUATION", 0.6)], triangle()),
    "local viewer": (BASE_INIT + [("glLightModeli", "GL_LIGHT_MODEL_LOCAL_VIEWER", 1)], triangle()),
    "separate specular": (BASE_INIT + [
        ("glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SEPARATE_SPECULAR_COLOR"),
        ("glLightfv", "GL_LIGHT0", "GL_DIFFUSE", (1.4, 1.2, 1.0, 1.0))], triangle()),
    "colour material": (BASE_INIT + [("glEnable", "GL_COLOR_MATERIAL")], triangle()),
    "colour material, specular": (BASE_INIT + [
        ("glColorMaterial", "GL_FRONT", "GL_SPECULAR"), ("glEnable", "GL_COLOR_MATERIAL")], triangle()),
    "long normals, raw": (BASE_INIT, triangle(normals=LONG_NORMALS)),
    "long normals, GL_NORMALIZE": (BASE_INIT + [("glEnable", "GL_NORMALIZE")], triangle(normals=LONG_NORMALS)),
    "scaled, raw": (BASE_INIT, triangle(scale=0.8)),
    "scaled, GL_RESCALE_NORMAL": (BASE_INIT + [("glEnable", "GL_RESCALE_NORMAL")], triangle(scale=0.8)),
    "back face, one-sided": (BASE_INIT, triangle(clockwise=True)),
    "back face, two-sided": (BASE_INIT + [("glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", 1)],
                             triangle(clockwise=True)),
    "lighting off": (BASE_INIT + [("glDisable", "GL_LIGHTING")], triangle()),
    "perspective": (BASE_INIT + [
        ("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
        ("glFrustum", -0.35, 0.45, -0.4, 0.4, 1.0, 10.0), ("glMatrixMode", "GL_MODELVIEW"),
        ("glLightModeli", "GL_LIGHT_MODEL_LOCAL_VIEWER", 1),
        ("glLightfv", "GL_LIGHT0", "GL_POSITION", (0.3, 0.2, -1.8, 1.0))],
        [("glTranslatef", 0.0, 0.0, -2.6), ("glRotatef", 35.0, 0.0, 1.0, 0.0)] + triangle()),
}


@pytest.mark.parametrize("name", list(VARIANTS))
def test_glsl_matches_the_per_fragment_equation_at_every_interior_pixel(name, scene_folder):
    init, display = VARIANTS[name]
    image = render(scene_folder, init, display, phong=True).astype(np.float64)
    expected, interior = per_fragment_expected(init + display)
    error = np.abs(image - expected).max(axis=2)[interior]
    print(f"{name}: {interior.sum()} pixels, max {error.max():.2f} levels, "
          f"mean {error.mean():.3f}, within 1: {(error <= 1).mean():.4f}")
    assert interior.sum() > 1000
    assert error.max() <= 2.0
    assert (error <= 1.0).mean() >= 0.99


# Each variant against the one it differs from by one feature.
TOGGLED_FROM = {name: "base" for name in VARIANTS if name not in ("base", "back face, one-sided")}
TOGGLED_FROM.update({"long normals, GL_NORMALIZE": "long normals, raw",
                     "scaled, GL_RESCALE_NORMAL": "scaled, raw",
                     "back face, two-sided": "back face, one-sided"})


@pytest.mark.parametrize("name", list(TOGGLED_FROM))
def test_each_feature_changes_the_phong_image(name, scene_folder):
    before = render(scene_folder, *VARIANTS[TOGGLED_FROM[name]], phong=True).astype(int)
    after = render(scene_folder, *VARIANTS[name], phong=True).astype(int)
    changed = (np.abs(before - after).max(axis=2) > 2).mean()
    print(f"{name} vs {TOGGLED_FROM[name]}: {changed:.3f} of the pixels differ by more than 2 levels")
    assert changed > 0.05


def test_rescale_normal_under_a_uniform_scale_restores_the_unscaled_picture(scene_folder):
    base = render(scene_folder, *VARIANTS["base"], phong=True).astype(int)
    rescaled = render(scene_folder, *VARIANTS["scaled, GL_RESCALE_NORMAL"], phong=True).astype(int)
    assert np.abs(base - rescaled).max() <= 1


def test_one_sided_lighting_lights_a_back_face_as_a_front_face(scene_folder):
    base = render(scene_folder, *VARIANTS["base"], phong=True).astype(int)
    reversed_winding = render(scene_folder, *VARIANTS["back face, one-sided"], phong=True).astype(int)
    assert np.array_equal(base, reversed_winding)


def test_two_sided_phong_uses_the_back_material(scene_folder):
    one_sided = render(scene_folder, *VARIANTS["back face, one-sided"], phong=True).astype(int)
    two_sided = render(scene_folder, *VARIANTS["back face, two-sided"], phong=True).astype(int)
    middle = (slice(40, 56), slice(40, 56))
    # The light is in front, so the back face (negated normal) gets the ambient terms only,
    # of the blue back material; one-sided lighting lights it as the front face, warm-lit grey.
    assert two_sided[middle][..., 2].mean() > two_sided[middle][..., 0].mean() + 20
    assert one_sided[middle][..., 0].mean() > one_sided[middle][..., 2].mean() + 20


# ---- Phong against the fixed-function reference -------------------------------------------

GRID_DISPLAY = """\
    for (int i = 0; i < {n}; i++) {{
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= {n}; j++) {{
            float x = -0.9f + 1.8f * j / {n};
            glNormal3f(0.3f * x, 0.0f, 1.0f);
            glVertex3f(x, -0.9f + 1.8f * (i + 1) / {n}, 0.0f);
            glVertex3f(x, -0.9f + 1.8f * i / {n}, 0.0f);
        }}
        glEnd();
    }}"""

DIFFUSE_INIT = [
    ("glEnable", "GL_LIGHTING"), ("glEnable", "GL_LIGHT0"),
    ("glLightfv", "GL_LIGHT0", "GL_POSITION", (0.1, -0.2, 0.5, 1.0)),
    ("glLightf", "GL_LIGHT0", "GL_QUADRATIC_ATTENUATION", 0.5),
]
SPECULAR_INIT = [
    ("glEnable", "GL_LIGHTING"), ("glEnable", "GL_LIGHT0"),
    ("glLightfv", "GL_LIGHT0", "GL_POSITION", (0.0, 0.0, 1.0, 1.0)),
    ("glMaterialfv", "GL_FRONT", "GL_SPECULAR", (1.0, 1.0, 1.0, 1.0)),
    ("glMaterialf", "GL_FRONT", "GL_SHININESS", 60.0),
    ("glMaterialfv", "GL_FRONT", "GL_DIFFUSE", (0.3, 0.3, 0.3, 1.0)),
]


def _interior(image: np.ndarray) -> np.ndarray:
    """The grid's square without a margin of 4 pixels (edge pixels are not lighting)."""
    low, high = int(SIZE * 0.05) + 4, int(SIZE * 0.95) - 4
    return image[low:high, low:high]


def test_fine_tessellation_converges_to_phong(scene_folder):
    errors = {}
    for n in (1, 48):
        display = GRID_DISPLAY.format(n=n)
        fixed = render(scene_folder, DIFFUSE_INIT, display, phong=False).astype(int)
        phong = render(scene_folder, DIFFUSE_INIT, display, phong=True).astype(int)
        errors[n] = np.abs(_interior(fixed) - _interior(phong)).max(axis=2)
        print(f"{n}x{n} quads: fixed vs Phong max {errors[n].max()} levels, mean {errors[n].mean():.3f}")
    assert errors[1].max() > 20        # one quad: Gouraud misses the light's falloff
    assert errors[48].max() <= 2       # a fine mesh: both converge to the same picture
    assert errors[48].mean() < 0.5


def test_a_highlight_inside_a_big_quad_shows_only_per_pixel(scene_folder):
    # Unit normals towards a light 1 above the centre: only the centre mirrors it.
    display = [("glBegin", "GL_QUADS"), ("glNormal3f", 0.0, 0.0, 1.0),
               ("glVertex3f", -0.9, -0.9, 0.0), ("glVertex3f", 0.9, -0.9, 0.0),
               ("glVertex3f", 0.9, 0.9, 0.0), ("glVertex3f", -0.9, 0.9, 0.0), ("glEnd",)]
    fixed = render(scene_folder, SPECULAR_INIT, display, phong=False).astype(int)
    phong = render(scene_folder, SPECULAR_INIT, display, phong=True).astype(int)
    centre = (slice(SIZE // 2 - 3, SIZE // 2 + 3), slice(SIZE // 2 - 3, SIZE // 2 + 3))
    print(f"centre: fixed {fixed[centre].mean():.1f}, Phong {phong[centre].mean():.1f}")
    assert phong[centre].min() > 240               # the normal (0,0,1) mirrors the light here
    assert fixed[centre].max() < phong[centre].min() - 60


def test_lighting_off_is_identical(scene_folder):
    init = [("glDisable", "GL_LIGHTING")]
    display = triangle()
    fixed = render(scene_folder, init, display, phong=False)
    phong = render(scene_folder, init, display, phong=True)
    difference = np.abs(fixed.astype(int) - phong.astype(int))
    print(f"lighting off: max difference {difference.max()} levels")
    assert fixed.any()
    assert difference.max() <= 1 and (difference == 0).mean() > 0.99


def test_the_command_line_writes_the_phong_frame(tmp_path):
    from legacy_gl.addon.reference import harness, images
    scene = Path(__file__).resolve().parent / "scenes" / "spotlights.c"
    output = tmp_path / "phong.png"
    parser = argparse.ArgumentParser()
    harness.add_arguments(parser)
    assert harness.run(parser.parse_args([str(scene), "-o", str(output), "--phong"])) == 0
    phong = images.read_png(output)
    fixed = render_reference(scene)
    assert phong.shape == fixed.shape
    assert not np.array_equal(phong, fixed)


SCENES = sorted((Path(__file__).resolve().parent / "scenes").glob("*.c"))


@pytest.mark.parametrize("scene", SCENES, ids=lambda path: path.stem)
def test_every_scene_of_ours_renders_per_fragment(scene):
    fixed = render_reference(scene)
    phong = render_reference(scene, phong=True)
    background = phong[0, 0].astype(int)
    drawn = (np.abs(phong.astype(int) - background).max(axis=2) > 0).mean()
    difference = np.abs(fixed.astype(int) - phong.astype(int)).mean()
    print(f"{scene.stem}: {drawn:.3f} of the frame drawn, mean |fixed - Phong| {difference:.3f} levels")
    assert phong.shape == fixed.shape
    assert drawn > 0.02  # the per-fragment program drew the scene (one of lines covers a few per cent)
