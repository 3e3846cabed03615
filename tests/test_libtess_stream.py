"""The general path of the GLU tessellator (``scene.libtess``, libtess ported) against the
machine's libGLU, exactly: seeded random polygons (crossing themselves and each other, holes,
several contours, coincident and collinear vertices, tilted planes, tiny offsets), under all
five winding rules, filled and boundary-only, with and without an edge-flag callback and
gluTessNormal, go through ``tessellate`` and through tests/tess_stream/tess_stream.c (libGLU
itself); the two callback streams must be equal line for line: the same primitives, the same
vertex order, the same edge flags, the same combine calls with the same coordinates (float64,
printed with 17 digits) and float32 weights."""
from __future__ import annotations

import random
import subprocess
from pathlib import Path

import pytest

from legacy_gl.addon.reference import build
from legacy_gl.addon.scene.tessellate import WINDING_ABS_GEQ_TWO, WINDING_ODD, tessellate

PROGRAM = Path(__file__).parent / "tess_stream" / "tess_stream.c"
RULES = list(range(WINDING_ODD, WINDING_ABS_GEQ_TWO + 1))


def random_case(rng: random.Random, most: int) -> tuple:
    """(points, contours, normal, rule, boundary_only, edge_flags)."""
    on_grid = rng.random() < 0.5           # integer coordinates: many collinear and shared points
    points, contours = [], []
    for _ in range(rng.choice([1, 1, 2, 2, 3, 4])):
        contour = []
        for _ in range(rng.randint(1 if rng.random() < 0.05 else 3, most)):
            if points and rng.random() < 0.15:             # an earlier vertex, or a hair beside it
                point = rng.choice(points)
                if rng.random() < 0.5:
                    point = (point[0] + rng.choice([1e-12, -1e-9, 1e-15]), point[1], point[2])
            elif points and rng.random() < 0.1:            # on the line through two earlier ones
                a, b, u = rng.choice(points), rng.choice(points), rng.random()
                point = tuple(a[i] + u * (b[i] - a[i]) for i in range(3))
            elif on_grid:
                point = (float(rng.randint(-4, 4)), float(rng.randint(-4, 4)), 0.0)
            else:
                point = (rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0)
            contour.append(len(points))
            points.append(point)
        contours.append(contour)
    if rng.random() < 0.3:                                 # a tilted plane, maybe facing x
        a, b = rng.uniform(-1, 1), rng.uniform(-1, 1)
        points = [(x, y, a * x + b * y) for x, y, _ in points]
        if rng.random() < 0.5:
            points = [(z, x, y) for x, y, z in points]
    normal = (0.0, 0.0, 0.0)
    if rng.random() < 0.3:
        normal = rng.choice([(0.0, 0.0, 1.0), (0.0, 0.0, -1.0),
                             (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))])
    return points, contours, normal, rng.choice(RULES), rng.random() < 0.25, rng.random() < 0.25


def program_input(case: tuple) -> str:
    points, contours, normal, rule, boundary_only, edge_flags = case
    lines = [f"{rule} {int(boundary_only)} {int(edge_flags)} {normal[0]!r} {normal[1]!r} {normal[2]!r} "
             f"{len(contours)}"]
    for contour in contours:
        lines.append(" ".join([str(len(contour))] + [repr(c) for i in contour for c in points[i]]))
    return "\n".join(lines) + "\n"


def glu_streams(cases: list) -> list:
    """libGLU's callback stream of each case, as lines."""
    binary = build.compile_program([PROGRAM], name="tess_stream")
    run = subprocess.run([str(binary)], input="".join(map(program_input, cases)), capture_output=True,
                         text=True, timeout=600, check=True)
    blocks = run.stdout.split("done\n")
    assert len(blocks) == len(cases) + 1
    return [block.splitlines() for block in blocks[:-1]]


def our_stream(case: tuple) -> list:
    """What ``tessellate`` sends, printed as tess_stream.c prints GLU's."""
    points, contours, normal, rule, boundary_only, edge_flags = case
    result = tessellate(points, contours, normal, rule, boundary_only, edge_flags)
    if result.fan is not None:
        return [f"begin {result.fan_mode}", *(f"vertex {i}" for i in result.fan), "end"] if result.fan else []
    lines = []
    for c in result.combines:
        data = " ".join(str(-1 if v is None else v) for v in c.sources)
        weights = " ".join("%.9g" % w for w in c.weights)
        lines.append("combine %.17g %.17g %.17g %s %s -> %d" % (*c.coords, data, weights, c.result))
    for event in result.events:
        if event[0] == "begin":
            lines.append(f"begin {event[1]}")
        elif event[0] == "vertex":
            lines.append(f"vertex {-1 if event[1] is None else event[1]}")
        elif event[0] == "edge_flag":
            lines.append(f"flag {event[1]}")
        else:
            lines.append("end")
    return lines


def compare(cases: list) -> list:
    """The cases whose streams differ (all of them were compared)."""
    return [(k, program_input(case)) for k, (case, glu) in enumerate(zip(cases, glu_streams(cases)))
            if our_stream(case) != glu]


def test_small_random_polygons_give_libglu_s_stream_exactly():
    rng = random.Random(15)
    cases = [random_case(rng, 12) for _ in range(400)]
    differing = compare(cases)
    print(f"{len(cases) - len(differing)} of {len(cases)} streams equal libGLU's")
    assert not differing, f"{len(differing)} of {len(cases)} differ; first: {differing[0]}"


@pytest.mark.parametrize("seed, count, most", [(1, 4000, 12), (2, 150, 60)])
def test_many_random_polygons_give_libglu_s_stream_exactly(seed, count, most):
    rng = random.Random(seed)
    cases = [random_case(rng, most) for _ in range(count)]
    differing = compare(cases)
    print(f"{len(cases) - len(differing)} of {len(cases)} streams equal libGLU's (at most {most} vertices a contour)")
    assert not differing, f"{len(differing)} of {len(cases)} differ; first: {differing[0]}"


def test_the_general_path_is_taken_and_crosses_and_merges():
    """The seeded cases do what they are for: most leave the quick path, many combine."""
    rng = random.Random(15)
    results = [tessellate(*case) for case in (random_case(rng, 12) for _ in range(400))]
    general = [r for r in results if r.fan is None]
    assert len(general) > 300
    assert sum(bool(r.crossings) for r in general) > 100 and sum(bool(r.merges) for r in general) > 50
    modes = {event[1] for r in general for event in r.events if event[0] == "begin"}
    assert modes == {0x0002, 0x0004, 0x0005, 0x0006}


def test_a_port_that_strays_from_libtess_is_caught(monkeypatch):
    """The comparison is fine enough to see a small fault: without render.c's strips (the same
    triangles, grouped otherwise) many streams differ."""
    from legacy_gl.addon.scene.libtess import render
    monkeypatch.setattr(render, "_maximum_strip", lambda edge: (0, edge, "strip"))
    rng = random.Random(15)
    cases = [random_case(rng, 12) for _ in range(150)]
    assert len(compare(cases)) > 15
