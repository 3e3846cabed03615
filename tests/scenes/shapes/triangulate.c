/* triangulate.c: every filled primitive type with every vertex count from 0 to 12,
 * smooth and flat, for tests/test_triangulate.py.
 *
 * Each glBegin/glEnd has its own 60 x 60 pixel cell (a column per count, a row per
 * type, the flat rows above the smooth ones) and is preceded by
 * glPassThrough(shade * 10000 + mode * 100 + count), shade 0 for GL_SMOOTH and 1 for
 * GL_FLAT.  Vertex k has colour (k / 16, 1 - k / 16, 0.5), so the test can tell
 * which vertex each corner Mesa emits is, and, in the flat frame, which vertex gave a
 * triangle its colour.  Strips zig-zag; the other types go round a circle, so that
 * no two of a primitive's triangles overlap. */
#include <GL/glut.h>
#include <math.h>

enum { CELL = 60, MAX_COUNT = 12 };

static const GLenum MODES[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                               GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
#define MODE_COUNT ((int) (sizeof MODES / sizeof MODES[0]))

static void vertex_position(GLenum mode, int k, int count, float *x, float *y)
{
    if (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP) {
        *x = 4.0f + 4.0f * k;
        *y = (k % 2) ? 50.0f : 10.0f;
    } else {
        double angle = 2.0 * 3.14159265358979 * k / (count > 0 ? count : 1);
        *x = (float) (30.0 + 26.0 * cos(angle));
        *y = (float) (30.0 + 26.0 * sin(angle));
    }
}

static void display(void)
{
    int shade, m, count, k;
    GLint render_mode;
    glGetIntegerv(GL_RENDER_MODE, &render_mode);
    glClear(GL_COLOR_BUFFER_BIT);
    for (shade = 0; shade < 2; shade++) {
        glShadeModel(shade ? GL_FLAT : GL_SMOOTH);
        for (m = 0; m < MODE_COUNT; m++) {
            for (count = 0; count <= MAX_COUNT; count++) {
                float left = (float) (count * CELL), bottom = (float) ((shade * MODE_COUNT + m) * CELL);
                glPassThrough((GLfloat) (shade * 10000 + MODES[m] * 100 + count));
                /* In this frame, llvmpipe (Mesa 22.3) stops filling some of the
                 * primitives that follow an empty glBegin/glEnd (feedback still has
                 * them); the frame is only read for the flat colours, so it skips them. */
                if (count == 0 && render_mode != GL_FEEDBACK)
                    continue;
                glBegin(MODES[m]);
                for (k = 0; k < count; k++) {
                    float x, y;
                    vertex_position(MODES[m], k, count, &x, &y);
                    glColor3f(k / 16.0f, 1.0f - k / 16.0f, 0.5f);
                    glVertex2f(left + x, bottom + y);
                }
                glEnd();
            }
        }
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize((MAX_COUNT + 1) * CELL, 2 * MODE_COUNT * CELL);
    glutCreateWindow("triangulate");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
