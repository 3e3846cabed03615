/* blend_alpha.c: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) over an
 * opaque scene: a lit, half-transparent sphere (its back faces culled, so
 * no pixel gets two blended fragments) in front of an opaque lit torus and
 * floor, and an unlit quad whose alpha varies per vertex, beside it.  The
 * opaque geometry is drawn first, as GL programs do.  Key 'f' turns on fog
 * (fog comes before blending); key 'l' draws the blended sphere flat.
 *
 * Covers: GL_BLEND with the lit diffuse alpha (glMaterial's GL_DIFFUSE
 * alpha) and the current colour's alpha with lighting off, per-vertex
 * alpha interpolated, the depth test hiding part of a blended triangle
 * behind opaque geometry drawn before it, the clear colour showing through,
 * blending and fog together, flat shading's provoking-vertex alpha. */
#include <GL/glut.h>

static int fog = 0, flat = 0;

void display(void)
{
    GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLfloat opaque[] = {0.3f, 0.5f, 0.8f, 1.0f};
    GLfloat glass[] = {0.9f, 0.3f, 0.2f, 0.45f};
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat fog_colour[] = {0.4f, 0.4f, 0.45f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.8, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    if (fog) {
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 3.0f);
        glFogf(GL_FOG_END, 7.0f);
        glFogfv(GL_FOG_COLOR, fog_colour);
    }

    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, opaque);
    glPushMatrix();
    glTranslatef(0.3f, 0.0f, -1.5f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.25, 0.9, 12, 24);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(0.3f, 0.3f, 0.2f); glVertex3f(-1.2f, -1.0f, 0.5f);
    glColor3f(0.4f, 0.3f, 0.2f); glVertex3f(1.2f, -1.0f, 0.5f);
    glColor3f(0.5f, 0.5f, 0.3f); glVertex3f(0.0f, -1.0f, -4.0f);
    glEnd();

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, glass);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    if (flat)
        glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.2f);
    glutSolidSphere(0.7, 24, 16);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.2f, 0.9f, 0.3f, 0.2f); glVertex3f(-1.45f, -0.6f, 0.5f);
    glColor4f(0.2f, 0.9f, 0.9f, 0.8f); glVertex3f(-0.85f, -0.6f, 0.5f);
    glColor4f(0.9f, 0.9f, 0.2f, 0.5f); glVertex3f(-0.85f, 0.6f, 0.5f);
    glColor4f(0.9f, 0.2f, 0.9f, 0.6f); glVertex3f(-1.45f, 0.6f, 0.5f);
    glEnd();
    glDisable(GL_CULL_FACE);
    glDisable(GL_FOG);
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f')
        fog = !fog;
    else if (key == 'l')
        flat = !flat;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 130);
    glutCreateWindow("blend_alpha");
    glClearColor(0.1f, 0.12f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
