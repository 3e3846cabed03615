"""GLU's polygon tessellation for contours that neither cross nor touch: which regions the
winding rule keeps, their triangles, their boundary loops (bpy-free; the GLU library's
``glu_tessellator`` calls it and feeds the result to the script's callbacks).

As GLU 9 (SGI's libtess, ``normal.c``) does, the contours are projected on the plane of
the two coordinates other than the normal's longest axis: with a normal given
(gluTessNormal) its sign orients that plane; without one, the normal is libtess's (from
extreme vertices) and the plane is then turned so that the contours' total signed area is
not negative. A contour counter-clockwise there adds +1 to the
winding number of the points it encloses; the rule (ODD, NONZERO, POSITIVE, NEGATIVE,
ABS_GEQ_TWO) keeps the regions of the winding numbers it names. Kept regions are output as
triangles counter-clockwise in that plane (GLU's orientation), each with edge flags that
mark the edges on the boundary between kept and dropped regions; with BOUNDARY_ONLY, those
boundaries are output as loops, counter-clockwise around kept regions.

One contour of at most 100 vertices whose fan from its first vertex turns one way (a convex
polygon, say) is drawn as GLU 9 draws it, by libtess's quick path: that fan, in GLU's vertex
order (``Tessellation.fan``). Otherwise the triangulation (faces found, holes bridged, ears
clipped) is not GLU 9's sweep: the triangles cover the same regions with the same vertices
but may split them along other diagonals.

Contours that cross are split at their crossings (``Tessellation.crossings``: the new
vertices, with what GLU's combine callback is given for them), coincident vertices made one
(``merges``), edges split where a vertex lies on them; the faces of that arrangement are kept
by the winding number of the contours around them. ``NotTessellated`` is input the importer
does not model (too many edges, a face it cannot triangulate).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO = (
    100130, 100131, 100132, 100133, 100134)
GL_TRIANGLES, GL_TRIANGLE_FAN, GL_LINE_LOOP = 0x0004, 0x0006, 0x0002
CACHE_SIZE = 100             # libtess's TESS_MAX_CACHE: vertices kept for the quick path
MAX_EDGES = 2000             # pairs of edges are tested (after a bounding-box filter)
WORK_LIMIT = 200_000         # the (vectorised) tests one polygon may cost before it is refused


class NotTessellated(ValueError):
    """Input whose tessellation the importer does not model (the text says why)."""


@dataclass
class Tessellation:
    triangles: list          # [(a, b, c)] vertex indices, counter-clockwise in the projection plane
    edge_flags: list         # [(ab, bc, ca)]: True where the edge borders a dropped region
    loops: list              # BOUNDARY_ONLY: [[indices]], counter-clockwise around kept regions
    # where contours cross: (coords, the 4 vertices of the two edges, their 4 weights), in the
    # order the new vertices are numbered after the given ones (GLU's combine callback's input)
    crossings: list = field(default_factory=list)
    # GLU's quick path (one contour of few vertices whose fan from its first vertex turns one
    # way): the vertices of the one primitive GLU emits, in its order, and that primitive's mode
    fan: list | None = None
    fan_mode: int = 0
    merges: list = field(default_factory=list)     # [(dropped, kept)]: coincident vertices made one


def keeps(rule: int, winding: int) -> bool:
    """Whether the winding rule keeps a region of this winding number."""
    if rule == WINDING_ODD:
        return winding % 2 == 1
    if rule == WINDING_NONZERO:
        return winding != 0
    if rule == WINDING_POSITIVE:
        return winding > 0
    if rule == WINDING_NEGATIVE:
        return winding < 0
    return abs(winding) >= 2


def project(points: np.ndarray, normal, contours: list) -> np.ndarray:
    """(s, t) of each point on GLU's projection plane (see the module's text)."""
    normal = np.asarray(normal, float)
    given = bool(normal.any())
    if not given:
        normal = _glu_normal(points[[i for contour in contours for i in contour]])
    axis = 0
    if abs(normal[1]) > abs(normal[axis]):
        axis = 1
    if abs(normal[2]) > abs(normal[axis]):
        axis = 2
    plane = np.stack([points[:, (axis + 1) % 3], points[:, (axis + 2) % 3] * (1.0 if normal[axis] > 0 else -1.0)],
                     axis=1)
    if not given and sum(_area(plane[c]) for c in contours) < 0:
        plane[:, 1] = -plane[:, 1]
    return plane


def _glu_normal(points: np.ndarray) -> np.ndarray:
    """libtess's ComputeNormal: from the two vertices farthest apart along the axis of widest
    extent (the first of each, in input order) and the vertex that makes the largest triangle
    with them; its sign decides the plane's orientation where the contours' areas cancel."""
    lowest, highest = points.argmin(axis=0), points.argmax(axis=0)
    extent = points.max(axis=0) - points.min(axis=0)
    axis = 0
    if extent[1] > extent[axis]:
        axis = 1
    if extent[2] > extent[axis]:
        axis = 2
    if extent[axis] <= 0:
        return np.array([0.0, 0.0, 1.0])
    v1, v2 = points[lowest[axis]], points[highest[axis]]
    d1 = v1 - v2
    best, normal = 0.0, None
    for point in points:
        d2 = point - v2
        candidate = np.array([d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                              d1[0] * d2[1] - d1[1] * d2[0]])
        length = float(candidate @ candidate)
        if length > best:
            best, normal = length, candidate
    if normal is None:                       # collinear: any normal across the line
        normal = np.zeros(3)
        normal[int(np.argmax(np.abs(d1)))] = 1.0
    return normal


def _area(polygon: np.ndarray) -> float:
    s, t = polygon[:, 0], polygon[:, 1]
    return 0.5 * float((s * np.roll(t, -1) - np.roll(s, -1) * t).sum())


def _cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _inside(point, polygon: np.ndarray) -> bool:
    """Even-odd point in polygon (the point is never on its boundary here)."""
    s, t = point
    inside = False
    count = len(polygon)
    for k in range(count):
        (s1, t1), (s2, t2) = polygon[k], polygon[(k + 1) % count]
        if (t1 > t) != (t2 > t) and s < s1 + (t - t1) * (s2 - s1) / (t2 - t1):
            inside = not inside
    return inside


def _events(plane: np.ndarray, contours: list):
    """Where GLU's sweep changes the contours: coincident vertices ({dropped: kept}, the first
    in input order kept), proper crossings [(edge, edge, point)], and vertices lying inside
    another edge ({edge: [vertex]}, touching or overlapping edges); edges as (contour, k)."""
    first: dict = {}
    merged: dict = {}
    for contour in contours:
        for index in contour:
            key = (float(plane[index, 0]), float(plane[index, 1]))
            if key in first and first[key] != index:
                merged[index] = first[key]
            first.setdefault(key, index)
    edges = [(c, k) for c, contour in enumerate(contours) for k in range(len(contour))]
    if len(edges) > MAX_EDGES:
        raise NotTessellated(f"more than {MAX_EDGES} edges")
    ends = [(contours[c][k], contours[c][(k + 1) % len(contours[c])]) for c, k in edges]
    low = np.array([np.minimum(plane[a], plane[b]) for a, b in ends])
    high = np.array([np.maximum(plane[a], plane[b]) for a, b in ends])
    overlapping = np.triu((low[:, None, :] <= high[None, :, :]).all(axis=2)
                          & (low[None, :, :] <= high[:, None, :]).all(axis=2), k=1)
    crossings, touches = [], {}
    for i, j in zip(*np.nonzero(overlapping)):
        (a, b), (c, d) = ends[int(i)], ends[int(j)]
        p1, p2, q1, q2 = plane[a], plane[b], plane[c], plane[d]
        d1, d2, d3, d4 = _cross(q1, q2, p1), _cross(q1, q2, p2), _cross(p1, p2, q1), _cross(p1, p2, q2)
        if d1 * d2 < 0 and d3 * d4 < 0:
            crossings.append((edges[int(i)], edges[int(j)], p1 + (p2 - p1) * (d1 / (d1 - d2))))
            continue
        for vertex, side, (e1, e2), edge in ((a, d1, (q1, q2), edges[int(j)]), (b, d2, (q1, q2), edges[int(j)]),
                                             (c, d3, (p1, p2), edges[int(i)]), (d, d4, (p1, p2), edges[int(i)])):
            if side == 0 and _strictly_between(plane[vertex], e1, e2):
                touches.setdefault(edge, []).append(vertex)
    return merged, crossings, touches


def _strictly_between(point, a, b) -> bool:
    """A point on the line through a and b lies strictly between them."""
    if (point == a).all() or (point == b).all():
        return False
    return bool(min(a[0], b[0]) <= point[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= point[1] <= max(a[1], b[1]))


def _quick_path(points: np.ndarray, contour: list, normal, rule: int, boundary_only: bool):
    """libtess's __gl_renderCache: one contour drawn as the fan from its first vertex, if every
    fan triangle turns the same way about the normal (given, or the sum of the fan triangles,
    each turned to agree with the sum so far); None where GLU takes its general path."""
    if len(contour) < 3:
        return Tessellation([], [], [], fan=[], fan_mode=0)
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
    empty = Tessellation([], [], [], fan=[], fan_mode=0)
    if sign == 0 or rule == WINDING_ABS_GEQ_TWO or (rule == WINDING_POSITIVE and sign < 0) \
            or (rule == WINDING_NEGATIVE and sign > 0):
        return empty
    order = [contour[0]] + (contour[1:] if sign > 0 else contour[:0:-1])
    mode = GL_LINE_LOOP if boundary_only else GL_TRIANGLE_FAN if len(contour) > 3 else GL_TRIANGLES
    return Tessellation([], [], [], fan=order, fan_mode=mode)


def tessellate(points, contours: list, normal=(0.0, 0.0, 0.0), rule: int = WINDING_ODD,
               boundary_only: bool = False, edge_flags: bool = False) -> Tessellation:
    """The kept regions of ``contours`` (lists of indices into ``points``, (N, 3)).
    ``edge_flags``: the caller wants them (GLU then never takes its quick path)."""
    points = np.asarray(points, float)
    _work[0] = 0
    filled = [list(c) for c in contours if c]
    if len(filled) == 1 and len(filled[0]) <= CACHE_SIZE and not edge_flags:
        quick = _quick_path(points, filled[0], normal, rule, boundary_only)
        if quick is not None:
            return quick
    contours = [list(c) for c in contours if len(c) >= 3]
    result = Tessellation([], [], [])
    if not contours:
        return result
    plane = project(points, normal, contours)
    merged, crossings, touches = _events(plane, contours)
    if merged or crossings or touches:
        return _tessellate_crossing(points, plane, contours, (merged, crossings, touches), rule, boundary_only)
    areas = [_area(plane[c]) for c in contours]
    if any(a == 0 for a in areas):
        raise NotTessellated("a contour has no area (GLU drops such degenerate faces through its mesh)")
    parents = []
    for c, contour in enumerate(contours):
        holders = [d for d in range(len(contours)) if d != c and abs(areas[d]) > abs(areas[c])
                   and _inside(plane[contour[0]], plane[contours[d]])]
        parents.append(min(holders, key=lambda d: abs(areas[d])) if holders else None)
    winding: dict = {}

    def winding_of(c):                 # just inside contour c (walked up, not recursed: nests run deep)
        chain = []
        while c is not None and c not in winding:
            chain.append(c)
            c = parents[c]
        outer = 0 if c is None else winding[c]
        for d in reversed(chain):
            outer = winding[d] = outer + (1 if areas[d] > 0 else -1)
        return outer if not chain else winding[chain[0]]

    for c in range(len(contours)):
        inner = keeps(rule, winding_of(c))
        outer = keeps(rule, 0 if parents[c] is None else winding_of(parents[c]))
        if boundary_only:
            if inner != outer:
                loop = contours[c] if (areas[c] > 0) == inner else contours[c][::-1]
                result.loops.append(list(loop))
            continue
        if not inner:
            continue
        children = [d for d in range(len(contours)) if parents[d] == c]
        outline = contours[c] if areas[c] > 0 else contours[c][::-1]
        holes = [contours[d] if areas[d] < 0 else contours[d][::-1] for d in children]
        boundary = set()
        if not outer:
            boundary |= {(a, b) for a, b in zip(outline, outline[1:] + outline[:1])}
        for d, hole in zip(children, holes):
            if not keeps(rule, winding_of(d)):
                boundary |= {(a, b) for a, b in zip(hole, hole[1:] + hole[:1])}
        for triangle in _triangulate(plane, outline, holes):
            result.triangles.append(triangle)
            a, b, c3 = triangle
            result.edge_flags.append(((a, b) in boundary, (b, c3) in boundary, (c3, a) in boundary))
    return result


def _winding(point, plane: np.ndarray, contours: list) -> int:
    """The winding number of the contours around a point on none of them."""
    s, t = point
    total = 0
    for contour in contours:
        ring = plane[contour]
        for k in range(len(ring)):
            (s1, t1), (s2, t2) = ring[k], ring[(k + 1) % len(ring)]
            if t1 <= t < t2 and _cross((s1, t1), (s2, t2), (s, t)) > 0:
                total += 1
            elif t2 <= t < t1 and _cross((s1, t1), (s2, t2), (s, t)) < 0:
                total -= 1
    return total


def _tessellate_crossing(points, plane, contours: list, events: tuple, rule: int,
                         boundary_only: bool = False) -> Tessellation:
    """Contours that cross, touch or share vertices: coincident vertices made one (the first
    kept), the edges split at the crossings (new vertices numbered after the given ones, with
    GLU's weights) and at the vertices lying on them, overlapping pieces made one; the faces
    of that arrangement, each kept by the winding number of the contours around it and
    triangulated with its holes."""
    merged, crossings, touches = events
    result = Tessellation([], [], [])
    result.merges = sorted(merged.items(), key=lambda pair: pair[0])
    count = len(points)

    def kept(index):
        return merged.get(index, index)

    splits: dict = {}
    for (c, k), vertices in touches.items():
        a = contours[c][k]
        for vertex in vertices:
            splits.setdefault((c, k), []).append((float(np.abs(plane[vertex] - plane[a]).sum()), kept(vertex)))
    new_plane = []
    for number, ((ci, ki), (cj, kj), point) in enumerate(crossings):
        index = count + number
        sources, weights = [], []
        for c, k in ((ci, ki), (cj, kj)):
            a, b = contours[c][k], contours[c][(k + 1) % len(contours[c])]
            to_a, to_b = np.abs(plane[a] - point).sum(), np.abs(plane[b] - point).sum()    # GLU's L1 distances
            sources += [kept(a), kept(b)]
            weights += [0.5 * to_b / (to_a + to_b), 0.5 * to_a / (to_a + to_b)]
            along = float(np.abs(point - plane[a]).sum())
            splits.setdefault((c, k), []).append((along, index))
        weights32 = [float(np.float32(w)) for w in weights]
        coords = sum(w * np.asarray(points[v], float) for w, v in zip(weights32, sources))
        result.crossings.append((tuple(float(x) for x in coords), sources, weights32))
        new_plane.append(point)
    plane = np.concatenate([plane, np.asarray(new_plane).reshape(-1, 2)])
    pieces = set()
    for c, contour in enumerate(contours):
        for k in range(len(contour)):
            chain = ([kept(contour[k])] + [v for _, v in sorted(splits.get((c, k), []))]
                     + [kept(contour[(k + 1) % len(contour)])])
            pieces |= {(u, v) for u, v in zip(chain, chain[1:]) if u != v}
    pieces |= {(v, u) for u, v in pieces}
    half_edges = sorted(pieces)
    outgoing: dict = {}
    for u, v in half_edges:
        outgoing.setdefault(u, []).append(v)
    for u, targets in outgoing.items():
        targets.sort(key=lambda v: np.arctan2(*(plane[v] - plane[u])[::-1]))
    cycle_of: dict = {}
    cycles = []
    for start in half_edges:
        if start in cycle_of:
            continue
        cycle, edge = [], start
        while edge not in cycle_of:
            cycle_of[edge] = len(cycles)
            cycle.append(edge[0])
            u, v = edge
            around = outgoing[v]
            edge = (v, around[(around.index(u) - 1) % len(around)])     # the face on the left
        cycles.append(cycle)
    areas = [_area(plane[c]) for c in cycles]
    scale = float(np.abs(plane).max()) or 1.0

    def beside(cycle):          # a point just left of the cycle's first edge
        a, b = plane[cycle[0]], plane[cycle[1]]
        direction = (b - a) / np.linalg.norm(b - a)
        return (a + b) / 2 + np.array([-direction[1], direction[0]]) * scale * 1e-9

    bounded = [k for k in range(len(cycles)) if areas[k] > 0]
    face_of = {}
    for k in range(len(cycles)):
        if areas[k] > 0:
            face_of[k] = k
        else:
            point = beside(cycles[k])
            holders = [b for b in bounded if _inside(point, plane[cycles[b]])]
            face_of[k] = min(holders, key=lambda b: areas[b]) if holders else None
    kept = {k: keeps(rule, _winding(beside(cycles[k]), plane, contours)) for k in bounded}

    def left_kept(edge) -> bool:
        return kept.get(face_of[cycle_of[edge]], False)

    if boundary_only:
        result.loops = _boundary_loops([e for e in half_edges if left_kept(e) and not left_kept(e[::-1])],
                                       outgoing, left_kept)
        return result
    for k in bounded:
        if not kept[k]:
            continue
        holes = [cycles[h] for h in range(len(cycles)) if areas[h] <= 0 and face_of[h] == k]
        for triangle in _triangulate(plane, cycles[k], holes):
            a, b, c3 = triangle
            result.triangles.append(triangle)
            result.edge_flags.append(tuple((x, y) in cycle_of and not left_kept((y, x))
                                           for x, y in ((a, b), (b, c3), (c3, a))))
    return result


def _boundary_loops(boundary: list, outgoing: dict, left_kept) -> list:
    """The kept region's boundary as loops with the region on their left: from each boundary
    edge on, at its end turn clockwise from the way back, through the kept region, to the
    first edge with a dropped region on its right: the next boundary edge."""
    remaining = set(boundary)
    loops = []
    for start in boundary:
        if start not in remaining:
            continue
        loop, edge = [], start
        while edge in remaining:
            remaining.discard(edge)
            loop.append(edge[0])
            u, v = edge
            around = outgoing[v]
            k = around.index(u)
            for step in range(1, len(around) + 1):
                candidate = (v, around[(k - step) % len(around)])
                if not left_kept(candidate[::-1]):
                    edge = candidate
                    break
        loops.append(loop)
    return loops


_work = [0]


def _spend(units: int) -> None:
    """Counts the work of triangulating one polygon; too much is refused, not waited for."""
    _work[0] += units
    if _work[0] > WORK_LIMIT:
        raise NotTessellated("it is too complex for the importer's triangulation")


def _triangulate(plane: np.ndarray, outline: list, holes: list) -> list:
    """Triangles of a counter-clockwise outline with clockwise holes: holes bridged, ears clipped."""
    polygon = list(outline)
    for hole in sorted(holes, key=lambda h: -max(plane[i, 0] for i in h)):
        polygon = _bridge(plane, polygon, hole, [h for h in holes if h is not hole])
    return _clip_ears(plane, polygon)


def _bridge(plane, polygon: list, hole: list, others: list) -> list:
    """The polygon with ``hole`` joined in by the shortest segment that crosses nothing."""
    edges = [(polygon[k], polygon[(k + 1) % len(polygon)]) for k in range(len(polygon))]
    for other in [hole, *others]:
        edges += [(other[k], other[(k + 1) % len(other)]) for k in range(len(other))]
    ends = np.asarray(edges)
    starts, stops = plane[ends[:, 0]], plane[ends[:, 1]]
    distances = ((plane[hole][:, None, :] - plane[polygon][None, :, :]) ** 2).sum(axis=2)
    _spend(distances.size // 64)
    for flat in np.argsort(distances, axis=None, kind="stable"):
        hi, pi = divmod(int(flat), len(polygon))
        _spend(1 + len(edges) // 64)
        h, p = hole[hi], polygon[pi]
        others_only = (ends != h).all(axis=1) & (ends != p).all(axis=1)
        if (_meets(plane[h], plane[p], starts, stops) & others_only).any():
            continue
        middle = (plane[h] + plane[p]) / 2
        if _inside(middle, plane[hole]) or any(_inside(middle, plane[o]) for o in others) \
                or not _inside(middle, plane[polygon]):
            continue
        loop = hole[hi:] + hole[:hi]
        return polygon[:pi + 1] + loop + [h] + polygon[pi:]
    raise NotTessellated("a hole could not be joined to its outline")


def _meets(p1, p2, starts: np.ndarray, stops: np.ndarray) -> np.ndarray:
    """Whether the closed segment p1 p2 shares a point with each of the segments starts-stops."""
    def cross(o, a, b):
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])

    def on(a, b, c):
        return ((np.minimum(a[..., 0], b[..., 0]) <= c[..., 0]) & (c[..., 0] <= np.maximum(a[..., 0], b[..., 0]))
                & (np.minimum(a[..., 1], b[..., 1]) <= c[..., 1]) & (c[..., 1] <= np.maximum(a[..., 1], b[..., 1])))
    p1, p2 = np.broadcast_to(p1, starts.shape), np.broadcast_to(p2, starts.shape)
    d1, d2 = cross(starts, stops, p1), cross(starts, stops, p2)
    d3, d4 = cross(p1, p2, starts), cross(p1, p2, stops)
    proper = (d1 * d2 < 0) & (d3 * d4 < 0)
    return (proper | ((d1 == 0) & on(starts, stops, p1)) | ((d2 == 0) & on(starts, stops, p2))
            | ((d3 == 0) & on(p1, p2, starts)) | ((d4 == 0) & on(p1, p2, stops)))


def _clip_ears(plane, polygon: list) -> list:
    triangles = []
    ring = list(polygon)
    guard = 0
    while len(ring) > 3:
        guard += 1
        if guard > 4 * len(polygon) ** 2:
            raise NotTessellated("the outline could not be triangulated")
        count = len(ring)
        for k in range(count):
            a, b, c = ring[k - 1], ring[k], ring[(k + 1) % count]
            pa, pb, pc = plane[a], plane[b], plane[c]
            if _cross(pa, pb, pc) <= 0:
                continue
            _spend(1 + len(ring) // 64)       # one vectorised test
            if _any_inside(plane[ring], pa, pb, pc):
                continue
            triangles.append((a, b, c))
            del ring[k]
            break
        else:
            raise NotTessellated("the outline could not be triangulated")
    if len(ring) == 3 and _cross(*(plane[v] for v in ring)) > 0:
        triangles.append(tuple(ring))
    return triangles


def _any_inside(points: np.ndarray, a, b, c) -> bool:
    """Whether a point other than the corners lies in the triangle or on its sides."""
    def side(o, d):
        return (d[0] - o[0]) * (points[:, 1] - o[1]) - (d[1] - o[1]) * (points[:, 0] - o[0])
    inside = (side(a, b) >= 0) & (side(b, c) >= 0) & (side(c, a) >= 0)
    corner = ((points == a).all(axis=1) | (points == b).all(axis=1) | (points == c).all(axis=1))
    return bool((inside & ~corner).any())
