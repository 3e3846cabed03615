"""freeglut 3.4's shape geometry: vertex and normal tables and the index lists it draws.

freeglut builds float tables (``GLfloat``) with C's mixed float/double arithmetic
and draws them with glDrawArrays/glDrawElements.  Each function here returns
``(positions, normals, parts)``: float32 (N, 3) arrays and a list of
``(mode, indices)``, one per draw call, in freeglut's order.  The arithmetic is
done in float32 where freeglut's is, step by step, so the tables are bit-equal.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from ....gl.enums import GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_TRIANGLE_STRIP, GL_TRIANGLES
from .drawing import float32

Geometry = tuple[np.ndarray, np.ndarray, list[tuple[int, list[int]]]]
EMPTY: Geometry = (np.zeros((0, 3), np.float32), np.zeros((0, 3), np.float32), [])

# glDrawElements takes GLushort indices: freeglut's index arithmetic wraps at 2^16.
USHORT = 0x10000


def _ushort(indices) -> list[int]:
    return [index % USHORT for index in indices]


# -- the circle table (fghCircleTable) ------------------------------------------------------

@functools.lru_cache(maxsize=64)
def circle_table(n: int, half_circle: bool) -> tuple[np.ndarray, np.ndarray]:
    """sin and cos of |n| + 1 angles around the circle (or half circle); a negative n
    runs the other way.  The angle step is float, ``angle * i`` is float, the sine is
    libm's double one rounded back to float."""
    size = abs(n)
    step = float32(float32(1 if half_circle else 2) * float32(math.pi)) / float32(n if n != 0 else 1)
    sines = np.zeros(size + 1, np.float32)
    cosines = np.zeros(size + 1, np.float32)
    sines[0], cosines[0] = 0.0, 1.0
    for i in range(1, size):
        angle = float(float32(step * float32(i)))
        sines[i] = math.sin(angle)
        cosines[i] = math.cos(angle)
    if half_circle:
        sines[size], cosines[size] = 0.0, -1.0
    else:
        sines[size], cosines[size] = sines[0], cosines[0]
    return sines, cosines


# -- sphere, cone, cylinder, torus ----------------------------------------------------------

def sphere(radius: float, slices: int, stacks: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices of fghGenerateSphere: the top pole, (stacks - 1) rings of ``slices``, the
    bottom pole.  ``radius`` is already a float32 value."""
    r = float32(radius)
    sin1, cos1 = circle_table(-slices, False)
    sin2, cos2 = circle_table(stacks, True)
    rows = stacks - 1
    x = (cos1[None, :slices] * sin2[1:stacks, None]).reshape(-1)
    y = (sin1[None, :slices] * sin2[1:stacks, None]).reshape(-1)
    z = np.repeat(cos2[1:stacks], slices)
    normals = np.empty((rows * slices + 2, 3), np.float32)
    normals[0] = (0.0, 0.0, 1.0)
    normals[1:-1, 0], normals[1:-1, 1], normals[1:-1, 2] = x, y, z
    normals[-1] = (0.0, 0.0, -1.0)
    positions = normals * r
    positions[0] = (0.0, 0.0, r)
    positions[-1] = (0.0, 0.0, -r)
    return positions, normals


def solid_sphere(radius: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 2:
        return EMPTY
    positions, normals = sphere(radius, slices, stacks)
    last = len(positions) - 1
    strips = [[index for j in range(slices) for index in (j + 1, 0)] + [1, 0]]
    for i in range(stacks - 2):
        offset = 1 + i * slices
        strips.append([index for j in range(slices) for index in (offset + j + slices, offset + j)]
                      + [offset + slices, offset])
    offset = 1 + (stacks - 2) * slices
    strips.append([index for j in range(slices) for index in (last, offset + j)] + [last, offset])
    return positions, normals, [(GL_TRIANGLE_STRIP, _ushort(strip)) for strip in strips]


def wire_sphere(radius: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 2:
        return EMPTY
    positions, normals = sphere(radius, slices, stacks)
    last = len(positions) - 1
    parts = [(GL_LINE_STRIP, _ushort([0] + [1 + i + j * slices for j in range(stacks - 1)] + [last]))
             for i in range(slices)]
    parts += [(GL_LINE_LOOP, _ushort([1 + i * slices + j for j in range(slices)]))
              for i in range(stacks - 1)]
    return positions, normals, parts


def _rings(slices: int, rings) -> tuple[np.ndarray, np.ndarray]:
    """Rings of ``slices`` vertices around the circle table, one per ``(radius, z,
    normal_xy, normal_z)``: the normal is (cos * normal_xy, sin * normal_xy, normal_z),
    or (0, 0, normal_z) on a cap ring (normal_xy None)."""
    sines, cosines = circle_table(-slices, False)
    sines, cosines = sines[:slices], cosines[:slices]
    position_rows, normal_rows = [], []
    for radius, z, normal_xy, normal_z in rings:
        ring = np.empty((slices, 3), np.float32)
        ring[:, 0], ring[:, 1], ring[:, 2] = cosines * radius, sines * radius, z
        normal = np.empty((slices, 3), np.float32)
        if normal_xy is None:
            normal[:] = (0.0, 0.0, normal_z)
        else:
            normal[:, 0], normal[:, 1], normal[:, 2] = cosines * normal_xy, sines * normal_xy, normal_z
        position_rows.append(ring)
        normal_rows.append(normal)
    return np.concatenate(position_rows), np.concatenate(normal_rows)


def cone(base: float, height: float, slices: int, stacks: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices of fghGenerateCone: the base centre, the base ring (normal -z), then
    stacks + 1 side rings from the base to the apex."""
    base, height = float32(base), float32(height)
    z_step = height / float32(stacks)
    r_step = base / float32(stacks)
    # height * height is float; the square root and the division are double (in C: a
    # cone of base and height 0 divides 0 by 0, so its side normals are NaN).
    length = np.float64(math.sqrt(float(height * height + base * base)))
    cos_n = float32(np.float64(height) / length)
    sin_n = float32(np.float64(base) / length)
    rings = [(base, float32(0.0), None, -1.0)]
    z, r = float32(0.0), base
    for _ in range(stacks + 1):
        rings.append((r, z, cos_n, sin_n))
        z = float32(z + z_step)
        r = float32(r - r_step)
    ring_positions, ring_normals = _rings(slices, rings)
    positions = np.concatenate([np.zeros((1, 3), np.float32), ring_positions])
    normals = np.concatenate([np.array([[0.0, 0.0, -1.0]], np.float32), ring_normals])
    return positions, normals


def _base_and_side_strips(slices: int, stacks: int) -> list[list[int]]:
    """The cone's and cylinder's strips (vertex 0 the base centre, then rings of ``slices``):
    the base fan as a strip through the centre, then one strip per stack between
    consecutive side rings."""
    strips = [[index for j in range(slices) for index in (0, j + 1)] + [0, 1]]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        strips.append([index for j in range(slices) for index in (offset + j, offset + j + slices)]
                      + [offset, offset + slices])
    return strips


def _side_wires(slices: int, stacks: int, loops: int):
    """The wire cone's and cylinder's lines: one segment per slice from the first side ring
    to the last, and a loop around each of the first ``loops`` side rings."""
    lines = [index for i in range(slices)
             for index in (1 + i + slices, 1 + i + (stacks + 1) * slices)]
    parts = [(GL_LINES, _ushort(lines))]
    parts += [(GL_LINE_LOOP, _ushort([1 + (i + 1) * slices + j for j in range(slices)]))
              for i in range(loops)]
    return parts


def solid_cone(base: float, height: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 1:
        return EMPTY
    positions, normals = cone(base, height, slices, stacks)
    strips = _base_and_side_strips(slices, stacks)
    return positions, normals, [(GL_TRIANGLE_STRIP, _ushort(strip)) for strip in strips]


def wire_cone(base: float, height: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 1:
        return EMPTY
    positions, normals = cone(base, height, slices, stacks)
    return positions, normals, _side_wires(slices, stacks, stacks)


def cylinder(radius: float, height: float, slices: int, stacks: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices of fghGenerateCylinder: bottom centre, bottom ring (normal -z), stacks + 1
    side rings, top ring (normal +z), top centre."""
    radius, height = float32(radius), float32(height)
    z_step = height / float32(stacks)
    rings = [(radius, float32(0.0), None, -1.0)]
    z = float32(0.0)
    for _ in range(stacks + 1):
        rings.append((radius, z, float32(1.0), 0.0))
        z = float32(z + z_step)
    z = float32(z - z_step)
    rings.append((radius, z, None, 1.0))
    ring_positions, ring_normals = _rings(slices, rings)
    positions = np.concatenate([np.zeros((1, 3), np.float32), ring_positions,
                                np.array([[0.0, 0.0, height]], np.float32)])
    normals = np.concatenate([np.array([[0.0, 0.0, -1.0]], np.float32), ring_normals,
                              np.array([[0.0, 0.0, 1.0]], np.float32)])
    return positions, normals


def solid_cylinder(radius: float, height: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 1:
        return EMPTY
    positions, normals = cylinder(radius, height, slices, stacks)
    last = len(positions) - 1
    strips = _base_and_side_strips(slices, stacks)
    offset = 1 + (stacks + 2) * slices
    strips.append([index for j in range(slices) for index in (offset + j, last)] + [offset, last])
    return positions, normals, [(GL_TRIANGLE_STRIP, _ushort(strip)) for strip in strips]


def wire_cylinder(radius: float, height: float, slices: int, stacks: int) -> Geometry:
    if slices <= 0 or stacks < 1:
        return EMPTY
    positions, normals = cylinder(radius, height, slices, stacks)
    return positions, normals, _side_wires(slices, stacks, stacks + 1)


def torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices of fghGenerateTorus: ``rings`` circles of ``sides`` vertices."""
    inner, outer = float32(inner_radius), float32(outer_radius)
    sin_psi, cos_psi = circle_table(rings, False)
    sin_phi, cos_phi = circle_table(-sides, False)
    sin_psi, cos_psi = sin_psi[:rings, None], cos_psi[:rings, None]
    sin_phi, cos_phi = sin_phi[None, :sides], cos_phi[None, :sides]
    distance = outer + cos_phi * inner
    positions = np.empty((rings, sides, 3), np.float32)
    positions[..., 0] = cos_psi * distance
    positions[..., 1] = sin_psi * distance
    positions[..., 2] = np.broadcast_to(sin_phi * inner, (rings, sides))
    normals = np.empty((rings, sides, 3), np.float32)
    normals[..., 0] = cos_psi * cos_phi
    normals[..., 1] = sin_psi * cos_phi
    normals[..., 2] = np.broadcast_to(sin_phi, (rings, sides))
    return positions.reshape(-1, 3), normals.reshape(-1, 3)


def solid_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Geometry:
    if sides < 2 or rings < 2:
        return EMPTY
    positions, normals = torus(inner_radius, outer_radius, sides, rings)
    parts = []
    for i in range(sides):
        step = 1 if i < sides - 1 else -i
        strip = [index for j in range(rings) for index in (j * sides + i, j * sides + i + step)]
        parts.append((GL_TRIANGLE_STRIP, _ushort(strip + [i, i + step])))
    return positions, normals, parts


def wire_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Geometry:
    if sides < 2 or rings < 2:
        return EMPTY
    positions, normals = torus(inner_radius, outer_radius, sides, rings)
    parts = [(GL_LINE_LOOP, _ushort([j * sides + i for i in range(sides)])) for j in range(rings)]
    parts += [(GL_LINE_LOOP, _ushort([j * sides + i for j in range(rings)])) for i in range(sides)]
    return positions, normals, parts


# -- the platonic solids --------------------------------------------------------------------

def _face_normals(vertices: np.ndarray, faces: list[tuple[int, ...]], unit: bool = True) -> np.ndarray:
    """Normals of the faces from their first three corners (double, as freeglut's tables
    were computed, then rounded to float); ``unit=False`` keeps the cross product's length."""
    v = vertices.astype(np.float64)
    normals = []
    for face in faces:
        normal = np.cross(v[face[1]] - v[face[0]], v[face[2]] - v[face[0]])
        normals.append(normal / np.linalg.norm(normal) if unit else normal)
    normals = np.asarray(normals)
    # freeglut's tables hold exact zeros where the rounding of the corners leaves ~1e-17
    normals[np.abs(normals) < 1e-12] = 0.0
    return normals


_GOLDEN = (1.0 + math.sqrt(5.0)) / 2.0
_INVERSE_GOLDEN = _GOLDEN - 1.0

# Corner coordinates (double; freeglut's tables hold these values to 12 digits) and
# each face's corners in freeglut's order, which decides its triangles and winding.
_CUBE_VERTICES = [(.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5),
                  (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, -.5)]
_CUBE_FACES = [(0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5)]

_DODECAHEDRON_VERTICES = [
    (0.0, _GOLDEN, _INVERSE_GOLDEN), (-1.0, 1.0, 1.0), (-_INVERSE_GOLDEN, 0.0, _GOLDEN),
    (_INVERSE_GOLDEN, 0.0, _GOLDEN), (1.0, 1.0, 1.0), (0.0, _GOLDEN, -_INVERSE_GOLDEN),
    (1.0, 1.0, -1.0), (_INVERSE_GOLDEN, 0.0, -_GOLDEN), (-_INVERSE_GOLDEN, 0.0, -_GOLDEN),
    (-1.0, 1.0, -1.0), (0.0, -_GOLDEN, _INVERSE_GOLDEN), (1.0, -1.0, 1.0), (-1.0, -1.0, 1.0),
    (0.0, -_GOLDEN, -_INVERSE_GOLDEN), (-1.0, -1.0, -1.0), (1.0, -1.0, -1.0),
    (_GOLDEN, -_INVERSE_GOLDEN, 0.0), (_GOLDEN, _INVERSE_GOLDEN, 0.0),
    (-_GOLDEN, _INVERSE_GOLDEN, 0.0), (-_GOLDEN, -_INVERSE_GOLDEN, 0.0)]
_DODECAHEDRON_FACES = [
    (0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
    (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
    (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12)]


def _icosahedron_vertices() -> list[tuple[float, float, float]]:
    """(±1, 0, 0) and two rings of five at x = ±1/sqrt(5), radius 2/sqrt(5)."""
    x, r = 1.0 / math.sqrt(5.0), 2.0 / math.sqrt(5.0)
    ring = [(x, r * math.cos(math.radians(72 * k)), r * math.sin(math.radians(72 * k))) for k in range(5)]
    lower = [(-a, -b, -c) for a, b, c in ring]
    # freeglut's second ring is the first one mirrored through the centre, in this order
    return [(1.0, 0.0, 0.0), *ring, lower[0], lower[4], lower[3], lower[2], lower[1], (-1.0, 0.0, 0.0)]


_ICOSAHEDRON_FACES = [
    (0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 8, 2), (2, 7, 3), (3, 6, 4),
    (4, 10, 5), (5, 9, 1), (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10), (5, 10, 9),
    (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6)]

_OCTAHEDRON_VERTICES = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0),
                        (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0)]
_OCTAHEDRON_FACES = [(0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4)]

_TETRAHEDRON_VERTICES = [(1.0, 0.0, 0.0), (-1.0 / 3.0, 2.0 * math.sqrt(2.0) / 3.0, 0.0),
                         (-1.0 / 3.0, -math.sqrt(2.0) / 3.0, math.sqrt(6.0) / 3.0),
                         (-1.0 / 3.0, -math.sqrt(2.0) / 3.0, -math.sqrt(6.0) / 3.0)]
_TETRAHEDRON_FACES = [(1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)]

_HALF_ROOT2 = math.sqrt(2.0) / 2.0
_RHOMBIC_DODECAHEDRON_VERTICES = [
    (0.0, 0.0, 1.0), (_HALF_ROOT2, 0.0, 0.5), (0.0, _HALF_ROOT2, 0.5), (-_HALF_ROOT2, 0.0, 0.5),
    (0.0, -_HALF_ROOT2, 0.5), (_HALF_ROOT2, _HALF_ROOT2, 0.0), (-_HALF_ROOT2, _HALF_ROOT2, 0.0),
    (-_HALF_ROOT2, -_HALF_ROOT2, 0.0), (_HALF_ROOT2, -_HALF_ROOT2, 0.0), (_HALF_ROOT2, 0.0, -0.5),
    (0.0, _HALF_ROOT2, -0.5), (-_HALF_ROOT2, 0.0, -0.5), (0.0, -_HALF_ROOT2, -0.5), (0.0, 0.0, -1.0)]
_RHOMBIC_DODECAHEDRON_FACES = [
    (0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1), (5, 10, 6, 2), (6, 11, 7, 3),
    (7, 12, 8, 4), (8, 9, 5, 1), (5, 9, 13, 10), (6, 10, 13, 11), (7, 11, 13, 12), (8, 12, 13, 9)]
# freeglut's rhombic dodecahedron normals are not unit: the slanted ones have length 0.707
_Q = math.sqrt(2.0) / 4.0
_RHOMBIC_DODECAHEDRON_NORMALS = [
    (_Q, _Q, 0.5), (-_Q, _Q, 0.5), (-_Q, -_Q, 0.5), (_Q, -_Q, 0.5), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0),
    (0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (_Q, _Q, -0.5), (-_Q, _Q, -0.5), (-_Q, -_Q, -0.5), (_Q, -_Q, -0.5)]

# Quads and pentagons are split into triangles by these corner patterns.
_SPLIT = {3: (0, 1, 2), 4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}

POLYHEDRA = {
    "cube": (_CUBE_VERTICES, _CUBE_FACES),
    "dodecahedron": (_DODECAHEDRON_VERTICES, _DODECAHEDRON_FACES),
    "icosahedron": (_icosahedron_vertices(), _ICOSAHEDRON_FACES),
    "octahedron": (_OCTAHEDRON_VERTICES, _OCTAHEDRON_FACES),
    "tetrahedron": (_TETRAHEDRON_VERTICES, _TETRAHEDRON_FACES),
    "rhombic_dodecahedron": (_RHOMBIC_DODECAHEDRON_VERTICES, _RHOMBIC_DODECAHEDRON_FACES),
}


@functools.lru_cache(maxsize=None)
def polyhedron_corners(name: str) -> tuple[np.ndarray, np.ndarray, int]:
    """Every face's corners in order, with the face's normal at each; and the corners per face."""
    vertices, faces = POLYHEDRA[name]
    vertices = np.asarray(vertices, np.float64)
    if name == "tetrahedron":
        # freeglut's tetrahedron normals are the opposite corner, negated
        normals = -vertices[[next(k for k in range(4) if k not in face) for face in faces]]
    elif name == "rhombic_dodecahedron":
        normals = np.asarray(_RHOMBIC_DODECAHEDRON_NORMALS)
    elif name == "icosahedron":
        # freeglut's icosahedron normals are the bare cross products, of length 0.957
        normals = _face_normals(vertices, faces, unit=False)
    else:
        normals = _face_normals(vertices, faces)
    corners = np.asarray([vertices[k] for face in faces for k in face], np.float32)
    corner_normals = np.asarray([normals[f] for f, face in enumerate(faces) for _ in face], np.float32)
    return corners, corner_normals, len(faces[0])


def solid_polyhedron(name: str, scale: float = 1.0) -> Geometry:
    corners, normals, per_face = polyhedron_corners(name)
    if scale != 1.0:
        corners = corners * float32(scale)
    split = _SPLIT[per_face]
    indices = [face * per_face + k for face in range(len(corners) // per_face) for k in split]
    return corners, normals, [(GL_TRIANGLES, indices)]


def wire_polyhedron(name: str, scale: float = 1.0) -> Geometry:
    corners, normals, per_face = polyhedron_corners(name)
    if scale != 1.0:
        corners = corners * float32(scale)
    parts = [(GL_LINE_LOOP, list(range(face * per_face, (face + 1) * per_face)))
             for face in range(len(corners) // per_face)]
    return corners, normals, parts


# -- the Sierpinski sponge ------------------------------------------------------------------

def sierpinski_sponge(levels: int, offset: tuple[float, float, float], scale: float) -> tuple[np.ndarray, np.ndarray]:
    """fghSierpinskiSpongeGenerate: 4^levels tetrahedra, each as its four faces' corners.
    Offsets stay double while scale halves in float at each level."""
    corners, normals, _ = polyhedron_corners("tetrahedron")
    tetrahedron = np.asarray(_TETRAHEDRON_VERTICES, np.float32)
    position_blocks, normal_blocks = [], []

    def generate(level: int, origin: tuple[float, float, float], size: np.float32) -> None:
        if level == 0:
            block = np.empty_like(corners)
            for axis in range(3):
                block[:, axis] = float32(origin[axis]) + size * corners[:, axis]
            position_blocks.append(block)
            normal_blocks.append(normals)
            return
        size = float32(float(size) / 2.0)
        for vertex in tetrahedron:
            generate(level - 1, tuple(origin[axis] + float(size * vertex[axis]) for axis in range(3)), size)

    generate(levels, tuple(float(v) for v in offset), float32(scale))
    return np.concatenate(position_blocks), np.concatenate(normal_blocks)


def solid_sierpinski_sponge(levels: int, offset, scale: float) -> Geometry:
    if levels < 0:
        return EMPTY
    positions, normals = sierpinski_sponge(levels, offset, scale)
    return positions, normals, [(GL_TRIANGLES, list(range(len(positions))))]


def wire_sierpinski_sponge(levels: int, offset, scale: float) -> Geometry:
    if levels < 0:
        return EMPTY
    positions, normals = sierpinski_sponge(levels, offset, scale)
    return positions, normals, [(GL_LINE_LOOP, [3 * face, 3 * face + 1, 3 * face + 2])
                                for face in range(len(positions) // 3)]
