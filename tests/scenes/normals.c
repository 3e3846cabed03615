/* normals.c: the same bumpy patch drawn six times with non-unit normals
 * under uniform and non-uniform scales, with GL_NORMALIZE,
 * GL_RESCALE_NORMAL or neither, and one patch with a zero normal.
 *
 * Covers: non-unit normals lit raw (no renormalisation), GL_NORMALIZE,
 * GL_RESCALE_NORMAL under a uniform scale (where it restores unit length)
 * and under a non-uniform one, a zero normal, an off-centre glFrustum,
 * light positions given in eye space before any viewing transform.
 * C: #define constants, #if / #ifdef / #else, a recursive function
 * (a binary subdivision of the patch), float and int conversions,
 * unsigned arithmetic, the sizeof of an array. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#define DEPTH 3
#define NORMAL_LENGTH 1.4f
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#if DEPTH > 2
static const int depth = DEPTH;
#else
static const int depth = 2;
#endif

static int zero_normal_patch = 1;

/* The patch's normal at (u, v), of length NORMAL_LENGTH unless zeroed. */
static void patch_normal(float u, float v, int zero)
{
#ifdef ZERO_EVERYWHERE
    zero = 1;
#endif
    if (zero) {
        glNormal3f(0.0f, 0.0f, 0.0f);
        return;
    }
    float nx = 0.5f * (float) sin(3.0 * u), ny = 0.4f * (float) cos(4.0 * v), nz = 1.0f;
    float scale = NORMAL_LENGTH / sqrtf(nx * nx + ny * ny + nz * nz);
    glNormal3f(nx * scale, ny * scale, nz * scale);
}

/* Splits [u0,u1] in halves until level 0, then draws a column of quads. */
static void subdivide(float u0, float u1, int level, int zero)
{
    if (level > 0) {
        float middle = 0.5f * (u0 + u1);
        subdivide(u0, middle, level - 1, zero);
        subdivide(middle, u1, level - 1, zero);
        return;
    }
    const unsigned rows = 6u;
    glBegin(GL_QUADS);
    for (unsigned r = 0; r < rows; r++) {
        float v0 = (float) r / rows, v1 = (float) (r + 1) / rows;
        patch_normal(u0, v0, zero); glVertex3f(u0, v0, 0.0f);
        patch_normal(u1, v0, zero); glVertex3f(u1, v0, 0.0f);
        patch_normal(u1, v1, zero); glVertex3f(u1, v1, 0.0f);
        patch_normal(u0, v1, zero); glVertex3f(u0, v1, 0.0f);
    }
    glEnd();
}

struct placement {
    GLfloat x, y, sx, sy, sz;
    GLenum fix;  /* GL_NORMALIZE, GL_RESCALE_NORMAL or 0 */
};

static const struct placement placements[] = {
    {-1.25f, 0.1f, 0.7f, 0.7f, 0.7f, 0},
    {-0.4f, 0.1f, 0.7f, 0.7f, 0.7f, GL_NORMALIZE},
    {0.45f, 0.1f, 0.7f, 0.7f, 0.7f, GL_RESCALE_NORMAL},
    {-1.25f, -0.75f, 0.7f, 0.7f, 2.5f, 0},
    {-0.4f, -0.75f, 0.7f, 0.7f, 2.5f, GL_NORMALIZE},
    {0.45f, -0.75f, 0.7f, 0.7f, 2.5f, GL_RESCALE_NORMAL},
};

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.2f);

    for (size_t i = 0; i < sizeof placements / sizeof placements[0]; i++) {
        const struct placement *p = &placements[i];
        if (p->fix) glEnable(p->fix);
        glPushMatrix();
        glTranslatef(p->x, p->y, 0.0f);
        glScalef(p->sx, p->sy, p->sz);
        subdivide(0.0f, 1.0f, depth, 0);
        glPopMatrix();
        if (p->fix) glDisable(p->fix);
    }
    if (zero_normal_patch) {
        glPushMatrix();
        glTranslatef(1.25f, -0.3f, 0.0f);
        glScalef(0.3f, 0.6f, 1.0f);
        subdivide(0.0f, 1.0f, 1, 1);
        glPopMatrix();
    }
    glFlush();
}

void init(void)
{
    GLfloat eye_light[] = {-1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat point_light[] = {1.0f, 0.5f, -3.0f, 1.0f};
    GLfloat warm[] = {0.45f, 0.3f, 0.2f, 1.0f};
    GLfloat specular[] = {0.12f, 0.12f, 0.12f, 1.0f};
    GLfloat cool[] = {0.2f, 0.3f, 0.4f, 1.0f};
    glClearColor(0.0f, 0.0f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, eye_light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, cool);
    glLightfv(GL_LIGHT0, GL_SPECULAR, cool);
    glLightfv(GL_LIGHT1, GL_POSITION, point_light);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 2.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* An off-centre frustum: the view looks slightly to the left and up. */
    glFrustum(-0.62, 0.58, -0.42, 0.48, 1.5, 6.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'z') {
        zero_normal_patch = !zero_normal_patch;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("normals");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    init();
    glutMainLoop();
    return 0;
}
