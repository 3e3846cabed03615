"""freeglut's wire shapes (glutWireSphere ...), drawn as freeglut 3.4 draws them.

freeglut draws with glDrawArrays/glDrawElements; here each draw call becomes one
glBegin/glEnd (line loops, strips and lines) with the same vertices, each with its
normal. The argument checks and caching are the solid shapes' (``ShapeFamily``)."""
from __future__ import annotations

from .glut_solids import ShapeFamily

WIRE = ShapeFamily("Wire")
wire_sphere, wire_cone, wire_cylinder = WIRE.sphere, WIRE.cone, WIRE.cylinder
wire_torus, wire_cube, wire_sierpinski_sponge = WIRE.torus, WIRE.cube, WIRE.sierpinski_sponge
wire_tetrahedron, wire_octahedron = WIRE.polyhedron("tetrahedron"), WIRE.polyhedron("octahedron")
wire_dodecahedron, wire_icosahedron = WIRE.polyhedron("dodecahedron"), WIRE.polyhedron("icosahedron")
wire_rhombic_dodecahedron = WIRE.polyhedron("rhombic_dodecahedron")
