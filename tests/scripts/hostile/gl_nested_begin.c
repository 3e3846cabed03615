// expect: import 6:5 glBegin inside glBegin/glEnd
#include <GL/glut.h>
void display(void)
{
    glBegin(GL_TRIANGLES);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0);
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
