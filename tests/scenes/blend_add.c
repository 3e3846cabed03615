/* blend_add.c: additive blending, glBlendFunc(GL_ONE, GL_ONE), after an
 * opaque lit teapot and floor: glows drawn without the depth test (over
 * everything, as GL draws them: the later drawn wins), one of them bright
 * enough to saturate, and a lit additive sphere drawn with the depth test,
 * partly hidden behind the teapot.  No pixel gets two blended fragments.
 * Key 'x' swaps the glows' colours and moves the sphere in front.
 *
 * Covers: GL_ONE / GL_ONE over opaque geometry and over the clear colour,
 * clamping at 1, blended geometry with the depth test on and off (the
 * importer's drawing-order depths), a lit blended surface (alpha unused),
 * GL_CULL_FACE keeping a blended sphere to one layer. */
#include <GL/glut.h>

static int swapped = 0;

static void glow(float x, float y, float r, float g, float b)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(r, g, b); glVertex3f(x, y, 0.5f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex3f(x - 0.5f, y - 0.4f, 0.5f);
    glVertex3f(x + 0.5f, y - 0.4f, 0.5f);
    glVertex3f(x + 0.5f, y + 0.4f, 0.5f);
    glVertex3f(x - 0.5f, y + 0.4f, 0.5f);
    glVertex3f(x - 0.5f, y - 0.4f, 0.5f);
    glEnd();
}

void display(void)
{
    GLfloat position[] = {-1.0f, 2.0f, 2.0f, 1.0f};
    GLfloat pot[] = {0.7f, 0.6f, 0.4f, 1.0f};
    GLfloat cool[] = {0.1f, 0.2f, 0.5f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, pot);
    glPushMatrix();
    glTranslatef(0.3f, -0.2f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.6);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.25f, 0.2f); glVertex3f(-1.4f, -0.9f, 1.0f);
    glColor3f(0.3f, 0.25f, 0.2f); glVertex3f(1.4f, -0.9f, 1.0f);
    glColor3f(0.2f, 0.3f, 0.35f); glVertex3f(0.0f, -0.9f, -3.0f);
    glEnd();

    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cool);
    glPushMatrix();
    glTranslatef(swapped ? 0.2f : 0.6f, 0.3f, swapped ? 0.9f : -0.8f);
    glutSolidSphere(0.35, 20, 12);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glow(-1.1f, 0.5f, swapped ? 0.2f : 0.9f, 0.5f, swapped ? 0.9f : 0.2f);
    glow(0.0f, -0.55f, 1.0f, 0.9f, 0.8f);
    glow(1.2f, 0.9f, 0.1f, swapped ? 0.3f : 0.8f, 0.4f);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'x')
        swapped = !swapped;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(150, 120);
    glutCreateWindow("blend_add");
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.15f, 0.05f, 0.1f, 0.0f);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
