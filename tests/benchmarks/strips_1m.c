/* strips_1m.c: the speed benchmark of issue 14 ("script to first image").
 * 1000 triangle strips of 1000 vertices each (1 million vertices), a rippled
 * sheet whose normals and positions are computed from the loop variables,
 * lit by 8 positional, attenuated lights with specular.
 * tests/benchmarks/pipeline_profile.py times each stage of importing and
 * rendering it; ./legacygl reference draws it with Mesa. */
#include <GL/glut.h>
#include <math.h>

#define STRIPS 1000
#define STRIP_VERTICES 1000

void init(void)
{
    GLfloat mat_specular[] = { 0.8, 0.8, 0.8, 1.0 };
    GLfloat mat_shininess[] = { 30.0 };
    int k;

    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    for (k = 0; k < 8; k++) {
        float angle = k * 0.785398f;
        GLfloat position[4];
        GLfloat diffuse[4];
        GLfloat specular[] = { 0.5, 0.5, 0.5, 1.0 };
        position[0] = 1.5f * cosf(angle);
        position[1] = 1.5f * sinf(angle);
        position[2] = 1.0f + 0.1f * k;
        position[3] = 1.0f;
        diffuse[0] = 0.2f + 0.1f * (k % 3);
        diffuse[1] = 0.2f + 0.1f * ((k + 1) % 3);
        diffuse[2] = 0.2f + 0.1f * ((k + 2) % 3);
        diffuse[3] = 1.0f;
        glLightfv(GL_LIGHT0 + k, GL_POSITION, position);
        glLightfv(GL_LIGHT0 + k, GL_DIFFUSE, diffuse);
        glLightfv(GL_LIGHT0 + k, GL_SPECULAR, specular);
        glLightf(GL_LIGHT0 + k, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(GL_LIGHT0 + k, GL_LINEAR_ATTENUATION, 0.3f);
        glLightf(GL_LIGHT0 + k, GL_QUADRATIC_ATTENUATION, 0.1f);
        glEnable(GL_LIGHT0 + k);
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
}

void display(void)
{
    int i, j;
    float step = 2.0f / STRIPS, across = 4.0f / STRIP_VERTICES;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < STRIPS; i++) {
        float y0 = -1.0f + i * step, y1 = y0 + step;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j < STRIP_VERTICES; j++) {
            float x = -1.0f + (j / 2) * across;
            float y = (j & 1) ? y1 : y0;
            float z = 0.1f * (x * x - y * y);
            glNormal3f(-0.2f * x, 0.2f * y, 1.0f);
            glVertex3f(x, y, z);
        }
        glEnd();
    }
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 3.2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
