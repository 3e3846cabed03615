"""The lighting core against Mesa's feedback colours over 20,000 random GL states."""
from __future__ import annotations

import numpy as np

from legacy_gl.addon.gl.enums import (GL_FRONT_AND_BACK, GL_LIGHT0, GL_LIGHTING, GL_MODELVIEW, GL_POSITION,
                                      GL_SHININESS, GL_SPECULAR)
from legacy_gl.addon.reference.agreement import (TOLERANCE, Probe, compare_random_states, expected_colors, flat_float32,
                                                 points_calls, run_state)
from legacy_gl.addon.reference.feedback import MesaReplay
from legacy_gl.nodes.setup_lighting import light_setups

RANDOM_STATES = 20_000


def test_random_states_match_mesa(mesa):
    report = compare_random_states(mesa, np.random.default_rng(20261214), RANDOM_STATES, backend=light_setups)
    print("\n" + report.summary())
    assert report.states == RANDOM_STATES and report.vertices == 2 * RANDOM_STATES
    # Only vertices within 1e-6 of a step of the equation are left out, and they are rare.
    assert report.compared >= 0.999 * report.vertices
    # 1e-5 holds outright at all but a few vertices, and every vertex is within 1e-5 plus
    # the first-order bound on float32 rounding (Mesa's arithmetic): the few over 1e-5 are
    # where that bound is itself over 1e-5.
    assert report.over_tolerance <= 1e-4 * report.compared, report.summary()
    assert report.beyond_rounding_bound == 0, report.summary()
    assert report.max_float64 <= 3 * TOLERANCE, report.summary()
    assert report.rounding_bound_over_tolerance <= 0.1 * report.compared, report.summary()  # not vacuous
    # Each of them is relit under equivalent restatements of its state (printed above).
    assert len(report.restatements) == report.over_tolerance
    # The float32 core rounds differently from Mesa but stays near it.
    assert report.max_float32 <= 1e-4, report.summary()
    # The node groups' own equation (each state's key emitted onto the numpy backend, float32 as
    # Blender's geometry nodes evaluate it, with the inputs the drivers give) meets the float32
    # core's bar, and every vertex is within 1e-5 plus the float32 rounding bound.
    assert report.backend_vertices == report.compared, report.summary()
    assert report.max_backend <= 1e-4, report.summary()
    assert report.backend_beyond_rounding_bound == 0, report.summary()


def test_agreement_report_detects_a_wrong_core(mesa, monkeypatch):
    """The comparison can fail: a core whose diffuse/ambient sum is 0.1% off disagrees with
    Mesa by more than float32 rounding can explain."""
    from legacy_gl.addon.lighting import equation
    original = equation._light_side

    def slightly_off(*args, **kwargs):
        base, specular = original(*args, **kwargs)
        base[:, :3] *= 1.001
        return base, specular
    monkeypatch.setattr(equation, "_light_side", slightly_off)
    report = compare_random_states(mesa, np.random.default_rng(7), 200)
    assert report.over_tolerance > 0
    assert report.beyond_rounding_bound > 0


def test_agreement_report_detects_a_wrong_backend(mesa, monkeypatch):
    """The backend's comparison can fail too: a Vector Math Add 0.1% off disagrees with Mesa."""
    from legacy_gl.nodes import numpy_graph
    monkeypatch.setitem(numpy_graph._VECTOR_MATH, "ADD", lambda a, b: (a + b) * np.float32(1.001))
    report = compare_random_states(mesa, np.random.default_rng(7), 200, backend=light_setups)
    assert report.over_tolerance == 0  # the core is untouched
    assert report.backend_beyond_rounding_bound > 0


def _sticky_case():
    """A uniformly scaled, rotated modelview and a long normal near the highlight at
    shininess 128, where a one-ulp change of the normal matrix shows in the colour."""
    calls = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0), ("glMatrixMode", GL_MODELVIEW),
             ("glLightfv", GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0)),
             ("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 128.0),
             ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0)),
             ("glLoadIdentity",), ("glRotatef", 37.0, 0.3, 0.5, 0.8), ("glScalef", 0.78, 0.78, 0.78)]
    rng = np.random.default_rng(148)
    normal = rng.normal(size=3)
    probe = Probe(positions=np.asarray(flat_float32(rng.uniform(-1, 1, 3))).reshape(1, 3),
                  normals=np.asarray(flat_float32(normal / np.linalg.norm(normal) * 1.05)).reshape(1, 3),
                  colors=np.ones((1, 4)))
    return calls + points_calls(run_state(calls), probe)


def test_reset_makes_each_case_independent_of_earlier_matrix_calls():
    """Mesa remembers that a matrix once had a non-uniform scale across glLoadIdentity and then
    inverts uniformly scaled matrices another way; RESET clears that, so a case in a batch is
    lit bit for bit as in a new context, and the batch measures the case alone."""
    case = _sticky_case()
    earlier = [("glScalef", 2.0, 1.0, 1.0)]

    def lit(calls):
        with MesaReplay() as replay:
            return replay.run(calls).points()[-1, 3:]
    alone = lit(case)
    assert not np.array_equal(lit(earlier + [("glLoadIdentity",)] + case), alone)  # Mesa's memory
    assert np.array_equal(lit(earlier + [("RESET",)] + case), alone)


def test_specular_overflow_shows_each_channel_by_its_sign(mesa):
    """(n·h)^128 with n·h = 2 overflows float32: Mesa shows a channel whose specular product is
    positive as 1, negative as 0, zero (inf·0 = NaN) as 1, and +inf plus -inf as 1."""
    GL_LIGHT1 = GL_LIGHT0 + 1
    one = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
           ("glLightfv", GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.0, 0.0)),
           ("glLightfv", GL_LIGHT0, GL_SPECULAR, (1.0, -1.0, 0.0, 1.0)),
           ("glMaterialf", GL_FRONT_AND_BACK, GL_SHININESS, 128.0),
           ("glMaterialfv", GL_FRONT_AND_BACK, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))]
    both = one + [("glEnable", GL_LIGHT1), ("glLightfv", GL_LIGHT1, GL_POSITION, (0.0, 0.0, 1.0, 0.0)),
                  ("glLightfv", GL_LIGHT1, GL_SPECULAR, (-1.0, 1.0, 1.0, 1.0))]
    probe = Probe(positions=np.zeros((1, 3)), normals=np.array([[0.0, 0.0, 2.0]]), colors=np.ones((1, 4)))
    for case, shown in ((one, [1.0, 0.0, 1.0]), (both, [1.0, 1.0, 1.0])):
        state = run_state(case)
        theirs = mesa.run([("RESET",)] + case + points_calls(state, probe)).points()[0, 3:6]
        expected = expected_colors(state, probe)
        assert expected.overflow.all()
        assert theirs.tolist() == shown
        assert expected.float64[0, :3].tolist() == shown
