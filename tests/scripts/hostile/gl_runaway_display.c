// expect: import 7:5 step budget
#include <GL/glut.h>
void display(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; ; i++)
        glVertex3f(0, 0, 0);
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
