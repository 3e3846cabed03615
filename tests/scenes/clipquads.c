/* clipquads.c: a smooth GL_QUADS quad with strongly different corner colours,
 * slanted under perspective and cut by a user clip plane, drawn with the depth
 * test.  A draw Mesa clips goes through its draw pipeline, which splits a quad
 * along its 1-3 diagonal (as feedback reports), where llvmpipe otherwise draws
 * it along 0-2: the colours show which.  Key 'f' flat shading.
 *
 * Covers: the split of clipped quads, GL_CLIP_PLANE0 under perspective. */
#include <GL/glut.h>

static GLenum shading = GL_SMOOTH;

void display(void)
{
    GLdouble plane[] = {1.0, 0.3, 0.0, 0.2};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.6f, 0.1f); glVertex3f(-1.0f, -1.0f, -3.0f);
    glColor3f(0.2f, 0.7f, 0.9f); glVertex3f(1.0f, -1.0f, -3.0f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(1.5f, 1.5f, -8.0f);
    glColor3f(0.6f, 0.1f, 0.7f); glVertex3f(-1.5f, 1.5f, -8.0f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f')
        shading = shading == GL_SMOOTH ? GL_FLAT : GL_SMOOTH;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("clipquads");
    glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
