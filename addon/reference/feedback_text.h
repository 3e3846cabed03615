/* GL feedback (GL_3D_COLOR, RGBA) as text, shared by the one-frame runtime and the
 * replay program so both speak the format that feedback_text.py reads: one line per
 * token (POLYGON n, POINT, LINE, LINE_RESET, BITMAP, DRAW_PIXEL, COPY_PIXEL,
 * PASS_THROUGH v), each followed by one line per vertex, "x y z r g b a" in %a
 * (hexadecimal floats, exact). */
#ifndef LEGACYGL_FEEDBACK_TEXT_H
#define LEGACYGL_FEEDBACK_TEXT_H

#include <GL/gl.h>
#include <stdio.h>

/* Values per vertex under GL_3D_COLOR in RGBA mode: x y z r g b a. */
enum { FEEDBACK_VERTEX_VALUES = 7 };

/* The tokens followed by a fixed number of vertices. */
static const struct {
    int token;
    const char *name;
    int vertices;
} FEEDBACK_FIXED_TOKENS[] = {
    {GL_POINT_TOKEN, "POINT", 1},           {GL_LINE_TOKEN, "LINE", 2},
    {GL_LINE_RESET_TOKEN, "LINE_RESET", 2}, {GL_BITMAP_TOKEN, "BITMAP", 1},
    {GL_DRAW_PIXEL_TOKEN, "DRAW_PIXEL", 1}, {GL_COPY_PIXEL_TOKEN, "COPY_PIXEL", 1},
};

static void print_feedback_vertices(FILE *out, const GLfloat *values, int vertices)
{
    for (int v = 0; v < vertices; v++, values += FEEDBACK_VERTEX_VALUES)
        fprintf(out, "%a %a %a %a %a %a %a\n", values[0], values[1], values[2],
                values[3], values[4], values[5], values[6]);
}

/* Writes ``count`` values of a feedback buffer; returns NULL, or what was wrong with it. */
static const char *print_feedback(FILE *out, const GLfloat *buffer, GLint count)
{
    GLint i = 0;
    while (i < count) {
        int token = (int) buffer[i++], vertices;
        if (token == GL_PASS_THROUGH_TOKEN || token == GL_POLYGON_TOKEN) {
            if (i >= count)
                return "feedback buffer ends inside a token";
            if (token == GL_PASS_THROUGH_TOKEN) {
                fprintf(out, "PASS_THROUGH %a\n", buffer[i++]);
                continue;
            }
            vertices = (int) buffer[i++];
            fprintf(out, "POLYGON %d\n", vertices);
        } else {
            size_t t, known = sizeof FEEDBACK_FIXED_TOKENS / sizeof FEEDBACK_FIXED_TOKENS[0];
            for (t = 0; t < known && FEEDBACK_FIXED_TOKENS[t].token != token; t++)
                ;
            if (t == known)
                return "unknown feedback token";
            vertices = FEEDBACK_FIXED_TOKENS[t].vertices;
            fprintf(out, "%s\n", FEEDBACK_FIXED_TOKENS[t].name);
        }
        if (i + vertices * FEEDBACK_VERTEX_VALUES > count)
            return "feedback buffer ends inside a primitive";
        print_feedback_vertices(out, buffer + i, vertices);
        i += vertices * FEEDBACK_VERTEX_VALUES;
    }
    return NULL;
}

#endif
