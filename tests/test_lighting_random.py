"""The lighting core against Mesa's feedback colours over 20,000 random GL states."""
from __future__ import annotations

import numpy as np

from legacy_gl.addon.reference.agreement import TOLERANCE, compare_random_states

RANDOM_STATES = 20_000


def test_random_states_match_mesa(mesa):
    report = compare_random_states(mesa, np.random.default_rng(20261214), RANDOM_STATES)
    print("\n" + report.summary())
    assert report.states == RANDOM_STATES and report.vertices == 2 * RANDOM_STATES
    # Only vertices within 1e-6 of a step of the equation are left out, and they are rare.
    assert report.compared >= 0.999 * report.vertices
    # Where float32 rounding (Mesa's arithmetic) is not amplified, 1e-5 holds outright;
    # every vertex over it is one where high exponents amplify that rounding.
    assert report.max_float64_well_conditioned <= TOLERANCE, report.summary()
    assert report.over_tolerance == report.over_tolerance_ill_conditioned, report.summary()
    assert report.over_tolerance <= 1e-3 * report.compared, report.summary()
    assert report.max_float64 <= 10 * TOLERANCE
    # The float32 core rounds differently from Mesa but stays near it.
    assert report.max_float32 <= 1e-3


def test_agreement_report_detects_a_wrong_core(mesa, monkeypatch):
    """The comparison can fail: a core whose diffuse/ambient sum is 0.1% off disagrees with Mesa."""
    from legacy_gl.addon.lighting import equation
    original = equation._light_side

    def slightly_off(*args, **kwargs):
        base, specular = original(*args, **kwargs)
        base[:, :3] *= 1.001
        return base, specular
    monkeypatch.setattr(equation, "_light_side", slightly_off)
    report = compare_random_states(mesa, np.random.default_rng(7), 200)
    assert report.over_tolerance > 0
