"""Vertices on a light's terminator, where float32 rounding alone decides GL's specular gate.

GL adds a light's specular term only where n·VP > 0 (Mesa: the LIT instruction). At a
vertex whose n·VP is zero in exact arithmetic but whose inputs are rounded (a rotated
normal, a normalised light direction), the float32 result is a few units of roundoff
either side of 0, and its sign is the rounding's choice, not the equation's: the whole
specular term, (n·h)^shininess × strength × specular, appears or not. No evaluation
order is the right one. Mesa itself lights in object space where it can and in eye space
where its light.c sets ``_NeedEyeCoords`` (a positional or spot light, a local viewer,
separate specular, a modelview that is not length-preserving), so one vertex under one
light flips when an unrelated black positional light is enabled (``tests/test_terminator.py``
pins it), and its LLVM vertex program rounds as the CPU's features allow (GALLIUM_NOSSE=1
changes the rounding); Blender's node groups work in world space, with their own rounding. Such vertices cannot be drawn as Mesa draws them
by any fixed rule, so the import names them in a warning instead of drawing them
silently wrong.

A vertex is on the terminator when |n·VP| is within ``ROUNDING`` (eight units of float32
roundoff, as ``addon.reference.agreement.float32_rounding_bound`` allows a dot product,
times the normal's length) and some term of the dot product is non-zero (all terms zero is
an exact 0 in every implementation: no specular, nothing to choose); it is reported only
where the specular the sign decides is visible, half an 8-bit level or more.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..gl.state import LightingSetup, Primitive
from .equation import eye_normals, eye_positions, light_geometry, material_arrays

ROUNDING = 8 * 2.0 ** -24
VISIBLE = 0.5 / 255


@dataclass(frozen=True)
class TerminatorVertex:
    """One vertex whose specular from one light hangs on the rounding of n·VP."""
    light: int                 # GL light index (0 for GL_LIGHT0)
    object_position: tuple     # (x, y, z) as glVertex gave it
    n_dot_l: float             # n·VP in float64 from the float32 inputs
    specular: float            # the largest channel of the specular the sign decides


def _side_specular(setup: LightingSetup, side: str, light, geometry, normal: np.ndarray,
                   colors: np.ndarray | None) -> np.ndarray:
    """(N,) the largest channel of the specular term this light would add on one face."""
    material = material_arrays(setup, side, colors, normal.shape[0], np.float64)
    shininess = (setup.front if side == "front" else setup.back).shininess
    n_dot_h = np.sum(normal * geometry.half, axis=1)
    with np.errstate(over="ignore", invalid="ignore"):
        factor = np.ones_like(n_dot_h) if shininess == 0 else np.power(np.maximum(n_dot_h, 0.0), shininess)
    colour = np.abs(np.asarray(light.specular[:3]) * material["specular"][:, :3]).max(axis=1)
    return np.nan_to_num(np.abs(geometry.strength[:, 0]) * factor * colour, nan=0.0, posinf=1.0)


def terminator_vertices(setup: LightingSetup, eye: np.ndarray, normals: np.ndarray,
                        colors: np.ndarray | None = None) -> list[tuple[int, int, float, float]]:
    """(row, light index, n·VP, specular) for each vertex (eye positions (N, 4), eye normals
    (N, 3)) and enabled light whose visible specular hangs on the sign of n·VP."""
    if not setup.lighting:
        return []
    eye = np.asarray(eye, dtype=np.float64)
    normals = np.asarray(normals, dtype=np.float64)
    bound = ROUNDING * np.linalg.norm(normals, axis=1)
    found = []
    for index, light in setup.enabled_lights:
        geometry = light_geometry(light, setup, eye, np.float64)
        terms = normals * geometry.to_light
        n_dot_l = terms.sum(axis=1)
        candidates = (np.abs(n_dot_l) <= bound) & np.any(terms != 0, axis=1)
        if not candidates.any():
            continue
        specular = _side_specular(setup, "front", light, geometry, normals, colors)
        if setup.model.two_side:  # the back face is lit with -n: the same tie, its own material
            specular = np.maximum(specular, _side_specular(setup, "back", light, geometry, -normals, colors))
        for row in np.flatnonzero(candidates & (specular >= VISIBLE)):
            found.append((int(row), index, float(n_dot_l[row]), float(specular[row])))
    return found


def primitive_terminator(primitive: Primitive) -> list[TerminatorVertex]:
    """The terminator vertices of one recorded glBegin/glEnd, each vertex and light once."""
    eye = eye_positions(primitive.modelview, primitive.positions.astype(np.float64))
    found: list[TerminatorVertex] = []
    for index, setup in enumerate(primitive.setups):
        rows = np.flatnonzero(primitive.setup_index == index)
        if not setup.lighting or not rows.size:
            continue
        normals = eye_normals(setup, primitive.modelview, primitive.normals[rows].astype(np.float64))
        colors = primitive.colors[rows].astype(np.float64)
        for row, light, n_dot_l, specular in terminator_vertices(setup, eye[rows], normals, colors):
            position = tuple(float(v) for v in primitive.positions[rows[row], :3])
            found.append(TerminatorVertex(light, position, n_dot_l, specular))
    return merged_vertices(found)


SCREEN_ROWS = 1 << 16   # rows the screen lights at once (its temporaries stay in the caches)


def primitives_to_check(primitives: list[Primitive]) -> list[bool]:
    """Per primitive, whether ``primitive_terminator`` could find a vertex in it: a cheap screen
    that lights the primitives sharing a setup and a modelview together (one numpy pass instead
    of one per primitive and light) and keeps every vertex with |n·VP| within twice ``ROUNDING``'s
    bound. False only where no vertex is that close, so the exact test, run on the rest, finds
    what it would find on every primitive: twice the bound absorbs the float64 rounding of
    lighting the rows in other groupings and another order of operations (|n·(P − V)| against
    the bound times |P − V|), about 1e-16 relative against a bound of 5e-7·|n|."""
    flagged = [False] * len(primitives)
    groups: dict[tuple, list] = {}
    for number, primitive in enumerate(primitives):
        for index, setup in enumerate(primitive.setups):
            if setup.lighting and setup.enabled_lights:
                key = (id(setup), primitive.modelview.tobytes())
                groups.setdefault(key, [setup, primitive.modelview, []])[2].append((number, index))
    for setup, modelview, members in groups.values():
        start = 0
        while start < len(members):
            slab, rows = [], 0
            while start < len(members) and (not slab or rows < SCREEN_ROWS):
                number, index = members[start]
                primitive = primitives[number]
                selected = primitive.setup_index == index if len(primitive.setups) > 1 else slice(None)
                slab.append((number, primitive.positions[selected], primitive.normals[selected]))
                rows += len(slab[-1][1])
                start += 1
            near = _near_terminator(setup, modelview, np.concatenate([entry[1] for entry in slab]),
                                    np.concatenate([entry[2] for entry in slab]))
            offset = 0
            for number, positions, _normals in slab:
                if near[offset:offset + len(positions)].any():
                    flagged[number] = True
                offset += len(positions)
    return flagged


def _near_terminator(setup: LightingSetup, modelview: np.ndarray, positions: np.ndarray,
                     normals: np.ndarray) -> np.ndarray:
    """(N,) whether a vertex's |n·VP| is within twice the terminator's bound under some light:
    |n·(P − V)| ≤ 2 bound |P − V| for a positional light, on coordinate rows (contiguous)."""
    eye = np.ascontiguousarray((positions.astype(np.float64) @ modelview.T)[:, :3].T)
    normals = eye_normals(setup, modelview, normals.astype(np.float64))
    nx, ny, nz = np.ascontiguousarray(normals.T)
    bound = 2 * ROUNDING * np.sqrt(nx * nx + ny * ny + nz * nz)
    near = np.zeros(len(normals), dtype=bool)
    with np.errstate(all="ignore"):
        for _index, light in setup.enabled_lights:
            position = np.asarray(light.position, dtype=np.float64)
            if light.is_directional:
                lx, ly, lz = position[:3] / np.sqrt(position[:3] @ position[:3])
                n_dot_l, scale = nx * lx + ny * ly + nz * lz, bound
            else:
                ox, oy, oz = (position[axis] / position[3] - eye[axis] for axis in range(3))
                n_dot_l = nx * ox + ny * oy + nz * oz
                scale = bound * np.sqrt(ox * ox + oy * oy + oz * oz)
            # NaN (a vertex at the light, a zero direction) is left to the exact test
            near |= ~(np.abs(n_dot_l) > scale)
    return near


def merged_vertices(vertices: list[TerminatorVertex]) -> list[TerminatorVertex]:
    """Each (light, object position) once, with its largest specular (a vertex strips repeat)."""
    found: dict[tuple, TerminatorVertex] = {}
    for vertex in vertices:
        key = (vertex.light, vertex.object_position)
        if key not in found or vertex.specular > found[key].specular:
            found[key] = vertex
    return list(found.values())


def terminator_warning(vertices: list[TerminatorVertex]) -> str | None:
    """The import report's line for one draw's terminator vertices (None: there are none)."""
    if not vertices:
        return None
    worst = max(vertices, key=lambda vertex: vertex.specular)
    lights = ", ".join(f"GL_LIGHT{light}" for light in sorted({vertex.light for vertex in vertices}))
    x, y, z = worst.object_position
    count = len({vertex.object_position for vertex in vertices})
    return (f"{count} {'vertices' if count > 1 else 'vertex'} on the terminator of {lights}: n·L is within float32 "
            f"rounding of 0 (|n·L| ≤ {ROUNDING:.1e}) and GL adds the specular term only where n·L > 0, so "
            f"rounding alone decides whether up to {worst.specular:.3g} ({worst.specular * 255:.0f} levels) of "
            f"specular is added there (Mesa's own choice changes with unrelated state); the image may differ "
            f"from Mesa's around them, most at the vertex ({x:.6g}, {y:.6g}, {z:.6g}) "
            f"(GL_LIGHT{worst.light}, n·L = {worst.n_dot_l:.2e})")
