/* Replays GL calls read from stdin against Mesa and reports what Mesa computed.
 *
 * One command per line: a GL entry point and its arguments (numbers in any form
 * strtod reads; hex floats pass float32 values exactly), or a control word:
 *   FEEDBACK        enter GL_FEEDBACK mode with GL_3D_COLOR
 *   END_FEEDBACK    leave it and print the buffer between FEEDBACK_BEGIN and
 *                   FEEDBACK_END lines, in feedback_text.h's format
 *   RASTER x y z    glRasterPos3f, then print "R valid r g b a sr sg sb sa": the lit
 *                   primary and secondary colours of the raster position
 *   ERROR           print "E <glGetError()>"
 *   RESET           restore every GL default (attributes, matrix stacks, errors)
 *   SYNC            print "OK" and flush: the end of one batch
 * Values are printed with %a, so Python reads back exactly what Mesa produced. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "feedback_text.h"

#define MAX_ARGS 32

static GLfloat *feedback;
static GLint feedback_size = 1 << 22;
static int line_number;

static void fail(const char *what, const char *name) {
    fprintf(stderr, "replay: line %d: %s: %s\n", line_number, what, name);
    exit(3);
}

static void dump_feedback(void) {
    GLint count = glRenderMode(GL_RENDER);
    if (count < 0) fail("feedback buffer overflow", "END_FEEDBACK");
    printf("FEEDBACK_BEGIN\n");
    const char *problem = print_feedback(stdout, feedback, count);
    if (problem) fail(problem, "END_FEEDBACK");
    printf("FEEDBACK_END\n");
}

/* Mesa keeps a matrix's kind (translation, rotation, uniform or general scale) in
 * flags that glLoadIdentity does not clear, and picks the inverse it derives for
 * normals by them: after a glScalef with unequal factors, later uniformly scaled
 * matrices are inverted by the general formula and round differently. Loading the
 * identity as a plain matrix and validating it (the raster position does) leaves
 * the flags as a new context has them, so each case is lit as if drawn first. */
static void reset_matrices(void) {
    static const GLenum modes[] = {GL_TEXTURE, GL_PROJECTION, GL_MODELVIEW};
    static const GLenum depths[] = {GL_TEXTURE_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH,
                                    GL_MODELVIEW_STACK_DEPTH};
    static const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (int m = 0; m < 3; m++) {
        GLint depth;
        glMatrixMode(modes[m]);
        glGetIntegerv(depths[m], &depth);
        while (depth-- > 1) glPopMatrix();
        glLoadMatrixf(identity);
    }
    glRasterPos3f(0.0f, 0.0f, 0.0f);
}

static void reset_state(void) {
    reset_matrices();
    glPopAttrib();  /* also restores the raster position and matrix mode just used */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    while (glGetError() != GL_NO_ERROR) {}
}

static int dispatch(const char *name, const double *a, int n) {
    GLfloat f[MAX_ARGS];
    for (int i = 0; i < n; i++) f[i] = (GLfloat)a[i];
#define IS(s) (strcmp(name, s) == 0)
    if (IS("glEnable")) glEnable((GLenum)a[0]);
    else if (IS("glDisable")) glDisable((GLenum)a[0]);
    else if (IS("glLightfv")) glLightfv((GLenum)a[0], (GLenum)a[1], f + 2);
    else if (IS("glLightf")) glLightf((GLenum)a[0], (GLenum)a[1], f[2]);
    else if (IS("glMaterialfv")) glMaterialfv((GLenum)a[0], (GLenum)a[1], f + 2);
    else if (IS("glMaterialf")) glMaterialf((GLenum)a[0], (GLenum)a[1], f[2]);
    else if (IS("glLightModelfv")) glLightModelfv((GLenum)a[0], f + 1);
    else if (IS("glLightModelf")) glLightModelf((GLenum)a[0], f[1]);
    else if (IS("glLightModeli")) glLightModeli((GLenum)a[0], (GLint)a[1]);
    else if (IS("glColorMaterial")) glColorMaterial((GLenum)a[0], (GLenum)a[1]);
    else if (IS("glShadeModel")) glShadeModel((GLenum)a[0]);
    else if (IS("glFrontFace")) glFrontFace((GLenum)a[0]);
    else if (IS("glCullFace")) glCullFace((GLenum)a[0]);
    else if (IS("glMatrixMode")) glMatrixMode((GLenum)a[0]);
    else if (IS("glLoadIdentity")) glLoadIdentity();
    else if (IS("glLoadMatrixf")) glLoadMatrixf(f);
    else if (IS("glMultMatrixf")) glMultMatrixf(f);
    else if (IS("glPushMatrix")) glPushMatrix();
    else if (IS("glPopMatrix")) glPopMatrix();
    else if (IS("glTranslatef")) glTranslatef(f[0], f[1], f[2]);
    else if (IS("glRotatef")) glRotatef(f[0], f[1], f[2], f[3]);
    else if (IS("glScalef")) glScalef(f[0], f[1], f[2]);
    else if (IS("glOrtho")) glOrtho(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (IS("glFrustum")) glFrustum(a[0], a[1], a[2], a[3], a[4], a[5]);
    else if (IS("glBegin")) glBegin((GLenum)a[0]);
    else if (IS("glEnd")) glEnd();
    else if (IS("glNormal3f")) glNormal3f(f[0], f[1], f[2]);
    else if (IS("glColor4f")) glColor4f(f[0], f[1], f[2], f[3]);
    else if (IS("glVertex3f")) glVertex3f(f[0], f[1], f[2]);
    else if (IS("glVertex4f")) glVertex4f(f[0], f[1], f[2], f[3]);
    else if (IS("glLighti")) glLighti((GLenum)a[0], (GLenum)a[1], (GLint)a[2]);
    else if (IS("glLightiv")) glLightiv((GLenum)a[0], (GLenum)a[1], (const GLint[]){(GLint)a[2], (GLint)a[3], (GLint)a[4], (GLint)a[5]});
    else if (IS("glMateriali")) glMateriali((GLenum)a[0], (GLenum)a[1], (GLint)a[2]);
    else if (IS("glMaterialiv")) glMaterialiv((GLenum)a[0], (GLenum)a[1], (const GLint[]){(GLint)a[2], (GLint)a[3], (GLint)a[4], (GLint)a[5]});
    else if (IS("glLightModeliv")) glLightModeliv((GLenum)a[0], (const GLint[]){(GLint)a[1], (GLint)a[2], (GLint)a[3], (GLint)a[4]});
    else if (IS("glColor3f")) glColor3f(f[0], f[1], f[2]);
    else if (IS("glNormal3d")) glNormal3d(a[0], a[1], a[2]);
    else return 0;
#undef IS
    return 1;
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("legacygl-replay");
    feedback = malloc(sizeof(GLfloat) * (size_t)feedback_size);
    glDisable(GL_DITHER);
    glPushAttrib(GL_ALL_ATTRIB_BITS);

    char line[8192];
    while (fgets(line, sizeof line, stdin)) {
        line_number++;
        char *cursor = line, *end;
        char *name = strtok_r(cursor, " \t\r\n", &end);
        if (!name) continue;
        double args[MAX_ARGS];
        int count = 0;
        for (char *token; (token = strtok_r(NULL, " \t\r\n", &end));) {
            if (count == MAX_ARGS) fail("too many arguments", name);
            args[count++] = strtod(token, NULL);
        }
        if (!strcmp(name, "FEEDBACK")) {
            glFeedbackBuffer(feedback_size, GL_3D_COLOR, feedback);
            glRenderMode(GL_FEEDBACK);
        } else if (!strcmp(name, "END_FEEDBACK")) {
            dump_feedback();
        } else if (!strcmp(name, "RASTER")) {
            GLfloat valid, color[4], secondary[4];
            glRasterPos3f((GLfloat)args[0], (GLfloat)args[1], (GLfloat)args[2]);
            glGetFloatv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
            glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
            glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, secondary);
            printf("R %a %a %a %a %a %a %a %a %a\n", valid, color[0], color[1], color[2], color[3],
                   secondary[0], secondary[1], secondary[2], secondary[3]);
        } else if (!strcmp(name, "ERROR")) {
            printf("E %u\n", glGetError());
        } else if (!strcmp(name, "RESET")) {
            reset_state();
        } else if (!strcmp(name, "SYNC")) {
            printf("OK\n");
            fflush(stdout);
        } else if (!dispatch(name, args, count)) {
            fail("unknown command", name);
        }
    }
    return 0;
}
