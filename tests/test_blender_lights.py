"""GL lights as Blender lights, the light model on the Scene, and live edits (issue 11).

An imported scene with a directional, a positional and a spot light (``THREE_LIGHTS``) becomes
a Sun, a Point and a Spot placed and turned as GL has them; Blender's own lighting of them
changes no pixel (their energy ×100 and 0 render bit for bit as imported, Cycles and EEVEE);
their GL parameters and the scene's light model show in the Properties editor's panels; and
editing a light's diffuse, a material's shininess or the scene's global ambient in Blender
renders what Mesa draws from the program with the edited value. bpy in this process.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import bpy
import numpy as np
import pytest

from legacy_gl.addon.reference import compare, harness, images
from legacy_gl.addon.scene.description import describe
from legacy_gl.addon.script.importer import import_script
from legacy_gl.operators import panels, pipeline, scene_builder

THREE_LIGHTS = """#include <GL/glut.h>
void display(void) {
    GLfloat sun[] = {1.0f, 0.8f, 1.3f, 0.0f};
    GLfloat bulb[] = {-1.5f, 0.5f, 1.0f, 1.0f};
    GLfloat spot[] = {0.0f, 2.0f, 1.0f, 1.0f};
    GLfloat down[] = {0.0f, -1.0f, -0.4f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, bulb);
    glLightfv(GL_LIGHT2, GL_POSITION, spot);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, down);
    glutSolidSphere(1.0, 24, 16);
    glFlush();
}
void reshape(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}
int main(int argc, char **argv) {
    GLfloat diffuse0[] = {0.6f, 0.5f, 0.4f, 1.0f};
    GLfloat diffuse1[] = {$DIFFUSE1, 1.0f};
    GLfloat diffuse2[] = {0.8f, 0.8f, 0.3f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {$AMBIENT, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(120, 120);
    glutCreateWindow("three lights");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, diffuse2);
    glLightfv(GL_LIGHT2, GL_SPECULAR, white);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, $SHININESS);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""
AS_WRITTEN = {"DIFFUSE1": (0.2, 0.4, 0.7), "AMBIENT": (0.1, 0.1, 0.15), "SHININESS": 20.0}
ENGINES = ("cycles", "eevee")


def write_program(folder, name: str = "three.c", **values):
    """THREE_LIGHTS with ``values`` (else AS_WRITTEN) filled in for its $NAMEs, written to ``folder``."""
    filled = THREE_LIGHTS
    for key, value in {**AS_WRITTEN, **values}.items():
        text = ", ".join(f"{v}f" for v in value) if isinstance(value, tuple) else f"{value}f"
        filled = filled.replace(f"${key}", text)
    path = folder / name
    path.write_text(filled)
    return path


@pytest.fixture
def scene():
    pipeline.empty_file()
    return bpy.context.scene


@pytest.fixture
def program(tmp_path):
    return write_program(tmp_path)


def _import(path):
    assert bpy.ops.import_scene.legacy_gl(filepath=str(path)) == {"FINISHED"}
    return {obj.legacy_gl_light.index: obj for obj in bpy.data.objects if obj.legacy_gl_light.is_light}


def _render(scene, engine: str, path) -> np.ndarray:
    pipeline.render_png(scene, engine, path)
    return images.read_png(path)


def _assert_gl_exact(image, reference) -> compare.ImageError:
    error = compare.compare_images(image, reference)
    assert error.within_1 >= 0.999 and error.mean_abs <= 0.1, error.summary()
    return error


def _gl_material():
    return next(m for m in bpy.data.materials if m.legacy_gl.is_gl)


def _unit(vector) -> np.ndarray:
    vector = np.asarray(vector, dtype=np.float64)
    return vector / np.linalg.norm(vector)


# -- the lights as Blender lights -----------------------------------------------------------------
def test_each_gl_light_is_a_blender_light_drawn_where_gl_has_it(scene, program):
    lights = _import(program)
    setup = describe(import_script(str(program)).frame)
    eye_to_world = setup.eye_to_world
    gl_lights = dict(setup.batches[0].setup.enabled_lights)
    assert {i: obj.data.type for i, obj in lights.items()} == {0: "SUN", 1: "POINT", 2: "SPOT"}
    assert all(obj.type == "LIGHT" and obj.legacy_gl_light.imported for obj in lights.values())
    rotation = eye_to_world[:3, :3]

    # The Sun shines along its -Z: its +Z points towards GL's directional light.
    sun = np.array(lights[0].matrix_world)
    np.testing.assert_allclose(sun[:3, 2], _unit(rotation @ np.array(gl_lights[0].position[:3])), atol=1e-6)
    # The Point stands at GL's position.
    np.testing.assert_allclose(np.array(lights[1].location), (eye_to_world @ gl_lights[1].position)[:3], atol=1e-5)
    # The Spot stands there too and shines along its -Z, GL's spot direction; its cone is 2 · cutoff.
    spot = np.array(lights[2].matrix_world)
    np.testing.assert_allclose(spot[:3, 3], (eye_to_world @ gl_lights[2].position)[:3], atol=1e-5)
    world_spot = rotation @ np.array(gl_lights[2].spot_direction)
    np.testing.assert_allclose(-spot[:3, 2], _unit(world_spot), atol=1e-6)
    assert lights[2].data.spot_size == pytest.approx(math.radians(2 * 30.0))
    # What the drivers read (the world matrix times the local spot direction) is GL's direction.
    gl = lights[2].legacy_gl_light
    np.testing.assert_allclose(spot[:3, :3] @ np.array(gl.spot_direction), world_spot, atol=1e-6)
    assert gl.spot_cutoff == 30.0 and gl.spot_exponent == 4.0
    # Colour and power mirror GL's diffuse (brightest channel 1, power by that channel).
    assert tuple(lights[1].data.color) == pytest.approx((0.2 / 0.7, 0.4 / 0.7, 1.0))
    assert lights[1].data.energy == pytest.approx(4 * math.pi ** 2 * 0.7)
    assert lights[0].data.energy == pytest.approx(math.pi * 0.6)


def test_a_directional_light_with_spot_values_is_a_sun_keeping_them(scene):
    from legacy_gl.addon.gl.state import LightSource
    from legacy_gl.operators.gl_lights import build_light
    light = LightSource(position=(0.0, 1.0, 0.0, 0.0), spot_cutoff=45.0, spot_exponent=8.0,
                        spot_direction=(0.3, -1.0, 0.2), diffuse=(0.5, 0.5, 0.5, 1.0))
    obj = build_light("sun with a cone", 3, light, np.eye(4))
    gl = obj.legacy_gl_light
    assert obj.data.type == "SUN" and not gl.positional
    assert gl.spot_cutoff == 45.0 and gl.spot_exponent == 8.0
    np.testing.assert_allclose(np.array(obj.matrix_world)[:3, :3] @ np.array(gl.spot_direction), (0.3, -1.0, 0.2),
                               atol=1e-6)


def test_editing_an_imported_light_s_gl_values_redraws_its_blender_light(scene, program):
    lights = _import(program)
    gl = lights[2].legacy_gl_light
    gl.spot_cutoff = 60.0
    assert lights[2].data.spot_size == pytest.approx(math.radians(120.0))
    gl.spot_cutoff = 0.0  # GL's 0° cone: Blender's smallest, 1°
    assert lights[2].data.spot_size == pytest.approx(math.radians(1.0))
    gl.spot_cutoff = 180.0
    assert lights[2].data.type == "POINT"
    lights[1].legacy_gl_light.positional = False
    assert lights[1].data.type == "SUN"
    lights[0].legacy_gl_light.diffuse = (0.0, 0.5, 0.25, 1.0)
    assert tuple(lights[0].data.color) == pytest.approx((0.0, 1.0, 0.5))


def test_apply_gl_lighting_leaves_imported_lights_as_the_script_has_them(scene, program):
    lights = _import(program)
    before = {i: tuple(obj.legacy_gl_light.diffuse) for i, obj in lights.items()}
    cube = bpy.data.objects.new("cube", bpy.data.meshes.new("cube"))
    scene.collection.objects.link(cube)
    cube.data.materials.append(bpy.data.materials.new("plain"))
    bpy.context.view_layer.objects.active = cube
    cube.select_set(True)
    assert bpy.ops.object.legacy_gl_apply() == {"FINISHED"}
    assert {i: tuple(obj.legacy_gl_light.diffuse) for i, obj in lights.items()} == before
    assert sorted(obj.legacy_gl_light.index for obj in lights.values()) == [0, 1, 2]


@pytest.mark.parametrize("engine", ENGINES)
def test_blender_s_own_lighting_changes_no_pixel(scene, program, tmp_path, engine):
    """The imported lights at their energy, ×100 and 0: the same image bit for bit, GL-exact."""
    lights = _import(program)
    imported = _render(scene, engine, tmp_path / "imported.png")
    _assert_gl_exact(imported, harness.render_reference(program))
    energies = {obj: obj.data.energy for obj in lights.values()}
    assert all(energy > 0 for energy in energies.values())
    for factor in (100.0, 0.0):
        for obj, energy in energies.items():
            obj.data.energy = energy * factor
        scaled = _render(scene, engine, tmp_path / f"x{factor:g}.png")
        assert np.array_equal(scaled, imported), (factor, np.abs(scaled.astype(int) - imported).max())


# -- the light model on the scene ----------------------------------------------------------------
def test_the_import_sets_the_scene_s_light_model_and_its_material_follows(scene, program, tmp_path):
    _import(program)
    model = scene.legacy_gl_light_model
    assert tuple(model.ambient) == pytest.approx((0.1, 0.1, 0.15, 1.0))
    assert not (model.local_viewer or model.two_side or model.separate_specular)
    material = _gl_material()
    assert material.legacy_gl.follows_scene_model
    model.ambient = (0.3, 0.2, 0.1, 1.0)
    model.local_viewer = True
    assert tuple(material.legacy_gl.model_ambient) == pytest.approx((0.3, 0.2, 0.1, 1.0))
    assert material.legacy_gl.local_viewer

    # A second script drawn under another model keeps its own; the scene's stays the first's.
    other = write_program(tmp_path, "other.c", AMBIENT=(0.5, 0.0, 0.0))
    assert bpy.ops.import_scene.legacy_gl(filepath=str(other)) == {"FINISHED"}
    second = next(m for m in bpy.data.materials if m.legacy_gl.is_gl and m != material)
    assert not second.legacy_gl.follows_scene_model
    assert tuple(second.legacy_gl.model_ambient) == pytest.approx((0.5, 0.0, 0.0, 1.0))
    assert tuple(model.ambient) == pytest.approx((0.3, 0.2, 0.1, 1.0))
    model.ambient = (0.0, 0.0, 0.0, 1.0)
    assert tuple(second.legacy_gl.model_ambient) == pytest.approx((0.5, 0.0, 0.0, 1.0))
    assert tuple(material.legacy_gl.model_ambient) == (0.0, 0.0, 0.0, 1.0)
    # Following the scene's model again takes its values.
    second.legacy_gl.follows_scene_model = True
    assert tuple(second.legacy_gl.model_ambient) == (0.0, 0.0, 0.0, 1.0)


def test_the_scene_s_model_is_the_one_most_batches_are_drawn_under(scene, tmp_path):
    """A sphere under ambient A, then a smaller one under B: the scene takes A (most of the
    triangles), though B is the last batch's; B's material keeps its own."""
    source = write_program(tmp_path).read_text()
    source = source.replace("    glutSolidSphere(1.0, 24, 16);\n", """    glutSolidSphere(1.0, 24, 16);
    {
        GLfloat other[] = {0.4f, 0.0f, 0.4f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, other);
        glTranslatef(-1.0f, 0.0f, 0.0f);
        glutSolidSphere(0.5, 12, 8);
    }
""")
    path = tmp_path / "mixed.c"
    path.write_text(source)
    built = scene_builder.import_into(scene, path, use_nodes=False)
    assert len(built.materials) == 2
    assert tuple(scene.legacy_gl_light_model.ambient) == pytest.approx((0.1, 0.1, 0.15, 1.0))
    follows = {tuple(round(v, 6) for v in m.legacy_gl.model_ambient): m.legacy_gl.follows_scene_model
               for m in built.materials}
    assert follows == {(0.1, 0.1, 0.15, 1.0): True, (0.4, 0.0, 0.4, 1.0): False}


def test_a_failing_import_puts_the_scene_s_model_back(scene, program, monkeypatch):
    before = tuple(scene.legacy_gl_light_model.ambient)

    def broken(material, mode):
        raise ValueError("no group today")
    monkeypatch.setattr(scene_builder, "install_node_shading", broken)
    with pytest.raises(ValueError, match="no group"):
        scene_builder.import_into(scene, program)
    assert tuple(scene.legacy_gl_light_model.ambient) == before
    assert not any(m.legacy_gl.is_gl for m in bpy.data.materials)


# -- the panels ----------------------------------------------------------------------------------
class _Layout:
    """Records what a panel draws: (owner's RNA type, property) for every prop, labels' text."""

    def __init__(self):
        self.props, self.labels = [], []

    def prop(self, owner, name, **_):
        self.props.append(name)

    def label(self, text="", **_):
        self.labels.append(text)

    def __getattr__(self, name):  # operator, row, column, box...: chain into the same record
        return lambda *args, **kwargs: self


def _draw(panel, context) -> _Layout:
    layout = _Layout()
    panel.draw(SimpleNamespace(layout=layout), context)
    return layout


def test_the_light_tab_shows_an_imported_light_s_gl_parameters(scene, program):
    lights = _import(program)
    for index, obj in lights.items():
        context = SimpleNamespace(object=obj)
        assert panels.DATA_PT_legacy_gl_light.poll(context) and panels.OBJECT_PT_legacy_gl_light.poll(context)
        drawn = _draw(panels.DATA_PT_legacy_gl_light, context)
        assert drawn.labels[0] == f"GL_LIGHT{index}"
        assert {"enabled", "ambient", "diffuse", "specular", "positional", "spot_direction", "spot_exponent",
                "spot_cutoff", "constant_attenuation", "linear_attenuation", "quadratic_attenuation"} <= set(drawn.props)
    assert getattr(bpy.types, "DATA_PT_legacy_gl_light", None) is not None


def test_the_light_model_shows_in_the_scene_tab_and_on_a_material_only_where_it_differs(scene, program):
    _import(program)
    drawn = _draw(panels.SCENE_PT_legacy_gl_light_model, SimpleNamespace(scene=scene))
    assert drawn.props == ["ambient", "local_viewer", "two_side", "separate_specular"]
    assert getattr(bpy.types, "SCENE_PT_legacy_gl_light_model", None) is not None
    material = _gl_material()
    model_names = {"model_ambient", "local_viewer", "two_side", "separate_specular"}
    shown = set(_draw(panels.MATERIAL_PT_legacy_gl, SimpleNamespace(material=material)).props)
    assert "follows_scene_model" in shown and not model_names & shown
    material.legacy_gl.follows_scene_model = False
    shown = set(_draw(panels.MATERIAL_PT_legacy_gl, SimpleNamespace(material=material)).props)
    assert model_names <= shown


# -- live edits against Mesa running the edited program -------------------------------------------
# edit → (what it edits: lights by index, the GL material and the scene → the property group;
# the property; the value in Blender; the value written into the program for Mesa)
EDITS = {
    "light diffuse": (lambda lights, material, scene: lights[1].legacy_gl_light, "diffuse",
                      (0.9, 0.1, 0.3, 1.0), {"DIFFUSE1": (0.9, 0.1, 0.3)}),
    "material shininess": (lambda lights, material, scene: material.legacy_gl.front, "shininess", 3.0,
                           {"SHININESS": 3.0}),
    "scene global ambient": (lambda lights, material, scene: scene.legacy_gl_light_model, "ambient",
                             (0.4, 0.25, 0.05, 1.0), {"AMBIENT": (0.4, 0.25, 0.05)}),
}


@pytest.mark.parametrize("engine", ENGINES)
def test_live_edits_render_what_mesa_draws_with_the_edited_value(scene, program, tmp_path, engine):
    """Each edit made in Blender (no re-import), rendered, against Mesa's frame of the program with
    that value written in; the edit shows (Mesa's frame differs from the unedited one), and
    putting the value back renders the unedited frame again."""
    lights = _import(program)
    material = _gl_material()
    unedited = harness.render_reference(program)
    _assert_gl_exact(_render(scene, engine, tmp_path / "unedited.png"), unedited)
    for name, (group_of, prop, value, written) in EDITS.items():
        group = group_of(lights, material, scene)
        before = getattr(group, prop)
        before = tuple(before) if hasattr(before, "__len__") else before
        setattr(group, prop, value)
        folder = tmp_path / name.replace(" ", "-")
        folder.mkdir()
        reference = harness.render_reference(write_program(folder, **written))
        assert compare.compare_images(reference, unedited).within_1 < 0.9, name  # the edit changes the frame
        error = _assert_gl_exact(_render(scene, engine, folder / "edited.png"), reference)
        print(f"\n{engine} {name}: within 1 {error.within_1 * 100:.3f} %, mean {error.mean_abs:.4f}")
        setattr(group, prop, before)
    _assert_gl_exact(_render(scene, engine, tmp_path / "put-back.png"), unedited)


def test_a_keyed_scene_light_model_reaches_its_materials_at_each_frame(scene, program, tmp_path):
    """The animation system sets a keyed value without the property's update: the frame-change
    handler must still carry the scene's keyed global ambient into the materials that follow it,
    so each frame renders as Mesa draws the program with that frame's ambient."""
    _import(program)
    material = _gl_material()
    assert material.legacy_gl.follows_scene_model
    model = scene.legacy_gl_light_model
    unedited = tuple(model.ambient)
    edited = (0.4, 0.25, 0.05, 1.0)
    model.keyframe_insert("ambient", frame=1)
    model.ambient = edited
    model.keyframe_insert("ambient", frame=5)
    (tmp_path / "edited").mkdir()
    written = harness.render_reference(write_program(tmp_path / "edited", AMBIENT=edited[:3]))
    references = {1: harness.render_reference(program), 5: written}
    assert compare.compare_images(references[5], references[1]).within_1 < 0.9  # the key shows
    for frame in (5, 1, 5):
        scene.frame_set(frame)
        keyed = unedited if frame == 1 else edited
        assert tuple(material.legacy_gl.model_ambient) == pytest.approx(keyed), frame
        _assert_gl_exact(_render(scene, "cycles", tmp_path / f"frame{frame}.png"), references[frame])


AMBIENT_PER_CLICK = r"""
#include <GL/glut.h>
static int clicks = 0;
static void display(void) {
    GLfloat ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ambient[0] += 0.3f * clicks;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glutSolidSphere(1.0, 16, 12);
    glFlush();
}
static void mouse(int button, int state, int x, int y) {
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) { clicks++; glutPostRedisplay(); }
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow(argv[0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.5, 1.5, -1.5, 1.5, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
"""


def test_a_light_model_changed_by_an_event_is_keyed_on_the_material(scene, tmp_path):
    """Each click raises the global ambient's red: frame 1 follows the scene's model (the first
    frame's), the later frames key the material's own model; each renders as Mesa draws it."""
    from legacy_gl.operators import event_animation
    script = tmp_path / "ambient.c"
    script.write_text(AMBIENT_PER_CLICK)
    animation = event_animation.import_animated(scene, script, clicks=2)
    material = animation.built.materials[0]
    assert {"legacy_gl.follows_scene_model", "legacy_gl.model_ambient"} <= set(animation.keyed_paths[repr(material)])
    assert tuple(scene.legacy_gl_light_model.ambient) == pytest.approx((0.1, 0.1, 0.1, 1.0))
    references = [harness.render_reference(script, clicks=clicks) for clicks in range(3)]
    assert compare.compare_images(references[1], references[0]).within_1 < 0.9  # the clicks show
    for frame, reference in enumerate(references, start=1):
        scene.frame_set(frame)
        assert material.legacy_gl.follows_scene_model == (frame == 1)
        _assert_gl_exact(_render(scene, "cycles", tmp_path / f"frame{frame}.png"), reference)
