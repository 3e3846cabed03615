/* two_teapots.c: two teapots of different sizes, imported and checked against Mesa
 * and freeglut by tests/test_shapes.py.  freeglut computes the teapot's normals on its
 * first call only, from the control points scaled by that call's size; the second
 * teapot reuses them, so its normals carry the first size's rounding. */
#include <GL/glut.h>

static void display(void)
{
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
    glPushMatrix();
    glTranslatef(-0.45f, 0.0f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTeapot(0.3);
    glTranslatef(0.9f, 0.0f, 0.0f);
    glutSolidTeapot(0.2);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("two teapots");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
