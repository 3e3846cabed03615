"""The terminator: vertices where n·L is zero but for rounding, and GL's specular gate with it.

THREE_LIGHTS (tests/test_blender_lights.py) with its directional light at (1, 1, 1, 0) puts
vertices of glutSolidSphere(1, 24, 16) on the great circle perpendicular to the light, where
n·L is 0 in exact arithmetic. GL adds the specular term only where n·L > 0, so at those
vertices rounding decides whether the whole (n·h)^shininess specular appears. These tests
measure, against Mesa, that no rule can decide it: Mesa's own n·L at such a vertex changes
sign when a black positional light (which adds nothing) is enabled, since Mesa then lights in
eye space instead of object space; and that the import names every such vertex in a warning
(``addon/lighting/terminator.py``), and no others.

Mesa's n·L is read exactly from feedback: one light with diffuse (1, 0, 0) and specular
(0, 1, 0), a material with diffuse red and specular green, shininess 0, no ambient, two-sided:
the front colour's red is max(n·L, 0) (green 1 where the specular gate opens), the back's red
max(−n·L, 0).
"""
from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT, GL_DIFFUSE, GL_FRONT_AND_BACK, GL_LIGHT0, GL_LIGHT_MODEL_AMBIENT,
                                      GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING,
                                      GL_MODELVIEW, GL_POSITION, GL_SHININESS, GL_SPECULAR)
from legacy_gl.addon.lighting.equation import eye_normals, eye_positions
from legacy_gl.addon.lighting.terminator import ROUNDING, primitive_terminator, terminator_vertices
from legacy_gl.addon.reference.agreement import (Probe, facing_calls, flat_float32, mesa_facing_colors,
                                                 probe_eye_space, run_state)
from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.reference.import_check import predict_feedback
from legacy_gl.addon.scene.window import window_coordinates
from legacy_gl.addon.script.importer import import_script

SUN_ON_THE_TERMINATOR = "{1.0f, 1.0f, 1.0f, 0.0f}"
# The vertex where the core's float64 n·L is +3.6e-8 and Mesa's drawn one is 0 (eye space).
TIE = (-0.70710677, 6.1817239e-08, 0.70710677)


def _three_lights() -> str:
    """THREE_LIGHTS as tests/test_blender_lights.py writes it (read, not imported: that module needs bpy)."""
    tree = ast.parse(Path(__file__).with_name("test_blender_lights.py").read_text())
    return next(ast.literal_eval(node.value) for node in tree.body
                if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == "THREE_LIGHTS")


def terminator_program(folder, shininess: float) -> Path:
    """THREE_LIGHTS as written, but with shininess ``shininess`` and the sun at (1, 1, 1, 0)."""
    text = (_three_lights().replace("{1.0f, 0.8f, 1.3f, 0.0f}", SUN_ON_THE_TERMINATOR)
            .replace("$DIFFUSE1", "0.2f, 0.4f, 0.7f").replace("$AMBIENT", "0.1f, 0.1f, 0.15f")
            .replace("$SHININESS", f"{shininess}f"))
    assert "$" not in text and SUN_ON_THE_TERMINATOR in text
    path = Path(folder) / "three_terminator.c"
    path.write_text(text)
    return path


def _f(*values):
    return flat_float32(values)


READOUT = [("RESET",), ("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
           ("glMatrixMode", GL_MODELVIEW), ("glLoadIdentity",), ("glTranslatef", 0.0, 0.0, -4.0),
           ("glRotatef", 25.0, 0.0, 1.0, 0.0), ("glLightfv", GL_LIGHT0, GL_POSITION, _f(1, 1, 1, 0)),
           ("glLightfv", GL_LIGHT0, GL_AMBIENT, _f(0, 0, 0, 1)), ("glLightfv", GL_LIGHT0, GL_DIFFUSE, _f(1, 0, 0, 1)),
           ("glLightfv", GL_LIGHT0, GL_SPECULAR, _f(0, 1, 0, 1)),
           ("glMaterialfv", GL_FRONT_AND_BACK, GL_AMBIENT, _f(0, 0, 0, 1)),
           ("glMaterialfv", GL_FRONT_AND_BACK, GL_DIFFUSE, _f(1, 0, 0, 1)),
           ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, _f(0, 1, 0, 1)),
           ("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 0.0),
           ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, _f(0, 0, 0, 1)), ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1)]
BLACK_LIGHT = [("glLightfv", GL_LIGHT0 + 1, pname, _f(0, 0, 0, 1)) for pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR)]
# State that changes nothing GL computes at these vertices, only where (and so how) Mesa computes it.
VARIANTS = {
    "the sun alone": [],
    "a black positional light": BLACK_LIGHT + [("glEnable", GL_LIGHT0 + 1),
                                               ("glLightfv", GL_LIGHT0 + 1, GL_POSITION, _f(0, 5, 0, 1))],
    "a black directional light": BLACK_LIGHT + [("glEnable", GL_LIGHT0 + 1),
                                                ("glLightfv", GL_LIGHT0 + 1, GL_POSITION, _f(0, 1, 0, 0))],
    "a local viewer": [("glLightModeli", GL_LIGHT_MODEL_LOCAL_VIEWER, 1)],
    "glScalef(1, 1, 1)": [("glScalef", 1.0, 1.0, 1.0)],
}


@pytest.fixture(scope="module")
def sphere_normals(tmp_path_factory):
    """The distinct object-space normals glutSolidSphere(1, 24, 16) draws, as the import has them."""
    frame = import_script(terminator_program(tmp_path_factory.mktemp("sphere"), 20.0)).frame
    return np.unique(np.concatenate([p.normals for p in frame.primitives]).astype(np.float32), axis=0)


def mesa_n_dot_l(mesa, normals: np.ndarray) -> dict[str, np.ndarray]:
    """Mesa's float32 n·L at each normal (unit sphere: the position is the normal), per variant."""
    probe = Probe(positions=normals.astype(np.float64), normals=normals.astype(np.float64),
                  colors=np.ones((len(normals), 4)))
    readings = {}
    for name, extra in VARIANTS.items():
        calls = READOUT + extra
        front, back = mesa_facing_colors(mesa.run(calls + facing_calls(run_state(calls), probe)))
        # The gate opens exactly where the face's n·L > 0: the specular green.
        assert np.array_equal(front[:, 1] > 0, front[:, 0] > 0), name
        assert np.array_equal(back[:, 1] > 0, back[:, 0] > 0), name
        readings[name] = np.where(front[:, 0] > 0, front[:, 0], -back[:, 0])
    return readings


def _sun_direction(state) -> np.ndarray:
    """GL_LIGHT0's unit eye-space direction (the core's VP for it)."""
    position = np.array(state.lighting_setup().enabled_lights[0][1].position[:3])
    return position / np.linalg.norm(position)


def test_mesa_terminator_sign_changes_with_state_that_lights_nothing(mesa, sphere_normals):
    """Mesa quirk, pinned: at TIE Mesa's n·L is +3.0e-8 (specular on) with the sun alone and
    0 (off) once a black positional light, a local viewer or glScalef(1, 1, 1) makes it light
    in eye space; a black directional light changes nothing. Everywhere off the terminator the
    variants agree with each other and with the core within 1e-6."""
    readings = mesa_n_dot_l(mesa, sphere_normals)
    tie = int(np.argmin(np.abs(sphere_normals - np.float32(TIE)).max(axis=1)))
    signs = {name: float(values[tie]) > 0 for name, values in readings.items()}
    print({name: f"{values[tie]:.3e}" for name, values in readings.items()})
    assert signs == {"the sun alone": True, "a black positional light": False, "a black directional light": True,
                     "a local viewer": False, "glScalef(1, 1, 1)": True}
    state = run_state(READOUT)
    eye, normals = probe_eye_space(state, Probe(sphere_normals, sphere_normals, np.ones((len(sphere_normals), 4))))
    core = normals @ _sun_direction(state)
    near = np.abs(core) <= ROUNDING
    assert 4 <= near.sum() <= 12, near.sum()  # the great circle's vertices, a handful of 362
    for values in readings.values():
        assert np.abs(values - core)[~near].max() < 1e-6
        assert np.abs(values[near]).max() < 2e-7
    disagreeing = np.zeros(len(core), dtype=bool)
    for values in readings.values():
        disagreeing |= (values > 0) != (core > 0)
    print(f"{disagreeing.sum()} normals where some Mesa variant's gate differs from the core's; "
          f"{near.sum()} within {ROUNDING:.1e} of the terminator")
    assert disagreeing.any() and not (disagreeing & ~near).any()


def test_every_gate_mesa_may_open_otherwise_is_flagged(mesa, sphere_normals):
    """terminator_vertices flags, under the readout state (a visible specular: 1 wherever the
    gate opens), every normal at which any of Mesa's variants opens the gate otherwise than the
    core, and only normals on the terminator."""
    readings = mesa_n_dot_l(mesa, sphere_normals)
    state = run_state(READOUT)
    probe = Probe(sphere_normals, sphere_normals, np.ones((len(sphere_normals), 4)))
    eye, normals = probe_eye_space(state, probe)
    flagged = np.zeros(len(normals), dtype=bool)
    for row, light, n_dot_l, specular in terminator_vertices(state.lighting_setup(), eye, normals):
        assert light == 0 and abs(n_dot_l) <= ROUNDING and specular == pytest.approx(1.0)
        flagged[row] = True
    open_in_core = normals @ _sun_direction(state) > 0
    for name, values in readings.items():
        assert not (((values > 0) != open_in_core) & ~flagged).any(), name
        assert (np.abs(values[flagged]) < 2e-7).all(), name
    assert 4 <= flagged.sum() <= 12


def _vertex_windows(frame) -> tuple[np.ndarray, np.ndarray]:
    """Object positions (N, 3) and window positions (N, 3) of every vertex the frame draws."""
    objects, windows = [], []
    for primitive in frame.primitives:
        eye = eye_positions(primitive.modelview, primitive.positions.astype(np.float64))
        objects.append(primitive.positions[:, :3].astype(np.float64))
        windows.append(window_coordinates(eye, primitive.projection, frame.viewport))
    return np.concatenate(objects), np.concatenate(windows)


@pytest.mark.parametrize("shininess, warned", [(3.0, True), (20.0, False)])
def test_the_import_warns_of_the_vertices_mesa_lights_otherwise(mesa, tmp_path, shininess, warned):
    """Shininess 3: the specular a terminator vertex may gain or lose is up to 0.2 (52 levels);
    the import warns at the draw (line 15), naming TIE, and every vertex where Mesa's feedback
    of the program differs from the core's colours is among the warned ones. Shininess 20: the
    same vertices gate 2.4e-5 at most, under half a level: no warning (Mesa still differs, by
    that much)."""
    program = terminator_program(tmp_path, shininess)
    result = import_script(program)
    warnings = [entry for entry in result.warnings() if "terminator" in entry.text]
    vertices = [vertex for primitive in result.frame.primitives for vertex in primitive_terminator(primitive)]
    if not warned:
        assert not warnings and not vertices
    else:
        assert len(warnings) == 1 and warnings[0].position.line == 15, [str(w.position) for w in warnings]
        text = warnings[0].text
        assert "GL_LIGHT0" in text and "(-0.707107, 6.18172e-08, 0.707107)" in text and "52 levels" in text
        print(f"\n{warnings[0].position}: {text}")
    # Mesa's feedback against the core, corner by corner, back to the vertices drawn there.
    predicted = predict_feedback(result.frame)
    reported = [item for item in reference_feedback(program, "", 0) if item.kind == "POLYGON"]
    assert len(predicted) == len(reported)
    objects, windows = _vertex_windows(result.frame)
    warned_positions = {vertex.object_position for vertex in vertices}
    differing = set()
    largest = 0.0
    for expected, actual in zip(predicted, reported):
        error = np.abs(actual.vertices[:, 3:7] - expected.colors).max(axis=1)
        largest = max(largest, float(error.max()))
        for corner in np.flatnonzero(error > 1e-5):
            nearest = int(np.argmin(np.abs(windows[:, :2] - actual.vertices[corner, :2]).max(axis=1)))
            differing.add(tuple(float(v) for v in objects[nearest].astype(np.float32)))
    print(f"shininess {shininess}: Mesa differs from the core by up to {largest:.3g} at {sorted(differing)}")
    assert differing, "the tie this test is about no longer shows in Mesa"
    if warned:
        assert differing <= warned_positions
    else:
        assert largest < 0.5 / 255


def test_exact_zeros_are_no_tie(mesa):
    """n·L exactly 0 because every term is 0 (axis-aligned normal and light): every implementation
    computes 0, Mesa draws no specular (test_hard_cases pins it), and nothing is flagged."""
    state = run_state(READOUT[:5] + [("glLightfv", GL_LIGHT0, GL_POSITION, _f(1, 0, 0, 0))] + READOUT[8:])
    normals = np.array([[0, 0, 1], [0, 1, 0]], dtype=np.float64)
    eye = eye_positions(state.modelview, np.c_[normals, np.ones(2)])
    assert terminator_vertices(state.lighting_setup(), eye, eye_normals(state.lighting_setup(), state.modelview,
                                                                        normals)) == []
