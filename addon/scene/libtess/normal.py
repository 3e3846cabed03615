"""libtess's ``normal.c``: the polygon's normal (given, or from extreme vertices in the mesh's
vertex order), the projection onto the plane across its longest axis, and, for a computed
normal, the flip that makes the contours' total area not negative."""
from __future__ import annotations


def _long_axis(v) -> int:
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(mesh) -> list:
    vertices = list(mesh.vertices())
    max_val, min_val = [-2e150] * 3, [2e150] * 3
    max_vert, min_vert = [None] * 3, [None] * 3
    for v in vertices:
        for i in range(3):
            c = v.coords[i]
            if c < min_val[i]:
                min_val[i], min_vert[i] = c, v
            if c > max_val[i]:
                max_val[i], max_vert[i] = c, v
    i = 0
    if max_val[1] - min_val[1] > max_val[0] - min_val[0]:
        i = 1
    if max_val[2] - min_val[2] > max_val[i] - min_val[i]:
        i = 2
    if min_val[i] >= max_val[i]:
        return [0.0, 0.0, 1.0]
    max_len2 = 0.0
    v1, v2 = min_vert[i].coords, max_vert[i].coords
    d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]]
    norm = [0.0, 0.0, 0.0]
    for v in vertices:
        c = v.coords
        d2 = [c[0] - v2[0], c[1] - v2[1], c[2] - v2[2]]
        n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]]
        length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if length2 > max_len2:
            max_len2, norm = length2, n
    if max_len2 <= 0:
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _check_orientation(mesh) -> None:
    area = 0.0
    f = mesh.fHead.next
    while f is not mesh.fHead:
        e = f.anEdge
        if e.winding > 0:
            while True:
                area += (e.Org.s - e.Dst.s) * (e.Org.t + e.Dst.t)
                e = e.Lnext
                if e is f.anEdge:
                    break
        f = f.next
    if area < 0:
        for v in mesh.vertices():
            v.t = -v.t


def project_polygon(mesh, normal) -> None:
    norm = [float(x) for x in normal]
    computed = norm[0] == 0 and norm[1] == 0 and norm[2] == 0
    if computed:
        norm = _compute_normal(mesh)
    i = _long_axis(norm)
    s_unit, t_unit = [0.0] * 3, [0.0] * 3
    s_unit[(i + 1) % 3] = 1.0
    s_unit[(i + 2) % 3] = 0.0
    t_unit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    t_unit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    for v in mesh.vertices():
        c = v.coords
        v.s = c[0] * s_unit[0] + c[1] * s_unit[1] + c[2] * s_unit[2]
        v.t = c[0] * t_unit[0] + c[1] * t_unit[1] + c[2] * t_unit[2]
    if computed:
        _check_orientation(mesh)
