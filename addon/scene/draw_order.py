"""GL without the depth test: what is drawn later covers what was drawn before.

A renderer keeps the nearest surface, so geometry GL drew with GL_DEPTH_TEST off
gets a depth that says its drawing order instead of its distance: when nothing in
the frame is depth-tested, every such triangle (and point or line) gets a window
depth in (0, 1) that decreases with its drawing order; otherwise those drawn
before the first depth-tested primitive go behind the far plane (a background)
and the others in front of the near plane (an overlay), each band again in
drawing order, and the camera's clip range is widened to hold both bands.
(A non-tested primitive drawn between depth-tested ones is treated as an overlay:
GL would let later depth-tested geometry cover it, which no single depth can say.)

Reads ``Batch.depth_test`` and ``Batch.draw_order`` ((T,) a number per triangle that
grows with drawing order, across the frame; where None, the batches' order in the
description), and for points and lines ``Primitive.depth_test`` and
``SceneDescription.unlit_draw_order`` (one number per unlit primitive, same numbering).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .camera_plan import frustum_from_projection, renderable_projection
from .description import SceneDescription

_BAND_SHARE = 0.25  # how far beyond the near and far planes the bands reach (orthographic: of the depth span)


@dataclass
class DepthPlan:
    """Window depths replacing GL's for geometry drawn without the depth test."""
    triangle_depths: dict[int, np.ndarray] = field(default_factory=dict)  # id(batch) -> (T,)
    unlit_depths: dict[int, float] = field(default_factory=dict)          # id(primitive) -> depth
    clip_range: tuple[float, float] | None = None  # the camera's near, far distances, when widened


def _depth_tested(item) -> bool:
    return bool(item.depth_test)


def _window_depth(projection: np.ndarray, distance: float) -> float:
    clip = projection @ np.array((0.0, 0.0, -distance, 1.0))
    return (clip[2] / clip[3] + 1.0) / 2.0


def _orders(description: SceneDescription) -> tuple[list, list]:
    """(batch, (T,) order) and (primitive, order) pairs in one numbering."""
    batches, offset = [], 0
    for batch in description.batches:
        order = batch.draw_order
        count = len(batch.triangles)
        if order is None:
            order = np.arange(offset, offset + count)
        batches.append((batch, np.asarray(order, dtype=np.float64)))
        offset += count
    return batches, list(zip(description.unlit_primitives, (float(o) for o in description.unlit_draw_order)))


def plan_depths(description: SceneDescription) -> DepthPlan:
    batches, unlit = _orders(description)
    untested = [(("batch", id(batch), index), order[index])
                for batch, order in batches if not _depth_tested(batch) for index in range(len(order))]
    untested += [(("unlit", id(primitive), 0), order) for primitive, order in unlit if not _depth_tested(primitive)]
    plan = DepthPlan()
    if not untested:
        return plan
    tested = [order.min() for batch, order in batches if _depth_tested(batch) and len(order)]
    tested += [order for primitive, order in unlit if _depth_tested(primitive)]
    untested.sort(key=lambda item: item[1])
    depths: dict[tuple, float] = {}
    if not tested:
        for rank, (key, _) in enumerate(untested):
            depths[key] = 1.0 - (rank + 1) / (len(untested) + 1)
    else:
        projection = renderable_projection(description.projection)
        frustum = frustum_from_projection(projection)
        if frustum.perspective:
            nearest, farthest = frustum.near * (1 - _BAND_SHARE), frustum.far * (1 + _BAND_SHARE)
        else:
            span = frustum.far - frustum.near
            nearest, farthest = frustum.near - _BAND_SHARE * span, frustum.far + _BAND_SHARE * span
        near_edge, far_edge = _window_depth(projection, nearest), _window_depth(projection, farthest)
        first_tested = min(tested)
        background = [key for key, order in untested if order < first_tested]
        overlay = [key for key, order in untested if order >= first_tested]
        for rank, key in enumerate(background):
            depths[key] = far_edge + (1.0 - far_edge) * (rank + 1) / (len(background) + 1)
        for rank, key in enumerate(overlay):
            depths[key] = 0.0 + (near_edge - 0.0) * (rank + 1) / (len(overlay) + 1)
        plan.clip_range = (nearest, farthest)
    for batch, order in batches:
        if not _depth_tested(batch):
            plan.triangle_depths[id(batch)] = np.array([depths[("batch", id(batch), index)]
                                                       for index in range(len(order))])
    for primitive, _ in unlit:
        if not _depth_tested(primitive):
            plan.unlit_depths[id(primitive)] = depths[("unlit", id(primitive), 0)]
    return plan
