/* colormaterial.c: rows of per-vertex coloured patches, each row with another
 * glColorMaterial mode, and material changes inside glBegin/glEnd.
 *
 * Covers: GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE,
 * GL_AMBIENT, GL_SPECULAR and GL_EMISSION, on GL_FRONT, GL_BACK (so it has no
 * effect on the front faces shown) and GL_FRONT_AND_BACK; colour material
 * switched off again; glMaterialfv between vertices of one glBegin/glEnd;
 * flat shading (key 'f' switches to smooth) of GL_TRIANGLE_STRIP and
 * GL_TRIANGLE_FAN; glColor3f, glColor4f, glColor3fv with a pointer into a 2-D array.
 * C: a 2-D array of colours, an array of enums, modulo and integer division,
 * a while loop, a function table (array of function pointers). */
#include <GL/glut.h>
#include <stdlib.h>

static const GLfloat palette[6][3] = {
    {1.0f, 0.2f, 0.2f}, {1.0f, 0.8f, 0.1f}, {0.2f, 0.9f, 0.3f},
    {0.1f, 0.7f, 0.9f}, {0.4f, 0.3f, 1.0f}, {0.9f, 0.3f, 0.8f},
};
static const GLenum modes[] = {GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_AMBIENT, GL_SPECULAR, GL_EMISSION};
static const GLenum faces[] = {GL_FRONT, GL_FRONT_AND_BACK, GL_FRONT, GL_FRONT_AND_BACK, GL_BACK};
static GLenum shading = GL_FLAT;

static void strip(void)
{
    int i = 0;
    glBegin(GL_TRIANGLE_STRIP);
    while (i < 8) {
        glColor3fv(palette[i % 6]);
        glNormal3f(0.0f, (i % 2) ? 0.3f : -0.3f, 1.0f);
        glVertex3f(0.25f * (i / 2), 0.25f * (i % 2), 0.0f);
        i++;
    }
    glEnd();
}

static void fan(void)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.4f, 0.12f, 0.05f);
    for (int i = 0; i < 6; i++) {
        const GLfloat *c = &palette[i][0];
        glColor3f(c[0], c[1], c[2]);
        glNormal3f(0.2f * (i - 3), 0.1f * i, 1.0f);
        glVertex3f(0.13f * i, (i % 2) ? 0.25f : 0.0f, 0.0f);
    }
    glEnd();
}

static void (*const shapes[])(void) = {strip, fan};

void display(void)
{
    GLfloat grey[] = {0.45f, 0.45f, 0.45f, 1.0f};
    GLfloat dark[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat shiny[] = {0.3f, 0.3f, 0.3f, 1.0f};
    GLfloat red[] = {0.8f, 0.1f, 0.1f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(shading);

    for (int row = 0; row < 5; row++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shiny);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, dark);
        glColorMaterial(faces[row], modes[row]);
        glEnable(GL_COLOR_MATERIAL);
        for (int column = 0; column < 2; column++) {
            glPushMatrix();
            glTranslatef(-0.9f + 1.0f * column, 0.7f - 0.38f * row, 0.0f);
            shapes[column]();
            glPopMatrix();
        }
        glDisable(GL_COLOR_MATERIAL);
    }

    /* Material changes between the vertices of one quad strip. */
    glPushMatrix();
    glTranslatef(0.75f, -0.8f, 0.0f);
    glBegin(GL_QUAD_STRIP);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int i = 0; i < 4; i++) {
        if (i == 2)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
        glVertex3f(0.0f, 0.1f * i, 0.0f);
        glVertex3f(0.2f, 0.1f * i, 0.0f);
    }
    glEnd();
    glPopMatrix();
    glFlush();
}

void init(void)
{
    GLfloat position[] = {0.3f, 0.5f, 1.0f, 0.0f};
    glClearColor(0.05f, 0.05f, 0.05f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'f')
        shading = shading == GL_FLAT ? GL_SMOOTH : GL_FLAT;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 240);
    glutCreateWindow("colormaterial");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
