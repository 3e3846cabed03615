/* <GL/freeglut.h> for scripts: freeglut's standard API and its extensions. */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__

#include <GL/freeglut_std.h>

typedef void (*GLUTproc)(void);

#define GLUT_KEY_NUM_LOCK                   0x006D
#define GLUT_KEY_BEGIN                      0x006E
#define GLUT_KEY_DELETE                     0x006F
#define GLUT_KEY_SHIFT_L                    0x0070
#define GLUT_KEY_SHIFT_R                    0x0071
#define GLUT_KEY_CTRL_L                     0x0072
#define GLUT_KEY_CTRL_R                     0x0073
#define GLUT_KEY_ALT_L                      0x0074
#define GLUT_KEY_ALT_R                      0x0075
#define GLUT_KEY_SUPER_L                    0x0076
#define GLUT_KEY_SUPER_R                    0x0077
#define GLUT_ACTIVE_SUPER                   0x0008
#define GLUT_ACTION_EXIT                    0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS    1
#define GLUT_ACTION_CONTINUE_EXECUTION      2
#define GLUT_CREATE_NEW_CONTEXT             0
#define GLUT_USE_CURRENT_CONTEXT            1
#define GLUT_FORCE_INDIRECT_CONTEXT         0
#define GLUT_ALLOW_DIRECT_CONTEXT           1
#define GLUT_TRY_DIRECT_CONTEXT             2
#define GLUT_FORCE_DIRECT_CONTEXT           3
#define GLUT_INIT_STATE                     0x007C
#define GLUT_ACTION_ON_WINDOW_CLOSE         0x01F9
#define GLUT_WINDOW_BORDER_WIDTH            0x01FA
#define GLUT_WINDOW_BORDER_HEIGHT           0x01FB
#define GLUT_WINDOW_HEADER_HEIGHT           0x01FB
#define GLUT_VERSION                        0x01FC
#define GLUT_RENDERING_CONTEXT              0x01FD
#define GLUT_DIRECT_RENDERING               0x01FE
#define GLUT_FULL_SCREEN                    0x01FF
#define GLUT_SKIP_STALE_MOTION_EVENTS       0x0204
#define GLUT_GEOMETRY_VISUALIZE_NORMALS     0x0205
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS     0x0206
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207
#define GLUT_WINDOW_SRGB                    0x007D
#define GLUT_AUX                            0x1000
#define GLUT_AUX1                           0x1000
#define GLUT_AUX2                           0x2000
#define GLUT_AUX3                           0x4000
#define GLUT_AUX4                           0x8000
#define GLUT_INIT_MAJOR_VERSION             0x0200
#define GLUT_INIT_MINOR_VERSION             0x0201
#define GLUT_INIT_FLAGS                     0x0202
#define GLUT_INIT_PROFILE                   0x0203
#define GLUT_DEBUG                          0x0001
#define GLUT_FORWARD_COMPATIBLE             0x0002
#define GLUT_CORE_PROFILE                   0x0001
#define GLUT_COMPATIBILITY_PROFILE          0x0002
#define GLUT_SPACEBALL_BUTTON_A             0x0001
#define GLUT_SPACEBALL_BUTTON_B             0x0002
#define GLUT_SPACEBALL_BUTTON_C             0x0004
#define GLUT_SPACEBALL_BUTTON_D             0x0008
#define GLUT_SPACEBALL_BUTTON_E             0x0010
#define GLUT_HAS_MULTI                      1
#define GLUT_APPSTATUS_PAUSE                0x0001
#define GLUT_APPSTATUS_RESUME               0x0002
#define GLUT_CAPTIONLESS                    0x0400
#define GLUT_BORDERLESS                     0x0800
#define GLUT_SRGB                           0x1000

void glutMainLoopEvent(void);
void glutLeaveMainLoop(void);
void glutExit(void);
void glutFullScreenToggle(void);
void glutLeaveFullScreen(void);
void glutSetMenuFont(int menuID, void* font);
void glutMouseWheelFunc(void (* callback)( int, int, int, int ));
void glutPositionFunc(void (* callback)( int, int ));
void glutCloseFunc(void (* callback)( void ));
void glutWMCloseFunc(void (* callback)( void ));
void glutMenuDestroyFunc(void (* callback)( void ));
void glutSetOption(GLenum option_flag, int value);
int * glutGetModeValues(GLenum mode, int * size);
void* glutGetWindowData(void);
void glutSetWindowData(void* data);
void* glutGetMenuData(void);
void glutSetMenuData(void* data);
int glutBitmapHeight(void* font);
GLfloat glutStrokeHeight(void* font);
void glutBitmapString(void* font, const unsigned char *string);
void glutStrokeString(void* font, const unsigned char *string);
void glutWireRhombicDodecahedron(void);
void glutSolidRhombicDodecahedron(void);
void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);
void glutWireTeacup(double size);
void glutSolidTeacup(double size);
void glutWireTeaspoon(double size);
void glutSolidTeaspoon(double size);
GLUTproc glutGetProcAddress(const char *procName);
void glutMultiEntryFunc(void (* callback)( int, int ));
void glutMultiButtonFunc(void (* callback)( int, int, int, int, int ));
void glutMultiMotionFunc(void (* callback)( int, int, int ));
void glutMultiPassiveFunc(void (* callback)( int, int, int ));
void glutInitContextVersion(int majorVersion, int minorVersion);
void glutInitContextFlags(int flags);
void glutInitContextProfile(int profile);
void glutSetVertexAttribCoord3(GLint attrib);
void glutSetVertexAttribNormal(GLint attrib);
void glutSetVertexAttribTexCoord2(GLint attrib);
void glutInitContextFunc(void (* callback)( void ));
void glutAppStatusFunc(void (* callback)( int ));

#endif /* __FREEGLUT_H__ */
