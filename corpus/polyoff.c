/* polyoff.c — the red book's polygon offset demo, unlit: a filled grey sphere with glPolygonOffset and its
 * wireframe drawn over it without z-fighting.  Keys: t toggles the offset (the lines then stitch),
 * f/F change the factor, u/U the units; the idle callback turns the sphere. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static GLuint list;
static GLint spinx = 0, spiny = 0;
static GLfloat factor = 1.0f, units = 1.0f;
static int offset_on = 1;

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glutSolidSphere(1.0, 20, 12);
    glEndList();
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -5.0);
    glRotatef((GLfloat)spinx, 1.0, 0.0, 0.0);
    glRotatef((GLfloat)spiny, 0.0, 1.0, 0.0);

    glColor3f(0.5f, 0.5f, 0.55f);
    if (offset_on) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(factor, units);
    }
    glCallList(list);
    glDisable(GL_POLYGON_OFFSET_FILL);

    glColor3f(1.0, 1.0, 1.0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glCallList(list);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
}

static void idle(void)
{
    spinx = (spinx + 7) % 360;
    spiny = (spiny + 11) % 360;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 't': offset_on = !offset_on; break;
    case 'f': factor += 0.5f; break;
    case 'F': factor -= 0.5f; break;
    case 'u': units += 1.0f; break;
    case 'U': units -= 1.0f; break;
    case 27: exit(0);
    default: return;
    }
    printf("offset %d factor %.1f units %.1f\n", offset_on, factor, units);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 240);
    glutCreateWindow(argv[0]);
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
