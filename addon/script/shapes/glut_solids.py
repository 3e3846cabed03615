"""freeglut's solid shapes (glutSolidSphere ...), drawn as freeglut 3.4 draws them.

freeglut draws with glDrawArrays/glDrawElements; here each draw call becomes one
glBegin/glEnd with the same vertices in the same order, each with its normal."""
from __future__ import annotations

from . import glut_geometry as geometry
from .drawing import Drawing, DrawingBuilder, cached_drawing, fl
from .limits import check_size, sponge_offset, subdivisions


def drawing_of(parts: geometry.Geometry) -> Drawing:
    positions, normals, draws = parts
    builder = DrawingBuilder()
    builder.indexed(positions, normals, draws)
    return builder.drawing(from_arrays=True)


def _round_shape_size(function: str, slices: int, stacks: int) -> None:
    check_size(function, 2 * max(slices + 1, 0) * max(stacks + 2, 0))


@cached_drawing
def _sphere(radius: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.solid_sphere(radius, slices, stacks))


@cached_drawing
def _cone(base: float, height: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.solid_cone(base, height, slices, stacks))


@cached_drawing
def _cylinder(radius: float, height: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.solid_cylinder(radius, height, slices, stacks))


@cached_drawing
def _torus(inner: float, outer: float, sides: int, rings: int) -> Drawing:
    return drawing_of(geometry.solid_torus(inner, outer, sides, rings))


@cached_drawing
def _polyhedron(name: str, scale: float = 1.0) -> Drawing:
    return drawing_of(geometry.solid_polyhedron(name, scale))


def solid_sphere(gl, radius, slices, stacks) -> None:
    n = subdivisions("glutSolidSphere", slices=slices, stacks=stacks)
    _round_shape_size("glutSolidSphere", n["slices"], n["stacks"])
    _sphere(fl(radius), n["slices"], n["stacks"]).replay(gl)


def solid_cone(gl, base, height, slices, stacks) -> None:
    n = subdivisions("glutSolidCone", slices=slices, stacks=stacks)
    _round_shape_size("glutSolidCone", n["slices"], n["stacks"])
    _cone(fl(base), fl(height), n["slices"], n["stacks"]).replay(gl)


def solid_cylinder(gl, radius, height, slices, stacks) -> None:
    n = subdivisions("glutSolidCylinder", slices=slices, stacks=stacks)
    _round_shape_size("glutSolidCylinder", n["slices"], n["stacks"])
    _cylinder(fl(radius), fl(height), n["slices"], n["stacks"]).replay(gl)


def solid_torus(gl, inner_radius, outer_radius, sides, rings) -> None:
    n = subdivisions("glutSolidTorus", sides=sides, rings=rings)
    _round_shape_size("glutSolidTorus", n["rings"], n["sides"])
    _torus(fl(inner_radius), fl(outer_radius), n["sides"], n["rings"]).replay(gl)


def solid_cube(gl, size) -> None:
    _polyhedron("cube", fl(size)).replay(gl)


def solid_tetrahedron(gl) -> None:
    _polyhedron("tetrahedron").replay(gl)


def solid_octahedron(gl) -> None:
    _polyhedron("octahedron").replay(gl)


def solid_dodecahedron(gl) -> None:
    _polyhedron("dodecahedron").replay(gl)


def solid_icosahedron(gl) -> None:
    _polyhedron("icosahedron").replay(gl)


def solid_rhombic_dodecahedron(gl) -> None:
    _polyhedron("rhombic_dodecahedron").replay(gl)


@cached_drawing
def _sponge(levels: int, offset: tuple, scale: float) -> Drawing:
    return drawing_of(geometry.solid_sierpinski_sponge(levels, offset, scale))


def solid_sierpinski_sponge(gl, levels, offset, scale) -> None:
    """``offset``: the three doubles the C function reads (a sequence or a script Pointer)."""
    offset = sponge_offset("glutSolidSierpinskiSponge", offset)
    n = subdivisions("glutSolidSierpinskiSponge", levels=levels)
    if n["levels"] > 0:
        check_size("glutSolidSierpinskiSponge", 12 * 4 ** min(n["levels"], 20))
    _sponge(n["levels"], tuple(float(v) for v in offset), fl(scale)).replay(gl)
