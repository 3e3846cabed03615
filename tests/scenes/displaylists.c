/* displaylists.c: geometry and state kept in display lists: a recursively
 * subdivided icosphere compiled once, material lists called by glCallLists,
 * and a list compiled with GL_COMPILE_AND_EXECUTE.
 *
 * Covers: glGenLists, glNewList with GL_COMPILE and GL_COMPILE_AND_EXECUTE,
 * glCallList, glCallLists with GL_UNSIGNED_BYTE and GL_INT offsets, lists
 * that hold glMaterial and glLight calls as well as geometry, a list calling
 * another list, the light turned by clicks (60° each, inside the list's
 * caller), smooth shading of a sphere from recursion, gluPerspective.
 * C: recursion (sphere subdivision to depth 2), arrays of arrays of indices,
 * a static local counter, pointer arithmetic within an array (&v[3 * i]),
 * the address-of an array element passed to glVertex3fv/glNormal3fv. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#define X 0.525731112119133606f
#define Z 0.850650808352039932f

static const GLfloat corners[12][3] = {
    {-X, 0, Z}, {X, 0, Z}, {-X, 0, -Z}, {X, 0, -Z}, {0, Z, X}, {0, Z, -X},
    {0, -Z, X}, {0, -Z, -X}, {Z, X, 0}, {-Z, X, 0}, {Z, -X, 0}, {-Z, -X, 0},
};
static const int faces[20][3] = {
    {0, 4, 1}, {0, 9, 4}, {9, 5, 4}, {4, 5, 8}, {4, 8, 1}, {8, 10, 1}, {8, 3, 10},
    {5, 3, 8}, {5, 2, 3}, {2, 7, 3}, {7, 10, 3}, {7, 6, 10}, {7, 11, 6}, {11, 0, 6},
    {0, 1, 6}, {6, 1, 10}, {9, 0, 11}, {9, 11, 2}, {9, 2, 5}, {7, 2, 11},
};
static GLuint sphere_list, materials_base;
static int clicks = 0;

static void normalise(GLfloat v[3])
{
    GLfloat length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= length; v[1] /= length; v[2] /= length;
}

static int triangles_emitted(void)
{
    static int count = 0;
    return ++count;
}

static void subdivide(const GLfloat *a, const GLfloat *b, const GLfloat *c, int depth)
{
    if (depth == 0) {
        const GLfloat *v[3] = {a, b, c};
        for (int i = 0; i < 3; i++) {
            glNormal3fv(v[i]);
            glVertex3fv(v[i]);
        }
        triangles_emitted();
        return;
    }
    GLfloat mid[9];
    for (int i = 0; i < 3; i++) {
        mid[i] = a[i] + b[i];
        mid[3 + i] = b[i] + c[i];
        mid[6 + i] = c[i] + a[i];
    }
    normalise(&mid[0]);
    normalise(&mid[3]);
    normalise(&mid[6]);
    subdivide(a, &mid[0], &mid[6], depth - 1);
    subdivide(b, &mid[3], &mid[0], depth - 1);
    subdivide(c, &mid[6], &mid[3], depth - 1);
    subdivide(&mid[0], &mid[3], &mid[6], depth - 1);
}

static void make_lists(void)
{
    static const GLfloat colours[3][4] = {
        {0.7f, 0.2f, 0.1f, 1.0f}, {0.2f, 0.6f, 0.2f, 1.0f}, {0.2f, 0.3f, 0.7f, 1.0f},
    };
    GLfloat specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
    sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (int f = 0; f < 20; f++)
        subdivide(corners[faces[f][0]], corners[faces[f][1]], corners[faces[f][2]], 2);
    glEnd();
    glEndList();

    materials_base = glGenLists(3);
    for (int i = 0; i < 3; i++) {
        glNewList(materials_base + i, GL_COMPILE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[i]);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f + 40.0f * i);
        glEndList();
    }
    /* Executed now as well: the specular colour is set while compiling. */
    glNewList(glGenLists(1), GL_COMPILE_AND_EXECUTE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glEndList();
}

void display(void)
{
    GLubyte names[3];
    GLint lists[2];
    GLfloat light[] = {1.5f, 2.0f, 3.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.6, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glPushMatrix();
    glRotatef(60.0f * clicks, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glPopMatrix();

    for (int i = 0; i < 3; i++)
        names[i] = (GLubyte) (materials_base + i);  /* the list base is 0: names are offsets */
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(-1.2f + 1.2f * i, 0.0f, 0.0f);
        glScalef(0.5f, 0.5f, 0.5f);
        glCallLists(1, GL_UNSIGNED_BYTE, &names[i]);
        glCallList(sphere_list);
        glPopMatrix();
    }
    /* A small sphere with the first and last material, called as GL_INT offsets. */
    lists[0] = (GLint) materials_base + 2;
    lists[1] = (GLint) materials_base;
    glPushMatrix();
    glTranslatef(0.0f, -0.9f, 0.5f);
    glScalef(0.25f, 0.25f, 0.25f);
    glCallLists(2, GL_INT, lists);
    glCallList(sphere_list);
    glPopMatrix();
    glutSwapBuffers();
}

void init(void)
{
    glClearColor(0.0f, 0.05f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_RESCALE_NORMAL);  /* the spheres are scaled uniformly */
    make_lists();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        clicks++;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutCreateWindow("displaylists");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
