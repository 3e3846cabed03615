/* tess_winding.c: contours that cross, tessellated under each winding rule,
 * in the spirit of the Red Book's tess.c (its self-intersecting star, with a
 * combine callback that mallocs the new vertices) and tesswind.c (shapes
 * whose overlaps the winding rule keeps or drops).
 *
 * Covers: GLU_TESS_COMBINE (the new vertex's coordinates and its colour mixed
 * from the four vertices' data with GLU's weights), a self-crossing star, two
 * overlapping triangles as two contours, a bow tie whose lobes wind +1 and -1,
 * gluTessProperty(GLU_TESS_WINDING_RULE) (key 'w' steps through ODD,
 * NONZERO, POSITIVE, NEGATIVE and ABS_GEQ_TWO; key 'b' draws the boundaries of
 * what the rule keeps, GLU_TESS_BOUNDARY_ONLY), colour per vertex from the
 * vertex data (glColor3dv in the vertex callback), a convex pentagon whose
 * vertices differ in colour (drawn as GLU's one fan), unlit, gluOrtho2D.
 * C: malloc in a callback, arrays of GLdouble pointers, a pointer to a
 * pointer written through (*out = vertex). */
#include <GL/glut.h>
#include <stdlib.h>

static GLdouble star[5][6] = {
    {10.0, 20.0, 0.0, 1.0, 0.8, 0.2}, {55.0, 110.0, 0.0, 1.0, 0.8, 0.2}, {100.0, 20.0, 0.0, 1.0, 0.8, 0.2},
    {10.0, 80.0, 0.0, 1.0, 0.8, 0.2}, {100.0, 80.0, 0.0, 1.0, 0.8, 0.2},
};
static GLdouble triangles[6][6] = {
    {120.0, 20.0, 0.0, 0.3, 0.6, 1.0}, {200.0, 20.0, 0.0, 0.3, 0.6, 1.0}, {160.0, 100.0, 0.0, 0.3, 0.6, 1.0},
    {130.0, 90.0, 0.0, 0.3, 0.6, 1.0}, {170.0, 10.0, 0.0, 0.3, 0.6, 1.0}, {210.0, 90.0, 0.0, 0.3, 0.6, 1.0},
};
static GLdouble bow_tie[4][6] = {
    {20.0, 120.0, 0.0, 0.9, 0.3, 0.5}, {100.0, 150.0, 0.0, 0.9, 0.3, 0.5}, {100.0, 120.0, 0.0, 0.9, 0.3, 0.5},
    {20.0, 150.0, 0.0, 0.9, 0.3, 0.5},
};
static GLdouble quad[5][6] = {            /* convex, a colour per vertex: GLU's quick path, one fan */
    {140.0, 110.0, 0.0, 1.0, 0.2, 0.2}, {225.0, 115.0, 0.0, 0.2, 1.0, 0.2}, {230.0, 140.0, 0.0, 0.2, 0.3, 1.0},
    {190.0, 155.0, 0.0, 1.0, 1.0, 1.0}, {135.0, 145.0, 0.0, 0.1, 0.1, 0.1},
};
static GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
static int rule = 0, boundary = 0;
static GLUtesselator *tess;

static void vertex(GLdouble *v)
{
    glColor3dv(v + 3);
    glVertex3dv(v);
}

static void combine(GLdouble coords[3], GLdouble *data[4], GLfloat weight[4], GLdouble **out)
{
    GLdouble *v = (GLdouble *) malloc(6 * sizeof(GLdouble));
    v[0] = coords[0];
    v[1] = coords[1];
    v[2] = coords[2];
    for (int i = 3; i < 6; i++)
        v[i] = weight[0] * data[0][i] + weight[1] * data[1][i] + weight[2] * data[2][i] + weight[3] * data[3][i];
    *out = v;
}

static void shape(GLdouble (*points)[6], int count, int split)
{
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
    for (int i = 0; i < count; i++) {
        if (i == split) {
            gluTessEndContour(tess);
            gluTessBeginContour(tess);
        }
        gluTessVertex(tess, points[i], points[i]);
    }
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.37f, 0.29f, 0.0f);     /* off the pixel grid: no line ties between rasterisers */
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[rule]);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, boundary);
    shape(star, 5, -1);
    shape(triangles, 6, 3);
    shape(bow_tie, 4, -1);
    shape(quad, 5, -1);
    glFlush();
}

void init(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
    glShadeModel(GL_SMOOTH);
    tess = gluNewTess();
    gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr) vertex);
    gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr) glBegin);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr) glEnd);
    gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr) combine);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble) w, 0.0, (GLdouble) h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'w')
        rule = (rule + 1) % 5;
    else if (key == 'b')
        boundary = !boundary;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 160);
    glutCreateWindow("tess_winding");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
