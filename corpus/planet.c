/* planet.c — a sun, a planet and its moon drawn with wire spheres; the red book's planet program.
 * Keys: d/D turn the planet about its axis (day), y/Y move it along its orbit (year), m/M the moon. */
#include <GL/glut.h>
#include <stdlib.h>

static int year = 0, day = 0, moon = 0;

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_FLAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 0.3);
    glPushMatrix();
    glutWireSphere(1.0, 20, 16); /* sun */
    glRotatef((GLfloat)year, 0.0, 1.0, 0.0);
    glTranslatef(2.0, 0.0, 0.0);
    glRotatef((GLfloat)day, 0.0, 1.0, 0.0);
    glColor3f(0.3, 0.6, 1.0);
    glutWireSphere(0.2, 10, 8); /* planet */
    glRotatef((GLfloat)moon, 0.0, 1.0, 0.0);
    glTranslatef(0.45, 0.0, 0.0);
    glColor3f(0.8, 0.8, 0.8);
    glutWireSphere(0.07, 6, 5); /* moon */
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'd': day = (day + 10) % 360; break;
    case 'D': day = (day - 10) % 360; break;
    case 'y': year = (year + 5) % 360; break;
    case 'Y': year = (year - 5) % 360; break;
    case 'm': moon = (moon + 30) % 360; break;
    case 'M': moon = (moon - 30) % 360; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(250, 250);
    glutInitWindowPosition(100, 100);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
