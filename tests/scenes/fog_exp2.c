/* fog_exp2.c: GL_EXP2 fog seen through glOrtho with the eye inside the scene:
 * the near plane is behind the eye, so triangles cross z_eye = 0 and the fog
 * coordinate |z_eye| folds inside them (GL takes |z| per vertex and
 * interpolates that).  A lit sphere and teapot, and unlit triangles that cross
 * the eye plane; key 'c' changes the fog colour from a display list.
 *
 * Covers: GL_EXP2 with the default density changed, glOrtho with near < 0,
 * smooth shading, GL_NORMALIZE, a fog colour above 1 (clamped by GL). */
#include <GL/glut.h>

static int warm = 0;
static GLuint warm_fog;

void display(void)
{
    GLfloat direction[] = {0.3f, 1.0f, 0.8f, 0.0f};
    GLfloat green[] = {0.3f, 0.8f, 0.4f, 1.0f};
    GLfloat grey[] = {0.7f, 0.7f, 0.75f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (warm)
        glCallList(warm_fog);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.2f); glVertex3f(-2.0f, -0.3f, 2.0f);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex3f(-0.2f, -1.2f, -2.5f);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(-1.8f, 0.8f, -1.5f);
    glColor3f(0.8f, 0.8f, 0.8f); glVertex3f(0.3f, -0.6f, 2.5f);
    glColor3f(0.1f, 0.9f, 0.9f); glVertex3f(2.2f, -1.0f, -2.0f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(1.9f, 0.3f, 1.0f);
    glEnd();

    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glPushMatrix();
    glTranslatef(-0.8f, 0.2f, -1.5f);
    glutSolidSphere(0.6, 20, 14);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glPushMatrix();
    glTranslatef(0.9f, 0.1f, 0.8f);
    glScalef(1.2f, 1.2f, 1.2f);
    glutSolidTeapot(0.45);
    glPopMatrix();
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'c')
        warm = !warm;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    GLfloat fog_colour[] = {0.3f, 0.35f, 1.6f, 1.0f};
    GLfloat warm_colour[] = {0.9f, 0.6f, 0.3f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("fog_exp2");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2.4, 2.4, -1.8, 1.8, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.0f, 0.05f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.45f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    warm_fog = glGenLists(1);
    glNewList(warm_fog, GL_COMPILE);
    glFogfv(GL_FOG_COLOR, warm_colour);
    glEndList();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
