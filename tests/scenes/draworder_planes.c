/* draworder_planes.c: geometry drawn with GL_DEPTH_TEST off that reaches
 * beyond GL's near and far planes, which clip it whatever the depth test.
 * A lit sphere and a floor reaching past the far plane drawn with the
 * depth test (GL clips the floor there, and so must the importer: the
 * camera's clip range holds the drawing-order depths), then without it a triangle
 * with one vertex between the eye and the near plane, a triangle and a
 * line reaching past the far plane (each drawn over the sphere: the later
 * drawn wins), all with one colour per vertex under perspective, and a lit
 * line strip reaching past the far plane.
 * Key 'f' switches to flat shading.
 *
 * Covers: near- and far-plane clipping of triangles and lines drawn without
 * the depth test (new vertices interpolated in clip space, perspective-
 * correct colours on them), lit lines without the depth test (per fragment
 * in Phong mode), overlays drawn after depth-tested geometry. */
#include <GL/glut.h>

static GLenum shading = GL_SMOOTH;

void display(void)
{
    GLfloat position[] = {1.0f, 2.0f, 1.0f, 0.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-0.6f, 0.3f, -5.0f);
    glutSolidSphere(0.6, 16, 12);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.6f, 0.1f); glVertex3f(0.4f, -2.4f, -8.0f);
    glColor3f(0.2f, 0.7f, 0.9f); glVertex3f(3.0f, -2.4f, -8.0f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(6.0f, -3.0f, -30.0f);
    glColor3f(0.6f, 0.1f, 0.7f); glVertex3f(1.0f, -3.0f, -30.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(-0.3f, -0.3f, -0.5f);
    glColor3f(0.1f, 1.0f, 0.2f); glVertex3f(0.8f, -0.6f, -3.0f);
    glColor3f(0.1f, 0.2f, 1.0f); glVertex3f(-0.5f, 0.8f, -4.0f);
    glColor3f(1.0f, 1.0f, 0.1f); glVertex3f(0.0f, -0.5f, -3.0f);
    glColor3f(0.1f, 1.0f, 1.0f); glVertex3f(1.0f, -0.5f, -3.0f);
    glColor3f(1.0f, 0.2f, 1.0f); glVertex3f(1.5f, 1.0f, -30.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.0f, 0.5f, -2.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.5f, 1.0f, -40.0f);
    glEnd();
    glEnable(GL_LIGHTING);
    glBegin(GL_LINE_STRIP);
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex3f(-1.2f, -0.7f, -2.0f);
    glNormal3f(0.8f, 0.6f, 0.0f); glVertex3f(-0.2f, -0.9f, -6.0f);
    glNormal3f(0.0f, 1.0f, 0.0f); glVertex3f(2.0f, -1.5f, -35.0f);
    glEnd();
    glDisable(GL_LIGHTING);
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
    glutCreateWindow("draworder_planes");
    glEnable(GL_LIGHT0);
    glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
