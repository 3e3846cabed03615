/* phong.h: turns a GLUT program's fixed-function lighting into the per-fragment
 * ("Phong") reference: the same GL 1.x equation, evaluated per fragment by a
 * GLSL 1.20 program that reads the fixed-function state.
 *
 * A scene is compiled with `-include oneframe.h -include phong.h
 * -DGL_GLEXT_PROTOTYPES` and linked with oneframe.c and phong.c.  The macros
 * below route glutCreateWindow (to install the program in the new context)
 * and the calls that set state GLSL's built-ins do not expose (which lights
 * are on, GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, colour material, the
 * light model's local viewer, two-side and colour control, GL_FOG and the fog
 * mode, glPopAttrib, which may restore them) to wrappers in
 * phong.c, which call GL and keep the program's uniforms up to date.
 *
 * Known limits: those calls compiled into a display list, and
 * glPushAttrib/glPopAttrib of them, are not seen by the program; a material
 * changed between glBegin and glEnd reaches the program as GL's current
 * material does (per draw, not per vertex).
 */
#ifndef LEGACYGL_PHONG_H
#define LEGACYGL_PHONG_H

#include <GL/glut.h>

int phong_glutCreateWindow(const char *title);
void phong_glEnable(GLenum cap);
void phong_glDisable(GLenum cap);
void phong_glLightModeli(GLenum pname, GLint param);
void phong_glLightModelf(GLenum pname, GLfloat param);
void phong_glLightModeliv(GLenum pname, const GLint *params);
void phong_glLightModelfv(GLenum pname, const GLfloat *params);
void phong_glColorMaterial(GLenum face, GLenum mode);
void phong_glFogi(GLenum pname, GLint param);
void phong_glFogf(GLenum pname, GLfloat param);
void phong_glFogiv(GLenum pname, const GLint *params);
void phong_glFogfv(GLenum pname, const GLfloat *params);
void phong_glPopAttrib(void);

#define glutCreateWindow phong_glutCreateWindow
#define glEnable phong_glEnable
#define glDisable phong_glDisable
#define glLightModeli phong_glLightModeli
#define glLightModelf phong_glLightModelf
#define glLightModeliv phong_glLightModeliv
#define glLightModelfv phong_glLightModelfv
#define glColorMaterial phong_glColorMaterial
#define glFogi phong_glFogi
#define glFogf phong_glFogf
#define glFogiv phong_glFogiv
#define glFogfv phong_glFogfv
#define glPopAttrib phong_glPopAttrib

#endif
