/* shapes_keep_the_normal.c: the current normal after freeglut shapes, imported and
 * checked against Mesa by tests/test_shapes.py.  freeglut draws with vertex arrays,
 * which leave GL's current normal as it was: each point drawn after a shape, with no
 * normal of its own, is lit with the normal set just before the shape, whether the
 * shape is drawn directly, from a GL_COMPILE list or from a GL_COMPILE_AND_EXECUTE
 * list (while compiled and when called again).  Each normal differs, so a normal
 * left over from compiling a list shows as well as one left over from the shape. */
#include <GL/glut.h>

static void probe(float x)
{
    glBegin(GL_POINTS);
    glVertex3f(x, 0.8f, 0.0f);
    glEnd();
}

static void display(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);

    glNormal3f(0.0f, 0.0f, 1.0f);
    glNewList(1, GL_COMPILE);
    glutSolidSphere(0.125, 5, 4);
    glEndList();

    glNormal3f(0.0f, 0.6f, 0.8f);
    glPushMatrix();
    glTranslatef(-0.6f, 0.4f, 0.0f);
    glutSolidSphere(0.125, 5, 4);
    glPopMatrix();
    probe(-0.6f);

    glNormal3f(0.8f, 0.0f, 0.6f);
    glPushMatrix();
    glTranslatef(0.0f, 0.4f, 0.0f);
    glCallList(1);
    glPopMatrix();
    probe(-0.2f);

    glNormal3f(0.96f, 0.28f, 0.0f);
    glPushMatrix();
    glTranslatef(0.6f, 0.4f, 0.0f);
    glScalef(0.125f, 0.125f, 0.125f);
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glutSolidOctahedron();
    glEndList();
    glPopMatrix();
    probe(0.2f);

    glNormal3f(0.28f, 0.0f, 0.96f);
    glPushMatrix();
    glTranslatef(0.6f, -0.4f, 0.0f);
    glScalef(0.125f, 0.125f, 0.125f);
    glCallList(2);
    glPopMatrix();
    probe(0.6f);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("shapes keep the normal");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
