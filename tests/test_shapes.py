"""GLUT's and GLU's shapes (addon/script/libraries/shapes) against freeglut 3.4 and Mesa's GLU.

One C program draws every case below in sequence, lit by one light, each case
after a glPassThrough(index) and under its own rotation; Mesa's feedback gives the
window position and lit colour of every corner it emits.  The same calls go
through GLState with our shapes; each recorded primitive is lit by the core
(shade_primitive), projected by window_coordinates and split by triangulate.
Both must agree primitive by primitive and corner by corner: the same count, the
same corner order, positions within 1e-4 pixels (depth within 1e-6), colours
within 1e-5.  Culling is off and every shape lies inside the view volume, so Mesa
drops nothing.  Wire shapes and GLU's line and point styles are compared the same
way, segment by segment and point by point.

A second program (scenes/shapes/shape_calls.c) captures the exact calls freeglut
and libGLU make, by defining the GL entry points they call; ours must equal them
bit for bit.
"""
from __future__ import annotations

import dataclasses
import functools
import textwrap
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl import enums as gl_enums
from legacy_gl.addon.gl.enums import (GL_AMBIENT, GL_DIFFUSE, GL_FRONT, GL_LIGHT0, GL_LIGHTING,
                                      GL_LINE_LOOP, GL_LINES, GL_MODELVIEW, GL_POINTS,
                                      GL_POSITION, GL_PROJECTION, GL_SHININESS, GL_SPECULAR)
from legacy_gl.addon.gl.state import GLState
from legacy_gl.addon.lighting.equation import eye_positions, shade_primitive
from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.scene.triangulate import FILLED_MODES, triangulate
from legacy_gl.addon.scene.window import window_coordinates
from legacy_gl.addon.script.libraries import shapes
from legacy_gl.addon.script.libraries.shapes import (GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE,
                                                     GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH, Quadric)

WINDOW = (240, 240)
POSITION_TOLERANCE = 1e-4   # pixels
DEPTH_TOLERANCE = 1e-6
COLOR_TOLERANCE = 1e-5
# Set before every case: the normal GLU_NONE leaves in force (and GLU's flat fans
# start with), identical on both sides.
CURRENT_NORMAL = (0.267261, 0.534522, 0.801784)

GLU_NAMES = {GLU_SMOOTH: "GLU_SMOOTH", GLU_FLAT: "GLU_FLAT", GLU_NONE: "GLU_NONE",
             GLU_OUTSIDE: "GLU_OUTSIDE", GLU_INSIDE: "GLU_INSIDE", GLU_FILL: "GLU_FILL",
             GLU_LINE: "GLU_LINE", GLU_SILHOUETTE: "GLU_SILHOUETTE", GLU_POINT: "GLU_POINT"}

GLUT_FUNCTIONS = {
    "glutSolidSphere": shapes.solid_sphere, "glutWireSphere": shapes.wire_sphere,
    "glutSolidCube": shapes.solid_cube, "glutWireCube": shapes.wire_cube,
    "glutSolidCone": shapes.solid_cone, "glutWireCone": shapes.wire_cone,
    "glutSolidCylinder": shapes.solid_cylinder, "glutWireCylinder": shapes.wire_cylinder,
    "glutSolidTorus": shapes.solid_torus, "glutWireTorus": shapes.wire_torus,
    "glutSolidTeapot": shapes.solid_teapot, "glutWireTeapot": shapes.wire_teapot,
    "glutSolidTetrahedron": shapes.solid_tetrahedron, "glutWireTetrahedron": shapes.wire_tetrahedron,
    "glutSolidOctahedron": shapes.solid_octahedron, "glutWireOctahedron": shapes.wire_octahedron,
    "glutSolidDodecahedron": shapes.solid_dodecahedron, "glutWireDodecahedron": shapes.wire_dodecahedron,
    "glutSolidIcosahedron": shapes.solid_icosahedron, "glutWireIcosahedron": shapes.wire_icosahedron,
    "glutSolidRhombicDodecahedron": shapes.solid_rhombic_dodecahedron,
    "glutWireRhombicDodecahedron": shapes.wire_rhombic_dodecahedron,
    "glutSolidTeacup": shapes.solid_teacup, "glutWireTeacup": shapes.wire_teacup,
    "glutSolidTeaspoon": shapes.solid_teaspoon, "glutWireTeaspoon": shapes.wire_teaspoon,
    "glutSolidSierpinskiSponge": shapes.solid_sierpinski_sponge,
    "glutWireSierpinskiSponge": shapes.wire_sierpinski_sponge,
}
GLU_FUNCTIONS = {"gluSphere": shapes.glu_sphere, "gluCylinder": shapes.glu_cylinder,
                 "gluDisk": shapes.glu_disk, "gluPartialDisk": shapes.glu_partial_disk}


@dataclass(frozen=True)
class Case:
    function: str
    arguments: tuple = ()
    quadric: Quadric | None = None
    # a triangle drawn right after the shape without a normal of its own: it shows
    # the current normal the shape leaves behind
    probe_after: bool = False
    # arguments the library refuses (or for which it has nothing to draw)
    draws_nothing: bool = False

    @property
    def normals_undefined(self) -> bool:
        """GLU's sphere and cylinder with flat normals in point or silhouette style read a
        smooth-normal cache they never filled (uninitialised stack memory): the lit
        colours are Mesa's garbage, so only positions can be compared."""
        q = self.quadric
        return (q is not None and self.function in ("gluSphere", "gluCylinder")
                and q.normals == GLU_FLAT and q.draw_style in (GLU_POINT, GLU_SILHOUETTE))

    def __str__(self) -> str:
        text = f"{self.function}({', '.join(map(repr, self.arguments))})".replace(" ", "")
        if self.quadric is not None:
            q = self.quadric
            text += (f" [{GLU_NAMES[q.normals]}, {GLU_NAMES[q.orientation]}, {GLU_NAMES[q.draw_style]}"
                     f"{', textured' if q.texture else ''}]")
        return text + (" + probe" if self.probe_after else "")


def glut_cases() -> list[Case]:
    cases = []
    for kind in ("Solid", "Wire"):
        cases += [
            Case(f"glut{kind}Sphere", (0.75, 7, 5)), Case(f"glut{kind}Sphere", (1.0, 20, 16)),
            Case(f"glut{kind}Sphere", (0.6, 3, 2)), Case(f"glut{kind}Sphere", (0.6, 4, 1), draws_nothing=True),
            Case(f"glut{kind}Sphere", (0.6, 1, 3)),
            Case(f"glut{kind}Cube", (1.25,)), Case(f"glut{kind}Cube", (1.0,)),
            Case(f"glut{kind}Cone", (0.8, 1.5, 6, 3)), Case(f"glut{kind}Cone", (0.7, 1.2, 3, 1)),
            Case(f"glut{kind}Cone", (0.7, 1.2, 5, 0), draws_nothing=True),
            Case(f"glut{kind}Cylinder", (0.6, 1.4, 5, 2)),
            Case(f"glut{kind}Torus", (0.25, 0.9, 5, 7)), Case(f"glut{kind}Torus", (0.3, 1.0, 3, 3)),
            Case(f"glut{kind}Torus", (0.2, 0.8, 2, 2)),
            Case(f"glut{kind}Torus", (0.2, 0.8, 1, 6), draws_nothing=True),
            # the second teapot keeps the normals freeglut computed for the first one's size
            Case(f"glut{kind}Teapot", (0.8,)), Case(f"glut{kind}Teapot", (1.1,)),
            Case(f"glut{kind}Tetrahedron"), Case(f"glut{kind}Octahedron"),
            Case(f"glut{kind}Dodecahedron"), Case(f"glut{kind}Icosahedron"),
            # freeglut's own additions
            Case(f"glut{kind}RhombicDodecahedron"),
            Case(f"glut{kind}Teacup", (1.6,)), Case(f"glut{kind}Teaspoon", (1.9,)),
            Case(f"glut{kind}SierpinskiSponge", (2, (0.1, -0.2, 0.05), 1.3)),
            Case(f"glut{kind}SierpinskiSponge", (0, (0.0, 0.3, 0.0), 0.9)),
        ]
    cases += [Case("glutSolidSphere", (0.9, 9, 6), probe_after=True),
              Case("glutSolidOctahedron", (), probe_after=True)]
    return cases


def glu_cases() -> list[Case]:
    shape_arguments = {
        "gluSphere": [(0.9, 10, 7), (0.8, 3, 1), (0.7, 5, 2), (0.8, 4, 9)],
        "gluCylinder": [(0.8, 0.4, 1.5, 9, 3), (0.6, 0.0, 1.2, 3, 1), (0.0, 0.7, 1.0, 5, 2)],
        "gluDisk": [(0.3, 1.0, 8, 3), (0.0, 1.1, 5, 1), (0.0, 0.9, 4, 3)],
        "gluPartialDisk": [(0.2, 1.0, 7, 2, 30.0, 135.0), (0.0, 1.0, 5, 3, 200.0, -90.0),
                           (0.4, 0.9, 3, 1, -45.0, -500.0), (0.0, 1.0, 6, 2, 10.0, 360.0)],
    }
    cases = []
    for function, argument_sets in shape_arguments.items():
        for arguments in argument_sets:
            for normals in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
                for orientation in (GLU_OUTSIDE, GLU_INSIDE):
                    cases.append(Case(function, arguments, Quadric(normals, orientation, GLU_FILL)))
        for style in (GLU_LINE, GLU_SILHOUETTE, GLU_POINT):
            for normals in (GLU_SMOOTH, GLU_FLAT):
                cases.append(Case(function, argument_sets[0], Quadric(normals, GLU_OUTSIDE, style)))
    for orientation in (GLU_OUTSIDE, GLU_INSIDE):
        for normals in (GLU_SMOOTH, GLU_FLAT):
            cases.append(Case("gluSphere", (0.9, 8, 5), Quadric(normals, orientation, GLU_FILL, True)))
    cases += [
        # more slices than GLU's caches hold: GLU draws 239
        Case("gluCylinder", (0.9, 0.9, 0.5, 260, 1), Quadric()),
        Case("gluPartialDisk", (0.5, 1.0, 250, 1, 0.0, 200.0), Quadric()),
        Case("gluSphere", (0.9, 8, 5), Quadric(), probe_after=True),
        Case("gluSphere", (0.9, 1, 5), Quadric(), draws_nothing=True),
        Case("gluCylinder", (0.9, 0.5, 1.0, 6, 0), Quadric(), draws_nothing=True),
        Case("gluDisk", (1.0, 0.5, 6, 2), Quadric(), draws_nothing=True),
    ]
    return cases


CASES = glut_cases() + glu_cases()


def placement(index: int) -> tuple[tuple, tuple]:
    """Each case's translation and rotation (angle, axis), varied so that every face
    is seen at some angle."""
    return (0.0, 0.0, -6.0), (float(17 + 41 * index % 360), 0.6, 0.8, 0.3 * (index % 3))


LIGHT_POSITION = (2.0, 3.0, 4.0, 1.0)
LIGHT = {GL_AMBIENT: (0.1, 0.1, 0.15, 1.0), GL_DIFFUSE: (0.8, 0.7, 0.6, 1.0),
         GL_SPECULAR: (1.0, 1.0, 1.0, 1.0)}
MATERIAL = {GL_DIFFUSE: (0.6, 0.5, 0.9, 1.0), GL_SPECULAR: (0.7, 0.7, 0.7, 1.0)}
SHININESS = 20.0
GL_NAME = {GL_AMBIENT: "GL_AMBIENT", GL_DIFFUSE: "GL_DIFFUSE", GL_SPECULAR: "GL_SPECULAR"}


def c_float(value: float) -> str:
    return repr(float(value))


def c_argument(value) -> str:
    """A C argument: ints as they are, doubles exactly, a tuple as a double array."""
    if isinstance(value, tuple):
        return "(double[]){" + ", ".join(map(c_float, value)) + "}"
    return c_float(value) if isinstance(value, float) else str(value)


def scene_source() -> str:
    """The C program: every case in order, each after glPassThrough(its index)."""
    body = []
    for index, case in enumerate(CASES):
        (tx, ty, tz), (angle, ax, ay, az) = placement(index)
        lines = [f"glPassThrough({index});",
                 f"glNormal3f({', '.join(map(c_float, CURRENT_NORMAL))});",
                 "glLoadIdentity();",
                 f"glTranslatef({c_float(tx)}, {c_float(ty)}, {c_float(tz)});",
                 f"glRotatef({c_float(angle)}, {c_float(ax)}, {c_float(ay)}, {c_float(az)});"]
        arguments = [c_argument(a) for a in case.arguments]
        if case.quadric is not None:
            q = case.quadric
            lines += [f"gluQuadricNormals(quadric, {GLU_NAMES[q.normals]});",
                      f"gluQuadricOrientation(quadric, {GLU_NAMES[q.orientation]});",
                      f"gluQuadricDrawStyle(quadric, {GLU_NAMES[q.draw_style]});",
                      f"gluQuadricTexture(quadric, {'GL_TRUE' if q.texture else 'GL_FALSE'});"]
            arguments.insert(0, "quadric")
        lines.append(f"{case.function}({', '.join(arguments)});")
        if case.probe_after:
            lines.append("probe_triangle();")
        body.append("    " + "\n    ".join(lines))
    light = "\n    ".join(
        f"{{ GLfloat v[] = {{{', '.join(map(c_float, value))}}}; glLightfv(GL_LIGHT0, {GL_NAME[pname]}, v); }}"
        for pname, value in LIGHT.items())
    material = "\n    ".join(
        f"{{ GLfloat v[] = {{{', '.join(map(c_float, value))}}}; glMaterialfv(GL_FRONT, {GL_NAME[pname]}, v); }}"
        for pname, value in MATERIAL.items())
    return textwrap.dedent("""\
        /* Generated by tests/test_shapes.py: every shape case, lit, one after another. */
        #include <GL/freeglut.h>

        static GLUquadric *quadric;

        static void probe_triangle(void)
        {
            glBegin(GL_TRIANGLES);
            glVertex3f(-0.5f, -0.4f, 0.2f); glVertex3f(0.6f, -0.3f, 0.1f); glVertex3f(0.0f, 0.7f, -0.2f);
            glEnd();
        }

        static void init(void)
        {
            GLfloat position[] = {%(position)s};
            %(light)s
            %(material)s
            glMaterialf(GL_FRONT, GL_SHININESS, %(shininess)s);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glLightfv(GL_LIGHT0, GL_POSITION, position);
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            quadric = gluNewQuadric();
        }

        static void display(void)
        {
            glClear(GL_COLOR_BUFFER_BIT);
            glMatrixMode(GL_MODELVIEW);
        %(body)s
            glFlush();
        }

        static void reshape(int w, int h)
        {
            glViewport(0, 0, w, h);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(40.0, (double) w / h, 1.0, 20.0);
            glMatrixMode(GL_MODELVIEW);
        }

        int main(int argc, char **argv)
        {
            glutInit(&argc, argv);
            glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
            glutInitWindowSize(%(width)d, %(height)d);
            glutCreateWindow("shapes");
            init();
            glutDisplayFunc(display);
            glutReshapeFunc(reshape);
            glutMainLoop();
            return 0;
        }
        """) % dict(position=", ".join(map(c_float, LIGHT_POSITION)), light=light, material=material,
                    shininess=c_float(SHININESS), body="\n".join(body), width=WINDOW[0], height=WINDOW[1])


# -- the two sides --------------------------------------------------------------------------

@functools.cache
def mesa_segments() -> tuple[list, ...]:
    """Feedback primitives per case.  The program is generated from CASES (so the two
    sides cannot drift apart) into the git-ignored .cache folder."""
    folder = Path(__file__).resolve().parents[1] / ".cache" / "test_shapes"
    folder.mkdir(parents=True, exist_ok=True)
    scene = folder / "shapes_scene.c"
    source = scene_source()
    if not scene.exists() or scene.read_text() != source:
        scene.write_text(source)
    segments: list[list] = [[] for _ in CASES]
    current = None
    for primitive in reference_feedback(scene):
        if primitive.kind == "PASS_THROUGH":
            current = segments[int(primitive.value)]
        else:
            current.append(primitive)
    return tuple(segments)


def lit_state() -> GLState:
    gl = GLState()
    gl.glMatrixMode(GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, WINDOW[0] / WINDOW[1], 1.0, 20.0)
    gl.glMatrixMode(GL_MODELVIEW)
    gl.glLoadIdentity()
    for pname, value in LIGHT.items():
        gl.glLightfv(GL_LIGHT0, pname, value)
    for pname, value in MATERIAL.items():
        gl.glMaterialfv(GL_FRONT, pname, value)
    gl.glMaterialf(GL_FRONT, GL_SHININESS, SHININESS)
    gl.glLightfv(GL_LIGHT0, GL_POSITION, LIGHT_POSITION)
    gl.glEnable(GL_LIGHTING)
    gl.glEnable(GL_LIGHT0)
    return gl


def draw_case(gl: GLState, index: int, case: Case) -> None:
    (tx, ty, tz), (angle, ax, ay, az) = placement(index)
    gl.glNormal3f(*CURRENT_NORMAL)
    gl.glLoadIdentity()
    gl.glTranslatef(tx, ty, tz)
    gl.glRotatef(angle, ax, ay, az)
    if case.quadric is not None:
        GLU_FUNCTIONS[case.function](gl, case.quadric, *case.arguments)
    else:
        GLUT_FUNCTIONS[case.function](gl, *case.arguments)
    if case.probe_after:
        gl.glBegin(gl_enums.GL_TRIANGLES)
        for vertex in ((-0.5, -0.4, 0.2), (0.6, -0.3, 0.1), (0.0, 0.7, -0.2)):
            gl.glVertex3f(*vertex)
        gl.glEnd()


@functools.cache
def our_segments() -> tuple[list, ...]:
    gl = lit_state()
    segments = []
    for index, case in enumerate(CASES):
        first = len(gl.primitives)
        draw_case(gl, index, case)
        segments.append(gl.primitives[first:])
    return tuple(segments)


def expected_tokens(primitives) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """What feedback should report for our recorded primitives: (kind, (n, 7) corners,
    (n,) whether the corner's normal is NaN)."""
    tokens = []
    for primitive in primitives:
        count = len(primitive.positions)
        if count == 0:
            continue
        window = window_coordinates(eye_positions(primitive.modelview, primitive.positions),
                                    primitive.projection, (0, 0, *WINDOW))
        corners = np.concatenate([window, shade_primitive(primitive).front], axis=1)
        nan_normal = ~np.isfinite(primitive.normals).all(axis=1)
        mode = primitive.mode
        if mode in FILLED_MODES:
            groups = [list(t) for t in triangulate(mode, count)[0]]
            kind = "POLYGON"
        elif mode == GL_POINTS:
            groups, kind = [[i] for i in range(count)], "POINT"
        else:
            if mode == GL_LINES:
                groups = [[i, i + 1] for i in range(0, count - 1, 2)]
            else:
                groups = [[i, i + 1] for i in range(count - 1)]
                if mode == GL_LINE_LOOP and count > 1:
                    groups.append([count - 1, 0])
            kind = "LINE"
        tokens += [(kind, corners[g], nan_normal[g]) for g in groups]
    return tokens


def kind_of(primitive) -> str:
    return "LINE" if primitive.kind == "LINE_RESET" else primitive.kind


def compare_case(index: int) -> tuple[float, float, float]:
    """Asserts one case's agreement; returns its (position, depth, colour) worst errors."""
    case = CASES[index]
    mesa = mesa_segments()[index]
    ours = expected_tokens(our_segments()[index])
    assert [kind_of(p) for p in mesa] == [kind for kind, _, _ in ours], (
        f"{case}: Mesa emitted {len(mesa)} primitives ({summary(kind_of(p) for p in mesa)}), "
        f"we {len(ours)} ({summary(kind for kind, _, _ in ours)})")
    if not ours:
        return 0.0, 0.0, 0.0
    mesa_corners = np.concatenate([p.vertices for p in mesa])
    our_corners = np.concatenate([corners for _, corners, _ in ours])
    nan_normal = np.concatenate([mask for _, _, mask in ours])
    assert mesa_corners.shape == our_corners.shape, f"{case}: corner counts differ"
    position = np.abs(mesa_corners[:, :2] - our_corners[:, :2]).max()
    depth = np.abs(mesa_corners[:, 2] - our_corners[:, 2]).max()
    worst = int(np.abs(mesa_corners[:, :2] - our_corners[:, :2]).max(axis=1).argmax())
    assert position <= POSITION_TOLERANCE, (
        f"{case}: corner {worst} is {position:.3g} px away "
        f"(Mesa {mesa_corners[worst, :2]}, ours {our_corners[worst, :2]})")
    assert depth <= DEPTH_TOLERANCE, f"{case}: depth differs by {depth:.3g}"
    if case.normals_undefined:
        return position, depth, 0.0
    # NaN normals (the teaspoon's degenerate patch corners) are lit differently by Mesa
    # and the core: test_mesa_lights_a_nan_normal_as_ambient_only pins Mesa's reading
    color = np.abs(mesa_corners[~nan_normal, 3:] - our_corners[~nan_normal, 3:]).max(initial=0.0)
    assert color <= COLOR_TOLERANCE, f"{case}: colour differs by {color:.3g}"
    return position, depth, color


def summary(kinds) -> str:
    counts: dict[str, int] = {}
    for kind in kinds:
        counts[kind] = counts.get(kind, 0) + 1
    return ", ".join(f"{n} {kind}" for kind, n in counts.items()) or "nothing"


# -- tests ----------------------------------------------------------------------------------

GLUT_INDICES = [i for i, case in enumerate(CASES) if case.quadric is None]
GLU_INDICES = [i for i, case in enumerate(CASES) if case.quadric is not None]


@pytest.mark.parametrize("index", GLUT_INDICES, ids=[str(CASES[i]) for i in GLUT_INDICES])
def test_glut_shape_matches_freeglut(index):
    compare_case(index)


@pytest.mark.parametrize("index", GLU_INDICES, ids=[str(CASES[i]) for i in GLU_INDICES])
def test_glu_quadric_matches_mesa_glu(index):
    compare_case(index)


def test_every_case_drew_what_it_should():
    """Guards the comparison itself: the cases that GLUT or GLU refuse (a sphere of one
    stack, a disk whose inner radius exceeds the outer ...) draw nothing on both sides,
    and every other case draws something."""
    refused = {i for i, case in enumerate(CASES) if case.draws_nothing}
    assert refused
    for index, segment in enumerate(mesa_segments()):
        assert (len(segment) == 0) == (index in refused), str(CASES[index])
    worst = np.max([compare_case(i) for i in range(len(CASES))], axis=0)
    print(f"\n{len(CASES)} cases, worst position {worst[0]:.3g} px, depth {worst[1]:.3g}, "
          f"colour {worst[2]:.3g}")


def test_mesa_lights_a_nan_normal_as_ambient_only():
    """Where freeglut's teaspoon has NaN normals (0/0 at degenerate patch corners), Mesa
    lights the corner with the ambient and emission terms only (its max(n·L, 0) takes
    NaN to 0), as a zero normal would be lit; the core gives 0 there instead.  This pins
    Mesa's reading for the lead (the core is not this test's subject)."""
    index = CASES.index(Case("glutSolidTeaspoon", (1.9,)))
    mesa = np.concatenate([p.vertices for p in mesa_segments()[index]])
    tokens = expected_tokens(our_segments()[index])
    nan_normal = np.concatenate([mask for _, _, mask in tokens])
    assert nan_normal.sum() > 0
    primitive = our_segments()[index][0]
    zeroed = np.where(np.isfinite(primitive.normals), primitive.normals, 0.0)   # a zero normal instead
    zero_normal = np.concatenate([corners for _, corners, _ in
                                  expected_tokens([dataclasses.replace(primitive, normals=zeroed)])])
    assert np.abs(mesa[nan_normal, 3:] - zero_normal[nan_normal, 3:]).max() <= COLOR_TOLERANCE


def test_probe_sees_the_normal_a_shape_leaves_behind():
    """The probe triangles (no normal of their own) are lit like Mesa's, so the current
    normal after a shape is the same on both sides."""
    probes = [i for i, case in enumerate(CASES) if case.probe_after]
    assert probes
    for index in probes:
        compare_case(index)


def test_freeglut_shapes_leave_the_current_normal_also_from_a_display_list():
    """Mesa: a freeglut shape (vertex arrays) leaves the current normal as it was, drawn
    directly and called from a display list alike.  Our replay restores it on GLState;
    test_imported_shapes_leave_the_normal_as_mesa_also_in_lists checks the import's lists."""
    scene = Path(__file__).resolve().parent / "scenes" / "shapes" / "normal_after_shapes.c"
    probes = [p for p in reference_feedback(scene) if p.kind == "POINT"]
    assert len(probes) == 2

    def probe_color(normal) -> np.ndarray:
        gl = GLState()
        gl.glEnable(GL_LIGHTING)
        gl.glEnable(GL_LIGHT0)
        gl.glNormal3f(*normal)
        gl.glBegin(GL_POINTS)
        gl.glVertex3f(0.1, 0.2, 0.3)
        gl.glEnd()
        return shade_primitive(gl.primitives[0]).front[0]

    kept = probe_color((0.0, 0.6, 0.8))
    recorder = CallRecorder()
    shapes.solid_sphere(recorder, 1.0, 5, 4)
    last_sent = probe_color(next(c[1:] for c in reversed(recorder.calls) if c[0] == "N"))
    assert np.abs(kept - last_sent).max() > 0.1          # the probe can tell them apart
    for probe in probes:
        assert np.abs(probe.vertices[0, 3:] - kept).max() <= COLOR_TOLERANCE
    gl = lit_state()
    gl.glNormal3f(0.0, 0.6, 0.8)
    shapes.solid_sphere(gl, 1.0, 5, 4)
    assert gl.current_normal == tuple(np.float32([0.0, 0.6, 0.8]).tolist())


# -- through the importer ----------------------------------------------------------------

SHAPE_SCENES = Path(__file__).resolve().parent / "scenes" / "shapes"


def test_imported_shapes_leave_the_normal_as_mesa_also_in_lists():
    """A script's freeglut shape leaves the current normal as it was, drawn directly, from a
    GL_COMPILE list and from a GL_COMPILE_AND_EXECUTE list (compiled and called again): the
    probe points after each are lit as Mesa lights them.  (Mesa's feedback of a list holding
    a vertex-array shape adds triangles of its own, so only the probes are compared.)"""
    from legacy_gl.addon.reference.import_check import predict_feedback
    from legacy_gl.addon.script.importer import import_script
    scene = SHAPE_SCENES / "shapes_keep_the_normal.c"
    ours = [item for item in predict_feedback(import_script(scene).frame) if item.kind == "POINT"]
    mesa = [item for item in reference_feedback(scene) if item.kind == "POINT"]
    assert len(ours) == len(mesa) == 4
    mesa_colours = np.array([item.vertices[0, 3:7] for item in mesa])
    for first in range(4):   # each probe's normal differs, so a wrong one shows
        for second in range(first):
            assert np.abs(mesa_colours[first] - mesa_colours[second]).max() > 0.05
    our_colours = np.array([item.colors[0] for item in ours])
    assert np.abs(our_colours - mesa_colours).max() <= COLOR_TOLERANCE, (our_colours, mesa_colours)


def test_imported_teapots_share_freeglut_normal_history():
    """Two teapots of different sizes in one script: the frame matches Mesa's feedback, and
    the second teapot's normals are freeglut's bit for bit, which carry the first size's
    rounding (a teapot drawn alone at the second size has other normals)."""
    from legacy_gl.addon.reference.import_check import check_script
    from legacy_gl.addon.script.importer import import_script
    scene = SHAPE_SCENES / "two_teapots.c"
    check = check_script(scene)
    assert check.passes(1e-5, COLOR_TOLERANCE), check.summary()
    second = import_script(scene).frame.primitives[1]
    after_first = library_calls(("glutSolidTeapot 0.3", "glutSolidTeapot 0.2"))[1]
    alone = library_calls(("glutSolidTeapot 0.2",))[0]
    normals = lambda calls: [c[1:] for c in calls if c[0] == "N"]
    assert normals(after_first) != normals(alone)
    assert [tuple(n) for n in second.normals.tolist()] == normals(after_first)


def test_imported_degenerate_shapes_and_the_teaspoon_draw_as_mesa():
    """Shapes of zero and negative size, and the teaspoon: where freeglut's normals are NaN
    (0/0), the import draws what Mesa draws (lit with ambient and emission only); a teapot
    after one of size 0 inherits its NaN normals, in freeglut and in the import."""
    from legacy_gl.addon.reference.import_check import check_script
    from legacy_gl.addon.script.importer import import_script
    scene = SHAPE_SCENES / "degenerate_shapes.c"
    check = check_script(scene)
    assert check.passes(1e-5, COLOR_TOLERANCE), check.summary()
    primitives = import_script(scene).frame.primitives
    teapot_after_size_0 = next(p for p in primitives if p.position[1] == 25)
    unlit = np.all(teapot_after_size_0.normals == 0.0, axis=1)
    assert unlit.mean() > 0.9, unlit.mean()


# Degenerate and extreme arguments: each call is one scene; the import must succeed or
# fail with a ScriptError naming the problem (never a Python exception, which the
# interpreter reports as an "internal error", and never a numpy warning).
ODD_SIZES = ("0.0", "-0.0", "-1.5", "nan_value", "1e30", "1e300", "-1e300", "1e-30")
ODD_COUNTS = ("0", "-1", "1", "2", "2147483647", "-2147483647 - 1")
SHAPE_PARAMETERS = {   # C name -> (argument kinds: s size, n count, o offset array), ordinary values
    "Sphere": ("snn", ("0.5", "5", "4")), "Cube": ("s", ("0.5",)), "Cone": ("ssnn", ("0.5", "0.5", "5", "3")),
    "Cylinder": ("ssnn", ("0.5", "0.5", "5", "3")), "Torus": ("ssnn", ("0.2", "0.5", "5", "6")),
    "Teapot": ("s", ("0.5",)), "Teacup": ("s", ("0.5",)), "Teaspoon": ("s", ("0.5",)),
    "SierpinskiSponge": ("nos", ("1", "offset", "0.5")),
    "Tetrahedron": ("", ()), "Octahedron": ("", ()), "Dodecahedron": ("", ()), "Icosahedron": ("", ()),
    "RhombicDodecahedron": ("", ()),
}
QUADRIC_PARAMETERS = {
    "gluSphere": ("snn", ("0.5", "5", "4")), "gluCylinder": ("sssnn", ("0.5", "0.25", "0.5", "5", "3")),
    "gluDisk": ("ssnn", ("0.1", "0.5", "5", "2")),
    "gluPartialDisk": ("ssnnss", ("0.1", "0.5", "5", "2", "30.0", "120.0")),
}


def odd_argument_lists(kinds: str, ordinary: tuple) -> list[tuple]:
    """Every size zero, every size negative (with ordinary and with zero or negative counts),
    then each argument in turn set to each odd value."""
    odd = {"s": ODD_SIZES, "n": ODD_COUNTS, "o": ("offset", "nan_offset", "huge_offset")}
    lists = []
    for size, count, offset in (("0.0", None, "zero_offset"), ("-0.5", None, "offset"),
                                ("0.0", "0", "zero_offset"), ("-0.5", "-3", "offset")):
        lists.append(tuple({"s": size, "o": offset}.get(kind, count or value)
                           for kind, value in zip(kinds, ordinary)))
    for index, kind in enumerate(kinds):
        lists += [ordinary[:index] + (value,) + ordinary[index + 1:] for value in odd[kind]]
    return lists or [()]


def odd_shape_calls() -> list[str]:
    calls = []
    for name, (kinds, ordinary) in SHAPE_PARAMETERS.items():
        for arguments in odd_argument_lists(kinds, ordinary):
            calls += [f"glut{kind}{name}({', '.join(arguments)})" for kind in ("Solid", "Wire")]
    for name, (kinds, ordinary) in QUADRIC_PARAMETERS.items():
        for arguments in odd_argument_lists(kinds, ordinary):
            for style in ("GLU_FILL", "GLU_LINE"):
                calls.append(f"gluQuadricDrawStyle(q, {style}); {name}(q, {', '.join(arguments)})")
    return calls


ODD_SCENE = """#include <GL/glut.h>
static GLUquadric *q;
static double zero = 0.0;
static void display(void)
{
    double nan_value = zero / zero;
    double offset[3] = {0.1, 0.2, 0.3}, zero_offset[3] = {0.0, 0.0, 0.0};
    double nan_offset[3] = {0.0, zero / zero, 0.0}, huge_offset[3] = {1e300, 0.0, -1e300};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glScalef(0.25f, 0.25f, 0.25f);
    CALL;
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutCreateWindow("odd shape arguments");
    q = gluNewQuadric();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def test_odd_shape_arguments_import_or_fail_with_a_script_error(tmp_path):
    import warnings
    from legacy_gl.addon.script.importer import import_script
    from legacy_gl.addon.script.runtime.interface import ScriptError
    outcomes = {"imported": 0, "script errors": 0}
    for number, call in enumerate(odd_shape_calls()):
        scene = tmp_path / f"odd_{number}.c"
        scene.write_text(ODD_SCENE.replace("CALL", call))
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                import_script(scene)
                outcomes["imported"] += 1
            except ScriptError as error:
                assert "internal error" not in error.message, f"{call}: {error}"
                assert error.position is not None and error.position.line == 12, f"{call}: {error}"
                outcomes["script errors"] += 1
    print(f"\n{sum(outcomes.values())} odd shape calls: {outcomes}")
    assert outcomes["imported"] > 0 and outcomes["script errors"] > 0


# -- the exact call streams ---------------------------------------------------------------

CALLS_PROGRAM = Path(__file__).resolve().parent / "scenes" / "shapes" / "shape_calls.c"


def call_line(case: Case) -> str:
    numbers = [n for a in case.arguments for n in (a if isinstance(a, tuple) else (a,))]
    if case.quadric is not None:
        q = case.quadric
        numbers = [q.normals, q.orientation, q.draw_style, int(q.texture), *numbers]
    return " ".join([case.function, *(repr(float(n)) if isinstance(n, float) else str(n) for n in numbers)])


@functools.cache
def library_streams() -> list[list[tuple]]:
    """The calls freeglut and libGLU make for each case, captured by shape_calls.c."""
    return library_calls(tuple(call_line(c) for c in CASES))


@functools.cache
def library_calls(lines: tuple[str, ...]) -> list[list[tuple]]:
    """The calls freeglut and libGLU make for each line of shape_calls.c's input, in one
    process (one GL context)."""
    import subprocess
    from legacy_gl.addon.reference import build, xdisplay
    program = build.compile_program([CALLS_PROGRAM], ["-rdynamic"], name="shape_calls")
    result = subprocess.run([str(program)], input="".join(line + "\n" for line in lines),
                            capture_output=True, text=True, env=xdisplay.display_env(), timeout=60)
    assert result.returncode == 0, result.stderr
    streams: list[list[tuple]] = []
    for line in result.stdout.splitlines():
        kind, *values = line.split()
        if kind == "CALL":
            streams.append([])
        elif kind == "B":
            streams[-1].append(("B", int(values[0])))
        elif kind == "E":
            streams[-1].append(("E",))
        else:
            streams[-1].append((kind, *(float.fromhex(v) for v in values)))
    return streams


def south_pole_normal_undefined(case: Case) -> bool:
    q = case.quadric
    return (case.function == "gluSphere" and q.normals == GLU_SMOOTH and q.draw_style == GLU_FILL
            and not q.texture and case.arguments[2] > case.arguments[1] and not case.draws_nothing)


class CallRecorder:
    """A GL that writes down the calls, as shape_calls.c prints them."""

    def __init__(self):
        self.calls: list[tuple] = []

    def glBegin(self, mode):
        self.calls.append(("B", mode))

    def glEnd(self):
        self.calls.append(("E",))

    def glNormal3f(self, x, y, z):
        self.calls.append(("N", x, y, z))

    def glVertex3f(self, x, y, z):
        self.calls.append(("V", x, y, z))


@functools.cache
def our_streams() -> list[list[tuple]]:
    gl = CallRecorder()   # one context for all, as the C program is one process
    streams = []
    for case in CASES:
        first = len(gl.calls)
        if case.quadric is not None:
            GLU_FUNCTIONS[case.function](gl, case.quadric, *case.arguments)
        else:
            GLUT_FUNCTIONS[case.function](gl, *case.arguments)
        streams.append(gl.calls[first:])
    return streams


@pytest.mark.parametrize("index", range(len(CASES)), ids=[str(c) for c in CASES])
def test_calls_are_bit_for_bit_the_libraries(index):
    """Every glBegin, glNormal3f, glVertex3f and glEnd, in order, with the same float32
    values as freeglut's and libGLU's own calls (normals not compared where GLU reads
    uninitialised memory)."""
    case = CASES[index]
    theirs, ours = library_streams()[index], our_streams()[index]
    if case.normals_undefined:
        theirs = [c if c[0] != "N" else ("N",) for c in theirs]
        ours = [c if c[0] != "N" else ("N",) for c in ours]
    elif south_pole_normal_undefined(case):
        # GLU reads its slice cache at index ``stacks``, past what it filled; the value
        # there times sin(pi) (~1e-7) is the x and y of the south pole's normal
        begins = [i for i, c in enumerate(theirs) if c[0] == "B"]
        pole = begins[1] - 1
        assert theirs[pole][0] == ours[pole][0] == "N" and theirs[pole][3] == ours[pole][3]
        theirs, ours = theirs[:pole] + theirs[pole + 1:], ours[:pole] + ours[pole + 1:]
    assert len(ours) == len(theirs), f"{case}: {len(ours)} calls, the library makes {len(theirs)}"
    for position, (mine, library) in enumerate(zip(ours, theirs)):
        assert same_call(mine, library), f"{case}: call {position} is {mine}, the library's is {library}"


def same_call(a: tuple, b: tuple) -> bool:
    """Equal calls, a NaN argument matching a NaN (the teaspoon's degenerate normals)."""
    return len(a) == len(b) and all(x == y or (x != x and y != y) for x, y in zip(a, b))


# -- properties that need no Mesa -----------------------------------------------------------

class CallCounter:
    """A minimal GL: counts the calls and checks glBegin/glEnd pairing."""

    def __init__(self):
        self.vertices = self.normals = self.primitives = 0
        self.open = False

    def glBegin(self, mode):
        assert not self.open
        self.open = True

    def glEnd(self):
        assert self.open
        self.open = False
        self.primitives += 1

    def glNormal3f(self, x, y, z):
        self.normals += 1

    def glVertex3f(self, x, y, z):
        assert self.open
        self.vertices += 1


def test_shapes_draw_onto_any_gl_object():
    gl = CallCounter()
    shapes.solid_sphere(gl, 1.0, 20, 16)
    assert (gl.primitives, gl.vertices, gl.normals) == (16, 16 * 42, 16 * 42)
    shapes.glu_disk(CallCounter(), Quadric(), 0.0, 1.0, 8, 2)


def test_teapot_normal_history_follows_the_shape_context():
    """freeglut keeps the first teapot's normals; a per-call wrapper that names its
    lasting context (``shape_context``) shares that history, a fresh GL has its own."""
    class Wrapper(CallRecorder):
        def __init__(self, context):
            super().__init__()
            self.shape_context = context

    context = object.__new__(CallRecorder)  # any weakly referable object will do
    shapes.solid_teapot(Wrapper(context), 0.8)
    second = Wrapper(context)
    shapes.solid_teapot(second, 1.1)
    fresh = CallRecorder()
    shapes.solid_teapot(fresh, 1.1)
    normals = lambda calls: [c for c in calls if c[0] == "N"]
    vertices = lambda calls: [c for c in calls if c[0] == "V"]
    assert vertices(second.calls) == vertices(fresh.calls)
    assert normals(second.calls) != normals(fresh.calls)   # they differ in the last bits
    index = CASES.index(Case("glutSolidTeapot", (1.1,)))
    assert second.calls == library_streams()[index]        # freeglut's, after a 0.8 teapot


def test_a_cached_sphere_costs_well_under_a_millisecond():
    gl = CallCounter()
    shapes.solid_sphere(gl, 1.0, 20, 16)      # builds and caches
    calls, start = 50, time.perf_counter()
    null = type("NullGL", (), {"glBegin": lambda s, m: None, "glEnd": lambda s: None,
                               "glNormal3f": lambda s, x, y, z: None,
                               "glVertex3f": lambda s, x, y, z: None})()
    for _ in range(calls):
        shapes.solid_sphere(null, 1.0, 20, 16)
    per_call = (time.perf_counter() - start) / calls
    print(f"\nglutSolidSphere(1, 20, 16) replay: {per_call * 1e3:.3f} ms per call")
    assert per_call < 1e-3


def test_a_huge_shape_is_a_clear_error():
    from legacy_gl.addon.script.runtime.interface import ScriptError
    with pytest.raises(ScriptError, match=r"glutSolidSphere would draw .* more than the importer's limit"):
        shapes.solid_sphere(CallCounter(), 1.0, 5000, 5000)
    with pytest.raises(ScriptError, match=r"gluCylinder: slices must be an integer"):
        shapes.glu_cylinder(CallCounter(), Quadric(), 1.0, 1.0, 1.0, 2.5, 3)


def test_glu_refuses_what_glu_refuses():
    """GLU_INVALID_VALUE cases draw nothing, as in GLU."""
    for draw in (lambda gl: shapes.glu_sphere(gl, Quadric(), 1.0, 1, 4),
                 lambda gl: shapes.glu_sphere(gl, Quadric(), -1.0, 8, 4),
                 lambda gl: shapes.glu_cylinder(gl, Quadric(), 1.0, 1.0, -1.0, 8, 2),
                 lambda gl: shapes.glu_cylinder(gl, Quadric(), 1.0, 1.0, 0.0, 8, 2),   # length 0
                 lambda gl: shapes.glu_disk(gl, Quadric(), 1.0, 0.5, 8, 2),
                 lambda gl: shapes.glu_partial_disk(gl, Quadric(), 0.0, 1.0, 8, 0, 0.0, 90.0)):
        gl = CallCounter()
        draw(gl)
        assert gl.primitives == 0
