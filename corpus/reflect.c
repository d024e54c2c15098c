/* reflect.c — a planar reflection with the stencil buffer: the floor is drawn into the stencil only, the
 * mirrored object is drawn where the stencil is 1, the floor is blended over it, then the object itself.
 * Unlit, coloured geometry.  Keys: s toggles the stencil test (the reflection then leaks past the floor),
 * arrows turn the view; the idle callback spins the object. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static float spin = 0.0f, view_y = 30.0f, view_x = 20.0f;
static int use_stencil = 1;

static void object(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.3f, 0.2f);
    glutSolidOctahedron();
    glColor3f(1.0f, 1.0f, 0.6f);
    glutWireOctahedron();
    glTranslatef(0.0f, 0.0f, 0.0f);
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.8f, 0.3f);
    glutSolidTorus(0.12, 1.2, 8, 20);
    glPopMatrix();
}

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glVertex3f(-2.0f, 0.0f, 2.0f);
    glVertex3f(2.0f, 0.0f, 2.0f);
    glVertex3f(2.0f, 0.0f, -2.0f);
    glVertex3f(-2.0f, 0.0f, -2.0f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPushMatrix();
    glRotatef(view_x, 1.0f, 0.0f, 0.0f);
    glRotatef(view_y, 0.0f, 1.0f, 0.0f);

    /* 1. the floor into the stencil buffer only */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    floor_quad();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* 2. the reflection where the floor is */
    if (use_stencil) {
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    } else {
        glDisable(GL_STENCIL_TEST);
    }
    glPushMatrix();
    glScalef(1.0f, -1.0f, 1.0f);
    glFrontFace(GL_CW); /* the mirror flips the winding */
    object();
    glFrontFace(GL_CCW);
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);

    /* 3. the floor, blended over its reflection */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.5f, 0.5f, 0.8f, 0.6f);
    floor_quad();
    glDisable(GL_BLEND);

    /* 4. the object */
    object();
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    spin += 6.0f;
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case GLUT_KEY_LEFT: view_y -= 10.0f; break;
    case GLUT_KEY_RIGHT: view_y += 10.0f; break;
    case GLUT_KEY_UP: view_x += 5.0f; break;
    case GLUT_KEY_DOWN: view_x -= 5.0f; break;
    }
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    if (key == 's') {
        use_stencil = !use_stencil;
        printf("stencil %s\n", use_stencil ? "on" : "off");
    } else if (key == 27) {
        exit(0);
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 7.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(256, 256);
    glutCreateWindow("reflect");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
