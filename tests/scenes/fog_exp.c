/* fog_exp.c: exponential fog (GL_EXP) over flat-shaded geometry: a lit torus
 * and cubes drawn flat, and an unlit strip of coloured triangles, in a frustum;
 * key 'd' doubles the density.
 *
 * Covers: GL_EXP with glFogf(GL_FOG_DENSITY), the fog colour given as
 * integers (glFogiv), flat shading (one colour per face, but the fog factor
 * still varies per fragment), lighting off, glPushAttrib(GL_FOG_BIT)
 * restoring the fog after a change that draws nothing. */
#include <GL/glut.h>

static int dense = 0;

void display(void)
{
    GLfloat position[] = {-1.0f, 1.5f, 2.0f, 1.0f};
    GLfloat gold[] = {0.8f, 0.6f, 0.2f, 1.0f};
    GLfloat blue[] = {0.2f, 0.3f, 0.9f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFogf(GL_FOG_DENSITY, dense ? 0.36f : 0.18f);
    glPushAttrib(GL_FOG_BIT);
    glFogf(GL_FOG_DENSITY, 5.0f);
    glDisable(GL_FOG);
    glPopAttrib();
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= 8; k++) {
        glColor3f(0.1f * k, 0.9f - 0.1f * k, 0.5f);
        float d = 1.5f + 1.2f * k;  /* a strip widening with depth, inside the frustum */
        glVertex3f(-0.5f * d, -0.4f * d, -d);
        glVertex3f(0.5f * d, -0.35f * d, -d);
    }
    glEnd();

    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glPushMatrix();
    glTranslatef(-0.6f, 0.2f, -4.0f);
    glRotatef(70.0f, 1.0f, 0.2f, 0.0f);
    glutSolidTorus(0.3, 0.8, 10, 20);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    for (int k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslatef(0.6f, -0.3f + 0.4f * k, -3.5f - 2.5f * k);
        glRotatef(30.0f + 20.0f * k, 0.3f, 1.0f, 0.1f);
        glutSolidCube(0.8);
        glPopMatrix();
    }
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'd')
        dense = !dense;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    GLint fog_colour[] = {1610612735, 1073741823, 858993459, 2147483647};  /* 0.75, 0.5, 0.4, 1 */
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(150, 130);
    glutCreateWindow("fog_exp");
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 15.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogiv(GL_FOG_COLOR, fog_colour);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
