/* twoside.c: open GLU quadrics seen so that their insides (back faces) show,
 * with two-sided lighting and a different back material.
 *
 * Covers: GL_LIGHT_MODEL_TWO_SIDE on and off (key 't'), back faces visible,
 * GL_BACK material different from GL_FRONT, glFrontFace(GL_CW) for one
 * object, glCullFace(GL_BACK) and (GL_FRONT) with GL_CULL_FACE, GLU quadrics
 * (gluNewQuadric, gluQuadricNormals GLU_SMOOTH and GLU_FLAT,
 * gluQuadricOrientation GLU_INSIDE, gluCylinder, gluDisk, gluPartialDisk,
 * gluSphere), a positional light moved by mouse clicks (45° each),
 * gluPerspective and gluLookAt.
 * C: pointers to struct members and to array elements, a struct holding an
 * array, a do-while loop, the comma operator in a for loop. */
#include <GL/glut.h>
#include <stdlib.h>

struct surface {
    GLfloat diffuse[4];
    GLfloat specular[4];
    GLfloat shininess;
};

static struct surface outside = {{0.9f, 0.5f, 0.1f, 1.0f}, {0.6f, 0.6f, 0.6f, 1.0f}, 40.0f};
static struct surface inside = {{0.1f, 0.5f, 0.9f, 1.0f}, {0.3f, 0.3f, 0.3f, 1.0f}, 10.0f};
static int two_side = 1;
static int light_turns = 0;
static GLUquadric *quadric;

static void apply(GLenum face, const struct surface *s)
{
    const GLfloat *diffuse = &s->diffuse[0];
    glMaterialfv(face, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(face, GL_SPECULAR, s->specular);
    glMaterialf(face, GL_SHININESS, s->shininess);
}

void display(void)
{
    GLfloat light_position[] = {1.5f, 2.0f, 1.5f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 2.4, 3.2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glRotatef(45.0f * light_turns, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);

    /* An open tube, tilted towards the viewer: the inside is its back face. */
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricNormals(quadric, GLU_SMOOTH);
    gluQuadricOrientation(quadric, GLU_OUTSIDE);
    gluCylinder(quadric, 0.5, 0.35, 0.9, 20, 4);
    glPopMatrix();

    /* A disk facing away from the viewer: only its back shows. */
    glPushMatrix();
    glTranslatef(0.3f, 0.6f, -0.4f);
    glRotatef(200.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricNormals(quadric, GLU_FLAT);
    gluDisk(quadric, 0.1, 0.45, 16, 3);
    glPopMatrix();

    /* A partial disk drawn with clockwise front faces and inside orientation. */
    glFrontFace(GL_CW);
    glPushMatrix();
    glTranslatef(0.9f, -0.3f, 0.4f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricNormals(quadric, GLU_SMOOTH);
    gluQuadricOrientation(quadric, GLU_INSIDE);
    gluPartialDisk(quadric, 0.15, 0.5, 18, 2, 30.0, 250.0);
    glPopMatrix();
    glFrontFace(GL_CCW);
    gluQuadricOrientation(quadric, GLU_OUTSIDE);

    /* Two spheres with culling: back faces culled, then front faces culled
     * (which shows the far inside of the second). */
    glEnable(GL_CULL_FACE);
    int i = 0;
    do {
        glCullFace(i == 0 ? GL_BACK : GL_FRONT);
        glPushMatrix();
        glTranslatef(0.25f + 0.7f * i, -0.2f, 1.0f - 0.2f * i);
        gluSphere(quadric, 0.25, 14, 8);
        glPopMatrix();
    } while (++i < 2);
    glDisable(GL_CULL_FACE);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat dim[] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
    apply(GL_FRONT, &outside);
    apply(GL_BACK, &inside);
    quadric = gluNewQuadric();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 't') {
        two_side = !two_side;
        glutPostRedisplay();
    } else if (key == 27) {
        exit(0);
    }
}

void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        light_turns = (light_turns + 1) % 8;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("twoside");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
