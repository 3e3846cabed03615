/* directional.c: three directional lights of unusual colours on glut spheres
 * and a torus, under an orthographic projection.
 *
 * Covers: several directional lights (w = 0), a negative light colour and an
 * over-bright one (components above 1), a light set with the identity
 * modelview (fixed to the eye) in init, glOrtho, GL_SEPARATE_SPECULAR_COLOR
 * and GL_SINGLE_COLOR (key 's'), local viewer on/off (key 'l'),
 * shininess 0 (with directional lights only: Mesa and the spec agree there)
 * and 128, glutSolidSphere, glutSolidTorus, glutSolidTetrahedron.
 * C: an enum, switch with fall-through and default, the ternary operator,
 * static locals, ++ and --, a macro with arguments.
 * Keys: 's' separate specular, 'l' local viewer, '+'/'-' shininess of the torus. */
#include <GL/glut.h>
#include <stdlib.h>

#define SET4(array, r, g, b, a) ((array)[0] = (r), (array)[1] = (g), (array)[2] = (b), (array)[3] = (a))
#define CLAMP(x, low, high) ((x) < (low) ? (low) : (x) > (high) ? (high) : (x))

enum Flag { SEPARATE = 1, LOCAL = 2 };
static int flags = 0;
static int shininess_step = 2;

static void set_material(GLfloat r, GLfloat g, GLfloat b, GLfloat shininess)
{
    GLfloat colour[4], specular[4];
    SET4(colour, r, g, b, 1.0f);
    SET4(specular, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

void display(void)
{
    static const GLfloat shininess_table[] = {0.0f, 8.0f, 32.0f, 128.0f};
    GLfloat world_light[4];

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    SET4(world_light, -0.3f, 0.2f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT2, GL_POSITION, world_light);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, (flags & SEPARATE) ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, (flags & LOCAL) ? GL_TRUE : GL_FALSE);

    glPushMatrix();
    glTranslatef(-1.1f, 0.3f, -2.0f);
    set_material(0.8f, 0.2f, 0.2f, 0.0f);
    glutSolidSphere(0.6, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0f, 0.3f, -2.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    set_material(0.2f, 0.6f, 0.9f, shininess_table[CLAMP(shininess_step, 0, 3)]);
    glutSolidTorus(0.2, 0.5, 16, 32);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, -0.8f, -2.0f);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    set_material(0.9f, 0.8f, 0.3f, 128.0f);
    glutSolidTetrahedron();
    glPopMatrix();

    glFlush();
}

void init(void)
{
    GLfloat colour[4], direction[4];
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);

    /* Light 0: over-bright warm key light, fixed to the eye. */
    SET4(direction, 1.0f, 1.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    SET4(colour, 1.6f, 1.2f, 0.6f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, colour);
    SET4(colour, 0.35f, 0.35f, 0.3f, 1.0f);
    glLightfv(GL_LIGHT0, GL_SPECULAR, colour);
    /* Light 1: a negative colour takes light away from the left. */
    SET4(direction, -1.0f, 0.0f, 0.3f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, direction);
    SET4(colour, -0.4f, 0.3f, 0.8f, 1.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, colour);
    SET4(colour, 0.0f, 0.0f, 0.5f, 1.0f);
    glLightfv(GL_LIGHT1, GL_SPECULAR, colour);
    SET4(colour, 0.1f, -0.05f, 0.1f, 1.0f);
    glLightfv(GL_LIGHT1, GL_AMBIENT, colour);
    /* Light 2: set in display() after the view rotation. */
    SET4(colour, 0.3f, 0.3f, 0.3f, 1.0f);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, colour);
    glLightfv(GL_LIGHT2, GL_SPECULAR, colour);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
}

void reshape(int w, int h)
{
    GLfloat aspect = (GLfloat) w / (GLfloat) h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.9 * aspect, 1.9 * aspect, -1.9, 1.9, 0.5, 4.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 's':
        flags ^= SEPARATE;
        break;
    case 'l':
        flags ^= LOCAL;
        break;
    case '+':
    case '=':
        shininess_step++;
        break;
    case '-':
        shininess_step--;
        break;
    case 27:
        exit(0);
    default:
        return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("directional");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
