"""A port of SGI's libtess as Mesa's GLU 9 ships it (the general path of gluTessEndPolygon):
the contours made a half-edge mesh, projected, swept into monotone regions marked by the
winding rule, those triangulated and sent as fans, strips and triangles (or their boundary
as loops). ``general_path`` returns GLU's callback stream and its combine calls; every
tie and rounding is GLU's, so the stream is GLU's, checked by tests/test_libtess_stream.py
against the machine's libGLU."""
from __future__ import annotations

from dataclasses import dataclass, field

from . import mesh as m
from .monotone import keep_only_boundary, tessellate_interior
from .normal import project_polygon
from .render import render_boundary, render_mesh
from .sweep import Sweep


class TooComplex(ValueError):
    """More vertices made than the caller allows (a pure-Python sweep of n² crossings is slow)."""


@dataclass
class Combine:
    """One GLU_TESS_COMBINE call; its output becomes the vertex data ``result``."""
    coords: tuple
    sources: list          # 4 vertex data (ids), None where GLU passes NULL
    weights: list          # 4 float32 weights (as doubles)
    needed: bool           # a crossing (GLU needs the data) rather than coincident vertices
    result: int = 0


@dataclass
class Stream:
    events: list = field(default_factory=list)      # ("begin", mode) ("vertex", id) ("edge_flag", 0/1) ("end",)
    combines: list = field(default_factory=list)


def _build_mesh(points, contours: list) -> m.Mesh:
    mesh = m.Mesh()
    for contour in contours:
        last = None
        for index in contour:
            if last is None:
                e = m.make_edge(mesh)
                m.splice(e, e.Sym)
            else:
                m.split_edge(last)
                e = last.Lnext
            e.Org.data = index
            e.Org.coords = tuple(float(c) for c in points[index])
            e.winding = 1
            e.Sym.winding = -1
            last = e
    return mesh


def general_path(points, contours: list, normal, rule: int, boundary_only: bool, flag_boundary: bool,
                 max_combines: int | None = None) -> Stream:
    """GLU 9's output for the contours (lists of indices into ``points``; a combined vertex's
    id is ``len(points)`` + its combine's number). ``TooComplex`` past ``max_combines``."""
    stream = Stream()
    first_new = len(points)

    def combine(coords, data, weights, needed):
        if max_combines is not None and len(stream.combines) >= max_combines:
            raise TooComplex(f"more than {max_combines} crossings and merged vertices")
        record = Combine(coords, list(data), list(weights), needed, first_new + len(stream.combines))
        stream.combines.append(record)
        return record.result

    mesh = _build_mesh(points, [c for c in contours if c])
    project_polygon(mesh, normal)
    Sweep(mesh, rule, combine).compute_interior()
    if boundary_only:
        keep_only_boundary(mesh)
        stream.events = render_boundary(mesh)
    else:
        tessellate_interior(mesh)
        stream.events = render_mesh(mesh, flag_boundary)
    return stream
