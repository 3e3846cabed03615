// expect: import 10:5 NaN
#include <GL/glut.h>
void display(void)
{
    float zero = 0.0f;
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glVertex3f(zero / zero, 0, 0);
    glVertex3f(0, 1, 0);
    glEnd();
    glFlush();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow(argv[0]);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
