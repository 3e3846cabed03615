"""What one frame of a GL program drew, in the form the Blender side builds from.

The interpreter's GLUT library hands over a ``Frame`` (the primitives recorded
while display() ran, plus window, viewport, clear colour and the viewing
transform); ``describe(frame)`` groups its filled geometry by GL state into
``Batch``es of triangles, split as GL splits them.

Coordinates: GL lights and shades in eye space. Blender wants a world, so the
description also gives world coordinates: world = view⁻¹ · eye, where ``view`` is
the viewing transform the script set (gluLookAt), or the identity when it set
none. ``view`` is rigid, so lighting in world space equals lighting in eye space.
Normals are the vectors GL's equation uses (inverse transpose of the modelview,
then GL_NORMALIZE / GL_RESCALE_NORMAL if enabled), never renormalised otherwise.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..gl.enums import GL_QUADS
from ..gl.state import Fog, LightingSetup, Primitive
from ..lighting.equation import eye_normals, eye_positions
from .clipping import clip_triangles, goes_through_mesa_clipper, mix, mixes_depth_test, planes_in_force
from .triangulate import rasterised_triangles, triangulate


@dataclass
class Frame:
    """One frame as the program drew it (produced by the GLUT library)."""
    primitives: list[Primitive]
    window_size: tuple[int, int]
    viewport: tuple[int, int, int, int]
    clear_color: tuple[float, float, float, float]
    view: np.ndarray | None = None      # world → eye, from gluLookAt; None when the script set none
    label: str = ""                     # which events led to this frame ("after 3 clicks")


@dataclass
class Batch:
    """Triangles drawn under one lighting setup, shade model, front face and cull state."""
    setup: LightingSetup                  # the lighting state in force (lights in eye space)
    shade_model: int
    front_face: int
    cull_face: int | None
    projection: np.ndarray                # (4, 4) in force when drawn
    eye_positions: np.ndarray             # (V, 4) eye coordinates, w not divided
    eye_normals: np.ndarray               # (V, 3) the normals GL's equation uses, eye space
    colors: np.ndarray                    # (V, 4) current colour of each vertex (colour material, unlit)
    vertex_setups: list[LightingSetup]    # (V,) the setup each vertex was given (glMaterial in begin/end)
    triangles: np.ndarray                 # (T, 3) indices into the vertices, GL's winding
    provoking: np.ndarray                 # (T,) provoking vertex of each triangle (flat shading)
    depth_test: bool = False              # GL_DEPTH_TEST on when drawn
    draw_order: np.ndarray | None = None  # (T,) position of each triangle in the frame's drawing order
    sources: list[tuple] = field(default_factory=list)  # (file, line, column) of each glBegin
    # (V,) the setup of the first vertex of each vertex's glBegin/glEnd block: what a per-fragment
    # program sees as its material uniform (Phong mode); empty when not recorded.
    block_setups: list[LightingSetup] = field(default_factory=list)
    # User clip planes (clipping.py): vertices made on the planes' edges interpolate three original
    # vertices of the batch. (V, 3) the vertices each vertex interpolates (itself three times when it
    # is original) and (V, 3) their weights; None when nothing in the batch was clipped.
    clip_sources: np.ndarray | None = None
    clip_weights: np.ndarray | None = None
    clip_weight_slack: np.ndarray | None = None  # (V, 3) float32 rounding's bound on the weights (clipping.py)
    fog: Fog | None = None                # the fog it was drawn with (GL_FOG on); None: none
    blend: str | None = None              # "ALPHA" or "ADD": drawn blended (gl_blend); None: opaque

    @property
    def clipped_vertices(self) -> np.ndarray:
        """(V,) bool: the vertices made by clipping."""
        if self.clip_sources is None:
            return np.zeros(len(self.eye_positions), dtype=bool)
        return self.clip_weights[:, 0] != 1.0


@dataclass
class SceneDescription:
    window_size: tuple[int, int]
    viewport: tuple[int, int, int, int]
    clear_color: tuple[float, float, float, float]
    projection: np.ndarray                # the projection of the last batch drawn (the camera's)
    view: np.ndarray                      # world → eye (identity when the script set none)
    batches: list[Batch]
    unlit_primitives: list[Primitive]     # points and lines: recorded, not lit
    unlit_draw_order: list[int] = field(default_factory=list)  # one per unlit primitive, same numbering
    label: str = ""
    mixes_depth_test: bool = False  # drawn with and without the depth test (clipping.mixes_depth_test)

    @property
    def eye_to_world(self) -> np.ndarray:
        return np.linalg.inv(self.view)

    def world_positions(self, batch: Batch) -> np.ndarray:
        """(V, 3) world coordinates (divided by w)."""
        eye = batch.eye_positions
        return (eye @ self.eye_to_world.T)[:, :3] / eye[:, 3:4]

    def world_normals(self, batch: Batch) -> np.ndarray:
        """(V, 3) the normals GL uses, rotated into the world (the view is rigid)."""
        return batch.eye_normals @ self.eye_to_world[:3, :3].T


def _is_rigid(matrix: np.ndarray) -> bool:
    rotation = matrix[:3, :3].astype(np.float64)
    return (np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-5)
            and np.allclose(matrix[3], (0.0, 0.0, 0.0, 1.0)) and np.linalg.det(rotation) > 0)


def _batch_key(primitive: Primitive, setup: LightingSetup) -> tuple:
    return (id(setup), primitive.shade_model, primitive.front_face, primitive.cull_face,
            primitive.depth_test, primitive.projection.tobytes(), primitive.fog,
            primitive.blend)


def _unclipped_parts_name_themselves(parts: dict) -> None:
    """An unclipped part's vertices interpolate themselves alone: sources itself, weights (1, 0, 0)."""
    offset = 0
    for index, eye in enumerate(parts["eye"]):
        count = len(eye)
        if parts["clip_sources"][index] is None:
            parts["clip_sources"][index] = np.repeat(np.arange(count)[:, None], 3, axis=1) + offset
            parts["clip_weights"][index] = np.tile([1.0, 0.0, 0.0], (count, 1))
            parts["clip_slack"][index] = np.zeros((count, 3))
        offset += count


def describe(frame: Frame, split=rasterised_triangles) -> SceneDescription:
    """Groups a frame's filled primitives into batches of GL-split triangles.

    ``split`` is how a primitive becomes triangles: as llvmpipe draws it (the default,
    what Blender must show) or ``triangulate.triangulate``, as feedback reports it."""
    view = frame.view if frame.view is not None and _is_rigid(frame.view) else np.eye(4)
    grouped: dict[tuple, dict] = {}
    unlit: list[Primitive] = []
    unlit_order: list[int] = []
    projection = np.eye(4)
    drawn = 0  # triangles and unlit primitives so far: the frame's drawing order
    mixed = mixes_depth_test(frame.primitives)
    for primitive in frame.primitives:
        count = primitive.positions.shape[0]
        triangles, provoking = split(primitive.mode, count)
        if len(triangles) == 0:
            if count:
                unlit.append(primitive)
                unlit_order.append(drawn)
                drawn += 1
            continue
        projection = primitive.projection
        eye = eye_positions(primitive.modelview, primitive.positions)
        normals = np.empty((count, 3))
        if len(primitive.setups) == 1:  # the common case: one setup for the whole primitive
            normals[:] = eye_normals(primitive.setups[0], primitive.modelview, primitive.normals)
            vertex_setups = primitive.setups * count
        else:
            for index, setup in enumerate(primitive.setups):
                rows = primitive.setup_index == index
                normals[rows] = eye_normals(setup, primitive.modelview, primitive.normals[rows])
            vertex_setups = [primitive.setups[i] for i in primitive.setup_index.tolist()]
        colors = primitive.colors
        sources = weights = slack = None
        planes = planes_in_force(primitive, eye, mixed)
        if split is rasterised_triangles and primitive.mode == GL_QUADS and goes_through_mesa_clipper(primitive, eye):
            triangles, provoking = triangulate(primitive.mode, count)  # the pipeline's split
        if planes is not None:
            clipped = clip_triangles(eye, triangles, provoking, planes, primitive.projection)
            triangles, provoking = clipped.triangles, clipped.provoking
            # New vertices carry the interpolated position, normal and colour (what per-fragment
            # shading interpolates); their lit colour is the mix of their sources' (corner_data).
            eye = np.concatenate([eye, clipped.eye])
            normals = np.concatenate([normals, mix(normals, clipped.sources, clipped.weights)])
            colors = np.concatenate([colors, mix(colors, clipped.sources, clipped.weights)])
            # A new vertex takes the setup of its triangle's provoking vertex (the triangle's batch).
            vertex_setups += [vertex_setups[v] for v in clipped.new_provoking]
            sources = np.concatenate([np.repeat(np.arange(count)[:, None], 3, axis=1), clipped.sources])
            weights = np.concatenate([np.tile([1.0, 0.0, 0.0], (count, 1)), clipped.weights])
            slack = np.concatenate([np.zeros((count, 3)), clipped.weight_slack])
            count = len(eye)
        order = np.arange(drawn, drawn + len(triangles))
        drawn += len(triangles)
        # A triangle belongs to the batch of its provoking vertex's setup.
        for setup_index, setup in enumerate(primitive.setups):
            chosen = primitive.setup_index[provoking] == setup_index
            if not chosen.any():
                continue
            key = _batch_key(primitive, setup)
            parts = grouped.setdefault(key, {"primitive": primitive, "setup": setup, "eye": [],
                                             "normals": [], "colors": [], "setups": [],
                                             "triangles": [], "provoking": [], "sources": [],
                                             "order": [], "count": 0, "block_setups": [],
                                             "clip_sources": [], "clip_weights": [], "clip_slack": [],
                                             "clipped": False})
            offset = parts["count"]
            parts["eye"].append(eye)
            parts["normals"].append(normals)
            parts["colors"].append(colors)
            # Unclipped parts name themselves (made only if some part of the batch was clipped).
            parts["clip_sources"].append(None if sources is None else sources + offset)
            parts["clip_weights"].append(weights)
            parts["clip_slack"].append(slack)
            parts["clipped"] |= sources is not None
            parts["setups"] += vertex_setups
            parts["block_setups"] += [vertex_setups[0]] * count
            parts["triangles"].append(triangles[chosen] + offset)
            parts["provoking"].append(provoking[chosen] + offset)
            parts["order"].append(order[chosen])
            parts["sources"].append(primitive.position)
            parts["count"] += count
    batches = []
    for parts in grouped.values():
        primitive = parts["primitive"]
        if parts["clipped"]:
            _unclipped_parts_name_themselves(parts)
        batches.append(Batch(
            setup=parts["setup"], shade_model=primitive.shade_model, front_face=primitive.front_face,
            cull_face=primitive.cull_face, projection=primitive.projection,
            eye_positions=np.concatenate(parts["eye"]), eye_normals=np.concatenate(parts["normals"]),
            colors=np.concatenate(parts["colors"]).astype(np.float64), vertex_setups=parts["setups"],
            block_setups=parts["block_setups"],
            triangles=np.concatenate(parts["triangles"]), provoking=np.concatenate(parts["provoking"]),
            sources=parts["sources"], depth_test=primitive.depth_test, fog=primitive.fog,
            blend=primitive.blend,
            draw_order=np.concatenate(parts["order"]),
            clip_sources=np.concatenate(parts["clip_sources"]) if parts["clipped"] else None,
            clip_weights=np.concatenate(parts["clip_weights"]) if parts["clipped"] else None,
            clip_weight_slack=np.concatenate(parts["clip_slack"]) if parts["clipped"] else None))
    return SceneDescription(window_size=frame.window_size, viewport=frame.viewport,
                            clear_color=frame.clear_color, projection=projection, view=view,
                            batches=batches, unlit_primitives=unlit, unlit_draw_order=unlit_order,
                            label=frame.label, mixes_depth_test=mixed)
