/* scales.c: one scene drawn at a huge scale (coordinates around 1e6) and
 * one part in tiny coordinates (1e-6) scaled up by 1e12 in the modelview.
 *
 * Covers: huge (1e6) and tiny (1e-6) scene scales, a positional light with
 * linear attenuation at the huge scale (1/(1 + 5e-7 d)), a spot light at the
 * tiny scale, glOrtho with huge extents, glScalef by 1e6 twice, GL_NORMALIZE
 * with those scales, gluLookAt with a huge eye distance.  Key 'n' turns
 * GL_NORMALIZE off: the tiny panel's normals then shrink to 1e-12.
 * C: double arithmetic, float constants with exponents, an array of doubles,
 * a function returning a struct. */
#include <GL/glut.h>
#include <stdlib.h>

static const double huge = 1.0e6;
static int normalize = 1;

typedef struct { GLfloat x, y, z; } vec3;

static vec3 corner(int i)
{
    static const double offsets[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    vec3 v = {(GLfloat) (offsets[i][0] * 0.8e6), (GLfloat) (offsets[i][1] * 0.8e6), 0.0f};
    return v;
}

/* A panel of eight strips, 1.6 * unit wide and high, centred on the origin. */
static void panel(float unit)
{
    glBegin(GL_TRIANGLES);
    for (int strip = 0; strip < 8; strip++) {
        float x0 = (-0.8f + strip * 0.2f) * unit, x1 = x0 + 0.2f * unit;
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x0, -0.8f * unit, 0.0f);
        glVertex3f(x1, -0.8f * unit, 0.0f);
        glNormal3f(0.0f, 0.3f, 1.0f);
        glVertex3f(x1, 0.8f * unit, 0.0f);
        glVertex3f(x1, 0.8f * unit, 0.0f);
        glVertex3f(x0, 0.8f * unit, 0.0f);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x0, -0.8f * unit, 0.0f);
    }
    glEnd();
}

void display(void)
{
    GLfloat huge_light[] = {0.5e6f, 0.3e6f, 0.6e6f, 1.0f};
    GLfloat tiny_light[] = {0.2e-6f, 0.3e-6f, 0.9e-6f, 1.0f};
    GLfloat down[] = {0.0f, 0.0f, -1.0f};
    GLfloat left_colour[] = {0.9f, 0.4f, 0.2f, 1.0f};
    GLfloat right_colour[] = {0.2f, 0.5f, 0.9f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (normalize) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 2.0 * huge, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* Left: the huge scene, in huge coordinates. */
    glPushMatrix();
    glTranslated(-1.0 * huge, 0.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, huge_light);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, left_colour);
    panel(1.0e6f);
    glPopMatrix();

    /* Right: the same panel in micrometre coordinates, scaled up by 1e12. */
    glPushMatrix();
    glTranslated(1.0 * huge, 0.0, 0.0);
    glScalef(1.0e6f, 1.0e6f, 1.0e6f);
    glScalef(1.0e6f, 1.0e6f, 1.0e6f);
    glLightfv(GL_LIGHT1, GL_POSITION, tiny_light);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, right_colour);
    panel(1.0e-6f);
    glPopMatrix();

    vec3 c = corner(2);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 4; i++) {
        c = corner(i);
        glVertex3f(c.x * 2.3f, c.y * 1.2f, c.z);
    }
    glEnd();
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 5.0e-7f);
    glLightfv(GL_LIGHT1, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, specular);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0e6, 2.0e6, -1.5e6, 1.5e6, 1.0e6, 3.0e6);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'n') {
        normalize = !normalize;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("scales");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
