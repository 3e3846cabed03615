"""The script's GL, GLU and GLUT libraries against Mesa, and their error rules.

Library-level tests drive the libraries exactly as the interpreter does (scalars as
Python numbers, arrays through the ``Pointer`` protocol, callbacks as callables) from
a list of GL calls; the same list is written out as a C program and run by the Mesa
reference, and the two frames' feedback must agree (positions and lit colours to 1e-5).
"""
from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.gl.enums import (GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_COLOR_MATERIAL, GL_CW, GL_DIFFUSE,
                                      GL_EMISSION, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK, GL_INVALID_ENUM,
                                      GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LIGHT0, GL_LIGHTING,
                                      GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_TWO_SIDE, GL_MODELVIEW, GL_NORMALIZE,
                                      GL_NO_ERROR, GL_POINTS, GL_POSITION, GL_PROJECTION, GL_QUADS, GL_SHININESS,
                                      GL_SMOOTH, GL_SPECULAR, GL_SPOT_DIRECTION, GL_TRIANGLES, GL_TRIANGLE_STRIP)
from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.reference.import_check import compare_feedback, predict_feedback
from legacy_gl.addon.script.libraries.display_lists import GL_COMPILE, GL_COMPILE_AND_EXECUTE
from legacy_gl.addon.script.libraries.declarations import declared_functions
from legacy_gl.addon.script.libraries.gl_library import GL_2_BYTES, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GLLibrary
from legacy_gl.addon.script.libraries.glu_library import GLULibrary
from legacy_gl.addon.script.libraries.glut_library import GLUTLibrary, KeyEvent, parse_keys
from legacy_gl.addon.script.runtime.interface import ScriptContext, ScriptError, ScriptExit, SourcePosition

GL_MODELVIEW_MATRIX, GL_VIEWPORT, GL_CURRENT_COLOR = 0x0BA6, 0x0BA2, 0x0B00
GL_TEXTURE_2D, GL_LINE_STIPPLE = 0x0DE1, 0x0B24
GL_LIGHT1 = GL_LIGHT0 + 1


# ---- driving the libraries like the interpreter ------------------------------------------

@dataclass
class Arr:
    """An array argument: its C element type and values."""
    ctype: str
    values: list


class ArrayPointer:
    """interface.Pointer over a Python list."""

    def __init__(self, values: list) -> None:
        self.values = list(values)

    def load(self, count: int) -> list:
        if count > len(self.values):
            raise ScriptError(f"reading {count} elements runs past the end of an array of {len(self.values)}")
        return self.values[:count]

    def store(self, values) -> None:
        values = list(values)
        if len(values) > len(self.values):
            raise ScriptError("writing past the end of the array")
        self.values[:len(values)] = values

    def load_string(self) -> str:
        return ""


class QuadricVariable:
    """The scene's one quadric: ``q`` in C (made by gluNewQuadric in main), its handle here."""


QUADRIC = QuadricVariable()


def _is_float32(value: float) -> bool:
    return not math.isfinite(value) or struct.unpack("f", struct.pack("f", value))[0] == value


class Session:
    """GL + GLU + GLUT of one script run, with a window like the C programs'."""

    def __init__(self, window=(64, 64), keys: str = "", clicks: int = 0, all_frames: bool = False):
        self.context = ScriptContext()
        self.gl = GLLibrary(self.context)
        self.glut = GLUTLibrary(self.gl, parse_keys(keys), clicks, all_frames)
        self.functions = {**self.gl.functions, **GLULibrary(self.gl).functions, **self.glut.functions}
        self.window = window
        self.call("glutInit", None, None)
        self.call("glutInitDisplayMode", 0x12)
        self.call("glutInitWindowSize", *window)
        self.call("glutCreateWindow", None)
        self.quadric = self.call("gluNewQuadric")

    def call(self, name: str, *args):
        for value in args:  # the interpreter hands float parameters over as float32
            assert not isinstance(value, float) or _is_float32(value) or name.endswith(("d", "dv")), \
                f"{name}: test value {value!r} is not exact in float32"
        self.context.position = SourcePosition("scene.c", 1, len(name))
        converted = [ArrayPointer(a.values) if isinstance(a, Arr) else self.quadric if a is QUADRIC else a
                     for a in args]
        return self.functions[name](*converted)

    def run(self, calls) -> None:
        for name, *args in calls:
            self.call(name, *args)

    def frames(self, display_calls, reshape_calls=None):
        self.call("glutDisplayFunc", lambda: self.run(display_calls))
        if reshape_calls is not None:
            self.call("glutReshapeFunc", lambda w, h: self.run(reshape_calls))
        with pytest.raises(ScriptExit):
            self.call("glutMainLoop")
        return self.glut.frames


def _c_value(value) -> str:
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, int):
        if value == -2**31:
            return "(-2147483647 - 1)"
        return f"{value}u" if value > 2**31 - 1 else str(value)
    return float(value).hex()


def _c_call(name: str, args) -> str:
    words = []
    for value in args:
        if value is QUADRIC:
            words.append("q")
        elif isinstance(value, Arr):
            words.append(f"(const {value.ctype}[]){{{', '.join(_c_value(v) for v in value.values)}}}")
        else:
            words.append(_c_value(value))
    return f"    {name}({', '.join(words)});"


def c_program(display_calls, init_calls=(), window=(64, 64), reshape_calls=None) -> str:
    lines = ["#include <GL/glut.h>", "", "static GLUquadric *q;", "", "static void display(void)", "{",
             *(_c_call(name, args) for name, *args in display_calls), "    glFlush();", "}", ""]
    if reshape_calls is not None:
        lines += ["static void reshape(int w, int h)", "{",
                  *(_c_call(name, args) for name, *args in reshape_calls), "}", ""]
    lines += ["int main(int argc, char **argv)", "{", "    glutInit(&argc, argv);",
              "    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);",
              f"    glutInitWindowSize({window[0]}, {window[1]});", '    glutCreateWindow("test");',
              "    q = gluNewQuadric();",
              *(_c_call(name, args) for name, *args in init_calls),
              "    glutDisplayFunc(display);",
              *(["    glutReshapeFunc(reshape);"] if reshape_calls is not None else []),
              "    glutMainLoop();", "    return 0;", "}", ""]
    return "\n".join(lines)


def check_against_mesa(tmp_path: Path, display_calls, init_calls=(), reshape_calls=None,
                       window=(64, 64)) -> None:
    scene = tmp_path / "scene.c"
    scene.write_text(c_program(display_calls, init_calls, window, reshape_calls))
    session = Session(window)
    session.run(init_calls)
    frame = session.frames(display_calls, reshape_calls)[-1]
    predicted = predict_feedback(frame)
    assert predicted, "the test scene draws nothing"
    check = compare_feedback(predicted, reference_feedback(scene), frame.viewport)
    assert check.passes(1e-5, 1e-5), check.summary()


def triangle(z: float = 0.0, size: float = 0.5, x: float = 0.0) -> list:
    return [("glVertex3f", x - size, -size, z), ("glVertex3f", x + size, -size, z), ("glVertex3f", x, size, z)]


LIGHT_SETUP = [("glEnable", GL_LIGHTING), ("glEnable", GL_LIGHT0),
               ("glLightfv", GL_LIGHT0, GL_POSITION, Arr("GLfloat", [0.25, 0.5, 1.0, 0.0])),
               ("glMaterialfv", GL_FRONT, GL_SPECULAR, Arr("GLfloat", [0.5, 0.5, 0.5, 1.0])),
               ("glMaterialf", GL_FRONT, GL_SHININESS, 16.0)]


# ---- against Mesa ------------------------------------------------------------------------

def test_colour_variants_map_integers_as_mesa_does(tmp_path):
    colours = [("glColor3f", 0.25, 0.5, 0.75), ("glColor4f", 1.0, 0.0, 0.5, 0.25),
               ("glColor3d", 0.1, 0.2, 0.3), ("glColor4d", 0.7, 0.6, 0.5, 0.4),
               ("glColor3ub", 255, 128, 1), ("glColor4ub", 7, 200, 33, 99),
               ("glColor3b", 127, 64, 1), ("glColor4b", 100, 0, 50, 127),
               ("glColor3us", 65535, 32768, 3), ("glColor4us", 1000, 20000, 40000, 65535),
               ("glColor3s", 32767, 16384, 7), ("glColor4s", 1, 2, 30000, 32767),
               ("glColor3ui", 4294967295, 2147483648, 12345), ("glColor4ui", 1, 3000000000, 7, 4294967295),
               ("glColor3i", 2147483647, 1073741824, 99), ("glColor4i", 5, 2000000000, 1, 2147483647),
               ("glColor3fv", Arr("GLfloat", [0.5, 0.25, 0.125])),
               ("glColor4dv", Arr("GLdouble", [0.3, 0.6, 0.9, 0.5])),
               ("glColor3ubv", Arr("GLubyte", [10, 20, 30])), ("glColor4bv", Arr("GLbyte", [1, 2, 3, 4])),
               ("glColor3usv", Arr("GLushort", [5, 6, 7])), ("glColor4sv", Arr("GLshort", [8, 9, 10, 11])),
               ("glColor3uiv", Arr("GLuint", [4000000000, 5, 6])), ("glColor4iv", Arr("GLint", [7, 8, 9, 10]))]
    calls = []
    for index, colour in enumerate(colours):
        calls += [("glBegin", GL_TRIANGLES), colour, *triangle(z=index / 64.0, size=0.25)]
        calls.append(("glEnd",))
    check_against_mesa(tmp_path, calls)


def test_vertex_and_normal_variants_match_mesa(tmp_path):
    calls = [*LIGHT_SETUP, ("glEnable", GL_NORMALIZE), ("glBegin", GL_TRIANGLES),
             ("glNormal3f", 0.0, 0.5, 1.0), ("glVertex2f", -0.5, -0.5),
             ("glNormal3d", 0.3, 0.1, 0.9), ("glVertex2d", 0.5, -0.5),
             ("glNormal3b", -128, 64, 127), ("glVertex2i", 0, 1),
             ("glNormal3s", 1000, -32768, 32767), ("glVertex2s", -1, 0),
             ("glNormal3i", 2147483647, 0, 1000000000), ("glVertex3d", 0.25, -0.125, 0.5),
             ("glNormal3fv", Arr("GLfloat", [0.5, 0.5, 0.5])), ("glVertex3i", 0, 0, 0),
             ("glNormal3dv", Arr("GLdouble", [0.2, 0.4, 0.8])), ("glVertex3s", 1, 0, 0),
             ("glNormal3bv", Arr("GLbyte", [10, 20, 100])), ("glVertex4f", 0.5, 0.5, 0.0, 2.0),
             ("glNormal3sv", Arr("GLshort", [-5, 300, 20000])), ("glVertex4d", 0.25, 0.75, 0.5, 1.5),
             ("glNormal3iv", Arr("GLint", [7, 8, 2000000000])), ("glVertex4i", 0, -1, 0, 2),
             ("glVertex4s", 1, 1, 0, 3), ("glVertex2fv", Arr("GLfloat", [-0.75, 0.25])),
             ("glVertex3fv", Arr("GLfloat", [0.125, 0.875, 0.25])),
             ("glVertex4fv", Arr("GLfloat", [0.5, -0.5, 0.0, 1.0])), ("glVertex2dv", Arr("GLdouble", [0.3, 0.2])),
             ("glVertex3dv", Arr("GLdouble", [-0.3, -0.2, 0.1])),
             ("glVertex4dv", Arr("GLdouble", [0.2, 0.2, 0.2, 1.0])), ("glVertex2iv", Arr("GLint", [0, 0])),
             ("glVertex3iv", Arr("GLint", [1, 1, 0])), ("glVertex4iv", Arr("GLint", [0, 1, 0, 1])),
             ("glVertex2sv", Arr("GLshort", [-1, -1])), ("glVertex3sv", Arr("GLshort", [1, -1, 0])),
             ("glVertex4sv", Arr("GLshort", [0, 0, 0, 1])),
             ("glEnd",)]
    check_against_mesa(tmp_path, calls)


def test_display_lists_compile_execute_nest_and_capture_values(tmp_path):
    # List 1 draws a lit triangle; list 2 (COMPILE_AND_EXECUTE) moves and calls list 1;
    # list 3 is called through glCallLists with a base, twice via GL_UNSIGNED_BYTE names.
    init = [*LIGHT_SETUP,
            ("glNewList", 1, GL_COMPILE), ("glBegin", GL_TRIANGLES),
            ("glMaterialfv", GL_FRONT, GL_DIFFUSE, Arr("GLfloat", [0.75, 0.25, 0.5, 1.0])),
            ("glNormal3f", 0.0, 0.0, 1.0), *triangle(size=0.25), ("glEnd",), ("glEndList",),
            ("glNewList", 2, GL_COMPILE_AND_EXECUTE), ("glPushMatrix",), ("glTranslatef", 0.25, 0.25, 0.0),
            ("glCallList", 1), ("glPopMatrix",), ("glEndList",),
            ("glNewList", 5, GL_COMPILE), ("glTranslatef", -0.25, 0.0, 0.0), ("glRotated", 30.0, 0.0, 0.0, 1.0),
            ("glCallList", 1), ("glEndList",)]
    display = [("glPushMatrix",), ("glCallList", 2), ("glCallList", 1), ("glCallList", 99),
               ("glListBase", 3), ("glCallLists", 2, GL_UNSIGNED_BYTE, Arr("GLubyte", [2, 2])),
               ("glPopMatrix",), ("glMaterialfv", GL_FRONT, GL_DIFFUSE, Arr("GLfloat", [0.25, 1.0, 0.25, 1.0]))]
    check_against_mesa(tmp_path, display, init)


def test_material_changes_inside_begin_end_colour_material_and_rect(tmp_path):
    display = [*LIGHT_SETUP, ("glShadeModel", GL_FLAT), ("glBegin", GL_QUADS),
               ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex2f", -0.5, -0.5),
               ("glMaterialfv", GL_FRONT, GL_AMBIENT_AND_DIFFUSE, Arr("GLfloat", [1.0, 0.0, 0.0, 1.0])),
               ("glVertex2f", 0.0, -0.5),
               ("glMateriali", GL_FRONT, GL_SHININESS, 64), ("glVertex2f", 0.0, 0.0),
               ("glVertex2f", -0.5, 0.0), ("glEnd",),
               ("glShadeModel", GL_SMOOTH), ("glColorMaterial", GL_FRONT, GL_DIFFUSE),
               ("glEnable", GL_COLOR_MATERIAL), ("glColor3ub", 0, 200, 100),
               ("glRectf", 0.0, 0.0, 0.5, 0.5), ("glColor4f", 0.5, 0.5, 1.0, 1.0), ("glRecti", 0, 0, -1, -1),
               ("glRectdv", Arr("GLdouble", [0.5, -0.5]), Arr("GLdouble", [0.75, -0.25]))]
    check_against_mesa(tmp_path, display)


def test_colour_material_leaves_the_last_colour_in_the_material(tmp_path):
    display = [*LIGHT_SETUP, ("glColorMaterial", GL_FRONT, GL_AMBIENT_AND_DIFFUSE),
               ("glEnable", GL_COLOR_MATERIAL), ("glNormal3f", 0.0, 0.0, 1.0), ("glBegin", GL_TRIANGLES),
               ("glColor3f", 1.0, 0.0, 0.0), ("glVertex2f", -0.5, -0.5), ("glColor3f", 0.0, 1.0, 0.0),
               ("glVertex2f", 0.0, -0.5),
               ("glMaterialfv", GL_FRONT, GL_SPECULAR, Arr("GLfloat", [0.0, 0.0, 1.0, 1.0])),
               ("glColor3ub", 10, 20, 250), ("glVertex2f", -0.25, 0.0), ("glEnd",),
               ("glColor3f", 0.75, 0.5, 0.25), ("glDisable", GL_COLOR_MATERIAL), ("glColor3f", 0.0, 0.0, 0.0),
               ("glBegin", GL_TRIANGLES), *triangle(x=0.5, size=0.25), ("glEnd",)]
    check_against_mesa(tmp_path, display)


def test_colour_material_mode_change_applies_the_colour_to_both_modes(tmp_path):
    # (Mesa 22.3 does this only while no vertices are buffered: after a drawn primitive it
    # gives the pending colour to the new mode alone, which the importer models too:
    # tests/test_color_material.py's draw-mode-change case.)
    display = [*LIGHT_SETUP, ("glLightfv", GL_LIGHT0, GL_DIFFUSE, Arr("GLfloat", [0.125, 0.125, 0.125, 1.0])),
               ("glLightModelfv", GL_LIGHT_MODEL_AMBIENT, Arr("GLfloat", [0.0, 0.0, 0.0, 1.0])),
               ("glColor3f", 0.0, 0.0, 0.0), ("glNormal3f", 0.0, 0.0, 1.0),
               ("glColorMaterial", GL_FRONT, GL_EMISSION), ("glEnable", GL_COLOR_MATERIAL),
               ("glColor3f", 0.25, 0.0, 0.5), ("glColorMaterial", GL_FRONT, GL_SPECULAR),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.25), ("glEnd",)]
    check_against_mesa(tmp_path, display)


def test_matrices_projection_and_viewport_match_mesa(tmp_path):
    reshape = [("glViewport", 8, 4, 48, 40), ("glMatrixMode", GL_PROJECTION), ("glLoadIdentity",),
               ("glFrustum", -0.5, 0.5, -0.5, 0.5, 1.0, 10.0), ("glMatrixMode", GL_MODELVIEW),
               ("glLoadIdentity",), ("gluLookAt", 0.5, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)]
    column_major = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.25, -0.5, 0.0, 1.0]
    display = [*LIGHT_SETUP, ("glPushMatrix",), ("glMultMatrixf", Arr("GLfloat", column_major)),
               ("glScaled", 1.5, 1.0, 1.0), ("glRotatef", 45.0, 1.0, 1.0, 0.0),
               ("glBegin", GL_TRIANGLE_STRIP), ("glNormal3f", 0.0, 0.0, 1.0),
               ("glVertex3f", -0.5, -0.5, 0.0), ("glVertex3f", 0.5, -0.5, 0.0),
               ("glVertex3f", -0.5, 0.5, 0.0), ("glVertex3f", 0.5, 0.5, 0.25), ("glEnd",), ("glPopMatrix",),
               ("glPushMatrix",), ("glMultTransposeMatrixd", Arr("GLdouble", [
                   1.0, 0.0, 0.0, -0.25, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0])),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.25), ("glEnd",), ("glPopMatrix",),
               ("glMatrixMode", GL_PROJECTION), ("glLoadIdentity",), ("gluOrtho2D", -2.0, 2.0, -2.0, 2.0),
               ("gluPerspective", 0.0, 1.0, 1.0, 2.0),  # degenerate: GLU ignores it
               ("glMatrixMode", GL_MODELVIEW), ("glLoadIdentity",),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.5, x=1.0), ("glEnd",)]
    check_against_mesa(tmp_path, display, reshape_calls=reshape)


def test_glut_shapes_and_glu_quadrics_draw_as_freeglut_and_glu_also_in_lists(tmp_path):
    init = [*LIGHT_SETUP, ("glEnable", GL_NORMALIZE),
            ("gluQuadricNormals", QUADRIC, 100001), ("gluQuadricOrientation", QUADRIC, 100021),
            ("glNewList", 7, GL_COMPILE), ("glPushMatrix",), ("glTranslatef", 0.5, 0.5, 0.0),
            ("gluCylinder", QUADRIC, 0.125, 0.0625, 0.25, 7, 2), ("glPopMatrix",), ("glEndList",),
            # No GLUT shape in a list here: freeglut draws them with glDrawElements, and Mesa
            # 22.3's feedback of such a list crashes (mixed with glBegin/glEnd) or adds
            # triangles of its own; test_shapes_in_lists_replay_what_they_draw covers them.
            ("gluQuadricNormals", QUADRIC, 100000), ("gluQuadricOrientation", QUADRIC, 100020)]
    display = [("glPushMatrix",), ("glTranslatef", -0.5, -0.5, 0.0), ("glutSolidSphere", 0.25, 9, 5),
               ("glTranslatef", 0.0, 1.0, 0.0), ("glRotatef", 30.0, 1.0, 0.0, 0.0),
               ("glutSolidTorus", 0.0625, 0.1875, 5, 7), ("glPopMatrix",), ("glCallList", 7),
               ("glPushMatrix",), ("glTranslatef", 0.5, -0.5, 0.0), ("gluSphere", QUADRIC, 0.25, 6, 4),
               ("gluPartialDisk", QUADRIC, 0.0625, 0.125, 5, 2, 30.0, -120.0), ("glPopMatrix",),
               ("glPushMatrix",), ("glScalef", 0.25, 0.25, 0.25), ("glutSolidTeapot", 0.5),
               ("glutSolidIcosahedron",), ("glutSolidCube", 0.5), ("glPopMatrix",)]
    check_against_mesa(tmp_path, display, init)


def test_attribute_stack_restores_lighting_enables_and_transform_state(tmp_path):
    red = Arr("GLfloat", [1.0, 0.25, 0.0, 1.0])
    display = [*LIGHT_SETUP, ("glNormal3f", 0.0, 0.0, 1.0), ("glColor3f", 0.5, 0.5, 0.5),
               ("glPushAttrib", 0x1 | 0x8 | 0x40 | 0x2000),       # current, polygon, lighting, enable
               ("glDisable", GL_LIGHT0), ("glEnable", GL_LIGHT1), ("glLightfv", GL_LIGHT1, GL_DIFFUSE, red),
               ("glMaterialfv", GL_FRONT, GL_DIFFUSE, Arr("GLfloat", [0.25, 0.5, 1.0, 1.0])),
               ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1), ("glFrontFace", GL_CW),
               ("glNormal3f", 0.0, 1.0, 1.0), ("glEnable", GL_NORMALIZE),
               ("glBegin", GL_TRIANGLES), *triangle(x=-0.5, size=0.25), ("glEnd",),
               ("glPushAttrib", 0xFFFFFFFF), ("glDisable", GL_LIGHTING), ("glColor3f", 0.0, 1.0, 0.0),
               ("glBegin", GL_TRIANGLES), *triangle(x=0.5, size=0.25), ("glEnd",),
               ("glPopAttrib",), ("glBegin", GL_TRIANGLES), *triangle(x=0.5, z=0.5, size=0.125), ("glEnd",),
               ("glPopAttrib",), ("glPushAttrib", 0x1000), ("glMatrixMode", GL_PROJECTION), ("glPopAttrib",),
               ("glTranslatef", 0.0, 0.5, 0.0),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.25), ("glEnd",)]
    check_against_mesa(tmp_path, display)


# ---- user clip planes against Mesa --------------------------------------------------------

GL_CLIP_PLANE0, GL_LINE_STRIP, GL_LINE_LOOP, GL_POLYGON, GL_TRIANGLE_FAN = 0x3000, 0x0003, 0x0002, 0x0009, 0x0006
GL_QUAD_STRIP, GL_LINES, GL_CULL_FACE = 0x0008, 0x0001, 0x0B44


def plane(*coefficients) -> Arr:
    return Arr("GLdouble", list(coefficients))


def lit_grid(kind: int = GL_QUAD_STRIP, rows: int = 3, z: float = 0.0) -> list:
    """A smooth-lit strip of quads (normals tilting across it) covering [-0.75, 0.75]²."""
    calls = [("glBegin", kind)]
    for i in range(rows + 1):
        x = -0.75 + 1.5 * i / rows
        calls += [("glNormal3f", x / 2, 0.0, 1.0), ("glVertex3f", x, -0.75, z),
                  ("glNormal3f", x / 2, 0.25, 1.0), ("glVertex3f", x, 0.75, z)]
    return calls + [("glEnd",)]


def test_clip_planes_cut_lit_triangles_as_mesa_does(tmp_path):
    """One plane, smooth lighting: every filled primitive type, clipped triangle by triangle;
    the new vertices' colours are the interpolated lit colours (to 1e-5, positions too)."""
    display = [*LIGHT_SETUP, ("glEnable", GL_NORMALIZE),
               ("glClipPlane", GL_CLIP_PLANE0, plane(1.0, 0.25, 0.0, 0.1875)), ("glEnable", GL_CLIP_PLANE0),
               *lit_grid(GL_QUAD_STRIP), *lit_grid(GL_TRIANGLE_STRIP, 2, 0.25),
               ("glBegin", GL_QUADS), ("glNormal3f", 0.0, 0.5, 1.0), ("glVertex2f", -0.5, -0.5),
               ("glNormal3f", 0.5, 0.0, 1.0), ("glVertex2f", 0.25, -0.5), ("glVertex2f", 0.25, 0.25),
               ("glNormal3f", -0.5, 0.0, 1.0), ("glVertex2f", -0.5, 0.25), ("glEnd",),
               ("glBegin", GL_POLYGON), ("glVertex2f", -0.75, 0.0), ("glVertex2f", 0.0, -0.75),
               ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex2f", 0.75, 0.0), ("glVertex2f", 0.0, 0.75),
               ("glVertex2f", -0.5, 0.5), ("glEnd",),
               ("glBegin", GL_TRIANGLE_FAN), ("glVertex2f", 0.0, 0.0), ("glVertex2f", -0.75, -0.25),
               ("glVertex2f", -0.25, -0.75), ("glVertex2f", 0.5, -0.5), ("glEnd",),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.5, x=-0.5), ("glEnd",)]
    check_against_mesa(tmp_path, display)


def test_several_planes_in_eye_space_two_sided_and_culled(tmp_path):
    """Planes set under different modelviews (eye space: the inverse modelview at the call),
    planes 0, 2 and 7 together, back faces lit two-sided, culling, a plane switched off."""
    back = Arr("GLfloat", [0.25, 0.5, 1.0, 1.0])
    display = [*LIGHT_SETUP, ("glLightModeli", GL_LIGHT_MODEL_TWO_SIDE, 1),
               ("glMaterialfv", GL_BACK, GL_DIFFUSE, back),
               ("glPushMatrix",), ("glRotatef", 30.0, 0.0, 0.0, 1.0), ("glTranslatef", 0.125, 0.0, 0.0),
               ("glClipPlane", GL_CLIP_PLANE0, plane(1.0, 0.0, 0.0, 0.0)), ("glPopMatrix",),
               ("glPushMatrix",), ("glScalef", 2.0, 0.5, 1.0),
               ("glClipPlane", GL_CLIP_PLANE0 + 2, plane(0.0, -1.0, 0.0, 1.0)), ("glPopMatrix",),
               ("glClipPlane", GL_CLIP_PLANE0 + 7, plane(0.5, 0.5, 0.0, 0.5)),
               ("glEnable", GL_CLIP_PLANE0), ("glEnable", GL_CLIP_PLANE0 + 2), ("glEnable", GL_CLIP_PLANE0 + 7),
               ("glPushMatrix",), ("glRotatef", 150.0, 0.0, 1.0, 0.0), *lit_grid(GL_QUAD_STRIP, 4),
               ("glPopMatrix",),
               ("glEnable", GL_CULL_FACE), ("glFrontFace", GL_CW), *lit_grid(GL_TRIANGLE_STRIP, 3, 0.5),
               ("glDisable", GL_CULL_FACE), ("glFrontFace", 0x0901), ("glDisable", GL_CLIP_PLANE0 + 2),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.625, z=-0.25), ("glEnd",)]
    check_against_mesa(tmp_path, display)


def test_flat_shading_keeps_the_provoking_colour_and_lines_and_points_clip(tmp_path):
    """Flat shading: the fan's first vertex takes the provoking colour (feedback shows it);
    lines keep their inside segment (flat: the provoking colour at a new end); points outside
    are dropped; perspective and a w != 1 vertex; colour material, glMaterial between vertices."""
    reshape = [("glViewport", 0, 0, 64, 64), ("glMatrixMode", GL_PROJECTION), ("glLoadIdentity",),
               ("glFrustum", -0.5, 0.5, -0.5, 0.5, 1.0, 10.0), ("glMatrixMode", GL_MODELVIEW),
               ("glLoadIdentity",), ("glTranslatef", 0.0, 0.0, -3.0)]
    display = [*LIGHT_SETUP, ("glClipPlane", GL_CLIP_PLANE0, plane(-1.0, 0.5, 0.0, 0.25)),
               ("glClipPlane", GL_CLIP_PLANE0 + 1, plane(0.0, 1.0, 0.25, 0.375)),
               ("glEnable", GL_CLIP_PLANE0), ("glEnable", GL_CLIP_PLANE0 + 1),
               ("glShadeModel", GL_FLAT), *lit_grid(GL_QUAD_STRIP, 3), *lit_grid(GL_TRIANGLE_STRIP, 2, 0.5),
               ("glBegin", GL_POLYGON), ("glVertex2f", -0.75, 0.0), ("glVertex2f", 0.0, -0.75),
               ("glVertex2f", 0.75, 0.0), ("glVertex4f", 0.0, 1.5, 0.0, 2.0), ("glEnd",),
               ("glColorMaterial", GL_FRONT, GL_DIFFUSE), ("glEnable", GL_COLOR_MATERIAL),
               ("glBegin", GL_TRIANGLES), ("glColor3f", 1.0, 0.0, 0.0), ("glVertex2f", -0.75, -0.5),
               ("glColor3f", 0.0, 1.0, 0.0), ("glVertex2f", 0.5, -0.25),
               ("glColor3f", 0.0, 0.0, 1.0), ("glVertex2f", 0.25, 0.5), ("glEnd",),
               ("glDisable", GL_COLOR_MATERIAL),
               ("glBegin", GL_LINE_STRIP), ("glColor3f", 1.0, 0.5, 0.0), ("glVertex2f", -0.75, -0.75),
               ("glVertex2f", 0.75, -0.5), ("glVertex2f", 0.75, 0.75), ("glVertex2f", -0.75, 0.5), ("glEnd",),
               ("glShadeModel", GL_SMOOTH),
               ("glBegin", GL_TRIANGLES), ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex2f", -0.5, -0.75),
               ("glMaterialfv", GL_FRONT, GL_DIFFUSE, Arr("GLfloat", [1.0, 0.25, 0.0, 1.0])),
               ("glVertex2f", 0.75, 0.0), ("glNormal3f", 0.5, 0.5, 1.0), ("glVertex2f", -0.25, 0.75), ("glEnd",),
               ("glDisable", GL_LIGHTING),
               ("glBegin", GL_LINE_LOOP), ("glColor3f", 0.0, 1.0, 1.0), ("glVertex2f", -0.875, 0.0),
               ("glColor3f", 1.0, 0.0, 1.0), ("glVertex2f", 0.0, -0.875), ("glVertex2f", 0.875, 0.25), ("glEnd",),
               ("glBegin", GL_LINES), ("glVertex2f", 0.5, -0.875), ("glColor3f", 1.0, 1.0, 0.0),
               ("glVertex2f", 0.875, -0.625), ("glEnd",),
               ("glBegin", GL_POINTS), ("glVertex2f", -0.625, 0.25), ("glVertex2f", 0.625, 0.25),
               ("glVertex2f", 0.0, -0.75), ("glVertex2f", 0.0, 0.0), ("glEnd",)]
    check_against_mesa(tmp_path, display, reshape_calls=reshape)


def test_clip_planes_in_lists_and_the_attribute_stack(tmp_path):
    """glClipPlane compiled into a list takes the modelview at its execution; glPushAttrib's
    transform bit saves the planes and their enables, its enable bit the enables."""
    init = [*LIGHT_SETUP, ("glNewList", 1, GL_COMPILE), ("glClipPlane", GL_CLIP_PLANE0, plane(1.0, -1.0, 0.0, 0.0)),
            ("glEnable", GL_CLIP_PLANE0), ("glEndList",)]
    # (Plane 0 is off when glPopAttrib restores it: see test_mesa_keeps_clipping_by_a_plane_pop_attrib_restored.)
    display = [("glPushMatrix",), ("glTranslatef", 0.25, 0.0, 0.0), ("glCallList", 1), ("glPopMatrix",),
               ("glPushAttrib", 0x1000), ("glClipPlane", GL_CLIP_PLANE0, plane(-1.0, 0.0, 0.0, 0.0)),
               ("glEnable", GL_CLIP_PLANE0 + 1), ("glClipPlane", GL_CLIP_PLANE0 + 1, plane(0.0, 1.0, 0.0, 0.5)),
               *lit_grid(GL_QUAD_STRIP, 2), ("glDisable", GL_CLIP_PLANE0), ("glPopAttrib",),
               *lit_grid(GL_TRIANGLE_STRIP, 2, 0.25),
               ("glPushAttrib", 0x2000), ("glDisable", GL_CLIP_PLANE0), ("glPopAttrib",),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.5, z=0.5), ("glEnd",),
               ("glDisable", GL_CLIP_PLANE0), ("glBegin", GL_TRIANGLES), *triangle(size=0.25, z=-0.5), ("glEnd",)]
    check_against_mesa(tmp_path, display, init)


def test_mesa_keeps_clipping_by_a_plane_pop_attrib_restored(tmp_path):
    """Where Mesa departs from GL: glPopAttrib(GL_TRANSFORM_BIT) restores a plane's equation
    (glGetClipPlane answers it), but when something was drawn since the plane was changed and it
    stays enabled, Mesa 22.3 goes on clipping by the plane as it was drawn with (measured; without
    that draw it clips by the restored one). The import restores the plane as GL specifies, and warns."""
    display = [*LIGHT_SETUP, ("glClipPlane", GL_CLIP_PLANE0, plane(1.0, 0.0, 0.0, 0.0)), ("glEnable", GL_CLIP_PLANE0),
               ("glPushAttrib", 0x1000), ("glClipPlane", GL_CLIP_PLANE0, plane(-1.0, 0.0, 0.0, 0.0)),
               ("glBegin", GL_TRIANGLES), *triangle(size=0.25), ("glEnd",),
               ("glPopAttrib",), *lit_grid(GL_QUAD_STRIP, 2)]
    scene = tmp_path / "scene.c"
    scene.write_text(c_program(display))
    session = Session()
    frame = session.frames(display)[-1]
    assert any("glPopAttrib" in entry.text and "clip plane" in entry.text for entry in session.context.log)
    mesa = reference_feedback(scene)
    restored = predict_feedback(frame)
    assert not compare_feedback(restored, mesa, frame.viewport).passes()
    frame.primitives[-1].clip_planes = np.array([[-1.0, 0.0, 0.0, 0.0]])
    stale = compare_feedback(predict_feedback(frame), mesa, frame.viewport)
    assert stale.passes(1e-5, 1e-5), stale.summary()


CLIP_QUERIES = [  # (modelview calls before glClipPlane, the equation)
    ([], (1.0, 0.5, 0.25, 0.125)),
    ([("glTranslatef", 0.25, -0.5, 2.0)], (0.0, 0.0, 1.0, 0.5)),
    ([("glRotatef", 30.0, 1.0, 2.0, 3.0), ("glTranslatef", 0.3125, -0.1875, 0.6875)], (1.0, 0.5, 0.25, 0.1)),
    ([("glRotatef", 30.0, 1.0, 2.0, 3.0), ("glTranslatef", 0.3125, -0.1875, 0.6875), ("glScalef", 1.5, 0.5, 2.0)],
     (1.0, 0.5, 0.25, 0.1)),
    ([("glScalef", 3.0, 3.0, 3.0), ("glRotatef", 75.0, 0.0, 1.0, 0.0)], (-0.7, 0.2, 0.9, -1.3)),
    ([("gluLookAt", 0.5, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)], (0.0, 1.0, 0.0, 0.0)),
    ([("glScalef", 0.0, 1.0, 1.0)], (1.0, 2.0, 3.0, 4.0)),   # singular: kept as given
]


def test_get_clip_plane_answers_as_mesa_does(tmp_path):
    """glGetClipPlane gives the eye-space plane (float32, as doubles) Mesa gives, for
    modelviews of every kind; planes 6 and 7 exist (llvmpipe has 8), 8 is GL_INVALID_ENUM."""
    answers = tmp_path / "answers.txt"
    body = []
    for index, (transform, equation) in enumerate(CLIP_QUERIES):
        plane_enum = GL_CLIP_PLANE0 + index % 8
        body += ["    glLoadIdentity();", *(_c_call(name, args) for name, *args in transform),
                 _c_call("glClipPlane", (plane_enum, Arr("GLdouble", list(equation)))),
                 f"    glGetClipPlane({plane_enum:#x}, got);",
                 '    fprintf(out, "%a %a %a %a\\n", got[0], got[1], got[2], got[3]);']
    body += ["    glGetError(); glGetClipPlane(0x3008, got);", '    fprintf(out, "%x\\n", glGetError());',
             "    glGetIntegerv(GL_MAX_CLIP_PLANES, &count);", '    fprintf(out, "%d\\n", count);']
    scene = tmp_path / "queries.c"
    scene.write_text("#include <GL/glut.h>\n#include <stdio.h>\nstatic void display(void)\n{\n"
                     f'    FILE *out = fopen("{answers}", "w");\n    GLdouble got[4];\n    GLint count;\n'
                     + "\n".join(body) + "\n    fclose(out);\n    glFlush();\n}\n"
                     "int main(int argc, char **argv)\n{\n    glutInit(&argc, argv);\n"
                     '    glutCreateWindow("queries");\n    glutDisplayFunc(display);\n    glutMainLoop();\n'
                     "    return 0;\n}\n")
    from legacy_gl.addon.reference.harness import render_reference
    render_reference(scene)
    lines = answers.read_text().split("\n")
    mesa = np.array([[float.fromhex(v) for v in line.split()] for line in lines[:len(CLIP_QUERIES)]])
    session = Session()
    ours = []
    for index, (transform, equation) in enumerate(CLIP_QUERIES):
        session.call("glLoadIdentity")
        session.run(transform)
        session.call("glClipPlane", GL_CLIP_PLANE0 + index % 8, plane(*equation))
        got = ArrayPointer([0.0] * 4)
        session.functions["glGetClipPlane"](GL_CLIP_PLANE0 + index % 8, got)
        ours.append(got.values)
    ours = np.array(ours)
    # Mesa inverts the modelview in float32 (by its matrix type), the importer in float64: the two
    # round alike but for a few units in the last place of float32.
    # Measured in units of the last place of each plane's largest coefficient.
    scale = np.spacing(np.abs(mesa).max(axis=1).astype(np.float32)).astype(np.float64)[:, None]
    ulps = np.abs(ours - mesa) / scale
    print("largest difference from Mesa:", ulps.max(), "units in the last place (float32)")
    assert np.all(ulps <= 8), (ours, mesa, ulps)
    assert np.array_equal(ours[0], mesa[0]) and np.array_equal(ours[-1], mesa[-1])
    assert all(np.float32(v) == v for v in ours.ravel())
    assert int(lines[len(CLIP_QUERIES)], 16) == GL_INVALID_ENUM
    session.functions["glGetClipPlane"](0x3008, ArrayPointer([0.0] * 4))
    assert session.gl.state.errors[-1].code == GL_INVALID_ENUM
    count = ArrayPointer([0])
    session.functions["glGetIntegerv"](0x0D32, count)
    assert count.values[0] == int(lines[len(CLIP_QUERIES) + 1]) == 8


def test_clip_plane_enables_queries_and_errors():
    session = Session()
    for index in range(8):
        session.call("glEnable", GL_CLIP_PLANE0 + index)
        assert session.call("glIsEnabled", GL_CLIP_PLANE0 + index) == 1
    assert not session.gl.state.errors
    session.call("glEnable", GL_CLIP_PLANE0 + 8)
    assert session.gl.state.errors[-1].code == GL_INVALID_ENUM
    flag = ArrayPointer([0])
    session.functions["glGetBooleanv"](GL_CLIP_PLANE0 + 3, flag)
    assert flag.values == [1]
    session.call("glClipPlane", GL_CLIP_PLANE0 + 8, plane(1.0, 0.0, 0.0, 0.0))
    assert session.gl.state.errors[-1].code == GL_INVALID_ENUM
    session.call("glBegin", GL_TRIANGLES)
    session.call("glClipPlane", GL_CLIP_PLANE0, plane(1.0, 0.0, 0.0, 0.0))
    assert session.gl.state.errors[-1].code == GL_INVALID_OPERATION
    session.call("glEnd")
    with pytest.raises(ScriptError, match="NaN"):
        session.call("glClipPlane", GL_CLIP_PLANE0, plane(float("nan"), 0.0, 0.0, 0.0))


# ---- GL semantics without Mesa -------------------------------------------------------------

def _recorded(primitives) -> list:
    return [(p.mode, p.positions.tolist(), p.normals.tolist(), p.colors.tolist(), p.modelview.tolist())
            for p in primitives]


def test_huge_transforms_overflow_to_inf_without_numpy_warnings():
    """Matrices beyond float32's range hold ±inf (and inf × 0 gives NaN) as in Mesa's float
    maths: results, so numpy must not print warnings about them."""
    import warnings
    huge, tiny = float(np.float32(1e30)), float(np.float32(1e-30))
    position = Arr("GLfloat", [1.0, 2.0, 3.0, 1.0])
    calls = [("glScalef", huge, huge, huge), ("glScalef", huge, huge, huge),
             ("glLightfv", GL_LIGHT0, GL_POSITION, position), ("glRotatef", 30.0, 1.0, 1.0, 0.0),
             ("glLightfv", GL_LIGHT0, GL_SPOT_DIRECTION, Arr("GLfloat", [0.0, 0.0, -1.0])),
             ("glTranslatef", huge, 0.0, 0.0), ("glMatrixMode", GL_PROJECTION),
             ("glOrtho", -huge, huge, -1.0, 1.0, -1.0, 1.0), ("glFrustum", -1.0, 1.0, -1.0, 1.0, tiny, huge),
             ("gluPerspective", 179.0, huge, tiny, huge), ("gluLookAt", huge, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
             ("glMatrixMode", GL_MODELVIEW), ("glLoadIdentity",), ("glScaled", 1e300, 1e300, 1e300)]
    session = Session()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        session.run(calls[:2])
        scaled = session.gl.state.modelview.copy()
        session.run(calls[2:])
    assert np.isinf(scaled[:3, :3].diagonal()).all() and scaled[3, 3] == 1.0   # 1e60 is past float32
    assert np.isinf(session.gl.state.modelview[:3, :3].diagonal()).all()


def test_shapes_in_lists_replay_what_they_draw():
    shapes = [("glutSolidSphere", 0.5, 7, 4), ("glutWireCube", 0.25), ("glutSolidTeapot", 0.25),
              ("glRotatef", 20.0, 0.0, 1.0, 0.0), ("gluCylinder", QUADRIC, 0.25, 0.125, 0.5, 5, 2),
              ("glutSolidTorus", 0.125, 0.25, 4, 6), ("gluDisk", QUADRIC, 0.0, 0.5, 6, 2)]
    direct = Session()
    direct.run(shapes)
    listed = Session()
    listed.run([("glNewList", 3, GL_COMPILE), *shapes, ("glEndList",)])
    assert listed.gl.state.primitives == []
    listed.call("glCallList", 3)
    assert len(direct.gl.state.primitives) > 10
    assert _recorded(listed.gl.state.primitives) == _recorded(direct.gl.state.primitives)
    assert listed.gl.state.primitives[0].position == ("scene.c", 1, len("glutSolidSphere"))

def test_every_declared_gl_function_has_an_entry():
    session = Session()
    for header in ("gl.h", "glu.h", "freeglut_std.h", "freeglut.h"):
        for name in declared_functions(header):
            assert callable(session.functions.get(name)), name
    assert len(declared_functions("gl.h")) > 400


@pytest.mark.parametrize("ours, system", [("gl.h", ["gl.h"]), ("glu.h", ["glu.h"]),
                                          ("freeglut_std.h", ["freeglut_std.h"]),
                                          ("freeglut.h", ["freeglut_ext.h", "freeglut_std.h"])])
def test_header_values_are_those_of_the_system_headers(ours, system):
    import re
    pattern = re.compile(r"^#\s*define\s+((?:GL|GLU|GLUT)_\w+)\s+(0x[0-9A-Fa-f]+|\d+)\b", re.M)
    reference = {}
    for name in system:
        reference.update(pattern.findall(Path(f"/usr/include/GL/{name}").read_text()))
    mine = dict(pattern.findall((Path(__file__).resolve().parents[1] / "addon/script/headers/GL" / ours).read_text()))
    assert len(mine) > 40
    wrong = [name for name, value in mine.items() if int(reference[name], 0) != int(value, 0)]
    assert not wrong


def test_textures_are_rejected_with_the_reason():
    session = Session()
    with pytest.raises(ScriptError, match="glTexImage2D: textures are outside"):
        session.call("glTexImage2D", 0, 0, 0, 0, 0, 0, 0, 0, None)
    with pytest.raises(ScriptError, match=r"glEnable\(GL_TEXTURE_2D\): textures are outside"):
        session.call("glEnable", GL_TEXTURE_2D)
    with pytest.raises(ScriptError, match="selection mode"):
        session.call("glRenderMode", 0x1C02)
    with pytest.raises(ScriptError, match="glTexCoordPointer: textures are outside"):
        session.call("glTexCoordPointer", 2, 0x1406, 0, None)     # vertex arrays are modelled, not this one
    with pytest.raises(ScriptError, match="glAccum: the accumulation buffer is outside"):
        session.call("glAccum", 0x0100, 1.0)
    assert session.call("glGetString", 0x1F02).load_string() == "1.3 Legacy GL Lighting"


def test_ignored_calls_warn_once_per_position():
    session = Session()
    for _ in range(3):
        session.call("glClear", 0x4100)
    session.call("glEnable", GL_LINE_STIPPLE)  # GL_BLEND is modelled: no warning
    session.call("glTexCoord2f", 0.5, 0.5)
    session.call("glPolygonMode", GL_FRONT_AND_BACK, 0x1B01)
    texts = [entry.text for entry in session.context.log]
    assert texts[0].startswith("glClear ignored") and texts.count(texts[0]) == 1
    assert any("GL_LINE_STIPPLE" in text for text in texts) and any("glTexCoord2f" in text for text in texts)
    assert any("wireframe" in text for text in texts)
    assert all(entry.position == SourcePosition("scene.c", 1, len(entry.text.split()[0].split("(")[0]))
               for entry in session.context.log if not entry.text.startswith("glPolygonMode"))
    assert session.call("glIsEnabled", GL_LINE_STIPPLE) == 1


def test_gl_errors_are_recorded_with_positions_and_logged():
    session = Session()
    session.call("glEnable", 0x1234)
    session.call("glEnd")
    errors = session.gl.state.errors
    assert [error.code for error in errors] == [GL_INVALID_ENUM, GL_INVALID_OPERATION]
    assert errors[0].position == ("scene.c", 1, len("glEnable"))
    assert session.call("glGetError") == GL_INVALID_ENUM and session.call("glGetError") == GL_NO_ERROR
    assert "GL_INVALID_ENUM" in session.context.log[0].text


def test_nested_begin_and_nan_are_script_errors():
    session = Session()
    session.call("glBegin", GL_TRIANGLES)
    with pytest.raises(ScriptError, match="glBegin inside glBegin/glEnd"):
        session.call("glBegin", GL_TRIANGLES)
    session.call("glVertex3f", math.nan, 0.0, 0.0)
    with pytest.raises(ScriptError, match="vertex 0 of this primitive is NaN"):
        session.call("glEnd")
    with pytest.raises(ScriptError, match="NaN or infinite"):
        session.call("glTranslatef", 0.0, math.inf, 0.0)
    with pytest.raises(ScriptError, match="NaN or infinite"):
        session.call("glLightfv", GL_LIGHT0, GL_POSITION, Arr("GLfloat", [0.0, math.nan, 1.0, 0.0]))


def test_short_arrays_and_null_are_script_errors():
    session = Session()
    with pytest.raises(ScriptError, match="past the end"):
        session.call("glLightfv", GL_LIGHT0, GL_POSITION, Arr("GLfloat", [0.0, 1.0, 1.0]))
    with pytest.raises(ScriptError, match="NULL"):
        session.call("glMaterialfv", GL_FRONT, GL_DIFFUSE, None)


def test_begin_left_open_at_the_end_of_display_is_an_error():
    session = Session()
    with pytest.raises(ScriptError, match="still open") as raised:
        session.frames([("glBegin", GL_TRIANGLES), ("glVertex3f", 0.0, 0.0, 0.0)])
    assert raised.value.position == SourcePosition("scene.c", 1, len("glBegin"))


def test_list_names_generation_deletion_and_queries():
    session = Session()
    first = session.call("glGenLists", 3)
    assert first == 1 and all(session.call("glIsList", n) for n in (1, 2, 3))
    assert session.call("glIsList", 4) == 0
    assert session.call("glGenLists", 2) == 4
    session.call("glDeleteLists", 2, 1)
    assert session.call("glIsList", 2) == 0 and session.call("glGenLists", 1) == 2
    assert session.call("glGenLists", 0) == 0
    session.call("glGenLists", -1)
    session.call("glNewList", 0, GL_COMPILE)
    session.call("glEndList")
    assert [e.code for e in session.gl.state.errors] == [GL_INVALID_VALUE, GL_INVALID_VALUE, GL_INVALID_OPERATION]


def test_lists_capture_values_at_compile_time_and_resolve_calls_at_execution():
    session = Session()
    colour = Arr("GLfloat", [1.0, 0.0, 0.0, 1.0])
    session.call("glNewList", 1, GL_COMPILE)
    session.call("glMaterialfv", GL_FRONT, GL_DIFFUSE, colour)
    session.call("glCallList", 2)       # not yet defined: resolved when list 1 runs
    session.call("glEndList")
    assert session.gl.state.materials["front"].diffuse != (1.0, 0.0, 0.0, 1.0)  # GL_COMPILE: not run
    colour.values[1] = 1.0               # changes after compiling do not reach the list
    session.call("glNewList", 2, GL_COMPILE)
    session.call("glTranslatef", 1.0, 2.0, 3.0)
    session.call("glEndList")
    session.call("glCallList", 1)
    assert session.gl.state.materials["front"].diffuse == (1.0, 0.0, 0.0, 1.0)
    assert session.gl.state.modelview[:3, 3].tolist() == [1.0, 2.0, 3.0]


def test_list_compile_errors_and_replacement_at_end_list():
    session = Session()
    session.run([("glNewList", 1, GL_COMPILE), ("glTranslatef", 1.0, 0.0, 0.0), ("glEndList",),
                 ("glNewList", 1, GL_COMPILE_AND_EXECUTE), ("glCallList", 1)])
    assert session.gl.state.modelview[0, 3] == 1.0   # the old list runs until glEndList
    session.call("glNewList", 2, GL_COMPILE)          # nested glNewList: GL_INVALID_OPERATION
    assert session.gl.state.errors[-1].code == GL_INVALID_OPERATION
    session.run([("glEndList",), ("glNewList", 2, GL_COMPILE), ("glBegin", GL_TRIANGLES)])
    with pytest.raises(ScriptError, match="display list being compiled already has an open glBegin"):
        session.call("glBegin", GL_TRIANGLES)
    session.run([("glEnd",), ("glTranslatef", 10.0, 0.0, 0.0), ("glEndList",), ("glCallList", 2),
                 ("glCallList", 1)])                  # list 1 now only calls itself: nothing
    assert session.gl.state.modelview[0, 3] == 11.0
    assert session.call("glIsList", 2) == 1 and session.call("glIsList", 3) == 0
    session.call("glNewList", 3, 0x1234)
    assert session.gl.state.errors[-1].code == GL_INVALID_ENUM


def test_self_calling_lists_stop_at_the_nesting_limit_and_are_charged():
    charged = []
    session = Session()
    session.context.charge = charged.append
    session.call("glNewList", 1, GL_COMPILE)
    session.call("glTranslatef", 1.0, 0.0, 0.0)
    session.call("glCallList", 1)
    session.call("glEndList")
    session.call("glCallList", 1)
    assert session.gl.state.modelview[0, 3] == 64.0      # GL_MAX_LIST_NESTING deep
    assert sum(charged) == 64 * 2


def test_list_memory_limit_is_a_script_error():
    context = ScriptContext()
    gl = GLLibrary(context, list_memory_bytes=10_000)
    gl.functions["glNewList"](1, GL_COMPILE)
    gl.functions["glBegin"](GL_POINTS)
    with pytest.raises(ScriptError, match="display lists exceed the importer's memory limit"):
        for _ in range(1000):
            gl.functions["glVertex3f"](0.0, 0.0, 0.0)


def test_recorded_vertices_count_against_the_memory_limit_display_lists_share():
    from legacy_gl.addon.gl.state import RECORDED_VERTEX_BYTES, VERTEX_CHUNK
    gl = GLLibrary(ScriptContext(), list_memory_bytes=2**20)
    begin, vertex = gl.functions["glBegin"], gl.functions["glVertex2f"]
    begin(GL_POINTS)
    recorded = 0
    with pytest.raises(ScriptError, match="the vertices and primitives recorded exceed the importer's memory limit"):
        while True:
            vertex(0.25, 0.5)
            recorded += 1
    # refused within a chunk of the limit, at a vertex's cost
    assert abs(recorded * RECORDED_VERTEX_BYTES - 2**20) <= VERTEX_CHUNK * RECORDED_VERTEX_BYTES
    # what display lists hold counts against the same limit
    gl = GLLibrary(ScriptContext(), list_memory_bytes=2**20)
    gl.functions["glNewList"](1, GL_COMPILE)
    for _ in range(5000):
        gl.functions["glTranslatef"](1.0, 0.0, 0.0)
    gl.functions["glEndList"]()
    held = gl.memory.used
    assert held > 2**18
    gl.functions["glBegin"](GL_POINTS)
    with pytest.raises(ScriptError, match="memory limit"):
        for _ in range(2**20 // RECORDED_VERTEX_BYTES):
            gl.functions["glVertex2f"](0.0, 0.0)
    gl.functions["glDeleteLists"](1, 1)
    assert gl.memory.used < held


def test_a_million_vertices_fit_the_default_memory_limit_and_drawing_outside_display_is_released():
    from legacy_gl.addon.gl.state import RECORDED_VERTEX_BYTES
    session = Session()
    gl = session.gl
    begin, normal, vertex, end = (gl.functions[name] for name in ("glBegin", "glNormal3f", "glVertex3f", "glEnd"))
    limit = gl.memory.limit

    def draw(rows):
        for row in range(rows):
            begin(GL_TRIANGLE_STRIP)
            for column in range(1000):
                normal(0.0, 0.0, 1.0)
                vertex(column / 1024.0, row / 1024.0, 0.0)
            end()

    draw(10)                                   # outside display(): discarded with the frame's start
    outside = gl.memory.used
    assert outside >= 10_000 * RECORDED_VERTEX_BYTES
    frame = session.frames([])[-1]
    assert not frame.primitives and gl.memory.used == 0
    session = Session()
    gl = session.gl
    begin, normal, vertex, end = (gl.functions[name] for name in ("glBegin", "glNormal3f", "glVertex3f", "glEnd"))
    draw(1000)
    assert len(gl.state.primitives) == 1000
    assert gl.memory.used < limit / 4          # 1,000,000 vertices: about 49 MB of 256 MiB
    primitive = gl.state.primitives[0]
    assert primitive.positions.dtype == np.float32 and primitive.positions.shape == (1000, 4)
    assert sum(a.nbytes for a in (primitive.positions, primitive.normals, primitive.colors,
                                  primitive.setup_index)) == 1000 * RECORDED_VERTEX_BYTES


def test_call_lists_reads_every_name_type():
    session = Session()
    for name in (1, 2, 255, 258):
        session.call("glNewList", name, GL_COMPILE)
        session.call("glTranslatef", float(name), 0.0, 0.0)
        session.call("glEndList")
    session.call("glCallLists", 2, GL_2_BYTES, Arr("GLubyte", [1, 2, 0, 1]))    # 258, then 1
    session.call("glCallLists", 1, GL_UNSIGNED_INT, Arr("GLuint", [2]))
    session.call("glCallLists", 1, GL_UNSIGNED_BYTE, Arr("GLbyte", [-1]))  # a signed char: byte 255
    assert session.gl.state.modelview[0, 3] == 258.0 + 1.0 + 2.0 + 255.0


def test_get_returns_matrices_viewport_and_colours():
    session = Session(window=(40, 30))
    session.call("glTranslatef", 1.0, 2.0, 3.0)
    matrix = Arr("GLfloat", [0.0] * 16)
    pointer = ArrayPointer(matrix.values)
    session.functions["glGetFloatv"](GL_MODELVIEW_MATRIX, pointer)
    assert pointer.values[12:15] == [1.0, 2.0, 3.0] and pointer.values[0] == 1.0
    viewport = ArrayPointer([0] * 4)
    session.functions["glGetIntegerv"](GL_VIEWPORT, viewport)
    assert viewport.values == [0, 0, 40, 30]
    session.call("glColor3f", 1.0, 0.5, 0.0)
    colour = ArrayPointer([0] * 4)
    session.functions["glGetIntegerv"](GL_CURRENT_COLOR, colour)
    assert colour.values == [2147483647, 1073741824, 0, 2147483647]
    session.functions["glGetFloatv"](0x9999, ArrayPointer([0.0]))
    assert session.gl.state.errors[-1].code == GL_INVALID_ENUM


# ---- GLUT ------------------------------------------------------------------------------

def test_key_syntax_matches_the_harness():
    assert parse_keys("t<F1><LT><ESC>") == [KeyEvent(False, ord("t"), "t"), KeyEvent(True, 1, "<F1>"),
                                            KeyEvent(False, ord("<"), "<LT>"), KeyEvent(False, 27, "<ESC>")]
    with pytest.raises(ScriptError, match="without a closing"):
        parse_keys("<F1")
    with pytest.raises(ScriptError, match="unknown key name <F13>"):
        parse_keys("<F13>")


def test_event_order_is_the_reference_runtimes():
    session = Session(window=(50, 40), keys="a<UP>", clicks=2)
    events = []
    session.call("glutReshapeFunc", lambda w, h: events.append(("reshape", w, h)))
    session.call("glutKeyboardFunc", lambda key, x, y: events.append(("key", key, x, y)))
    session.call("glutSpecialFunc", lambda key, x, y: events.append(("special", key, x, y)))
    session.call("glutMouseFunc", lambda b, s, x, y: events.append(("mouse", b, s, x, y)))
    session.call("glutIdleFunc", lambda: events.append("idle"))
    session.call("glutTimerFunc", 10, lambda value: events.append("timer"), 0)
    frames = session.frames([("glBegin", GL_POINTS), ("glVertex2f", 0.0, 0.0), ("glEnd",)])
    assert events == [("reshape", 50, 40), ("key", ord("a"), 25, 20), ("special", 101, 25, 20),
                      ("mouse", 0, 0, 25, 20), ("mouse", 0, 1, 25, 20),
                      ("mouse", 0, 0, 25, 20), ("mouse", 0, 1, 25, 20)]
    assert len(frames) == 1 and len(frames[0].primitives) == 1
    assert frames[0].window_size == (50, 40) and frames[0].viewport == (0, 0, 50, 40)


def test_all_frames_draws_after_reshape_and_each_event():
    session = Session(clicks=3, all_frames=True)
    spin = [0.0]
    session.call("glutMouseFunc", lambda b, s, x, y: spin.__setitem__(0, spin[0] + (30.0 if s == 0 else 0.0)))
    session.call("glutDisplayFunc", lambda: (session.call("glLoadIdentity"),
                                             session.call("glRotatef", spin[0], 1.0, 0.0, 0.0),
                                             session.call("glBegin", GL_POINTS),
                                             session.call("glVertex3f", 0.0, 1.0, 0.0), session.call("glEnd")))
    with pytest.raises(ScriptExit):
        session.call("glutMainLoop")
    frames = session.glut.frames
    assert [frame.label for frame in frames] == ["after reshape", "after click 1", "after click 2", "after click 3"]
    angles = [math.degrees(math.atan2(f.primitives[0].modelview[2, 1], f.primitives[0].modelview[1, 1]))
              for f in frames]
    assert np.allclose(angles, [0.0, 30.0, 60.0, 90.0], atol=1e-4)


def test_glut_requests_fail_as_the_reference_runtime_does():
    session = Session()
    with pytest.raises(ScriptError, match="no display callback"):
        session.call("glutMainLoop")
    session = Session(keys="x")
    session.call("glutDisplayFunc", lambda: None)
    with pytest.raises(ScriptError, match="no keyboard"):
        session.call("glutMainLoop")
    session = Session(clicks=1)
    session.call("glutDisplayFunc", lambda: None)
    with pytest.raises(ScriptError, match="no mouse callback"):
        session.call("glutMainLoop")


def test_exit_in_a_callback_is_an_error_naming_it():
    session = Session(keys="<ESC>")

    def keyboard(key, x, y):
        raise ScriptExit(0)
    session.call("glutKeyboardFunc", keyboard)
    with pytest.raises(ScriptError, match=r"exit\(0\) in its keyboard callback"):
        session.frames([])


def test_default_window_viewport_and_view():
    context = ScriptContext()
    gl = GLLibrary(context)
    glut = GLUTLibrary(gl)
    functions = {**gl.functions, **GLULibrary(gl).functions, **glut.functions}
    functions["glutInit"](None, None)
    functions["glutCreateWindow"](None)
    assert functions["glutGet"](0x66) == 300 and functions["glutGet"](0x67) == 300
    functions["glutDisplayFunc"](lambda: functions["gluLookAt"](0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0))
    with pytest.raises(ScriptExit):
        functions["glutMainLoop"]()
    frame = glut.frames[-1]
    assert frame.viewport == (0, 0, 300, 300) and frame.window_size == (300, 300)
    assert frame.view is not None and frame.view[2, 3] == -5.0


# ---- whole scripts through the interpreter, against Mesa ---------------------------------

# The lists hold gluCylinder (quad strips only): Mesa 22.3's feedback of a list that mixes
# primitive types (a fan then a quad strip, as gluSphere draws) drops primitives or crashes.
LIBRARY_SCENE = r"""
#include <GL/glut.h>
#include <stdio.h>

typedef struct { GLfloat ambient[4], diffuse[4], specular[4]; GLfloat shininess; } MaterialSpec;
static const MaterialSpec brass = { {0.33f, 0.22f, 0.03f, 1.0f}, {0.78f, 0.57f, 0.11f, 1.0f},
                                    {0.99f, 0.94f, 0.81f, 1.0f}, 27.9f };
static GLUquadric *quadric;
static GLuint base;
static int spin = 15, flat = 0, two_side = 0;
static GLfloat saved[16];

static void apply(const MaterialSpec *m)
{
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m->specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m->shininess);
}

static void init(void)
{
    GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLubyte grey[] = {40, 40, 60, 255};
    int i;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    quadric = gluNewQuadric();
    gluQuadricNormals(quadric, GLU_SMOOTH);
    base = glGenLists(3);
    for (i = 0; i < 3; i++) {
        glNewList(base + i, GL_COMPILE);
        glColor4ubv(grey);
        glTranslatef(0.3f * i - 0.3f, 0.0f, 0.0f);
        gluCylinder(quadric, 0.1 + 0.05 * i, 0.1, 0.2, 8 + i, 2);
        glTranslatef(-(0.3f * i - 0.3f), 0.0f, 0.0f);
        glEndList();
        grey[0] += 80;
    }
    glColorMaterial(GL_FRONT, GL_EMISSION);
}

static void display(void)
{
    const char *word = "\001\002\000";
    GLfloat got[4];
    printf("display %d %d\n", glutGet(GLUT_WINDOW_WIDTH), glIsList(base));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    glPushMatrix();
    glRotatef((GLfloat) spin, 0.0f, 1.0f, 0.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, saved);
    apply(&brass);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, got);
    got[1] *= glIsEnabled(GL_LIGHTING) ? 0.5f : 2.0f;
    glLightfv(GL_LIGHT0, GL_SPECULAR, got);
    glGetLightfv(GL_LIGHT0, GL_POSITION, got);
    glLightfv(GL_LIGHT1, GL_POSITION, got);
    glGetFloatv(GL_CURRENT_NORMAL, got);
    glNormal3f(got[1], got[2], got[0]);
    glutSolidTorus(0.1, 0.4, 6, 10);
    glLoadIdentity();
    glLoadMatrixf(saved);
    glTranslatef(0.0f, 0.55f, 0.0f);
    glEnable(GL_COLOR_MATERIAL);
    glListBase(base);
    glCallLists(3, GL_UNSIGNED_BYTE, word);
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();
    glFrontFace(GL_CW);
    glPushMatrix();
    glTranslatef(0.0f, -0.6f, 0.0f);
    gluDisk(quadric, 0.05, 0.3, 7, 2);
    glPopMatrix();
    glFrontFace(GL_CCW);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) w / h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 'f': flat = !flat; break;
    case '2': two_side = !two_side; break;
    case 27: exit(0);
    }
}

static void special(int key, int x, int y)
{
    if (key == GLUT_KEY_LEFT) spin -= 40;
    if (key == GLUT_KEY_RIGHT) spin += 25;
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_UP) spin += 100;
}

static void visible(int state)
{
    if (state == GLUT_VISIBLE) spin += 5;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(120, 90);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutVisibilityFunc(visible);
    glutIdleFunc(NULL);
    glutMainLoop();
    return 0;
}
"""


@pytest.mark.parametrize("keys, clicks", [("", 0), ("f2<LEFT>", 1), ("<RIGHT><RIGHT>2", 2)])
def test_a_script_using_the_libraries_imports_as_mesa_draws_it(tmp_path, keys, clicks):
    from legacy_gl.addon.reference.import_check import check_frame
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "library_scene.c"
    scene.write_text(LIBRARY_SCENE)
    result = import_script(scene, keys=keys, clicks=clicks)
    check = check_frame(result.frame, reference_feedback(scene, keys, clicks))
    assert check.passes(1e-5, 1e-5), check.summary()
    assert check.compared > 150
    assert result.printed_lines() == ["display 120 1"]
    assert result.frame.view is not None and result.frame.viewport == (0, 0, 120, 90)
    assert result.gl_errors == []


def test_importing_reports_bad_requests_and_exits_as_errors(tmp_path):
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "library_scene.c"
    scene.write_text(LIBRARY_SCENE)
    with pytest.raises(ScriptError, match=r"exit\(0\) in its keyboard callback") as raised:
        import_script(scene, keys="<ESC>")
    assert raised.value.position.line == LIBRARY_SCENE.splitlines().index("    case 27: exit(0);") + 1
    with pytest.raises(ScriptError, match="unknown key name <NOPE>"):
        import_script(scene, keys="<NOPE>")
    early = tmp_path / "early.c"
    early.write_text("#include <GL/glut.h>\nint main(void) { glutInit(0, 0); return 0; }\n")
    with pytest.raises(ScriptError, match="before glutMainLoop drew its frame"):
        import_script(early)


WINDOW_SCENE = r"""
#include <GL/glut.h>
static int status = -1;
static void window_status(int state) { status = state; }
static void reshape(int w, int h)
{
    glViewport(w / 4, h / 5, w / 2, h / 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -(double) h / w, (double) h / w, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}
static void display(void)
{
    glColor3f(0.25f * status, glutGet(GLUT_WINDOW_X) / 64.0f, glutGet(GLUT_WINDOW_Y) / 64.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.25f); glVertex2f(0.5f, -0.25f); glVertex2f(0.0f, 0.3f);
    glEnd();
    glFlush();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(80, 60);
    glutInitWindowPosition(8, 16);
    glutCreateWindow("window");
    ACTION;
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutWindowStatusFunc(window_status);
    glutMainLoop();
    return 0;
}
"""


@pytest.mark.parametrize("action, size", [("(void) 0", (80, 60)), ("glutReshapeWindow(120, 40)", (120, 40)),
                                          ("glutPositionWindow(24, 4)", (80, 60)),
                                          ("glutFullScreen()", (1600, 1200)), ("unplaced", (80, 60))])
def test_window_changes_before_the_loop_reach_reshape_as_in_the_reference(tmp_path, action, size):
    from legacy_gl.addon.reference.import_check import check_frame
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "window.c"
    text = WINDOW_SCENE.replace("ACTION", action)
    if action == "unplaced":  # freeglut's window status then differs
        text = WINDOW_SCENE.replace("ACTION", "(void) 0").replace("glutInitWindowPosition(8, 16);", "")
    scene.write_text(text)
    frame = import_script(scene).frame
    assert frame.window_size == size
    check = check_frame(frame, reference_feedback(scene))
    assert check.passes(1e-5, 1e-5), check.summary()


GLUT_GET_SCENE = r"""
#include <GL/glut.h>
static const GLenum queries[] = {
    GLUT_WINDOW_X, GLUT_WINDOW_Y, GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT, GLUT_WINDOW_BUFFER_SIZE,
    GLUT_WINDOW_STENCIL_SIZE, GLUT_WINDOW_DEPTH_SIZE, GLUT_WINDOW_RED_SIZE, GLUT_WINDOW_GREEN_SIZE,
    GLUT_WINDOW_BLUE_SIZE, GLUT_WINDOW_ALPHA_SIZE, GLUT_WINDOW_DOUBLEBUFFER, GLUT_WINDOW_RGBA,
    GLUT_WINDOW_PARENT, GLUT_WINDOW_NUM_CHILDREN, GLUT_WINDOW_STEREO, GLUT_SCREEN_WIDTH,
    GLUT_SCREEN_HEIGHT, GLUT_INIT_WINDOW_X, GLUT_INIT_WINDOW_Y, GLUT_INIT_WINDOW_WIDTH,
    GLUT_INIT_WINDOW_HEIGHT, GLUT_INIT_DISPLAY_MODE, GLUT_HAS_KEYBOARD, GLUT_HAS_MOUSE };
static void display(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < (int) (sizeof queries / sizeof queries[0]); i++) {
        glColor3f((glutGet(queries[i]) + 1) / 4096.0f, i / 64.0f, 0.0f);
        glVertex2f(-0.9f + i * 0.05f, 0.0f);
    }
    glEnd();
    glFlush();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(DISPLAY_MODE_BITS);
    glutInitWindowSize(70, 50);
    glutInitWindowPosition(30, 40);
    glutCreateWindow("get");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


@pytest.mark.parametrize("mode", ["GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH",
                                  "GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA | GLUT_STENCIL"])
def test_glut_get_answers_as_freeglut_does_for_the_reference_window(tmp_path, mode):
    from legacy_gl.addon.reference.import_check import check_frame
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "get.c"
    scene.write_text(GLUT_GET_SCENE.replace("DISPLAY_MODE_BITS", mode))
    check = check_frame(import_script(scene).frame, reference_feedback(scene))
    assert check.passes(1e-5, 1e-6), check.summary()


# ---- robustness: any well-typed call ends in success or a ScriptError -----------------------

def _prototypes() -> list[tuple[str, list[str]]]:
    import re
    headers = Path(__file__).resolve().parents[1] / "addon/script/headers/GL"
    found = []
    for header in ("gl.h", "glu.h", "freeglut_std.h", "freeglut.h"):
        text = (headers / header).read_text()
        for name, params in re.findall(r"^[A-Za-z][^\n(]*?\b(\w+)\(((?:[^()]|\([^()]*\))*)\);$", text, re.M):
            kinds = []
            for param in re.split(r",(?![^()]*\))", params):
                param = param.strip()
                if param in ("", "void"):
                    continue
                kinds.append("function" if "(*" in param.replace(" ", "") else "pointer" if "*" in param or "[" in param
                             else "float" if re.search(r"\b(GLfloat|GLdouble|GLclampf|GLclampd|float|double)\b", param)
                             else "int")
            found.append((name, kinds))
    return found


def test_random_well_typed_calls_never_escape_as_other_exceptions():
    import random
    import re
    rng = random.Random(20261215)
    prototypes = _prototypes()
    assert len(prototypes) > 600
    enums = [0, 1, 2, 3, 4, 7, 9, GL_LIGHT0, GL_LIGHT0 + 7, GL_POSITION, GL_DIFFUSE, GL_SHININESS,
             GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_MODELVIEW,
             GL_PROJECTION, GL_LIGHTING, GL_COLOR_MATERIAL, GL_MODELVIEW_MATRIX, GL_VIEWPORT, 0x1401,
             0x1407, 100000, 100012, 100021, 0x66, -1, 2**31 - 1, 2**32 - 1]
    floats = [0.0, 1.0, -1.0, 0.5, 90.0, 180.0, 1e30, -1e-30, math.nan, math.inf, 3.0e38]

    def argument(kind):
        if kind == "int":
            return rng.choice(enums) if rng.random() < 0.8 else rng.randrange(-2**31, 2**32)
        if kind == "float":
            return rng.choice(floats) if rng.random() < 0.5 else rng.uniform(-10, 10)
        if kind == "function":
            return None if rng.random() < 0.2 else (lambda *args: None)
        if rng.random() < 0.1:
            return None
        return ArrayPointer([rng.choice(floats + enums) for _ in range(rng.randrange(0, 20))])

    for round_ in range(6):
        session = Session(keys=rng.choice(["", "a", "<F1>"]), clicks=rng.randrange(2))
        quadric = session.quadric
        for _ in range(2500):
            name, kinds = rng.choice(prototypes)
            args = [argument(kind) for kind in kinds]
            if re.fullmatch(r"glut(Solid|Wire)\w+|glu(Sphere|Cylinder|Disk|PartialDisk)", name):
                # shapes may draw millions of vertices by design: keep their counts small here
                args = [rng.randrange(-2, 6) if kind == "int" else value for kind, value in zip(kinds, args)]
            if name.startswith("glu") and kinds and kinds[0] == "pointer" and rng.random() < 0.7:
                args[0] = quadric
            try:
                session.functions[name](*args)
            except (ScriptError, ScriptExit):
                pass


PROJECT_SCENE = r"""
#include <GL/glut.h>
static void display(void)
{
    GLdouble model[16], proj[16], wx, wy, wz, ox, oy, oz;
    GLint view[4];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.25, 0.5, 9.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    glGetIntegerv(GL_VIEWPORT, view);
    gluProject(0.3, -0.2, 0.4, model, proj, view, &wx, &wy, &wz);
    gluUnProject(wx + 7.0, wy - 3.0, wz, model, proj, view, &ox, &oy, &oz);
    glBegin(GL_POINTS);
    glColor3d(wx / 100.0, wy / 100.0, wz);
    glVertex3d(ox, oy, oz);
    glEnd();
    glFlush();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitWindowSize(100, 80);
    glutCreateWindow("project");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def test_glu_project_and_unproject_agree_with_glu(tmp_path):
    from legacy_gl.addon.reference.import_check import check_frame
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "project.c"
    scene.write_text(PROJECT_SCENE)
    check = check_frame(import_script(scene).frame, reference_feedback(scene))
    assert check.passes(1e-6, 1e-6), check.summary()


def test_all_bundled_headers_together_and_text_is_refused_or_approximated(tmp_path):
    """Text draws into the frame (bitmaps at the raster position, strokes as lines), which is
    not modelled: refused at the first text call; approximated, it is left out with a warning."""
    from legacy_gl.addon.script.importer import import_script
    scene = tmp_path / "text.c"
    scene.write_text(r"""
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <GL/gl.h>
#include <GL/glut.h>
static void display(void)
{
    void *font = GLUT_BITMAP_HELVETICA_18;
    glRasterPos2f(0.0f, 0.0f);
    glutBitmapCharacter(font, font == GLUT_BITMAP_HELVETICA_18 ? 'y' : 'n');
    glutStrokeCharacter(GLUT_STROKE_ROMAN, 'x');
    glBegin(GL_POINTS); glVertex2f(0.0f, 0.0f); glEnd();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow("text");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
""")
    from legacy_gl.addon.script.runtime.interface import NotModelledError
    with pytest.raises(NotModelledError) as caught:
        import_script(scene)
    assert str(caught.value) == (f"{scene}:10:5: glutBitmapCharacter: bitmap text draws at the raster "
                                 f"position, which is not modelled")
    result = import_script(scene, approximate=True)
    assert len(result.frame.primitives) == 1
    warned = {entry.text.split()[0].rstrip(":"): entry.position.line for entry in result.warnings()}
    assert warned == {"glRasterPos2f": 9, "glutBitmapCharacter": 10, "glutStrokeCharacter": 11}
