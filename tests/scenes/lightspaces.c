/* lightspaces.c: four lights specified under four different modelviews,
 * lighting a ring of glut solids; arrows orbit the camera and clicks orbit
 * one light around the objects.
 *
 * Covers: a light set with the identity modelview before the viewing
 * transform (it moves with the eye: a headlight), one set right after
 * gluLookAt (fixed in the world), one set inside glPushMatrix/glPopMatrix
 * under a rotation (turned by mouse clicks, 40° each), one set under an
 * object's own transform (attached to it), the viewing transform changed by
 * special keys (<LEFT>, <RIGHT>, <UP>, <DOWN>), glutSolidCube,
 * glutSolidCone, glutSolidOctahedron, glutSolidDodecahedron,
 * glutSolidIcosahedron, glutSolidSphere, gluPerspective.
 * C: a callback table of function pointers with arguments, global state
 * changed by callbacks, floating-point modulo through fmod, integer
 * compound assignment. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

static double azimuth = 20.0, elevation = 25.0;
static int light_angle = 0;

static void cube(double size) { glutSolidCube(size); }
static void cone(double size) { glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); glutSolidCone(0.5 * size, size, 12, 4); }
static void octahedron(double size) { glScaled(0.6 * size, 0.6 * size, 0.6 * size); glutSolidOctahedron(); }
static void dodecahedron(double size) { glScaled(0.35 * size, 0.35 * size, 0.35 * size); glutSolidDodecahedron(); }
static void icosahedron(double size) { glScaled(0.6 * size, 0.6 * size, 0.6 * size); glutSolidIcosahedron(); }

typedef void (*Shape)(double size);
static const Shape ring[] = {cube, cone, octahedron, dodecahedron, icosahedron};
static const int ring_size = sizeof ring / sizeof ring[0];

static void set_colour(float r, float g, float b)
{
    GLfloat colour[] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
}

void display(void)
{
    GLfloat headlight[] = {0.0f, 0.0f, 1.0f, 0.0f};
    GLfloat world_light[] = {-2.0f, 2.0f, 0.5f, 1.0f};
    GLfloat orbit_light[] = {1.6f, 0.7f, 0.1f, 1.0f};
    GLfloat attached_light[] = {0.0f, 0.8f, 0.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, headlight);
    gluLookAt(0.0, 0.0, 3.7, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotated(elevation, 1.0, 0.0, 0.0);
    glRotated(azimuth, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT1, GL_POSITION, world_light);

    glPushMatrix();
    glRotatef((GLfloat) light_angle, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT2, GL_POSITION, orbit_light);
    glPopMatrix();

    for (int i = 0; i < ring_size; i++) {
        double angle = 2.0 * M_PI * i / ring_size;
        glPushMatrix();
        glTranslated(1.1 * cos(angle), 0.0, 1.1 * sin(angle));
        if (i == 0)
            glLightfv(GL_LIGHT3, GL_POSITION, attached_light);
        set_colour(0.4f + 0.15f * i, 0.9f - 0.15f * i, 0.5f);
        ring[i](0.55);
        glPopMatrix();
    }
    set_colour(0.9f, 0.9f, 0.9f);
    glutSolidSphere(0.3, 16, 12);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat dim[] = {0.25f, 0.25f, 0.25f, 1.0f};
    GLfloat red[] = {0.9f, 0.2f, 0.1f, 1.0f};
    GLfloat blue[] = {0.2f, 0.3f, 1.0f, 1.0f};
    GLfloat green[] = {0.1f, 0.9f, 0.2f, 1.0f};
    GLfloat grey[] = {0.4f, 0.4f, 0.4f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dim);
    glLightfv(GL_LIGHT0, GL_SPECULAR, grey);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT2, GL_SPECULAR, blue);
    glLightfv(GL_LIGHT3, GL_DIFFUSE, green);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 1.0f);
    for (GLenum light = GL_LIGHT0; light <= GL_LIGHT3; light++)
        glEnable(light);
    glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat) w / (GLfloat) h, 1.5, 8.0);
    glMatrixMode(GL_MODELVIEW);
}

void special(int key, int x, int y)
{
    switch (key) {
    case GLUT_KEY_LEFT: azimuth -= 15.0; break;
    case GLUT_KEY_RIGHT: azimuth += 15.0; break;
    case GLUT_KEY_UP: elevation += 10.0; break;
    case GLUT_KEY_DOWN: elevation -= 10.0; break;
    default: return;
    }
    azimuth = fmod(azimuth, 360.0);
    glutPostRedisplay();
}

void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        light_angle += 40;
        light_angle %= 360;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("lightspaces");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
