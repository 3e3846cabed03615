/* normal_after_shapes.c: the current normal after freeglut shapes, for
 * tests/test_shapes.py.  freeglut draws with vertex arrays, which do not change
 * GL's current normal; this holds for a shape drawn directly (pass-through 1) and for
 * one compiled into a display list and called (2).  After each, a point without a
 * normal of its own is lit with the current normal. */
#include <GL/glut.h>

static void probe(void)
{
    glBegin(GL_POINTS);
    glVertex3f(0.1f, 0.2f, 0.3f);
    glEnd();
}

static void display(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNewList(1, GL_COMPILE);
    glutSolidSphere(1.0, 5, 4);
    glEndList();

    glNormal3f(0.0f, 0.6f, 0.8f);
    glPassThrough(1);
    glutSolidSphere(1.0, 5, 4);
    probe();

    glNormal3f(0.0f, 0.6f, 0.8f);
    glPassThrough(2);
    glCallList(1);
    probe();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(32, 32);
    glutCreateWindow("normal after shapes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
