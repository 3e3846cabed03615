"""Per-corner data of one batch, as GL would rasterise it (no bpy here).

Every triangle owns its three corners, so each corner carries its vertex's
exact values; under flat shading all three carry the provoking vertex's. Faces
GL culls (GL_CULL_FACE, facing from the window-space signed area and
glFrontFace) are left out, since the camera is GL's. ``lit`` / ``lit_back`` are
the numpy core's colours (primary + secondary, unclamped sum: GL adds them per
fragment and the framebuffer clamps).

Clipped geometry (user clip planes, ``clipping.py``): a vertex made on a plane has as its
lit colour the mix of its original triangle's three lit colours, never its own lighting.
Per vertex (Gouraud) the corner data say how, so that the live path stays exact when lights
or materials change: each corner names three corners of the mesh and their weights
(``clip_sources`` / ``clip_weights``: itself with weight 1 for a corner that was not made by
clipping), and the lighting of those corners, mixed, is its colour. A source vertex that no
kept triangle has any more (cut away) is written as a corner of a degenerate triangle (three
corners at one point: no area, so no engine draws it) carrying that vertex's position, normal,
colour and material. Flat shading needs none of this (every corner is lit as the provoking
vertex, an original one), nor does Phong (it interpolates position and normal, which the new
vertices carry interpolated).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..gl.enums import GL_BACK, GL_CW, GL_FRONT, GL_FRONT_AND_BACK
from ..lighting.equation import light_vertices
from ..lighting.fog import fog_coordinates
from .camera_plan import renderable_projection
from .clipping import mix
from .corner_materials import corner_materials, materials_vary
from .description import Batch, SceneDescription
from .window import window_coordinates


# Mesa's rasteriser (llvmpipe) snaps window coordinates to 1/256 of a pixel before it
# decides coverage; snapping the mesh's projected vertices the same way makes Blender's
# ray hits agree with GL's coverage even where a pixel centre lies almost on an edge.
SUBPIXEL_STEPS = 256


@dataclass
class CornerData:
    positions: np.ndarray      # (3T, 3) world positions of the corners (their own vertex)
    lit_positions: np.ndarray  # (3T, 3) where the lighting is evaluated (provoking vertex when flat;
    #                            the eye x, y, z undivided by w, taken to the world, as GL lights it)
    normals: np.ndarray        # (3T, 3) world normals as GL's equation uses them
    colors: np.ndarray         # (3T, 4) current colours
    lit: np.ndarray            # (3T, 4) lit front colour
    lit_back: np.ndarray | None  # (3T, 4) lit back colour, with two-sided lighting
    triangle_count: int
    # (3T,) the interpolation weight of each corner beyond Blender's (interpolation_weights):
    # 1 / eye w where some w is not 1 (glVertex4), 1 / clip w for triangles flattened to one
    # depth (drawing order); None where Blender's own interpolation is GL's.
    inverse_w: np.ndarray | None = None
    # Each corner's own material (corner_materials), where glMaterial changed it between vertices.
    materials: dict[str, np.ndarray] | None = None
    # Clipped geometry lit per vertex (see above): (3T, 3) the corners whose lighting each corner
    # mixes, and (3T, 3) the weights; None when no corner was made by clipping.
    clip_sources: np.ndarray | None = None
    clip_weights: np.ndarray | None = None
    # (3T,) the fog coordinate of each corner's own vertex (|z_eye|, even under flat shading:
    # GL interpolates it per fragment), where the batch was drawn with fog; None otherwise.
    fog_coordinates: np.ndarray | None = None
    # (3T,) the mesh point of each corner, where corners of one GL vertex carry the same values
    # (shared_points): the mesh then has one point per distinct vertex, its data on the POINT
    # domain, and the per-vertex lighting runs once per point. None: every corner a point of its own.
    corner_points: np.ndarray | None = None

    @property
    def point_count(self) -> int:
        """Mesh points (corners sharing one count once)."""
        if self.corner_points is None:
            return 3 * self.triangle_count
        return int(self.corner_points.max()) + 1 if len(self.corner_points) else 0

    @property
    def two_sided(self) -> bool:
        """Whether there is a lit back colour."""
        return self.lit_back is not None

    def point_values(self, name: str) -> np.ndarray | None:
        """A per-corner field on the mesh points (``to_points``)."""
        return self.to_points(getattr(self, name))

    def to_points(self, values: np.ndarray | None) -> np.ndarray | None:
        """Per-corner values on the mesh points: any corner of a point, where corners share
        points (they carry the same values), else the corners' own."""
        if values is None or self.corner_points is None:
            return values
        first_corner = self.__dict__.get("_first_corner")
        if first_corner is None:
            first_corner = np.empty(self.point_count, dtype=np.int64)
            first_corner[self.corner_points] = np.arange(len(self.corner_points))
            self.__dict__["_first_corner"] = first_corner
        return values[first_corner]


class SharedCornerData(CornerData):
    """CornerData of corners that share points: every per-vertex field is held per GL vertex
    and gathered per corner only if read (a million-vertex mesh writes its points from the
    vertices' values, without the three million corner copies)."""

    PER_VERTEX = ("positions", "lit_positions", "normals", "colors", "lit", "lit_back")

    def __init__(self, vertex_values: dict, corner_vertices: np.ndarray, **fields):  # noqa: D107
        self.vertex_values = vertex_values      # name in PER_VERTEX -> (V, k) array or None
        self.corner_vertices = corner_vertices  # (3T,) the GL vertex of each corner
        for name, value in fields.items():
            setattr(self, name, value)

    def __getattr__(self, name):  # only for what __init__ did not set: a per-vertex field, gathered once
        if name not in SharedCornerData.PER_VERTEX:
            raise AttributeError(name)
        values = self.__dict__["vertex_values"][name]
        gathered = None if values is None else values[self.__dict__["corner_vertices"]]
        self.__dict__[name] = gathered
        return gathered

    @property
    def two_sided(self) -> bool:
        return self.vertex_values["lit_back"] is not None

    def point_values(self, name: str) -> np.ndarray | None:
        if name not in SharedCornerData.PER_VERTEX:
            return super().point_values(name)
        values = self.vertex_values[name]
        if values is None:
            return None
        return values[self.to_points(self.corner_vertices)]


def front_facing(batch: Batch, description: SceneDescription) -> np.ndarray:
    """(T,) whether GL sees each triangle's front: window-space signed area and glFrontFace."""
    window = window_coordinates(batch.eye_positions, batch.projection, description.viewport)
    a, b, c = (window[batch.triangles[:, k], :2] for k in range(3))
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    counter_clockwise = area > 0
    return ~counter_clockwise if batch.front_face == GL_CW else counter_clockwise


def snapped_window(batch: Batch, viewport, steps: int = SUBPIXEL_STEPS) -> tuple[np.ndarray, np.ndarray]:
    """(V, 3) window coordinates of the vertices, x and y snapped to GL's subpixel grid, and
    (V,) whether each is in front of the eye (only those have window coordinates)."""
    eye = np.asarray(batch.eye_positions, dtype=np.float64)
    projection = np.asarray(batch.projection, dtype=np.float64)
    visible = (eye @ projection.T)[:, 3] > 0
    window = np.zeros((len(eye), 3))
    window[visible] = window_coordinates(eye[visible], projection, viewport)
    window[visible, :2] = np.round(window[visible, :2] * steps) / steps
    return window, visible


def unproject(window: np.ndarray, projection: np.ndarray, viewport) -> np.ndarray:
    """(N, 3) window coordinates → (N, 3) eye coordinates under ``projection``."""
    x, y, width, height = viewport
    ndc = np.stack([(window[:, 0] - x) * 2.0 / width - 1.0, (window[:, 1] - y) * 2.0 / height - 1.0,
                    window[:, 2] * 2.0 - 1.0, np.ones(len(window))], axis=1)
    eye = ndc @ np.linalg.inv(projection).T
    return eye[:, :3] / eye[:, 3:4]


def corner_eye_positions(batch: Batch, corners: np.ndarray, description: SceneDescription,
                         corner_depths: np.ndarray | None = None) -> np.ndarray:
    """(C, 3) eye positions of the mesh's corners: where the camera sees each corner at the
    window position GL gave its vertex (snapped to GL's subpixel grid, a move of under 1/256
    pixel), at GL's window depth or at ``corner_depths`` (drawing order without the depth test).
    Through the camera's projection, so a batch drawn under another projection (an overlay)
    lands where GL put it. Vertices on or behind the eye plane keep their eye position."""
    window, visible = snapped_window(batch, description.viewport)
    if corner_depths is None:
        # A corner's position depends on its vertex alone: work per vertex, then hand each corner
        # its vertex's (a third of the work for triangles that share vertices).
        return _eye_from_window(batch.eye_positions, window, visible, description)[corners]
    window, visible = window[corners], visible[corners]
    window[:, 2] = corner_depths
    return _eye_from_window(np.asarray(batch.eye_positions)[corners], window, visible, description)


def _eye_from_window(eye: np.ndarray, window: np.ndarray, visible: np.ndarray,
                     description: SceneDescription) -> np.ndarray:
    eye = np.asarray(eye, dtype=np.float64)
    result = eye[:, :3] / eye[:, 3:4]
    if visible.all():
        result = unproject(window, renderable_projection(description.projection), description.viewport)
    elif visible.any():
        result[visible] = unproject(window[visible], renderable_projection(description.projection),
                                    description.viewport)
    return result


def interpolation_weights(batch: Batch, corners: np.ndarray, flattened: bool) -> np.ndarray | None:
    """(C,) what a corner's attributes are weighed by beyond Blender's own interpolation, so
    that the result is GL's (which weighs each vertex by 1 / its clip w); None where none is needed.

    A triangle at GL's depths: Blender's camera already weighs by 1 / (camera clip w), which is
    GL's 1 / clip w but for the eye w, so 1 / eye w (glVertex4). A triangle flattened to one
    depth (drawing order, see draw_order): it is parallel to the image plane, so Blender
    interpolates linearly on screen, and the whole 1 / clip w (under the batch's own
    projection) is carried."""
    if flattened:
        w = np.asarray(batch.eye_positions, dtype=np.float64)[corners] @ np.asarray(batch.projection, dtype=np.float64)[3]
    else:  # the eye w of each corner's vertex (gathering w alone)
        w = np.asarray(batch.eye_positions, dtype=np.float64)[:, 3][corners]
    if len(w) == 0 or np.all(w == w[0]) and (flattened or w[0] == 1.0):
        return None
    return 1.0 / w


def kept_triangles(batch: Batch, description: SceneDescription) -> np.ndarray:
    """(T,) bool: the triangles GL does not cull."""
    count = len(batch.triangles)
    if batch.cull_face is None:
        return np.ones(count, dtype=bool)
    if batch.cull_face == GL_FRONT_AND_BACK:
        return np.zeros(count, dtype=bool)
    front = front_facing(batch, description)
    if batch.cull_face == GL_BACK:
        return front
    if batch.cull_face == GL_FRONT:
        return ~front
    raise ValueError(f"unknown cull face mode {batch.cull_face:#x}")


def with_secondary(primary: np.ndarray, secondary: np.ndarray | None) -> np.ndarray:
    """The colour GL shows: the (clamped) primary plus, with GL_SEPARATE_SPECULAR_COLOR, the
    secondary colour added after clamping (a new array; ``primary`` itself where there is none)."""
    if secondary is None:
        return primary
    summed = primary.copy()
    summed[:, :3] += secondary
    return summed


def setup_groups(setups: list) -> tuple[list, np.ndarray]:
    """The distinct setup objects of a per-vertex list (in order of first use), and (V,) the
    index of each vertex's: vertices share setup objects, so they are told apart by identity."""
    ids = np.fromiter(map(id, setups), dtype=np.int64, count=len(setups))
    if len(ids) == 0 or (ids == ids[0]).all():
        return list(setups[:1]), np.zeros(len(ids), dtype=np.int64)
    _, first, inverse = np.unique(ids, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")  # first use first, as the vertex loop met them
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return [setups[i] for i in first[order]], rank[inverse]


# Vertices lit at a time: the lighting equation's temporaries then stay in the CPU's caches
# (a third faster at a million vertices); each vertex is lit on its own, so no value changes.
LIGHTING_BLOCK = 16384


def _lit_in_blocks(setup, eye: np.ndarray, normals: np.ndarray, colors: np.ndarray):
    """The front and back (None when one-sided) colours GL shows, lit LIGHTING_BLOCK vertices
    at a time."""
    fronts, backs = [], []
    for start in range(0, max(len(eye), 1), LIGHTING_BLOCK):
        block = slice(start, start + LIGHTING_BLOCK)
        lit = light_vertices(setup, eye[block], normals[block], colors[block])
        fronts.append(with_secondary(lit.front, lit.front_secondary))
        if lit.back is not None:
            backs.append(with_secondary(lit.back, lit.back_secondary))
    join = (lambda parts: parts[0]) if len(fronts) == 1 else np.concatenate
    return join(fronts), join(backs) if backs else None


def lit_vertex_colors(batch: Batch, groups: tuple | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """(V, 4) front and (V, 4) back colours (back only where some setup lights two-sided);
    ``groups``: ``setup_groups(batch.vertex_setups)``, where the caller has it already."""
    count = batch.eye_positions.shape[0]
    front = np.zeros((count, 4))
    back = None
    distinct, inverse = groups if groups is not None else setup_groups(batch.vertex_setups)
    if len(distinct) == 1:  # one setup for the batch: whole arrays, no gathering
        groups = {id(distinct[0]): slice(None)}
    else:
        groups = {id(setup): np.flatnonzero(inverse == index) for index, setup in enumerate(distinct)}
    setups = {id(setup): setup for setup in distinct}
    for key, indices in groups.items():
        setup, rows = setups[key], indices
        if not setup.lighting:
            front[rows] = np.clip(batch.colors[rows], 0.0, 1.0)
            continue
        lit_front, lit_back = _lit_in_blocks(setup, batch.eye_positions[rows], batch.eye_normals[rows],
                                             batch.colors[rows])
        front[rows] = lit_front
        if lit_back is not None:
            if back is None:
                back = front.copy()
            back[rows] = lit_back
    if back is not None:
        # Vertices lit one-sided (or unlit) show the same colour from both sides.
        two_sided = np.zeros(count, dtype=bool)
        for key, indices in groups.items():
            two_sided[indices] = setups[key].lighting and setups[key].model.two_side
        back[~two_sided] = front[~two_sided]
    new = batch.clipped_vertices
    if new.any():  # GL interpolates the lit colours of the vertices a clipped one was made from
        front[new] = mix(front, batch.clip_sources[new], batch.clip_weights[new])
        if back is not None:
            back[new] = mix(back, batch.clip_sources[new], batch.clip_weights[new])
    return front, back


def _clip_mixing(batch: Batch, corners: np.ndarray):
    """For per-vertex lighting of clipped geometry: (E,) the source vertices no kept corner has
    (padded to whole triangles), and (C + E, 3) source corners and weights for every corner
    (the kept ones, then the E added). None when no kept corner was made by clipping."""
    new = batch.clipped_vertices[corners]
    if not new.any():
        return None
    vertex_sources = batch.clip_sources[corners[new]]
    kept_vertices, first = np.unique(corners[~new], return_index=True)
    corner_of = dict(zip(kept_vertices.tolist(), np.flatnonzero(~new)[first].tolist()))
    extra = [v for v in np.unique(vertex_sources).tolist() if v not in corner_of]
    extra += extra[-1:] * (-len(extra) % 3)
    for index, vertex in enumerate(extra):
        corner_of.setdefault(vertex, len(corners) + index)
    total = len(corners) + len(extra)
    sources = np.repeat(np.arange(total)[:, None], 3, axis=1)
    weights = np.tile([1.0, 0.0, 0.0], (total, 1))
    sources[np.flatnonzero(new)] = np.vectorize(corner_of.__getitem__, otypes=[np.int64])(vertex_sources)
    weights[np.flatnonzero(new)] = batch.clip_weights[corners[new]]
    return np.asarray(extra, dtype=np.int64), sources, weights


def shared_points(vertices: np.ndarray, vertex_count: int) -> np.ndarray:
    """(3T,) a mesh point for each corner of ``vertices`` (the corners' GL vertices): one per
    vertex used, numbered in order of vertex. A triangle that names one vertex twice (a strip's
    degenerate joint) gets points of its own: a Blender face cannot repeat a point."""
    used = np.zeros(vertex_count, dtype=bool)
    used[vertices] = True
    rank = np.cumsum(used) - 1
    points = rank[vertices]
    triangles = points.reshape(-1, 3)
    repeated = ((triangles[:, 0] == triangles[:, 1]) | (triangles[:, 1] == triangles[:, 2])
                | (triangles[:, 0] == triangles[:, 2]))
    if repeated.any():
        triangles[repeated] = int(used.sum()) + np.arange(3 * int(repeated.sum())).reshape(-1, 3)
    return points


def _shared_corner_data(batch: Batch, description: SceneDescription, corners: np.ndarray,
                        vertex_world: np.ndarray, world: np.ndarray) -> SharedCornerData:
    """``corner_data``'s result where every corner is lit as its own GL vertex at GL's depths and
    nothing was clipped: corners of one vertex share a mesh point (``shared_points``), and the
    per-vertex fields stay per vertex (the values ``corner_data`` gathers per corner otherwise)."""
    distinct, inverse = setup_groups(batch.vertex_setups)
    front, back = lit_vertex_colors(batch, (distinct, inverse))
    used = np.unique(inverse[corners]) if len(distinct) > 1 else range(min(len(corners), 1))
    materials = None
    if materials_vary([distinct[i] for i in used], batch.setup):
        materials = corner_materials(distinct, inverse[corners])
    vertex_values = {"positions": vertex_world[:, :3], "lit_positions": world,
                     "normals": description.world_normals(batch), "colors": batch.colors, "lit": front,
                     "lit_back": back}
    return SharedCornerData(vertex_values, corners, triangle_count=len(corners) // 3,
                            inverse_w=interpolation_weights(batch, corners, flattened=False), materials=materials,
                            clip_sources=None, clip_weights=None,
                            fog_coordinates=None if batch.fog is None else fog_coordinates(batch.eye_positions)[corners],
                            corner_points=shared_points(corners, len(batch.eye_positions)))


def corner_data(batch: Batch, description: SceneDescription, flat: bool,
                triangle_depths: np.ndarray | None = None, per_fragment: bool = False) -> CornerData:
    """``triangle_depths``: (T,) window depths replacing GL's (see draw_order).
    ``per_fragment`` (Phong mode): a corner's material is the one its glBegin/glEnd block
    started with, as a per-fragment program sees it (a uniform), not its vertex's own."""
    kept = kept_triangles(batch, description) if len(batch.triangles) else np.zeros(0, dtype=bool)
    triangles, provoking = batch.triangles[kept], batch.provoking[kept]
    corners = triangles.reshape(-1)
    corner_depths = None if triangle_depths is None else np.repeat(np.asarray(triangle_depths)[kept], 3)
    # What each corner's lighting comes from: its own vertex, or the provoking one.
    source = np.repeat(provoking, 3) if flat else corners
    mixing = None if flat or per_fragment or batch.clip_sources is None else _clip_mixing(batch, corners)
    # GL lights a vertex at its eye position's x, y, z, not divided by w (glVertex4).
    eye_xyz = np.asarray(batch.eye_positions, dtype=np.float64)[:, :3]
    world = (np.c_[eye_xyz, np.ones(len(eye_xyz))] @ description.eye_to_world.T)[:, :3]
    if corner_depths is None:  # per vertex, then per corner (see corner_eye_positions)
        window, visible = snapped_window(batch, description.viewport)
        eye = _eye_from_window(batch.eye_positions, window, visible, description)
        vertex_world = np.c_[eye, np.ones(len(eye))] @ description.eye_to_world.T
        shareable = not flat and not per_fragment and mixing is None
        if shareable and np.isfinite(vertex_world).all(axis=1)[corners].all():
            return _shared_corner_data(batch, description, corners, vertex_world, world)
        mesh_world = vertex_world[corners]
    else:
        eye = corner_eye_positions(batch, corners, description, corner_depths)
        mesh_world = np.c_[eye, np.ones(len(eye))] @ description.eye_to_world.T
    triangle_count = len(triangles)
    if mixing is not None and len(mixing[0]):
        # The cut-away source vertices, as corners of degenerate triangles (at one kept corner's point).
        extra = mixing[0]
        source = np.concatenate([source, extra])
        mesh_world = np.concatenate([mesh_world, np.repeat(mesh_world[:1], len(extra), axis=0)])
        corners = np.concatenate([corners, extra])
        triangle_count += len(extra) // 3
    normals = description.world_normals(batch)
    front, back = lit_vertex_colors(batch)
    inverse_w = interpolation_weights(batch, corners, flattened=corner_depths is not None)
    materials = None
    setups = batch.block_setups if per_fragment and batch.block_setups else batch.vertex_setups
    distinct, inverse = setup_groups(setups)
    used = np.unique(inverse[source]) if len(distinct) > 1 else range(min(len(source), 1))
    if materials_vary([distinct[i] for i in used], batch.setup):
        materials = corner_materials(distinct, inverse[source])
    # Per vertex (Gouraud) with GL's own depths and nothing clipped, every corner's values are its
    # GL vertex's alone (positions, normals, colours, materials, 1/w, fog): corners of one vertex
    # can be one mesh point. Flat shading (the provoking vertex's values), Phong and clipped or
    # re-depthed corners keep a point per corner.
    points = None
    if not flat and not per_fragment and mixing is None and corner_depths is None and \
            np.isfinite(mesh_world).all():
        points = shared_points(corners, len(batch.eye_positions))
    return CornerData(positions=mesh_world[:, :3], lit_positions=world[source], normals=normals[source],
                      colors=batch.colors[source], lit=front[source],
                      lit_back=None if back is None else back[source], triangle_count=triangle_count,
                      inverse_w=inverse_w, materials=materials,
                      clip_sources=None if mixing is None else mixing[1],
                      clip_weights=None if mixing is None else mixing[2],
                      fog_coordinates=None if batch.fog is None else fog_coordinates(batch.eye_positions)[corners],
                      corner_points=points)
