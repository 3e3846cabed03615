/* <GL/glut.h> for scripts: as freeglut's, the standard GLUT API. */
#ifndef __GLUT_H__
#define __GLUT_H__

#include <GL/freeglut_std.h>

#endif /* __GLUT_H__ */
