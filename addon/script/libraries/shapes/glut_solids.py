"""freeglut's solid shapes (glutSolidSphere ...), drawn as freeglut 3.4 draws them, and the
``ShapeFamily`` that makes them and the wire ones (``glut_wires``) alike.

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


class ShapeFamily:
    """freeglut's shapes of one style (``kind``: "Solid" or "Wire"): the C functions'
    argument checks, and each parameter set's drawing built once from ``glut_geometry``'s
    ``<style>_<shape>`` functions."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        style = kind.lower()

        def cached(shape: str):
            build = getattr(geometry, f"{style}_{shape}")
            return cached_drawing(lambda *parameters: drawing_of(build(*parameters)))

        self._sphere, self._cone, self._cylinder = cached("sphere"), cached("cone"), cached("cylinder")
        self._torus, self._polyhedron = cached("torus"), cached("polyhedron")
        self._sponge = cached("sierpinski_sponge")

    def _round_drawing(self, shape: str, build, sizes, slices, stacks) -> Drawing:
        """The sphere's, cone's or cylinder's drawing (``sizes`` as the C function takes them)."""
        function = f"glut{self.kind}{shape}"
        n = subdivisions(function, slices=slices, stacks=stacks)
        _round_shape_size(function, n["slices"], n["stacks"])
        return build(*(fl(size) for size in sizes), n["slices"], n["stacks"])

    def sphere(self, gl, radius, slices, stacks) -> None:
        self._round_drawing("Sphere", self._sphere, (radius,), slices, stacks).replay(gl)

    def cone(self, gl, base, height, slices, stacks) -> None:
        self._round_drawing("Cone", self._cone, (base, height), slices, stacks).replay(gl)

    def cylinder(self, gl, radius, height, slices, stacks) -> None:
        self._round_drawing("Cylinder", self._cylinder, (radius, height), slices, stacks).replay(gl)

    def torus(self, gl, inner_radius, outer_radius, sides, rings) -> None:
        function = f"glut{self.kind}Torus"
        n = subdivisions(function, sides=sides, rings=rings)
        _round_shape_size(function, n["rings"], n["sides"])
        self._torus(fl(inner_radius), fl(outer_radius), n["sides"], n["rings"]).replay(gl)

    def polyhedron(self, name: str):
        """The shape function of a regular or rhombic polyhedron (unit size, no arguments)."""
        def draw(gl) -> None:
            self._polyhedron(name).replay(gl)
        draw.__name__ = f"{self.kind.lower()}_{name}"
        return draw

    def cube(self, gl, size) -> None:
        self._polyhedron("cube", fl(size)).replay(gl)

    def sierpinski_sponge(self, gl, levels, offset, scale) -> None:
        """``offset``: the three doubles the C function reads (a sequence or a script Pointer)."""
        function = f"glut{self.kind}SierpinskiSponge"
        offset = sponge_offset(function, offset)
        n = subdivisions(function, levels=levels)
        if n["levels"] > 0:
            check_size(function, 12 * 4 ** min(n["levels"], 20))
        self._sponge(n["levels"], tuple(float(v) for v in offset), fl(scale)).replay(gl)


SOLID = ShapeFamily("Solid")
solid_sphere, solid_cone, solid_cylinder = SOLID.sphere, SOLID.cone, SOLID.cylinder
solid_torus, solid_cube, solid_sierpinski_sponge = SOLID.torus, SOLID.cube, SOLID.sierpinski_sponge
solid_tetrahedron, solid_octahedron = SOLID.polyhedron("tetrahedron"), SOLID.polyhedron("octahedron")
solid_dodecahedron, solid_icosahedron = SOLID.polyhedron("dodecahedron"), SOLID.polyhedron("icosahedron")
solid_rhombic_dodecahedron = SOLID.polyhedron("rhombic_dodecahedron")
