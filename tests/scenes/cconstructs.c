/* cconstructs.c: a teapot and four glut solids in materials from a table in
 * a header beside the script; keys and clicks cycle materials and shapes.
 *
 * Covers (lighting): glutSolidTeapot, glutSolidSphere, glutSolidCube,
 * glutSolidTorus, glutSolidOctahedron, full front materials (ambient,
 * diffuse, specular, shininess) per object, two lights, emission on one
 * object, GL_RESCALE_NORMAL.
 * C: a local #include "cconstructs_materials.h" with typedef'd enum and
 * struct, an array of structs, a pointer to a
 * struct and to its array members, a 3-D array with an initialiser, a
 * callback table of function pointers, static locals, #define macros
 * with arguments, #if / #ifdef / #ifndef / #else / #endif, switch with
 * fall-through, do-while, the ternary, compound assignments (+=, -=, *=,
 * /=, %=, <<=, |=, &=, ^=), ++ and -- in prefix and postfix, casts,
 * sizeof of a type and of an expression, recursion (gcd), printf to the log,
 * the comma operator, char arithmetic in the keyboard callback.
 * Keys: '1'..'4' choose the teapot's material, 'p' the previous one, 'e'
 * toggles the emission;
 * <F2> swaps the two lights' colours; each click rotates the shapes. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include "cconstructs_materials.h"

#define SHAPE_COUNT 4
#define DEGREES(turns) ((turns) * 360.0f)
#define SQUARE(x) ((x) * (x))
#ifdef SHOW_EXTRA
#error "SHOW_EXTRA is not defined in this scene"
#endif
#if SHAPE_COUNT >= 4 && defined(MATERIAL_OF)
#define HAVE_ALL_SHAPES 1
#else
#define HAVE_ALL_SHAPES 0
#endif

static int teapot_material = BRASS;
static int emission_on = 0;
static int clicks = 0;
static unsigned flags = 0u;

/* Light colours: [light][diffuse or specular][rgba]. */
static GLfloat light_colours[2][2][4] = {
    {{0.9f, 0.85f, 0.8f, 1.0f}, {1.0f, 1.0f, 1.0f, 1.0f}},
    {{0.2f, 0.3f, 0.6f, 1.0f}, {0.3f, 0.3f, 0.5f, 1.0f}},
};

static int gcd(int a, int b) { return b == 0 ? a : gcd(b, a % b); }

static void use_material(const MaterialDef *m)
{
    const GLfloat *specular = m->specular;
    glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, &m->diffuse[0]);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, m->shininess);
}

static void sphere(void) { glutSolidSphere(0.35, 18, 12); }
static void cube(void) { glutSolidCube(0.5); }
static void torus(void) { glutSolidTorus(0.1, 0.25, 10, 20); }
static void octahedron(void) { glScalef(0.4f, 0.4f, 0.4f); glutSolidOctahedron(); }
static void (*const shapes[SHAPE_COUNT])(void) = {sphere, cube, torus, octahedron};

static void apply_lights(void)
{
    static int calls = 0;  /* counts display() calls, for the log */
    calls++;
    for (int light = 0; light < (int) (sizeof light_colours / sizeof light_colours[0]); light++) {
        int which = (flags & 1u) ? 1 - light : light;
        glLightfv(GL_LIGHT0 + light, GL_DIFFUSE, light_colours[which][0]);
        glLightfv(GL_LIGHT0 + light, GL_SPECULAR, light_colours[which][1]);
    }
    if (calls == 1)
        printf("cconstructs: %d shapes, %d materials, %d bytes per material\n",
               SHAPE_COUNT, (int) MATERIAL_COUNT, (int) sizeof(MaterialDef));
}

void display(void)
{
    GLfloat key_light[] = {2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat fill_light[] = {-3.0f, -1.0f, 1.0f, 0.0f};
    GLfloat glow[] = {0.25f, 0.1f, 0.0f, 1.0f}, no_glow[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, key_light);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_light);
    apply_lights();

    use_material(MATERIAL_OF(teapot_material));
    glMaterialfv(GL_FRONT, GL_EMISSION, emission_on ? glow : no_glow);
    glPushMatrix();
    glTranslatef(0.0f, 0.1f, 0.0f);
    glutSolidTeapot(0.6);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_EMISSION, no_glow);

    int i = 0;
    do {
        float x = (i & 1) ? 1.5f : -1.5f, y = (i & 2) ? -0.6f : 0.6f;
        float spin = DEGREES(0.125f) * (float) (clicks + i);
        glPushMatrix();
        glTranslatef(x, y, (float) SQUARE(i) * -0.1f);
        glRotatef(spin, 0.3f, 1.0f, 0.0f);
        use_material(MATERIAL_OF(i + 1));
        if (HAVE_ALL_SHAPES || i < 2)
            shapes[i]();
        glPopMatrix();
    } while (++i < SHAPE_COUNT);
    glutSwapBuffers();
}

void init(void)
{
    int step = 12, total = 30;
    total += step;      /* 42 */
    total -= 2;         /* 40 */
    total *= 3;         /* 120 */
    total /= 4;         /* 30 */
    total %= 7;         /* 2 */
    total <<= 2;        /* 8 */
    total |= 1;         /* 9 */
    total &= 13;        /* 9 */
    total ^= 3;         /* 10 */
    glClearColor(0.02f * (float) total, 0.1f, 0.1f + (float) gcd(12, 18) / 100.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_RESCALE_NORMAL);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / (double) (h ? h : 1), 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case '1': case '2': case '3': case '4':
        teapot_material = key - '1';
        break;
    case 'e':
        emission_on = !emission_on;
        break;
    case 'p':
        if (--teapot_material < 0)
            teapot_material = MATERIAL_COUNT - 1;
        break;
    case 27:
        exit(0);
    default:
        return;
    }
    glutPostRedisplay();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_F2) {
        flags ^= 1u;
        glutPostRedisplay();
    }
}

void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_UP) {
        clicks++, glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutInitWindowPosition(50, 50);
    glutCreateWindow("cconstructs");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
