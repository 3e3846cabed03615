/* clipsphere.c: a lit sphere cut open by a user clip plane, its inside showing through.
 *
 * Covers: glClipPlane (the equation taken to eye space by the inverse of the modelview at
 * the call: set under the sphere's own rotation, the cut turns with it), GL_CLIP_PLANE0,
 * smooth shading (the vertices made on the cut interpolate the lit colours of the edge they
 * cut), GL_LIGHT_MODEL_TWO_SIDE with a back material (the inside of the sphere, its back
 * faces, seen through the cut), a second object behind, a ring of line segments and points
 * cut by the same plane, glGetClipPlane, and key 'p' (the cut turned further, and a second
 * plane, GL_CLIP_PLANE3, set in world coordinates, cutting the torus and the ring).
 * C: a static array of plane equations, a loop over doubles. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

static int turned = 0;
static const GLdouble cuts[2][4] = {{-0.35, 0.25, -1.0, 0.3}, {1.0, 0.0, 0.3, 1.55}};

void display(void)
{
    GLfloat light_position[] = {2.0f, 3.0f, 2.5f, 1.0f};
    GLfloat ring_colour[] = {1.0f, 0.9f, 0.2f, 1.0f};
    GLdouble eye_plane[4];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.4, 1.3, 4.2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    if (turned) {  /* a plane in world coordinates (the viewing transform only) */
        glClipPlane(GL_CLIP_PLANE3, cuts[1]);
        glEnable(GL_CLIP_PLANE3);
    }

    glPushMatrix();
    glRotatef(turned ? 50.0f : 25.0f, 0.3f, 1.0f, 0.1f);
    glClipPlane(GL_CLIP_PLANE0, cuts[0]);
    glEnable(GL_CLIP_PLANE0);
    glGetClipPlane(GL_CLIP_PLANE0, eye_plane);  /* the plane in eye space (not used further) */
    glutSolidSphere(1.0, 36, 24);

    /* A ring of segments and points around the sphere, cut too. */
    glDisable(GL_LIGHTING);
    glColor4fv(ring_colour);
    glBegin(GL_LINE_LOOP);
    for (double a = 0.0; a < 6.28; a += 6.2831853 / 40.0)
        glVertex3d(1.3 * cos(a), 0.05, 1.3 * sin(a));
    glEnd();
    glBegin(GL_POINTS);
    for (double a = 0.1; a < 6.28; a += 6.2831853 / 24.0)
        glVertex3d(1.45 * cos(a), -0.1, 1.45 * sin(a));
    glEnd();
    glEnable(GL_LIGHTING);
    glPopMatrix();

    /* A torus behind, cut only by the second plane. */
    glDisable(GL_CLIP_PLANE0);
    glPushMatrix();
    glTranslatef(-1.3f, -0.4f, -1.8f);
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.25, 0.7, 16, 32);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE3);
    glutSwapBuffers();
}

void init(void)
{
    GLfloat outside[] = {0.85f, 0.35f, 0.2f, 1.0f};
    GLfloat inside[] = {0.2f, 0.55f, 0.9f, 1.0f};
    GLfloat specular[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat dim[] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, outside);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inside);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glShadeModel(GL_SMOOTH);
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    if (key == 'p') {
        turned = !turned;
        glutPostRedisplay();
    } else if (key == 27) {
        exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("clipsphere");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
