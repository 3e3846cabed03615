"""User clip planes (glClipPlane) as llvmpipe applies them: Mesa's draw module's clip stage
(``draw_pipe_clip.c``), in eye space.

GL keeps a point where plane · eye >= 0 for every enabled plane (the planes are already in
eye coordinates, see ``GLState.glClipPlane``). Mesa clips primitives after they are split
into triangles, one triangle at a time:

* a triangle none of whose vertices is outside a plane passes whole, one with all three
  outside the same plane is dropped; any other is clipped against each plane some vertex is
  outside of, in plane order, by Sutherland–Hodgman: walking the polygon's edges from its
  first vertex, an inside vertex is kept and an edge crossing the plane gets a new vertex,
  interpolated from the vertex nearer the plane (``t`` the share of the way, computed from
  the two distances). The polygon left is emitted as the fan (v[i-1], v[i], v[0]): v[0] last,
  where GL's provoking vertex is; under flat shading v[0] carries the original triangle's
  provoking colour, which is then the colour of every triangle of the fan;
* a line segment keeps the part inside every plane (``t0`` cut from its start, ``t1`` from
  its end; nothing when they meet); under flat shading a new end keeps the segment's
  provoking (second) vertex's colour;
* a point outside a plane is dropped.

A new vertex interpolates everything a vertex carries (clip position, lit colours, the
varyings) linearly in ``t`` in clip space, which is linear in eye space too. Its colour is
so the interpolation of the lit colours, never the lighting of the interpolated position and
normal. Rather than chains of ``t`` (a vertex cut by a second plane interpolates vertices the
first plane made), each new vertex is given as weights over its original triangle's three
vertices (barycentric in clip space): the same interpolation, composed, and what the Blender
side needs to mix the three lit colours (``corner_data``).

Distances are computed in float64 in eye space (Mesa computes them in float32 in clip space,
with the plane taken there through the inverse projection); the two differ by rounding only,
but where an edge grazes a plane the cut's place along it is ill-conditioned: each new vertex
also carries a first-order bound on how far Mesa's float32 distances can move its weights
(``weight_slack``: 2^-22 times the sum of the distances' terms' magnitudes in clip space over
the difference of the two distances, carried through later cuts), which ``reference.import_check``
allows on top of its tolerance.
The view volume's own planes are not applied: Blender's camera clips (and GL's guard band
makes x and y clipping invisible); a primitive reaching outside the view volume is reported
by ``reference.import_check``. The exception is geometry drawn without the depth test: its
depths say drawing order (``draw_order``), so no camera clips it (nor anything else in a frame
that also has depth-tested geometry: the camera's clip range is widened past GL's planes), and
where it reaches beyond GL's near or far plane those two are applied first, as Mesa's clipper
orders them (``planes_in_force``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class ClippedTriangles:
    """Triangles after clipping. Vertex indices below V (the original count) are original
    vertices; index V + i is the new vertex ``i``."""
    triangles: np.ndarray   # (T', 3) vertex indices, GL's winding
    provoking: np.ndarray   # (T',) the original triangle's provoking vertex (an original index)
    origin: np.ndarray      # (T',) index of the original triangle each came from
    clipped: np.ndarray     # (T',) bool: part of a clipped triangle's fan (its third corner is the fan's v[0])
    eye: np.ndarray         # (N, 4) the new vertices' eye positions (homogeneous, w not divided)
    sources: np.ndarray     # (N, 3) the original vertices each new vertex interpolates (its triangle's)
    weights: np.ndarray     # (N, 3) their weights (summing to 1)
    new_provoking: np.ndarray  # (N,) the provoking vertex of each new vertex's original triangle
    weight_slack: np.ndarray   # (N, 3) bound on float32 rounding's move of ``weights`` (see above)

    @property
    def count(self) -> int:
        return len(self.eye)


def depth_range_planes(projection: np.ndarray) -> np.ndarray:
    """(2, 4) GL's near and far planes in eye space: z_clip >= -w_clip and z_clip <= w_clip."""
    projection = np.asarray(projection, dtype=np.float64)
    return np.stack([projection[3] + projection[2], projection[3] - projection[2]])


def mixes_depth_test(primitives) -> bool:
    """Some primitive drawn with the depth test and some without: draw_order then widens the
    camera's clip range past GL's near and far planes, so it clips neither kind there."""
    drawn = {bool(primitive.depth_test) for primitive in primitives if len(primitive.positions)}
    return len(drawn) == 2


def planes_in_force(primitive, eye: np.ndarray, mixed: bool = False) -> np.ndarray | None:
    """(P, 4) the planes the importer clips ``primitive`` (its (V, 4) ``eye`` positions) against:
    its user clip planes, after GL's near and far planes where no camera clips it there (drawn
    without the depth test, or with it in a frame that ``mixes_depth_test``: ``mixed``) and some
    vertex lies beyond one of them; None where there are none."""
    planes = primitive.clip_planes
    if (primitive.depth_test and not mixed) or not reaches_beyond_depth_range(primitive, eye):
        return planes
    depth = depth_range_planes(primitive.projection)
    return depth if planes is None else np.concatenate([depth, np.asarray(planes, dtype=np.float64)])


def goes_through_mesa_clipper(primitive, eye: np.ndarray) -> bool:
    """Some of the (V, 4) ``eye`` positions lies outside an enabled user clip plane or beyond GL's
    near or far plane: Mesa's draw module then sends the whole draw through its pipeline, which
    splits quads as feedback reports them (``triangulate``), not as llvmpipe's own path draws them."""
    planes = primitive.clip_planes
    outside_user_plane = planes is not None and len(eye) > 0 and bool((distances(eye, planes) < 0.0).any())
    return outside_user_plane or reaches_beyond_depth_range(primitive, eye)


def reaches_beyond_depth_range(primitive, eye: np.ndarray) -> bool:
    """Some of the (V, 4) ``eye`` positions lies beyond GL's near or far plane: Mesa's draw module
    then sends the whole draw through its clipping pipeline (z has no guard band)."""
    return len(eye) > 0 and bool((distances(eye, depth_range_planes(primitive.projection)) < 0.0).any())


def distances(eye: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """(V, P) plane · eye for every vertex and plane."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.asarray(eye, dtype=np.float64) @ np.asarray(planes, dtype=np.float64).T


def _finite(value: float) -> bool:
    return value == value and abs(value) != float("inf")


ROUNDING = 2.0 ** -22  # four float32 roundings: a distance's terms, the plane and the position in clip space


def _magnitudes(eye: np.ndarray, planes: np.ndarray, projection: np.ndarray | None) -> np.ndarray:
    """(V, P) the sum of |terms| of each distance as Mesa forms it (in clip space, the plane
    through the inverse projection): the scale of its float32 rounding."""
    eye = np.asarray(eye, dtype=np.float64)
    planes = np.asarray(planes, dtype=np.float64)
    if projection is not None:
        try:
            planes, eye = planes @ np.linalg.inv(projection), eye @ np.asarray(projection, dtype=np.float64).T
        except np.linalg.LinAlgError:
            pass
    with np.errstate(over="ignore", invalid="ignore"):
        return np.abs(eye[:, None, :] * planes[None, :, :]).sum(axis=2)


def clip_triangles(eye: np.ndarray, triangles: np.ndarray, provoking: np.ndarray,
                   planes: np.ndarray, projection: np.ndarray | None = None) -> ClippedTriangles:
    """Clips (T, 3) triangles of (V, 4) eye positions against (P, 4) eye-space planes
    (``projection``: for the rounding bound only)."""
    eye = np.asarray(eye, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    provoking = np.asarray(provoking, dtype=np.int64)
    vertex_count = len(eye)
    d = distances(eye, planes)
    outside = d < 0.0
    if len(triangles):
        corner_outside = outside[triangles]                 # (T, 3, P)
        dropped = corner_outside.all(axis=1).any(axis=1)    # all three outside one plane
        touched = corner_outside.any(axis=1)                # (T, P): planes to clip against
        whole = ~touched.any(axis=1)
    else:
        dropped = whole = np.zeros(0, dtype=bool)
        touched = np.zeros((0, len(planes)), dtype=bool)
    out_triangles: list = []
    out_provoking: list = []
    out_origin: list = []
    out_clipped: list = []
    new_eye: list = []
    new_sources: list = []
    new_weights: list = []
    new_provoking: list = []
    new_slack: list = []
    for index in range(len(triangles)):
        triangle = triangles[index]
        if whole[index]:
            out_triangles.append(triangle)
            out_provoking.append(provoking[index])
            out_origin.append(index)
            out_clipped.append(False)
            continue
        if dropped[index]:
            continue
        # A polygon vertex: (eye position, weights over the triangle's corners, vertex index or
        # None, the weights' rounding slack).
        polygon = [(eye[v], np.eye(3)[k], int(v), np.zeros(3)) for k, v in enumerate(triangle)]
        for plane_index in np.flatnonzero(touched[index]):
            plane = np.asarray(planes[plane_index], dtype=np.float64)
            polygon = _clip_polygon(polygon, plane, lambda position: float(
                _magnitudes(position[None, :], plane[None, :], projection)[0, 0]))
            if polygon is None or len(polygon) < 3:
                polygon = None
                break
        if polygon is None:
            continue
        ids = []
        for position, weights, vertex, slack in polygon:
            if vertex is None:
                vertex = vertex_count + len(new_eye)
                new_eye.append(position)
                new_sources.append(triangle)
                new_weights.append(weights)
                new_provoking.append(provoking[index])
                new_slack.append(slack)
            ids.append(vertex)
        for i in range(2, len(ids)):
            out_triangles.append((ids[i - 1], ids[i], ids[0]))
            out_provoking.append(provoking[index])
            out_origin.append(index)
            out_clipped.append(True)
    return ClippedTriangles(
        triangles=np.asarray(out_triangles, dtype=np.int64).reshape(-1, 3),
        provoking=np.asarray(out_provoking, dtype=np.int64),
        origin=np.asarray(out_origin, dtype=np.int64),
        clipped=np.asarray(out_clipped, dtype=bool),
        eye=np.asarray(new_eye, dtype=np.float64).reshape(-1, 4),
        sources=np.asarray(new_sources, dtype=np.int64).reshape(-1, 3),
        weights=np.asarray(new_weights, dtype=np.float64).reshape(-1, 3),
        new_provoking=np.asarray(new_provoking, dtype=np.int64),
        weight_slack=np.asarray(new_slack, dtype=np.float64).reshape(-1, 3))


def _interpolate(t: float, out, into, t_slack: float):
    """Mesa's interp(): out + t (in - out), for the position and every attribute; ``t_slack``
    bounds the rounding of ``t``, which moves the weights by it times their difference."""
    (out_eye, out_weights, _, out_slack), (in_eye, in_weights, _, in_slack) = out, into
    slack = t_slack * np.abs(in_weights - out_weights) + (1.0 - t) * out_slack + t * in_slack
    return out_eye + t * (in_eye - out_eye), out_weights + t * (in_weights - out_weights), None, slack


def _clip_polygon(polygon: list, plane: np.ndarray, magnitude) -> list | None:
    """One plane's Sutherland–Hodgman pass, as do_clip_tri makes it; None: a NaN or infinite
    distance (Mesa then discards the triangle). ``magnitude(position)``: the scale of a
    distance's float32 rounding."""
    with np.errstate(over="ignore", invalid="ignore"):
        dist = [float(vertex[0] @ plane) for vertex in polygon]
    if not all(_finite(value) for value in dist):
        return None
    result = []
    count = len(polygon)
    for i in range(1, count + 1):
        previous, current = polygon[i - 1], polygon[i % count]
        dp_prev, dp = dist[i - 1], dist[i % count]
        if dp_prev >= 0.0:
            result.append(previous)
            different_sign = dp < 0.0
        else:
            different_sign = not dp < 0.0
        if not different_sign:
            continue
        denominator = dp - dp_prev
        t_slack = ROUNDING * (magnitude(previous[0]) + magnitude(current[0])) / abs(denominator)
        if dp < 0.0:  # going out
            if -dp < dp_prev:
                result.append(_interpolate(dp / denominator, current, previous, t_slack))
            else:
                result.append(_interpolate(-dp_prev / denominator, previous, current, t_slack))
        else:         # coming back in
            if -dp_prev < dp:
                result.append(_interpolate(-dp_prev / denominator, previous, current, t_slack))
            else:
                result.append(_interpolate(dp / denominator, current, previous, t_slack))
    return result


@dataclass
class ClippedSegments:
    """Line segments after clipping: each kept segment's ends as interpolations of its two
    original ends (``start`` = a + t0 (b - a), ``end`` = b + t1 (a - b))."""
    pairs: np.ndarray       # (S', 2) the original (a, b) vertex indices of the kept segments
    t0: np.ndarray          # (S',) cut from the start (0: the start is kept)
    t1: np.ndarray          # (S',) cut from the end
    kept: np.ndarray        # (S,) bool over the original segments
    t0_slack: np.ndarray    # (S',) bounds on float32 rounding's move of t0 and t1 (see clip_triangles)
    t1_slack: np.ndarray


def clip_segments(eye: np.ndarray, pairs: np.ndarray, planes: np.ndarray,
                  projection: np.ndarray | None = None) -> ClippedSegments:
    """Clips (S, 2) segments of (V, 4) eye positions against (P, 4) eye-space planes
    (do_clip_line; ``projection``: for the rounding bound only)."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    d = distances(eye, planes)
    magnitudes = _magnitudes(eye, planes, projection)
    t0 = np.zeros(len(pairs))
    t1 = np.zeros(len(pairs))
    slack = np.zeros((len(pairs), 2))
    kept = np.ones(len(pairs), dtype=bool)
    for index, (a, b) in enumerate(pairs):
        out_a, out_b = d[a] < 0.0, d[b] < 0.0
        if (out_a & out_b).any():
            kept[index] = False
            continue
        for plane in np.flatnonzero(out_a | out_b):
            dp0, dp1 = float(d[a, plane]), float(d[b, plane])
            if not (_finite(dp0) and _finite(dp1)):
                kept[index] = False
                break
            t_slack = ROUNDING * (magnitudes[a, plane] + magnitudes[b, plane]) / abs(dp1 - dp0)
            if dp1 < 0.0 and dp1 / (dp1 - dp0) >= t1[index]:
                t1[index], slack[index, 1] = dp1 / (dp1 - dp0), t_slack
            if dp0 < 0.0 and dp0 / (dp0 - dp1) >= t0[index]:
                t0[index], slack[index, 0] = dp0 / (dp0 - dp1), t_slack
            if t0[index] + t1[index] >= 1.0:
                kept[index] = False
                break
    return ClippedSegments(pairs=pairs[kept], t0=t0[kept], t1=t1[kept], kept=kept,
                           t0_slack=slack[kept, 0], t1_slack=slack[kept, 1])


def points_kept(eye: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """(V,) bool: the points inside every plane (a point is not split: outside one, it is dropped)."""
    return ~(distances(eye, planes) < 0.0).any(axis=1)


def mix(values: np.ndarray, sources: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """(N, k) Σ weights · values[sources]: new vertices' values from their original vertices'."""
    values = np.asarray(values, dtype=np.float64)
    return np.einsum("nj,nj...->n...", weights, values[sources])


def weight_slack_of(values: np.ndarray, sources: np.ndarray, weight_slack: np.ndarray) -> np.ndarray:
    """(V, k) the bound on how far rounding moves each vertex's value: Σ slack_k |value_k − value|
    over its sources (the weights sum to 1, so their moves sum to 0); 0 for original vertices."""
    values = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        spread = np.abs(values[sources] - values[:, None, :])
    return np.einsum("vj,vjk->vk", weight_slack, np.nan_to_num(spread))


def lerp(values: np.ndarray, pairs: np.ndarray, t: np.ndarray) -> np.ndarray:
    """(S, k) values[a] + t (values[b] - values[a]) for (S, 2) index pairs (a, b)."""
    values = np.asarray(values, dtype=np.float64)
    start, end = values[pairs[:, 0]], values[pairs[:, 1]]
    return start + np.asarray(t, dtype=np.float64).reshape((-1,) + (1,) * (values.ndim - 1)) * (end - start)
