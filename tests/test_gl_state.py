"""The GL state machine (addon/gl/state.py) against Mesa, call list by call list.

Every test runs the same GL calls through :class:`GLState` and through Mesa's
replay program, then compares what each makes of them: glGetError codes, lit
colours of probe vertices (feedback), window positions. Nothing is compared
against numbers typed in where Mesa can say them."""
from __future__ import annotations

import math

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_CCW, GL_COLOR_INDEXES,
                                      GL_COLOR_MATERIAL, GL_CONSTANT_ATTENUATION, GL_CW, GL_DIFFUSE, GL_EMISSION,
                                      GL_FRONT, GL_FRONT_AND_BACK, GL_INVALID_ENUM, GL_INVALID_OPERATION,
                                      GL_INVALID_VALUE, GL_LIGHT0, GL_LIGHTING, GL_LIGHT_MODEL_AMBIENT,
                                      GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
                                      GL_LIGHT_MODEL_TWO_SIDE, GL_LINEAR_ATTENUATION, GL_MODELVIEW, GL_NORMALIZE,
                                      GL_NO_ERROR, GL_POINTS, GL_POSITION, GL_PROJECTION, GL_QUADRATIC_ATTENUATION,
                                      GL_RESCALE_NORMAL, GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SINGLE_COLOR,
                                      GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                                      GL_STACK_UNDERFLOW, GL_TRIANGLES, MODELVIEW_STACK_DEPTH)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.lighting import eye_normals, eye_positions, light_vertices, shade_primitive
from legacy_gl.addon.reference.agreement import (Probe, core_colors, draw_points, facing_calls, flat_float32,
                                       mesa_facing_colors, points_calls, probe_eye_space, replay)

GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT5 = (GL_LIGHT0 + k for k in (1, 2, 3, 5))

TOLERANCE = 1e-5      # lit colours, core (float64) against Mesa (float32)
WINDOW = 64           # the replay window is 64×64: viewport (0, 0, 64, 64), depth range [0, 1]
SCENE = "scene.c"     # the source file named in every error position

PROBE = Probe(
    positions=np.array(flat_float32([0.05, -0.1, 0.2, 0.3, -0.2, 0.1, -0.25, 0.3, -0.15, 0.1, 0.2, 0.3])).reshape(4, 3),
    normals=np.array(flat_float32([0.0, 0.0, 1.0, 0.3, 0.5, 0.8, -0.6, 0.2, 0.7, 0.2, -0.4, -0.9])).reshape(4, 3),
    colors=np.array(flat_float32([0.2, 0.4, 0.6, 1.0, 0.9, 0.1, 0.5, 0.7,
                                  0.3, 0.8, 0.2, 0.5, 0.6, 0.6, 0.1, 0.9])).reshape(4, 4))


# -- running both sides --------------------------------------------------------------------------

def replay_state(calls: list[tuple]) -> tuple[GLState, list[int]]:
    """The calls on a state machine, call k (1-based) at source position (SCENE, k, 1)."""
    return replay(calls, SCENE)


def lit_points(mesa, setup: list[tuple], probe: Probe = PROBE):
    """(state, core colours, Mesa's feedback points (N, 7), Mesa's result) for the probe
    lit under the state ``setup`` leaves."""
    state, _ = replay_state(setup)
    ours = core_colors(state, probe).front
    result = mesa.run([("RESET",)] + setup + points_calls(state, probe))
    theirs = result.points()
    assert theirs.shape == (len(probe.positions), 7), "a probe vertex was clipped"
    return state, ours, theirs, result


def assert_agree(ours: np.ndarray, theirs: np.ndarray, tolerance: float = TOLERANCE) -> None:
    difference = np.abs(np.asarray(ours, dtype=np.float64) - np.asarray(theirs)[..., -4:])
    assert difference.max() <= tolerance, f"core {np.round(ours, 6).tolist()}\nMesa {np.round(theirs, 6).tolist()}"


def window_coordinates(state: GLState, positions: np.ndarray) -> np.ndarray:
    """Object positions → window x, y, z as GL maps them: projection × modelview, the
    perspective divide, then the 64×64 viewport and depth range [0, 1]."""
    clip = np.c_[positions, np.ones(len(positions))] @ (state.projection @ state.modelview).T
    ndc = clip[:, :3] / clip[:, 3:]
    return np.c_[(ndc[:, 0] + 1.0) * WINDOW / 2, (ndc[:, 1] + 1.0) * WINDOW / 2, (ndc[:, 2] + 1.0) / 2]


# A lit scene in which every parameter an invalid call could touch shows in the colours:
# a positional, attenuated spotlight aimed at the probe, a directional light, specular
# material and emission, scene ambient, a local viewer.
LIT = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0), ("glEnable", GL_LIGHT2),
       ("glLightfv", GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 1.0)),
       ("glLightfv", GL_LIGHT0, GL_SPOT_DIRECTION, (-1.0, -2.0, -3.0)),
       ("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 30.0), ("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, 4.0),
       ("glLightf", GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1),
       ("glLightfv", GL_LIGHT0, GL_AMBIENT, (0.1, 0.05, 0.0, 1.0)),
       ("glLightfv", GL_LIGHT2, GL_DIFFUSE, (0.2, 0.3, 0.5, 1.0)),
       ("glLightfv", GL_LIGHT2, GL_POSITION, (-1.0, 0.5, 0.5, 0.0)),
       ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0)),
       ("glMaterialfv", GL_FRONT, GL_EMISSION, (0.05, 0.0, 0.1, 1.0)),
       ("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 20.0),
       ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.2, 1.0)),
       ("glLightModeli", GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
       ("glShadeModel", GL_SMOOTH), ("glMatrixMode", GL_MODELVIEW)]


@pytest.fixture(scope="module")
def lit_reference(mesa):
    """The probe lit under LIT alone: core and Mesa colours, to compare invalid calls against."""
    _, ours, theirs, _ = lit_points(mesa, LIT)
    assert_agree(ours, theirs)
    return ours, theirs


# -- 1. defaults ---------------------------------------------------------------------------------

SPECULAR_MATERIAL = [("glMaterialfv", GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0)),
                     ("glMaterialf", GL_FRONT, GL_SHININESS, 10.0)]


@pytest.mark.parametrize("setup", [
    pytest.param([("glEnable", GL_LIGHTING)], id="lighting-only"),
    pytest.param([("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0)], id="light0"),
    pytest.param([("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0)] + SPECULAR_MATERIAL,
                 id="light0-white-specular"),
    pytest.param([("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT1)] + SPECULAR_MATERIAL,
                 id="light1-black"),
    pytest.param([("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0), ("glEnable", GL_COLOR_MATERIAL)],
                 id="color-material-defaults"),
])
def test_defaults_light_as_mesa_does(mesa, setup):
    state, ours, theirs, _ = lit_points(mesa, setup)
    assert_agree(ours, theirs)
    if ("glEnable", GL_LIGHT0) in setup:
        # GL_LIGHT0's white diffuse light shows: the vertex facing it (+z) is far brighter
        # than the one facing away, which has ambient alone.
        assert theirs[0, 3:6].sum() > 2 * theirs[3, 3:6].sum()
    else:
        # No light, or GL_LIGHT1 (black diffuse and specular, black ambient): scene ambient
        # times material ambient for every vertex, whatever its normal.
        assert np.ptp(theirs[:, 3:], axis=0).max() == 0.0
    assert state.pending_error == GL_NO_ERROR and not state.errors


# -- 2. errors -----------------------------------------------------------------------------------

# (id, calls, index of the call that is the first error, its entry point)
INVALID_CALLS = [
    ("spot-cutoff-95", [("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 95.0)], 0, "glLightf"),
    ("spot-cutoff-negative", [("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, -1.0)], 0, "glLightf"),
    ("spot-cutoff-fv-91", [("glLightfv", GL_LIGHT0, GL_SPOT_CUTOFF, (91.0,))], 0, "glLightfv"),
    ("spot-exponent-negative", [("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, -1.0)], 0, "glLightf"),
    ("spot-exponent-129", [("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, 129.0)], 0, "glLightf"),
    ("constant-attenuation-negative", [("glLightf", GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5)], 0, "glLightf"),
    ("linear-attenuation-negative", [("glLightf", GL_LIGHT0, GL_LINEAR_ATTENUATION, -1e-3)], 0, "glLightf"),
    ("quadratic-attenuation-negative", [("glLighti", GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -2)], 0, "glLighti"),
    ("shininess-negative", [("glMaterialf", GL_FRONT, GL_SHININESS, -1.0)], 0, "glMaterialf"),
    ("shininess-129", [("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 129.0)], 0, "glMaterialf"),
    ("shininess-iv-129", [("glMaterialiv", GL_BACK, GL_SHININESS, (129, 0, 0, 0))], 0, "glMaterialiv"),
    ("light8", [("glLightfv", GL_LIGHT0 + 8, GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))], 0, "glLightfv"),
    ("light8-scalar", [("glLightf", GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10.0)], 0, "glLightf"),
    ("lightfv-unknown-pname", [("glLightfv", GL_LIGHT0, GL_SHININESS, (1.0, 0.0, 0.0, 1.0))], 0, "glLightfv"),
    ("materialfv-unknown-pname", [("glMaterialfv", GL_FRONT, GL_POSITION, (1.0, 0.0, 0.0, 1.0))], 0,
     "glMaterialfv"),
    ("materialfv-invalid-face", [("glMaterialfv", GL_LIGHTING, GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))], 0,
     "glMaterialfv"),
    ("materialf-invalid-face", [("glMaterialf", GL_CCW, GL_SHININESS, 5.0)], 0, "glMaterialf"),
    ("lightmodelfv-unknown-pname", [("glLightModelfv", GL_AMBIENT, (1.0, 1.0, 1.0, 1.0))], 0, "glLightModelfv"),
    ("color-control-invalid", [("glLightModeli", GL_LIGHT_MODEL_COLOR_CONTROL, GL_SMOOTH)], 0, "glLightModeli"),
    ("color-control-fraction", [("glLightModelf", GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR + 0.5)], 0,
     "glLightModelf"),
    ("color-material-invalid-face", [("glColorMaterial", GL_CW, GL_DIFFUSE)], 0, "glColorMaterial"),
    ("color-material-shininess", [("glColorMaterial", GL_FRONT, GL_SHININESS)], 0, "glColorMaterial"),
    ("shade-model", [("glShadeModel", GL_CCW)], 0, "glShadeModel"),
    ("front-face", [("glFrontFace", GL_FRONT)], 0, "glFrontFace"),
    ("cull-face", [("glCullFace", GL_CCW)], 0, "glCullFace"),
    ("matrix-mode", [("glMatrixMode", GL_LIGHTING)], 0, "glMatrixMode"),
    ("begin-mode", [("glBegin", 0x000F)], 0, "glBegin"),   # past GL_PATCHES (see MESA_DEPARTURES)
    ("enable-unknown", [("glEnable", GL_LIGHT_MODEL_AMBIENT)], 0, "glEnable"),
    ("disable-light8", [("glDisable", GL_LIGHT0 + 8)], 0, "glDisable"),
    ("pop-at-depth-1", [("glPopMatrix",)], 0, "glPopMatrix"),
    ("push-33", [("glPushMatrix",)] * 33, MODELVIEW_STACK_DEPTH - 1, "glPushMatrix"),
    ("end-without-begin", [("glEnd",)], 0, "glEnd"),
    ("begin-inside-begin", [("glBegin", GL_POINTS), ("glBegin", GL_TRIANGLES), ("glEnd",)], 1, "glBegin"),
    ("light-inside-begin", [("glBegin", GL_POINTS), ("glLightfv", GL_LIGHT0, GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0)),
                            ("glEnd",)], 1, "glLightfv"),
    ("enable-inside-begin", [("glBegin", GL_TRIANGLES), ("glDisable", GL_LIGHTING), ("glEnd",)], 1, "glDisable"),
    ("light-model-inside-begin", [("glBegin", GL_POINTS),
                                  ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, (1.0, 1.0, 1.0, 1.0)), ("glEnd",)],
     1, "glLightModelfv"),
    ("color-material-inside-begin", [("glBegin", GL_POINTS), ("glColorMaterial", GL_FRONT, GL_EMISSION),
                                     ("glEnd",)], 1, "glColorMaterial"),
    ("matrix-inside-begin", [("glBegin", GL_POINTS), ("glTranslatef", 1.0, 0.0, 0.0), ("glEnd",)], 1,
     "glTranslatef"),
]


@pytest.mark.parametrize("calls, first, function",
                         [pytest.param(calls, first, function, id=name) for name, calls, first, function in INVALID_CALLS])
def test_invalid_call_records_mesas_error_and_changes_nothing(mesa, lit_reference, calls, first, function):
    setup = LIT + calls + [("ERROR",), ("ERROR",)]
    state, errors = replay_state(setup)
    ours = core_colors(state, PROBE).front
    result = mesa.run([("RESET",)] + setup + points_calls(state, PROBE))
    assert result.errors[0] != GL_NO_ERROR, "Mesa takes this call: not a test of an invalid one"
    assert errors == result.errors                      # same code, then GL_NO_ERROR once read

    record = state.errors[0]
    line = len(LIT) + first + 1
    assert (record.code, record.function, record.position) == (result.errors[0], function, (SCENE, line, 1))
    assert str(record).startswith(f"{SCENE}:{line}:1: {function}: ")
    assert all(r.function == setup[r.position[1] - 1][0] for r in state.errors)

    # Nothing changed: the probe lights as without the call, on both sides.
    core_before, mesa_before = lit_reference
    np.testing.assert_array_equal(ours, core_before)
    np.testing.assert_array_equal(result.points(), mesa_before)


def test_get_error_keeps_the_first_error_until_read(mesa):
    calls = [("ERROR",),                                              # nothing yet
             ("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 95.0),           # GL_INVALID_VALUE, kept
             ("glShadeModel", GL_LIGHTING),                           # GL_INVALID_ENUM, recorded only
             ("glPopMatrix",),                                        # GL_STACK_UNDERFLOW, recorded only
             ("ERROR",), ("ERROR",),
             ("glEnd",), ("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, -3.0),
             ("ERROR",), ("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, 3.0), ("ERROR",)]
    state, errors = replay_state(calls)
    result = mesa.run([("RESET",)] + calls)
    assert result.errors == [GL_NO_ERROR, GL_INVALID_VALUE, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR]
    assert errors == result.errors
    # Every error is recorded, in order, where it happened, though glGetError saw only some.
    assert [(e.code, e.function, e.position[1]) for e in state.errors] == [
        (GL_INVALID_VALUE, "glLightf", 2), (GL_INVALID_ENUM, "glShadeModel", 3),
        (GL_STACK_UNDERFLOW, "glPopMatrix", 4), (GL_INVALID_OPERATION, "glEnd", 7),
        (GL_INVALID_VALUE, "glLightf", 8)]
    assert state.pending_error == GL_NO_ERROR


def test_error_position_is_whatever_the_caller_set():
    state = GLState()
    state.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0)      # no position set: None
    state.source_position = ("other.c", 12, None)
    state.glMaterialf(GL_FRONT, GL_SHININESS, 200.0)
    assert [e.position for e in state.errors] == [None, ("other.c", 12, None)]
    assert str(state.errors[0]).startswith("glLightf: GL_INVALID_VALUE: ")
    assert str(state.errors[1]).startswith("other.c:12: glMaterialf: GL_INVALID_VALUE: ")
    assert state.glGetError() == GL_INVALID_VALUE and state.glGetError() == GL_NO_ERROR


@pytest.mark.parametrize("call", [
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 180.0), id="cutoff-180"),
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 90.0), id="cutoff-90"),
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 0.0), id="cutoff-0"),
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, 128.0), id="exponent-128"),
    pytest.param(("glLightf", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0), id="attenuation-0"),
    pytest.param(("glMaterialf", GL_FRONT, GL_SHININESS, 128.0), id="shininess-128"),
    pytest.param(("glMaterialfv", GL_FRONT, GL_COLOR_INDEXES, (1.0, 2.0, 3.0)), id="color-indexes"),
    pytest.param(("glLightModelf", GL_LIGHT_MODEL_COLOR_CONTROL, float(GL_SEPARATE_SPECULAR_COLOR)),
                 id="color-control-float"),
    pytest.param(("glLightModelf", GL_LIGHT_MODEL_TWO_SIDE, float("nan")), id="two-side-nan"),
    pytest.param(("glLightfv", GL_LIGHT0, GL_POSITION, (0.0, 0.0, 0.0, 0.0)), id="position-zero"),
])
def test_limits_of_the_ranges_are_valid(mesa, call):
    setup = LIT + [call, ("ERROR",)]
    state, errors = replay_state(setup)
    result = mesa.run([("RESET",)] + setup)
    assert errors == result.errors == [GL_NO_ERROR] and not state.errors


# Calls the GL 1.x man pages make errors but Mesa 22.3 takes without one (or with another):
# NaN passes its range checks (written as "x < min || x > max"); glLightf/glLighti/
# glLightModelf/glMaterialf/glMateriali hand a vector parameter to the vector form; and its
# compatibility context knows GL 3.2's adjacency primitives and GL 4.0's GL_PATCHES (an
# invalid operation without a tessellation program). The state machine follows the GL 1.x
# man pages and diagnoses these; the tests pin down both sides, so a change to either shows.
GL_LINES_ADJACENCY, GL_TRIANGLE_STRIP_ADJACENCY, GL_PATCHES = 0x000A, 0x000D, 0x000E
MESA_DEPARTURES = [  # (call, what Mesa's glGetError says, what the state machine records)
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, math.nan), GL_NO_ERROR, GL_INVALID_VALUE,
                 id="spot-cutoff-nan"),
    pytest.param(("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, math.nan), GL_NO_ERROR, GL_INVALID_VALUE,
                 id="spot-exponent-nan"),
    pytest.param(("glLightf", GL_LIGHT0, GL_LINEAR_ATTENUATION, math.nan), GL_NO_ERROR, GL_INVALID_VALUE,
                 id="attenuation-nan"),
    pytest.param(("glMaterialf", GL_FRONT, GL_SHININESS, math.nan), GL_NO_ERROR, GL_INVALID_VALUE,
                 id="shininess-nan"),
    pytest.param(("glLightf", GL_LIGHT0, GL_AMBIENT, 0.5), GL_NO_ERROR, GL_INVALID_ENUM, id="lightf-vector-pname"),
    pytest.param(("glLighti", GL_LIGHT0, GL_POSITION, 2), GL_NO_ERROR, GL_INVALID_ENUM, id="lighti-vector-pname"),
    pytest.param(("glLightModelf", GL_LIGHT_MODEL_AMBIENT, 0.5), GL_NO_ERROR, GL_INVALID_ENUM,
                 id="lightmodelf-ambient"),
    pytest.param(("glMaterialf", GL_FRONT, GL_AMBIENT, 0.5), GL_NO_ERROR, GL_INVALID_ENUM,
                 id="materialf-vector-pname"),
    pytest.param(("glMateriali", GL_FRONT, GL_DIFFUSE, 1), GL_NO_ERROR, GL_INVALID_ENUM,
                 id="materiali-vector-pname"),
    pytest.param(("glBegin", GL_LINES_ADJACENCY), GL_NO_ERROR, GL_INVALID_ENUM, id="begin-lines-adjacency"),
    pytest.param(("glBegin", GL_TRIANGLE_STRIP_ADJACENCY), GL_NO_ERROR, GL_INVALID_ENUM,
                 id="begin-triangle-strip-adjacency"),
    pytest.param(("glBegin", GL_PATCHES), GL_INVALID_OPERATION, GL_INVALID_ENUM, id="begin-patches"),
]


@pytest.mark.parametrize("call, theirs, ours", MESA_DEPARTURES)
def test_mesa_takes_calls_the_man_pages_reject(mesa, call, theirs, ours):
    calls = LIT + [call] + ([("glEnd",)] if call[0] == "glBegin" else []) + [("ERROR",)]
    state, errors = replay_state(calls)
    result = mesa.run([("RESET",)] + calls)
    assert result.errors == [theirs]
    assert errors == [ours] and state.errors[0].function == call[0]


def test_mesa_scalar_forms_of_vector_parameters_zero_the_rest(mesa, lit_reference):
    """What Mesa makes of glLightf(GL_AMBIENT, x) and glLightModelf(GL_LIGHT_MODEL_AMBIENT, x):
    the vector (x, 0, 0, 0), exactly as glLightfv with that vector (its _mesa_Lightf pads
    with zeros). glMaterialf pads with uninitialised memory, so it has no such rule."""
    for scalar, vector in [
            (("glLightf", GL_LIGHT0, GL_AMBIENT, 0.75), ("glLightfv", GL_LIGHT0, GL_AMBIENT, (0.75, 0.0, 0.0, 0.0))),
            (("glLightModelf", GL_LIGHT_MODEL_AMBIENT, 0.75),
             ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, (0.75, 0.0, 0.0, 0.0)))]:
        state = GLState()
        points = {}
        for call in (scalar, vector):
            points[call[0]] = mesa.run([("RESET",)] + LIT + [call] + points_calls(state, PROBE)).points()
        np.testing.assert_array_equal(points[scalar[0]], points[vector[0]])
        assert not np.array_equal(points[scalar[0]], lit_reference[1])


# -- 3. transforms -------------------------------------------------------------------------------

ONE_LIGHT = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
             ("glMaterialfv", GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0)),
             ("glMaterialf", GL_FRONT, GL_SHININESS, 12.0), ("glMatrixMode", GL_MODELVIEW)]
SHEAR = flat_float32([1.0, 0.0, 0.0, 0.0,  0.8, 1.0, 0.0, 0.0,  -0.4, 0.3, 1.0, 0.0,  0.1, -0.2, 0.05, 1.0])


def test_light_position_keeps_the_modelview_of_its_call(mesa):
    place = [("glTranslatef", 0.0, 0.0, -2.0), ("glRotatef", 70.0, 0.0, 1.0, 0.0),
             ("glLightfv", GL_LIGHT0, GL_POSITION, (0.0, 0.5, 2.0, 1.0))]
    moved = ONE_LIGHT + place + [("glLoadIdentity",), ("glRotatef", -35.0, 1.0, 0.2, 0.0)]
    state, ours, theirs, _ = lit_points(mesa, moved)
    assert_agree(ours, theirs)
    expected = replay_state(ONE_LIGHT + place[:2])[0].modelview @ np.array([0.0, 0.5, 2.0, 1.0])
    np.testing.assert_allclose(state.lights[0].position, expected, rtol=1e-6, atol=1e-6)
    # The same position given under the final modelview lights differently in Mesa too:
    # the test above would notice a light that followed the modelview.
    late = ONE_LIGHT + [("glRotatef", -35.0, 1.0, 0.2, 0.0),
                        ("glLightfv", GL_LIGHT0, GL_POSITION, (0.0, 0.5, 2.0, 1.0))]
    _, ours_late, theirs_late, _ = lit_points(mesa, late)
    assert_agree(ours_late, theirs_late)
    assert np.abs(theirs_late[:, 3:] - theirs[:, 3:]).max() > 0.05


def test_spot_direction_takes_the_upper_3x3_of_the_modelview(mesa):
    spot = [("glTranslatef", 3.0, -1.0, 0.5), ("glRotatef", 40.0, 0.3, 1.0, 0.2), ("glScalef", 1.0, 1.5, 0.8),
            ("glLightfv", GL_LIGHT0, GL_POSITION, (0.2, 0.1, 1.5, 1.0)),
            ("glLightfv", GL_LIGHT0, GL_SPOT_DIRECTION, (-0.1, 0.0, -1.0)),
            ("glLightf", GL_LIGHT0, GL_SPOT_CUTOFF, 25.0), ("glLightf", GL_LIGHT0, GL_SPOT_EXPONENT, 10.0)]
    state, ours, theirs, _ = lit_points(mesa, ONE_LIGHT + spot)
    assert_agree(ours, theirs)
    assert theirs[:, 3].max() > 0.3                     # the probe sits inside the cone
    modelview = replay_state(ONE_LIGHT + spot[:3])[0].modelview
    np.testing.assert_allclose(state.lights[0].spot_direction, modelview[:3, :3] @ [-0.1, 0.0, -1.0], rtol=1e-6)


@pytest.mark.parametrize("normalize", [None, GL_NORMALIZE, GL_RESCALE_NORMAL])
@pytest.mark.parametrize("transform", [
    pytest.param([("glScalef", 1.0, 3.0, 0.4)], id="non-uniform-scale"),
    pytest.param([("glMultMatrixf", SHEAR)], id="shear"),
    pytest.param([("glRotatef", 30.0, 1.0, 1.0, 0.0), ("glMultMatrixf", SHEAR), ("glScalef", 0.5, 2.0, 1.0)],
                 id="rotate-shear-scale"),
])
def test_normals_take_the_inverse_transpose(mesa, transform, normalize):
    setup = ONE_LIGHT + [("glLightfv", GL_LIGHT0, GL_POSITION, (0.3, 0.8, 1.0, 0.0))] + transform
    if normalize:
        setup.append(("glEnable", normalize))
    state, ours, theirs, _ = lit_points(mesa, setup)
    assert_agree(ours, theirs)
    # Normals carried by the modelview itself would light visibly differently.
    eye, _ = probe_eye_space(state, PROBE)
    naive = PROBE.normals @ state.modelview[:3, :3].T
    if normalize == GL_NORMALIZE:
        naive = naive / np.linalg.norm(naive, axis=1, keepdims=True)
    wrong = light_vertices(state.lighting_setup(), eye, naive, PROBE.colors).front
    assert np.abs(wrong - theirs[:, 3:]).max() > 0.01


MATRIX_SEQUENCES = {
    "frustum-rotate-translate": [
        ("glMatrixMode", GL_PROJECTION), ("glLoadIdentity",), ("glFrustum", -0.6, 0.5, -0.4, 0.55, 1.0, 12.0),
        ("glMatrixMode", GL_MODELVIEW), ("glLoadIdentity",), ("glTranslatef", 0.1, -0.2, -4.0),
        ("glRotatef", 33.0, 0.2, 1.0, -0.3), ("glScalef", 1.2, 0.9, 1.1)],
    "push-pop": [
        ("glMatrixMode", GL_PROJECTION), ("glOrtho", -2.0, 2.5, -1.5, 2.0, -3.0, 5.0),
        ("glMatrixMode", GL_MODELVIEW), ("glTranslatef", 0.3, 0.0, 0.0), ("glPushMatrix",),
        ("glRotatef", 90.0, 0.0, 0.0, 1.0), ("glScalef", 5.0, 5.0, 5.0), ("glPushMatrix",),
        ("glTranslatef", 9.0, 9.0, 9.0), ("glPopMatrix",), ("glPopMatrix",), ("glRotatef", -20.0, 1.0, 0.0, 0.0)],
    "load-mult": [
        ("glMatrixMode", GL_PROJECTION), ("glLoadMatrixf", flat_float32([0.9, 0.1, 0, 0, -0.1, 0.8, 0, 0,
                                                                           0, 0, -0.3, 0, 0.05, -0.1, 0.1, 1])),
        ("glMatrixMode", GL_MODELVIEW), ("glLoadMatrixf", SHEAR), ("glMultMatrixf", flat_float32(
            [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.2, 0.3, -0.1, 1.0])),
        ("glPushMatrix",), ("glLoadIdentity",), ("glPopMatrix",), ("glScalef", 1.0, -0.7, 1.3)],
    "projection-stack": [
        ("glMatrixMode", GL_PROJECTION), ("glPushMatrix",), ("glFrustum", -1.0, 1.0, -1.0, 1.0, 0.5, 3.0),
        ("glPopMatrix",), ("glOrtho", -1.5, 1.5, -1.5, 1.5, -2.0, 2.0), ("glPushMatrix",), ("glRotatef", 15.0, 0, 0, 1),
        ("glMatrixMode", GL_MODELVIEW), ("glRotatef", -25.0, 0.0, 1.0, 0.0), ("glMatrixMode", GL_PROJECTION),
        ("glScalef", 1.1, 0.9, 1.0), ("glMatrixMode", GL_MODELVIEW)],
}


@pytest.mark.parametrize("sequence", list(MATRIX_SEQUENCES.values()), ids=list(MATRIX_SEQUENCES))
def test_matrix_sequences_place_and_light_vertices_as_mesa(mesa, sequence):
    setup = ONE_LIGHT + [("glLightfv", GL_LIGHT0, GL_POSITION, (-0.5, 1.0, 2.0, 1.0))] + sequence
    draw = draw_points(PROBE)
    state, errors = replay_state(setup + draw + [("ERROR",)])
    result = mesa.run([("RESET",)] + setup + draw + [("ERROR",)])
    assert errors == result.errors == [GL_NO_ERROR]
    theirs = result.points()
    assert theirs.shape == (len(PROBE.positions), 7), "a probe vertex was clipped"
    np.testing.assert_allclose(theirs[:, :3], window_coordinates(state, PROBE.positions), atol=1e-4, rtol=0)
    assert_agree(shade_primitive(state.primitives[-1]).front, theirs)
    assert_agree(core_colors(state, PROBE).front, theirs)


# -- 4. integer variants -------------------------------------------------------------------------

INT_MAX = 2**31 - 1


def unit(*values: int) -> tuple:
    """GL's integer colour mapping, [-2^31 + 1, 2^31 - 1] → [-1, 1], linear."""
    return tuple(v / INT_MAX for v in values)


def test_integer_colours_map_linearly_onto_minus_one_to_one(mesa):
    """Each integer colour shows unclamped in one lit colour: emission 0.5 plus light ambient
    (material ambient 1) for glLightiv, the alpha of glMaterialiv's diffuse, and so on."""
    ambient = (2**30, -(2**29), 2**28 + 12345, INT_MAX)
    setup = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT3),
             ("glLightModeliv", GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 0)),
             ("glLightiv", GL_LIGHT3, GL_AMBIENT, ambient),
             ("glLightiv", GL_LIGHT3, GL_DIFFUSE, (0, 0, 0, 0)),
             ("glMaterialfv", GL_FRONT, GL_AMBIENT, (1.0, 1.0, 1.0, 1.0)),
             ("glMaterialiv", GL_FRONT, GL_EMISSION, (2**30, 2**30, 2**30, 0)),
             ("glMaterialiv", GL_FRONT, GL_DIFFUSE, (INT_MAX, -INT_MAX, 0, 3 * 2**29))]
    state, ours, theirs, _ = lit_points(mesa, setup)
    assert_agree(ours, theirs, 1e-6)
    expected = np.array(unit(*ambient[:3])) + unit(2**30)[0]
    np.testing.assert_allclose(theirs[:, 3:6], np.broadcast_to(expected, (4, 3)), atol=1e-6)
    np.testing.assert_allclose(theirs[:, 6], unit(3 * 2**29)[0], atol=1e-6)
    np.testing.assert_allclose(state.lights[3].ambient, unit(*ambient), rtol=1e-7)
    np.testing.assert_allclose(state.materials["front"].diffuse, unit(INT_MAX, -INT_MAX, 0, 3 * 2**29), rtol=1e-7)


def test_integer_variants_light_as_mesa(mesa):
    """Every integer entry point at once; positions, directions and scalars are not mapped
    (a mapped light position would sit at the origin, a mapped cutoff near 0 degrees)."""
    setup = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0), ("glEnable", GL_LIGHT1),
             ("glLightiv", GL_LIGHT0, GL_AMBIENT, (2**28, 2**27, 0, INT_MAX)),
             ("glLightiv", GL_LIGHT0, GL_DIFFUSE, (2**31 - 2**29, 2**30, 2**30 + 2**28, INT_MAX)),
             ("glLightiv", GL_LIGHT0, GL_SPECULAR, (INT_MAX, INT_MAX, 2**30, INT_MAX)),
             ("glLightiv", GL_LIGHT0, GL_POSITION, (1, 2, 4, 1)),
             ("glLightiv", GL_LIGHT0, GL_SPOT_DIRECTION, (-1, -2, -4, 0)),
             ("glLighti", GL_LIGHT0, GL_SPOT_CUTOFF, 40),
             ("glLighti", GL_LIGHT0, GL_SPOT_EXPONENT, 3),
             ("glLighti", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2),
             ("glLighti", GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0),
             ("glLightiv", GL_LIGHT1, GL_DIFFUSE, (0, 2**29, 2**30, INT_MAX)),
             ("glLightiv", GL_LIGHT1, GL_POSITION, (-3, 1, 2, 0)),
             ("glMaterialiv", GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (2**30, 3 * 2**28, 2**29, 2**30)),
             ("glMaterialiv", GL_FRONT, GL_SPECULAR, (2**30, 2**30, 2**30, INT_MAX)),
             ("glMaterialiv", GL_FRONT, GL_EMISSION, (2**26, -(2**26), 0, 0)),
             ("glMateriali", GL_FRONT, GL_SHININESS, 17),
             ("glLightModeliv", GL_LIGHT_MODEL_AMBIENT, (2**29, 2**29, 2**28, INT_MAX)),
             ("glLightModeli", GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
             ("glLightModeliv", GL_LIGHT_MODEL_TWO_SIDE, (0, 0, 0, 0)),
             ("glTranslatef", 0.2, 0.0, -0.5)]
    state, ours, theirs, result = lit_points(mesa, setup + [("ERROR",)])
    assert result.errors == [GL_NO_ERROR] and not state.errors
    assert_agree(ours, theirs)
    light = state.lights[0]
    assert light.position == (1.0, 2.0, 4.0, 1.0) and light.spot_direction == (-1.0, -2.0, -4.0)
    assert (light.spot_cutoff, light.spot_exponent, light.constant_attenuation) == (40.0, 3.0, 2.0)
    assert state.materials["front"].shininess == 17.0 and state.light_model.local_viewer
    assert theirs[:, 3].max() > 0.3                     # inside the (unmapped) 40-degree cone


# -- 5. materials on both faces, and colour material ---------------------------------------------

TWO_SIDED = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
             ("glLightfv", GL_LIGHT0, GL_POSITION, (0.4, 0.6, 1.0, 0.0)),
             ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0)),
             ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1)]


def lit_faces(mesa, setup: list[tuple], probe: Probe = PROBE):
    """Core and Mesa (front, back) colours of each probe vertex under two-sided lighting."""
    state, _ = replay_state(setup)
    lit = core_colors(state, probe)
    front, back = mesa_facing_colors(mesa.run([("RESET",)] + setup + facing_calls(state, probe)))
    return state, (lit.front, lit.back), (front, back)


@pytest.mark.parametrize("face", [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK])
def test_ambient_and_diffuse_sets_both_on_the_faces_named(mesa, face):
    color = (0.9, 0.5, 0.2, 0.6)
    setup = TWO_SIDED + [("glMaterialfv", face, GL_AMBIENT_AND_DIFFUSE, color),
                         ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))]
    state, ours, theirs = lit_faces(mesa, setup)
    for side in (0, 1):
        assert_agree(ours[side], theirs[side])
    named = {GL_FRONT: ("front",), GL_BACK: ("back",), GL_FRONT_AND_BACK: ("front", "back")}[face]
    default = GLState().materials["front"]
    for index, side in enumerate(("front", "back")):
        material = state.materials[side]
        if side in named:
            assert material.ambient == material.diffuse == flat_float32(color)
        else:
            assert (material.ambient, material.diffuse) == (default.ambient, default.diffuse)
        # Mesa's alpha is the diffuse alpha of the face lit: the new one where named.
        np.testing.assert_allclose(theirs[index][:, 3], flat_float32(color)[3] if side in named else 1.0)


def test_front_and_back_materials_stay_apart(mesa):
    setup = TWO_SIDED + [("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0)),
                         ("glMaterialfv", GL_FRONT, GL_DIFFUSE, (1.0, 0.2, 0.2, 1.0)),
                         ("glMaterialfv", GL_BACK, GL_DIFFUSE, (0.2, 0.2, 1.0, 0.5)),
                         ("glMaterialfv", GL_BACK, GL_EMISSION, (0.0, 0.2, 0.0, 1.0)),
                         ("glMaterialf", GL_FRONT, GL_SHININESS, 5.0),
                         ("glMaterialf", GL_BACK, GL_SHININESS, 60.0)]
    _, ours, theirs = lit_faces(mesa, setup)
    for side in (0, 1):
        assert_agree(ours[side], theirs[side])


COLOR_MATERIAL_CASES = {
    # glEnable(GL_COLOR_MATERIAL) takes the current colour at once; it stays after glDisable.
    "enable-applies-current-colour": ([
        ("glColor4f", 0.9, 0.3, 0.1, 0.8), ("glColorMaterial", GL_FRONT, GL_DIFFUSE),
        ("glEnable", GL_COLOR_MATERIAL), ("glDisable", GL_COLOR_MATERIAL)],
        {"diffuse": (0.9, 0.3, 0.1, 0.8), "ambient": (0.2, 0.2, 0.2, 1.0)}),
    # glMaterial of a tracked property is ignored while tracking; untracked ones still apply.
    "tracked-material-ignored": ([
        ("glColor4f", 0.2, 0.7, 0.3, 1.0), ("glEnable", GL_COLOR_MATERIAL),
        ("glMaterialfv", GL_FRONT, GL_DIFFUSE, (0.0, 0.0, 1.0, 1.0)),
        ("glMaterialfv", GL_FRONT_AND_BACK, GL_AMBIENT, (1.0, 0.0, 1.0, 1.0)),
        ("glMaterialfv", GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0)),
        ("glMaterialf", GL_FRONT, GL_SHININESS, 8.0), ("glDisable", GL_COLOR_MATERIAL)],
        {"diffuse": (0.2, 0.7, 0.3, 1.0), "ambient": (0.2, 0.7, 0.3, 1.0), "specular": (0.8, 0.8, 0.8, 1.0)}),
    # The last colour given while tracking is the material after glDisable.
    "last-tracked-colour-remains": ([
        ("glColor4f", 0.1, 0.1, 0.1, 1.0), ("glColorMaterial", GL_FRONT_AND_BACK, GL_EMISSION),
        ("glEnable", GL_COLOR_MATERIAL), ("glColor4f", 0.5, 0.0, 0.3, 1.0), ("glColor3f", 0.0, 0.4, 0.2),
        ("glDisable", GL_COLOR_MATERIAL), ("glColor4f", 1.0, 1.0, 1.0, 1.0)],
        {"emission": (0.0, 0.4, 0.2, 1.0), "diffuse": (0.8, 0.8, 0.8, 1.0)}),
    # glColorMaterial while enabled moves tracking at once; the old property keeps its colour.
    "mode-change-while-enabled": ([
        ("glColorMaterial", GL_FRONT, GL_DIFFUSE), ("glColor4f", 0.3, 0.6, 0.9, 1.0),
        ("glEnable", GL_COLOR_MATERIAL), ("glColor4f", 0.9, 0.6, 0.3, 1.0),
        ("glColorMaterial", GL_FRONT, GL_AMBIENT), ("glColor4f", 0.1, 0.9, 0.1, 1.0),
        ("glMaterialfv", GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0)),  # no longer tracked: applies
        ("glDisable", GL_COLOR_MATERIAL)],
        {"ambient": (0.1, 0.9, 0.1, 1.0), "diffuse": (0.5, 0.5, 0.5, 1.0)}),
    # A tracked glMaterial stays ignored while colour material is on during drawing too.
    "tracking-while-drawing": ([
        ("glColorMaterial", GL_FRONT, GL_AMBIENT_AND_DIFFUSE), ("glEnable", GL_COLOR_MATERIAL),
        ("glMaterialfv", GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.0, 0.0, 0.0, 1.0)),
        ("glMaterialfv", GL_FRONT, GL_EMISSION, (0.1, 0.0, 0.2, 1.0))],
        {"emission": (0.1, 0.0, 0.2, 1.0)}),
}


@pytest.mark.parametrize("calls, expected", list(COLOR_MATERIAL_CASES.values()), ids=list(COLOR_MATERIAL_CASES))
def test_color_material_as_mesa(mesa, calls, expected):
    """Colour material against Mesa; ``expected`` is the front material the state machine
    should then hold (where the probe, drawn after, no longer changes it)."""
    setup = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
             ("glLightfv", GL_LIGHT0, GL_POSITION, (0.2, 0.5, 1.0, 0.0)),
             ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))] + calls
    state, ours, theirs, _ = lit_points(mesa, setup)
    assert_agree(ours, theirs)
    for name, value in expected.items():
        assert getattr(state.materials["front"], name) == flat_float32(value), name


# -- 6. glBegin/glEnd recording ------------------------------------------------------------------

def primitive_calls(mode: int, vertices: list[tuple]) -> list[tuple]:
    """glBegin(mode), then per vertex: its extra calls, glNormal, glVertex; glEnd."""
    calls = [("glBegin", mode)]
    for position, normal, extra in vertices:
        calls += list(extra) + [("glNormal3f", *flat_float32(normal)), ("glVertex3f", *flat_float32(position))]
    return calls + [("glEnd",)]


def feedback_vertices(result) -> np.ndarray:
    """Every vertex of every feedback item, in order: (n, 7)."""
    return np.concatenate([item.vertices for item in result.items])


def match_by_position(theirs: np.ndarray, expected_windows: np.ndarray) -> np.ndarray:
    """Mesa's feedback rows reordered to the vertices' order (a polygon may start anywhere)."""
    order = [int(np.argmin(np.abs(theirs[:, :2] - w[:2]).sum(axis=1))) for w in expected_windows]
    assert len(set(order)) == len(order)
    return theirs[order]


RED = ("glMaterialfv", GL_FRONT, GL_DIFFUSE, (1.0, 0.1, 0.1, 1.0))
SHINY = [("glMaterialfv", GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0)), ("glMaterialf", GL_FRONT, GL_SHININESS, 4.0)]
BEGIN_END_SETUP = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
                   ("glLightfv", GL_LIGHT0, GL_POSITION, (0.5, 0.5, 1.0, 0.0)),
                   ("glMatrixMode", GL_PROJECTION), ("glOrtho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
                   ("glMatrixMode", GL_MODELVIEW), ("glRotatef", 20.0, 1.0, 0.0, 0.0)]


@pytest.mark.parametrize("mode", [GL_POINTS, GL_TRIANGLES])
def test_material_inside_begin_end_changes_the_following_vertices(mesa, mode):
    vertices = [((-0.5, -0.5, 0.0), (0.0, 0.0, 1.0), []),
                ((0.5, -0.4, 0.1), (0.2, 0.1, 1.0), [RED]),
                ((0.0, 0.6, -0.1), (-0.3, 0.2, 0.9), SHINY),
                ((-0.6, 0.3, 0.0), (0.1, 0.6, 0.7), [("glMaterialfv", GL_FRONT, GL_EMISSION, (0.0, 0.3, 0.0, 1.0))]),
                ((0.4, 0.5, 0.2), (0.0, 0.0, 1.0), [("glColor4f", 0.0, 0.0, 1.0, 1.0)]),
                ((0.6, 0.0, -0.2), (0.5, -0.5, 0.7), [("glMaterialfv", GL_FRONT, GL_AMBIENT_AND_DIFFUSE,
                                                       (0.2, 0.2, 0.9, 0.5))])]
    calls = BEGIN_END_SETUP + [("FEEDBACK",)] + primitive_calls(mode, vertices) + [("END_FEEDBACK",), ("ERROR",)]
    state, errors = replay_state(calls)
    result = mesa.run([("RESET",)] + calls)
    assert errors == result.errors == [GL_NO_ERROR]
    primitive = state.primitives[-1]
    assert primitive.mode == mode and len(primitive.setups) == 5   # a new setup per material change
    positions = np.array([v[0] for v in vertices])
    windows = window_coordinates(state, positions)
    theirs = match_by_position(feedback_vertices(result), windows)
    np.testing.assert_allclose(theirs[:, :3], windows, atol=1e-4)
    ours = shade_primitive(primitive).front
    assert_agree(ours, theirs)
    # Only the vertices after a change see it: the first is lit with the default material,
    # and the material stays changed after glEnd.
    before = replay_state(BEGIN_END_SETUP)[0].lighting_setup()
    first = light_vertices(before, eye_positions(primitive.modelview, primitive.positions[:1]),
                           eye_normals(before, primitive.modelview, primitive.normals[:1]))
    assert_agree(first.front, theirs[:1])
    assert state.materials["front"].diffuse == flat_float32((0.2, 0.2, 0.9, 0.5))


def test_lighting_off_between_primitives_gives_the_current_colour(mesa):
    lit = [((-0.5, -0.5, 0.0), (0.0, 0.0, 1.0), [("glColor4f", 0.9, 0.1, 0.1, 1.0)]),
           ((0.5, -0.5, 0.0), (0.0, 0.6, 0.8), []), ((0.0, 0.5, 0.0), (0.6, 0.0, 0.8), [])]
    unlit = [((-0.5, 0.2, 0.3), (0.0, 0.0, 1.0), [("glColor4f", 0.2, 0.4, 0.6, 0.8)]),
             ((0.5, 0.2, 0.3), (0.0, 0.0, 1.0), [("glColor4f", 1.5, -0.5, 0.5, 2.0)]),   # clamped
             ((0.0, 0.9, 0.3), (0.0, 0.0, 1.0), [("glColor3f", 0.1, 0.9, 0.3)])]
    calls = (BEGIN_END_SETUP + [("FEEDBACK",)] + primitive_calls(GL_TRIANGLES, lit) + [("glDisable", GL_LIGHTING)]
             + primitive_calls(GL_TRIANGLES, unlit) + [("glEnable", GL_LIGHTING)]
             + primitive_calls(GL_POINTS, lit[1:]) + [("END_FEEDBACK",), ("ERROR",)])
    state, errors = replay_state(calls)
    result = mesa.run([("RESET",)] + calls)
    assert errors == result.errors == [GL_NO_ERROR]
    assert [p.mode for p in state.primitives] == [GL_TRIANGLES, GL_TRIANGLES, GL_POINTS]
    assert [p.setups[0].lighting for p in state.primitives] == [True, False, True]
    items = [item.vertices for item in result.items]
    assert len(items) == 4                              # two triangles, two points
    groups = [items[0], items[1], np.concatenate(items[2:])]
    for primitive, theirs, vertices in zip(state.primitives, groups, (lit, unlit, lit[1:])):
        windows = window_coordinates(state, np.array([v[0] for v in vertices]))
        assert_agree(shade_primitive(primitive).front, match_by_position(theirs, windows))
    np.testing.assert_allclose(match_by_position(groups[1], window_coordinates(
        state, np.array([v[0] for v in unlit])))[:, 3:], [(0.2, 0.4, 0.6, 0.8), (1, 0, 0.5, 1), (0.1, 0.9, 0.3, 1)],
        atol=1e-7)


def test_shade_primitive_matches_mesa_for_triangles(mesa):
    """A lit GL_TRIANGLES strip of a few triangles under a perspective view, two lights,
    per-vertex normals and colours tracked as diffuse."""
    rng = np.random.default_rng(7)
    setup = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0), ("glEnable", GL_LIGHT5),
             ("glLightfv", GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 1.0)),
             ("glLightf", GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05),
             ("glLightfv", GL_LIGHT5, GL_DIFFUSE, (0.3, 0.2, 0.6, 1.0)),
             ("glLightfv", GL_LIGHT5, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0)),
             ("glLightfv", GL_LIGHT5, GL_POSITION, (-1.0, 0.2, 0.4, 0.0)),
             ("glMaterialfv", GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0)),
             ("glMaterialf", GL_FRONT, GL_SHININESS, 30.0),
             ("glColorMaterial", GL_FRONT, GL_DIFFUSE), ("glEnable", GL_COLOR_MATERIAL),
             ("glEnable", GL_NORMALIZE),
             ("glMatrixMode", GL_PROJECTION), ("glFrustum", -0.5, 0.5, -0.5, 0.5, 1.0, 10.0),
             ("glMatrixMode", GL_MODELVIEW), ("glTranslatef", 0.0, 0.0, -3.0), ("glRotatef", 25.0, 1.0, 0.5, 0.0)]
    positions = np.array(flat_float32(rng.uniform(-0.8, 0.8, (9, 3)))).reshape(9, 3)
    normals = np.array(flat_float32(rng.normal(size=(9, 3)) + (0.0, 0.0, 2.0))).reshape(9, 3)
    colors = np.array(flat_float32(rng.uniform(0.0, 1.0, (9, 4)))).reshape(9, 4)
    vertices = [(p, n, [("glColor4f", *c)]) for p, n, c in zip(positions, normals, colors)]
    calls = setup + [("FEEDBACK",)] + primitive_calls(GL_TRIANGLES, vertices) + [("END_FEEDBACK",)]
    state, _ = replay_state(calls)
    result = mesa.run([("RESET",)] + calls)
    polygons = [item.vertices for item in result.items if item.kind == "POLYGON"]
    primitive = state.primitives[-1]
    ours = shade_primitive(primitive).front
    windows = window_coordinates(state, positions)
    assert len(polygons) == 3
    for triangle in range(3):
        rows = slice(3 * triangle, 3 * triangle + 3)
        theirs = match_by_position(polygons[triangle], windows[rows])
        np.testing.assert_allclose(theirs[:, :3], windows[rows], atol=1e-4)
        assert_agree(ours[rows], theirs)
