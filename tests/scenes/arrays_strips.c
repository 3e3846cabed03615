/* arrays_strips.c: a ribbon kept as a struct of arrays (positions, normals and
 * byte colours side by side in one struct), drawn by glDrawArrays from display
 * lists, and a fan of GL_SHORT vertices drawn directly.
 *
 * Covers: separate glVertexPointer / glNormalPointer / glColorPointer into the
 * members of one struct (a struct mixing floats and bytes), strides 0 and
 * sizeof a row, glDrawArrays of GL_TRIANGLE_STRIP and GL_QUAD_STRIP compiled
 * into display lists (the arrays read at compile time: the ribbon is rewritten
 * after the lists are made, and the lists keep the first shape), the lists
 * called three times with their own transforms, GL_UNSIGNED_BYTE colours through
 * colour material (GL_DIFFUSE), glArrayElement between glBegin and glEnd, a
 * GL_TRIANGLE_FAN of GL_SHORT positions with GL_BYTE normals drawn outside any
 * list, glPushClientAttrib / glPopClientAttrib, flat shading (key 'f' switches to
 * smooth), a local viewer.
 * C: a struct of 2-D arrays, a typedef'd struct pointer, a static array of
 * shorts with a computed size, the comma operator, a do/while loop. */
#include <GL/glut.h>
#include <math.h>

#define SEGMENTS 16

typedef struct {
    GLfloat position[2 * SEGMENTS][3];
    GLfloat normal[2 * SEGMENTS][3];
    GLubyte colour[2 * SEGMENTS][4];
} Ribbon;

static Ribbon ribbon;
static GLuint strip_list, quad_list;
static GLenum shading = GL_FLAT;
static const GLshort fan_positions[] = {0, 0, 50, 0, 35, 35, 0, 50, -35, 35, -50, 0, -35, -35, 0, -50, 35, -35,
                                        50, 0};
static const GLbyte fan_normals[] = {0, 0, 127, 40, 0, 100, 28, 28, 100, 0, 40, 100, -28, 28, 100, -40, 0, 100,
                                     -28, -28, 100, 0, -40, 100, 28, -28, 100, 40, 0, 100};

static void shape_ribbon(float bend)
{
    Ribbon *r = &ribbon;
    int i = 0;
    do {
        float t = (float) (i / 2) / (SEGMENTS - 1), side = (float) (1 - i % 2);  /* counter-clockwise */
        float angle = bend * (t - 0.5f);
        r->position[i][0] = 1.4f * (t - 0.5f);
        r->position[i][1] = 0.25f * side - 0.125f;
        r->position[i][2] = 0.3f * sinf(angle);
        r->normal[i][0] = -cosf(angle) * 0.3f * bend * 0.2f;
        r->normal[i][1] = 0.15f * (side - 0.5f);
        r->normal[i][2] = 1.0f;
        r->colour[i][0] = (GLubyte) (255.0f * t);
        r->colour[i][1] = (GLubyte) (60 + 120 * (i % 2));
        r->colour[i][2] = (GLubyte) (255.0f * (1.0f - t));
        r->colour[i][3] = 255;
    } while (++i, i < 2 * SEGMENTS);
}

static void make_lists(void)
{
    glVertexPointer(3, GL_FLOAT, 0, ribbon.position);
    glNormalPointer(GL_FLOAT, 3 * sizeof(GLfloat), &ribbon.normal[0][0]);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ribbon.colour);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    strip_list = glGenLists(2);
    quad_list = strip_list + 1;
    glNewList(strip_list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * SEGMENTS);
    glEndList();
    glNewList(quad_list, GL_COMPILE);
    glDrawArrays(GL_QUAD_STRIP, 2, 2 * SEGMENTS - 4);
    glEndList();
    shape_ribbon(0.5f);        /* too late for the lists: they hold the first shape */
}

void display(void)
{
    GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    for (int k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslatef(0.0013f, 0.75f - 0.45f * k, 0.0f);   /* no strip edge exactly through a pixel centre */
        glRotatef(-20.0f + 20.0f * k, 1.0f, 0.0f, 0.0f);
        glCallList(k == 1 ? quad_list : strip_list);
        glPopMatrix();
    }
    /* the rewritten ribbon, through glArrayElement: one strip, its every other vertex */
    glPushMatrix();
    glTranslatef(0.0f, -0.75f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 2 * SEGMENTS; i += (i % 4 == 1) ? 3 : 1)
        glArrayElement(i);
    glEnd();
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);

    /* a fan of shorts, outside any list, in its own client state */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_SHORT, 2 * sizeof(GLshort), fan_positions);
    glNormalPointer(GL_BYTE, 0, fan_normals);
    glPushMatrix();
    glTranslatef(1.05f, -0.6f, 0.1f);
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);     /* no spoke exactly through pixel centres */
    glScalef(0.006f, 0.006f, 0.006f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, (GLsizei) (sizeof fan_positions / sizeof fan_positions[0] / 2));
    glPopMatrix();
    glPopClientAttrib();
    glutSwapBuffers();
}

void init(void)
{
    GLfloat light[] = {0.5f, 1.0f, 2.0f, 1.0f};
    GLfloat ambient[] = {0.25f, 0.25f, 0.3f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    shape_ribbon(3.0f);
    make_lists();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 3.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f') {
        shading = shading == GL_FLAT ? GL_SMOOTH : GL_FLAT;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("arrays_strips");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
