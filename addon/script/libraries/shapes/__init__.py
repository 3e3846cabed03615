"""GLUT's and GLU's shapes, drawn with the same triangles and normals as freeglut 3.4
and Mesa's GLU 9.0, onto any object with glBegin/glEnd/glNormal3f/glVertex3f.

The GLUT functions take the C arguments (sizes as given, rounded to float as
freeglut does; subdivision counts as ints); the GLU functions take a ``Quadric``.
Each parameter set is built once and replayed from a cache afterwards.

Two optional attributes of ``gl`` make the replay exact beyond the vertices:
``current_normal`` (read before a freeglut shape and restored after it, because
freeglut's vertex arrays leave GL's current normal unchanged; None: nothing to
restore, as while a display list is compiled) and ``shape_context``
(the lasting GL context behind a per-call wrapper: freeglut's teapot keeps the
normals of its first call per context).

Sizes the C libraries overflow or divide by zero with give what C gives (±inf,
NaN), without numpy warnings; what a GL then does with such values is the GL's
business (the script importer's ``shape_gl`` says what it does).
"""
from .glu_quadrics import (GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE,
                           GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH, Quadric, glu_cylinder, glu_disk,
                           glu_partial_disk, glu_sphere)
from .glut_solids import (solid_cone, solid_cube, solid_cylinder, solid_dodecahedron,
                          solid_icosahedron, solid_octahedron, solid_rhombic_dodecahedron,
                          solid_sierpinski_sponge, solid_sphere, solid_tetrahedron, solid_torus)
from .glut_wires import (wire_cone, wire_cube, wire_cylinder, wire_dodecahedron, wire_icosahedron,
                         wire_octahedron, wire_rhombic_dodecahedron, wire_sierpinski_sponge,
                         wire_sphere, wire_tetrahedron, wire_torus)
from .limits import MAX_SHAPE_VERTICES
from .teapot import (solid_teacup, solid_teapot, solid_teaspoon, wire_teacup, wire_teapot,
                     wire_teaspoon)

__all__ = [
    "solid_sphere", "wire_sphere", "solid_cube", "wire_cube", "solid_cone", "wire_cone",
    "solid_cylinder", "wire_cylinder", "solid_torus", "wire_torus", "solid_teapot", "wire_teapot",
    "solid_tetrahedron", "wire_tetrahedron", "solid_octahedron", "wire_octahedron",
    "solid_dodecahedron", "wire_dodecahedron", "solid_icosahedron", "wire_icosahedron",
    "solid_rhombic_dodecahedron", "wire_rhombic_dodecahedron", "solid_sierpinski_sponge",
    "wire_sierpinski_sponge", "solid_teacup", "wire_teacup", "solid_teaspoon", "wire_teaspoon",
    "Quadric", "glu_sphere", "glu_cylinder", "glu_disk", "glu_partial_disk",
    "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_OUTSIDE", "GLU_INSIDE",
    "GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT", "MAX_SHAPE_VERTICES",
]
