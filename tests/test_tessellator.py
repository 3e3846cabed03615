"""The GLU tessellator: the bpy-free tessellation (regions, orientation, edge flags, what is
refused) and the library's callbacks into the script, GLU's state machine and its errors.

The scene tess_polygons.c is checked against Mesa's feedback of GLU 9's output under every
winding rule and boundary-only (test_import_vs_mesa) and rendered in both engines
(test_blender_parity)."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from legacy_gl.addon.scene.tessellate import (_area, WINDING_ABS_GEQ_TWO, WINDING_NEGATIVE, WINDING_NONZERO, WINDING_ODD,
                                              WINDING_POSITIVE, tessellate)
from legacy_gl.addon.script.libraries.glu_tessellator import (GLU_TESS_BEGIN_DATA, GLU_TESS_BOUNDARY_ONLY,
                                                              GLU_TESS_COMBINE, GLU_TESS_EDGE_FLAG, GLU_TESS_END,
                                                              GLU_TESS_ERROR, GLU_TESS_MISSING_BEGIN_POLYGON,
                                                              GLU_TESS_NEED_COMBINE_CALLBACK, GLU_TESS_VERTEX,
                                                              GLU_TESS_VERTEX_DATA, GLU_TESS_WINDING_RULE)
from test_script_gl import ArrayPointer, Session


def square(r: float, clockwise: bool = False, z: float = 0.0) -> list:
    corners = [(-r, -r, z), (r, -r, z), (r, r, z), (-r, r, z)]
    return corners[::-1] if clockwise else corners


def nested(*radii_and_turns) -> tuple[list, list]:
    points, contours = [], []
    for r, clockwise in radii_and_turns:
        contours.append(list(range(len(points), len(points) + 4)))
        points += square(r, clockwise)
    return points, contours


def triangles_of(result) -> list:
    """The triangles drawn: the general path's, or the quick path's fan."""
    if result.fan is None:
        return result.triangles
    return [(result.fan[0], result.fan[k], result.fan[k + 1]) for k in range(1, len(result.fan) - 1)]


def covered_area(points, result) -> float:
    """The signed area the triangles cover (vertices GLU combined numbered after the given ones)."""
    p = np.asarray(list(points) + result.new_points)
    return sum(0.5 * np.cross(p[b, :2] - p[a, :2], p[c, :2] - p[a, :2]) for a, b, c in triangles_of(result))


# windings 1, 2, 1 (inner clockwise): the rings' areas are 4 - 1, 1 - 0.25, 0.25
RINGS = nested((1.0, False), (0.5, False), (0.25, True))


@pytest.mark.parametrize("rule, area", [(WINDING_ODD, 3.0 + 0.25), (WINDING_NONZERO, 4.0), (WINDING_POSITIVE, 4.0),
                                        (WINDING_NEGATIVE, 0.0), (WINDING_ABS_GEQ_TWO, 0.75)])
def test_each_winding_rule_keeps_its_regions(rule, area):
    result = tessellate(*RINGS, rule=rule)
    assert covered_area(RINGS[0], result) == pytest.approx(area)


def test_triangles_turn_with_the_plane_gluteessnormal_or_the_contours_orient():
    points, contours = nested((1.0, True))                    # clockwise in xy
    automatic = tessellate(points, contours)
    assert covered_area(points, automatic) == pytest.approx(-4.0)   # kept: turns as the contour does
    against_z = tessellate(points, contours, normal=(0.0, 0.0, 1.0))
    assert covered_area(points, against_z) == pytest.approx(4.0)    # winding -1, odd: kept, counter-clockwise
    assert triangles_of(tessellate(points, contours, normal=(0.0, 0.0, 1.0), rule=WINDING_POSITIVE)) == []
    tilted = [(x, 0.3 * y, y) for x, y, _ in points]            # a plane whose normal's long axis is z
    assert len(triangles_of(tessellate(tilted, contours))) == 2
    # the same outline off the quick path (GLU's general path, as with an edge-flag callback)
    general = tessellate(points, contours, edge_flags=True)
    assert general.fan is None and covered_area(points, general) == pytest.approx(-4.0)


def test_the_quick_path_is_libtess_s_fan_in_its_order():
    points, contours = nested((1.0, False))
    assert tessellate(points, contours).fan == [0, 1, 2, 3]
    flipped = tessellate(points, contours, normal=(0.0, 0.0, -1.0))
    assert flipped.fan == [0, 3, 2, 1] and flipped.fan_mode == 0x0006     # turned to the normal given
    assert tessellate(points, contours, boundary_only=True).fan_mode == 0x0002
    assert tessellate(points[:3], [[0, 1, 2]]).fan_mode == 0x0004
    concave = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (1, 0.5, 0), (0, 2, 0)]   # its fan from 0 folds over
    assert tessellate(concave, [[0, 1, 2, 3, 4]]).fan is None
    many = [(np.cos(a), np.sin(a), 0.0) for a in np.linspace(0, 2 * np.pi, 101, endpoint=False)]
    assert tessellate(many, [list(range(101))]).fan is None                 # past libtess's cache


def test_edge_flags_mark_the_boundary_and_loops_run_round_kept_regions():
    points, contours = nested((1.0, False), (0.5, False))      # a square with a square hole (odd)
    result = tessellate(points, contours, edge_flags=True)     # GLU's lone triangles, with their flags
    boundary = {(a, b) for (a, b, c), flags in zip(result.triangles, result.edge_flags)
                for (a, b), flag in zip(((a, b), (b, c), (c, a)), flags) if flag}
    assert boundary == {(0, 1), (1, 2), (2, 3), (3, 0), (4, 7), (7, 6), (6, 5), (5, 4)}
    loops = [rotated(loop) for loop in tessellate(points, contours, boundary_only=True).loops]
    assert loops == [[0, 1, 2, 3], [4, 7, 6, 5]]              # the hole's loop clockwise
    assert [rotated(loop) for loop in tessellate(points, contours, rule=WINDING_NONZERO,
                                                 boundary_only=True).loops] == [[0, 1, 2, 3]]


def rotated(loop: list) -> list:
    """A loop started at its smallest vertex (GLU starts it where its mesh happens to)."""
    k = loop.index(min(loop))
    return loop[k:] + loop[:k]


STAR = [(float(np.sin(a)), float(np.cos(a)), 0.0) for a in np.radians([0, 144, 288, 72, 216])]   # clockwise


@pytest.mark.parametrize("rule, part", [(WINDING_ODD, "tips"), (WINDING_NONZERO, "all"), (WINDING_POSITIVE, "all"),
                                        (WINDING_ABS_GEQ_TWO, "centre"), (WINDING_NEGATIVE, "none")])
def test_a_self_crossing_star_is_split_at_its_crossings_and_kept_by_winding(rule, part):
    inner = np.cos(np.radians(72)) / np.cos(np.radians(36))          # the inner pentagon's circumradius
    centre = 2.5 * inner ** 2 * np.sin(np.radians(72))
    tips = 5 * 0.5 * (2 * inner * np.sin(np.radians(36))) * (1.0 - inner * np.cos(np.radians(36)))
    result = tessellate(STAR, [[0, 1, 2, 3, 4]], rule=rule)
    assert len(result.crossings) == 5
    coords, sources, weights = result.crossings[0]
    assert len(sources) == 4 and sum(weights) == pytest.approx(1.0)
    assert np.allclose(coords, sum(w * np.asarray(STAR[v]) for w, v in zip(weights, sources)))
    points = STAR
    expected = {"tips": tips, "all": tips + centre, "centre": centre, "none": 0.0}[part]
    # listed clockwise and no normal given: the triangles turn clockwise; the new vertices' coordinates
    # are GLU's weighted sums, with float32 weights
    assert -covered_area(points, result) == pytest.approx(expected, rel=1e-6, abs=1e-12)
    if part == "tips":          # every tip's edges are all boundary; the centre is not drawn
        flagged = tessellate(STAR, [[0, 1, 2, 3, 4]], rule=rule, edge_flags=True)
        assert all(sum(flags) >= 1 for flags in flagged.edge_flags)


SHARING = {  # contours that share vertices or edges: (points, contours, {rule: area})
    "coincident squares": (square(1.0) + square(1.0), [[0, 1, 2, 3], [4, 5, 6, 7]],
                           {WINDING_ODD: 0.0, WINDING_NONZERO: 4.0, WINDING_ABS_GEQ_TWO: 4.0}),
    "a triangle along the bottom, half in": (
        square(1.0) + [(0.5, -1.0, 0.0), (2.0, -1.0, 0.0), (2.0, 0.0, 0.0)], [[0, 1, 2, 3], [4, 5, 6]],
        {WINDING_ODD: 4.0 + 0.75 - 2 / 12, WINDING_NONZERO: 4.0 + 0.75 - 1 / 12, WINDING_ABS_GEQ_TWO: 1 / 12}),
    "a clockwise triangle under the bottom": (
        square(1.0) + [(-0.5, -1.0, 0.0), (0.5, -1.0, 0.0), (0.0, -2.0, 0.0)], [[0, 1, 2, 3], [4, 5, 6]],
        {WINDING_ODD: 4.5, WINDING_POSITIVE: 4.0, WINDING_NEGATIVE: 0.5}),
}


@pytest.mark.parametrize("name", SHARING)
def test_shared_vertices_and_edges_are_joined_as_glu_joins_them(name):
    points, contours, areas = SHARING[name]
    for rule, area in areas.items():
        result = tessellate(points, contours, rule=rule)
        assert abs(covered_area(points, result)) == pytest.approx(area), rule
    assert len(tessellate(*SHARING["coincident squares"][:2]).merges) == 4
    boundary = tessellate(points, contours, boundary_only=True, rule=WINDING_NONZERO)
    loops, ring = boundary.loops, points + boundary.new_points
    assert abs(sum(_area(np.asarray(ring)[loop, :2]) for loop in loops)) == pytest.approx(
        areas.get(WINDING_NONZERO, areas.get(WINDING_ODD)))


def test_boundary_loops_of_crossing_contours_run_round_the_kept_regions():
    result = tessellate(STAR, [[0, 1, 2, 3, 4]], boundary_only=True)        # odd: the five tips
    ring = np.asarray(STAR + result.new_points)[:, :2]
    assert len(result.loops) == 5 and all(len(loop) == 3 for loop in result.loops)
    outline = tessellate(STAR, [[0, 1, 2, 3, 4]], boundary_only=True, rule=WINDING_NONZERO)
    nonzero, outline_ring = outline.loops, np.asarray(STAR + outline.new_points)[:, :2]
    assert len(nonzero) == 1 and len(nonzero[0]) == 10                       # the star's outline
    assert abs(_area(outline_ring[nonzero[0]])) == pytest.approx(sum(abs(_area(ring[loop])) for loop in result.loops)
                                                   + 2.5 * (np.cos(np.radians(72)) / np.cos(np.radians(36))) ** 2
                                                   * np.sin(np.radians(72)), rel=1e-6)


# ---- the library, with callbacks into the "script" ---------------------------------------------

class Recorder:
    """A script callback: records its arguments (as the interpreter's FuncRef would pass them)."""

    def __init__(self, log: list, name: str, then=None) -> None:
        self.log, self.name, self.then = log, name, then

    def __call__(self, *args):
        self.log.append((self.name, *args))
        if self.then is not None:
            self.then(*args)


def _tessellate(session: Session, contours: list, *, callbacks: dict, polygon_data=None) -> None:
    tess = session.call("gluNewTess")
    for which, function in callbacks.items():
        session.call("gluTessCallback", tess, which, function)
    session.call("gluTessBeginPolygon", tess, polygon_data)
    for contour in contours:
        session.call("gluTessBeginContour", tess)
        for vertex, data in contour:
            session.call("gluTessVertex", tess, ArrayPointer(list(vertex)), data)
        session.call("gluTessEndContour", tess)
    session.call("gluTessEndPolygon", tess)


def test_callbacks_get_glu_s_arguments_data_variants_first():
    session, log = Session(), []
    contour = [(corner, f"v{k}") for k, corner in enumerate(square(0.5))]
    _tessellate(session, [contour], polygon_data="polygon", callbacks={
        GLU_TESS_BEGIN_DATA: Recorder(log, "begin"), GLU_TESS_VERTEX: Recorder(log, "plain vertex"),
        GLU_TESS_VERTEX_DATA: Recorder(log, "vertex"), GLU_TESS_END: Recorder(log, "end"),
        GLU_TESS_EDGE_FLAG: Recorder(log, "flag")})
    assert log[0] == ("begin", 0x0004, "polygon") and log[-1] == ("end",)
    vertices = [entry for entry in log if entry[0] == "vertex"]
    assert len(vertices) == 6 and all(entry[2] == "polygon" for entry in vertices)
    assert {entry[1] for entry in vertices} == {"v0", "v1", "v2", "v3"}
    # each flag before the vertex that starts the edge it marks: the square's sides, not its diagonal
    # (libGLU's stream for this square, as tests/tess_stream prints it)
    assert [entry[:2] for entry in log[1:-1]] == [("flag", 0), ("vertex", "v1"), ("flag", 1), ("vertex", "v3"),
                                                  ("vertex", "v0"), ("flag", 0), ("vertex", "v3"), ("flag", 1),
                                                  ("vertex", "v1"), ("vertex", "v2")]
    assert not any(entry[0] == "plain vertex" for entry in log)


def test_gl_entry_points_as_callbacks_draw_the_triangles():
    session = Session()
    gl = session.gl.functions
    contour = [(corner, ArrayPointer(list(corner))) for corner in square(0.5)]
    _tessellate(session, [contour], callbacks={100100: gl["glBegin"], GLU_TESS_VERTEX: gl["glVertex3dv"],
                                               GLU_TESS_END: gl["glEnd"]})
    primitive = session.gl.state.primitives[-1]
    assert primitive.mode == 0x0006 and len(primitive.positions) == 4          # GLU's quick path: one fan


def test_call_order_mistakes_call_the_error_callback_and_recover_as_glu():
    session, log = Session(), []
    tess = session.call("gluNewTess")
    session.call("gluTessCallback", tess, GLU_TESS_ERROR, Recorder(log, "error"))
    session.call("gluTessCallback", tess, GLU_TESS_VERTEX, Recorder(log, "vertex"))
    for corner in square(0.5):
        session.call("gluTessVertex", tess, ArrayPointer(list(corner)), None)   # no begin: GLU begins
    session.call("gluTessEndPolygon", tess)                                      # ends the contour too
    errors = [entry[1] for entry in log if entry[0] == "error"]
    assert errors == [GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_POLYGON + 1,
                      GLU_TESS_MISSING_BEGIN_POLYGON + 3]
    assert len([entry for entry in log if entry[0] == "vertex"]) == 4
    rule = ArrayPointer([0.0])
    session.call("gluTessProperty", tess, GLU_TESS_WINDING_RULE, 7.0)            # GLU_INVALID_VALUE
    session.call("gluGetTessProperty", tess, GLU_TESS_WINDING_RULE, rule)
    assert log[-1] == ("error", 100901) and rule.values == [float(WINDING_ODD)]
    session.call("gluTessProperty", tess, GLU_TESS_BOUNDARY_ONLY, 1.0)
    session.call("gluDeleteTess", tess)


def test_crossings_call_the_combine_callback_and_draw_its_vertices():
    session, log = Session(), []

    def combine(coords, data, weights, out):
        log.append((coords.load(3), data.load(4), weights.load(4)))
        out.store([f"new{len(log)}"])

    vertices = []
    star = [(corner, f"v{k}") for k, corner in enumerate(STAR)]
    _tessellate(session, [star], callbacks={GLU_TESS_VERTEX: vertices.append, GLU_TESS_COMBINE: combine})
    # an edge split at one crossing is split again at the next: its new end is a combined vertex
    known = {f"v{k}" for k in range(5)} | {f"new{k}" for k in range(1, 6)}
    assert len(log) == 5 and all(len(data) == 4 and set(data) <= known for _, data, _ in log)
    assert {f"new{k}" for k in range(1, 6)} <= set(vertices) and len(vertices) == 3 * 5      # odd: the tips
    errors = []
    _tessellate(Session(), [star], callbacks={GLU_TESS_ERROR: errors.append, GLU_TESS_VERTEX: vertices.append})
    assert errors == [GLU_TESS_NEED_COMBINE_CALLBACK]


def test_colours_that_vary_across_a_polygon_off_the_quick_path_are_drawn_as_glu_draws_them():
    """Once refused (the importer's triangles were not GLU's): now GLU's own primitives, any colours,
    lit by any light."""
    session = Session()
    gl = session.gl.functions
    colours = itertools.cycle([(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)])

    def coloured_vertex(pointer):
        gl["glColor3f"](*next(colours))
        gl["glVertex3dv"](pointer)

    contour = [(corner, ArrayPointer(list(corner))) for corner in square(0.5)]
    hole = [(corner, ArrayPointer(list(corner))) for corner in square(0.25, clockwise=True)]
    callbacks = {100100: gl["glBegin"], GLU_TESS_VERTEX: coloured_vertex, GLU_TESS_END: gl["glEnd"]}
    _tessellate(session, [contour], callbacks=callbacks)        # the quick path: GLU's own fan
    assert session.gl.state.primitives[-1].mode == 0x0006
    first = len(session.gl.state.primitives)
    _tessellate(session, [contour, hole], callbacks=callbacks)
    points = [corner for corner, _ in contour + hole]
    expected = tessellate(points, [[0, 1, 2, 3], [4, 5, 6, 7]])
    drawn = session.gl.state.primitives[first:]
    assert [p.mode for p in drawn] == [mode for mode, _, _ in expected.primitives()]
    assert [len(p.positions) for p in drawn] == [len(ids) for _, ids, _ in expected.primitives()]
    assert len({tuple(c) for p in drawn for c in np.asarray(p.colors)[:, :3]}) == 2
    lit = Session()
    lit.call("glEnable", 0x0B50)
    lit.call("glEnable", 0x4000)
    lit.call("glLightfv", 0x4000, 0x1203, ArrayPointer([0.0, 0.0, 2.0, 1.0]))    # positional
    gl = lit.gl.functions
    _tessellate(lit, [contour, hole], callbacks={100100: gl["glBegin"], GLU_TESS_VERTEX: gl["glVertex3dv"],
                                                 GLU_TESS_END: gl["glEnd"]})
    assert len(lit.gl.state.primitives) == len(expected.primitives())


def test_many_holes_and_a_long_concave_outline_are_covered_exactly():
    points, contours = square(50.0), [[0, 1, 2, 3]]
    for i in range(8):
        for j in range(8):
            x, y, k = -45.0 + 11 * i, -45.0 + 11 * j, len(points)
            points += [(x, y, 0.0), (x, y + 2, 0.0), (x + 2, y + 2, 0.0), (x + 2, y, 0.0)]
            contours.append([k, k + 1, k + 2, k + 3])
    result = tessellate(points, contours)
    assert covered_area(points, result) == pytest.approx(100.0 ** 2 - 64 * 4.0)
    angles = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    radii = 1 + 0.3 * np.sin(7 * angles)
    wavy = [(r * np.cos(a), r * np.sin(a), 0.0) for r, a in zip(radii, angles)]
    result = tessellate(wavy, [list(range(400))])
    assert result.fan is None and len(result.triangles) == 398
    assert covered_area(wavy, result) == pytest.approx(abs(_area(np.asarray(wavy)[:, :2])))


def test_a_polygon_past_the_sweep_s_limits_is_refused(monkeypatch):
    from legacy_gl.addon.scene import tessellate as module
    from legacy_gl.addon.script.runtime.interface import NotModelledError
    monkeypatch.setattr(module, "MAX_COMBINES", 3)
    with pytest.raises(module.NotTessellated, match="more than 3 crossings"):
        tessellate(STAR, [[0, 1, 2, 3, 4]])                 # five crossings
    assert len(tessellate(STAR[:4], [[0, 1, 2, 3]]).crossings) == 1
    session = Session()
    star = [(corner, f"v{k}") for k, corner in enumerate(STAR)]
    with pytest.raises(NotModelledError, match="more than 3 crossings"):
        _tessellate(session, [star], callbacks={GLU_TESS_VERTEX: list().append, GLU_TESS_COMBINE: print})
