"""GLU's polygon tessellation, as GLU 9 (SGI's libtess in Mesa's libGLU) does it (bpy-free;
the GLU library's ``glu_tessellator`` calls it and replays the result into the script's
callbacks).

One contour of at most 100 vertices whose fan from its first vertex turns one way (a convex
polygon, say) and no edge-flag callback: libtess's quick path (``__gl_renderCache``), that
fan in GLU's vertex order (``Tessellation.fan``). Everything else goes libtess's general
way, ported in ``scene.libtess``: the contours projected on the plane across the normal's
longest axis (gluTessNormal, or libtess's, oriented so that the contours' total area is
not negative), swept into regions kept by the winding rule (ODD, NONZERO, POSITIVE,
NEGATIVE, ABS_GEQ_TWO), crossings combined, coincident vertices merged, the regions
triangulated and sent as GLU sends them: triangle fans, strips and lone triangles (only
triangles, with edge flags, when the script wants edge flags), or the boundary loops
(BOUNDARY_ONLY). ``Tessellation.events`` is that callback stream, ``combines`` the
GLU_TESS_COMBINE calls made before it; both equal libGLU's (tests/test_libtess_stream.py).
``NotTessellated`` is input too large for the importer's pure-Python sweep (more than 20 000
vertices, or than 20 000 crossings and merges).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .libtess import TooComplex, general_path
from .libtess.render import GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES
from .libtess.windings import (WINDING_ABS_GEQ_TWO, WINDING_NEGATIVE, WINDING_NONZERO, WINDING_ODD,  # noqa: F401
                               WINDING_POSITIVE, is_winding_inside)

CACHE_SIZE = 100             # libtess's TESS_MAX_CACHE: vertices kept for the quick path
MAX_VERTICES = 20_000        # the pure-Python sweep's limits (about 5 s at most)
MAX_COMBINES = 20_000


class NotTessellated(ValueError):
    """Input whose tessellation the importer does not model (the text says why)."""


@dataclass
class Tessellation:
    # GLU's quick path: the vertices of the one primitive GLU emits, in its order, and its mode
    fan: list | None = None
    fan_mode: int = 0
    # the general path: ("begin", mode), ("vertex", id), ("edge_flag", 0/1), ("end",) as GLU
    # calls them; ids past the given vertices are combines' results, numbered in call order
    events: list = field(default_factory=list)
    combines: list = field(default_factory=list)     # libtess.Combine, in GLU's call order

    @property
    def new_points(self) -> list:
        """The combined vertices' coordinates, by id past the given ones."""
        return [c.coords for c in self.combines]

    @property
    def crossings(self) -> list:
        """(coords, the 4 vertices of the two edges, their 4 weights) of each crossing."""
        return [(c.coords, c.sources, c.weights) for c in self.combines if c.needed]

    @property
    def merges(self) -> list:
        return [c for c in self.combines if not c.needed]

    def primitives(self) -> list:
        """[(mode, [ids], [edge flag in force at each vertex or None])]."""
        result, flag = [], None
        for event in self.events:
            if event[0] == "begin":
                result.append((event[1], [], []))
            elif event[0] == "edge_flag":
                flag = bool(event[1])
            elif event[0] == "vertex":
                result[-1][1].append(event[1])
                result[-1][2].append(flag)
        return result

    @property
    def triangles(self) -> list:
        """The triangles drawn, each in GL's assembly order (its last vertex provokes)."""
        if self.fan is not None:
            primitives = [(self.fan_mode, self.fan, [])]
        else:
            primitives = self.primitives()
        triangles = []
        for mode, ids, _ in primitives:
            if mode == GL_TRIANGLES:
                triangles += [tuple(ids[k:k + 3]) for k in range(0, len(ids) - 2, 3)]
            elif mode == GL_TRIANGLE_FAN:
                triangles += [(ids[0], ids[k], ids[k + 1]) for k in range(1, len(ids) - 1)]
            elif mode == GL_TRIANGLE_STRIP:
                triangles += [(ids[k], ids[k + 1], ids[k + 2]) if k % 2 == 0 else (ids[k + 1], ids[k], ids[k + 2])
                              for k in range(len(ids) - 2)]
        return triangles

    @property
    def edge_flags(self) -> list:
        """Per triangle of GL_TRIANGLES sent with edge flags: whether each edge is boundary."""
        flags = []
        for mode, ids, states in self.primitives():
            if mode == GL_TRIANGLES:
                flags += [tuple(states[k:k + 3]) for k in range(0, len(ids) - 2, 3)]
        return flags

    @property
    def loops(self) -> list:
        if self.fan is not None:
            return [self.fan] if self.fan_mode == GL_LINE_LOOP else []
        return [ids for mode, ids, _ in self.primitives() if mode == GL_LINE_LOOP]


def keeps(rule: int, winding: int) -> bool:
    """Whether the winding rule keeps a region of this winding number."""
    return is_winding_inside(rule, winding)


def _area(polygon: np.ndarray) -> float:
    s, t = polygon[:, 0], polygon[:, 1]
    return 0.5 * float((s * np.roll(t, -1) - np.roll(s, -1) * t).sum())


def _quick_path(points: np.ndarray, contour: list, normal, rule: int, boundary_only: bool):
    """libtess's __gl_renderCache: one contour drawn as the fan from its first vertex, if every
    fan triangle turns the same way about the normal (given, or the sum of the fan triangles,
    each turned to agree with the sum so far); None where GLU takes its general path."""
    if len(contour) < 3:
        return Tessellation(fan=[], fan_mode=0)
    p = points[contour] - points[contour[0]]
    given = np.asarray(normal, float)
    norm = given.copy()
    if not norm.any():
        for previous, current in zip(p[1:-1], p[2:]):
            n = np.cross(previous, current)
            norm = norm + n if float(n @ norm) >= 0 else norm - n
    sign = 0
    for previous, current in zip(p[1:-1], p[2:]):
        dot = float(np.cross(previous, current) @ norm)
        if dot > 0:
            if sign < 0:
                return None
            sign = 1
        elif dot < 0:
            if sign > 0:
                return None
            sign = -1
    empty = Tessellation(fan=[], fan_mode=0)
    if sign == 0 or rule == WINDING_ABS_GEQ_TWO or (rule == WINDING_POSITIVE and sign < 0) \
            or (rule == WINDING_NEGATIVE and sign > 0):
        return empty
    order = [contour[0]] + (contour[1:] if sign > 0 else contour[:0:-1])
    mode = GL_LINE_LOOP if boundary_only else GL_TRIANGLE_FAN if len(contour) > 3 else GL_TRIANGLES
    return Tessellation(fan=order, fan_mode=mode)


def tessellate(points, contours: list, normal=(0.0, 0.0, 0.0), rule: int = WINDING_ODD,
               boundary_only: bool = False, edge_flags: bool = False) -> Tessellation:
    """GLU 9's output for ``contours`` (lists of indices into ``points``, (N, 3)).
    ``edge_flags``: the caller has an edge-flag callback (GLU then never takes its quick path)."""
    points = np.asarray(points, float).reshape(-1, 3)
    filled = [list(c) for c in contours if c]
    if len(filled) == 1 and len(filled[0]) <= CACHE_SIZE and not edge_flags:
        quick = _quick_path(points, filled[0], normal, rule, boundary_only)
        if quick is not None:
            return quick
    if sum(len(c) for c in filled) > MAX_VERTICES:
        raise NotTessellated(f"more than {MAX_VERTICES} vertices")
    try:
        stream = general_path(points.tolist(), filled, normal, rule, boundary_only, edge_flags, MAX_COMBINES)
    except TooComplex as reason:
        raise NotTessellated(str(reason)) from None
    return Tessellation(events=stream.events, combines=stream.combines)
