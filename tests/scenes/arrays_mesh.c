/* arrays_mesh.c: lit meshes drawn from vertex arrays: a torus from an
 * interleaved array of structs with glDrawElements, and a wavy tile whose
 * colours drive the material, from a flat float array, drawn directly and from
 * a display list.
 *
 * Covers: glInterleavedArrays with GL_N3F_V3F (an array of structs, stride 0)
 * and GL_C4F_N3F_V3F (a plain float array with a spare float per vertex, stride
 * 44 bytes), glDrawElements with GL_UNSIGNED_SHORT triangles and GL_UNSIGNED_INT
 * quads (which llvmpipe splits along another diagonal than glBegin's quads),
 * the same draw compiled into a display list (the arrays read at compile time),
 * glColorMaterial(GL_AMBIENT_AND_DIFFUSE) fed by the colour array,
 * glDisableClientState afterwards, smooth shading (key 'f' switches to flat),
 * the torus turned by key 's' (40 degrees a press), two lights, GL_NORMALIZE.
 * C: an array of structs holding arrays, nested loops filling the vertices with
 * sinf/cosf, index arithmetic modulo the ring sizes, a pointer walking the float
 * array (p += 11). */
#include <GL/glut.h>
#include <math.h>

#define RINGS 18
#define SIDES 10
#define TILE 9

typedef struct {
    GLfloat normal[3];
    GLfloat position[3];
} NormalVertex;

static NormalVertex torus[RINGS * SIDES];
static GLushort torus_indices[RINGS * SIDES * 6];
static GLfloat tile[TILE * TILE * 11];     /* r g b a, nx ny nz, x y z, spare */
static GLuint tile_indices[(TILE - 1) * (TILE - 1) * 4];
static GLenum shading = GL_SMOOTH;
static int spin = 20;
static GLuint tile_list;

static void make_torus(void)
{
    const float pi = 3.14159265f;
    int n = 0;
    for (int i = 0; i < RINGS; i++) {
        float u = 2.0f * pi * (float) i / RINGS;
        for (int j = 0; j < SIDES; j++) {
            float v = 2.0f * pi * (float) j / SIDES;
            NormalVertex *vertex = &torus[i * SIDES + j];
            vertex->normal[0] = cosf(v) * cosf(u);
            vertex->normal[1] = cosf(v) * sinf(u);
            vertex->normal[2] = sinf(v);
            vertex->position[0] = (0.55f + 0.22f * cosf(v)) * cosf(u);
            vertex->position[1] = (0.55f + 0.22f * cosf(v)) * sinf(u);
            vertex->position[2] = 0.22f * sinf(v);
            int a = i * SIDES + j, b = ((i + 1) % RINGS) * SIDES + j;
            int c = ((i + 1) % RINGS) * SIDES + (j + 1) % SIDES, d = i * SIDES + (j + 1) % SIDES;
            torus_indices[n++] = (GLushort) a;
            torus_indices[n++] = (GLushort) b;
            torus_indices[n++] = (GLushort) c;
            torus_indices[n++] = (GLushort) a;
            torus_indices[n++] = (GLushort) c;
            torus_indices[n++] = (GLushort) d;
        }
    }
}

static void make_tile(void)
{
    GLfloat *p = tile;
    int n = 0;
    for (int i = 0; i < TILE; i++) {
        for (int j = 0; j < TILE; j++) {
            float x = -0.5f + (float) j / (TILE - 1), y = -0.5f + (float) i / (TILE - 1);
            float z = 0.08f * sinf(6.0f * x) * cosf(5.0f * y);
            p[0] = 0.5f + 0.5f * x;
            p[1] = 0.4f + 0.5f * y;
            p[2] = 0.9f - 0.4f * (x + 0.5f);
            p[3] = 1.0f;
            p[4] = -0.48f * cosf(6.0f * x) * cosf(5.0f * y);
            p[5] = 0.4f * sinf(6.0f * x) * sinf(5.0f * y);
            p[6] = 1.0f;
            p[7] = x;
            p[8] = y;
            p[9] = z;
            p[10] = -1.0f;
            p += 11;
        }
    }
    for (int i = 0; i < TILE - 1; i++) {
        for (int j = 0; j < TILE - 1; j++) {
            tile_indices[n++] = (GLuint) (i * TILE + j);
            tile_indices[n++] = (GLuint) (i * TILE + j + 1);
            tile_indices[n++] = (GLuint) ((i + 1) * TILE + j + 1);
            tile_indices[n++] = (GLuint) ((i + 1) * TILE + j);
        }
    }
}

void display(void)
{
    GLfloat gold[] = {0.75f, 0.6f, 0.25f, 1.0f}, white[] = {0.9f, 0.9f, 0.9f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glPushMatrix();
    glTranslatef(0.0017f, 0.0011f, 0.0f);   /* no facet edge exactly through a pixel centre */
    glPushMatrix();
    glTranslatef(-0.45f, 0.1f, 0.0f);
    glRotatef((GLfloat) spin, 1.0f, 0.4f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glInterleavedArrays(GL_N3F_V3F, 0, torus);
    glDrawElements(GL_TRIANGLES, RINGS * SIDES * 6, GL_UNSIGNED_SHORT, torus_indices);
    glPopMatrix();

    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(0.8f, 0.38f, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.75f, 0.75f, 0.75f);
    glInterleavedArrays(GL_C4F_N3F_V3F, 11 * sizeof(GLfloat), tile);
    glDrawElements(GL_QUADS, (TILE - 1) * (TILE - 1) * 4, GL_UNSIGNED_INT, tile_indices);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.8f, -0.45f, 0.0f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.75f, 0.75f, 0.75f);
    glCallList(tile_list);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();
    glutSwapBuffers();
}

void init(void)
{
    GLfloat light0[] = {1.0f, 1.5f, 2.0f, 0.0f};
    GLfloat light1[] = {-1.5f, -0.5f, 1.0f, 1.0f};
    GLfloat blue[] = {0.3f, 0.4f, 0.8f, 1.0f};
    glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, light0);
    glLightfv(GL_LIGHT1, GL_POSITION, light1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    make_torus();
    make_tile();
    tile_list = glGenLists(1);
    glNewList(tile_list, GL_COMPILE);
    glInterleavedArrays(GL_C4F_N3F_V3F, 11 * sizeof(GLfloat), tile);     /* executed, not compiled */
    glDrawElements(GL_QUADS, (TILE - 1) * (TILE - 1) * 4, GL_UNSIGNED_INT, tile_indices);
    glEndList();
    for (int i = 0; i < TILE * TILE; i++)
        tile[11 * i + 9] = 0.0f;            /* flattened after compiling: the list keeps the waves */
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 'f':
        shading = shading == GL_SMOOTH ? GL_FLAT : GL_SMOOTH;
        glutPostRedisplay();
        break;
    case 's':
        spin = (spin + 40) % 360;
        glutPostRedisplay();
        break;
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutCreateWindow("arrays_mesh");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
