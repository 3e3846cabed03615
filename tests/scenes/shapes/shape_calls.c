/* shape_calls.c: the exact GL calls freeglut's shapes and Mesa's GLU quadrics make,
 * for tests/test_shapes.py.
 *
 * This program defines the GL entry points the shapes call (glBegin, glNormal3f,
 * glVertex3f, the vertex-array calls ...), so the dynamic linker binds libglut's and
 * libGLU's calls to these instead of libGL's: nothing is drawn, every call is
 * printed, values as C99 hexadecimal floats (exact).  Array draws are printed as the
 * glBegin/glNormal3f/glVertex3f sequence they stand for.
 *
 * Input (stdin), one call per line:  glutSolidSphere 0.75 7 5
 *                                    glutSolidSierpinskiSponge LEVELS X Y Z SCALE
 *                                    gluSphere NORMALS ORIENTATION STYLE TEXTURE 0.9 10 7
 * (the quadric settings as GLU's numbers).  Output: "CALL i" before call i, then
 * "B mode", "N x y z", "V x y z", "E" lines. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const GLfloat *vertex_array, *normal_array;
static int normals_enabled;

void glBegin(GLenum mode) { printf("B %u\n", mode); }
void glEnd(void) { printf("E\n"); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { printf("N %a %a %a\n", x, y, z); }
void glNormal3fv(const GLfloat *v) { glNormal3f(v[0], v[1], v[2]); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { printf("V %a %a %a\n", x, y, z); }
void glVertex3fv(const GLfloat *v) { glVertex3f(v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { (void) s; (void) t; }
void glTexCoord2fv(const GLfloat *v) { (void) v; }

void glEnableClientState(GLenum array) { if (array == GL_NORMAL_ARRAY) normals_enabled = 1; }
void glDisableClientState(GLenum array) { if (array == GL_NORMAL_ARRAY) normals_enabled = 0; }
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *pointer)
{
    if (size != 3 || type != GL_FLOAT || stride != 0) { fprintf(stderr, "unexpected vertex array\n"); exit(3); }
    vertex_array = pointer;
}
void glNormalPointer(GLenum type, GLsizei stride, const void *pointer)
{
    if (type != GL_FLOAT || stride != 0) { fprintf(stderr, "unexpected normal array\n"); exit(3); }
    normal_array = pointer;
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *pointer)
{
    (void) size; (void) type; (void) stride; (void) pointer;
}

static void array_element(int i)
{
    if (normals_enabled)
        glNormal3fv(normal_array + 3 * i);
    glVertex3fv(vertex_array + 3 * i);
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    glBegin(mode);
    for (int i = first; i < first + count; i++)
        array_element(i);
    glEnd();
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    if (type != GL_UNSIGNED_SHORT) { fprintf(stderr, "unexpected index type\n"); exit(3); }
    glBegin(mode);
    for (int i = 0; i < count; i++)
        array_element(((const GLushort *) indices)[i]);
    glEnd();
}

int main(int argc, char **argv)
{
    char line[512], name[64];
    int call = 0;
    GLUquadric *quadric = gluNewQuadric();
    glutInit(&argc, argv);
    while (fgets(line, sizeof line, stdin)) {
        double a[12] = {0};
        int n = 0, offset = 0, used;
        if (sscanf(line, "%63s%n", name, &offset) != 1)
            continue;
        while (n < 12 && sscanf(line + offset, "%lf%n", &a[n], &used) == 1) {
            offset += used;
            n++;
        }
        printf("CALL %d\n", call++);
        if (strncmp(name, "glu", 3) == 0) {
            gluQuadricNormals(quadric, (GLenum) a[0]);
            gluQuadricOrientation(quadric, (GLenum) a[1]);
            gluQuadricDrawStyle(quadric, (GLenum) a[2]);
            gluQuadricTexture(quadric, (GLboolean) a[3]);
        }
        if (!strcmp(name, "glutSolidSphere")) glutSolidSphere(a[0], (int) a[1], (int) a[2]);
        else if (!strcmp(name, "glutWireSphere")) glutWireSphere(a[0], (int) a[1], (int) a[2]);
        else if (!strcmp(name, "glutSolidCube")) glutSolidCube(a[0]);
        else if (!strcmp(name, "glutWireCube")) glutWireCube(a[0]);
        else if (!strcmp(name, "glutSolidCone")) glutSolidCone(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutWireCone")) glutWireCone(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutSolidCylinder")) glutSolidCylinder(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutWireCylinder")) glutWireCylinder(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutSolidTorus")) glutSolidTorus(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutWireTorus")) glutWireTorus(a[0], a[1], (int) a[2], (int) a[3]);
        else if (!strcmp(name, "glutSolidTeapot")) glutSolidTeapot(a[0]);
        else if (!strcmp(name, "glutWireTeapot")) glutWireTeapot(a[0]);
        else if (!strcmp(name, "glutSolidTetrahedron")) glutSolidTetrahedron();
        else if (!strcmp(name, "glutWireTetrahedron")) glutWireTetrahedron();
        else if (!strcmp(name, "glutSolidOctahedron")) glutSolidOctahedron();
        else if (!strcmp(name, "glutWireOctahedron")) glutWireOctahedron();
        else if (!strcmp(name, "glutSolidDodecahedron")) glutSolidDodecahedron();
        else if (!strcmp(name, "glutWireDodecahedron")) glutWireDodecahedron();
        else if (!strcmp(name, "glutSolidIcosahedron")) glutSolidIcosahedron();
        else if (!strcmp(name, "glutWireIcosahedron")) glutWireIcosahedron();
        else if (!strcmp(name, "glutSolidRhombicDodecahedron")) glutSolidRhombicDodecahedron();
        else if (!strcmp(name, "glutWireRhombicDodecahedron")) glutWireRhombicDodecahedron();
        else if (!strcmp(name, "glutSolidTeacup")) glutSolidTeacup(a[0]);
        else if (!strcmp(name, "glutWireTeacup")) glutWireTeacup(a[0]);
        else if (!strcmp(name, "glutSolidTeaspoon")) glutSolidTeaspoon(a[0]);
        else if (!strcmp(name, "glutWireTeaspoon")) glutWireTeaspoon(a[0]);
        else if (!strcmp(name, "glutSolidSierpinskiSponge")) glutSolidSierpinskiSponge((int) a[0], a + 1, a[4]);
        else if (!strcmp(name, "glutWireSierpinskiSponge")) glutWireSierpinskiSponge((int) a[0], a + 1, a[4]);
        else if (!strcmp(name, "gluSphere")) gluSphere(quadric, a[4], (int) a[5], (int) a[6]);
        else if (!strcmp(name, "gluCylinder")) gluCylinder(quadric, a[4], a[5], a[6], (int) a[7], (int) a[8]);
        else if (!strcmp(name, "gluDisk")) gluDisk(quadric, a[4], a[5], (int) a[6], (int) a[7]);
        else if (!strcmp(name, "gluPartialDisk"))
            gluPartialDisk(quadric, a[4], a[5], (int) a[6], (int) a[7], a[8], a[9]);
        else { fprintf(stderr, "unknown call %s\n", name); return 2; }
    }
    return 0;
}
