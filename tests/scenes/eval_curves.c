/* eval_curves.c: one-dimensional evaluators and evaluated points, in the
 * spirit of the Red Book's bezcurve.c and bezsurf.c: lit curves, a patch with
 * its own normal map, and a patch drawn point by point with glEvalCoord2f and
 * glEvalPoint2 inside glBegin/glEnd.
 *
 * Covers: glMap1f (GL_MAP1_VERTEX_3, order 5; GL_MAP1_COLOR_4, order 3, on
 * its own domain; GL_MAP1_VERTEX_4, order 4) drawn by glEvalCoord1f in a
 * GL_LINE_STRIP, by glEvalMesh1(GL_LINE) and glEvalMesh1(GL_POINT), by
 * glEvalPoint1 in GL_POINTS; glMapGrid1d; GL_MAP2_NORMAL (order 2 by 3, the
 * Horner branch where vorder > uorder) under a patch of orders 2 by 3 with
 * GL_AUTO_NORMAL off; glEvalCoord2fv and glEvalPoint2 in a GL_QUAD_STRIP and
 * GL_TRIANGLES; glEvalMesh2(GL_LINE) and (GL_POINT) (lit lines and points);
 * glEvalCoord with no vertex map enabled (draws nothing);
 * glPushAttrib(GL_EVAL_BIT) / glPopAttrib restoring the enables and the grid;
 * glGetMapfv(GL_DOMAIN) and glGetFloatv(GL_MAP1_GRID_DOMAIN); glIsEnabled;
 * the evaluator calls compiled into a display list (GL_COMPILE; key 'l' draws
 * the list again, shifted); key 'w' switches the curve's grid.
 * C: two- and three-dimensional arrays handed over as &a[0][0], a loop over
 * glEvalCoord1f(i / 24.0f), a float pair passed by glEvalCoord2fv. */
#include <GL/glut.h>

static GLfloat curve[5][3] = {
    {-1.6f, -0.4f, 0.0f}, {-1.0f, 0.9f, 0.4f}, {0.0f, -0.9f, -0.3f}, {1.0f, 0.9f, 0.2f}, {1.6f, -0.3f, 0.0f},
};
static GLfloat curve_colours[3][4] = {
    {1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.3f, 1.0f}, {0.3f, 0.4f, 1.0f, 1.0f},
};
static GLfloat arc[4][4] = {
    {-1.5f, 0.0f, 0.0f, 1.0f}, {-0.5f, 1.0f, 0.0f, 0.5f}, {0.5f, 1.0f, 0.0f, 0.5f}, {1.5f, 0.0f, 0.0f, 1.0f},
};
static GLfloat patch[2][3][3] = {
    {{-0.8f, -0.5f, 0.2f}, {0.0f, -0.6f, -0.4f}, {0.8f, -0.5f, 0.1f}},
    {{-0.8f, 0.5f, -0.1f}, {0.0f, 0.6f, 0.5f}, {0.8f, 0.5f, -0.2f}},
};
static GLfloat patch_normals[2][3][3] = {
    {{-0.3f, -0.2f, 1.0f}, {0.0f, -0.4f, 1.0f}, {0.3f, -0.2f, 1.0f}},
    {{-0.3f, 0.2f, 1.0f}, {0.0f, 0.5f, 1.0f}, {0.4f, 0.2f, 0.9f}},
};
static int wide = 0, again = 0;
static GLuint list;

static void draw_curves(void)
{
    GLfloat domain[2], grid[2];
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 24; i++)
        glEvalCoord1f(i / 24.0f);
    glEnd();
    glEnable(GL_MAP1_COLOR_4);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, domain);
    glMapGrid1d(wide ? 30 : 12, domain[0], domain[1]);
    glPushMatrix();
    glTranslatef(0.0f, -0.5f, 0.0f);
    glEvalMesh1(GL_LINE, 0, wide ? 30 : 12);
    glTranslatef(0.0f, -0.3f, 0.0f);
    glEvalMesh1(GL_POINT, 2, wide ? 28 : 10);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, grid);
    glPopMatrix();
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_3);

    glEnable(GL_MAP1_VERTEX_4);
    glPushMatrix();
    glTranslatef(0.0f, 0.8f, 0.0f);
    glMapGrid1f(16, 0.0f, 1.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 16; i += 2)
        glEvalPoint1(i);
    glEnd();
    glEvalMesh1(GL_LINE, 0, 16);
    glPopMatrix();
    glDisable(GL_MAP1_VERTEX_4);
    /* no vertex map enabled: nothing is drawn */
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    (void) grid;
}

static void draw_patch(void)
{
    GLfloat uv[2];
    glPushAttrib(GL_EVAL_BIT);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_NORMAL);
    glDisable(GL_AUTO_NORMAL);
    glMapGrid2f(6, 0.0f, 1.0f, 4, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 4);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.3f);
    glEvalMesh2(GL_LINE, 0, 6, 0, 2);
    glTranslatef(0.0f, 0.0f, 0.1f);
    glEvalMesh2(GL_POINT, 0, 6, 3, 4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 4; i++) {
        uv[0] = i / 4.0f;
        uv[1] = 0.0f;
        glEvalCoord2fv(uv);
        uv[1] = 0.5f;
        glEvalCoord2fv(uv);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; i++) {
        glEvalPoint2(i, 2);
        glEvalPoint2(i + 1, 2);
        glEvalPoint2(i, 4);
    }
    glEnd();
    glPopMatrix();
    glPopAttrib();
}

void display(void)
{
    GLfloat light[] = {-1.0f, 1.0f, 2.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glPushMatrix();
    glTranslatef(-1.2f, 0.3f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    draw_curves();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.4f, 0.1f, 0.0f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    glCallList(list);
    if (again) {
        glTranslatef(0.0f, -1.1f, 0.0f);
        glCallList(list);
    }
    glPopMatrix();
    if (glIsEnabled(GL_MAP2_VERTEX_3) || !glIsEnabled(GL_AUTO_NORMAL))
        glColor3f(1.0f, 0.0f, 0.0f);   /* never: the attribute stack put them back */
    glFlush();
}

void init(void)
{
    GLfloat diffuse[] = {0.8f, 0.75f, 0.6f, 1.0f};
    GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(0.8f, 0.75f, 0.6f, 1.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 5, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, -0.5f, 1.5f, 4, 3, &curve_colours[0][0]);
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 4, &arc[0][0]);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 9, 2, 0.0f, 1.0f, 3, 3, &patch[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 9, 2, 0.0f, 1.0f, 3, 3, &patch_normals[0][0][0]);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_patch();
    glEndList();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.5, 1.5, -1.0, 1.0, 3.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'w')
        wide = !wide;
    else if (key == 'l')
        again = !again;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 160);
    glutCreateWindow("eval_curves");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
