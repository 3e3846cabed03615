"""GL 1.1 vertex arrays (issue 10) against Mesa: whole C programs, interpreted and run by
the Mesa reference, must agree on GL feedback (positions and lit colours to 1e-5).

What each program pins, as Mesa 22.3 (llvmpipe) does it:

* strides in bytes over flat float arrays, structs of one size and structs mixing
  doubles, bytes, shorts and floats, malloc'd arrays; every vertex, normal, colour and
  index type; glDrawArrays, glDrawElements (each index type), glDrawRangeElements and
  glArrayElement inside glBegin/glEnd; every primitive mode;
* the conversions: glArrayElement (and a draw compiled into a display list) converts
  integers as the immediate-mode calls do, glDrawArrays/glDrawElements as the vertex
  fetch does (x / max in float32; the difference is far above the 1e-5 tolerance);
* current values: after glDrawArrays/glDrawElements the current colour, normal and
  colour-material-tracked material are what they were; glArrayElement sets them; a
  list's compiled draw leaves them when the list runs, GL_COMPILE_AND_EXECUTE's run
  sets them; with GL_VERTEX_ARRAY disabled Mesa draws every vertex at the origin
  (nothing in a list);
* glInterleavedArrays' seven untextured formats, display lists (arrays dereferenced at
  compile time, client state never compiled), errors (each reported to the program by
  glGetError and drawn as a colour, so that Mesa's answer is compared too), the client
  attribute stack and the client-state queries.

The rest runs without Mesa: the draws record exactly what the equivalent
glBegin/glColor/glNormal/glVertex/glEnd sequence records, and what the memory model
cannot express is a ScriptError naming the call's file, line and column.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from legacy_gl.addon.reference.harness import reference_feedback
from legacy_gl.addon.reference.import_check import check_frame
from legacy_gl.addon.script.importer import import_script
from legacy_gl.addon.script.runtime.interface import ScriptError

TOLERANCE = 1e-5

MAIN = r"""
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("arrays");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""

# report(v): one point whose colour encodes v (an error code, a queried value), drawn
# unlit in the top rows; the current colour and the enables are left as they were.
REPORT = r"""
static int reports = 0;
static void report(GLint v)
{
    GLfloat saved[4];
    GLboolean lit = glIsEnabled(GL_LIGHTING), tracked = glIsEnabled(GL_COLOR_MATERIAL);
    glGetFloatv(GL_CURRENT_COLOR, saved);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glBegin(GL_POINTS);
    glColor4ub((GLubyte) (v & 255), (GLubyte) ((v >> 8) & 255), (GLubyte) ((v >> 16) & 255), 255);
    glVertex3f(-0.95f + 0.05f * (reports % 39), 0.95f - 0.05f * (reports / 39), -0.5f);
    glEnd();
    reports++;
    glColor4fv(saved);
    if (lit) glEnable(GL_LIGHTING);
    if (tracked) glEnable(GL_COLOR_MATERIAL);
}
"""


def program(body: str, size=(96, 96)) -> str:
    return (f"#include <GL/glut.h>\n#include <stdlib.h>\n#define WIDTH {size[0]}\n#define HEIGHT {size[1]}\n"
            + REPORT + body + MAIN)


def check_against_mesa(tmp_path: Path, source: str, name: str = "arrays", minimum: int = 1):
    scene = tmp_path / f"{name}.c"
    scene.write_text(source)
    result = import_script(scene)
    check = check_frame(result.frame, reference_feedback(scene))
    print(check.summary())
    assert check.passes(TOLERANCE, TOLERANCE), check.summary()
    assert check.compared >= minimum, check.summary()
    return result


def line_of(source: str, text: str) -> int:
    return next(i for i, line in enumerate(source.splitlines(), 1) if text in line)


# ---- against Mesa ---------------------------------------------------------------------------

STRIDES = r"""
typedef struct { GLfloat pos[3]; GLfloat normal[3]; } Vertex;              /* one size: 24 bytes */
typedef struct { GLubyte color[4]; GLfloat pos[3]; } ColorVertex;           /* mixed: 16 bytes */
typedef struct { GLdouble pos[3]; GLbyte normal[3]; GLshort tag; GLfloat rgb[3]; } Mixed;  /* 48 bytes */

static GLfloat flat[] = {               /* x y z nx ny nz, stride 24 */
    -0.9f, -0.1f, 0.0f,  0.0f, 0.0f, 1.0f,
    -0.5f, -0.1f, 0.1f,  0.3f, 0.0f, 1.0f,
    -0.9f,  0.3f, 0.0f,  0.0f, 0.4f, 1.0f,
    -0.5f,  0.3f, 0.2f,  0.5f, 0.5f, 0.7f,
};
static Vertex verts[4] = {
    {{-0.4f, -0.1f, 0.0f}, {0.0f, 0.0f, 1.0f}}, {{0.0f, -0.1f, 0.0f}, {0.6f, 0.0f, 0.8f}},
    {{0.0f, 0.3f, 0.1f}, {0.0f, 0.6f, 0.8f}}, {{-0.4f, 0.3f, -0.1f}, {-0.3f, 0.3f, 0.9f}},
};
static ColorVertex coloured[3] = {
    {{255, 0, 0, 255}, {0.1f, -0.1f, 0.0f}}, {{0, 200, 0, 255}, {0.5f, -0.1f, 0.0f}},
    {{10, 20, 250, 128}, {0.3f, 0.3f, 0.0f}},
};
static Mixed mixed[4] = {
    {{0.55, -0.1, 0.0}, {0, 0, 127}, 7, {1.0f, 0.5f, 0.25f}},
    {{0.9, -0.1, 0.1}, {60, 0, 100}, 8, {0.2f, 0.9f, 0.3f}},
    {{0.9, 0.3, 0.0}, {0, -90, 90}, 9, {0.1f, 0.2f, 0.8f}},
    {{0.55, 0.3, -0.2}, {-128, 40, 100}, 10, {0.9f, 0.9f, 0.1f}},
};
static const GLuint quad_indices[] = {0, 1, 2, 0, 2, 3};
static const GLubyte mixed_indices[] = {3, 2, 1, 0};
static const GLshort short_pos[] = {-90, -80, -50, -80, -70, -40};
static const GLbyte byte_normals[] = {0, 0, 127, 50, 50, 100, -60, 20, 110};
static const GLubyte ubyte_colours[] = {255, 128, 0, 0, 255, 64, 30, 60, 255};
static const GLint int_pos[] = {-2, -2, 0, 4, 2, -2, 0, 4, 2, -1, 0, 4, -2, -1, 1, 4};
static const GLshort short_normals[] = {0, 0, 32767, 10000, 0, 30000, 0, -20000, 25000, -32768, 0, 32767};
static const GLushort ushort_colours[] = {65535, 0, 0, 65535, 0, 40000, 0, 30000, 100, 200, 65535, 65535,
                                          30000, 30000, 30000, 65535};
static const GLbyte byte_colours[] = {127, 0, 0, 127, 0, 100, 0, 127, 50, 50, 127, 64, 10, 90, 30, 127};

static void display(void)
{
    GLfloat light[] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLfloat *fan = (GLfloat *) malloc(8 * 4 * sizeof(GLfloat));
    int i;
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    /* a flat float array, stride 24, the normals 12 bytes in */
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), flat);
    glNormalPointer(GL_FLOAT, 24, flat + 3);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    /* an array of structs, stride sizeof(Vertex), pointers to members */
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &verts[0].pos[0]);
    glNormalPointer(GL_FLOAT, sizeof(Vertex), verts[0].normal);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, quad_indices);

    /* a struct mixing doubles, bytes, a short and floats; colours through colour material */
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_DOUBLE, sizeof(Mixed), mixed[0].pos);
    glNormalPointer(GL_BYTE, sizeof(Mixed), &mixed->normal);
    glColorPointer(3, GL_FLOAT, sizeof(Mixed), mixed[0].rgb);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, mixed_indices);
    glDisable(GL_COLOR_MATERIAL);

    /* tight arrays of integer types, then GL_INT positions with w and GL_SHORT normals */
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glScalef(0.01f, 0.01f, 0.01f);
    glVertexPointer(2, GL_SHORT, 0, short_pos);
    glNormalPointer(GL_BYTE, 0, byte_normals);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, ubyte_colours);
    glDisable(GL_LIGHTING);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0.0f, -0.6f, 0.0f);
    glScalef(0.3f, 0.1f, 0.1f);
    glVertexPointer(4, GL_INT, 0, int_pos);
    glNormalPointer(GL_SHORT, 0, short_normals);
    glEnable(GL_COLOR_MATERIAL);
    glColorPointer(4, GL_UNSIGNED_SHORT, 0, ushort_colours);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();

    /* a mixed struct through an unlit colour array, stride sizeof(ColorVertex) */
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ColorVertex), coloured[0].color);
    glVertexPointer(3, GL_FLOAT, sizeof(ColorVertex), &coloured[0].pos);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    /* malloc'd memory, stride 16 (x y z and a spare float), a fan and its outline */
    for (i = 0; i < 8; i++) {
        fan[4 * i] = 0.5f + 0.3f * (float) (i % 3) / 3.0f - 0.1f * (float) (i / 4);
        fan[4 * i + 1] = -0.5f - 0.05f * (float) i;
        fan[4 * i + 2] = 0.0f;
        fan[4 * i + 3] = 99.0f;
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.25f, 0.5f, 0.75f);
    glVertexPointer(3, GL_FLOAT, 16, fan);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 8);
    glDrawArrays(GL_LINE_LOOP, 2, 5);
    glDrawArrays(GL_POINTS, 1, 3);

    /* glArrayElement inside glBegin/glEnd, signed byte colours, a polygon */
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_BYTE, 0, byte_colours);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), verts[0].pos);
    glPushMatrix();
    glTranslatef(0.0f, 0.55f, 0.0f);
    glBegin(GL_POLYGON);
    for (i = 0; i < 4; i++)
        glArrayElement(i);
    glEnd();
    glPopMatrix();
    free(fan);
    glFlush();
}
"""


def test_strides_structs_malloc_and_types_match_mesa(tmp_path):
    result = check_against_mesa(tmp_path, program(STRIDES), minimum=25)
    assert result.gl_errors == []


# Every type of every array, drawn four ways: glDrawArrays, glDrawElements (each index type),
# glArrayElement and a display list; the conversions of the first two differ from the others'.
TYPES_SCENE = r"""
#define N 24
static GLbyte b[4 * N];
static GLubyte ub[4 * N];
static GLshort s[4 * N];
static GLushort us[4 * N];
static GLint si[4 * N];
static GLuint ui[4 * N];
static GLfloat f[4 * N];
static GLdouble d[4 * N];
static GLint ipos[4 * N];
static GLdouble dpos[4 * N];
static GLfloat grid[3 * N];
static GLubyte index8[N];
static GLushort index16[N];
static GLuint index32[N];
static GLuint list = 1;

static void fill(void)
{
    int i;
    for (i = 0; i < 4 * N; i++) {
        b[i] = (GLbyte) (i * 37 - 128);
        ub[i] = (GLubyte) (i * 53 + 7);
        s[i] = (GLshort) (i * 2731 - 32768);
        us[i] = (GLushort) (i * 2741 + 3);
        si[i] = (GLint) (i * 44739243u - 2147483648u);
        ui[i] = (GLuint) i * 44739241u + 5u;
        f[i] = 0.125f * (float) (i % 9) - 0.25f;
        d[i] = 0.1 * (double) (i % 11) - 0.3;
    }
    for (i = 0; i < N; i++) {
        grid[3 * i] = -0.9f + 0.075f * (float) i;
        grid[3 * i + 1] = 0.0f;
        grid[3 * i + 2] = 0.0f;
        ipos[4 * i] = i * 1000 - 12000; ipos[4 * i + 1] = (i % 5) * 1000 - 19000;
        ipos[4 * i + 2] = 0; ipos[4 * i + 3] = 20000;
        dpos[4 * i] = -0.5 + 0.04 * i; dpos[4 * i + 1] = -0.3 - 0.01 * i; dpos[4 * i + 2] = 0.1;
        dpos[4 * i + 3] = 1.25;
        index8[i] = (GLubyte) (N - 1 - i);
        index16[i] = (GLushort) ((i * 7) % N);
        index32[i] = (GLuint) ((i * 5) % N);
    }
}

static void four_ways(int row)
{
    int i;
    glPushMatrix();
    glTranslatef(0.0f, 0.7f - 0.2f * (float) row, 0.0f);
    glDrawArrays(GL_POINTS, 0, N);
    glTranslatef(0.0f, -0.05f, 0.0f);
    glDrawElements(GL_POINTS, N, row % 3 == 0 ? GL_UNSIGNED_BYTE : row % 3 == 1 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                   row % 3 == 0 ? (const GLvoid *) index8 : row % 3 == 1 ? (const GLvoid *) index16
                                                                        : (const GLvoid *) index32);
    glTranslatef(0.0f, -0.05f, 0.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < N; i++)
        glArrayElement(i);
    glEnd();
    glTranslatef(0.0f, -0.05f, 0.0f);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_POINTS, 0, N);
    glEndList();
    glCallList(list);
    glPopMatrix();
}

static void display(void)
{
    static const GLenum colour_types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                          GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    const GLvoid *colour_data[8];
    static const GLenum normal_types[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    const GLvoid *normal_data[5];
    GLfloat zero[] = {0.0f, 0.0f, 0.0f, 1.0f}, one[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat left[] = {-1.0f, 0.0f, 0.0f, 0.0f}, up[] = {0.0f, 1.0f, 0.0f, 0.0f};
    int t;
    colour_data[0] = b; colour_data[1] = ub; colour_data[2] = s; colour_data[3] = us;
    colour_data[4] = si; colour_data[5] = ui; colour_data[6] = f; colour_data[7] = d;
    normal_data[0] = b; normal_data[1] = s; normal_data[2] = si; normal_data[3] = f; normal_data[4] = d;
    fill();
    glVertexPointer(3, GL_FLOAT, 0, grid);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (t = 0; t < 8; t++) {          /* colours: size 4, then size 3 from the same data */
        glColorPointer(4 - (t & 1), colour_types[t], 0, colour_data[t]);
        four_ways(t % 4);
        glPushMatrix();
        glTranslatef(0.03f * (float) (t / 4 + 1), 0.0f, 0.0f);
        glColorPointer(3 + (t & 1), colour_types[t], 0, colour_data[t]);
        four_ways(t % 4);
        glPopMatrix();
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    /* lit so that each normal component shows: -x by the left light, +y by the upper one */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, one);
    glLightfv(GL_LIGHT0, GL_POSITION, left);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, one);
    glLightfv(GL_LIGHT1, GL_POSITION, up);
    glPushMatrix();
    glTranslatef(0.0f, 0.05f, 0.0f);
    for (t = 0; t < 5; t++) {
        glNormalPointer(normal_types[t], 0, normal_data[t]);
        four_ways(t);
    }
    glPopMatrix();
    /* vertices of every type and size, from the same data (scaled into view) */
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
    glPushMatrix();
    glTranslatef(0.0f, -0.6f, 0.0f);
    glScalef(0.00001f, 0.00001f, 0.00001f);
    glVertexPointer(2, GL_SHORT, 0, s);
    glDrawArrays(GL_POINTS, 0, N);
    glVertexPointer(3, GL_SHORT, 8, s);
    glDrawArrays(GL_POINTS, 0, N);
    glPopMatrix();
    glVertexPointer(4, GL_INT, 0, ipos);
    glDrawArrays(GL_POINTS, 0, N);
    glVertexPointer(2, GL_FLOAT, 0, f);
    glDrawArrays(GL_POINTS, 0, N);
    glVertexPointer(4, GL_DOUBLE, 0, dpos);
    glDrawArrays(GL_POINTS, 0, N);
    glVertexPointer(3, GL_DOUBLE, 32, d);
    glBegin(GL_POINTS);
    for (t = 0; t < N; t++)
        glArrayElement(t);
    glEnd();
    glFlush();
}
"""


def test_every_type_through_every_draw_matches_mesa(tmp_path):
    result = check_against_mesa(tmp_path, program(TYPES_SCENE, size=(128, 128)), minimum=2000)
    assert result.gl_errors == []


INTERLEAVED = r"""
typedef struct { GLfloat v[2]; } V2F;
typedef struct { GLfloat v[3]; } V3F;
typedef struct { GLubyte c[4]; GLfloat v[2]; } C4UB_V2F;
typedef struct { GLubyte c[4]; GLfloat v[3]; } C4UB_V3F;
typedef struct { GLfloat c[3]; GLfloat v[3]; } C3F_V3F;
typedef struct { GLfloat n[3]; GLfloat v[3]; } N3F_V3F;
typedef struct { GLfloat c[4]; GLfloat n[3]; GLfloat v[3]; } C4F_N3F_V3F;
typedef struct { GLubyte c[4]; GLfloat v[3]; GLdouble extra; GLshort more; } Padded;  /* stride 32 */

static V2F v2f[3] = {{{-0.9f, 0.6f}}, {{-0.7f, 0.6f}}, {{-0.8f, 0.9f}}};
static V3F v3f[3] = {{{-0.6f, 0.6f, 0.1f}}, {{-0.4f, 0.6f, 0.1f}}, {{-0.5f, 0.9f, 0.0f}}};
static C4UB_V2F c4ub_v2f[3] = {{{255, 0, 0, 255}, {-0.3f, 0.6f}}, {{0, 255, 0, 255}, {-0.1f, 0.6f}},
                               {{0, 0, 255, 200}, {-0.2f, 0.9f}}};
static C4UB_V3F c4ub_v3f[4] = {{{7, 100, 200, 255}, {0.0f, 0.6f, 0.0f}}, {{200, 7, 100, 255}, {0.2f, 0.6f, 0.0f}},
                               {{100, 200, 7, 255}, {0.2f, 0.9f, 0.0f}}, {{1, 2, 3, 4}, {0.0f, 0.9f, 0.0f}}};
static C3F_V3F c3f_v3f[3] = {{{0.9f, 0.1f, 0.1f}, {0.3f, 0.6f, 0.0f}}, {{0.1f, 0.9f, 0.1f}, {0.5f, 0.6f, 0.0f}},
                             {{0.1f, 0.1f, 0.9f}, {0.4f, 0.9f, 0.0f}}};
static N3F_V3F n3f_v3f[3] = {{{0.0f, 0.0f, 1.0f}, {-0.9f, 0.1f, 0.0f}}, {{0.6f, 0.0f, 0.8f}, {-0.6f, 0.1f, 0.0f}},
                             {{0.0f, 0.6f, 0.8f}, {-0.75f, 0.4f, 0.0f}}};
static C4F_N3F_V3F c4f_n3f_v3f[3] = {
    {{0.9f, 0.2f, 0.2f, 1.0f}, {0.0f, 0.0f, 1.0f}, {-0.4f, 0.1f, 0.0f}},
    {{0.2f, 0.9f, 0.2f, 1.0f}, {0.5f, 0.5f, 0.7f}, {-0.1f, 0.1f, 0.0f}},
    {{0.2f, 0.2f, 0.9f, 1.0f}, {-0.5f, 0.5f, 0.7f}, {-0.25f, 0.4f, 0.0f}}};
static Padded padded[3] = {{{250, 250, 0, 255}, {0.1f, 0.1f, 0.0f}, 1.0, 2}, {{0, 250, 250, 255}, {0.4f, 0.1f, 0.0f}, 3.0, 4},
                           {{250, 0, 250, 255}, {0.25f, 0.4f, 0.0f}, 5.0, 6}};
/* a plain float array: C4F_N3F_V3F with a spare float per vertex (stride 44) */
static GLfloat plain[] = {
    1.0f, 1.0f, 0.0f, 1.0f,  0.0f, 0.0f, 1.0f,  0.5f, 0.1f, 0.0f,  -7.0f,
    0.0f, 1.0f, 1.0f, 1.0f,  0.3f, 0.3f, 0.9f,  0.9f, 0.1f, 0.0f,  -7.0f,
    1.0f, 0.0f, 1.0f, 1.0f,  0.0f, 0.5f, 0.9f,  0.7f, 0.4f, 0.0f,  -7.0f,
};

static void display(void)
{
    GLfloat light[] = {0.2f, 0.4f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHT0);
    glInterleavedArrays(GL_V2F, 0, v2f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glInterleavedArrays(GL_V3F, 0, v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glInterleavedArrays(GL_C4UB_V2F, 0, c4ub_v2f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glInterleavedArrays(GL_C4UB_V3F, sizeof(C4UB_V3F), c4ub_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glInterleavedArrays(GL_C4UB_V3F, sizeof(Padded), padded);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_LIGHTING);
    glInterleavedArrays(GL_N3F_V3F, 0, n3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_COLOR_MATERIAL);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, c4f_n3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glInterleavedArrays(GL_C4F_N3F_V3F, 11 * sizeof(GLfloat), plain);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBegin(GL_TRIANGLES);                         /* and glArrayElement over the same arrays */
    glArrayElement(2); glArrayElement(1); glArrayElement(0);
    glEnd();
    /* the format also disables what it lacks: V3F after C4F_N3F_V3F draws with the current colour */
    glDisable(GL_LIGHTING);
    glColor3f(0.5f, 0.25f, 0.125f);
    glPushMatrix();
    glTranslatef(0.0f, -0.5f, 0.0f);
    glInterleavedArrays(GL_V3F, sizeof(N3F_V3F), n3f_v3f[0].v);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    glFlush();
}
"""


def test_interleaved_formats_match_mesa(tmp_path):
    result = check_against_mesa(tmp_path, program(INTERLEAVED), minimum=12)
    assert result.gl_errors == []


LISTS_AND_CURRENT = r"""
static GLfloat pos[] = {-0.3f, -0.3f, 0.0f, 0.3f, -0.3f, 0.0f, 0.0f, 0.3f, 0.0f};
static GLbyte colours[] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
static GLbyte normals[] = {0, 0, 127, 0, 127, 0, 127, 0, 0};
static const GLubyte indices[] = {2, 1, 0};

static void probe(void)          /* a triangle with no colour or normal of its own: shows the current ones */
{
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.1f, -0.1f); glVertex2f(0.1f, -0.1f); glVertex2f(0.0f, 0.1f);
    glEnd();
}

static void step(void)
{
    glTranslatef(0.0f, 0.0f, -0.02f);
}

static void display(void)
{
    GLfloat light[] = {0.0f, 0.0f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHT0);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_BYTE, 0, colours);
    glNormalPointer(GL_BYTE, 0, normals);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    /* outside lists: glDrawArrays/glDrawElements leave the current colour; glArrayElement sets it */
    glColor3f(0.125f, 0.25f, 0.375f);
    glDrawArrays(GL_TRIANGLES, 0, 3); step(); probe(); step();
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices); step(); probe(); step();
    glBegin(GL_TRIANGLES); glArrayElement(0); glArrayElement(1); glArrayElement(2); glEnd(); step(); probe(); step();
    glArrayElement(1); step(); probe(); step();          /* outside glBegin/glEnd: only the attributes */

    /* a list captures the arrays when compiled; client state is not compiled but executed */
    glColor3f(0.5f, 0.5f, 0.5f);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
    glEndList();
    step(); probe(); step();                            /* compiling changed nothing current */
    colours[0] = 127; pos[0] = -0.5f;                   /* too late for the list */
    glEnableClientState(GL_COLOR_ARRAY);
    glCallList(1); step(); probe(); step();             /* the list's run leaves the current colour */
    glDrawArrays(GL_TRIANGLES, 0, 3); step();           /* the new values, outside the list */
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    step(); probe(); step();                            /* GL_COMPILE_AND_EXECUTE's run sets it */
    glColor3f(0.5f, 0.25f, 0.5f);
    glCallList(2); step(); probe(); step();
    glNewList(3, GL_COMPILE);
    glBegin(GL_TRIANGLES); glArrayElement(2); glArrayElement(0); glArrayElement(1); glEnd();
    glEndList();
    glCallList(3); step(); probe(); step();             /* compiled glArrayElement: as glColor */
    /* Mesa's nodes of vertex data: a draw's last colour carries on to the next primitive of the
       node, and the node's last primitive decides whether the list's run sets the current colour */
    glColor3f(0.75f, 0.75f, 0.25f);
    glNewList(5, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBegin(GL_TRIANGLES); glVertex2f(0.5f, 0.5f); glVertex2f(0.6f, 0.5f); glVertex2f(0.5f, 0.6f); glEnd();
    glEndList();
    glColor3f(0.25f, 0.75f, 0.25f);
    glCallList(5); step(); probe(); step();             /* the node ends with glBegin/glEnd: set */
    glNewList(6, GL_COMPILE);
    glBegin(GL_TRIANGLES); glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(0.5f, 0.5f); glVertex2f(0.6f, 0.5f);
    glVertex2f(0.5f, 0.6f); glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glEnableClientState(GL_COLOR_ARRAY);
    glColor3f(0.25f, 0.25f, 0.75f);
    glCallList(6); step(); probe(); step();             /* the node ends with a draw: left */
    glNewList(7, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glTranslatef(0.0f, 0.0f, -0.01f);                   /* a compiled call: a new node */
    glBegin(GL_TRIANGLES); glVertex2f(0.5f, 0.5f); glVertex2f(0.6f, 0.5f); glVertex2f(0.5f, 0.6f); glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
    glEndList();
    glEnableClientState(GL_COLOR_ARRAY);
    glColor3f(0.5f, 0.75f, 0.75f);
    glCallList(7); step(); probe(); step();

    /* lit: the current normal after each */
    glEnable(GL_LIGHTING);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3); step(); probe(); step();
    glCallList(1); step(); probe(); step();
    glBegin(GL_TRIANGLES); glArrayElement(1); glArrayElement(2); glArrayElement(0); glEnd(); step(); probe(); step();

    /* colour material: the material tracks the current colour, which the draw leaves */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glColor3f(0.125f, 0.5f, 0.25f);
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3); step();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1.0f, 1.0f, 1.0f);
    probe(); step();

    /* GL_VERTEX_ARRAY disabled: Mesa draws every vertex at the origin (nothing from a list) */
    glDisable(GL_LIGHTING);
    glEnableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glDrawArrays(GL_POINTS, 0, 3);
    glDrawElements(GL_LINES, 2, GL_UNSIGNED_BYTE, indices);
    glNewList(4, GL_COMPILE);
    glDrawArrays(GL_POINTS, 0, 3);
    glEndList();
    glCallList(4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_POINTS, 0, 2);
    glPopMatrix();
    glFlush();
}
"""


def test_lists_and_current_values_after_draws_match_mesa(tmp_path):
    result = check_against_mesa(tmp_path, program(LISTS_AND_CURRENT), minimum=30)
    assert result.gl_errors == []
    # What the feedback shows, stated here too: the probe after glDrawArrays has the colour
    # set before it, the probe after glArrayElement the last element's colour.
    probes = [p for p in result.frame.primitives
              if p.positions.shape == (3, 4) and p.positions[0, 0] == np.float32(-0.1)]
    assert np.allclose(probes[0].colors[0], (0.125, 0.25, 0.375, 1.0))
    assert np.allclose(probes[1].colors[0], (0.125, 0.25, 0.375, 1.0))
    assert np.allclose(probes[2].colors[0], ((2 * 90 + 1) / 255, (2 * 100 + 1) / 255, (2 * 110 + 1) / 255,
                                              (2 * 120 + 1) / 255))


ERRORS = r"""
static const GLfloat pos[] = {-0.3f, -0.3f, 0.0f, 0.3f, -0.3f, 0.0f, 0.0f, 0.3f, 0.0f, 0.3f, 0.3f, 0.0f};
static const GLfloat other[] = {-0.9f, -0.9f, 0.0f, -0.7f, -0.9f, 0.0f, -0.8f, -0.7f, 0.0f};
static const GLfloat colours[] = {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f};
static const GLubyte indices[] = {0, 1, 2};
#define ERR report((GLint) glGetError())

static void display(void)
{
    GLint value;
    GLvoid *got;
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, colours);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    /* invalid pointer calls change nothing: each draw below still uses pos/colours */
    glVertexPointer(1, GL_FLOAT, 0, other); ERR;
    glVertexPointer(5, GL_FLOAT, 0, other); ERR;
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, other); ERR;
    glVertexPointer(1, GL_UNSIGNED_BYTE, -4, other); ERR;       /* stride first */
    glVertexPointer(1, GL_BYTE, 0, other); ERR;                 /* type before size */
    glNormalPointer(GL_UNSIGNED_BYTE, 0, other); ERR;
    glNormalPointer(GL_UNSIGNED_BYTE, -12, other); ERR;
    glColorPointer(2, GL_FLOAT, 0, other); ERR;
    glColorPointer(3, 0x1407, 0, other); ERR;
    glColorPointer(2, GL_FLOAT, -1, other); ERR;
    glDrawArrays(GL_TRIANGLES, 0, 3);
    /* Mesa records a negative stride's error but keeps the array when all else is valid */
    glVertexPointer(2, GL_FLOAT, -4, other); ERR;
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &value); report(-value);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &value); report(value);
    glNormalPointer(GL_BYTE, -12, other); ERR;
    glGetIntegerv(GL_NORMAL_ARRAY_STRIDE, &value); report(-value);
    glColorPointer(4, GL_UNSIGNED_BYTE, -1, other); ERR;
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &value); report(value);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, colours);
    glEnableClientState(0x1234); ERR;
    glDisableClientState(GL_LIGHTING); ERR;
    glDrawArrays(0x1234, 0, 3); ERR;
    glDrawArrays(GL_TRIANGLES, 0, -1); ERR;
    glDrawArrays(0x1234, 0, -1); ERR;                            /* count first */
    glDrawArrays(GL_TRIANGLES, 0, 0); ERR;
    glDrawElements(GL_TRIANGLES, 3, GL_BYTE, indices); ERR;
    glDrawElements(GL_TRIANGLES, -1, GL_BYTE, indices); ERR;
    glDrawElements(0x1234, 3, GL_UNSIGNED_BYTE, indices); ERR;
    glDrawElements(0x1234, -3, GL_FLOAT, indices); ERR;
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, indices); ERR;
    glDrawRangeElements(0x1234, 0, 2, 3, GL_UNSIGNED_BYTE, indices); ERR;
    glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_BYTE, indices); ERR;
    glInterleavedArrays(0x1234, 0, other); ERR;
    glInterleavedArrays(GL_V3F, -1, other); ERR;
    glInterleavedArrays(0x1234, -1, other); ERR;
    glDrawArrays(GL_TRIANGLES, 1, 3);
    /* between glBegin and glEnd: GL_INVALID_OPERATION, nothing changes or is drawn */
    glBegin(GL_TRIANGLES); glDrawArrays(GL_TRIANGLES, 0, 3); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glVertexPointer(3, GL_FLOAT, 0, other); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glDisableClientState(GL_COLOR_ARRAY); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glInterleavedArrays(GL_V3F, 0, other); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT); glEnd(); ERR;
    glBegin(GL_TRIANGLES); glPopClientAttrib(); glEnd(); ERR;
    glPushMatrix();
    glTranslatef(0.0f, 0.5f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    /* in a list: compiled, raised when the list runs (mode, then count, then type) */
    glNewList(1, GL_COMPILE);
    glDrawArrays(0x1234, 0, -1);
    glVertexPointer(7, GL_FLOAT, 0, other);                    /* executed now */
    glEndList(); ERR;
    glCallList(1); ERR;
    glNewList(1, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, -1, GL_FLOAT, indices);
    glEndList(); ERR;
    glCallList(1); ERR;
    glNewList(1, GL_COMPILE);
    glDrawElements(0x1234, -1, GL_FLOAT, indices);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList(); ERR;
    glCallList(1); ERR;
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glDrawArrays(GL_TRIANGLES, 0, -1); ERR;                    /* now, and again at each run */
    glEndList();
    glCallList(2); ERR;
    /* the client attribute stack: 16 deep, restores the array state */
    glPopClientAttrib(); ERR;
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glInterleavedArrays(GL_V3F, 0, other);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &value); report(value);
    report(glIsEnabled(GL_COLOR_ARRAY));
    glPopClientAttrib(); ERR;
    report(glIsEnabled(GL_COLOR_ARRAY));
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &value); report(value);
    for (value = 0; value < 17; value++)
        glPushClientAttrib(value % 2 ? GL_CLIENT_ALL_ATTRIB_BITS : GL_CLIENT_PIXEL_STORE_BIT);
    ERR;
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &value); report(value);
    for (value = 0; value < 16; value++)
        glPopClientAttrib();
    ERR;
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glVertexPointer(2, GL_FLOAT, 12, other);
    glPopClientAttrib();                                        /* the pixel-store bit keeps the arrays */
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &value); report(value);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &value); report(value);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &value); report(value);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &value); report(value);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &value); report(value);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &value); report(value);
    glGetBooleanv(GL_VERTEX_ARRAY, (GLboolean *) &value); report(value & 255);
    report(glIsEnabled(GL_NORMAL_ARRAY));
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &got);
    report(got == (GLvoid *) other);
    glInterleavedArrays(GL_C3F_V3F, 0, pos);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &got);
    report(got == (GLvoid *) (pos + 3));
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &got);
    report(got == (GLvoid *) pos);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &value); report(value);
    glGetPointerv(0x1234, &got); ERR;
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, colours);
    glPushMatrix();
    glTranslatef(0.0f, -0.5f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    glFlush();
}
"""


def test_errors_stack_and_queries_match_mesa(tmp_path):
    source = program(ERRORS, size=(128, 96))
    result = check_against_mesa(tmp_path, source, minimum=60)
    # each error names the call's line (a list's, where the list ran)
    assert len(result.gl_errors) >= 35
    lines = {record.position[1] for record in result.gl_errors}
    assert line_of(source, "glVertexPointer(1, GL_FLOAT, 0, other); ERR;") in lines
    assert line_of(source, "glDrawArrays(0x1234, 0, -1);") in lines
    first = result.gl_errors[0]
    assert first.function == "glVertexPointer" and first.code == 0x0501
    assert first.position[1:] == (line_of(source, "glVertexPointer(1, GL_FLOAT, 0, other); ERR;"), 5)


# ---- the same vertices as immediate mode ----------------------------------------------------

EQUIVALENT_ARRAYS = r"""
typedef struct { GLfloat pos[3]; GLfloat normal[3]; GLubyte rgba[4]; } V;
static V v[5] = {{{0, 0, 0}, {0, 0, 1}, {255, 0, 0, 255}}, {{1, 0, 0}, {0, 1, 0}, {0, 255, 0, 255}},
                 {{1, 1, 0}, {1, 0, 0}, {0, 0, 255, 255}}, {{0, 1, 1}, {0.5f, 0.5f, 0}, {9, 99, 199, 255}},
                 {{0.5f, 2, 0}, {0, 0.5f, 0.5f}, {1, 2, 3, 4}}};
static const GLushort idx[] = {4, 0, 3, 1, 2};
static void display(void)
{
    int i;
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glVertexPointer(3, GL_FLOAT, sizeof(V), v[0].pos);
    glNormalPointer(GL_FLOAT, sizeof(V), v[0].normal);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(V), v[0].rgba);
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY);
    DRAWS
    glFlush();
}
"""
EQUIVALENT_IMMEDIATE = r"""
typedef struct { GLfloat pos[3]; GLfloat normal[3]; GLubyte rgba[4]; } V;
static V v[5] = {{{0, 0, 0}, {0, 0, 1}, {255, 0, 0, 255}}, {{1, 0, 0}, {0, 1, 0}, {0, 255, 0, 255}},
                 {{1, 1, 0}, {1, 0, 0}, {0, 0, 255, 255}}, {{0, 1, 1}, {0.5f, 0.5f, 0}, {9, 99, 199, 255}},
                 {{0.5f, 2, 0}, {0, 0.5f, 0.5f}, {1, 2, 3, 4}}};
static const GLushort idx[] = {4, 0, 3, 1, 2};
static void display(void)
{
    int i;
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    DRAWS
    glFlush();
}
"""


def _frame_of(tmp_path: Path, name: str, source: str):
    scene = tmp_path / f"{name}.c"
    scene.write_text(source)
    return import_script(scene).frame


def _same_primitives(a, b) -> None:
    assert len(a.primitives) == len(b.primitives)
    for p, q in zip(a.primitives, b.primitives):
        assert p.mode == q.mode
        for field in ("positions", "normals", "colors"):
            assert np.array_equal(getattr(p, field), getattr(q, field)), field
        assert [s.front for s in p.setups] == [s.front for s in q.setups]


@pytest.mark.parametrize("arrays, immediate", [
    ("glDrawArrays(GL_TRIANGLE_STRIP, 0, 5);",
     "glBegin(GL_TRIANGLE_STRIP); for (i = 0; i < 5; i++) { glNormal3fv(v[i].normal); glVertex3fv(v[i].pos); }"
     " glEnd();"),
    ("glDrawElements(GL_TRIANGLE_FAN, 5, GL_UNSIGNED_SHORT, idx);",
     "glBegin(GL_TRIANGLE_FAN); for (i = 0; i < 5; i++) { glNormal3fv(v[idx[i]].normal); "
     "glVertex3fv(v[idx[i]].pos); } glEnd();"),
    ("glEnableClientState(GL_COLOR_ARRAY); glEnable(GL_COLOR_MATERIAL); "
     "glBegin(GL_QUADS); for (i = 0; i < 4; i++) glArrayElement(i); glEnd();",
     "glEnable(GL_COLOR_MATERIAL); glBegin(GL_QUADS); for (i = 0; i < 4; i++) { glColor4ubv(v[i].rgba); "
     "glNormal3fv(v[i].normal); glVertex3fv(v[i].pos); } glEnd();"),
    ("glEnableClientState(GL_COLOR_ARRAY); glNewList(1, GL_COMPILE); glDrawArrays(GL_POLYGON, 0, 5); glEndList();"
     " glCallList(1);",
     "glBegin(GL_POLYGON); for (i = 0; i < 5; i++) { glColor4ubv(v[i].rgba); glNormal3fv(v[i].normal); "
     "glVertex3fv(v[i].pos); } glEnd();"),
], ids=["draw arrays", "draw elements", "array element", "draw arrays in a list"])
def test_array_draws_record_what_immediate_mode_records(tmp_path, arrays, immediate):
    _same_primitives(_frame_of(tmp_path, "arrays", program(EQUIVALENT_ARRAYS.replace("DRAWS", arrays))),
                     _frame_of(tmp_path, "immediate", program(EQUIVALENT_IMMEDIATE.replace("DRAWS", immediate))))


def test_draws_leave_current_values_and_array_element_sets_them(tmp_path):
    from legacy_gl.addon.script.libraries.gl_library import GLLibrary
    from legacy_gl.addon.script.runtime.interface import ScriptContext
    from legacy_gl.addon.script.runtime.memory import Ptr
    gl = GLLibrary(ScriptContext())
    f = gl.functions
    f["glVertexPointer"](2, 0x1406, 0, Ptr([0.0, 0.0, 1.0, 0.0, 0.0, 1.0], 0, 4))
    f["glColorPointer"](3, 0x1401, 0, Ptr([255, 0, 0, 0, 255, 0, 0, 0, 255], 0, 1))
    f["glEnableClientState"](0x8074)
    f["glEnableClientState"](0x8076)
    f["glColor4f"](0.5, 0.5, 0.5, 1.0)
    f["glDrawArrays"](0x0004, 0, 3)
    assert gl.state.current_color == (0.5, 0.5, 0.5, 1.0)
    assert gl.state.primitives[-1].colors.tolist() == [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]]
    f["glArrayElement"](1)
    assert gl.state.current_color == (0.0, 1.0, 0.0, 1.0)


# ---- what the memory model cannot express, and other refusals ---------------------------

REFUSED = r"""
typedef struct { GLubyte c[4]; GLfloat v[3]; } CV;
static CV cv[3];
static GLfloat data[64];
static GLdouble doubles[64];
static GLubyte bytes[64];
static const GLubyte idx[] = {0, 1, 2};
static void display(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    SETUP
    glFlush();
}
"""


@pytest.mark.parametrize("setup, message", [
    ("glVertexPointer(3, GL_FLOAT, 14, data); glDrawArrays(GL_POINTS, 0, 3);",
     r"stride of 14 bytes .* not a whole number of its 4-byte elements"),
    ("glColorPointer(4, GL_UNSIGNED_BYTE, 0, data); glEnableClientState(GL_COLOR_ARRAY); "
     "glVertexPointer(3, GL_FLOAT, 0, data); glDrawArrays(GL_POINTS, 0, 3);",
     r"read as GL_UNSIGNED_BYTE .* array of 4-byte elements"),
    ("glVertexPointer(3, GL_FLOAT, 0, doubles); glDrawArrays(GL_POINTS, 0, 3);",
     r"read as GL_FLOAT .* array of 8-byte elements"),
    ("glVertexPointer(3, GL_INT, 0, data); glDrawArrays(GL_POINTS, 0, 3);",
     r"holds 0.0 where GL_INT needs an integer"),
    ("glVertexPointer(3, GL_FLOAT, sizeof(CV), cv[0].c); glDrawArrays(GL_POINTS, 0, 3);",
     r"component 0 .* lies at byte 0 of a struct laid out as"),
    ("glInterleavedArrays(GL_C4UB_V3F, 0, data); glDrawArrays(GL_POINTS, 0, 3);",
     r"read as GL_UNSIGNED_BYTE"),
    ("glInterleavedArrays(GL_C4UB_V3F, 0, bytes); glDrawArrays(GL_POINTS, 0, 3);",
     r"read as GL_FLOAT .* array of 1-byte elements|holds 0 where GL_FLOAT"),
    ("glInterleavedArrays(GL_C4UB_V3F, 12, cv); glDrawArrays(GL_POINTS, 0, 3);",
     r"element 1 of the vertex array lies at byte 16"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glDrawArrays(GL_TRIANGLES, 20, 3);",
     r"element 22 of the vertex array lies outside its script array"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glDrawElements(GL_TRIANGLES, 4, GL_UNSIGNED_BYTE, idx);",
     r"element 3 of the index array lies outside"),
    ("glVertexPointer(3, GL_FLOAT, 0, 0); glDrawArrays(GL_POINTS, 0, 3);", r"vertex array's pointer is NULL"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, 0);",
     r"the indices pointer is NULL"),
    ("glInterleavedArrays(GL_T2F_V3F, 0, data);", r"glInterleavedArrays\(GL_T2F_V3F\): textures"),
    ("glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 0, data);", r"textures"),
    ("glEnableClientState(GL_TEXTURE_COORD_ARRAY);", r"GL_TEXTURE_COORD_ARRAY\): textures"),
    ("glTexCoordPointer(2, GL_FLOAT, 0, data);", r"glTexCoordPointer: textures"),
    ("glVertexPointer(3, 0x140B, 0, data);", r"GL_HALF_FLOAT"),
    ("glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, bytes);", r"GL_BGRA colours are not modelled"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glDrawArrays(0xA, 0, 2);", r"GL_LINES_ADJACENCY"),
    ("glVertexPointer(3, GL_FLOAT, -12, data); glDrawArrays(GL_POINTS, 0, 2);",
     r"keeps the negative stride -12 of its pointer call"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glNewList(1, GL_COMPILE); glBegin(GL_TRIANGLES); "
     "glDrawArrays(GL_TRIANGLES, 0, 3); glEnd(); glEndList();", r"between glBegin and glEnd while a display list"),
    ("glVertexPointer(3, GL_FLOAT, 0, data); glDrawRangeElements(GL_POINTS, 0, 1, 3, GL_UNSIGNED_BYTE, idx);",
     r"index 2 lies outside the range \[0, 1\]"),
    ("glDisableClientState(GL_VERTEX_ARRAY); glDrawArrays(GL_POINTS, 0, 100000000);",
     r"exceed the importer's limit"),
], ids=lambda value: None if value.startswith("gl") else value[:40])
def test_what_cannot_be_expressed_is_a_script_error_with_its_position(tmp_path, setup, message):
    source = program(REFUSED.replace("SETUP", setup))
    scene = tmp_path / "refused.c"
    scene.write_text(source)
    with pytest.raises(ScriptError, match=message) as raised:
        import_script(scene)
    position = raised.value.position
    assert position is not None and position.file.endswith("refused.c")
    assert position.line == line_of(source, setup.split(";")[0])
    assert position.column > 0


def test_mixed_size_structs_carry_their_byte_layout():
    from legacy_gl.addon.script.c.ctypes_model import ArrayType, DOUBLE, FLOAT, INT, SHORT, StructType, UCHAR
    from legacy_gl.addon.script.c.slot_layout import slot_layout
    uniform = StructType("u")
    uniform.complete([("pos", ArrayType(FLOAT, 3)), ("n", ArrayType(FLOAT, 3)), ("id", INT)])
    assert slot_layout(ArrayType(uniform, 10)) is None
    mixed = StructType("m")
    mixed.complete([("pos", ArrayType(DOUBLE, 3)), ("normal", ArrayType(UCHAR, 3)), ("tag", SHORT),
                    ("rgb", ArrayType(FLOAT, 3))])
    layout = slot_layout(ArrayType(ArrayType(mixed, 2), 3))
    assert layout.size == 48
    assert layout.offsets == (0, 8, 16, 24, 25, 26, 28, 32, 36, 40)
    assert layout.sizes == (8, 8, 8, 1, 1, 1, 2, 4, 4, 4)
    assert layout.slot_at(48 + 32) == 10 + 7 and layout.slot_at(27) is None and layout.byte_of(17) == 48 + 32


# llvmpipe rasterises GL_QUADS from glDrawElements, and from any display list, along the
# diagonal feedback reports (0, 1, 3), (1, 2, 3); glBegin's and glDrawArrays' quads along 0-2.
QUAD_SPLIT = r"""
static const GLfloat pos[] = {0, 0, 0, 1, 0.1f, 0, 1.1f, 1, 0, -0.1f, 0.9f, 0, 0, 2, 0, 1, 2.1f, 0};
static const GLfloat col[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 1, 0, 1, 1};
static const GLubyte quads[] = {0, 1, 2, 3, 3, 2, 5, 4};
static GLfloat flat_pos[24], flat_col[24];

static void vertex(int i) { glColor3fv(col + 3 * i); glVertex3fv(pos + 3 * i); }

static void display(void)
{
    int k, i;
    for (i = 0; i < 24; i++) {
        flat_pos[i] = pos[3 * quads[i / 3] + i % 3];
        flat_col[i] = col[3 * quads[i / 3] + i % 3];
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (k = 0; k < 2; k++) {
        glShadeModel(k ? GL_FLAT : GL_SMOOTH);
        glLoadIdentity();
        glTranslatef(-0.9f + k, -0.9f, 0.0f);
        glScalef(0.35f, 0.5f, 1.0f);
        glVertexPointer(3, GL_FLOAT, 0, DRAWS_ELEMENTS ? pos : flat_pos);
        glColorPointer(3, GL_FLOAT, 0, DRAWS_ELEMENTS ? col : flat_col);
        DRAW
    }
    glFlush();
}
"""
QUAD_DRAWS = {
    "elements": (1, "glDrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, quads);"),
    "range elements": (1, "glDrawRangeElements(GL_QUADS, 0, 5, 8, GL_UNSIGNED_BYTE, quads);"),
    "arrays in a list": (0, "glNewList(1, GL_COMPILE); glDrawArrays(GL_QUADS, 0, 8); glEndList(); glCallList(1);"),
    "elements in a list": (1, "glNewList(1, GL_COMPILE); glDrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, quads); "
                              "glEndList(); glCallList(1);"),
    "arrays": (0, "glDrawArrays(GL_QUADS, 0, 8);"),
    "arrays, compile and execute": (0, "glNewList(1, GL_COMPILE_AND_EXECUTE); glDrawArrays(GL_QUADS, 0, 8); "
                                       "glEndList();"),
    "triangles 013 123": (1, "glBegin(GL_TRIANGLES); vertex(0); vertex(1); vertex(3); vertex(1); vertex(2); "
                             "vertex(3); vertex(3); vertex(2); vertex(4); vertex(2); vertex(5); vertex(4); glEnd();"),
    "glBegin quads": (1, "glBegin(GL_QUADS); for (i = 0; i < 8; i++) vertex(quads[i]); glEnd();"),
}


def test_quads_are_recorded_as_llvmpipe_rasterises_them(tmp_path):
    from legacy_gl.addon.gl.enums import GL_QUADS, GL_TRIANGLES
    from legacy_gl.addon.reference.harness import render_reference
    images, modes = {}, {}
    for name, (elements, draw) in QUAD_DRAWS.items():
        scene = tmp_path / f"{name.replace(' ', '_').replace(',', '')}.c"
        scene.write_text(program(QUAD_SPLIT.replace("DRAWS_ELEMENTS", str(elements)).replace("DRAW", draw),
                                 size=(200, 120)))
        images[name] = render_reference(scene).astype(int)
        frame = import_script(scene).frame
        modes[name] = [p.mode for p in frame.primitives]
        if name != "glBegin quads" and not name.startswith("triangles"):
            check = check_frame(frame, reference_feedback(scene))
            assert check.passes(TOLERANCE, TOLERANCE), check.summary()
    assert np.abs(images["triangles 013 123"] - images["glBegin quads"]).max() > 100   # the split shows
    for name in ("elements", "range elements", "arrays in a list", "elements in a list"):
        assert np.array_equal(images[name], images["triangles 013 123"]), name
        assert modes[name] == [GL_TRIANGLES, GL_TRIANGLES], name
    for name in ("arrays", "arrays, compile and execute"):
        assert np.array_equal(images[name], images["glBegin quads"]), name
        assert modes[name] == [GL_QUADS, GL_QUADS], name
