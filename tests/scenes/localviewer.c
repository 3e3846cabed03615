/* localviewer.c: highlights on a finely tessellated floor and on three
 * spheres of shininess 0, 20 and 128, with the local viewer on (default
 * here) or off (key 'l'), and the specular colour kept separate or not (key 's').
 *
 * Covers: GL_LIGHT_MODEL_LOCAL_VIEWER on/off under a perspective camera,
 * shininess 0 (every lit vertex gets the full specular: Mesa and the spec
 * agree for unattenuated lights) and 128, a positional unattenuated light
 * and a directional one, GL_SEPARATE_SPECULAR_COLOR, a scene ambient colour,
 * GL_TRIANGLES from nested loops, gluSphere with a shared quadric.
 * C: a 2-D array of vertex heights computed at start-up, float loops,
 * bit flags, a macro computing an index. */
#include <GL/glut.h>
#include <stdlib.h>

#define N 20
#define AT(i, j) ((i) * (N + 1) + (j))

static GLfloat heights[(N + 1) * (N + 1)];
static int local_viewer = 1, separate = 0;
static GLUquadric *ball;

static void floor_mesh(void)
{
    const float step = 3.2f / N;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) {
            float x0 = -1.6f + i * step, z0 = -1.6f + j * step;
            glNormal3f(0.0f, 1.0f, 0.0f);
            glVertex3f(x0, heights[AT(i, j)], z0);
            glVertex3f(x0, heights[AT(i, j + 1)], z0 + step);
            glVertex3f(x0 + step, heights[AT(i + 1, j + 1)], z0 + step);
            glVertex3f(x0, heights[AT(i, j)], z0);
            glVertex3f(x0 + step, heights[AT(i + 1, j + 1)], z0 + step);
            glVertex3f(x0 + step, heights[AT(i + 1, j)], z0);
        }
    glEnd();
}

void display(void)
{
    static const GLfloat shininess[3] = {0.0f, 20.0f, 128.0f};
    GLfloat sun[] = {0.2f, 1.0f, 0.4f, 0.0f};
    GLfloat lamp[] = {0.0f, 1.2f, -0.5f, 1.0f};
    GLfloat white[] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLfloat floor_colour[] = {0.3f, 0.35f, 0.4f, 1.0f};
    GLfloat ball_colour[] = {0.6f, 0.2f, 0.2f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glLoadIdentity();
    gluLookAt(0.0, 2.4, 4.4, 0.0, 0.0, -0.2, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    floor_mesh();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball_colour);
    for (int k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslatef(-1.2f + 1.2f * k, 0.45f, 0.2f);
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[k]);
        glDisable(k == 0 ? GL_LIGHT1 : GL_LIGHT2);  /* shininess 0: the directional light only */
        gluSphere(ball, 0.35, 20, 14);
        glEnable(GL_LIGHT1);
        glPopMatrix();
    }
    glutSwapBuffers();
}

void init(void)
{
    GLfloat ambient[] = {0.1f, 0.08f, 0.12f, 1.0f};
    GLfloat sun_colour[] = {0.5f, 0.5f, 0.45f, 1.0f};
    GLfloat lamp_colour[] = {0.6f, 0.6f, 0.8f, 1.0f};
    for (int i = 0; i <= N; i++)
        for (int j = 0; j <= N; j++)
            heights[AT(i, j)] = 0.02f * (float) ((i * 7 + j * 3) % 5) - 0.04f;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, sun_colour);
    glLightfv(GL_LIGHT0, GL_SPECULAR, sun_colour);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, lamp_colour);
    ball = gluNewQuadric();
    gluQuadricNormals(ball, GLU_SMOOTH);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (GLfloat) w / (GLfloat) h, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'l') local_viewer ^= 1;
    else if (key == 's') separate ^= 1;
    else return;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("localviewer");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
