// expect: import 8:5 before glutMainLoop drew its frame
#include <stdlib.h>
#include <GL/glut.h>
void display(void) { glFlush(); }
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    exit(0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
