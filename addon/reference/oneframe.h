/* oneframe.h: turns an unmodified GLUT program into a one-frame renderer.
 *
 * A scene is compiled with `-include oneframe.h` and linked with oneframe.c.
 * The macros below route the GLUT calls that drive the event loop to the
 * wrappers in oneframe.c, which record the callbacks and, in place of
 * glutMainLoop, replay the requested input and draw exactly one frame.
 * Everything is configured through the environment, so argv stays the
 * scene's own:
 *
 *   LEGACYGL_OUT=path       write the frame as a binary PPM (P6, top row first)
 *   LEGACYGL_FEEDBACK=path  instead, run display() in GL_FEEDBACK mode
 *                           (GL_3D_COLOR) and write the tokens as text
 *   LEGACYGL_KEYS=string    keys to send, in order, before the frame: each
 *                           character is one keyboard() call; <NAME> sends a
 *                           named key: <F1>..<F12> <LEFT> <UP> <RIGHT> <DOWN>
 *                           <PAGE_UP> <PAGE_DOWN> <HOME> <END> <INSERT> go to
 *                           the special callback; <ESC> <ENTER> <TAB>
 *                           <BACKSPACE> <DELETE> <LT> ('<') to keyboard()
 *   LEGACYGL_CLICKS=n       then n left clicks (GLUT_DOWN, GLUT_UP)
 *
 * Keys and clicks arrive at the window centre.  One window is supported.
 */
#ifndef LEGACYGL_ONEFRAME_H
#define LEGACYGL_ONEFRAME_H

/* The real prototypes come first, so the renaming below cannot clash with them. */
#include <GL/glut.h>

void oneframe_glutMainLoop(void);
void oneframe_glutDisplayFunc(void (*callback)(void));
void oneframe_glutReshapeFunc(void (*callback)(int, int));
void oneframe_glutKeyboardFunc(void (*callback)(unsigned char, int, int));
void oneframe_glutSpecialFunc(void (*callback)(int, int, int));
void oneframe_glutMouseFunc(void (*callback)(int, int, int, int));
void oneframe_glutMotionFunc(void (*callback)(int, int));
void oneframe_glutIdleFunc(void (*callback)(void));
void oneframe_glutTimerFunc(unsigned int msecs, void (*callback)(int), int value);
void oneframe_glutSwapBuffers(void);
void oneframe_glutPostRedisplay(void);

#define glutMainLoop oneframe_glutMainLoop
#define glutDisplayFunc oneframe_glutDisplayFunc
#define glutReshapeFunc oneframe_glutReshapeFunc
#define glutKeyboardFunc oneframe_glutKeyboardFunc
#define glutSpecialFunc oneframe_glutSpecialFunc
#define glutMouseFunc oneframe_glutMouseFunc
#define glutMotionFunc oneframe_glutMotionFunc
#define glutIdleFunc oneframe_glutIdleFunc
#define glutTimerFunc oneframe_glutTimerFunc
#define glutSwapBuffers oneframe_glutSwapBuffers
#define glutPostRedisplay oneframe_glutPostRedisplay

#endif
