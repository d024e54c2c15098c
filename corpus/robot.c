/* robot.c — the red book's robot arm: two wire boxes hinged at the shoulder and the elbow, plus three
 * fingers.  Keys: s/S shoulder, e/E elbow, f/F fingers. */
#include <GL/glut.h>
#include <stdlib.h>

static int shoulder = 0, elbow = 0, fingers = 10;

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_FLAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-1.0, 0.0, 0.0);
    glRotatef((GLfloat)shoulder, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    glColor3f(1.0, 1.0, 1.0);
    glPushMatrix();
    glScalef(2.0, 0.4, 1.0);
    glutWireCube(1.0);
    glPopMatrix();

    glTranslatef(1.0, 0.0, 0.0);
    glRotatef((GLfloat)elbow, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    glColor3f(0.4, 1.0, 0.4);
    glPushMatrix();
    glScalef(2.0, 0.4, 1.0);
    glutWireCube(1.0);
    glPopMatrix();

    glColor3f(1.0, 0.5, 0.2);
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(1.0, 0.12 * (i - 1), 0.3 * (i - 1));
        glRotatef((GLfloat)(fingers * (i == 1 ? -1 : 1)), 0.0, 0.0, 1.0);
        glTranslatef(0.25, 0.0, 0.0);
        glScalef(0.5, 0.1, 0.1);
        glutWireCube(1.0);
        glPopMatrix();
    }
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(65.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 's': shoulder = (shoulder + 5) % 360; break;
    case 'S': shoulder = (shoulder - 5) % 360; break;
    case 'e': elbow = (elbow + 5) % 360; break;
    case 'E': elbow = (elbow - 5) % 360; break;
    case 'f': if (fingers < 40) fingers += 5; break;
    case 'F': if (fingers > 0) fingers -= 5; break;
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
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
