/* hud.c — a head-up display of bitmap text (glutBitmapCharacter, both fixed fonts) over a spinning wire
 * torus and icosahedron: a 2D orthographic overlay set up with glPushMatrix/glOrtho, the raster position
 * placed with glRasterPos2i, the frame time read from glutGet(GLUT_ELAPSED_TIME).  Keys: space pauses,
 * '+' / '-' change the spin speed; a timer counts "ticks" every 48 ms. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float angle = 0.0f, speed = 4.0f;
static int paused = 0, ticks = 0;

static void text(int x, int y, void *font, const char *s)
{
    glRasterPos2i(x, y);
    for (; *s; s++)
        glutBitmapCharacter(font, *s);
}

static void display(void)
{
    char line[128];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glRotatef(angle, 0.3f, 1.0f, 0.2f);
    glColor3f(0.2f, 0.8f, 1.0f);
    glutWireTorus(0.25, 0.8, 10, 24);
    glColor3f(1.0f, 0.4f, 0.6f);
    glutWireIcosahedron();
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);

    /* the HUD: pixel coordinates, origin at the bottom left */
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glColor3f(0.0f, 0.0f, 0.4f);
    glRecti(0, h - 34, w, h);
    glColor3f(1.0f, 1.0f, 0.0f);
    snprintf(line, sizeof line, "t=%d ms  ticks=%d", glutGet(GLUT_ELAPSED_TIME), ticks);
    text(6, h - 15, GLUT_BITMAP_9_BY_15, line);
    glColor3f(1.0f, 1.0f, 1.0f);
    snprintf(line, sizeof line, "angle %.1f speed %.1f%s", angle, speed, paused ? " [paused]" : "");
    text(6, h - 30, GLUT_BITMAP_8_BY_13, line);
    const char *msg = "GLUT bitmap fonts: 8x13 & 9x15 {[(<ok>)]}";
    glColor3f(0.6f, 1.0f, 0.6f);
    text(w - 6 - glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)msg), 8, GLUT_BITMAP_8_BY_13, msg);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glutSwapBuffers();
}

static void idle(void)
{
    if (!paused)
        angle += speed;
    glutPostRedisplay();
}

static void tick(int value)
{
    ticks = value;
    glutTimerFunc(48, tick, value + 1);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case ' ': paused = !paused; break;
    case '+': speed += 2.0f; break;
    case '-': speed -= 2.0f; break;
    case 27: exit(0);
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.6 * h / w, 1.6 * h / w, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("hud");
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutTimerFunc(48, tick, 1);
    glutMainLoop();
    return 0;
}
