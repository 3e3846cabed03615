// expect: import 6:5 takes 3 arguments, 2 given
#include <GL/glut.h>
void display(void)
{
    glBegin(GL_POINTS);
    glVertex3f(1.0f, 2.0f);
    glEnd();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow(argv[0]);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
