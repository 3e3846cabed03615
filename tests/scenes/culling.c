/* culling.c: face culling and winding: glut solids drawn with
 * glFrontFace(GL_CW) and each glCullFace mode, cut-open boxes whose inside
 * shows, and wire shapes (lines, lit and unlit) around them, under an
 * off-centre perspective frustum.
 *
 * Covers: GL_CULL_FACE with GL_BACK, GL_FRONT and GL_FRONT_AND_BACK (draws
 * no polygons, but lines still show), glFrontFace(GL_CW) with one- and two-
 * sided lighting (key 't' turns two-sided lighting off), a back material,
 * glutSolidCube, glutSolidIcosahedron, glutSolidDodecahedron, glutWireCube,
 * glutWireSphere, glutWireCone, glutWireTorus, lit lines (lighting on while
 * wire shapes are drawn), an off-centre glFrustum, a viewing transform of
 * glTranslate/glRotate (no gluLookAt).
 * C: a struct array with enum members, a switch on them, pointer
 * iteration over an array (for (p = items; p < items + count; p++)). */
#include <GL/glut.h>
#include <stdlib.h>

enum Solid { CUBE, ICOSAHEDRON, DODECAHEDRON };

struct item {
    enum Solid solid;
    GLenum front_face;
    GLenum cull;      /* 0: culling off */
    GLfloat x, y;
};

static const struct item items[] = {
    {CUBE, GL_CCW, GL_BACK, -1.2f, 0.55f},
    {CUBE, GL_CW, GL_BACK, 0.0f, 0.55f},
    {ICOSAHEDRON, GL_CCW, GL_FRONT, 1.2f, 0.55f},
    {DODECAHEDRON, GL_CW, 0, -1.2f, -0.55f},
    {ICOSAHEDRON, GL_CCW, GL_FRONT_AND_BACK, 0.0f, -0.55f},
    {CUBE, GL_CCW, 0, 1.2f, -0.55f},
};
static int two_side = 1;

static void draw_solid(enum Solid solid)
{
    switch (solid) {
    case CUBE:
        glutSolidCube(0.6);
        break;
    case ICOSAHEDRON:
        glScalef(0.38f, 0.38f, 0.38f);
        glutSolidIcosahedron();
        break;
    case DODECAHEDRON:
        glScalef(0.22f, 0.22f, 0.22f);
        glutSolidDodecahedron();
        break;
    }
}

void display(void)
{
    const struct item *p;
    GLfloat light[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);

    for (p = items; p < items + sizeof items / sizeof items[0]; p++) {
        glFrontFace(p->front_face);
        if (p->cull) {
            glEnable(GL_CULL_FACE);
            glCullFace(p->cull);
        }
        glPushMatrix();
        glTranslatef(p->x, p->y, 0.0f);
        glRotatef(20.0f * p->x, 0.0f, 1.0f, 0.0f);
        draw_solid(p->solid);
        glPopMatrix();
        glDisable(GL_CULL_FACE);
    }
    glFrontFace(GL_CCW);

    /* Wire shapes: lit lines on the left, unlit on the right. */
    glPushMatrix();
    glTranslatef(-1.9f, 0.0f, 0.6f);
    glutWireSphere(0.25, 8, 6);
    glTranslatef(0.0f, 0.0f, -1.4f);
    glutWireTorus(0.06, 0.2, 6, 10);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.9f, 0.2f);
    glPushMatrix();
    glTranslatef(1.9f, 0.0f, 0.6f);
    glutWireCone(0.2, 0.4, 8, 2);
    glTranslatef(0.0f, 0.0f, -1.4f);
    glutWireCube(0.3);
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glFlush();
}

void init(void)
{
    GLfloat front[] = {0.8f, 0.7f, 0.2f, 1.0f};
    GLfloat back[] = {0.2f, 0.5f, 0.8f, 1.0f};
    glClearColor(0.1f, 0.0f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.3, 1.1, -0.75, 0.85, 2.5, 9.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 't') {
        two_side = !two_side;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 200);
    glutCreateWindow("culling");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
