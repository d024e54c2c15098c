/* accum.c — the accumulation buffer, as in the red book's accanti.c and a motion-blur demo: in 'a' mode
 * the scene is rendered 8 times with sub-pixel jittered projections and averaged with glAccum(GL_ACCUM)
 * and glAccum(GL_RETURN); in 'm' mode each frame decays the accumulated image with glAccum(GL_MULT) and
 * adds the new one (a moving square leaves a trail).  Unlit geometry. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define ACSIZE 8

static const GLfloat jitter8[ACSIZE][2] = {
    {0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f},
};
static int mode = 'a', step = 0;

static void scene(void)
{
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef((GLfloat)(step * 9), 0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.8f, 0.2f);
    glutSolidTetrahedron();
    glTranslatef(1.2f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.6f, 1.0f);
    glutSolidCube(0.6);
    glTranslatef(-2.4f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.3f, 0.3f);
    glutSolidDodecahedron();
    glPopMatrix();
}

static void jittered_ortho(GLfloat dx, GLfloat dy)
{
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    GLdouble w = 4.0, h = 4.0 * viewport[3] / viewport[2];
    GLdouble ox = dx * w / viewport[2], oy = dy * h / viewport[3];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-w / 2 - ox, w / 2 - ox, -h / 2 - oy, h / 2 - oy, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    if (mode == 'a') {
        glClear(GL_ACCUM_BUFFER_BIT);
        for (int j = 0; j < ACSIZE; j++) {
            jittered_ortho(jitter8[j][0] - 0.5f, jitter8[j][1] - 0.5f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            scene();
            glAccum(GL_ACCUM, 1.0f / ACSIZE);
        }
        glAccum(GL_RETURN, 1.0f);
    } else {
        jittered_ortho(0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushMatrix();
        glTranslatef(-1.6f + 0.25f * (GLfloat)(step % 14), 0.8f, 0.0f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glRectf(-0.2f, -0.2f, 0.2f, 0.2f);
        glPopMatrix();
        scene();
        glAccum(GL_MULT, 0.6f);
        glAccum(GL_ACCUM, 0.4f);
        glAccum(GL_RETURN, 1.0f);
    }
    glutSwapBuffers();
}

static void idle(void)
{
    step++;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    if (key == 'a' || key == 'm') {
        mode = key;
        glClear(GL_ACCUM_BUFFER_BIT);
        printf("mode %c\n", key);
    } else if (key == 27) {
        exit(0);
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM);
    glutInitWindowSize(240, 160);
    glutCreateWindow("accum");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
