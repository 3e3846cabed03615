"""libtess's geometric predicates (``geom.c``), in the same double-precision operations and
order, so that every comparison and every intersection comes out as GLU 9's."""
from __future__ import annotations


def vert_eq(u, v) -> bool:
    return u.s == v.s and u.t == v.t


def vert_leq(u, v) -> bool:
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def trans_leq(u, v) -> bool:
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def edge_goes_left(e) -> bool:
    return vert_leq(e.Sym.Org, e.Org)


def edge_goes_right(e) -> bool:
    return vert_leq(e.Org, e.Sym.Org)


def vert_l1_dist(u, v) -> float:
    return abs(u.s - v.s) + abs(u.t - v.t)


def edge_eval(u, v, w) -> float:
    """The signed distance from the edge uw to v, at v's s (u <= v <= w)."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        if gap_l < gap_r:
            return (v.t - u.t) + (u.t - w.t) * (gap_l / (gap_l + gap_r))
        return (v.t - w.t) + (w.t - u.t) * (gap_r / (gap_l + gap_r))
    return 0.0


def edge_sign(u, v, w) -> float:
    """A number of edge_eval's sign, cheaper."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        return (v.t - w.t) * gap_l + (v.t - u.t) * gap_r
    return 0.0


def trans_eval(u, v, w) -> float:
    gap_l = v.t - u.t
    gap_r = w.t - v.t
    if gap_l + gap_r > 0:
        if gap_l < gap_r:
            return (v.s - u.s) + (u.s - w.s) * (gap_l / (gap_l + gap_r))
        return (v.s - w.s) + (w.s - u.s) * (gap_r / (gap_l + gap_r))
    return 0.0


def trans_sign(u, v, w) -> float:
    gap_l = v.t - u.t
    gap_r = w.t - v.t
    if gap_l + gap_r > 0:
        return (v.s - w.s) * gap_l + (v.s - u.s) * gap_r
    return 0.0


def _interpolate(a: float, x: float, b: float, y: float) -> float:
    a = 0.0 if a < 0 else a
    b = 0.0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def edge_intersect(o1, d1, o2, d2, v) -> None:
    """Sets v.s, v.t to the crossing of the edges o1-d1 and o2-d2, as libtess computes it."""
    if not vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not vert_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not vert_leq(o2, d1):
        v.s = (o2.s + d1.s) / 2
    elif vert_leq(d1, d2):
        z1 = edge_eval(o1, o2, d1)
        z2 = edge_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d1.s)
    else:
        z1 = edge_sign(o1, o2, d1)
        z2 = -edge_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d2.s)

    if not trans_leq(o1, d1):
        o1, d1 = d1, o1
    if not trans_leq(o2, d2):
        o2, d2 = d2, o2
    if not trans_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not trans_leq(o2, d1):
        v.t = (o2.t + d1.t) / 2
    elif trans_leq(d1, d2):
        z1 = trans_eval(o1, o2, d1)
        z2 = trans_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d1.t)
    else:
        z1 = trans_sign(o1, o2, d1)
        z2 = -trans_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d2.t)
