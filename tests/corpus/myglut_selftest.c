/* myglut_selftest.c — libmyglut's own contract (docs/glut.md), OSMesa build: glutInit removes its options
 * from argv, reshape runs once with the window size before the first display, scripted event k arrives at
 * frame k + 1 (keys, special keys, clicks, empty frames), timers fire in due order at frame * 16 ms, idle
 * runs once a frame, display only when a redisplay is posted, glutGet answers, one PNG per frame.  Prints
 * a log that run_selftest.cmake compares with the expected one. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static int frame_no(void) { return glutGet(GLUT_ELAPSED_TIME) / 16; }

static void display(void)
{
    printf("display frame %d\n", frame_no());
    glClearColor(0.25f * (GLfloat)(frame_no() % 4), 0.5f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void reshape(int w, int h) { printf("reshape %d %d at frame %d\n", w, h, frame_no()); glViewport(0, 0, w, h); }
static void key(unsigned char k, int x, int y) { printf("key %d at %d,%d frame %d mod %d\n", k, x, y, frame_no(), glutGetModifiers()); if (k == 'r') glutPostRedisplay(); if (k == 'q') glutLeaveMainLoop(); }
static void special(int k, int x, int y) { printf("special %d at %d,%d frame %d\n", k, x, y, frame_no()); }
static void mouse(int b, int s, int x, int y) { printf("mouse %d %s at %d,%d frame %d\n", b, s == GLUT_DOWN ? "down" : "up", x, y, frame_no()); }
static void timer(int v) { printf("timer %d at %d ms\n", v, glutGet(GLUT_ELAPSED_TIME)); if (v == 1) glutTimerFunc(0, timer, 4); }
static int idles;
static void idle(void) { idles++; }
static void visible(int v) { printf("visibility %d\n", v); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    printf("argc %d:", argc);
    for (int i = 0; i < argc; i++)
        printf(" [%s]", i == 0 ? "prog" : argv[i]);
    printf("\n");
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(64, 48);
    glutCreateWindow("selftest");
    printf("size %d %d depth %d stencil %d double %d accum %d\n", glutGet(GLUT_WINDOW_WIDTH),
           glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_WINDOW_DEPTH_SIZE), glutGet(GLUT_WINDOW_STENCIL_SIZE),
           glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_ACCUM_RED_SIZE));
    printf("bitmap widths %d %d heights %d %d stroke %d %d\n", glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'A'),
           glutBitmapWidth(GLUT_BITMAP_9_BY_15, 'A'), glutBitmapHeight(GLUT_BITMAP_8_BY_13),
           glutBitmapHeight(GLUT_BITMAP_9_BY_15), glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'i'),
           glutStrokeWidth(GLUT_STROKE_ROMAN, 'i'));
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(key);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutIdleFunc(idle);
    glutVisibilityFunc(visible);
    glutTimerFunc(40, timer, 2);
    glutTimerFunc(16, timer, 1);
    glutTimerFunc(40, timer, 3);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop();
    printf("main loop returned after %d idles, frame %d\n", idles, frame_no());
    return 0;
}
