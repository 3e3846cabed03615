// expect: gl-error 5:5 invalid primitive
#include <GL/glut.h>
void display(void)
{
    glBegin(42);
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
