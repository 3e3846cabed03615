/* spotlights.c: four spot lights and one attenuated point light over a finely
 * tessellated floor, so that the cones show per vertex.
 *
 * Covers: spot cutoff 0 (lights nothing off its axis), 30, 90 and 180 (a
 * point light), spot exponents 0 and 128, constant/linear/quadratic
 * attenuation, positional lights set after gluLookAt (fixed in the world),
 * gluPerspective, smooth shading, GL_QUAD_STRIP built by nested loops.
 * C: an array of structs with nested array initialisers, a typedef, a 2-D
 * array, nested for loops, compound assignment, casts.
 * Keys: 'a' toggles the attenuated point light, '<F1>' widens the 30° cone to 60°. */
#include <GL/glut.h>
#include <stdlib.h>

typedef struct {
    GLenum id;
    GLfloat position[4];
    GLfloat direction[3];
    GLfloat cutoff;
    GLfloat exponent;
    GLfloat diffuse[4];
} Spot;

static Spot spots[] = {
    {GL_LIGHT0, {-1.2f, 1.5f, -0.6f, 1.0f}, {0.3f, -1.0f, 0.2f}, 30.0f, 0.0f, {1.0f, 0.3f, 0.2f, 1.0f}},
    {GL_LIGHT1, {1.0f, 1.2f, -0.8f, 1.0f}, {0.0f, -1.0f, 0.1f}, 90.0f, 128.0f, {0.2f, 1.0f, 0.3f, 1.0f}},
    {GL_LIGHT2, {0.0f, 1.0f, 0.7f, 1.0f}, {0.0f, -1.0f, 0.0f}, 0.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f}},
    {GL_LIGHT3, {0.4f, 0.8f, 0.6f, 1.0f}, {-0.5f, -1.0f, -0.4f}, 180.0f, 128.0f, {0.2f, 0.3f, 0.9f, 1.0f}},
};
static const int spot_count = sizeof spots / sizeof spots[0];
static int attenuated_on = 1;

static const GLfloat attenuations[3][3] = {
    {1.0f, 0.0f, 0.0f}, {0.5f, 0.8f, 0.0f}, {0.2f, 0.0f, 1.5f},
};

static void floor_grid(int steps)
{
    GLfloat size = 3.0f / steps;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int row = 0; row < steps; row++) {
        GLfloat z0 = -1.5f + row * size, z1 = z0 + size;
        glBegin(GL_QUAD_STRIP);
        for (int column = 0; column <= steps; column++) {
            GLfloat x = -1.5f + column * size;
            glVertex3f(x, 0.0f, z1);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 3.3, 3.6, 0.0, 0.0, -0.1, 0.0, 1.0, 0.0);

    for (int i = 0; i < spot_count; i++) {
        glLightfv(spots[i].id, GL_POSITION, spots[i].position);
        glLightfv(spots[i].id, GL_SPOT_DIRECTION, spots[i].direction);
    }
    GLfloat point[] = {0.9f, 0.35f, 0.9f, 1.0f};
    glLightfv(GL_LIGHT4, GL_POSITION, point);
    if (attenuated_on) glEnable(GL_LIGHT4); else glDisable(GL_LIGHT4);

    floor_grid(24);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat orange[] = {1.0f, 0.7f, 0.3f, 1.0f};
    GLfloat floor_diffuse[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat floor_specular[] = {0.4f, 0.4f, 0.4f, 1.0f};
    GLfloat dim[] = {0.05f, 0.05f, 0.05f, 1.0f};

    glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    for (int i = 0; i < spot_count; i++) {
        glLightfv(spots[i].id, GL_DIFFUSE, spots[i].diffuse);
        glLightfv(spots[i].id, GL_SPECULAR, white);
        glLightf(spots[i].id, GL_SPOT_CUTOFF, spots[i].cutoff);
        glLightf(spots[i].id, GL_SPOT_EXPONENT, spots[i].exponent);
        glEnable(spots[i].id);
    }
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, attenuations[1][1]);
    glLightfv(GL_LIGHT4, GL_DIFFUSE, orange);
    glLightf(GL_LIGHT4, GL_CONSTANT_ATTENUATION, attenuations[2][0]);
    glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, attenuations[1][1]);
    glLightf(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, attenuations[2][2]);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, floor_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat) w / (GLfloat) h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'a')
        attenuated_on = !attenuated_on;
    else if (key == 27)
        exit(0);
    glutPostRedisplay();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_F1) {
        spots[0].cutoff += 30.0f;
        glLightf(spots[0].id, GL_SPOT_CUTOFF, spots[0].cutoff);
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("spotlights");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMainLoop();
    return 0;
}
