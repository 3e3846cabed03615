/* tent.c: a 'tent' of two polygons, the normal-vector example of the lecture
 * notes on lighting (shared/seed/lighting-notes.txt).  Press 't' to give the
 * ridge an upward normal (a gentle transition between the sides instead of
 * an abrupt one) and 's' to toggle a specular colour.
 *
 * The notes show init(), key() and the drawing part of display(); they elide
 * the window set-up, the projection and the view ("..."), so those are chosen
 * here: a double-buffered window (which also exercises the swap path of the
 * reference harness), gluPerspective, and gluLookAt from the front, right
 * and above, centred on the tent (x in [0,2], y in [0,1], z in [0,1]).  The
 * eye sees the front of both sides and is close to the mirror image of the
 * light in the right side at the ridge's front vertex, so that 's' shows a
 * highlight: with per-vertex lighting a shininess of 50 is invisible
 * unless a vertex is near the mirror direction.
 *
 * The notes print the side normals as glNormal3f(-1, 1, 0) and (1, 1, 0)
 * right below the comment that declares l = 0.7071 for exactly these
 * unit-length normals; the "1" is read as the variable l here. */
#include <GL/glut.h>
#include <stdlib.h>

static int topUp = 0;     /* ridge vertices get the normal (0, 1, 0) */
static int specular = 0;  /* the material has a (blue) specular colour */

void display(void)
{
    glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity ();
    gluLookAt (2.5, 4.0, 3.0, 1.0, 0.5, 0.5, 0.0, 1.0, 0.0);

    /* We require unit length normal vectors.  For a vector with 2 non-zero
     * elements of equal magnitude, the magnitude of both elements should be equal
     * to 1 / sqrt(2) = 0.7071 for the vector to be of unit length. */
    double l = 0.7071;

    /* Set up the light in a position perpendicular to the right polygon. */
    GLfloat light_position[] = { 3.0, 2.0, 0.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    /* Draw the tent. */
    glBegin(GL_QUADS);
    /* Left side. */
    glNormal3f(-l, l, 0);
    glVertex3f(0, 0, 0);
    glVertex3f(0, 0, 1);
    if ( topUp ) glNormal3f(0, 1, 0);
    glVertex3f(1, 1, 1);
    glVertex3f(1, 1, 0);

    /* Right side. */
    glNormal3f(l, l, 0);
    glVertex3f(2, 0, 1);
    glVertex3f(2, 0, 0);
    if ( topUp ) glNormal3f(0, 1, 0);
    glVertex3f(1, 1, 0);
    glVertex3f(1, 1, 1);
    glEnd();

    glutSwapBuffers();
}

void init (void)
{
    glClearColor (0.0, 0.0, 0.0, 0.0);
    glShadeModel (GL_SMOOTH);

    /* Set up material properties. */
    GLfloat mat_ambient[] = { 1.0, 0.0, 0.0, 1.0 };
    GLfloat mat_diffuse[] = { 0.0, 1.0, 0.0, 1.0 };
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0 ); /* No effect if specular == 0 */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

/* Not in the notes: a perspective view of 40 degrees; display() places the eye. */
void reshape (int w, int h)
{
    glViewport (0, 0, (GLsizei) w, (GLsizei) h);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w/(GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void key( unsigned char k, int x, int y )
{
    switch (k) {
    case 27: /* Escape */
        exit(0);
        break;
    case 's':
        specular = !specular;
        if ( specular ) {
            GLfloat mat_specular[] = { 0.0, 0.0, 1.0, 1.0 };
            glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        } else {
            GLfloat mat_specular[] = { 0.0, 0.0, 0.0, 1.0 };
            glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        }
        break;
    case 't':
        topUp = !topUp;
        break;
    default:
        return;
    }
    glutPostRedisplay();
}

int main(int argc, char** argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode (GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize (500, 500);
    glutInitWindowPosition (100, 100);
    glutCreateWindow (argv[0]);
    init ();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(key);
    glutMainLoop();
    return 0;
}
