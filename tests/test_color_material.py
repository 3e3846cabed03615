"""When the current colour reaches a material GL_COLOR_MATERIAL tracks: the import against
Mesa 22.3, order by order.

Mesa keeps glColor and glMaterial calls made outside glBegin/glEnd in its vertex
template and copies them into the GL state only at its flushes (the GLState docstring
says which): a glMaterial made before glEnable(GL_COLOR_MATERIAL) is copied over the
tracked property again at the next draw, so a program that never calls glColor is lit
with its glMaterial colour, not with the current colour the spec says glEnable applies.

Every order of glMaterial, glColorMaterial, glEnable(GL_COLOR_MATERIAL) and glColor
(and of the first three without glColor) is a named case, run as immediate calls, in a
display list compiled then called (GL_COMPILE), and in one compiled and executed at
once (GL_COMPILE_AND_EXECUTE); a few more cases pin the flushes between them (a query,
a draw, a repeated call), and random sequences of those calls check the rest. All the cases of one kind run in one program: each starts
from a reset that empties Mesa's template, and each case's feedback is told apart by a
glPassThrough marker (in the C program only; the import has no feedback mode).
"""
from __future__ import annotations

import itertools
import random
from dataclasses import replace

import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_MATERIAL, GL_DIFFUSE,
                                      GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK, GL_LIGHT0, GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT,
                                      GL_POINTS, GL_POSITION, GL_SPECULAR, GL_TRIANGLES)
from legacy_gl.addon.lighting.key import lighting_key
from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.reference.import_check import compare_feedback, predict_feedback
from legacy_gl.addon.script.libraries.display_lists import GL_COMPILE, GL_COMPILE_AND_EXECUTE
from legacy_gl.addon.script.runtime.interface import ScriptExit
from test_script_gl import Arr, Session, _c_call

GL_CURRENT_COLOR = 0x0B00
GL_FLAT, GL_SMOOTH = 0x1D00, 0x1D01
GREY = Arr("GLfloat", [0.5, 0.5, 0.5, 1.0])
STEPS = {
    "material": ("glMaterialfv", GL_FRONT, GL_DIFFUSE, GREY),
    "colormaterial": ("glColorMaterial", GL_FRONT, GL_DIFFUSE),
    "enable": ("glEnable", GL_COLOR_MATERIAL),
    "color": ("glColor3f", 0.25, 0.75, 0.125),
}
TRIANGLE = [("glBegin", GL_TRIANGLES), ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex2f", -0.5, -0.5),
            ("glVertex2f", 0.5, -0.5), ("glVertex2f", 0.0, 0.5), ("glEnd",)]
# Back to GL's defaults, with Mesa's template emptied: the glBegin finds attributes and no
# vertex (a full flush), the point leaves stored vertices, glLoadIdentity flushes them.
RESET = [("glDisable", GL_COLOR_MATERIAL), ("glColorMaterial", GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE),
         ("glMaterialfv", GL_FRONT_AND_BACK, GL_AMBIENT, Arr("GLfloat", [0.2, 0.2, 0.2, 1.0])),
         ("glMaterialfv", GL_FRONT_AND_BACK, GL_DIFFUSE, Arr("GLfloat", [0.8, 0.8, 0.8, 1.0])),
         ("glColor4f", 1.0, 1.0, 1.0, 1.0), ("glBegin", GL_POINTS), ("glVertex2f", 0.75, 0.75), ("glEnd",),
         ("glLoadIdentity",)]
SETUP = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
         ("glLightfv", GL_LIGHT0, GL_POSITION, Arr("GLfloat", [0.0, 0.0, 1.0, 0.0])),
         ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, Arr("GLfloat", [0.0, 0.0, 0.0, 1.0]))]


def _orders() -> list[tuple[str, ...]]:
    return (list(itertools.permutations(["material", "colormaterial", "enable", "color"]))
            + list(itertools.permutations(["material", "colormaterial", "enable"])))


def _in_list(calls: list, mode: str, number: int) -> list:
    if mode == "immediate":
        return calls
    if mode == "compile":
        return [("glNewList", number, GL_COMPILE), *calls, ("glEndList",), ("glCallList", number)]
    return [("glNewList", number, GL_COMPILE_AND_EXECUTE), *calls, ("glEndList",)]


def order_cases(mode: str) -> dict[str, list]:
    return {"-".join(order): _in_list([STEPS[step] for step in order] + TRIANGLE, mode, number)
            for number, order in enumerate(_orders(), 1)}


MORE = {
    # a query flushes the template (FLUSH_CURRENT): the glMaterial is no longer copied at the draw
    "material-query-colormaterial-enable": [STEPS["material"], ("glGetFloatv", GL_CURRENT_COLOR, Arr("GLfloat", [0.0] * 4)),
                                            STEPS["colormaterial"], STEPS["enable"], *TRIANGLE],
    # so does a draw
    "material-draw-colormaterial-enable": [STEPS["material"], *TRIANGLE, STEPS["colormaterial"], STEPS["enable"],
                                           *TRIANGLE],
    "colormaterial-material-draw-enable": [STEPS["colormaterial"], STEPS["material"], *TRIANGLE, STEPS["enable"],
                                           *TRIANGLE],
    # glDisable and glEnable again: the first glDisable's flush empties the template
    "material-colormaterial-enable-disable-enable": [STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                                                     ("glDisable", GL_COLOR_MATERIAL), STEPS["enable"], *TRIANGLE],
    # glColorMaterial with the mode in force does nothing at all
    "material-colormaterial-enable-colormaterial": [STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                                                    STEPS["colormaterial"], *TRIANGLE],
    # a glColor equal to the colour Mesa holds changes nothing at the flush: the grey stays
    "material-colormaterial-enable-draw-white": [STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                                                 *TRIANGLE, ("glColor3f", 1.0, 1.0, 1.0), *TRIANGLE],
    # another material property, and a glColor inside the primitive after its first triangle
    "material-colormaterial-enable-specular": [STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                                               ("glMaterialfv", GL_FRONT, GL_SPECULAR, Arr("GLfloat", [0.0, 0.0, 0.0, 1.0])),
                                               *TRIANGLE],
    "material-colormaterial-enable-color-inside": [
        STEPS["material"], STEPS["colormaterial"], STEPS["enable"], *TRIANGLE[:5],
        ("glVertex2f", -0.25, -0.25), ("glVertex2f", 0.25, -0.25), ("glColor3f", 0.25, 0.75, 0.125),
        ("glVertex2f", 0.0, 0.25), ("glVertex2f", -0.5, 0.0), ("glVertex2f", 0.5, 0.0), ("glVertex2f", 0.0, 0.75),
        ("glEnd",)],
    # the program: a sphere, no glColor
    "material-colormaterial-enable-sphere": [STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                                             ("glutSolidSphere", 0.5, 8, 6)],
    # a change of mode while enabled: with no vertices stored, the flush before the change gives
    # the pending colour to the old mode too; after a drawn primitive, to the new mode alone
    "mode-change": [("glColor3f", 0.0, 0.0, 0.0), ("glColorMaterial", GL_FRONT, GL_EMISSION), STEPS["enable"],
                    STEPS["color"], ("glColorMaterial", GL_FRONT, GL_SPECULAR), *TRIANGLE],
    "draw-mode-change": [*TRIANGLE, ("glColor3f", 0.0, 0.0, 0.0), ("glColorMaterial", GL_FRONT, GL_EMISSION),
                         STEPS["enable"], STEPS["color"], ("glColorMaterial", GL_FRONT, GL_SPECULAR), *TRIANGLE],
}

KINDS = ("immediate", "compile", "compile-and-execute")


def all_cases(kind: str) -> dict[str, list]:
    cases = order_cases(kind)
    if kind == "immediate":
        cases.update(MORE)
    return cases


def _program(cases: dict[str, list]) -> str:
    lines = ["#include <GL/glut.h>", "", "static void display(void)", "{",
             *(_c_call(name, args) for name, *args in SETUP)]
    for index, calls in enumerate(cases.values()):
        lines.append(f"    glPassThrough({index}.0f);")
        # (a query writes its answer: into a writable array, not a const compound literal)
        lines += [_c_call(name, args).replace("(const GLfloat[])", "(GLfloat[])") if name.startswith("glGet")
                  else _c_call(name, args) for name, *args in RESET + calls]
    lines += ["    glFlush();", "}", "", "int main(int argc, char **argv)", "{", "    glutInit(&argc, argv);",
              "    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);", "    glutInitWindowSize(64, 64);",
              '    glutCreateWindow("colour material");', "    glutDisplayFunc(display);", "    glutMainLoop();",
              "    return 0;", "}", ""]
    return "\n".join(lines)


def _imported(cases: dict[str, list]) -> dict[str, object]:
    """Each case's frame, from one run of every case in order (as the program runs them)."""
    session = Session()
    bounds = []

    def display():
        session.run(SETUP)
        for calls in cases.values():
            start = len(session.gl.state.primitives)
            session.run(RESET + calls)
            bounds.append((start, len(session.gl.state.primitives)))

    session.call("glutDisplayFunc", display)
    with pytest.raises(ScriptExit):
        session.call("glutMainLoop")
    frame = session.glut.frames[-1]
    return {name: replace(frame, primitives=frame.primitives[start:stop])
            for name, (start, stop) in zip(cases, bounds)}


def _mesa(cases: dict[str, list], folder) -> dict[str, list]:
    scene = folder / "colour_material.c"
    scene.write_text(_program(cases))
    items = reference_feedback(scene)
    split: list[list] = []
    for item in items:
        if item.kind == "PASS_THROUGH":
            split.append([])
        else:
            split[-1].append(item)
    assert len(split) == len(cases)
    return dict(zip(cases, split))


def _random_step(rng: random.Random, colour_inside: bool) -> list:
    def colour():
        return [rng.choice([0.0, 0.25, 0.5, 0.75, 1.0]) for _ in range(3)]

    k = rng.random()
    if k < 0.2:
        return [("glMaterialfv", rng.choice([GL_FRONT, GL_FRONT_AND_BACK]),
                 rng.choice([GL_DIFFUSE, GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_EMISSION, GL_SPECULAR]),
                 Arr("GLfloat", colour() + [1.0]))]
    if k < 0.32:
        return [("glColorMaterial", rng.choice([GL_FRONT, GL_FRONT_AND_BACK]),
                 rng.choice([GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE, GL_EMISSION, GL_SPECULAR]))]
    if k < 0.42:
        return [("glEnable", GL_COLOR_MATERIAL)]
    if k < 0.48:
        return [("glDisable", GL_COLOR_MATERIAL)]
    if k < 0.62:
        return [("glColor3f", *colour())]
    if k < 0.80:
        return TRIANGLE
    if k < 0.85:
        return [("glShadeModel", rng.choice([GL_FLAT, GL_SMOOTH]))]
    if k < 0.88:
        return [("glNormal3f", 0.0, 0.0, 1.0)]
    if k < 0.92 or not colour_inside:
        return [("glGetFloatv", GL_CURRENT_COLOR, Arr("GLfloat", [0.0] * 4))]
    return TRIANGLE[:3] + [("glColor3f", *colour())] + TRIANGLE[3:]


def random_cases(seed: int, count: int, kind: str) -> dict[str, list]:
    """Random sequences of the calls that move colour and material through Mesa's template:
    glMaterial, glColorMaterial, glEnable/glDisable, glColor (also inside a primitive), draws,
    a state change, glNormal and a query. In lists, without a glColor inside a primitive:
    Mesa's feedback of a list whose primitive changes colour midway reports triangles of its
    own (a display-list matter, not colour material)."""
    rng = random.Random(seed)
    cases = {}
    for number in range(1, count + 1):
        calls = [call for _ in range(rng.randint(3, 10)) for call in _random_step(rng, kind == "immediate")]
        cases[f"random{number}"] = _in_list(calls + TRIANGLE, kind, number)
    return cases


@pytest.mark.parametrize("kind", ["immediate", "compile"])
def test_random_sequences_light_as_mesa(kind, tmp_path):
    cases = random_cases(10, 60, kind)
    frames, mesa = _imported(cases), _mesa(cases, tmp_path)
    failures = []
    for name, frame in frames.items():
        check = compare_feedback(predict_feedback(frame), mesa[name], frame.viewport)
        if not check.passes(1e-5, 1e-5):
            failures.append(f"{name}: {check.summary()}")
    assert not failures, "\n".join(failures[:5])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    results = {}
    for kind in KINDS:
        cases = all_cases(kind)
        results[kind] = (_imported(cases), _mesa(cases, tmp_path_factory.mktemp(kind)))
    return results


CASES = [pytest.param(kind, name, id=f"{kind}:{name}") for kind in KINDS for name in all_cases(kind)]


@pytest.mark.parametrize("kind, name", CASES)
def test_colour_material_order_lights_as_mesa(runs, kind, name):
    frames, mesa = runs[kind]
    frame = frames[name]
    predicted = predict_feedback(frame)
    polygons = [item for item in predicted if item.kind == "POLYGON"]
    assert polygons, "the case draws nothing"
    check = compare_feedback(predicted, mesa[name], frame.viewport)
    assert check.passes(1e-5, 1e-5), check.summary()


def _drawn_setups(calls: list) -> list:
    session = Session()
    frame = session.frames(SETUP + calls)[-1]
    return [setup for primitive in frame.primitives for setup in primitive.setups]


def test_the_key_of_a_material_lit_primitive_is_that_of_the_same_material_without_tracking():
    # The order (no glColor): Mesa lights with the glMaterial grey, so the setup drops
    # colour material, and its key is the one of the same material never tracked.
    lit_by_material = _drawn_setups([STEPS["material"], STEPS["colormaterial"], STEPS["enable"], *TRIANGLE])
    never_tracked = _drawn_setups([STEPS["material"], *TRIANGLE])
    assert [s.color_material for s in lit_by_material] == [None]
    assert lit_by_material[0].front.diffuse == never_tracked[0].front.diffuse == (0.5, 0.5, 0.5, 1.0)
    assert lighting_key(lit_by_material[0]) == lighting_key(never_tracked[0])
    # After a glColor the colour is tracked again, and the key says so.
    tracked = _drawn_setups([STEPS["material"], STEPS["colormaterial"], STEPS["enable"], STEPS["color"], *TRIANGLE])
    assert [s.color_material for s in tracked] == [(GL_FRONT, GL_DIFFUSE)]
    assert lighting_key(tracked[0]) != lighting_key(never_tracked[0])
    assert lighting_key(tracked[0]).front.diffuse == "color"


def test_primitives_lit_by_the_material_share_one_setup():
    # Several primitives drawn in that state (a sphere's strips) share one setup, so they
    # make one batch, not one each.
    setups = _drawn_setups([STEPS["material"], STEPS["colormaterial"], STEPS["enable"],
                            ("glutSolidSphere", 0.5, 8, 6)])
    assert len(setups) > 1 and len({id(setup) for setup in setups}) == 1
    assert setups[0].color_material is None
