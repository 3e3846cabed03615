/* twoside_lines.c: lit lines under two-sided lighting. A line has no facing:
 * GL lights it with the front material and its normal as given (Mesa's
 * lines are always front-facing), whichever way the normal points and
 * whichever way the line runs across the window.
 *
 * Covers: GL_LIGHT_MODEL_TWO_SIDE with different front and back materials on
 * a fan of GL_LINES running in sixteen directions (x- and y-major, both
 * ways), their normals alternately towards and away from the viewer; a
 * GL_LINE_STRIP and a GL_LINE_LOOP whose normals face away, lit by a light
 * behind them; the same lines again under glFrontFace(GL_CW); a quad seen
 * from its back next to them (its back material, for contrast). */
#include <GL/glut.h>
#include <math.h>

static void fan(void)
{
    glBegin(GL_LINES);
    for (int k = 0; k < 16; k++) {
        float a = 6.2831853f * (k + 0.3f) / 16.0f;
        float away = (k % 2) ? -1.0f : 1.0f;
        glNormal3f(0.4f * cosf(a), 0.4f * sinf(a), away);
        glVertex3f(0.15f * cosf(a), 0.15f * sinf(a), 0.0f);
        glNormal3f(0.7f * cosf(a), 0.7f * sinf(a), 0.6f * away);
        glVertex3f(0.75f * cosf(a), 0.75f * sinf(a), 0.1f * away);
    }
    glEnd();
}

static void strip_and_loop(void)
{
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k <= 8; k++) {
        glNormal3f(0.3f * (k % 3) - 0.3f, 0.5f, -1.0f);
        glVertex3f(-0.8f + 0.2f * k, -0.95f + 0.15f * (k % 2), 0.0f);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 20; k++) {
        float a = 6.2831853f * k / 20.0f;
        glNormal3f(cosf(a), sinf(a), -0.8f);
        glVertex3f(0.8f * cosf(a), 0.8f * sinf(a), -0.2f);
    }
    glEnd();
}

void display(void)
{
    GLfloat front_light[] = {0.4f, 0.6f, 1.0f, 0.0f};
    GLfloat back_light[] = {-0.5f, 0.3f, -3.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, front_light);
    glLightfv(GL_LIGHT1, GL_POSITION, back_light);

    glFrontFace(GL_CCW);
    glPushMatrix();
    glTranslatef(-1.05f, 0.35f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    fan();
    glTranslatef(0.0f, -0.3f, 0.0f);
    strip_and_loop();
    glPopMatrix();

    glFrontFace(GL_CW);
    glPushMatrix();
    glTranslatef(1.05f, 0.35f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    fan();
    glTranslatef(0.0f, -0.3f, 0.0f);
    strip_and_loop();
    glPopMatrix();
    glFrontFace(GL_CCW);

    glBegin(GL_QUADS);  /* wound clockwise on screen: its back faces the viewer */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.25f, -1.3f, 0.0f);
    glVertex3f(-0.25f, -1.0f, 0.0f);
    glVertex3f(0.25f, -1.0f, 0.0f);
    glVertex3f(0.25f, -1.3f, 0.0f);
    glEnd();
    glFlush();
}

void init(void)
{
    GLfloat warm[] = {0.9f, 0.45f, 0.2f, 1.0f};
    GLfloat cool[] = {0.2f, 0.5f, 0.95f, 1.0f};
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat dim[] = {0.1f, 0.1f, 0.1f, 1.0f};
    GLfloat green_light[] = {0.4f, 0.9f, 0.4f, 1.0f};
    glClearColor(0.05f, 0.05f, 0.08f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, green_light);
    glLightfv(GL_LIGHT1, GL_SPECULAR, dim);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, warm);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, cool);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_BACK, GL_SPECULAR, dim);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 4.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 140);
    glutCreateWindow("twoside_lines");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
