"""GL 1.x per-vertex lighting (GL 1.5 spec, section 2.14.1), over any number of vertices.

The equation is written as the spec writes it, with the choices Mesa makes where
the spec leaves room or where every implementation departs from its letter:

* the specular term is gated on ``n·VP > 0`` (the LIT instruction), where the
  spec's f_i gates it on ``n·VP != 0``;
* a directional light (w = 0) is never attenuated, but its cone applies (with
  VP the light's unit direction), as the spec's formula has it;
* a positional light's position is divided by its w; the vertex's eye position
  is used without dividing by its w;
* the spot cone test is strict (a point exactly on the cone's edge is dark),
  against the cutoff's cosine rounded to float32 and clamped at 0;
* shininess 0 makes the specular factor 1 wherever ``n·VP > 0``.

Everything is computed in the dtype asked for (float64 or float32); NaN and
infinity are never returned: a colour is clamped to [0, 1] with NaN read as 0.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..gl import matrices
from ..gl.state import FACES, TRACKED_PROPERTIES, LightingSetup, LightSource, Material, Primitive



@dataclass
class LitColors:
    """Clamped lit colours per vertex: RGBA primaries, RGB secondaries (separate specular)."""
    front: np.ndarray
    back: np.ndarray | None = None             # only with two-sided lighting
    front_secondary: np.ndarray | None = None  # only with GL_SEPARATE_SPECULAR_COLOR
    back_secondary: np.ndarray | None = None


def eye_positions(modelview: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Object (N, 4) → eye (N, 4) coordinates."""
    return positions @ modelview.T


def eye_normals(setup: LightingSetup, modelview: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Raw normals → eye space by the inverse transpose, then GL_NORMALIZE or GL_RESCALE_NORMAL.

    Without either, a non-unit normal stays non-unit, as GL lights it."""
    transformed = normals @ matrices.normal_matrix(modelview).T
    if setup.normalize:
        return _normalized(transformed)
    if setup.rescale_normal:
        return transformed * matrices.rescale_factor(modelview)
    return transformed


def material_arrays(setup: LightingSetup, side: str, colors: np.ndarray | None, count: int,
                    dtype) -> dict[str, np.ndarray]:
    """The material of one side as (N, 4) arrays, with colour-material tracking applied."""
    material: Material = setup.front if side == "front" else setup.back
    arrays = {name: np.broadcast_to(np.asarray(getattr(material, name), dtype=dtype), (count, 4))
              for name in ("ambient", "diffuse", "specular", "emission")}
    if setup.color_material is not None and colors is not None:
        face, mode = setup.color_material
        if side in FACES[face]:
            for name in TRACKED_PROPERTIES[mode]:
                arrays[name] = colors.astype(dtype)
    return arrays


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a · b over the last axis (of 3), kept: ``np.sum(a * b, axis=-1, keepdims=True)`` to the
    bit (numpy sums 3 terms left to right too), without the product array and the reduction."""
    return a[..., 0:1] * b[..., 0:1] + a[..., 1:2] * b[..., 1:2] + a[..., 2:3] * b[..., 2:3]


def _normalized(vectors: np.ndarray) -> np.ndarray:
    """Unit vectors; a zero vector stays zero (it has no direction, and must not become NaN)."""
    return _unit(vectors, np.sqrt(_dot(vectors, vectors)))


def _unit(vectors: np.ndarray, length: np.ndarray) -> np.ndarray:
    """``vectors`` divided by their ``length``; 0 where the length is 0 (or NaN)."""
    positive = length > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = vectors / np.where(positive, length, 1)
    np.copyto(unit, 0, where=~positive)
    return unit.astype(vectors.dtype, copy=False)


def _constant_rows(values: np.ndarray) -> np.ndarray:
    """(1, K) where every row of ``values`` is the same broadcast row, else ``values``: a
    material's constants multiply once, not once per vertex, to the same values."""
    return values[:1] if values.ndim == 2 and values.strides[0] == 0 else values


@dataclass
class LightGeometry:
    """Per-vertex quantities of one light that do not depend on the face being lit."""
    to_light: np.ndarray   # VP, unit (N, 3)
    half: np.ndarray       # unit half vector (N, 3)
    strength: np.ndarray   # attenuation × spotlight factor (N, 1)


def light_geometry(light: LightSource, setup: LightingSetup, eye: np.ndarray, dtype) -> LightGeometry:
    count = eye.shape[0]
    vertex = eye[:, :3]
    one = dtype(1.0)
    position = np.asarray(light.position, dtype=dtype)
    strength = np.ones((count, 1), dtype=dtype)
    if light.is_directional:
        to_light = np.broadcast_to(_normalized(position[:3]), (count, 3))
    else:
        offset = position[:3] / position[3] - vertex
        distance = np.sqrt(_dot(offset, offset))
        # A vertex exactly at the light has no direction to it: no diffuse or specular
        # (and no cone), as in Mesa; the distance still attenuates.
        to_light = _unit(offset, distance)
        if light.is_attenuated:
            denominator = (dtype(light.constant_attenuation) + dtype(light.linear_attenuation) * distance
                           + dtype(light.quadratic_attenuation) * distance * distance)
            with np.errstate(divide="ignore"):
                strength = np.minimum(one / denominator, np.finfo(dtype).max)
    if light.is_spot:
        direction = _normalized(np.asarray(light.spot_direction, dtype=dtype))
        spot_dot = -(to_light @ direction)[:, None]
        with np.errstate(invalid="ignore", divide="ignore"):
            cone = np.where(spot_dot > dtype(light.spot_cos_cutoff),
                            np.power(np.maximum(spot_dot, 0), dtype(light.spot_exponent)), 0)
        strength = strength * cone.astype(dtype)
    if setup.model.local_viewer:
        # A vertex at the eye has no direction to the eye: no highlight there, as in Mesa.
        at_eye = ~np.any(vertex != 0, axis=1, keepdims=True)
        half = np.where(at_eye, 0, _normalized(to_light - _normalized(vertex))).astype(dtype)
    else:
        half = _normalized(to_light + np.asarray((0.0, 0.0, 1.0), dtype=dtype))
    return LightGeometry(to_light, half, strength)


def _light_side(setup: LightingSetup, side: str, geometries: list[tuple[LightSource, LightGeometry]],
                normal: np.ndarray, colors: np.ndarray | None, dtype) -> tuple[np.ndarray, np.ndarray]:
    """Unclamped (ambient + emission + diffuse) RGBA and specular RGB for one face."""
    count = normal.shape[0]
    material = {name: _constant_rows(values)
                for name, values in material_arrays(setup, side, colors, count, dtype).items()}
    shininess = dtype((setup.front if side == "front" else setup.back).shininess)
    scene_ambient = np.asarray(setup.model.ambient[:3], dtype=dtype)
    base = material["emission"][:, :3] + scene_ambient * material["ambient"][:, :3]
    specular_sum = np.zeros((count, 3), dtype=dtype)
    for light, geometry in geometries:
        n_dot_l = _dot(normal, geometry.to_light)
        n_dot_h = _dot(normal, geometry.half)
        diffuse_factor = np.maximum(n_dot_l, 0)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            if shininess == 0:
                specular_factor = np.ones_like(n_dot_h)
            else:
                # Over-long normals give n·h > 1 and can overflow: saturate instead, so that
                # a light whose strength is 0 contributes 0, not inf·0 = NaN.
                specular_factor = np.minimum(np.power(np.maximum(n_dot_h, 0), shininess),
                                             np.finfo(dtype).max)
        specular_factor = np.where(n_dot_l > 0, specular_factor, 0).astype(dtype)
        ambient = np.asarray(light.ambient[:3], dtype=dtype) * material["ambient"][:, :3]
        diffuse = np.asarray(light.diffuse[:3], dtype=dtype) * material["diffuse"][:, :3]
        specular = np.asarray(light.specular[:3], dtype=dtype) * material["specular"][:, :3]
        with np.errstate(invalid="ignore", over="ignore"):
            base = base + geometry.strength * (ambient + diffuse_factor * diffuse)
            specular_sum = specular_sum + geometry.strength * specular_factor * specular
    alpha = np.broadcast_to(material["diffuse"][:, 3:4], (count, 1))
    return np.concatenate([np.broadcast_to(base, (count, 3)), alpha], axis=1), specular_sum


def _clamp(color: np.ndarray) -> np.ndarray:
    return np.clip(np.nan_to_num(color, nan=0.0, posinf=1.0, neginf=0.0), 0.0, 1.0)


def light_vertices(setup: LightingSetup, eye: np.ndarray, normal: np.ndarray,
                   colors: np.ndarray | None = None, dtype=np.float64) -> LitColors:
    """Lit colours of N vertices given eye positions (N, 4) and eye normals (N, 3).

    ``colors`` are the vertices' current colours, read where GL_COLOR_MATERIAL tracks them."""
    dtype = np.dtype(dtype).type
    eye = np.asarray(eye, dtype=dtype)
    normal = np.asarray(normal, dtype=dtype)
    colors = None if colors is None else np.asarray(colors, dtype=dtype)
    geometries = [(light, light_geometry(light, setup, eye, dtype)) for _, light in setup.enabled_lights]
    separate = setup.model.separate_specular

    def side_colors(side: str, side_normal: np.ndarray):
        base, specular = _light_side(setup, side, geometries, side_normal, colors, dtype)
        if separate:
            return _clamp(base), _clamp(specular)
        base[:, :3] = base[:, :3] + specular
        return _clamp(base), None

    front, front_secondary = side_colors("front", normal)
    lit = LitColors(front=front, front_secondary=front_secondary)
    if setup.model.two_side:
        lit.back, lit.back_secondary = side_colors("back", -normal)
    return lit


def shade_primitive(primitive: Primitive, dtype=np.float64) -> LitColors:
    """Lit colours for every vertex of a recorded glBegin/glEnd, each with the setup it was given.

    With lighting off a vertex keeps its current colour (clamped), as in GL. Where some
    vertices are lit two-sided and others not, the others' back colour is their front."""
    count = primitive.positions.shape[0]
    eye = eye_positions(primitive.modelview, primitive.positions)
    front = np.zeros((count, 4), dtype=dtype)
    parts = []
    for index, setup in enumerate(primitive.setups):
        rows = primitive.setup_index == index
        if not setup.lighting:
            front[rows] = _clamp(primitive.colors[rows])
            continue
        normals = eye_normals(setup, primitive.modelview, primitive.normals[rows])
        lit = light_vertices(setup, eye[rows], normals, primitive.colors[rows], dtype)
        front[rows] = lit.front
        parts.append((rows, lit))
    result = LitColors(front)
    if any(lit.back is not None for _, lit in parts):
        result.back = front.copy()
    if any(lit.front_secondary is not None for _, lit in parts):
        result.front_secondary = np.zeros((count, 3), dtype=dtype)
        result.back_secondary = np.zeros((count, 3), dtype=dtype)
    for rows, lit in parts:
        if lit.back is not None:
            result.back[rows] = lit.back
        if lit.front_secondary is not None:
            result.front_secondary[rows] = lit.front_secondary
            result.back_secondary[rows] = lit.front_secondary if lit.back_secondary is None else lit.back_secondary
    return result
