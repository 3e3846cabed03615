/* fog_lines.c: linear fog on lines and points: three receding unlit lines,
 * a lit ring of lines, a row of points and a lit solid sphere, in perspective.
 * Key 'l' draws the lines flat (the colour from each segment's second vertex,
 * while the fog still varies along it) and switches the fog to GL_EXP.
 *
 * Covers: fog on GL_LINES, GL_LINE_STRIP and GL_POINTS with lighting on and
 * off (a lit GL_LINE_LOOP), the fog coordinate interpolated along a line,
 * flat-shaded lines,
 * glFogf(GL_FOG_MODE, ...) given as a float. */
#include <GL/glut.h>
#include <math.h>

static int flat = 0;

void display(void)
{
    GLfloat position[] = {0.5f, 1.0f, 1.0f, 0.0f};
    GLfloat orange[] = {0.9f, 0.5f, 0.1f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFogf(GL_FOG_MODE, flat ? (GLfloat) GL_EXP : (GLfloat) GL_LINEAR);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 3.5, 0.0, 0.0, -2.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);

    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    for (int k = 0; k <= 2; k++) {
        float x = -0.9f + 0.9f * k;
        glColor3f(0.2f + 0.3f * k, 0.9f, 0.4f); glVertex3f(x, -0.8f, -0.5f);
        glColor3f(0.9f, 0.3f, 0.3f * k); glVertex3f(x * 1.2f, -0.8f, -9.0f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k <= 10; k++) {
        glColor3f(0.1f * k, 0.5f, 1.0f - 0.1f * k);
        glVertex3f(-2.2f + 0.45f * k, -0.3f + 0.1f * (k % 2), -1.0f - 1.0f * k);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (int k = 1; k < 12; k++) {
        glColor3f(1.0f, 1.0f, 0.6f);
        glVertex3f(1.6f, 0.9f, 1.0f - 0.9f * k);
    }
    glEnd();

    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glPushMatrix();
    glTranslatef(-0.6f, 0.1f, -1.5f);
    glRotatef(60.0f, 1.0f, 0.2f, 0.0f);
    glBegin(GL_LINE_LOOP);  /* a lit ring (a wire cube's edges coincide: not a fog test) */
    for (int k = 0; k < 24; k++) {
        float a = 6.2831853f * k / 24.0f;
        glNormal3f(cosf(a), sinf(a), 0.3f);
        glVertex3f(0.7f * cosf(a), 0.7f * sinf(a), 0.0f);
    }
    glEnd();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9f, 0.0f, -4.0f);
    glutSolidSphere(0.6, 18, 12);
    glPopMatrix();
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'l')
        flat = !flat;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat fog_colour[] = {0.3f, 0.3f, 0.4f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("fog_lines");
    glClearColor(0.0f, 0.0f, 0.05f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 12.0f);
    glFogf(GL_FOG_DENSITY, 0.15f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
