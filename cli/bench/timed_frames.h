/* timed_frames.h: the benchmark's hooks into an unmodified GLUT scene, included after
 * oneframe.h (whose GLUT renaming it relies on). Environment, read by timed_frames.c:
 *   BENCH_SHADE   "flat" or "smooth": every glShadeModel call draws with this model instead
 *                 (Mesa drawing the shade model a Blender method stands for);
 *   BENCH_SIZE    "WxH": the window size instead of the program's glutInitWindowSize;
 *   BENCH_NO_LIGHTING "1": GL_LIGHTING is never enabled (the frame without lighting, whose
 *                 time taken from the lit frame's is Mesa's time to light the vertices);
 *   BENCH_CULL_ALL "1": every polygon is culled (GL_CULL_FACE, GL_FRONT_AND_BACK), so the frame
 *                 transforms and lights its vertices and rasterises nothing.
 * Built with -DBENCH_PHONG (beside phong.h, which wraps glEnable itself) the lighting hook
 * is left out. */
#ifndef LEGACYGL_TIMED_FRAMES_H
#define LEGACYGL_TIMED_FRAMES_H

#include <GL/glut.h>

void bench_glShadeModel(GLenum mode);
void bench_glutInitWindowSize(int width, int height);
#define glShadeModel bench_glShadeModel
#define glutInitWindowSize bench_glutInitWindowSize

#ifndef BENCH_PHONG
void bench_glEnable(GLenum cap);
void bench_glPopAttrib(void);
void bench_glDisable(GLenum cap);
void bench_glCullFace(GLenum mode);
#define glEnable bench_glEnable
#define glPopAttrib bench_glPopAttrib
#define glDisable bench_glDisable
#define glCullFace bench_glCullFace
#endif

#endif
