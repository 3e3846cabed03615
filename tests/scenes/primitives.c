/* primitives.c: every glBegin mode in one frame, lit and unlit, in a
 * 4 x 3 grid of cells.
 *
 * Covers: GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP (lit, since GL
 * lights points and lines too, and unlit), GL_TRIANGLES, GL_TRIANGLE_STRIP,
 * GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON (lit: flat shading
 * takes its first vertex's colour, the others' last), flat shading (key
 * 'f' for smooth), a vertex with w = 2 (glVertex4f), a lit cell with a
 * positional light, gluOrtho2D, unlit per-vertex
 * colours.
 * C: a switch over GLenum values, a table of GLenum, the ternary operator
 * nested, post- and pre-increment, integer division and modulo for grid
 * coordinates, a local array of floats filled in a loop. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

static const GLenum modes[] = {
    GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_TRIANGLES, GL_LINE_LOOP,
};
static GLenum shading = GL_FLAT;

/* Six to eight vertices around the cell's centre, each with its own colour and normal. */
static void cell(GLenum mode)
{
    GLfloat xs[8], ys[8];
    int count = mode == GL_QUADS || mode == GL_QUAD_STRIP ? 8 : mode == GL_POLYGON ? 7 : 6;
    for (int i = 0; i < count; i++) {
        switch (mode) {
        case GL_TRIANGLE_STRIP:
        case GL_QUAD_STRIP:
            xs[i] = -0.8f + 1.6f * (i / 2) / (count / 2 - 1);
            ys[i] = (i % 2) ? 0.6f : -0.6f;
            break;
        case GL_QUADS: {
            static const GLfloat qx[] = {-0.9f, -0.1f, -0.1f, -0.9f, 0.1f, 0.9f, 0.9f, 0.1f};
            static const GLfloat qy[] = {-0.7f, -0.7f, 0.5f, 0.7f, -0.5f, -0.7f, 0.7f, 0.7f};
            xs[i] = qx[i];
            ys[i] = qy[i];
            break;
        }
        default: {
            float angle = 6.2831853f * i / count + 0.3f;
            xs[i] = 0.8f * cosf(angle);
            ys[i] = 0.7f * sinf(angle);
        }
        }
    }
    glBegin(mode);
    int i = 0;
    while (i < count) {
        glColor3f(i % 3 == 0 ? 1.0f : 0.3f, i % 3 == 1 ? 1.0f : 0.3f, i % 3 == 2 ? 1.0f : 0.3f);
        glNormal3f(0.3f * xs[i], 0.3f * ys[i], 1.0f);
        if (mode == GL_TRIANGLES && i == 4)
            glVertex4f(2.0f * xs[i], 2.0f * ys[i], 0.0f, 2.0f);
        else
            glVertex2f(xs[i], ys[i]);
        ++i;
    }
    glEnd();
}

void display(void)
{
    GLfloat lamp[] = {0.5f, 0.5f, 2.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(shading);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, lamp);
    for (int index = 0; index < 12; index++) {
        int row = index / 4, column = index % 4;
        glPushMatrix();
        glTranslatef(-3.0f + 2.0f * column, 2.0f - 2.0f * row, 0.0f);
        glScalef(0.9f, 0.9f, 1.0f);
        /* The first two rows and the polygon are lit; the rest of the last row is
         * drawn with colours only. */
        if (row < 2 || modes[index] == GL_POLYGON) glEnable(GL_LIGHTING); else glDisable(GL_LIGHTING);
        cell(modes[index]);
        glPopMatrix();
    }
    glFlush();
}

void init(void)
{
    GLfloat specular[] = {0.4f, 0.4f, 0.4f, 1.0f};
    glClearColor(0.15f, 0.15f, 0.2f, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-4.0, 4.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f') {
        shading = shading == GL_FLAT ? GL_SMOOTH : GL_FLAT;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("primitives");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
