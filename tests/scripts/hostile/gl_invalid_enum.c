// expect: gl-error 6:5 GL_INVALID_ENUM
#include <GL/glut.h>
void display(void)
{
    GLfloat v[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT0, 0x1234, v);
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
