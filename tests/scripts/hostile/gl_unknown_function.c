// expect: import 5:5 unknown function 'glFrobnicate'
#include <GL/glut.h>
void display(void)
{
    glFrobnicate(3);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutCreateWindow(argv[0]);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
