/* tess_colours.c: tessellated polygons whose colour varies across them, so
 * that GLU 9's own triangulation shows: the Red Book's tess.c self-crossing
 * star with a colour per vertex (combine mixes the colours with GLU's
 * weights), tess.c's rectangle with a triangular hole, a colour per vertex,
 * drawn flat (each triangle takes its last vertex's colour, in GLU's vertex
 * order), and a concave, lit outline whose normals lean at every vertex,
 * lit by a positional light (smooth).
 *
 * Covers: the GLU tessellator off its quick path with vertices of different
 * colours and normals, GL_TRIANGLE_FAN / GL_TRIANGLE_STRIP / GL_TRIANGLES as
 * GLU groups them, GLU_TESS_COMBINE, GLU_TESS_VERTEX_DATA with polygon data,
 * GL_FLAT and GL_SMOOTH, a positional light on tessellated triangles. Key 'w'
 * steps the star's winding rule (POSITIVE, ODD, NONZERO, ABS_GEQ_TWO); 'f'
 * draws the rectangle smooth instead; 'e' adds an edge-flag callback (GLU then
 * sends lone triangles with edge flags).
 * C: structs of vertex data, malloc in a callback, NULL data tested. */
#include <GL/glut.h>
#include <stdlib.h>

typedef struct {
    GLdouble xyz[3];
    GLdouble rgb[3];
    GLdouble normal[3];
} Corner;

static Corner star[5] = {
    {{25.0, 12.0, 0.0}, {1.0, 0.0, 1.0}, {0.0, 0.0, 1.0}}, {{62.0, 88.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 0.0, 1.0}},
    {{100.0, 12.0, 0.0}, {0.0, 1.0, 1.0}, {0.0, 0.0, 1.0}}, {{25.0, 62.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}},
    {{100.0, 62.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}},
};
static Corner rect[4] = {
    {{120.0, 10.0, 0.0}, {0.9, 0.2, 0.1}, {0.0, 0.0, 1.0}}, {{225.0, 10.0, 0.0}, {0.1, 0.8, 0.3}, {0.0, 0.0, 1.0}},
    {{225.0, 90.0, 0.0}, {0.2, 0.3, 1.0}, {0.0, 0.0, 1.0}}, {{120.0, 90.0, 0.0}, {1.0, 1.0, 0.4}, {0.0, 0.0, 1.0}},
};
static Corner hole[3] = {
    {{140.0, 25.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}, {{172.0, 75.0, 0.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 1.0}},
    {{205.0, 25.0, 0.0}, {0.5, 0.0, 0.8}, {0.0, 0.0, 1.0}},
};
static Corner comb[8] = {                 /* a concave outline, normals leaning outwards */
    {{20.0, 100.0, 0.0}, {1.0, 1.0, 1.0}, {-0.5, -0.5, 0.7}}, {{220.0, 100.0, 0.0}, {1.0, 1.0, 1.0}, {0.5, -0.5, 0.7}},
    {{220.0, 150.0, 0.0}, {1.0, 1.0, 1.0}, {0.5, 0.5, 0.7}}, {{170.0, 115.0, 0.0}, {1.0, 1.0, 1.0}, {0.0, 0.2, 1.0}},
    {{130.0, 150.0, 0.0}, {1.0, 1.0, 1.0}, {0.0, 0.6, 0.8}}, {{90.0, 112.0, 0.0}, {1.0, 1.0, 1.0}, {0.1, 0.1, 1.0}},
    {{55.0, 150.0, 0.0}, {1.0, 1.0, 1.0}, {-0.3, 0.6, 0.7}}, {{20.0, 150.0, 0.0}, {1.0, 1.0, 1.0}, {-0.5, 0.5, 0.7}},
};
static GLenum rules[] = {GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                         GLU_TESS_WINDING_ABS_GEQ_TWO};
static int rule = 0, smooth_rect = 0, flags = 0;
static GLUtesselator *tess;

static void coloured_vertex(Corner *c, void *polygon)
{
    glColor3dv(c->rgb);
    glVertex3dv(c->xyz);
    (void) polygon;
}

static void lit_vertex(Corner *c, void *polygon)
{
    glNormal3dv(c->normal);
    glVertex3dv(c->xyz);
    (void) polygon;
}

static void edge_flag(GLboolean flag)
{
    glEdgeFlag(flag);
}

static void combine(GLdouble coords[3], Corner *data[4], GLfloat weight[4], Corner **out, void *polygon)
{
    Corner *c = (Corner *) malloc(sizeof(Corner));
    for (int i = 0; i < 3; i++) {
        c->xyz[i] = coords[i];
        c->rgb[i] = 0.0;
        c->normal[i] = 0.0;
        for (int k = 0; k < 4; k++) {
            if (data[k] != NULL) {
                c->rgb[i] += weight[k] * data[k]->rgb[i];
                c->normal[i] += weight[k] * data[k]->normal[i];
            }
        }
    }
    *out = c;
    (void) polygon;
}

static void contour(Corner *corners, int count)
{
    gluTessBeginContour(tess);
    for (int i = 0; i < count; i++)
        gluTessVertex(tess, corners[i].xyz, &corners[i]);
    gluTessEndContour(tess);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.37f, 0.29f, 0.0f);     /* off the pixel grid: no edge ties between rasterisers */
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG, flags ? (_GLUfuncptr) edge_flag : NULL);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr) coloured_vertex);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[rule]);
    gluTessBeginPolygon(tess, star);
    contour(star, 5);
    gluTessEndPolygon(tess);

    glShadeModel(smooth_rect ? GL_SMOOTH : GL_FLAT);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessBeginPolygon(tess, rect);
    contour(rect, 4);
    contour(hole, 3);
    gluTessEndPolygon(tess);

    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr) lit_vertex);
    gluTessBeginPolygon(tess, comb);
    contour(comb, 8);
    gluTessEndPolygon(tess);
    glFlush();
}

void init(void)
{
    GLfloat position[] = {150.0f, 125.0f, 40.0f, 1.0f};
    GLfloat diffuse[] = {0.9f, 0.7f, 0.3f, 1.0f};
    glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHT0);
    tess = gluNewTess();
    gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr) glBegin);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr) glEnd);
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr) combine);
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
        rule = (rule + 1) % 4;
    else if (key == 'f')
        smooth_rect = !smooth_rect;
    else if (key == 'e')
        flags = !flags;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 160);
    glutCreateWindow("tess_colours");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
