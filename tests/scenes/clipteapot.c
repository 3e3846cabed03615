/* clipteapot.c: a teapot and a curved sheet of quads cut by two user clip planes, flat
 * shaded, lit two-sided, so that the back faces show through the cuts.
 *
 * Covers: two clip planes at once (GL_CLIP_PLANE1 and GL_CLIP_PLANE4, set under different
 * modelviews), flat shading of clipped triangles (every triangle of a cut keeps its original
 * triangle's provoking colour, even where that vertex is cut away), GL_LIGHT_MODEL_TWO_SIDE
 * with a back material different from the front, GL_QUADS built in a display list (with its
 * glClipPlane, which takes the modelview at the list's execution), glPushAttrib(GL_TRANSFORM_BIT)
 * and glPopAttrib restoring the planes, glutSolidTeapot (with glFrontFace(GL_CW)), a directional
 * and a positional light.
 * Keys: 's' smooth shading instead of flat, 'c' a third plane (GL_CLIP_PLANE5) through the sheet.
 * C: nested loops building the sheet, a ternary in a call, an enum. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

enum { SHEET = 1 };
static int smooth = 0, third = 0;

static void build_sheet(void)
{
    static const GLdouble sheet_cut[4] = {0.3, 1.0, 0.0, 0.35};
    glNewList(SHEET, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE4, sheet_cut);  /* in the sheet's own frame, when the list runs */
    glBegin(GL_QUADS);
    for (int i = 0; i < 12; i++) {
        for (int j = 0; j < 8; j++) {
            float x0 = -1.2f + 0.2f * i, x1 = x0 + 0.2f;
            float y0 = -0.8f + 0.2f * j, y1 = y0 + 0.2f;
            glNormal3f(-0.4f * x0, 0.0f, 1.0f);
            glVertex3f(x0, y0, -0.2f * x0 * x0);
            glNormal3f(-0.4f * x1, 0.0f, 1.0f);
            glVertex3f(x1, y0, -0.2f * x1 * x1);
            glVertex3f(x1, y1, -0.2f * x1 * x1);
            glNormal3f(-0.4f * x0, 0.0f, 1.0f);
            glVertex3f(x0, y1, -0.2f * x0 * x0);
        }
    }
    glEnd();
    glEndList();
}

void display(void)
{
    static const GLdouble slant[4] = {0.6, -0.4, -1.0, 0.5};
    static const GLdouble across[4] = {-1.0, 0.15, 0.05, 0.55};
    GLfloat sun[] = {-0.5f, 1.0f, 0.8f, 0.0f};
    GLfloat lamp[] = {1.5f, -0.5f, 2.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glLoadIdentity();
    gluLookAt(0.3, 0.9, 3.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);

    /* The teapot, cut by a slanted plane set in its own frame and one set in the world. */
    glPushMatrix();
    glTranslatef(0.35f, 0.25f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glClipPlane(GL_CLIP_PLANE1, slant);
    glEnable(GL_CLIP_PLANE1);
    glPopMatrix();
    glClipPlane(GL_CLIP_PLANE4, across);
    glEnable(GL_CLIP_PLANE4);
    glPushMatrix();
    glTranslatef(0.35f, 0.25f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glFrontFace(GL_CW);  /* freeglut's teapot winds its faces clockwise */
    glutSolidTeapot(0.75);
    glFrontFace(GL_CCW);
    glPopMatrix();

    /* The sheet, lower down: plane 1 still on, plane 4 replaced by the list's, then restored. */
    glPushAttrib(GL_TRANSFORM_BIT);
    glPushMatrix();
    glTranslatef(-0.2f, -0.55f, -0.3f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    if (third) {
        static const GLdouble diagonal[4] = {1.0, -0.6, 0.0, 0.7};
        glClipPlane(GL_CLIP_PLANE5, diagonal);
        glEnable(GL_CLIP_PLANE5);
    }
    glCallList(SHEET);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE4);
    glPopAttrib();
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE4);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat front[] = {0.9f, 0.75f, 0.3f, 1.0f};
    GLfloat back[] = {0.3f, 0.8f, 0.45f, 1.0f};
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat warm[] = {0.6f, 0.3f, 0.2f, 1.0f};
    glClearColor(0.05f, 0.08f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    build_sheet();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, (double) w / h, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 's')
        smooth = !smooth;
    else if (key == 'c')
        third = !third;
    else if (key == 27)
        exit(0);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("clipteapot");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
