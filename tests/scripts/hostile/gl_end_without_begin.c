// expect: gl-error 5:5 glEnd without glBegin
#include <GL/glut.h>
void display(void)
{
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
