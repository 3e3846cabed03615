"""Named hard cases of the lighting equation: the core (float64 and float32) against Mesa.

Each test builds GL call lists, replays them on Mesa (one batch per test) and on the core,
and asserts agreement within 1e-5 per channel. Mesa's colours come from feedback (the
vertex program llvmpipe runs for drawing): GL_POINTS for the front colour, a front- and a
back-facing triangle per vertex for both faces, and, with GL_SEPARATE_SPECULAR_COLOR, the
same points drawn again with GL_SINGLE_COLOR, whose difference from the primary is the
secondary colour wherever neither was clamped. glRasterPos (the RASTER control word) gives
Mesa's secondary colour directly, but Mesa computes raster positions with separate C code
(rastpos.c, not the vertex program), which differs from drawing at a few edges: n·L = 0,
GL_NORMALIZE and GL_RESCALE_NORMAL (pinned by the test_mesa_raster_position_* tests); it is
compared only away from them.

Tests named test_mesa_* pin a Mesa behaviour the core deliberately does not copy (the core
follows GL there; see the README's list of Mesa's departures).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_COLOR_MATERIAL,
                            GL_CONSTANT_ATTENUATION, GL_DIFFUSE, GL_EMISSION, GL_FRONT,
                            GL_FRONT_AND_BACK, GL_LIGHT0, GL_LIGHT_MODEL_AMBIENT,
                            GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
                            GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING, GL_LINEAR_ATTENUATION,
                            GL_NORMALIZE, GL_POSITION, GL_QUADRATIC_ATTENUATION,
                            GL_RESCALE_NORMAL, GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS,
                            GL_SINGLE_COLOR, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION,
                            GL_SPOT_EXPONENT)
from legacy_gl.addon.reference.agreement import (Probe, core_colors, facing_calls, flat_float32, mesa_facing_colors,
                                       points_calls, probe_eye_space, raster_calls, run_state)

TOL = 1e-5
F32 = np.float32
F64 = np.float64


# -- building cases ------------------------------------------------------------------------

def light(index: int, position, ambient=None, diffuse=None, specular=None, *, spot=None,
          attenuation=None) -> list[tuple]:
    """Calls that set up and enable GL_LIGHT0 + index. ``spot`` is (direction, cutoff,
    exponent); ``attenuation`` is (constant, linear, quadratic)."""
    name = GL_LIGHT0 + index
    calls = [("glEnable", name), ("glLightfv", name, GL_POSITION, flat_float32(position))]
    for pname, value in ((GL_AMBIENT, ambient), (GL_DIFFUSE, diffuse), (GL_SPECULAR, specular)):
        if value is not None:
            calls.append(("glLightfv", name, pname, flat_float32(value)))
    if spot is not None:
        direction, cutoff, exponent = spot
        calls += [("glLightfv", name, GL_SPOT_DIRECTION, flat_float32(direction)),
                  ("glLightf", name, GL_SPOT_CUTOFF, flat_float32([cutoff])[0]),
                  ("glLightf", name, GL_SPOT_EXPONENT, flat_float32([exponent])[0])]
    if attenuation is not None:
        for pname, value in zip((GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                 GL_QUADRATIC_ATTENUATION), attenuation):
            calls.append(("glLightf", name, pname, flat_float32([value])[0]))
    return calls


def material(face=GL_FRONT_AND_BACK, ambient=None, diffuse=None, specular=None, emission=None,
             shininess=None) -> list[tuple]:
    calls = []
    for pname, value in ((GL_AMBIENT, ambient), (GL_DIFFUSE, diffuse), (GL_SPECULAR, specular),
                         (GL_EMISSION, emission)):
        if value is not None:
            calls.append(("glMaterialfv", face, pname, flat_float32(value)))
    if shininess is not None:
        calls.append(("glMaterialf", face, GL_SHININESS, flat_float32([shininess])[0]))
    return calls


def model(local_viewer=False, two_side=False, separate=False, ambient=None) -> list[tuple]:
    calls = [("glLightModeli", GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer)),
             ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, int(two_side)),
             ("glLightModeli", GL_LIGHT_MODEL_COLOR_CONTROL,
              GL_SEPARATE_SPECULAR_COLOR if separate else GL_SINGLE_COLOR)]
    if ambient is not None:
        calls.append(("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, flat_float32(ambient)))
    return calls


LIT = [("glEnable", GL_LIGHTING)]


def probe(positions, normals, colors=(1.0, 1.0, 1.0, 1.0)) -> Probe:
    positions = np.asarray(flat_float32(positions)).reshape(-1, 3)
    normals = np.asarray(flat_float32(np.broadcast_to(normals, positions.shape))).reshape(-1, 3)
    colors = np.asarray(flat_float32(np.broadcast_to(colors, (len(positions), 4)))).reshape(-1, 4)
    return Probe(positions, normals, colors)


def unit(vector) -> np.ndarray:
    vector = np.asarray(vector, dtype=np.float64)
    return vector / np.linalg.norm(vector)


@dataclass
class Case:
    """A call list and the vertices to light after it, with which of Mesa's views to read."""
    calls: list
    probe: Probe
    facing: bool = False   # front and back colours through triangles
    raster: bool = False   # glRasterPos secondary colour (needs separate specular)
    label: str = ""
    state: object = None
    single_state: object = None
    mesa: dict = field(default_factory=dict)
    core: dict = field(default_factory=dict)

    @property
    def separate(self) -> bool:
        return self.state.light_model.separate_specular

    def lit(self, dtype=F64):
        return self.core[dtype]


def run_cases(mesa, cases: list[Case]) -> list[Case]:
    """Replays every case on Mesa in one batch and lights its probe on the core."""
    calls = []
    for case in cases:
        case.state = run_state(case.calls)
        calls += [("RESET",), *case.calls, *points_calls(case.state, case.probe)]
        if case.raster:
            calls += raster_calls(case.probe)
        if case.facing:
            calls += facing_calls(case.state, case.probe)
        if case.separate:
            # The same vertices with a single colour: primary + secondary, then clamped.
            single = [("glLightModeli", GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR)]
            case.single_state = run_state(case.calls + single)
            calls += single + points_calls(case.state, case.probe)
            if case.facing:
                calls += facing_calls(case.state, case.probe)
    result = mesa.run(calls)
    points = [item.vertices[0, 3:] for item in result.items if item.kind == "POINT"]
    polygons = [item for item in result.items if item.kind == "POLYGON"]
    rasters = list(result.rasters)

    def take(items, count):
        taken = items[:count]
        del items[:count]
        assert len(taken) == count, "Mesa returned fewer primitives than drawn"
        return taken

    for case in cases:
        count = len(case.probe.positions)
        case.mesa["front"] = np.array(take(points, count))
        if case.raster:
            case.mesa["raster"] = np.array(take(rasters, count))
            assert (case.mesa["raster"][:, 0] == 1).all(), "a raster position was clipped"
        if case.facing:
            case.mesa["tri_front"], case.mesa["tri_back"] = mesa_facing_colors(
                SimpleNamespace(items=take(polygons, 2 * count)))
        if case.separate:
            case.mesa["single_front"] = np.array(take(points, count))
            if case.facing:
                case.mesa["single_tri_front"], case.mesa["single_tri_back"] = mesa_facing_colors(
                    SimpleNamespace(items=take(polygons, 2 * count)))
        for dtype in (F64, F32):
            case.core[dtype] = core_colors(case.state, case.probe, dtype)
            if case.separate:
                case.core[("single", dtype)] = core_colors(case.single_state, case.probe, dtype)
    assert not points and not polygons and not rasters, "Mesa returned more primitives than drawn"
    return cases


def _assert_finite(lit, label):
    for name in ("front", "back", "front_secondary", "back_secondary"):
        colours = getattr(lit, name)
        if colours is not None:
            assert np.isfinite(colours).all(), f"{label}: NaN or inf in the core's {name}"
            assert ((colours >= 0) & (colours <= 1)).all(), f"{label}: unclamped {name}"


def differences(case: Case, dtype=F64) -> dict[str, np.ndarray]:
    """|core - Mesa| per vertex (max over channels) for every view of the case."""
    lit = case.lit(dtype)
    _assert_finite(lit, case.label)
    back = lit.back if lit.back is not None else lit.front
    out = {"front": np.abs(lit.front - case.mesa["front"]).max(axis=1)}
    if case.facing:
        out["tri_front"] = np.abs(lit.front - case.mesa["tri_front"]).max(axis=1)
        out["tri_back"] = np.abs(back - case.mesa["tri_back"]).max(axis=1)
    if case.separate:
        single = case.core[("single", dtype)]
        _assert_finite(single, case.label)
        single_back = single.back if single.back is not None else single.front
        out["single"] = np.abs(single.front - case.mesa["single_front"]).max(axis=1)
        # Mesa's secondary = single - primary, per channel where neither was clamped.
        secondary = case.mesa["single_front"][:, :3] - case.mesa["front"][:, :3]
        exact = ((case.mesa["front"][:, :3] > 0) & (case.mesa["front"][:, :3] < 1)
                 & (case.mesa["single_front"][:, :3] < 1) & (secondary >= 0))
        out["secondary"] = np.where(exact, np.abs(lit.front_secondary - secondary), 0).max(axis=1)
        if case.facing:
            out["single_tri_back"] = np.abs(single_back - case.mesa["single_tri_back"]).max(axis=1)
        if case.raster:
            out["raster_secondary"] = np.abs(lit.front_secondary - case.mesa["raster"][:, 5:8]).max(axis=1)
    return out


def largest(cases: list[Case], dtype=F64, skip=()) -> float:
    return max(float(v.max()) for case in cases for k, v in differences(case, dtype).items()
               if k not in skip)


def assert_agree(mesa, cases: list[Case], name: str, tol32: float = TOL, skip=()) -> list[Case]:
    """Runs the cases and asserts the core matches Mesa within TOL (float32 within tol32)."""
    run_cases(mesa, cases)
    worst64, worst32 = largest(cases, F64, skip), largest(cases, F32, skip)
    print(f"{name}: largest |core-Mesa| float64 {worst64:.2e}, float32 {worst32:.2e}")
    for case in cases:
        for dtype, tol in ((F64, TOL), (F32, tol32)):
            for view, diff in differences(case, dtype).items():
                if view in skip:
                    continue
                bad = np.flatnonzero(diff > tol)
                assert not bad.size, (
                    f"{case.label} ({np.dtype(dtype).name}, {view}): vertices {bad.tolist()} differ by "
                    f"{diff[bad].max():.3g}\n  Mesa {case.mesa['front'][bad].tolist()}\n"
                    f"  core {case.lit(dtype).front[bad].tolist()}")
    return cases


def front(case: Case, dtype=F64) -> np.ndarray:
    return case.lit(dtype).front


# -- normals -------------------------------------------------------------------------------

NORMAL_SCALES = {"uniform": (0.5, 0.5, 0.5), "non-uniform": (0.5, 1.0, 2.0)}
NORMAL_MODES = {"plain": None, "normalize": GL_NORMALIZE, "rescale": GL_RESCALE_NORMAL}


def test_non_unit_normals_under_each_normal_mode_and_scale(mesa):
    """Non-unit normals (and unit ones) without GL_NORMALIZE/GL_RESCALE_NORMAL, with each,
    under a uniform and a non-uniform glScalef: the core matches Mesa, and the modes differ
    exactly where GL says they do."""
    unit_normals = [unit([0.6, 0.0, 0.8]), unit([0.2, 0.3, 0.9])]
    long_normals = [[0.12, 0.21, 0.35], [0.9, 0.6, 1.5]]
    scene = probe([[0.1, 0.2, 0.3], [0.3, -0.1, 0.2], [-0.2, 0.1, 0.1], [0.2, 0.3, -0.1]],
                  unit_normals + long_normals)
    cases = {}
    for scale_name, scale in NORMAL_SCALES.items():
        for mode_name, mode in NORMAL_MODES.items():
            calls = (LIT + light(0, [1, 2, 3, 1], diffuse=[0.2, 0.15, 0.1, 1], specular=[0.05, 0.05, 0.05, 1])
                     + material(specular=[1, 1, 1, 1], shininess=2.0)
                     + ([("glEnable", mode)] if mode else []) + [("glScalef", *scale)])
            cases[scale_name, mode_name] = Case(calls, scene, label=f"{mode_name} normals, {scale_name} scale")
    assert_agree(mesa, list(cases.values()), "non-unit normals")

    def changed(a, b, rows):
        return np.abs(front(cases[a]) - front(cases[b]))[rows, :3].max(axis=1)

    for scale_name in NORMAL_SCALES:
        # Without either enable the normal's length (scaled by 1/0.5 or by the inverse
        # transpose) reaches the lighting: it differs from both corrected modes everywhere.
        assert (changed((scale_name, "plain"), (scale_name, "normalize"), slice(None)) > 1e-3).all()
        assert (changed((scale_name, "plain"), (scale_name, "rescale"), slice(None)) > 1e-3).all()
        # GL_RESCALE_NORMAL keeps the object-space length: non-unit normals stay non-unit.
        assert (changed((scale_name, "rescale"), (scale_name, "normalize"), slice(2, 4)) > 1e-3).all()
    # Under a uniform scale rescaling turns unit normals into unit normals, as normalizing does...
    assert changed(("uniform", "rescale"), ("uniform", "normalize"), slice(0, 2)).max() < 1e-6
    # ...under a non-uniform one it cannot.
    assert (changed(("non-uniform", "rescale"), ("non-uniform", "normalize"), slice(0, 2)) > 1e-3).all()


@pytest.mark.parametrize("mode", list(NORMAL_MODES), ids=list(NORMAL_MODES))
def test_zero_normal(mesa, mode):
    """A zero normal (GL_NORMALIZE divides 0 by 0): no diffuse and no specular, only the
    emission and ambient terms; one- and two-sided, single and separate specular."""
    enable = [("glEnable", NORMAL_MODES[mode])] if NORMAL_MODES[mode] else []
    cases = []
    for two_side, separate in ((False, False), (True, True)):
        for shininess in (0.0, 10.0):
            calls = (LIT + enable + light(0, [1, 2, 3, 1], ambient=[0.1, 0.2, 0.3, 1])
                     + light(1, [0, 0, 1, 0], diffuse=[0.5, 0.5, 0.5, 1], specular=[1, 1, 1, 1])
                     + material(specular=[0.5, 0.5, 0.5, 1], emission=[0.125, 0, 0.0625, 1],
                                shininess=shininess)
                     + model(two_side=two_side, separate=separate) + [("glScalef", 0.5, 1.0, 2.0)])
            cases.append(Case(calls, probe([[0.1, 0.2, 0.3], [0, 0, 0]], [0, 0, 0]), facing=True,
                              label=f"zero normal, {mode}, two-sided {two_side}, shininess {shininess}"))
    assert_agree(mesa, cases, f"zero normal ({mode})")
    # emission + 0.2 * (scene ambient 0.2 + light 0's ambient): nothing else
    expected = np.array([0.125, 0, 0.0625]) + np.float32(0.2) * (np.float32(0.2)
                                                                 + np.array(flat_float32([0.1, 0.2, 0.3])))
    for case in cases:
        assert np.abs(front(case)[:, :3] - expected).max() < 1e-6


# -- specular at the edges -----------------------------------------------------------------

def _grazing_normals(to_light) -> tuple[list, list[str]]:
    """Normals around the specular's edges for an infinite viewer and this light direction."""
    to_light = unit(to_light)
    half = unit(to_light + [0, 0, 1])
    across_half = unit(np.cross(half, [0, 1, 0]))
    across_half = across_half if across_half @ to_light > 0 else -across_half
    across_light = unit(np.cross(to_light, [0, 1, 0]))
    across_light = across_light if across_light @ half > 0 else -across_light
    normals = [half, unit(across_half + 1e-3 * half), unit(across_half + 1e-5 * half), across_half,
               unit(across_light + 1e-3 * to_light), unit(across_light + 1e-5 * to_light), [0, 0, 1]]
    names = ["n=h (peak)", "n.h=1e-3", "n.h=1e-5", "n.h=0", "n.L=1e-3", "n.L=1e-5", "n=z"]
    return normals, names


@pytest.mark.parametrize("shininess", [0.0, 128.0])
def test_shininess_at_grazing_angles_and_the_peak(mesa, shininess):
    """Shininess 0 and 128 where n·h is near 0, where n·L is near 0 but positive, and at the
    highlight's peak (n = h), for a directional and a positional light, local viewer off
    and on. (Unattenuated lights, one-sided: elsewhere Mesa departs from GL at shininess 0,
    see test_mesa_shininess_zero_*.)"""
    cases = []
    for to_light in ([1, 0, 1e-3], [0.6, 0, 0.8], [0, 0, 1]):
        normals, names = _grazing_normals(to_light)
        for positional in (False, True):
            # A positional light far along to_light from the vertex at (0, 0, -2).
            position = [*(np.array([0, 0, -2]) + 1e3 * unit(to_light)), 1] if positional else [*to_light, 0]
            for local_viewer in (False, True):
                calls = (LIT + light(0, position, diffuse=[0, 0.25, 0, 1], specular=[0.5, 0.5, 0.5, 1])
                         + material(specular=[1, 1, 1, 1], shininess=shininess)
                         + model(local_viewer=local_viewer, ambient=[0, 0, 0, 1]))
                case = Case(calls, probe([[0, 0, -2]] * len(normals), normals),
                            label=f"shininess {shininess}, light {to_light}, positional {positional}, "
                                  f"local viewer {local_viewer}: {names}")
                case.n_dot_l = np.asarray(normals) @ unit(to_light)
                cases.append(case)
    # (n·h)^128 magnifies float32 rounding of n·h ~128 times near the peak: ~1e-5 at worst.
    assert_agree(mesa, cases, f"shininess {shininess:g} grazing")
    peak = cases[8]  # light (0, 0, 1, 0), infinite viewer: n = h = (0, 0, 1) exactly
    assert front(peak)[0, 0] == np.float32(0.5) and peak.mesa["front"][0, 0] == np.float32(0.5)
    for case in cases:  # near the peak Mesa's float32 n·h, raised to 128, loses up to ~1e-5
        assert abs(case.mesa["front"][0, 0] - 0.5) < 1e-5 and abs(front(case)[0, 0] - 0.5) < 1e-5
    for case in cases:
        red = case.mesa["front"][:, 0]  # red is specular only
        if shininess == 0:
            # (n·h)^0 = 1 wherever n·L > 0, however small n·h is (n·L = 0 for n ⊥ h ∥ L)
            assert (np.abs(red - 0.5) < 1e-6)[case.n_dot_l > 1e-6].all()
            assert (red == 0)[np.abs(case.n_dot_l) < 1e-9].all()
        else:
            assert red[1:4].max() < 1e-30


def test_specular_is_zero_where_n_dot_l_is_exactly_zero(mesa):
    """n·L exactly 0 (normal (0,0,1) and a directional light (1,0,0,0), or a positional light in
    the vertex's tangent plane) while n·h > 0: no specular (GL's f_i is 0 there)."""
    cases = []
    for shininess in (0.0, 1.0, 50.0):
        for separate in (False, True):
            for position in ([1, 0, 0, 0], [3, 1, -2, 1]):
                for two_side in (False, True):
                    calls = (LIT + light(0, position, diffuse=[1, 1, 1, 1], specular=[1, 1, 1, 1])
                             + material(specular=[0.7, 0.7, 0.7, 1], shininess=shininess)
                             + model(two_side=two_side, separate=separate))
                    cases.append(Case(calls, probe([[0, 0, -2], [1, 2, -2]], [0, 0, 1]), facing=True,
                                      label=f"n.L=0, light {position}, shininess {shininess}, "
                                            f"separate {separate}, two-sided {two_side}"))
    assert_agree(mesa, cases, "n.L = 0")
    for case in cases:
        for colours in (front(case), case.mesa["front"], case.mesa["tri_back"]):
            assert np.abs(colours[:, :3] - 0.04).max() < 1e-6  # scene ambient × material ambient only
        if case.separate:
            assert np.abs(case.lit().front_secondary).max() == 0
            assert np.abs(case.mesa["single_front"][:, :3] - 0.04).max() < 1e-6


def test_mesa_raster_position_lights_n_dot_l_zero_unlike_drawing(mesa):
    """Mesa quirk, pinned: glRasterPos is lit by Mesa's C code (rastpos.c), which skips the
    specular only where n·L < 0, while drawing (the vertex program's LIT) skips it where
    n·L <= 0. At n·L = 0 the raster secondary colour holds specular × (n·h)^shininess;
    the drawn colour has none. The core follows drawing."""
    cases = []
    for shininess in (0.0, 1.0):
        calls = (LIT + light(0, [1, 0, 0, 0], specular=[1, 1, 1, 1])
                 + material(specular=[0.7, 0.7, 0.7, 1], shininess=shininess) + model(separate=True))
        cases.append(Case(calls, probe([[0, 0, -2]], [0, 0, 1]), raster=True, label=f"shininess {shininess}"))
    assert_agree(mesa, cases, "raster vs drawing at n.L = 0", skip=("raster_secondary",))
    for case, n_dot_h_power in zip(cases, (1.0, np.sqrt(0.5))):
        assert np.abs(case.mesa["raster"][0, 5:8] - 0.7 * n_dot_h_power).max() < 1e-6
        assert (case.mesa["single_front"][0, :3] == case.mesa["front"][0, :3]).all()
        assert (case.lit().front_secondary == 0).all()


def test_mesa_raster_position_ignores_normalize_and_rescale(mesa):
    """Mesa quirk, pinned: glRasterPos lights the normal as the inverse transpose leaves it,
    whatever GL_NORMALIZE or GL_RESCALE_NORMAL say (its raster colours are the same with
    and without them), while drawing honours both. The core follows drawing; the raster
    secondary colour is compared here only without either enable."""
    scene = probe([[0, 0, -1], [1, 1, -2], [-1, 0.5, -3]], [[0, 0, 1], unit([0.2, 0.3, 0.9]), [0.3, 0.2, 0.1]])
    cases = []
    for mode_name, mode in NORMAL_MODES.items():
        calls = (LIT + light(0, [0.3, 0.5, 1, 0], diffuse=[0.2, 0.1, 0.05, 1], specular=[0.3, 0.3, 0.3, 1])
                 + material(specular=[0.8, 0.8, 0.8, 1], shininess=16.0) + model(separate=True)
                 + [("glScalef", 2.0, 2.0, 2.0)] + ([("glEnable", mode)] if mode else []))
        cases.append(Case(calls, scene, raster=True, label=f"{mode_name} normals"))
    assert_agree(mesa, cases, "raster vs drawing, normal modes", skip=("raster_secondary",))
    plain, normalized, rescaled = cases
    assert (normalized.mesa["raster"] == plain.mesa["raster"]).all()
    assert (rescaled.mesa["raster"] == plain.mesa["raster"]).all()
    assert np.abs(plain.mesa["raster"][:, 5:8] - plain.lit().front_secondary).max() < TOL
    assert np.abs(normalized.mesa["raster"][:, 5:8] - normalized.lit().front_secondary).max() > 0.01


# -- spotlights ----------------------------------------------------------------------------

TAN_30 = np.tan(np.radians(30.0))
SPOT_VERTICES = {
    "on the axis": [0, 0, -2],
    "in the plane through the light, perpendicular to the axis": [1, 0, 0],
    "in that plane, off the axes": [0.5, -1.5, 0],
    "behind the light": [0, 0, 2],
    "just inside 30 degrees": [np.tan(np.radians(29.99)), 0, -1],
    "just outside 30 degrees": [np.tan(np.radians(30.01)), 0, -1],
    "inside 30 degrees, off-axis": [0.1, 0.2, -1],
}


@pytest.mark.parametrize("cutoff", [0.0, 30.0, 90.0, 180.0])
def test_spotlight_cutoffs_exponents_and_cone_edge(mesa, cutoff):
    """Spot cutoff 0, 30, 90 and 180 with exponent 0 and 128, the light at the eye (and moved
    by a translation), vertices on the axis, exactly on the 90° cone (in the plane through
    the light perpendicular to the axis), just inside and just outside a 30° cone."""
    names = list(SPOT_VERTICES)
    cases = []
    for exponent in (0.0, 128.0):
        for moved in (False, True):
            calls = (LIT + light(0, [0, 0, 0, 1], ambient=[0.25, 0.125, 0.0625, 1],
                                 diffuse=[0.5, 0.5, 0.5, 1], specular=[0.25, 0.25, 0.25, 1],
                                 spot=([0, 0, -1], cutoff, exponent))
                     + material(specular=[1, 1, 1, 1], shininess=20.0))
            if moved:  # the light to (1, 2, 3) in eye space, the vertices after it
                calls = calls[:1] + [("glTranslatef", 1.0, 2.0, 3.0)] + calls[1:]
            cases.append(Case(calls, probe(list(SPOT_VERTICES.values()), [0, 0, 1]),
                              label=f"cutoff {cutoff}, exponent {exponent}, moved {moved}: {names}"))
    assert_agree(mesa, cases, f"spot cutoff {cutoff:g}")
    dark = 0.2 * 0.2  # scene ambient only: the light's own ambient is inside its cone factor
    for case in cases[:2]:  # exponent 0 (with 128, cos(29.99°)^128 ~ 1e-8 is as dark as dark)
        for colours in (front(case), case.mesa["front"]):
            lit = np.abs(colours[:, 0] - dark) > 1e-6
            expected = {0.0: [False] * 7,                                 # strict: even the axis is dark
                        30.0: [True, False, False, False, True, False, True],
                        90.0: [True, False, False, False, True, True, True],  # on the cone: dark
                        180.0: [True] * 7}[cutoff]
            assert lit.tolist() == expected, case.label


# -- distance attenuation and the light's w ------------------------------------------------

@pytest.mark.parametrize("distance", [1e-4, 1e-3])
def test_positional_light_a_hair_away_with_quadratic_attenuation(mesa, distance):
    """A light `distance` from a vertex with attenuation (0, 0, 1): a factor of 1e8 or 1e6.
    The light's colours have zero channels, so saturation does not hide everything (and
    0 × a huge factor must stay 0); a second set of tiny colours keeps the sums unclamped."""
    centre = np.array([0.3, 0.2, -1.0])
    light_position = centre + [0, 0, distance]
    vertices = [centre, centre + [distance, 0, 0], centre + [0, 0, 2 * distance],
                centre + [0, 0, -distance], centre + [0, 1.0, 0]]
    colour_sets = {"ordinary": ([0, 0, 0.1, 1], [1, 0, 0.5, 1], [0, 1, 0, 1]),
                   "tiny": ([0, 0, 1e-9, 1], [1e-8, 0, 1e-7, 1], [0, 1e-9, 0, 1])}
    cases = []
    for separate in (False, True):
        for local_viewer in (False, True):
            for colours_name, (ambient, diffuse, specular) in colour_sets.items():
                calls = (LIT + light(0, [*light_position, 1], ambient=ambient, diffuse=diffuse,
                                     specular=specular, attenuation=(0, 0, 1))
                         + material(specular=[0.5, 0.5, 0.5, 1], shininess=5.0)
                         + model(local_viewer=local_viewer, separate=separate, ambient=[0, 0, 0, 1]))
                cases.append(Case(calls, probe(vertices, [0, 0, 1]), raster=separate,
                                  label=f"light {distance:g} away, {colours_name} colours, "
                                        f"separate {separate}, local viewer {local_viewer}"))
    assert_agree(mesa, cases, f"light {distance:g} away")
    for case in cases:
        colours = front(case)
        if case.separate:  # green is specular only; the specular has no red or blue
            assert (colours[:, 1] == 0).all() and (case.lit().front_secondary[:, [0, 2]] == 0).all()
            assert (case.mesa["front"][:, 1] == 0).all()
        if "ordinary" in case.label:
            # saturated where the light is in front of the vertex (vertex 2 is above it: unlit)
            assert (colours[[0, 1, 3], 0] == 1).all() and (case.mesa["front"][[0, 1, 3], 0] == 1).all()
            assert colours[2, 0] == 0
        else:
            assert 1e-3 < colours[0, 2] < 1 or distance == 1e-4   # near: lit, unclamped at 1e-3
            assert colours[4, 2] < 1e-6                            # 1 away: next to nothing


def test_tiny_w_approaches_the_directional_light(mesa):
    """w = 0 against a positional light at (x, y, z, w) with w = 1e-6 and 1e-3: a light
    1e6 and 1e3 times as far away in the same direction. Both agree with Mesa, and the
    tiny-w colours approach the directional ones as w shrinks."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2])]
    cases = {}
    for w in (0.0, 1e-6, 1e-3):
        for local_viewer in (False, True):
            calls = (LIT + light(0, [0.3, 0.5, 0.8, w], diffuse=[0.5, 0.7, 0.25, 1], specular=[0.4, 0.5, 0.6, 1])
                     + material(specular=[0.5, 0.5, 0.5, 1], shininess=30.0) + model(local_viewer=local_viewer))
            cases[w, local_viewer] = Case(calls, probe(vertices, normals), label=f"w {w:g}, local viewer {local_viewer}")
    assert_agree(mesa, list(cases.values()), "tiny w")
    for local_viewer in (False, True):
        directional = front(cases[0.0, local_viewer])
        near = np.abs(front(cases[1e-6, local_viewer]) - directional).max()
        far = np.abs(front(cases[1e-3, local_viewer]) - directional).max()
        print(f"  local viewer {local_viewer}: |w=1e-6 - w=0| {near:.1e}, |w=1e-3 - w=0| {far:.1e}")
        assert near < 1e-5 and 10 * near < far < 1e-2


# -- clamping ------------------------------------------------------------------------------

CLAMP_SCENES = {
    "negative light colours": dict(light=dict(ambient=[-0.5, 0.2, -1, 1], diffuse=[-1, 0.5, 2, 1],
                                              specular=[0.5, -2, 1, 1])),
    "over-bright light colours": dict(light=dict(ambient=[5, 0, 0.1, 1], diffuse=[5, 5, 0, 1],
                                                 specular=[0, 5, 5, 1])),
    "negative material colours": dict(material=dict(ambient=[-1, 0.5, 0.2, 1], diffuse=[0.8, -0.8, 0.3, -0.5],
                                                    specular=[-1, 1, -0.2, 1], emission=[-0.3, 0, 0.1, 1])),
    "negative material, over-bright light": dict(
        light=dict(ambient=[5, 5, 5, 1], diffuse=[5, 5, 5, 1], specular=[5, 5, 5, 1]),
        material=dict(ambient=[-1, 0.01, 0.2, 1], diffuse=[0.1, -0.8, 0.3, 2.0], specular=[-1, 0.05, -0.2, 1],
                      emission=[-0.3, 0, 0.1, 1])),
    "negative scene ambient": dict(scene=[-0.5, 2, 0.3, 1]),
}


def test_clamping_of_negative_and_over_bright_colours(mesa):
    """Negative and over-bright (5.0) light colours, negative material colours (alpha too),
    a negative scene ambient: the sum is clamped once, at the end (and the separate
    specular colour on its own)."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2])]
    cases = []
    for name, scene in CLAMP_SCENES.items():
        for separate in (False, True):
            calls = (LIT + light(0, [1, 2, 3, 1], **scene.get("light", {}))
                     + light(1, [-1, 0.5, 1, 0], diffuse=[0.3, 0.3, 0.3, 1])
                     + material(specular=[0.5, 0.5, 0.5, 1], shininess=10.0)
                     + material(**scene.get("material", {})) + model(separate=separate, ambient=scene.get("scene")))
            cases.append(Case(calls, probe(vertices, normals), raster=separate, facing=True,
                              label=f"{name}, separate {separate}"))
    assert_agree(mesa, cases, "clamping")
    everything = np.concatenate([case.mesa["front"] for case in cases])
    assert (everything == 0).any() and (everything == 1).any()   # the clamp did something both ways
    # Separately clamped: with negative ambient and diffuse red, the primary's red clamps
    # to 0 while the secondary keeps the (positive) specular red; with a single colour the
    # specular is summed with the negative terms first, and the red clamps to 0 again.
    negative_light = cases[1]
    assert (front(negative_light)[:, 0] == 0).all() and (negative_light.mesa["front"][:, 0] == 0).all()
    assert (negative_light.lit().front_secondary[:3, 0] > 0.004).all()
    assert (negative_light.mesa["raster"][:3, 5] > 0.004).all()
    assert (negative_light.core[("single", F64)].front[:, 0] == 0).all()
    assert (negative_light.mesa["single_front"][:, 0] == 0).all()


# -- huge and tiny scenes ------------------------------------------------------------------

@pytest.mark.parametrize("scale", [1e6, 1e-6])
def test_huge_and_tiny_scene_scales(mesa, scale):
    """The same scene (a positional light, attenuation off and on) drawn at glScalef(scale)
    of everything, with and without GL_NORMALIZE: agreement with Mesa; with GL_NORMALIZE
    (and attenuation rescaled to match) the colours are the unscaled scene's, without it
    the normals' length 1/scale changes them."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2])]
    cases = {}
    for s in (1.0, scale):
        for normalize in (False, True):
            for attenuated in (False, True):
                calls = (LIT + [("glScalef", s, s, s)]
                         + light(0, [1, 2, 3, 1], ambient=[0.1, 0, 0.05, 1], diffuse=[0.5, 0.7, 0.25, 1],
                                 specular=[0.4, 0.5, 0.6, 1],
                                 attenuation=(0.5, 0.3 / s, 0.2 / s / s) if attenuated else None)
                         + material(specular=[0.5, 0.5, 0.5, 1], shininess=30.0)
                         + model(local_viewer=True) + ([("glEnable", GL_NORMALIZE)] if normalize else []))
                cases[s, normalize, attenuated] = Case(
                    calls, probe(vertices, normals), label=f"scale {s:g}, normalize {normalize}, attenuated {attenuated}")
    assert_agree(mesa, list(cases.values()), f"scene scale {scale:g}")
    for attenuated in (False, True):
        same = np.abs(front(cases[scale, True, attenuated]) - front(cases[1.0, True, attenuated])).max()
        assert same < 1e-5
        assert np.abs(front(cases[scale, False, attenuated]) - front(cases[1.0, False, attenuated])).max() > 0.01


# -- faces ---------------------------------------------------------------------------------

def _two_lights_and_two_materials() -> list[tuple]:
    return (LIT + light(0, [1, 2, 3, 1], diffuse=[0.5, 0.7, 0.25, 1], specular=[0.4, 0.5, 0.6, 1])
            + light(1, [-1, -1, -1, 0], ambient=[0.1, 0.2, 0.3, 1], diffuse=[0.2, 0.6, 0.3, 1],
                    specular=[0.3, 0.6, 0.9, 1])
            + material(GL_FRONT, specular=[0.5, 0.5, 0.5, 1], shininess=10.0)
            + material(GL_BACK, ambient=[0.3, 0.2, 0.1, 1], diffuse=[0.1, 0.9, 0.5, 0.25],
                       specular=[0.9, 0.2, 0.5, 1], emission=[0.05, 0.1, 0, 1], shininess=40.0))


FACE_VERTICES = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1]]
FACE_NORMALS = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, -0.7]), unit([0.3, -0.9, -0.2])]


def test_back_faces_one_and_two_sided(mesa):
    """Each vertex drawn in a front- and a back-facing triangle. One-sided, the back face
    shows the front colour; two-sided, the back material lit with the negated normal (with
    its own separate specular colour), which differs from the front."""
    cases = {}
    for two_side in (False, True):
        for separate in (False, True):
            for local_viewer in (False, True):
                calls = _two_lights_and_two_materials() + model(local_viewer, two_side, separate)
                cases[two_side, separate, local_viewer] = Case(
                    calls, probe(FACE_VERTICES, FACE_NORMALS), facing=True,
                    label=f"two-sided {two_side}, separate {separate}, local viewer {local_viewer}")
    # The back colour is the front computation with the back material and -n: the negated
    # normals drawn one-sided, with the back material as the front one, must give it.
    mirrored_calls = (_two_lights_and_two_materials()
                      + material(GL_FRONT, ambient=[0.3, 0.2, 0.1, 1], diffuse=[0.1, 0.9, 0.5, 0.25],
                                 specular=[0.9, 0.2, 0.5, 1], emission=[0.05, 0.1, 0, 1], shininess=40.0)
                      + model(False, False, False))
    mirrored = Case(mirrored_calls, probe(FACE_VERTICES, -np.array(FACE_NORMALS)), label="mirrored")
    assert_agree(mesa, [*cases.values(), mirrored], "back faces")
    for (two_side, separate, local_viewer), case in cases.items():
        if two_side:
            assert (np.abs(case.mesa["tri_back"] - case.mesa["tri_front"]).max(axis=1) > 0.01).all()
            assert (case.mesa["tri_back"][:, 3] == 0.25).all()  # the back diffuse's alpha
            assert case.lit().back_secondary is not None if separate else case.lit().back_secondary is None
        else:
            assert (case.mesa["tri_back"] == case.mesa["tri_front"]).all()
            assert case.lit().back is None
    assert np.abs(mirrored.mesa["front"] - cases[True, False, False].mesa["tri_back"]).max() < 1e-6
    assert np.abs(front(mirrored) - cases[True, False, False].lit().back).max() < 1e-6


def test_separate_specular_primary_and_secondary(mesa):
    """GL_SEPARATE_SPECULAR_COLOR: the primary colour (feedback) excludes the specular; the
    secondary matches Mesa's raster secondary colour and single-colour minus primary."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1], [0.2, 0.1, -1]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2]), unit([1, 2, 3])]
    cases = []
    for local_viewer in (False, True):
        for spot in (None, ([-1, -2, -3], 60.0, 2.0)):
            calls = (LIT + light(0, [1, 2, 3, 1], diffuse=[0.4, 0.3, 0.2, 1], specular=[0.8, 0.6, 0.4, 1],
                                 spot=spot, attenuation=(1, 0.1, 0.01))
                     + light(1, [0, 1, 1, 0], diffuse=[0.2, 0.2, 0.2, 1], specular=[0.2, 0.4, 0.6, 1])
                     + material(specular=[0.9, 0.8, 0.7, 1], shininess=8.0)
                     + model(local_viewer=local_viewer, separate=True))
            cases.append(Case(calls, probe(vertices, normals), raster=True,
                              label=f"separate specular, local viewer {local_viewer}, spot {spot}"))
    assert_agree(mesa, cases, "separate specular")
    for case in cases:
        secondary = case.lit().front_secondary
        assert (secondary.max(axis=1) > 0.05).sum() >= 3           # there is specular to move
        assert np.abs(case.mesa["raster"][:, 5:8] - secondary).max() < TOL
        # the primary lacks exactly that specular (nothing was clamped here)
        assert np.abs(case.mesa["single_front"][:, :3] - case.mesa["front"][:, :3] - secondary).max() < TOL


# -- colour material, viewer, many lights --------------------------------------------------

FACES = {"front": GL_FRONT, "back": GL_BACK, "front and back": GL_FRONT_AND_BACK}
MODES = {"ambient": GL_AMBIENT, "diffuse": GL_DIFFUSE, "specular": GL_SPECULAR, "emission": GL_EMISSION,
         "ambient and diffuse": GL_AMBIENT_AND_DIFFUSE}


def test_color_material_every_mode_and_face(mesa):
    """GL_COLOR_MATERIAL in each mode for each face, two-sided, with a different glColor4f
    at each vertex (one over-bright and negative): both faces match Mesa, and the tracked
    face's colour follows the vertex colour."""
    colours = [[0.9, 0.1, 0.5, 0.7], [0.2, 0.8, 0.3, 0.4], [1.5, -0.2, 0.6, 1.0], [0.3, 0.3, 0.9, 0.1]]
    cases = {}
    for face_name, face in FACES.items():
        for mode_name, mode in MODES.items():
            calls = (_two_lights_and_two_materials() + model(two_side=True)
                     + [("glColorMaterial", face, mode), ("glEnable", GL_COLOR_MATERIAL)])
            cases[face_name, mode_name] = Case(calls, probe(FACE_VERTICES, FACE_NORMALS, colours), facing=True,
                                               label=f"colour material {mode_name}, {face_name}")
    plain = Case(_two_lights_and_two_materials() + model(two_side=True),
                 probe(FACE_VERTICES, FACE_NORMALS, colours), facing=True, label="no colour material")
    assert_agree(mesa, [*cases.values(), plain], "colour material")
    for (face_name, mode_name), case in cases.items():
        for side in ("tri_front", "tri_back"):
            change = np.abs(case.mesa[side] - plain.mesa[side]).max()
            if face_name == "front and back" or side == f"tri_{face_name}":
                # (the back's specular, shininess 40, is too faint here to show)
                assert change > 1e-3 or (mode_name, side) == ("specular", "tri_back"), (case.label, side)
            else:
                assert change < 1e-7, (case.label, side)  # the other face keeps its material


def test_local_viewer_with_positional_and_directional_lights(mesa):
    """GL_LIGHT_MODEL_LOCAL_VIEWER off and on, with a positional and with a directional
    light: agreement, and the viewer moves the highlight."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1], [2, -1, -0.5]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2]), unit([-1, 0, 1])]
    cases = {}
    for w in (0.0, 1.0):
        for local_viewer in (False, True):
            calls = (LIT + light(0, [1, 2, 3, w], diffuse=[0.3, 0.3, 0.3, 1], specular=[0.7, 0.6, 0.5, 1])
                     + material(specular=[1, 1, 1, 1], shininess=12.0) + model(local_viewer=local_viewer))
            cases[w, local_viewer] = Case(calls, probe(vertices, normals), facing=True,
                                          label=f"light w {w}, local viewer {local_viewer}")
    assert_agree(mesa, list(cases.values()), "local viewer")
    for w in (0.0, 1.0):
        moved = np.abs(front(cases[w, True]) - front(cases[w, False])).max(axis=1)
        assert (moved > 1e-3).sum() >= 3


def test_all_eight_lights_of_mixed_kinds(mesa):
    """All 8 lights at once: directional, positional, positional with w != 1 (and w < 0),
    attenuated, spot (positional and directional), two-sided, separate specular, local
    viewer on and off, under a rotated and non-uniformly scaled modelview."""
    lights = (light(0, [0.3, 0.5, 1, 0], diffuse=[0.2, 0.1, 0.05, 1], specular=[0.3, 0.3, 0.3, 1])
              + light(1, [1, 2, 3, 1], ambient=[0.05, 0, 0, 1], diffuse=[0.1, 0.2, 0.1, 1], specular=[0.2, 0.1, 0.3, 1])
              + light(2, [2, -1, 1, 2.5], diffuse=[0.15, 0.05, 0.2, 1], specular=[0.1, 0.1, 0.1, 1],
                      attenuation=(0.5, 0.2, 0.1))
              + light(3, [-2, 1, 2, -0.5], diffuse=[0.1, 0.1, 0.1, 1], specular=[0.1, 0.2, 0.1, 1])
              + light(4, [0, 0, 3, 1], diffuse=[0.3, 0.2, 0.1, 1], specular=[0.2, 0.2, 0.2, 1],
                      spot=([0, 0, -1], 40.0, 5.0), attenuation=(1, 0.05, 0.0))
              + light(5, [-1, -1, 2, 0], diffuse=[0.05, 0.15, 0.1, 1], specular=[0.1, 0.1, 0.2, 1],
                      spot=([1, 1, -2], 70.0, 10.0))
              + light(6, [0.5, 3, 0.5, 1], ambient=[0, 0.05, 0, 1], diffuse=[0.1, 0.1, 0.2, 1],
                      specular=[0.3, 0.1, 0.1, 1], spot=([0, -1, 0], 90.0, 0.0))
              + light(7, [-3, -2, -1, 1], diffuse=[0.1, 0.05, 0.05, 1], specular=[0.05, 0.1, 0.1, 1],
                      attenuation=(0.2, 0.0, 0.05)))
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3], [0.5, -0.5, -1], [0.2, 0.1, 0.3], [-0.4, 0.3, 0.2]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7]), unit([0.3, -0.9, 0.2]),
               unit([1, 1, 1]), unit([-1, 0.2, 0.4])]
    cases = []
    for local_viewer in (False, True):
        calls = (LIT + [("glRotatef", 20.0, 1.0, 0.5, 0.2)] + lights
                 + material(GL_FRONT, specular=[0.8, 0.8, 0.8, 1], shininess=16.0)
                 + material(GL_BACK, diffuse=[0.6, 0.3, 0.2, 1], specular=[0.5, 0.6, 0.7, 1], shininess=4.0)
                 + model(local_viewer=local_viewer, two_side=True, separate=True, ambient=[0.1, 0.1, 0.1, 1])
                 + [("glTranslatef", 0.1, -0.2, 0.3), ("glScalef", 0.8, 1.2, 1.0), ("glEnable", GL_NORMALIZE)])
        # (no RASTER: Mesa's glRasterPos ignores GL_NORMALIZE, see test_mesa_raster_position_*)
        cases.append(Case(calls, probe(vertices, normals), facing=True,
                          label=f"eight lights, local viewer {local_viewer}"))
    assert_agree(mesa, cases, "eight lights")


# -- degenerate geometry, and where Mesa departs from GL -------------------------------

def test_vertex_at_the_eye_with_a_local_viewer(mesa):
    """A vertex at the eye, (0, 0, 0) in eye space, with GL_LIGHT_MODEL_LOCAL_VIEWER: the
    direction to the viewer is 0/0, so the half vector is undefined. Mesa drops only the
    specular (its LIT's max(NaN, 0) is 0) and keeps emission, ambient and diffuse. (The core
    returned black RGB here until equation.py gave such a vertex no highlight.)"""
    cases = []
    for w in (0.0, 1.0):
        for separate in (False, True):
            calls = (LIT + light(0, [1, 1, 1, w], ambient=[0, 0, 0.1, 1], diffuse=[0.5, 0, 0.25, 1],
                                 specular=[0, 0.5, 0, 1])
                     + material(specular=[0.5, 0.5, 0.5, 1], emission=[0.125, 0.0625, 0, 1], shininess=5.0)
                     + model(local_viewer=True, separate=separate))
            cases.append(Case(calls, probe([[0, 0, 0]], [0, 0, 1]),
                              label=f"vertex at the eye, light w {w}, separate {separate}"))
    assert_agree(mesa, cases, "vertex at the eye")
    for case in cases:
        assert abs(case.mesa["front"][0, 1] - (0.0625 + 0.04)) < 1e-6  # green: no specular


@pytest.mark.parametrize("kind", ["unattenuated", "spot"])
def test_vertex_at_a_positional_light(mesa, kind):
    """A vertex exactly at a positional light (unattenuated, or a spotlight): VP is 0/0.
    Mesa drops that light's diffuse and specular (its max(NaN, 0) is 0) and, for a
    spotlight, its ambient too (the cone test fails on NaN), and keeps the emission, the
    scene ambient and every other light: (0.365, 0.3025, 0.26) here, 0.24 in blue for the
    spotlight. (The core returned black RGB here, NaN from ``offset / distance`` reaching
    the sum, until 165bbde.) With distance attenuation Mesa's own colour is NaN, drawn as
    1: see test_mesa_vertex_at_an_attenuated_light_is_white."""
    spot = ([0, 0, -1], 45.0, 0.0) if kind == "spot" else None
    cases = []
    for w in (1.0, 2.0):
        for two_side, separate in ((False, False), (True, True)):
            calls = (LIT + light(0, [0.3 * w, 0.2 * w, -w, w], ambient=[0, 0, 0.1, 1], diffuse=[0.5, 0, 0.25, 1],
                                 specular=[0, 0.5, 0, 1], spot=spot)
                     + light(1, [0, 0, 1, 0], diffuse=[0.25, 0.25, 0.25, 1])
                     + material(specular=[0.5, 0.5, 0.5, 1], emission=[0.125, 0.0625, 0, 1], shininess=5.0)
                     + model(two_side=two_side, separate=separate))
            cases.append(Case(calls, probe([[0.3, 0.2, -1]], [0, 0, 1]), facing=True,
                              label=f"vertex at a {kind} light, w {w}, two-sided {two_side}"))
    assert_agree(mesa, cases, f"vertex at a {kind} light")


def test_mesa_vertex_at_an_attenuated_light_is_white(mesa):
    """Mesa quirk, pinned: at distance 0 from an attenuated light Mesa's vertex program
    computes 1/d as rsq(0) = inf and then inf * 0 = NaN in the attenuation, so the colour is
    NaN, which llvmpipe clamps to 1 in every channel, even those the light and material
    leave at 0. GL gives the attenuation 1/k_c there. The core stays finite (NaN read as 0,
    as its docstring says) and so differs from Mesa by up to 1 in these cases."""
    cases = []
    for attenuation in ((2, 0, 0), (0, 0, 1), (1, 1, 1)):
        calls = (LIT + light(0, [0.3, 0.2, -1, 1], ambient=[0, 0, 0.1, 1], diffuse=[0.5, 0, 0.25, 1],
                             specular=[0, 0, 0, 1], attenuation=attenuation)
                 + material(emission=[0.125, 0, 0, 1], shininess=5.0) + model(ambient=[0, 0, 0, 1]))
        cases.append(Case(calls, probe([[0.3, 0.2, -1]], [0, 0, 1]), label=f"attenuation {attenuation}"))
    run_cases(mesa, cases)
    for case in cases:
        assert (case.mesa["front"][0] == 1).all(), case.label
        for dtype in (F64, F32):
            _assert_finite(case.lit(dtype), case.label)
    print(f"vertex at an attenuated light: Mesa white, core {front(cases[0])[0].round(4).tolist()}")


def _directions_to_light(case: Case, index: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Unit eye normals and unit vertex-to-light vectors of a case's probe (float64)."""
    eye, normals = probe_eye_space(case.state, case.probe)
    position = np.asarray(case.state.lights[index].position)
    to_light = position[:3] - (eye[:, :3] * position[3] if position[3] else np.zeros_like(eye[:, :3]))
    return normals, to_light / np.linalg.norm(to_light, axis=1, keepdims=True)


def test_mesa_shininess_zero_with_an_attenuated_or_spot_light(mesa):
    """Mesa departure, pinned (README): with shininess 0 on every lit face and a light that
    Mesa attenuates (a spotlight, directional or not, or a positional light with attenuation
    other than (1, 0, 0)), Mesa's program feeds LIT the replicated n·L as the exponent too, so
    its specular factor is (n·L)^(n·L) (0.84 at n·L = 0.80) instead of GL's 1. Unattenuated
    lights get 1 (test_shininess_at_grazing_angles_and_the_peak). The core follows GL."""
    vertices = [[0, 0, -1], [1, 1, -2], [-1, 0.5, -3]]
    normals = [[0, 0, 1], unit([0.2, 0.3, 0.9]), unit([-0.5, 0.5, 0.7])]
    cases = []
    for kind, extra, strength in (("positional, attenuated", dict(attenuation=(2, 0, 0)), 0.5),
                                  ("positional spot", dict(spot=([-1, -2, -4], 89.0, 0.0)), 1.0),
                                  ("directional spot", dict(spot=([-1, -2, -4], 89.0, 0.0)), 1.0)):
        w = 0.0 if kind.startswith("directional") else 1.0
        calls = (LIT + light(0, [1, 2, 3, w], diffuse=[0, 0, 0, 1], specular=[0.5, 0.5, 0.5, 1], **extra)
                 + material(specular=[1, 1, 1, 1], shininess=0.0))
        case = Case(calls, probe(vertices, normals), label=f"shininess 0, {kind} light")
        case.strength = strength
        cases.append(case)
    run_cases(mesa, cases)
    worst = 0.0
    for case in cases:
        normal, to_light = _directions_to_light(case)
        n_dot_l = np.sum(normal * to_light, axis=1)
        assert (n_dot_l > 0.5).all()
        mesa_factor = n_dot_l ** n_dot_l
        ambient = np.float32(0.2) * np.float32(0.2)
        assert np.abs(case.mesa["front"][:, 0] - (ambient + 0.5 * case.strength * mesa_factor)).max() < 1e-5
        assert np.abs(front(case)[:, 0] - (ambient + 0.5 * case.strength)).max() < 1e-6
        _assert_finite(case.lit(F32), case.label)
        worst = max(worst, float(np.abs(front(case) - case.mesa["front"]).max()))
    print(f"shininess 0, attenuated light: Mesa (n.L)^(n.L), core 1: |core-Mesa| up to {worst:.3f}")


def test_mesa_shininess_zero_on_one_face_of_two(mesa):
    """Mesa departure, pinned: with two-sided lighting and shininess 0 on one face only,
    Mesa's shortcut for shininess 0 is off (it needs every lit face at 0), and llvmpipe's
    pow(max(n·h, 0), 0) is 0 where n·h <= 0 (exp2(0 · log2 0) = exp2(NaN)): that face's
    specular factor is 1 only where n·h > 0 (and n·L > 0). GL's (and Mesa's shortcut's, and
    the core's) is 1 wherever n·L > 0. The face with shininess 40 agrees."""
    to_light = unit([1, 0, 1])
    half = unit(to_light + [0, 0, 1])
    across = unit(np.cross(half, [0, 1, 0]))
    across = across if across @ to_light > 0 else -across
    normals = [unit(across + e * half) for e in (1e-3, 1e-5, -1e-5, -1e-3)] + [half]  # n·L = 0.38 for all
    cases = []
    for front_shininess, back_shininess, sign in ((0.0, 40.0, 1), (40.0, 0.0, -1)):
        calls = (LIT + light(0, [*to_light, 0], diffuse=[0, 0, 0, 1], specular=[0.5, 0.5, 0.5, 1])
                 + material(GL_FRONT, specular=[1, 1, 1, 1], shininess=front_shininess)
                 + material(GL_BACK, specular=[1, 1, 1, 1], shininess=back_shininess)
                 + model(two_side=True, ambient=[0, 0, 0, 1]))
        cases.append(Case(calls, probe([[0, 0, -1]] * 5, sign * np.array(normals)), facing=True,
                          label=f"shininess front {front_shininess}, back {back_shininess}"))
    run_cases(mesa, cases)
    for case, (zero_face, other_face, core_zero) in zip(cases, (("tri_front", "tri_back", "front"),
                                                               ("tri_back", "tri_front", "back"))):
        lit = case.lit()
        core_other = lit.front if core_zero == "back" else lit.back
        # n·h = 1e-3, 1e-5, -1e-5, -1e-3, 1 (exactly 0 is a coin toss of float32 rounding)
        assert (case.mesa[zero_face][:, 0] == [0.5, 0.5, 0, 0, 0.5]).all(), case.label
        assert (getattr(lit, core_zero)[:, 0] == 0.5).all(), case.label
        assert np.abs(core_other - case.mesa[other_face]).max() < TOL, case.label
        for dtype in (F64, F32):
            _assert_finite(case.lit(dtype), case.label)
    print("shininess 0 on one face of two: Mesa 0 where n.h <= 0, core 0.5: |core-Mesa| up to 0.5")
