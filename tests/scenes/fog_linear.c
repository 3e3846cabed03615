/* fog_linear.c: a row of lit spheres receding into linear fog over an unlit,
 * colour-per-vertex floor, in perspective; the fog colour is not the clear
 * colour (the clear colour is never fogged).  Key 's' turns on the separate
 * specular colour (fog comes after the colour sum), key 'f' moves the fog's
 * start and end (fogged from a display list).
 *
 * Covers: glFogi(GL_FOG_MODE, GL_LINEAR), GL_FOG_START / GL_FOG_END,
 * glFogfv(GL_FOG_COLOR), glEnable(GL_FOG) with lighting on and off, the fog
 * coordinate |z_eye| interpolated per fragment over long triangles (the
 * floor's two triangles span the whole depth), GL_FOG_HINT (ignored),
 * glFog calls compiled into a display list.
 * The floor is two triangles, not a GL_QUADS quad: a quad that reaches far
 * outside the viewport is split by llvmpipe along its other diagonal
 * (measured; the importer splits every quad along the first). */
#include <GL/glut.h>

static int separate = 0, moved = 0;
static GLuint near_fog;

void display(void)
{
    GLfloat position[] = {1.0f, 2.0f, 1.0f, 0.0f};
    GLfloat red[] = {0.8f, 0.25f, 0.2f, 1.0f};
    GLfloat white[] = {0.9f, 0.9f, 0.9f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    if (moved)
        glCallList(near_fog);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 3.0, 0.0, 0.0, -3.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);  /* not a quad: see the note at the top */
    glColor3f(0.2f, 0.6f, 0.3f); glVertex3f(-1.0f, -0.6f, 0.0f);
    glColor3f(0.3f, 0.7f, 0.4f); glVertex3f(1.0f, -0.6f, 0.0f);
    glColor3f(0.9f, 0.9f, 0.5f); glVertex3f(3.0f, -0.6f, -12.0f);
    glColor3f(0.2f, 0.6f, 0.3f); glVertex3f(-1.0f, -0.6f, 0.0f);
    glColor3f(0.9f, 0.9f, 0.5f); glVertex3f(3.0f, -0.6f, -12.0f);
    glColor3f(0.6f, 0.8f, 0.9f); glVertex3f(-3.0f, -0.6f, -12.0f);
    glEnd();

    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    for (int k = 0; k < 5; k++) {
        glPushMatrix();
        glTranslatef(-0.8f + 0.6f * k, 0.0f, -0.5f - 2.2f * k);
        glutSolidSphere(0.5, 24, 16);
        glPopMatrix();
    }
    glFlush();
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 's')
        separate = !separate;
    else if (key == 'f')
        moved = !moved;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat fog_colour[] = {0.55f, 0.6f, 0.7f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 140);
    glutCreateWindow("fog_linear");
    glClearColor(0.05f, 0.05f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 11.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glHint(GL_FOG_HINT, GL_NICEST);
    near_fog = glGenLists(1);
    glNewList(near_fog, GL_COMPILE);
    glFogf(GL_FOG_START, 0.5f);
    glFogi(GL_FOG_END, 7);
    glEndList();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
