"""The interpreter against Mesa: for each example and each scene of our own (with the
keys and clicks that change them), the imported frame, lit by the core, must predict
Mesa's GL_3D_COLOR feedback of the same program: the same points, lines and
triangles in the same order, positions within 1e-5 (normalised device coordinates)
and colours within 1e-5. The scene description the Blender side builds from
(``describe``'s batches) must hold the same triangles, matched by position.

The matcher's own rules (culling, facing, two-sided colours, separate specular, flat
shading, points and lines) are pinned first, against GL call lists replayed in
Python (GLState) and in Mesa (MesaReplay), so that a failure below points at the
interpreter and not at the matcher."""
from __future__ import annotations

import dataclasses
import functools
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_BACK, GL_CULL_FACE, GL_CW, GL_DIFFUSE, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK,
                                      GL_LIGHT0, GL_LIGHTING, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_TWO_SIDE,
                                      GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_POINTS, GL_POSITION, GL_QUADS,
                                      GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SPECULAR, GL_TRIANGLES)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.reference.import_check import (check_description, check_frame, compare_feedback,
                                                    predict_feedback)
from legacy_gl.addon.scene.description import Frame

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SCENES = ROOT / "tests" / "scenes"
TOLERANCE = 1e-5

# (script, keys, clicks): the examples as issue 3 names them, and every scene of ours
# with the events that change it.
CASES = [
    *[(EXAMPLES / "tent.c", keys, 0) for keys in ("", "t", "s", "ts")],
    *[(EXAMPLES / "movelight.c", "", clicks) for clicks in (0, 1, 5)],
    (EXAMPLES / "light.c", "", 0),
    (SCENES / "spotlights.c", "", 0),
    (SCENES / "spotlights.c", "a<F1>", 0),
    (SCENES / "directional.c", "", 0),
    (SCENES / "directional.c", "sl+", 0),
    (SCENES / "directional.c", "--", 0),
    (SCENES / "twoside.c", "", 0),
    (SCENES / "twoside.c", "t", 3),
    (SCENES / "colormaterial.c", "", 0),
    (SCENES / "colormaterial.c", "f", 0),
    (SCENES / "normals.c", "", 0),
    (SCENES / "normals.c", "z", 0),
    (SCENES / "scales.c", "", 0),
    (SCENES / "scales.c", "n", 0),
    (SCENES / "lightspaces.c", "", 0),
    (SCENES / "lightspaces.c", "<LEFT><UP><UP>", 3),
    (SCENES / "lightspaces.c", "<RIGHT><DOWN><DOWN><DOWN>", 7),
    (SCENES / "displaylists.c", "", 0),
    (SCENES / "displaylists.c", "", 2),
    (SCENES / "primitives.c", "", 0),
    (SCENES / "primitives.c", "f", 0),
    (SCENES / "cconstructs.c", "", 0),
    (SCENES / "cconstructs.c", "3e<F2>", 2),
    (SCENES / "cconstructs.c", "p<F2>", 1),
    (SCENES / "localviewer.c", "", 0),
    (SCENES / "localviewer.c", "ls", 0),
    (SCENES / "clipsphere.c", "", 0),
    (SCENES / "clipsphere.c", "p", 0),
    (SCENES / "clipteapot.c", "", 0),
    (SCENES / "clipteapot.c", "s", 0),
    (SCENES / "clipteapot.c", "sc", 0),
    (SCENES / "culling.c", "", 0),
    (SCENES / "culling.c", "t", 0),
    (SCENES / "arrays_mesh.c", "", 0),
    (SCENES / "arrays_mesh.c", "fs", 0),
    (SCENES / "arrays_strips.c", "", 0),
    (SCENES / "arrays_strips.c", "f", 0),
    (SCENES / "eval_bezmesh.c", "", 0),
    (SCENES / "eval_bezmesh.c", "fm", 0),
    (SCENES / "eval_curves.c", "", 0),
    (SCENES / "eval_curves.c", "wl", 0),
    # fog and blending change neither the lit colours nor the positions feedback reports
    (SCENES / "fog_linear.c", "", 0),
    (SCENES / "fog_linear.c", "sf", 0),
    (SCENES / "fog_exp.c", "", 0),
    (SCENES / "fog_exp.c", "d", 0),
    (SCENES / "fog_exp2.c", "", 0),
    (SCENES / "fog_exp2.c", "c", 0),
    (SCENES / "fog_lines.c", "", 0),
    (SCENES / "fog_lines.c", "l", 0),
    (SCENES / "blend_alpha.c", "", 0),
    (SCENES / "blend_alpha.c", "fl", 0),
    (SCENES / "blend_add.c", "", 0),
    (SCENES / "blend_add.c", "x", 0),
    (SCENES / "draworder.c", "", 0),
    (SCENES / "draworder.c", "f", 0),
    (SCENES / "draworder_planes.c", "", 0),
    (SCENES / "draworder_planes.c", "f", 0),
    (SCENES / "clipquads.c", "", 0),
    (SCENES / "clipquads.c", "f", 0),
    (SCENES / "twoside_lines.c", "", 0),
    # the GLU tessellator: GLU 9's own triangles, in its order (scene.libtess)
    *[(SCENES / "tess_polygons.c", keys, 0) for keys in ("", "w", "ww", "www", "wwww", "b", "wb")],
    *[(SCENES / "tess_winding.c", keys, 0) for keys in ("", "w", "ww", "www", "wwww", "b", "wb")],
    *[(SCENES / "tess_colours.c", keys, 0) for keys in ("", "w", "ww", "www", "f", "e")],
]
CLIPPED_SCENES = ("clipsphere.c", "clipteapot.c")


def _case_id(case) -> str:
    script, keys, clicks = case
    return f"{script.stem}[{keys or '-'},{clicks}]"


@functools.cache
def imported_frame(script: Path, keys: str, clicks: int) -> Frame:
    from legacy_gl.addon.script.importer import import_script
    return import_script(script, keys=keys, clicks=clicks).frame


@functools.cache
def mesa_feedback(script: Path, keys: str, clicks: int):
    return tuple(reference_feedback(script, keys, clicks))


def test_every_scene_of_ours_is_checked():
    scenes = {path.name for path in SCENES.glob("*.c")}
    checked = {script.name for script, _, _ in CASES if script.parent == SCENES}
    assert scenes == checked and len(scenes) >= 12


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_imported_frame_matches_mesa_feedback(case):
    script, keys, clicks = case
    check = check_frame(imported_frame(script, keys, clicks), list(mesa_feedback(script, keys, clicks)))
    print(f"{_case_id(case)}: {check.summary()}")
    assert check.counts_match, check.summary()
    assert not check.clipped_sources, check.summary()
    assert check.max_position_error <= TOLERANCE, check.summary()
    assert check.max_color_error <= TOLERANCE, check.summary()
    assert (check.cut_vertices > 100) == (script.name in CLIPPED_SCENES), check.summary()


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_scene_description_matches_mesa_triangles(case):
    """What the Blender side builds from (describe's batches) holds Mesa's triangles."""
    script, keys, clicks = case
    check = check_description(imported_frame(script, keys, clicks), list(mesa_feedback(script, keys, clicks)))
    print(f"{_case_id(case)} description: {check.summary()}")
    assert check.passes(TOLERANCE, TOLERANCE), check.summary()


# ---- the check must catch a wrong interpreter ------------------------------------------------


def _with_light_moved(frame: Frame) -> Frame:
    """The frame with light 0 of every lighting setup nudged (as a wrong interpreter might)."""
    def moved(setup):
        lights = list(setup.lights)
        x, y, z, w = lights[0].position
        lights[0] = dataclasses.replace(lights[0], position=(x + 0.05, y - 0.05, z, w))
        return dataclasses.replace(setup, lights=tuple(lights))

    primitives = []
    for primitive in frame.primitives:
        primitives.append(dataclasses.replace(primitive, setups=[moved(s) for s in primitive.setups]))
    return dataclasses.replace(frame, primitives=primitives)


def test_relit_or_misplaced_cuts_fail_the_check(monkeypatch):
    """The vertices user clip planes make take the interpolation of their edge's lit colours:
    lighting them at their own (interpolated) position and normal instead is measurably not
    what Mesa draws, and neither is a plane moved by 1e-4."""
    case = (SCENES / "clipsphere.c", "", 0)
    frame = imported_frame(*case)
    feedback = list(mesa_feedback(*case))
    assert check_description(frame, feedback).passes()
    primitives = [dataclasses.replace(p, clip_planes=None if p.clip_planes is None
                                      else p.clip_planes + (0.0, 0.0, 0.0, 1e-4)) for p in frame.primitives]
    moved = check_frame(dataclasses.replace(frame, primitives=primitives), feedback)
    print(f"plane moved by 1e-4: {moved.summary()}")
    assert not moved.passes()
    from legacy_gl.addon.scene.description import Batch
    monkeypatch.setattr(Batch, "clipped_vertices", property(lambda batch: np.zeros(len(batch.eye_positions), bool)))
    relit = check_description(frame, feedback)
    print(f"new vertices relit: {relit.summary()}")
    assert relit.counts_match and relit.max_color_error > 1e-3


def test_a_moved_light_fails_the_check():
    case = (EXAMPLES / "light.c", "", 0)
    frame = imported_frame(*case)
    feedback = list(mesa_feedback(*case))
    assert check_frame(frame, feedback).passes()
    wrong = check_frame(_with_light_moved(frame), feedback)
    print(f"light 0 moved by 0.05: {wrong.summary()}")
    assert wrong.counts_match and not wrong.passes() and wrong.max_color_error > 1e-3
    assert not check_description(_with_light_moved(frame), feedback).passes()


def test_a_missing_or_moved_primitive_fails_the_check():
    case = (EXAMPLES / "tent.c", "ts", 0)
    frame = imported_frame(*case)
    feedback = list(mesa_feedback(*case))
    dropped = dataclasses.replace(frame, primitives=frame.primitives[:-1])
    assert not check_frame(dropped, feedback).counts_match
    primitive = frame.primitives[0]
    shifted = dataclasses.replace(primitive, positions=primitive.positions + np.array([1e-3, 0, 0, 0]))
    moved = dataclasses.replace(frame, primitives=[shifted, *frame.primitives[1:]])
    check = check_frame(moved, feedback)
    assert check.counts_match and check.max_position_error > 1e-4 and not check.passes()


# ---- the matcher's rules, on call lists replayed in Python and in Mesa -------------------------

REPLAY_VIEWPORT = (0, 0, 64, 64)  # replay.c's window


def replayed_check(mesa, calls: list[tuple]):
    state = GLState()
    for name, *arguments in calls:
        getattr(state, name)(*arguments)
    frame = Frame(state.primitives, (64, 64), REPLAY_VIEWPORT, (0.0, 0.0, 0.0, 0.0))
    result = mesa.run([("RESET",), ("FEEDBACK",), *calls, ("END_FEEDBACK",)])
    return compare_feedback(predict_feedback(frame), result.items, REPLAY_VIEWPORT), result.items


def quad(z: float = 0.0, clockwise: bool = False) -> list[tuple]:
    corners = [(-0.5, -0.5, z), (0.5, -0.5, z), (0.5, 0.5, z), (-0.5, 0.5, z)]
    if clockwise:
        corners.reverse()
    return ([("glBegin", GL_QUADS), ("glNormal3f", 0.0, 0.6, 0.8)]
            + [("glVertex3f", *corner) for corner in corners] + [("glEnd",)])


LIT = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
       ("glLightfv", GL_LIGHT0, GL_POSITION, (0.3, 0.2, 1.0, 0.0)),
       ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0)),
       ("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 12.0),
       ("glMaterialfv", GL_BACK, GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))]


@pytest.mark.parametrize("setting", [
    [],
    [("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1)],
    [("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1), ("glFrontFace", GL_CW)],
    [("glLightModeli", GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)],
    [("glShadeModel", GL_FLAT)],
    [("glEnable", GL_CULL_FACE)],
    [("glEnable", GL_CULL_FACE), ("glCullFace", GL_FRONT)],
    [("glEnable", GL_CULL_FACE), ("glCullFace", GL_FRONT_AND_BACK)],
    [("glEnable", GL_CULL_FACE), ("glFrontFace", GL_CW), ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1)],
], ids=["one-sided", "two-sided", "two-sided CW", "separate specular", "flat", "cull back",
        "cull front", "cull both", "cull CW two-sided"])
def test_matcher_rules_for_facing_culling_and_colours(mesa, setting):
    per_vertex_normals = [("glBegin", GL_TRIANGLES), ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex3f", -0.5, -0.5, 0.0),
                          ("glNormal3f", 0.0, 0.6, 0.8), ("glVertex3f", 0.5, -0.5, 0.0),
                          ("glNormal3f", 0.6, 0.0, 0.8), ("glVertex3f", 0.5, 0.5, 0.0), ("glEnd",)]
    calls = LIT + setting + quad() + quad(clockwise=True) + per_vertex_normals
    check, items = replayed_check(mesa, calls)
    print(f"{setting}: {check.summary()}")
    assert check.passes(), check.summary()
    assert check.compared == len(items)
    if ("glEnable", GL_CULL_FACE) not in setting:
        # items 0 and 2: the same quad wound both ways; only two-sided lighting tells them apart.
        two_sided = ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1) in setting
        same = np.allclose(items[0].vertices[:, 3:7], items[2].vertices[:, 3:7])
        assert same != two_sided


def test_matcher_rules_for_points_lines_and_zero_area(mesa):
    calls = LIT + [
        ("glBegin", GL_POINTS), ("glVertex3f", 0.1, 0.1, 0.0), ("glVertex3f", -0.2, 0.3, 0.1), ("glEnd",),
        ("glBegin", GL_LINES), ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex3f", 0.0, 0.0, 0.0),
        ("glNormal3f", 1.0, 0.0, 0.0), ("glVertex3f", 0.3, 0.0, 0.0), ("glEnd",),
        ("glBegin", GL_LINE_STRIP), *[("glVertex3f", 0.1 * i, 0.05 * i * i, 0.0) for i in range(4)], ("glEnd",),
        ("glBegin", GL_LINE_LOOP), *[("glVertex3f", x, y, 0.0) for x, y in [(0, 0), (0.3, 0), (0, 0.3)]], ("glEnd",),
        ("glDisable", GL_LIGHTING),
        ("glBegin", GL_LINES), ("glColor4f", 1.0, 0.5, 0.0, 1.0), ("glVertex3f", 0.0, 0.0, 0.0),
        ("glColor4f", 0.0, 0.5, 1.0, 1.0), ("glVertex3f", 0.3, 0.3, 0.0), ("glEnd",),
        ("glEnable", GL_LIGHTING), ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1),
        # Zero-area triangles: kept and lit as front faces, culled whenever culling is on.
        ("glBegin", GL_TRIANGLES), ("glVertex3f", 0.0, 0.0, 0.0), ("glVertex3f", 0.0, 0.0, 0.0),
        ("glVertex3f", 0.5, 0.5, 0.0), ("glEnd",),
        ("glEnable", GL_CULL_FACE),
        ("glBegin", GL_TRIANGLES), ("glVertex3f", 0.0, 0.0, 0.0), ("glVertex3f", 0.25, 0.25, 0.0),
        ("glVertex3f", 0.5, 0.5, 0.0), ("glEnd",),
    ]
    check, items = replayed_check(mesa, calls)
    print(check.summary())
    assert check.passes(), check.summary()
    assert check.mesa_counts == {"POINT": 2, "LINE": 8, "POLYGON": 1}


def test_matcher_reports_geometry_outside_the_view_volume(mesa):
    calls = LIT + [("glBegin", GL_TRIANGLES), ("glVertex3f", -0.5, -0.5, 0.0), ("glVertex3f", 1.5, -0.5, 0.0),
                   ("glVertex3f", 0.0, 0.5, 0.0), ("glEnd",)]
    check, _ = replayed_check(mesa, calls)
    assert check.clipped_sources and not check.passes()
