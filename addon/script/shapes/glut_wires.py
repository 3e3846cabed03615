"""freeglut's wire shapes (glutWireSphere ...), drawn as freeglut 3.4 draws them.

freeglut draws with glDrawArrays/glDrawElements; here each draw call becomes one
glBegin/glEnd (line loops, strips and lines) with the same vertices, each with its normal."""
from __future__ import annotations

from . import glut_geometry as geometry
from .drawing import Drawing, cached_drawing, fl
from .glut_solids import _round_shape_size, drawing_of
from .limits import check_size, sponge_offset, subdivisions


@cached_drawing
def _sphere(radius: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.wire_sphere(radius, slices, stacks))


@cached_drawing
def _cone(base: float, height: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.wire_cone(base, height, slices, stacks))


@cached_drawing
def _cylinder(radius: float, height: float, slices: int, stacks: int) -> Drawing:
    return drawing_of(geometry.wire_cylinder(radius, height, slices, stacks))


@cached_drawing
def _torus(inner: float, outer: float, sides: int, rings: int) -> Drawing:
    return drawing_of(geometry.wire_torus(inner, outer, sides, rings))


@cached_drawing
def _polyhedron(name: str, scale: float = 1.0) -> Drawing:
    return drawing_of(geometry.wire_polyhedron(name, scale))


def wire_sphere(gl, radius, slices, stacks) -> None:
    n = subdivisions("glutWireSphere", slices=slices, stacks=stacks)
    _round_shape_size("glutWireSphere", n["slices"], n["stacks"])
    _sphere(fl(radius), n["slices"], n["stacks"]).replay(gl)


def wire_cone(gl, base, height, slices, stacks) -> None:
    n = subdivisions("glutWireCone", slices=slices, stacks=stacks)
    _round_shape_size("glutWireCone", n["slices"], n["stacks"])
    _cone(fl(base), fl(height), n["slices"], n["stacks"]).replay(gl)


def wire_cylinder(gl, radius, height, slices, stacks) -> None:
    n = subdivisions("glutWireCylinder", slices=slices, stacks=stacks)
    _round_shape_size("glutWireCylinder", n["slices"], n["stacks"])
    _cylinder(fl(radius), fl(height), n["slices"], n["stacks"]).replay(gl)


def wire_torus(gl, inner_radius, outer_radius, sides, rings) -> None:
    n = subdivisions("glutWireTorus", sides=sides, rings=rings)
    _round_shape_size("glutWireTorus", n["rings"], n["sides"])
    _torus(fl(inner_radius), fl(outer_radius), n["sides"], n["rings"]).replay(gl)


def wire_cube(gl, size) -> None:
    _polyhedron("cube", fl(size)).replay(gl)


def wire_tetrahedron(gl) -> None:
    _polyhedron("tetrahedron").replay(gl)


def wire_octahedron(gl) -> None:
    _polyhedron("octahedron").replay(gl)


def wire_dodecahedron(gl) -> None:
    _polyhedron("dodecahedron").replay(gl)


def wire_icosahedron(gl) -> None:
    _polyhedron("icosahedron").replay(gl)


def wire_rhombic_dodecahedron(gl) -> None:
    _polyhedron("rhombic_dodecahedron").replay(gl)


@cached_drawing
def _sponge(levels: int, offset: tuple, scale: float) -> Drawing:
    return drawing_of(geometry.wire_sierpinski_sponge(levels, offset, scale))


def wire_sierpinski_sponge(gl, levels, offset, scale) -> None:
    """``offset``: the three doubles the C function reads (a sequence or a script Pointer)."""
    offset = sponge_offset("glutWireSierpinskiSponge", offset)
    n = subdivisions("glutWireSierpinskiSponge", levels=levels)
    if n["levels"] > 0:
        check_size("glutWireSierpinskiSponge", 12 * 4 ** min(n["levels"], 20))
    _sponge(n["levels"], tuple(float(v) for v in offset), fl(scale)).replay(gl)
