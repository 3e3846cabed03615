/* degenerate_shapes.c: shapes of zero and negative size, and the teaspoon, imported and
 * checked against Mesa by tests/test_shapes.py.  Where freeglut divides 0 by 0 (the
 * teaspoon's degenerate patch corners, a cone of base and height 0, every teapot normal
 * at size 0, and so every later teapot's, as freeglut keeps the first size's normals)
 * it draws NaN normals, which Mesa lights with the ambient and emission terms only. */
#include <GL/glut.h>

static GLUquadric *q;

static void display(void)
{
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat glow[] = {0.1f, 0.2f, 0.3f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_EMISSION, glow);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glPushMatrix();
    glTranslatef(-0.5f, 0.3f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTeaspoon(0.5);
    glutSolidTeapot(0.0);
    glTranslatef(0.0f, -0.6f, 0.0f);
    glutSolidTeapot(0.25);
    glEnable(GL_NORMALIZE);
    glTranslatef(0.9f, 0.6f, 0.0f);
    glutSolidTeaspoon(0.4);
    glutSolidCone(0.0, 0.0, 5, 3);
    glutWireCone(0.0, 0.0, 4, 2);
    glutSolidCone(-0.2, 0.3, 5, 2);
    glutSolidSphere(0.0, 5, 4);
    glutWireSphere(-0.1, 4, 3);
    glutSolidTorus(0.0, 0.0, 4, 5);
    glutWireTorus(-0.05, 0.1, 3, 4);
    glutSolidCube(-0.2);
    glutWireCube(0.0);
    glutSolidCylinder(-0.1, -0.2, 5, 2);
    glutSolidCylinder(0.0, 0.0, 3, 1);
    glTranslatef(0.0f, -0.6f, 0.0f);
    gluSphere(q, 0.0, 5, 4);
    gluCylinder(q, 0.0, 0.0, 0.3, 5, 2);
    gluCylinder(q, 0.2, 0.0, 0.0, 5, 2);
    gluDisk(q, 0.0, 0.0, 5, 2);
    gluPartialDisk(q, 0.1, 0.2, 5, 2, 0.0, 0.0);
    gluPartialDisk(q, 0.1, 0.2, 5, 2, 30.0, -400.0);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("degenerate shapes");
    q = gluNewQuadric();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
