"""Depth-tested surfaces drawn where others already lie: the ties GL's depth test breaks and
Blender cannot.

Two primitives drawn with the depth test on whose triangles lie in one plane and overlap reach
the same pixels at equal depths (the same geometry drawn twice), or at depths that only float
rounding tells apart (coplanar triangles that are not the same). GL keeps one by the depth
function's tie (GL_LESS the first drawn, GL_LEQUAL the last) or by that rounding; Blender has no
drawing order between them (Cycles reports whichever intersection its traversal finds first,
EEVEE's depth test whichever object it draws first). So the import refuses such a frame.

The test: each drawn triangle's depth plane in window coordinates, z = αx + βy + γ, written as
its slopes and its depth at the viewport's centre; triangles of different primitives whose
planes agree within ``DEPTH_TOLERANCE`` anywhere in the viewport are candidates, and a pixel
centre both cover (``blend_coverage``'s rasterisation: llvmpipe's grid, half-open edges, so
neighbours that only share an edge do not count) is a coincidence. Triangles of one primitive
are not compared with each other, and user clip planes are not applied (a cut triangle covers
fewer pixels, so the test can only refuse more); a triangle with a vertex on or behind the eye
plane is left out (it is clipped, and its window plane is not the one drawn).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .blend_coverage import covered_pixels, drawn_window_triangles
from .triangulate import rasterised_triangles

# Window depth in [0, 1]: 16 steps of a 24-bit depth buffer, several times the rounding a
# float32 vertex transform leaves in a depth, far below any separation drawn on purpose.
DEPTH_TOLERANCE = 2.0 ** -20


@dataclass
class Coincidence:
    earlier: object        # the primitive drawn first
    later: object          # the one drawn onto it
    pixel: tuple[int, int]  # a window pixel both cover, (x, y) from the bottom left


def _planes(window: np.ndarray, triangles: np.ndarray, centre: tuple[float, float]) -> np.ndarray:
    """(T, 3): each triangle's depth slopes in x and y and its depth at ``centre``."""
    a = window[triangles[:, 0]]
    ab, ac = window[triangles[:, 1]] - a, window[triangles[:, 2]] - a
    area = ab[:, 0] * ac[:, 1] - ac[:, 0] * ab[:, 1]
    slope_x = (ab[:, 2] * ac[:, 1] - ac[:, 2] * ab[:, 1]) / area
    slope_y = (ab[:, 0] * ac[:, 2] - ac[:, 0] * ab[:, 2]) / area
    at_centre = a[:, 2] + slope_x * (centre[0] - a[:, 0]) + slope_y * (centre[1] - a[:, 1])
    return np.stack([slope_x, slope_y, at_centre], axis=1)


def _shared_chains(values: np.ndarray, labels: np.ndarray | None, owners: np.ndarray,
                   tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """Within each label (None: one for all), chains of values whose gaps are at most
    ``tolerance`` (so any two values within it share a chain; a chain may hold more): the
    members of chains that hold more than one owner, as (positions in ``values``, new labels)."""
    order = np.argsort(values if labels is None else _label_major_keys(values, labels, tolerance))
    starts = np.ones(len(order), dtype=bool)
    starts[1:] = np.diff(values[order]) > tolerance
    if labels is not None:
        starts[1:] |= labels[order][1:] != labels[order][:-1]
    first = np.nonzero(starts)[0]
    sorted_owners = owners[order]
    mixed = np.minimum.reduceat(sorted_owners, first) != np.maximum.reduceat(sorted_owners, first)
    kept = np.repeat(mixed, np.diff(np.r_[first, len(order)]))
    return order[kept], (np.cumsum(starts) - 1)[kept]


def _label_major_keys(values: np.ndarray, labels: np.ndarray, tolerance: float) -> np.ndarray:
    """Keys whose order is (label, value) as far as the chains need it: each label's values
    scaled into half of [label, label + 1), where a double still resolves 1/64 of the
    tolerance; otherwise ``lexsort``'s exact order (as an inverse permutation's keys)."""
    low, span = float(values.min()), float(np.ptp(values))
    resolution = span * 2.0 ** (np.log2(float(labels.max()) + 2.0) - 51.0)
    if span > 0 and resolution <= tolerance / 64.0:
        return labels + (values - low) * (0.5 / span)
    keys = np.empty(len(values))
    keys[np.lexsort((values, labels))] = np.arange(len(values))
    return keys


def _state_groups(primitives: list) -> dict:
    """The depth-tested filled primitives, grouped by what maps them to the window (so that a
    frame of many primitives is transformed in a few calls): key -> [(index, triangles)]."""
    groups: dict = {}
    for index, primitive in enumerate(primitives):
        count = primitive.positions.shape[0]
        if not primitive.depth_test or count == 0:
            continue
        triangles, _ = rasterised_triangles(primitive.mode, count)
        if len(triangles):
            key = (primitive.modelview.tobytes(), primitive.projection.tobytes(), primitive.front_face,
                   primitive.cull_face)
            groups.setdefault(key, []).append((index, triangles))
    return groups


def first_coincidence(primitives: list, viewport: tuple[int, int, int, int],
                      window_size: tuple[int, int]) -> Coincidence | None:
    """The first pair of depth-tested primitives (in drawing order of the later one) whose
    coplanar triangles cover a common pixel, or None."""
    groups = _state_groups(primitives)
    if sum(len(members) for members in groups.values()) < 2:
        return None
    vx, vy, vw, vh = viewport
    centre = (vx + vw / 2.0, vy + vh / 2.0)
    windows, triangle_lists, planes, owners = [], [], [], []
    vertices = 0
    for members in groups.values():
        first = primitives[members[0][0]]
        offsets = np.cumsum([0] + [primitives[i].positions.shape[0] for i, _ in members])
        positions = np.concatenate([primitives[i].positions for i, _ in members])
        triangles = np.concatenate([tri + offset for (_, tri), offset in zip(members, offsets)])
        owner = np.concatenate([np.full(len(tri), i) for i, tri in members])
        window, drawn = drawn_window_triangles(positions, first.modelview, first.projection, first.front_face,
                                               first.cull_face, triangles, viewport, with_depth=True)
        triangles, owner = triangles[drawn], owner[drawn]
        windows.append(window)
        triangle_lists.append(triangles + vertices)
        planes.append(_planes(window, triangles, centre))
        owners.append(owner)
        vertices += len(window)
    planes, owners = np.concatenate(planes), np.concatenate(owners)
    # Planes this close differ by under the tolerance anywhere in the viewport.
    tolerances = np.array([DEPTH_TOLERANCE / max(vw, 1), DEPTH_TOLERANCE / max(vh, 1), DEPTH_TOLERANCE]) / 3.0
    # The column whose values lie furthest apart for their tolerance first: it leaves the fewest
    # candidates for the others (chains form where the values' gaps are near the tolerance).
    spread = (planes.max(axis=0) - planes.min(axis=0)) / tolerances
    candidates, labels = np.arange(len(planes)), None
    for column in np.argsort(-spread):
        kept, labels = _shared_chains(planes[candidates, column], labels, owners[candidates], tolerances[column])
        candidates = candidates[kept]
        if len(candidates) == 0:
            return None
    window = np.concatenate(windows)
    index, x, y = covered_pixels(window, np.concatenate(triangle_lists)[candidates], window_size, viewport)
    if len(index) == 0:
        return None
    pixel_owners, pixel_labels = owners[candidates][index], labels[index]
    width = window_size[0]
    # One pixel of one plane cluster covered by two primitives: sorted by (cluster, pixel, owner).
    pixel = y.astype(np.int64) * width + x
    order = np.lexsort((pixel_owners, pixel, pixel_labels))
    pixel_owners, pixel, pixel_labels = pixel_owners[order], pixel[order], pixel_labels[order]
    two_owners = ((pixel_labels[1:] == pixel_labels[:-1]) & (pixel[1:] == pixel[:-1])
                  & (pixel_owners[1:] != pixel_owners[:-1]))
    if not two_owners.any():
        return None
    hits = np.nonzero(two_owners)[0]
    first = hits[np.argmin(pixel_owners[hits + 1])]
    where = int(pixel[first])
    return Coincidence(primitives[int(pixel_owners[first])], primitives[int(pixel_owners[first + 1])],
                       (where % width, where // width))
