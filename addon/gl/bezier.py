"""Bézier curves and patches evaluated as Mesa's evaluators evaluate them, in float32.

Mesa (``src/mesa/math/m_eval.c``) evaluates a map's point by a Horner scheme and, where
GL_AUTO_NORMAL needs the partial derivatives, by de Casteljau steps; the two schemes
round differently, so each is followed operation by operation: every product and sum
is one float32 operation, in C's order (``s * a + b * t * c`` is ``(s*a) + ((b*t)*c)``).
The functions take many parameter values at once (numpy float32 arrays, one sample per
element): the arithmetic per sample is the C code's.

Control points are float32 arrays shaped as Mesa stores them: a curve ``(order, dim)``,
a patch ``(uorder, vorder, dim)`` (u outermost). Results are ``(samples, dim)``.
"""
from __future__ import annotations

from collections import defaultdict

import numpy as np

F32 = np.float32
MAX_EVAL_ORDER = 30          # Mesa's MAX_EVAL_ORDER (GL_MAX_EVAL_ORDER)
_INVERSE = [F32(0)] + [F32(1) / F32(i) for i in range(1, MAX_EVAL_ORDER)]   # Mesa's inv_tab


def _quiet() -> np.errstate:
    """Overflow to ±inf is a result in Mesa's float maths, not a fault."""
    return np.errstate(over="ignore", invalid="ignore")


def horner_curve(points, t: np.ndarray) -> np.ndarray:
    """``_math_horner_bezier_curve``: points[i] broadcast against (samples, dim)."""
    order = len(points)
    t = t.astype(F32)[:, None]
    if order < 2:
        return np.broadcast_to(np.asarray(points[0], F32), (t.shape[0], np.shape(points[0])[-1])).copy()
    with _quiet():
        coefficient = F32(order - 1)
        s = F32(1) - t
        out = s * points[0] + (coefficient * t) * points[1]
        power = t * t
        for i in range(2, order):
            coefficient = coefficient * F32(order - i)
            coefficient = coefficient * _INVERSE[i]
            out = s * out + (coefficient * power) * points[i]
            power = power * t
    return out.astype(F32)


def horner_patch(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``_math_horner_bezier_surf``: a curve in one direction through curves in the other
    (Mesa reduces along the direction of higher order last)."""
    uorder, vorder = net.shape[0], net.shape[1]
    if vorder > uorder:
        if uorder < 2:
            return horner_curve(list(net[0]), v)
        polygon = [horner_curve(list(net[:, j]), u) for j in range(vorder)]
        return horner_curve(polygon, v)
    if vorder > 1:
        polygon = [horner_curve(list(net[i]), v) for i in range(uorder)]
        return horner_curve(polygon, u)
    return horner_curve(list(net[:, 0]), u)


def de_casteljau_patch(net: np.ndarray, u: np.ndarray, v: np.ndarray):
    """``_math_de_casteljau_surf``: (point, du, dv), each (samples, dim); the derivative
    directions are not scaled (Mesa only needs their cross product's direction).
    Needs both orders >= 2 (Mesa reads past the control points otherwise)."""
    uorder, vorder, dim = net.shape
    u = u.astype(F32)
    v = v.astype(F32)
    samples = u.shape[0]
    out, du, dv = (np.empty((samples, dim), F32) for _ in range(3))
    with _quiet():
        us, vs = F32(1) - u, F32(1) - v
        for k in range(dim):
            point, d_u, d_v = _component(net[:, :, k], u, v, us, vs, uorder, vorder)
            out[:, k], du[:, k], dv[:, k] = point, d_u, d_v
    return out, du, dv


def _component(cn: np.ndarray, u, v, us, vs, uorder: int, vorder: int):
    """One component of de Casteljau's point and derivatives, Mesa's branches in turn.
    ``cn[i, j]`` is a float32 scalar; ``d`` is Mesa's scratch net DCN(i, j)."""
    minorder = min(uorder, vorder)
    # Mesa's last step also runs over rows (columns) its net no longer holds and reads scratch
    # memory there; those values never reach the result, so any value serves (zero here).
    d: dict = defaultdict(lambda: np.zeros_like(u))
    if minorder < 3:
        if uorder == vorder:
            d_u = vs * (cn[1, 0] - cn[0, 0]) + v * (cn[1, 1] - cn[0, 1])
            d_v = us * (cn[0, 1] - cn[0, 0]) + u * (cn[1, 1] - cn[1, 0])
            point = us * (vs * cn[0, 0] + v * cn[0, 1]) + u * (vs * cn[1, 0] + v * cn[1, 1])
            return point, d_u, d_v
        if minorder == uorder:
            d[1, 0] = cn[1, 0] - cn[0, 0]
            d[0, 0] = us * cn[0, 0] + u * cn[1, 0]
            for j in range(vorder - 1):
                d[1, j + 1] = cn[1, j + 1] - cn[0, j + 1]
                d[1, j] = vs * d[1, j] + v * d[1, j + 1]
                d[0, j + 1] = us * cn[0, j + 1] + u * cn[1, j + 1]
                d[0, j] = vs * d[0, j] + v * d[0, j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    d[1, j] = vs * d[1, j] + v * d[1, j + 1]
                    d[0, j] = vs * d[0, j] + v * d[0, j + 1]
            return vs * d[0, 0] + v * d[0, 1], vs * d[1, 0] + v * d[1, 1], d[0, 1] - d[0, 0]
        d[0, 1] = cn[0, 1] - cn[0, 0]
        d[0, 0] = vs * cn[0, 0] + v * cn[0, 1]
        for i in range(uorder - 1):
            d[i + 1, 1] = cn[i + 1, 1] - cn[i + 1, 0]
            d[i, 1] = us * d[i, 1] + u * d[i + 1, 1]
            d[i + 1, 0] = vs * cn[i + 1, 0] + v * cn[i + 1, 1]
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                d[i, 1] = us * d[i, 1] + u * d[i + 1, 1]
                d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
        return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 1] + u * d[1, 1]

    # both orders >= 3: bilinear steps down to a 2x2 net (in the lower order's direction)
    for i in range(uorder - 1):
        d[i, 0] = us * cn[i, 0] + u * cn[i + 1, 0]
        for j in range(vorder - 1):
            d[i, j + 1] = us * cn[i, j + 1] + u * cn[i + 1, j + 1]
            d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    for h in range(2, minorder - 1):
        for i in range(uorder - h):
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
            for j in range(vorder - h):
                d[i, j + 1] = us * d[i, j + 1] + u * d[i + 1, j + 1]
                d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    if uorder == vorder:
        d_u = vs * (d[1, 0] - d[0, 0]) + v * (d[1, 1] - d[0, 1])
        d_v = us * (d[0, 1] - d[0, 0]) + u * (d[1, 1] - d[1, 0])
        point = us * (vs * d[0, 0] + v * d[0, 1]) + u * (vs * d[1, 0] + v * d[1, 1])
        return point, d_u, d_v
    if minorder == uorder:
        d[2, 0] = d[1, 0] - d[0, 0]
        d[0, 0] = us * d[0, 0] + u * d[1, 0]
        for j in range(vorder - 1):
            d[2, j + 1] = d[1, j + 1] - d[0, j + 1]
            d[2, j] = vs * d[2, j] + v * d[2, j + 1]
            d[0, j + 1] = us * d[0, j + 1] + u * d[1, j + 1]
            d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                d[2, j] = vs * d[2, j] + v * d[2, j + 1]
                d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        return vs * d[0, 0] + v * d[0, 1], vs * d[2, 0] + v * d[2, 1], d[0, 1] - d[0, 0]
    d[0, 2] = d[0, 1] - d[0, 0]
    d[0, 0] = vs * d[0, 0] + v * d[0, 1]
    for i in range(uorder - 1):
        d[i + 1, 2] = d[i + 1, 1] - d[i + 1, 0]
        d[i, 2] = us * d[i, 2] + u * d[i + 1, 2]
        d[i + 1, 0] = vs * d[i + 1, 0] + v * d[i + 1, 1]
        d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
    for h in range(minorder, uorder - 1):
        for i in range(uorder - h):
            d[i, 2] = us * d[i, 2] + u * d[i + 1, 2]
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
    return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 2] + u * d[1, 2]


def auto_normals(point: np.ndarray, du: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """GL_AUTO_NORMAL's normal as Mesa forms it (vbo_exec_do_EvalCoord2f): for a rational
    map the derivatives of the projected point (numerators only), their cross product
    (CROSS3), normalised by NORMALIZE_3FV (a zero vector stays zero)."""
    with _quiet():
        if point.shape[1] == 4:
            w = point[:, 3:4]
            du = du[:, :3] * w - du[:, 3:4] * point[:, :3]
            dv = dv[:, :3] * w - dv[:, 3:4] * point[:, :3]
        a, b = du, dv
        normal = np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                           a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                           a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1).astype(F32)
        length = normal[:, 0] * normal[:, 0] + normal[:, 1] * normal[:, 1] + normal[:, 2] * normal[:, 2]
        nonzero = length != 0
        inverse = np.where(nonzero, F32(1) / np.sqrt(np.where(nonzero, length, F32(1))), F32(1)).astype(F32)
        return (normal * inverse[:, None]).astype(F32)
