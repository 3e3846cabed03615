/* eval_bezmesh.c: lit Bezier patches from two-dimensional evaluators, in the
 * spirit of the Red Book's bezmesh.c: a bicubic patch whose normals come from
 * GL_AUTO_NORMAL, and a rational patch of orders 3 by 5 whose diffuse colour
 * comes from a colour map through glColorMaterial.
 *
 * Covers: glMap2f (GL_MAP2_VERTEX_3, a 4x4 net with strides 12 and 3),
 * glMap2d (GL_MAP2_VERTEX_4, a 3x5 net, its own domain [-1, 2] x [0.5, 3];
 * GL_MAP2_COLOR_4), glMapGrid2f, glEvalMesh2(GL_FILL) in two halves
 * of a grid (i1 > 0 on one patch, j1 > 0 on the other), GL_AUTO_NORMAL on
 * both (de Casteljau's derivatives; the rational patch's projected ones),
 * GL_NORMALIZE, glColorMaterial(GL_DIFFUSE) fed by the evaluated colour (which
 * does not become current: a quad drawn after it keeps the glColor set
 * before), a display list holding glMapGrid2f and glEvalMesh2, smooth shading
 * (key 'f' switches to flat shading; key 'm' turns the first patch by 30
 * degrees and draws it with a finer grid).
 * C: a three-dimensional array of control points, a double array filled in a
 * loop, glGetMapiv reading the orders back. */
#include <GL/glut.h>

static GLfloat net[4][4][3] = {
    {{-1.5f, -1.5f, 1.2f}, {-0.5f, -1.5f, 0.6f}, {0.5f, -1.5f, -0.3f}, {1.5f, -1.5f, 0.6f}},
    {{-1.5f, -0.5f, 0.3f}, {-0.5f, -0.5f, 1.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -0.6f}},
    {{-1.5f, 0.5f, 1.2f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.1f}, {1.5f, 0.5f, 1.2f}},
    {{-1.5f, 1.5f, -0.6f}, {-0.5f, 1.5f, -0.6f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -0.3f}},
};
static GLdouble rational[3][5][4];
static GLdouble colours[2][2][4] = {
    {{0.9, 0.2, 0.1, 1.0}, {0.9, 0.8, 0.1, 1.0}},
    {{0.1, 0.3, 0.9, 1.0}, {0.2, 0.9, 0.4, 1.0}},
};
static GLuint mesh_list;
static GLenum shading = GL_SMOOTH;
static int moved = 0;

static void fill_rational(void)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 5; j++) {
            double w = (i == 1 || j == 2) ? 2.0 : 1.0;
            rational[i][j][0] = w * (0.45 * j - 0.9);
            rational[i][j][1] = w * (0.5 * i - 0.5);
            rational[i][j][2] = w * (0.35 * (i - 1) * (j - 2) + 0.2 * (j % 2));
            rational[i][j][3] = w;
        }
}

void display(void)
{
    GLfloat light[] = {1.0f, 1.5f, 3.0f, 0.0f};
    GLint orders[2], columns;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -7.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    glPushMatrix();
    glTranslatef(-1.3f, 0.2f, 0.0f);
    glRotatef(-55.0f + moved * 30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.7f, 0.7f, 0.7f);
    glEnable(GL_MAP2_VERTEX_3);
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, orders);
    columns = moved ? 3 * orders[0] : 2 * orders[0];
    glMapGrid2f(columns, 0.0f, 1.0f, 2 * orders[1] + 1, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, columns / 2, 0, 2 * orders[1] + 1);
    glEvalMesh2(GL_FILL, columns / 2, columns, 0, 2 * orders[1] + 1);
    glDisable(GL_MAP2_VERTEX_3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.3f, -0.1f, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.8f, 0.8f, 0.8f);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glCallList(mesh_list);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_4);
    /* a quad after the patch: lit with the current colour, not the last evaluated one */
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.9f, -1.5f, 0.0f);
    glVertex3f(0.9f, -1.5f, 0.0f);
    glVertex3f(0.9f, -1.1f, 0.0f);
    glVertex3f(-0.9f, -1.1f, 0.0f);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();
    glFlush();
}

void init(void)
{
    GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLfloat diffuse[] = {0.7f, 0.6f, 0.3f, 1.0f};
    glClearColor(0.05f, 0.05f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &net[0][0][0]);
    fill_rational();
    glMap2d(GL_MAP2_VERTEX_4, -1.0, 2.0, 20, 3, 0.5, 3.0, 4, 5, &rational[0][0][0]);
    glMap2d(GL_MAP2_COLOR_4, -1.0, 2.0, 8, 2, 0.5, 3.0, 4, 2, &colours[0][0][0]);
    mesh_list = glGenLists(1);
    glNewList(mesh_list, GL_COMPILE);
    glMapGrid2f(9, -1.0f, 2.0f, 7, 0.5f, 3.0f);
    glEvalMesh2(GL_FILL, 0, 9, 0, 3);
    glEvalMesh2(GL_FILL, 0, 9, 3, 7);
    glEndList();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.2, 1.2, -0.8, 0.8, 3.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f')
        shading = shading == GL_SMOOTH ? GL_FLAT : GL_SMOOTH;
    else if (key == 'm')
        moved = !moved;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 160);
    glutCreateWindow("eval_bezmesh");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
