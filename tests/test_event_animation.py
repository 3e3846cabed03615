"""Events as a Blender animation (``operators.event_animation``): movelight.c's clicks, keyed.

Blender frame N + 1 must render what Mesa draws after N clicks (Cycles, in this process,
against ``harness.render_reference``: ≥ 99.9 % within 1 level away from edges, mean ≤ 0.1,
the GL-exact parity bars) for each way the corners are lit: geometry-node drivers (the
default), the numpy method (the frame-change handler) and baked colours (one object per
changed frame). Also: the keys exist and are constant, frames differ, a frame whose
objects differ in structure is refused naming the frame, and the operator and
``./legacygl render --animate --frame N`` expose it.
"""
from __future__ import annotations

from pathlib import Path

import bpy
import numpy as np
import pytest

from command_line import ROOT, render_command
from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.addon.script.runtime.interface import ScriptError
from legacy_gl.nodes import handlers
from legacy_gl.nodes import materials as node_materials
from legacy_gl.operators import event_animation, pipeline, render_settings, scene_builder

MOVELIGHT = ROOT / "examples" / "movelight.c"
CLICKS = 5
WITHIN_1_BAR, MEAN_BAR = 0.999, 0.1


@pytest.fixture(scope="module")
def references():
    """Mesa's frame after 0, 1 and 5 clicks."""
    return {clicks: harness.render_reference(MOVELIGHT, clicks=clicks) for clicks in (0, 1, CLICKS)}


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


def _render_frame(scene, frame: int, folder: Path) -> np.ndarray:
    scene.frame_set(frame)
    output = folder / f"frame_{frame}.png"
    pipeline.render_png(scene, "cycles", output)
    return images.read_png(output)


def _assert_matches(image, reference, what: str) -> compare.ImageError:
    error = compare.compare_images(image, reference)
    print(f"{what}: within 1 {error.within_1 * 100:.4f} %, mean {error.mean_abs:.4f}")
    assert error.within_1 >= WITHIN_1_BAR and error.mean_abs <= MEAN_BAR, f"{what}\n{error.summary()}"
    return error


def _keyframes(owner, path: str) -> list:
    action = owner.animation_data.action if owner.animation_data else None
    curves = [curve for curve in handlers.keyed_fcurves(action) if curve.data_path == path] if action else []
    return [point for curve in curves for point in curve.keyframe_points]


def test_default_animation_renders_mesa_s_frame_after_each_click(scene, references, tmp_path):
    animation = event_animation.import_animated(scene, MOVELIGHT, clicks=CLICKS)
    assert animation.frame_count == CLICKS + 1
    assert (scene.frame_start, scene.frame_end) == (1, CLICKS + 1)
    light = next(obj for obj in animation.built.lights if obj.legacy_gl_light.index == 0)
    keys = _keyframes(light, "location")
    assert sorted({point.co[0] for point in keys}) == [float(n) for n in range(1, CLICKS + 2)]
    assert all(point.interpolation == "CONSTANT" for point in keys)
    # The light turns 30° a click about x around the origin: frame 2 keys it there.
    scene.frame_set(2)
    start = np.array([0.0, 0.0, 1.5])
    turned = np.array(light.matrix_world.translation)
    assert np.isclose(np.linalg.norm(turned), 1.5, atol=1e-5)
    assert np.isclose(np.degrees(np.arccos(turned @ start / 1.5 ** 2)), 30.0, atol=1e-3)
    # The wire cube drawn at the light moves with it: geometry, so one object per frame.
    visible_per_frame = []
    for frame in (1, 2):
        scene.frame_set(frame)
        visible_per_frame.append({obj.name for obj in animation.built.objects if not obj.hide_render})
    assert visible_per_frame[0] != visible_per_frame[1]

    renders = {frame: _render_frame(scene, frame, tmp_path) for frame in (1, 2, CLICKS + 1)}
    for frame, image in renders.items():
        _assert_matches(image, references[frame - 1], f"Blender frame {frame} vs Mesa after {frame - 1} clicks")
    frames_apart = compare.compare_images(renders[1], renders[2])
    assert frames_apart.mean_abs > 1.0, "frames 1 and 2 should differ: the light moved"
    stale = compare.compare_images(renders[2], references[0])
    assert stale.within_1 < WITHIN_1_BAR, "frame 2 must not pass as the un-clicked frame"


def _render_in_animation(scene, frame: int, folder: Path) -> np.ndarray:
    """Renders ``frame`` as a render of the animation does (its own depsgraph, frame handlers),
    starting from frame 1 being current."""
    scene.frame_set(1)
    render_settings.configure_colour_management(scene)
    render_settings.configure_engine(scene, "cycles")
    scene.frame_start = scene.frame_end = frame
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = str(folder / "sequence_####")
    with pipeline.blender_stdout_silenced():
        bpy.ops.render.render(animation=True, scene=scene.name)
    return images.read_png(folder / f"sequence_{frame:04d}.png")


@pytest.mark.parametrize("method", ["GEOMETRY_NODES", "NUMPY", "BAKED"])
def test_colour_methods_follow_the_animation(scene, references, tmp_path, method):
    """GEOMETRY_NODES: drivers; NUMPY: corners re-lit by the frame-change handler from the keyed
    values; BAKED (no node groups): every frame's lit colours are geometry of their own, shown on
    their frame. Frame 2 as a still after frame_set, the last frame inside an animation render."""
    animation = event_animation.import_animated(scene, MOVELIGHT, clicks=CLICKS, use_nodes=method != "BAKED")
    if method == "NUMPY":
        assert handlers.on_frame_change in bpy.app.handlers.frame_change_pre
        for material in animation.built.materials:
            if material.legacy_gl.is_gl:
                node_materials.install_shading(material, material[node_materials.MODE_PROPERTY], "NUMPY")
    _assert_matches(_render_frame(scene, 2, tmp_path), references[1], f"{method} frame 2 (still)")
    _assert_matches(_render_in_animation(scene, CLICKS + 1, tmp_path), references[CLICKS],
                    f"{method} frame {CLICKS + 1} (animation render)")


def test_phong_animation_matches_mesa_s_per_fragment_reference(scene, tmp_path):
    """Phong: the shader groups read the keyed light through their drivers (the Phong parity bars)."""
    event_animation.import_animated(scene, MOVELIGHT, clicks=CLICKS, shading="PHONG")
    for frame in (2, CLICKS + 1):
        error = compare.compare_images(_render_frame(scene, frame, tmp_path),
                                       harness.render_reference(MOVELIGHT, clicks=frame - 1, phong=True))
        print(f"PHONG frame {frame}: within 2 {error.within_2 * 100:.4f} %, mean {error.mean_abs:.4f}")
        assert error.within_2 >= 0.995 and error.mean_abs <= 0.5, error.summary()


_EVERYTHING_CHANGES_PROGRAM = r"""
#include <GL/glut.h>
static int clicks = 0;
static void display(void) {
    GLfloat diffuse[] = {1.0, 0.3 * clicks, 0.2, 1.0};
    GLfloat specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat position[] = {1.0, 1.0, 2.0, 0.0};
    glClearColor(0.1 * clicks, 0.05, 0.1, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(1.5 * clicks, 0.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0 + 20.0 * clicks);
    glutSolidSphere(1.0, 24, 16);
    glFlush();
}
static void reshape(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0 + 5.0 * clicks, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}
static void mouse(int button, int state, int x, int y) {
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        clicks++;
        reshape(96, 72);
        glutPostRedisplay();
    }
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(96, 72);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
"""


def test_camera_material_and_clear_colour_keys_match_mesa(scene, tmp_path):
    """Each click moves the eye (gluLookAt), widens the field of view and changes the material
    and the clear colour: all of it keyed."""
    script = tmp_path / "everything.c"
    script.write_text(_EVERYTHING_CHANGES_PROGRAM)
    animation = event_animation.import_animated(scene, script, clicks=2)
    keyed = animation.keyed_paths
    camera, material = animation.built.camera, animation.built.materials[0]
    assert {"location", "rotation_quaternion"} <= set(keyed[repr(camera)]) and "lens" in keyed[repr(camera.data)]
    assert {"legacy_gl.front.diffuse", "legacy_gl.front.shininess"} <= set(keyed[repr(material)])
    assert "color" in keyed[repr(animation.built.world)] and repr(animation.built.world.node_tree) in keyed
    # The sphere stays put in the world, but draw_order places each triangle's depth along the
    # view to keep GL's ordering: with the eye moving, each frame gets a sphere of its own.
    assert len(animation.built.objects) == 3
    for frame in (1, 3):
        _assert_matches(_render_frame(scene, frame, tmp_path), harness.render_reference(script, clicks=frame - 1),
                        f"everything.c Blender frame {frame}")


_CHANGING_PROGRAM = r"""
#include <GL/glut.h>
static int clicks = 0;
static void display(void) {
    GLfloat red[] = {1.0, 0.0, 0.0, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glutSolidSphere(0.5, 8, 6);
    if (clicks > 0) {
        glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
        glTranslatef(1.0, 0.0, 0.0);
        glutSolidSphere(0.3, 8, 6);
    }
    glFlush();
}
static void mouse(int button, int state, int x, int y) {
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) { clicks++; glutPostRedisplay(); }
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 48);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2.0, 2.0, -1.5, 1.5, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
"""


def test_a_frame_drawing_other_objects_is_refused_naming_it_and_the_file_is_unchanged(scene, tmp_path):
    script = tmp_path / "grows.c"
    script.write_text(_CHANGING_PROGRAM)
    scene.render.resolution_x = 123
    before = {name: len(getattr(bpy.data, name)) for name in ("objects", "meshes", "materials", "actions")}
    with pytest.raises(ScriptError) as raised:
        event_animation.import_animated(scene, script, clicks=2)
    message = str(raised.value)
    print(message)
    assert "grows.c" in message and "frame 1" in message and "objects" in message
    assert before == {name: len(getattr(bpy.data, name)) for name in before}
    assert scene.render.resolution_x == 123 and scene.legacy_gl.source == "" and scene.camera is None
    # Without animation the same script imports (its last frame).
    scene_builder.import_into(scene, script, clicks=2)


def test_the_operator_animates_only_when_asked(scene):
    assert bpy.ops.import_scene.legacy_gl(filepath=str(MOVELIGHT), clicks=2) == {"FINISHED"}
    assert scene.frame_end == 250 and not any(obj.animation_data and obj.animation_data.action
                                              for obj in bpy.data.objects)
    pipeline.empty_file()
    scene = bpy.context.scene
    assert bpy.ops.import_scene.legacy_gl(filepath=str(MOVELIGHT), clicks=2, animate_events=True) == {"FINISHED"}
    assert (scene.frame_start, scene.frame_end) == (1, 3)
    assert any(_keyframes(obj, "location") for obj in bpy.data.objects if obj.legacy_gl_light.is_light)


def test_render_command_renders_the_chosen_frame(references, tmp_path):
    output = tmp_path / "frame2.png"
    result = render_command(MOVELIGHT, "--clicks", CLICKS, "--animate", "--frame", 2, "-o", output)
    assert result.returncode == 0, result.stderr
    _assert_matches(images.read_png(output), references[1], "legacygl render --animate --frame 2")
    refused = render_command(MOVELIGHT, "--animate", "--frame", 3, "-o", output)
    assert refused.returncode == 1 and "frames 1 to 1" in refused.stderr
