/* Prints the callback stream of the machine's GLU tessellator (libGLU) for polygons read
 * from stdin, one case after another:
 *   rule boundary_only edge_flags nx ny nz contour_count
 *   then per contour: vertex_count, then x y z per vertex
 * Vertex data are the vertices' numbers (in input order, from 0) + 1, so NULL prints -1;
 * the combine callback gives the new vertex the next number. Output, per case:
 *   begin MODE / vertex ID / flag F / end / error CODE /
 *   combine X Y Z D0 D1 D2 D3 W0 W1 W2 W3 -> ID        then "done". */
#include <GL/glu.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static long next_id;

static long id_of(void *data) { return (long)(intptr_t)data - 1; }

static void GLAPIENTRY on_begin(GLenum mode) { printf("begin %d\n", (int)mode); }
static void GLAPIENTRY on_vertex(void *data) { printf("vertex %ld\n", id_of(data)); }
static void GLAPIENTRY on_flag(GLboolean flag) { printf("flag %d\n", (int)flag); }
static void GLAPIENTRY on_end(void) { printf("end\n"); }
static void GLAPIENTRY on_error(GLenum code) { printf("error %d\n", (int)code); }
static void GLAPIENTRY on_combine(GLdouble coords[3], void *data[4], GLfloat weights[4], void **out)
{
    printf("combine %.17g %.17g %.17g %ld %ld %ld %ld %.9g %.9g %.9g %.9g -> %ld\n", coords[0], coords[1],
           coords[2], id_of(data[0]), id_of(data[1]), id_of(data[2]), id_of(data[3]), weights[0], weights[1],
           weights[2], weights[3], next_id);
    *out = (void *)(intptr_t)(next_id + 1);
    ++next_id;
}

int main(void)
{
    int rule, boundary, flags, contours;
    double nx, ny, nz;
    while (scanf("%d %d %d %lf %lf %lf %d", &rule, &boundary, &flags, &nx, &ny, &nz, &contours) == 7) {
        GLUtesselator *tess = gluNewTess();
        gluTessCallback(tess, GLU_TESS_BEGIN, (void (GLAPIENTRY *)(void))on_begin);
        gluTessCallback(tess, GLU_TESS_VERTEX, (void (GLAPIENTRY *)(void))on_vertex);
        gluTessCallback(tess, GLU_TESS_END, (void (GLAPIENTRY *)(void))on_end);
        gluTessCallback(tess, GLU_TESS_ERROR, (void (GLAPIENTRY *)(void))on_error);
        gluTessCallback(tess, GLU_TESS_COMBINE, (void (GLAPIENTRY *)(void))on_combine);
        if (flags)
            gluTessCallback(tess, GLU_TESS_EDGE_FLAG, (void (GLAPIENTRY *)(void))on_flag);
        gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule);
        gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, boundary);
        gluTessNormal(tess, nx, ny, nz);
        int total = 0, count;
        double (*points)[3] = malloc(sizeof(double[3]) * 100000);
        gluTessBeginPolygon(tess, NULL);
        for (int c = 0; c < contours; ++c) {
            if (scanf("%d", &count) != 1)
                return 1;
            gluTessBeginContour(tess);
            for (int k = 0; k < count; ++k, ++total) {
                if (scanf("%lf %lf %lf", &points[total][0], &points[total][1], &points[total][2]) != 3)
                    return 1;
                gluTessVertex(tess, points[total], (void *)(intptr_t)(total + 1));
            }
            gluTessEndContour(tess);
        }
        next_id = total;
        gluTessEndPolygon(tess);
        gluDeleteTess(tess);
        free(points);
        printf("done\n");
        fflush(stdout);
    }
    return 0;
}
