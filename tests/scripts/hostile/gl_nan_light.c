// expect: import 8:5 NaN
#include <math.h>
#include <GL/glut.h>
void display(void)
{
    GLfloat position[4] = { 0, 0, 1, 0 };
    position[2] = sqrt(-1.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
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
