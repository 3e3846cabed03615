/* draworder.c: geometry drawn with GL_DEPTH_TEST off under a perspective
 * projection, slanted so that its vertices' clip w differ by a factor of
 * ten: GL interpolates every attribute perspective-correctly, whatever
 * depth the importer gives each triangle to keep the drawing order.
 * A lit, smooth floor receding from the eye (a quad strip, positional
 * light), an unlit triangle with one colour per vertex leaning away over
 * it, a lit wall far behind both yet drawn after them (the later drawn
 * wins), all three in linear fog, and last a blended triangle whose alpha
 * varies per vertex.
 * Key 'f' switches to flat shading.
 *
 * Covers: glDisable(GL_DEPTH_TEST) under gluPerspective, perspective-correct
 * interpolation of lit and unlit colours, of the fog coordinate and of
 * blend alpha on flattened triangles, drawing order against distance, GL_QUAD_STRIP, GL_SRC_ALPHA /
 * GL_ONE_MINUS_SRC_ALPHA. */
#include <GL/glut.h>

static GLenum shading = GL_SMOOTH;

static void floor_strip(void)
{
    GLfloat floor_colour[] = {0.8f, 0.7f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_colour);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 2; i++) {
        GLfloat z = -2.0f - 6.0f * i;
        glVertex3f(-1.2f, -0.9f, z);
        glVertex3f(1.2f, -0.9f, z);
    }
    glEnd();
}

static void leaning_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(-1.1f, -0.7f, -2.0f);
    glColor3f(0.1f, 1.0f, 0.2f); glVertex3f(0.2f, -0.7f, -2.2f);
    glColor3f(0.1f, 0.2f, 1.0f); glVertex3f(-1.0f, 2.5f, -11.0f);
    glEnd();
}

static void far_wall(void)
{
    GLfloat wall_colour[] = {0.3f, 0.5f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wall_colour);
    glBegin(GL_QUADS);
    glNormal3f(-0.6f, 0.0f, 0.8f); glVertex3f(0.1f, -1.0f, -3.0f);
    glNormal3f(-0.2f, 0.0f, 1.0f); glVertex3f(3.5f, -1.0f, -12.0f);
    glNormal3f(-0.2f, 0.3f, 1.0f); glVertex3f(3.5f, 3.5f, -12.0f);
    glNormal3f(-0.6f, 0.3f, 0.8f); glVertex3f(0.1f, 0.9f, -3.0f);
    glEnd();
}

static void blended_triangle(void)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 0.2f, 0.9f); glVertex3f(-0.4f, 0.1f, -1.5f);
    glColor4f(1.0f, 0.5f, 0.9f, 0.1f); glVertex3f(1.0f, 3.0f, -10.0f);
    glColor4f(0.2f, 1.0f, 1.0f, 0.6f); glVertex3f(4.0f, -0.5f, -10.0f);
    glEnd();
    glDisable(GL_BLEND);
}

void display(void)
{
    GLfloat position[] = {-1.0f, 0.5f, -2.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(shading);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glEnable(GL_LIGHTING);
    floor_strip();
    glDisable(GL_LIGHTING);
    leaning_triangle();
    glEnable(GL_LIGHTING);
    far_wall();
    glDisable(GL_LIGHTING);
    glDisable(GL_FOG);
    blended_triangle();
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f')
        shading = shading == GL_SMOOTH ? GL_FLAT : GL_SMOOTH;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void init(void)
{
    GLfloat fog_colour[] = {0.5f, 0.45f, 0.6f, 1.0f};

    glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
    glEnable(GL_LIGHT0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.03f);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 16.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 150);
    glutCreateWindow("draworder");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
