"""The Mesa reference: the one-frame GLUT runtime, feedback capture, images
and the image comparison."""
from __future__ import annotations

import functools
import textwrap
from pathlib import Path

import numpy as np
import pytest

from command_line import legacygl
from legacy_gl.addon.reference import compare, images
from legacy_gl.addon.reference.harness import (SceneError, parse_feedback, reference_feedback,
                                     render_reference)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
WINDOW = (500, 500)  # glutInitWindowSize in every example


@functools.cache
def render(name: str, keys: str = "", clicks: int = 0) -> np.ndarray:
    frame = render_reference(EXAMPLES / f"{name}.c", keys=keys, clicks=clicks)
    frame.setflags(write=False)  # shared between tests
    return frame


def write_scene(folder: Path, name: str, body: str) -> Path:
    scene = folder / name
    scene.write_text(textwrap.dedent(body))
    return scene


# ---- the examples through the runtime --------------------------------------

@pytest.mark.parametrize("name", ["light", "movelight", "tent"])
def test_example_renders_a_frame_of_the_window_size(name):
    frame = render(name)
    assert frame.shape == (*WINDOW, 3) and frame.dtype == np.uint8
    corners = frame[[0, 0, -1, -1], [0, -1, 0, -1]]
    assert (corners == 0).all()                        # the black clear colour
    assert np.any(frame != 0, axis=2).mean() > 0.05    # something was drawn


def test_light_sphere_is_lit_from_the_upper_right():
    frame = render("light").astype(int)
    centre = frame[250, 250]
    # The unit sphere spans 500/3 pixels of radius; these two lie on it at 45°,
    # one facing the light at (1, 1, 1, 0), one facing away (ambient only).
    towards_light = frame[250 - 90, 250 + 90]
    away_from_light = frame[250 + 106, 250 - 106]
    assert centre[0] == centre[1] == centre[2]         # white light, grey material
    assert towards_light[0] > centre[0] > 100
    assert 0 < away_from_light[0] < 30 < centre[0]


def test_movelight_clicks_turn_the_light():
    assert not np.array_equal(render("movelight", clicks=1), render("movelight"))
    # 12 clicks of 30 degrees are a full turn.
    assert np.array_equal(render("movelight", clicks=12), render("movelight"))


def test_tent_keys_toggle_normals_and_specular():
    plain = render("tent")
    assert not np.array_equal(render("tent", keys="t"), plain)
    assert not np.array_equal(render("tent", keys="s"), plain)
    assert np.array_equal(render("tent", keys="tt"), plain)  # keys replay in order


def test_rendering_is_deterministic():
    scene = EXAMPLES / "tent.c"
    assert np.array_equal(render_reference(scene, keys="ts"), render_reference(scene, keys="ts"))


def test_light_feedback_holds_the_sphere_as_freeglut_draws_it():
    primitives = reference_feedback(EXAMPLES / "light.c")
    # freeglut 3.x draws glutSolidSphere(r, slices=20, stacks=16) as one
    # GL_TRIANGLE_STRIP of (slices + 1) * 2 indices per stack, i.e. 2 * slices
    # triangles each.  At the poles every other triangle repeats the pole
    # vertex (zero area); Mesa's feedback keeps those too.
    slices, stacks = 20, 16
    assert len(primitives) == stacks * 2 * slices
    assert all(p.kind == "POLYGON" and p.vertices.shape == (3, 7) for p in primitives)
    degenerate = sum(len({tuple(v[:3]) for v in p.vertices}) < 3 for p in primitives)
    assert degenerate == 2 * slices
    vertices = np.concatenate([p.vertices for p in primitives])
    assert ((vertices[:, 3:] >= 0) & (vertices[:, 3:] <= 1)).all()
    assert ((vertices[:, :2] >= 0) & (vertices[:, :2] <= 500)).all()  # window coordinates


def test_parse_feedback_reads_every_token_kind():
    vertex = "0x1p+0 -0x1p-1 0x0p+0 0x1p+0 0x1p+0 0x1p+0 0x1p+0"
    text = "\n".join(["PASS_THROUGH 0x1.8p+1", "POINT", vertex, "LINE_RESET", vertex, vertex,
                      "POLYGON 3", vertex, vertex, vertex, "BITMAP", vertex])
    primitives = parse_feedback(text + "\n")
    assert [p.kind for p in primitives] == ["PASS_THROUGH", "POINT", "LINE_RESET", "POLYGON", "BITMAP"]
    assert primitives[0].value == 3.0 and primitives[0].vertices.shape == (0, 7)
    assert primitives[3].vertices.shape == (3, 7)
    assert primitives[1].vertices[0].tolist() == [1.0, -0.5, 0.0, 1.0, 1.0, 1.0, 1.0]


def test_named_keys_reach_the_keyboard_and_special_callbacks(tmp_path):
    scene = write_scene(tmp_path, "keys.c", """\
        #include <GL/glut.h>
        static float red, green, blue;
        static void display(void) { glClearColor(red, green, blue, 1); glClear(GL_COLOR_BUFFER_BIT); glFlush(); }
        static void key(unsigned char k, int x, int y) { if (k == 'r') red = 1; if (k == '<') blue = 1; }
        static void special(int k, int x, int y) { if (k == GLUT_KEY_F1) green = 1; }
        int main(int argc, char **argv) {
            glutInit(&argc, argv);
            glutInitWindowSize(64, 48);
            glutCreateWindow("keys");
            glutDisplayFunc(display);
            glutKeyboardFunc(key);
            glutSpecialFunc(special);
            glutMainLoop();
            return 0;
        }
        """)
    assert render_reference(scene, keys="r<F1>").shape == (48, 64, 3)
    assert render_reference(scene, keys="r<F1>")[0, 0].tolist() == [255, 255, 0]
    assert render_reference(scene, keys="<LT>")[0, 0].tolist() == [0, 0, 255]


# ---- failures ---------------------------------------------------------------

def test_compile_error_names_the_scene(tmp_path):
    scene = write_scene(tmp_path, "broken.c", "int main(void) { return 0 }\n")
    with pytest.raises(SceneError, match="broken.c does not compile"):
        render_reference(scene)


def test_exit_before_the_frame_is_an_error():
    with pytest.raises(SceneError, match="exited before its frame"):
        render_reference(EXAMPLES / "light.c", keys="<ESC>")  # light.c exits on Escape


@pytest.mark.parametrize("keys, message", [
    ("<F1>", "no special-key"),          # light.c has no special callback
    ("<NOPE>", "unknown key name <NOPE>"),
    ("<F1", "without a closing"),
])
def test_bad_key_requests_are_errors(keys, message):
    with pytest.raises(SceneError, match=message):
        render_reference(EXAMPLES / "light.c", keys=keys)


MINIMAL_MAIN = """
    int main(int argc, char **argv) {
        glutInit(&argc, argv);
        glutCreateWindow("scene");
        glutDisplayFunc(display);
        glutMainLoop();
        return 0;
    }
    """


def test_a_crash_is_an_error(tmp_path):
    scene = write_scene(tmp_path, "crash.c", """\
        #include <GL/glut.h>
        static void display(void) { volatile int *nowhere = 0; *nowhere = 1; }
        """ + MINIMAL_MAIN)
    with pytest.raises(SceneError, match=r"crash.c was killed by signal 11"):
        render_reference(scene)


def test_a_scene_that_never_finishes_times_out(tmp_path):
    scene = write_scene(tmp_path, "forever.c", """\
        #include <GL/glut.h>
        static void display(void) { for (;;) glClear(GL_COLOR_BUFFER_BIT); }
        """ + MINIMAL_MAIN)
    with pytest.raises(SceneError, match=r"forever.c did not finish its frame within 0.5 s"):
        render_reference(scene, timeout=0.5)


def test_missing_scene_is_an_error(tmp_path):
    with pytest.raises(SceneError, match="no such scene file"):
        render_reference(tmp_path / "absent.c")


# ---- images and comparison --------------------------------------------------

def test_png_round_trip(tmp_path):
    pixels = np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3)
    images.write_png(tmp_path / "a.png", pixels)
    assert np.array_equal(images.read_png(tmp_path / "a.png"), pixels)


def square_scene(size: int = 40) -> np.ndarray:
    """A grey square on black, its border 10 pixels in from the image's."""
    pixels = np.zeros((size, size, 3), dtype=np.uint8)
    pixels[10:-10, 10:-10] = 100
    return pixels


def test_identical_images_have_no_error():
    error = compare.compare_images(square_scene(), square_scene())
    assert error.within_1 == error.within_2 == 1.0
    assert error.mean_abs == 0 and error.max_away_from_edges == 0
    assert error.background == (0, 0, 0)


def test_a_one_level_shift_is_within_one_level():
    shifted = square_scene() + 1
    error = compare.compare_images(square_scene(), shifted, background=(0, 0, 0))
    assert error.within_1 == error.within_2 == 1.0
    assert error.mean_abs == 1.0 and error.max_away_from_edges == 1


def test_a_three_level_patch_away_from_edges_counts_against_both_shares():
    a = square_scene()
    b = a.copy()
    b[18:22, 18:22] += 3                      # 16 pixels, well inside the square
    error = compare.compare_images(a, b)
    share = 16 / error.compared_pixels
    assert error.within_1 == pytest.approx(1 - share)
    assert error.within_2 == pytest.approx(1 - share)
    assert error.max_away_from_edges == 3
    assert error.mean_abs == pytest.approx(16 * 3 * 3 / a.size)


def test_silhouette_edges_are_left_out():
    a = square_scene()
    b = np.roll(a, 1, axis=1)                 # the square one pixel to the right
    error = compare.compare_images(a, b)
    assert error.edge_pixels > 0
    assert error.edge_pixels + error.compared_pixels == 40 * 40
    assert error.within_1 == 1.0 and error.max_away_from_edges == 0
    assert error.mean_abs > 0                 # the mean still sees the edges
    picture = error.difference_image()
    assert (picture[error.edges] == compare.EDGE_MARK).all()
    assert (picture[~error.edges] == 0).all()


def test_the_default_background_is_the_commonest_border_colour():
    pixels = np.full((8, 8, 3), 7, dtype=np.uint8)
    pixels[0, :3] = 200
    assert compare.border_background(pixels) == (7, 7, 7)


def test_images_of_different_sizes_are_refused():
    with pytest.raises(ValueError, match="sizes differ"):
        compare.compare_images(square_scene(40), square_scene(30))


# ---- the command line -------------------------------------------------------

def test_cli_reference_and_compare(tmp_path):
    frame, diff = tmp_path / "light.png", tmp_path / "diff.png"
    result = legacygl("reference", "examples/light.c", "-o", str(frame))
    assert result.returncode == 0, result.stderr
    assert np.array_equal(images.read_png(frame), render("light"))
    result = legacygl("compare", str(frame), str(frame), "--diff", str(diff))
    assert result.returncode == 0, result.stderr
    assert "within 1 level:  100.00%" in result.stdout
    assert diff.exists()


@pytest.mark.parametrize("command", [["reference", "examples/absent.c", "-o", "absent.png"],
                                     ["compare", "absent.png", "absent.png"]])
def test_cli_failures_exit_2_with_one_line(command):
    result = legacygl(*command)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "absent" in result.stderr
