"""Checks an imported frame against Mesa: does the interpreter draw what the program draws?

``predict_feedback(frame)`` says what Mesa's GL_3D_COLOR feedback must contain for a
``Frame``: one item per point, line segment and triangle, in drawing order, with
window positions and the lit colours the lighting core computes. ``compare_feedback``
pairs the prediction with Mesa's feedback of the same program and reports the count
mismatches and the largest differences, naming the source line of the worst item.

``check_description`` does the same for what the Blender side builds from:
``describe(frame)``'s batches (eye-space triangles grouped by state, so drawing order
is lost) are lit and projected, and matched to Mesa's triangles by position.

How Mesa 22.3 reports primitives in feedback (measured with llvmpipe; the tests pin it):

* every filled primitive arrives as triangles, split as ``scene.triangulate`` splits it,
  starting at the same vertex;
* a triangle is culled by the sign of its window-space area and ``glFrontFace``; one of
  zero area is culled whenever GL_CULL_FACE is on, and otherwise lit as a front face;
* with two-sided lighting a back-facing triangle reports the back colours;
* with GL_SEPARATE_SPECULAR_COLOR the reported colour is the primary alone (the
  secondary is added after texturing, which feedback precedes);
* flat shading does not change the reported colours: each vertex keeps its own
  (the provoking vertex is chosen by the rasterizer, after feedback);
* points and lines are lit like any vertex when lighting is on, and report the front
  colour; a line loop's and strip's segments are LINE or LINE_RESET tokens;
* with user clip planes (``scene.clipping``, which follows Mesa's clipper) a clipped triangle
  arrives as the triangles of its clipped polygon's fan, each faced (and culled) by its own
  area; a new vertex reports the interpolation of its edge's colours, except under flat
  shading: there the fan's first vertex (every triangle's third) reports the provoking
  vertex's colour, and the other new vertices whatever Mesa's clipper last left in its
  scratch vertex (it interpolates only what is not flat; GL leaves these colours undefined:
  predicted as NaN, which the comparison skips); a clipped line reports its kept segment, a
  new end under flat shading with the provoking (second) vertex's colour; a point outside a
  plane is not reported. Where an edge grazes a plane, the cut's place along it is
  ill-conditioned, and Mesa computes it in float32: a vertex made by clipping is allowed, on
  top of the tolerance, the first-order bound of that rounding (``clipping.ROUNDING``), and the
  check reports the raw largest difference beside it.

Positions are compared in normalised device coordinates (window x, y scaled by the
viewport's half size, z by 2), so that a tolerance means the same in any window:
feedback holds float32 window coordinates, whose spacing near x = 320 is already
3e-5 pixels.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..gl.enums import GL_CCW, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK, GL_POINTS
from ..lighting.equation import eye_positions, light_vertices, shade_primitive
from ..scene.clipping import (clip_segments, clip_triangles, lerp, mix, mixes_depth_test, planes_in_force,
                              points_kept, weight_slack_of)
from ..scene.description import Batch, Frame, describe
from ..scene.triangulate import line_segments, triangulate
from ..scene.window import window_coordinates
from .feedback_text import Primitive as FeedbackItem

LINE_KINDS = ("LINE", "LINE_RESET")


@dataclass
class PredictedItem:
    """One feedback item as Mesa should report it."""
    kind: str                    # POLYGON, LINE or POINT
    window: np.ndarray           # (N, 3) window coordinates
    colors: np.ndarray           # (N, 4) reported (clamped primary) colours; NaN: not defined by GL
    source: tuple | None         # where its glBegin was called
    clipped: bool = False        # some vertex lies outside the view volume
    # Vertices made by user clip planes: (N, 4) and (N, 3) bounds on float32 rounding's move of
    # their colour and window position (0 elsewhere), allowed on top of the tolerance.
    color_slack: np.ndarray | None = None
    position_slack: np.ndarray | None = None
    # A triangle whose facing rounding decides (_facing_is_rounding): the other face's colours,
    # which are accepted as well.
    other_face_colors: np.ndarray | None = None


@dataclass
class FeedbackCheck:
    """The outcome of comparing a prediction with Mesa's feedback."""
    predicted_counts: dict[str, int]
    mesa_counts: dict[str, int]
    compared: int                             # items paired and compared
    max_position_error: float                 # NDC units
    max_color_error: float
    worst_position_source: tuple | None
    worst_color_source: tuple | None
    first_mismatch: str | None = None         # the first item whose kind or size differs
    clipped_sources: list = field(default_factory=list)
    # Vertices made by user clip planes: how many were compared, and the largest raw colour and
    # position differences (the errors above are what exceeds their rounding bound).
    cut_vertices: int = 0
    max_raw_cut_color_error: float = 0.0
    max_raw_cut_position_error: float = 0.0
    import_warnings: list = field(default_factory=list)  # the import's own warnings (positioned)

    @property
    def counts_match(self) -> bool:
        return self.predicted_counts == self.mesa_counts and self.first_mismatch is None

    def passes(self, position_tolerance: float = 1e-5, color_tolerance: float = 1e-5) -> bool:
        return (self.counts_match and not self.clipped_sources
                and self.max_position_error <= position_tolerance
                and self.max_color_error <= color_tolerance)

    def summary(self) -> str:
        parts = [f"items predicted {self.predicted_counts}, Mesa {self.mesa_counts}",
                 f"compared {self.compared}",
                 f"max position error {self.max_position_error:.3g} (NDC) at {_where(self.worst_position_source)}",
                 f"max colour error {self.max_color_error:.3g} at {_where(self.worst_color_source)}"]
        if self.cut_vertices:
            parts.append(f"{self.cut_vertices} vertices made by clip planes, raw colour difference up to "
                         f"{self.max_raw_cut_color_error:.3g}, position {self.max_raw_cut_position_error:.3g} "
                         f"(the errors above: beyond their cuts' float32 bound)")
        if self.first_mismatch:
            parts.append(f"first mismatch: {self.first_mismatch}")
        if self.clipped_sources:
            parts.append("geometry outside the view volume at "
                         + ", ".join(_where(source) for source in self.clipped_sources[:5]))
        return "; ".join(parts)


def _where(source: tuple | None) -> str:
    if not source:
        return "an unknown line"
    return ":".join(str(part) for part in source if part is not None)


def _outside_view_volume(eye: np.ndarray, projection: np.ndarray) -> np.ndarray:
    clip = eye @ np.asarray(projection, dtype=np.float64).T
    w = clip[:, 3:4]
    # A vertex made on the near or far plane (geometry drawn without the depth test, clipped
    # there as Mesa clips it) lies on the boundary up to rounding: inside.
    return np.any(np.abs(clip[:, :3]) > w * (1 + 1e-9), axis=1) | (w[:, 0] <= 0)


def _signed_area(corners: np.ndarray) -> float:
    """Twice the signed window-space area (counter-clockwise positive), formed as Mesa's cull
    stage forms its determinant, (v0 - v2) × (v1 - v2): exactly 0 where two corners coincide."""
    (x0, y0), (x1, y1), (x2, y2) = corners[0, :2], corners[1, :2], corners[2, :2]
    return float((x0 - x2) * (y1 - y2) - (y0 - y2) * (x1 - x2))


def _visible_face(corners: np.ndarray, front_face: int, cull_face: int | None) -> str | None:
    """'front' or 'back': the face a triangle shows (and is lit as); None when culled."""
    area = _signed_area(corners)
    if area == 0.0:
        # No facing: Mesa culls it whenever culling is on, and lights it as a front face.
        return None if cull_face is not None else "front"
    face = "front" if (area > 0) == (front_face == GL_CCW) else "back"
    if cull_face == GL_FRONT_AND_BACK or (cull_face is not None and (cull_face == GL_FRONT) == (face == "front")):
        return None
    return face


def _facing_is_rounding(corners: np.ndarray, slack: np.ndarray | None = None) -> bool:
    """Whether a triangle's facing is below what rounding decides: Mesa forms the determinant
    from float32 window coordinates (flipped to its own y axis), so a sliver or a triangle
    with two corners a rounding apart may face either way; then either face's colours are
    accepted. ``slack``: (3, 3) the corners' own position bounds (clipping)."""
    (x0, y0), (x1, y1), (x2, y2) = corners[0, :2], corners[1, :2], corners[2, :2]
    spread = abs(x0 - x2) + abs(y0 - y2) + abs(x1 - x2) + abs(y1 - y2)
    uncertainty = 4.0 * 2.0 ** -23 * float(np.abs(corners[:, :2]).max(initial=1.0))
    if slack is not None:
        uncertainty += float(slack[:, :2].max(initial=0.0)) * 2.0
    return abs(_signed_area(corners)) <= spread * uncertainty


def predict_feedback(frame: Frame) -> list[PredictedItem]:
    """What Mesa's feedback of this frame's display() must hold, in drawing order."""
    items: list[PredictedItem] = []
    mixed = mixes_depth_test(frame.primitives)
    for primitive in frame.primitives:
        count = primitive.positions.shape[0]
        if count == 0:
            continue
        eye = eye_positions(primitive.modelview, primitive.positions)
        lit = shade_primitive(primitive)
        front = np.asarray(lit.front, dtype=np.float64)
        back = front if lit.back is None else np.asarray(lit.back, dtype=np.float64)
        planes = planes_in_force(primitive, eye, mixed)   # user planes; near and far where the importer clips
        flat = primitive.shade_model == GL_FLAT
        source = primitive.position

        def corners_of(corner_eye: np.ndarray):
            """Window coordinates and whether each is outside the view volume."""
            return (window_coordinates(corner_eye, primitive.projection, frame.viewport),
                    _outside_view_volume(corner_eye, primitive.projection))

        def item(kind: str, window: np.ndarray, outside: np.ndarray, colors: np.ndarray,
                 color_slack=None, position_slack=None) -> PredictedItem:
            return PredictedItem(kind, window, colors, source, clipped=bool(outside.any()),
                                 color_slack=color_slack, position_slack=position_slack)

        window, outside = corners_of(eye)
        if primitive.mode == GL_POINTS:
            kept = np.ones(count, dtype=bool) if planes is None else points_kept(eye, planes)
            items += [item("POINT", window[[i]], outside[[i]], front[[i]]) for i in np.flatnonzero(kept)]
            continue
        segments = line_segments(primitive.mode, count)
        if len(segments):
            if planes is None:
                items += [item("LINE", window[segment], outside[segment], front[segment]) for segment in segments]
                continue
            cut = clip_segments(eye, segments, planes, primitive.projection)
            reversed_pairs = cut.pairs[:, ::-1]
            # Each end: the original where it was not cut, else interpolated (flat: the provoking colour).
            start_colours = front[cut.pairs[:, 1]] if flat else lerp(front, cut.pairs, cut.t0)
            end_colours = front[cut.pairs[:, 1]] if flat else lerp(front, reversed_pairs, cut.t1)
            start_colours[cut.t0 == 0] = front[cut.pairs[cut.t0 == 0, 0]]
            end_colours[cut.t1 == 0] = front[cut.pairs[cut.t1 == 0, 1]]
            ends = np.stack([lerp(eye, cut.pairs, cut.t0), lerp(eye, reversed_pairs, cut.t1)], axis=1)
            end_window, end_outside = corners_of(ends.reshape(-1, 4))
            # A cut end's bound: its t's rounding times the segment's change (flat: the colour is exact).
            t_slack = np.stack([cut.t0_slack, cut.t1_slack], axis=1)[:, :, None]
            colour_change = np.abs(front[cut.pairs[:, 1]] - front[cut.pairs[:, 0]])[:, None, :]
            window_change = np.abs(window[cut.pairs[:, 1]] - window[cut.pairs[:, 0]])[:, None, :]
            colour_slack = np.zeros((len(cut.pairs), 2, 4)) if flat else t_slack * colour_change
            for k in range(len(cut.pairs)):
                items.append(item("LINE", end_window[2 * k:2 * k + 2], end_outside[2 * k:2 * k + 2],
                                  np.stack([start_colours[k], end_colours[k]]), colour_slack[k],
                                  t_slack[k] * window_change[k]))
            continue
        triangles, provoking = triangulate(primitive.mode, count)
        clipped = None
        corners_eye, corners_front, corners_back = eye, front, back
        slacks = None
        if planes is not None:
            clipped = clip_triangles(eye, triangles, provoking, planes, primitive.projection)
            triangles, provoking = clipped.triangles, clipped.provoking
            corners_eye = np.concatenate([eye, clipped.eye])
            corners_front = np.concatenate([front, mix(front, clipped.sources, clipped.weights)])
            corners_back = np.concatenate([back, mix(back, clipped.sources, clipped.weights)])
            window, outside = corners_of(corners_eye)
            sources = np.concatenate([np.repeat(np.arange(count)[:, None], 3, axis=1), clipped.sources])
            slack = np.concatenate([np.zeros((count, 3)), clipped.weight_slack])
            slacks = {"front": weight_slack_of(corners_front, sources, slack),
                      "back": weight_slack_of(corners_back, sources, slack),
                      "window": weight_slack_of(window, sources, slack)}
        for index, triangle in enumerate(triangles):
            face = _visible_face(window[triangle], primitive.front_face, primitive.cull_face)
            if face is None:
                continue
            colours = (corners_front if face == "front" else corners_back)[triangle]
            colour_slack = position_slack = None
            if slacks is not None:
                colour_slack, position_slack = slacks[face][triangle], slacks["window"][triangle]
            other = None
            if lit.back is not None and _facing_is_rounding(window[triangle], position_slack):
                other = (corners_back if face == "front" else corners_front)[triangle]
            if flat and clipped is not None and clipped.clipped[index]:
                colours = _flat_fan_colours(colours, triangle >= count,
                                            (front if face == "front" else back)[provoking[index]])
                if other is not None:
                    other = _flat_fan_colours(other, triangle >= count,
                                              (back if face == "front" else front)[provoking[index]])
                colour_slack = np.zeros((3, 4))
            items.append(item("POLYGON", window[triangle], outside[triangle], colours, colour_slack,
                              position_slack))
            items[-1].other_face_colors = other
    return items


def _flat_fan_colours(colours: np.ndarray, new: np.ndarray, provoking_colour: np.ndarray) -> np.ndarray:
    """A flat-shaded clipped triangle's reported colours: the third corner (the fan's first
    vertex) the provoking colour, the other new vertices undefined (NaN)."""
    colours = colours.copy()
    colours[new] = np.nan
    colours[2] = provoking_colour
    return colours


def _colour_error(reported: np.ndarray, expected: np.ndarray, slack: np.ndarray | None = None) -> float:
    """The largest colour difference beyond ``slack``, over the components GL defines
    (``expected`` not NaN)."""
    difference = np.abs(reported - expected) - (0.0 if slack is None else slack)
    return float(np.max(np.where(np.isnan(expected), 0.0, np.maximum(difference, 0.0)), initial=0.0))


def _item_colour_error(reported: np.ndarray, expected: "PredictedItem") -> float:
    """The item's colour error; for a triangle rounding faces, the smaller of its two faces'."""
    error = _colour_error(reported, expected.colors, expected.color_slack)
    if expected.other_face_colors is not None:
        error = min(error, _colour_error(reported, expected.other_face_colors, expected.color_slack))
    return error


def _note_cut_vertices(check: "FeedbackCheck", expected: "PredictedItem", reported: np.ndarray,
                       scale: np.ndarray) -> None:
    """Counts the vertices made by clipping in a compared item and their raw differences."""
    if expected.position_slack is None:
        return
    cut = np.any(expected.position_slack > 0, axis=1)
    if not cut.any():
        return
    check.cut_vertices += int(cut.sum())
    raw = min(_colour_error(reported[cut, 3:7], colours[cut])
              for colours in (expected.colors, expected.other_face_colors) if colours is not None)
    check.max_raw_cut_color_error = max(check.max_raw_cut_color_error, raw)
    positions = np.abs(reported[cut, :3] - expected.window[cut]) * scale
    check.max_raw_cut_position_error = max(check.max_raw_cut_position_error, float(positions.max(initial=0.0)))


def _position_error(reported: np.ndarray, expected: PredictedItem, scale: np.ndarray) -> float:
    """The largest window-position difference beyond the item's slack, in NDC units."""
    difference = np.abs(reported - expected.window)
    if expected.position_slack is not None:
        difference = np.maximum(difference - expected.position_slack, 0.0)
    return float(np.max(difference * scale))


def _batch_colours(batch: Batch) -> tuple[np.ndarray, np.ndarray]:
    """Front and back reported colours of a batch's vertices, each lit with its own setup."""
    count = batch.eye_positions.shape[0]
    front = np.zeros((count, 4))
    back = np.zeros((count, 4))
    groups: dict[int, list[int]] = {}
    for index, setup in enumerate(batch.vertex_setups):
        groups.setdefault(id(setup), []).append(index)
    for rows in groups.values():
        setup = batch.vertex_setups[rows[0]]
        if not setup.lighting:
            front[rows] = back[rows] = np.clip(batch.colors[rows], 0.0, 1.0)
            continue
        lit = light_vertices(setup, batch.eye_positions[rows], batch.eye_normals[rows], batch.colors[rows])
        front[rows] = lit.front
        back[rows] = lit.front if lit.back is None else lit.back
    new = batch.clipped_vertices
    if new.any():  # a vertex made by clipping reports the interpolation of its sources' colours
        front[new] = mix(front, batch.clip_sources[new], batch.clip_weights[new])
        back[new] = mix(back, batch.clip_sources[new], batch.clip_weights[new])
    return front, back


def predict_description_triangles(frame: Frame) -> list[PredictedItem]:
    """Mesa's triangles as ``describe(frame)`` has them (batch by batch, not in drawing order),
    split as feedback reports them (quads are drawn along the other diagonal; see triangulate)."""
    description = describe(frame, split=triangulate)
    items = []
    for batch in description.batches:
        window = window_coordinates(batch.eye_positions, batch.projection, description.viewport)
        outside = _outside_view_volume(batch.eye_positions, batch.projection)
        front, back = _batch_colours(batch)
        source = batch.sources[0] if batch.sources else None
        slacks = None
        if batch.clip_sources is not None:
            slacks = {"front": weight_slack_of(front, batch.clip_sources, batch.clip_weight_slack),
                      "back": weight_slack_of(back, batch.clip_sources, batch.clip_weight_slack),
                      "window": weight_slack_of(window, batch.clip_sources, batch.clip_weight_slack)}
        # Under flat shading the third corner of a clipped triangle (its fan's first vertex)
        # reports the provoking vertex's colour; every triangle of a fan has a new vertex.
        flat_fans = batch.clipped_vertices[batch.triangles].any(axis=1) if batch.shade_model == GL_FLAT \
            else np.zeros(len(batch.triangles), dtype=bool)
        for index, triangle in enumerate(batch.triangles):
            face = _visible_face(window[triangle], batch.front_face, batch.cull_face)
            if face is None:
                continue
            colours = (front if face == "front" else back)[triangle]
            colour_slack = position_slack = None
            if slacks is not None:
                colour_slack, position_slack = slacks[face][triangle], slacks["window"][triangle]
            other = None
            if _facing_is_rounding(window[triangle], position_slack):
                other = (back if face == "front" else front)[triangle]
            if flat_fans[index]:
                colours = _flat_fan_colours(colours, batch.clipped_vertices[triangle],
                                            (front if face == "front" else back)[batch.provoking[index]])
                if other is not None:
                    other = _flat_fan_colours(other, batch.clipped_vertices[triangle],
                                              (back if face == "front" else front)[batch.provoking[index]])
                colour_slack = np.zeros((3, 4))
            items.append(PredictedItem("POLYGON", window[triangle], colours, source,
                                       clipped=bool(outside[triangle].any()), color_slack=colour_slack,
                                       position_slack=position_slack, other_face_colors=other))
    return items


def _match_by_position(predicted: np.ndarray, reported: np.ndarray, candidates: int = 4) -> np.ndarray:
    """For (P, 9) and (R, 9) triangle corner coordinates, the reported index matched to
    each predicted triangle (-1: none), nearest first, each reported triangle used once."""
    if len(predicted) == 0 or len(reported) == 0:
        return np.full(len(predicted), -1)
    nearest = np.empty((len(predicted), min(candidates, len(reported))), dtype=np.int64)
    distances = np.empty(nearest.shape)
    for start in range(0, len(predicted), 512):  # chunks keep the distance matrix small
        block = np.abs(predicted[start:start + 512, None, :] - reported[None, :, :]).max(axis=2)
        order = np.argsort(block, axis=1)[:, :nearest.shape[1]]
        nearest[start:start + 512] = order
        distances[start:start + 512] = np.take_along_axis(block, order, axis=1)
    matched = np.full(len(predicted), -1)
    used = np.zeros(len(reported), dtype=bool)
    for flat in np.argsort(distances, axis=None):
        row, rank = divmod(int(flat), nearest.shape[1])
        column = nearest[row, rank]
        if matched[row] < 0 and not used[column]:
            matched[row] = column
            used[column] = True
    return matched


def check_description(frame: Frame, mesa: list[FeedbackItem]) -> FeedbackCheck:
    """``describe(frame)``'s triangles against Mesa's, matched by window position."""
    predicted = predict_description_triangles(frame)
    reported = [item for item in mesa if item.kind == "POLYGON"]
    scale = np.tile(_ndc_scale(frame.viewport), 3)
    check = _unpaired_check(predicted, reported)
    if any(len(item.vertices) != 3 for item in reported):
        check.first_mismatch = "Mesa reports a polygon of more than 3 vertices (clipped geometry)"
        return check
    predicted_corners = np.array([item.window.reshape(9) for item in predicted]).reshape(-1, 9) * scale
    reported_corners = np.array([item.vertices[:, :3].reshape(9) for item in reported]).reshape(-1, 9) * scale
    matched = _match_by_position(predicted_corners, reported_corners)
    for index, (expected, partner) in enumerate(zip(predicted, matched)):
        if partner < 0:
            if check.first_mismatch is None:
                check.first_mismatch = f"a triangle from {_where(expected.source)} has no partner in Mesa's feedback"
            continue
        actual = reported[partner].vertices
        position_error = _position_error(actual[:, :3], expected, scale[:3])
        color_error = _item_colour_error(actual[:, 3:7], expected)
        _note_cut_vertices(check, expected, actual, scale[:3])
        if position_error >= check.max_position_error:
            check.max_position_error, check.worst_position_source = position_error, expected.source
        if color_error >= check.max_color_error:
            check.max_color_error, check.worst_color_source = color_error, expected.source
        check.compared += 1
    return check


def _unpaired_check(predicted: list[PredictedItem], reported: list[FeedbackItem]) -> FeedbackCheck:
    """The check before any pairing: counts of each side and the predicted clipped items."""
    return FeedbackCheck(predicted_counts=_counts(item.kind for item in predicted),
                         mesa_counts=_counts(item.kind for item in reported),
                         compared=0, max_position_error=0.0, max_color_error=0.0,
                         worst_position_source=None, worst_color_source=None,
                         clipped_sources=[item.source for item in predicted if item.clipped])


def _counts(kinds) -> dict[str, int]:
    counts: dict[str, int] = {}
    for kind in kinds:
        kind = "LINE" if kind in LINE_KINDS else kind
        counts[kind] = counts.get(kind, 0) + 1
    return counts


def _ndc_scale(viewport: tuple[int, int, int, int]) -> np.ndarray:
    _, _, width, height = viewport
    return np.array([2.0 / width, 2.0 / height, 2.0])


def compare_feedback(predicted: list[PredictedItem], mesa: list[FeedbackItem],
                     viewport: tuple[int, int, int, int]) -> FeedbackCheck:
    """Pairs predicted and reported items in order and measures their differences.

    Items are paired while their kinds and vertex counts agree; the first disagreement
    ends the pairing (everything after it would be misaligned) and is reported."""
    reported = [item for item in mesa if item.kind in ("POLYGON", "POINT", *LINE_KINDS)]
    scale = _ndc_scale(viewport)
    check = _unpaired_check(predicted, reported)
    for index, (expected, actual) in enumerate(zip(predicted, reported)):
        actual_kind = "LINE" if actual.kind in LINE_KINDS else actual.kind
        if actual_kind != expected.kind or len(actual.vertices) != len(expected.window):
            check.first_mismatch = (f"item {index}: predicted {expected.kind} of {len(expected.window)} "
                                    f"vertices from {_where(expected.source)}, Mesa reports "
                                    f"{actual.kind} of {len(actual.vertices)}")
            break
        position_error = _position_error(actual.vertices[:, :3], expected, scale)
        color_error = _item_colour_error(actual.vertices[:, 3:7], expected)
        _note_cut_vertices(check, expected, actual.vertices, scale)
        if not np.isfinite(position_error):
            position_error = float("inf")
        if position_error > check.max_position_error or check.worst_position_source is None:
            check.max_position_error = max(position_error, check.max_position_error)
            check.worst_position_source = expected.source
        if color_error > check.max_color_error or check.worst_color_source is None:
            check.max_color_error = max(color_error, check.max_color_error)
            check.worst_color_source = expected.source
        check.compared += 1
    if check.first_mismatch is None and len(predicted) != len(reported):
        extra = predicted[len(reported)] if len(predicted) > len(reported) else None
        check.first_mismatch = (f"item {min(len(predicted), len(reported))}: "
                                + (f"predicted {extra.kind} from {_where(extra.source)} is missing in Mesa's feedback"
                                   if extra else "Mesa reports more items than predicted"))
    return check


def check_frame(frame: Frame, mesa: list[FeedbackItem]) -> FeedbackCheck:
    """The imported ``frame`` against Mesa's feedback of the same program and events."""
    return compare_feedback(predict_feedback(frame), mesa, frame.viewport)


def check_script(scene, keys: str = "", clicks: int = 0) -> FeedbackCheck:
    """Imports ``scene`` and checks its frame against Mesa running the same program."""
    from ..script.importer import import_script  # the interpreter; imported late, as it is heavy
    from .harness import reference_feedback
    result = import_script(scene, keys=keys, clicks=clicks)
    check = check_frame(result.frame, reference_feedback(scene, keys, clicks))
    check.import_warnings = list(result.warnings())
    return check
