/* tess_polygons.c: lit polygons from the GLU tessellator, in the spirit of
 * the Red Book's tess.c and tesswind.c (with contours that neither cross nor
 * touch): a rectangle with a triangular hole, a concave outline, nested
 * squares under a winding rule, and the same squares as boundary loops.
 *
 * Covers: gluNewTess, gluTessCallback with GL entry points as callbacks
 * (glBegin, glVertex3dv, glEnd), with callbacks of the script's own
 * (GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA with a struct per vertex,
 * GLU_TESS_EDGE_FLAG, GLU_TESS_ERROR), gluTessBeginPolygon with polygon
 * data, gluTessBeginContour/gluTessVertex/gluTessEndContour/
 * gluTessEndPolygon, the old gluBeginPolygon/gluNextContour/gluEndPolygon,
 * gluTessProperty(GLU_TESS_WINDING_RULE) (key 'w' steps through ODD, NONZERO,
 * POSITIVE, NEGATIVE and ABS_GEQ_TWO) and GLU_TESS_BOUNDARY_ONLY (key 'b'
 * draws the nested squares' boundaries only), gluTessNormal (one polygon
 * tessellated against -z, so its triangles face away and show the back
 * material under two-sided lighting; a concave one listed clockwise with no
 * normal given, whose triangles turn clockwise as well), contours that share
 * vertices and a side and whose vertices lie on others' sides (joined without
 * a combine callback), gluGetTessProperty, tessellation
 * compiled into a display list, gluDeleteTess.
 * C: a function pointer cast to _GLUfuncptr, a struct array walked by index,
 * nested loops building squares, the inner one clockwise. */
#include <GL/glut.h>
#include <stdio.h>

typedef struct {
    GLdouble xyz[3];
    int id;
} TessVertex;

static GLdouble rect[4][3] = {{-2.6, 0.3, 0.0}, {-0.8, 0.3, 0.0}, {-0.8, 1.7, 0.0}, {-2.6, 1.7, 0.0}};
static GLdouble hole[3][3] = {{-2.2, 0.5, 0.0}, {-1.7, 1.4, 0.0}, {-1.2, 0.5, 0.0}};
static TessVertex arrow[7] = {
    {{-0.4, 0.9, 0.0}, 0}, {{0.4, 0.3, 0.0}, 1}, {{0.4, 0.7, 0.0}, 2}, {{1.3, 0.7, 0.0}, 3},
    {{1.3, 1.1, 0.0}, 4}, {{0.4, 1.1, 0.0}, 5}, {{0.4, 1.5, 0.0}, 6},
};
static GLdouble squares[3][4][3];
static GLdouble flipped[4][3] = {{1.6, 0.3, 0.0}, {2.6, 0.3, 0.0}, {2.6, 1.6, 0.0}, {1.6, 1.6, 0.0}};
static GLdouble clockwise[5][3] = {{1.4, -0.3, 0.0}, {2.6, -0.4, 0.0}, {2.2, -1.0, 0.0}, {2.6, -1.6, 0.0},
                                   {1.5, -1.4, 0.0}};
static GLdouble shared[11][3] = {          /* two squares sharing a side, a triangle on their tops */
    {-2.6, -1.5, 0.0}, {-1.8, -1.5, 0.0}, {-1.8, -0.7, 0.0}, {-2.6, -0.7, 0.0},
    {-1.8, -1.5, 0.0}, {-1.0, -1.5, 0.0}, {-1.0, -0.7, 0.0}, {-1.8, -0.7, 0.0},
    {-2.2, -0.7, 0.0}, {-1.4, -0.7, 0.0}, {-1.8, -0.2, 0.0},
};
static GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
static int rule = 0, boundary = 0, vertices_seen = 0;
static GLuint rect_list;
static GLUtesselator *tess;

static void begin_data(GLenum type, void *polygon)
{
    glBegin(type);
    (void) polygon;
}

static void vertex_data(void *vertex, void *polygon)
{
    TessVertex *v = (TessVertex *) vertex;
    vertices_seen += v->id >= 0;
    glVertex3dv(v->xyz);
    (void) polygon;
}

static void edge_flag(GLboolean flag)
{
    glEdgeFlag(flag);
}

static void error(GLenum code)
{
    printf("tessellation error %d\n", (int) code);
}

static void make_squares(void)
{
    for (int k = 0; k < 3; k++) {
        double r = 0.85 - 0.25 * k;
        double corners[4][2] = {{-r, -r}, {r, -r}, {r, r}, {-r, r}};
        for (int c = 0; c < 4; c++) {
            int from = k == 2 ? 3 - c : c;     /* the inner square runs clockwise */
            squares[k][c][0] = corners[from][0];
            squares[k][c][1] = corners[from][1] - 0.9;
            squares[k][c][2] = 0.0;
        }
    }
}

static void draw_squares(void)
{
    GLdouble property;
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[rule]);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, boundary ? GL_TRUE : GL_FALSE);
    gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &property);
    gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr) glBegin);
    gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr) glVertex3dv);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr) glEnd);
    gluTessBeginPolygon(tess, NULL);
    for (int k = 0; k < 3; k++) {
        gluTessBeginContour(tess);
        for (int c = 0; c < 4; c++)
            gluTessVertex(tess, squares[k][c], squares[k][c]);
        gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    (void) property;
}

void display(void)
{
    GLfloat light[] = {0.5f, 1.0f, 2.0f, 0.0f};
    GLfloat green[] = {0.3f, 0.8f, 0.4f, 1.0f};
    GLfloat blue[] = {0.3f, 0.5f, 0.9f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);

    glCallList(rect_list);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr) begin_data);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr) vertex_data);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr) glEnd);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG, (_GLUfuncptr) edge_flag);
    gluTessBeginPolygon(tess, arrow);
    gluTessBeginContour(tess);
    for (int i = 0; i < 7; i++)
        gluTessVertex(tess, arrow[i].xyz, &arrow[i]);
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, NULL);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, NULL);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG, NULL);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    if (boundary)
        glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.9f, 0.3f);
    draw_squares();
    glEnable(GL_LIGHTING);

    gluTessNormal(tess, 0.0, 0.0, -1.0);
    gluBeginPolygon(tess);
    for (int c = 0; c < 4; c++)
        gluTessVertex(tess, flipped[c], flipped[c]);
    gluEndPolygon(tess);
    gluTessNormal(tess, 0.0, 0.0, 0.0);

    /* contours sharing vertices and a side, and vertices on others' sides: joined as GLU joins them */
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[rule]);
    gluTessBeginPolygon(tess, NULL);
    for (int c = 0; c < 11; c++) {
        if (c == 0 || c == 4 || c == 8) {
            if (c)
                gluTessEndContour(tess);
            gluTessBeginContour(tess);
        }
        gluTessVertex(tess, shared[c], shared[c]);
    }
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);

    /* listed clockwise, no normal given: GLU orients the plane by the contour, so the
     * triangles turn clockwise too (and show the back material) */
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
    for (int c = 0; c < 5; c++)
        gluTessVertex(tess, clockwise[c], clockwise[c]);
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    glFlush();
}

void init(void)
{
    GLfloat red[] = {0.9f, 0.3f, 0.2f, 1.0f};
    GLfloat back[] = {0.8f, 0.8f, 0.2f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    make_squares();
    tess = gluNewTess();
    gluTessCallback(tess, GLU_TESS_ERROR, (_GLUfuncptr) error);
    gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr) glBegin);
    gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr) glVertex3dv);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr) glEnd);
    rect_list = glGenLists(1);
    glNewList(rect_list, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
    for (int i = 0; i < 4; i++)
        gluTessVertex(tess, rect[i], rect[i]);
    gluTessEndContour(tess);
    gluTessBeginContour(tess);
    for (int i = 0; i < 3; i++)
        gluTessVertex(tess, hole[i], hole[i]);
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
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
        rule = (rule + 1) % 5;
    else if (key == 'b')
        boundary = !boundary;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 160);
    glutCreateWindow("tess_polygons");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    gluDeleteTess(tess);
    return 0;
}
