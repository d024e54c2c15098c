/* lines2d.c — a 2D drawing program in the red book's lines.c style: glOrtho (gluOrtho2D) over the window
 * in pixels, stippled lines of several widths, points of several sizes, a line loop, glRect.
 * Keys: w cycles the line width, p the point size, s toggles stippling, r toggles the rectangles. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int width_step = 0, point_step = 0, stipple = 1, rects = 1;

#define DRAW_ONE_LINE(x1, y1, x2, y2) \
    glBegin(GL_LINES);                \
    glVertex2f((x1), (y1));           \
    glVertex2f((x2), (y2));           \
    glEnd();

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_FLAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    if (rects) {
        glColor3f(0.2, 0.2, 0.5);
        glRecti(20, 20, 130, 70);
        glColor3f(0.5, 0.2, 0.2);
        glRectf(250.5f, 20.5f, 380.5f, 70.5f);
    }
    glColor3f(1.0, 1.0, 1.0);
    if (stipple)
        glEnable(GL_LINE_STIPPLE);
    /* first row: three lines, each with a different stipple */
    glLineStipple(1, 0x0101); /* dotted */
    DRAW_ONE_LINE(50.0, 125.0, 150.0, 125.0);
    glLineStipple(1, 0x00FF); /* dashed */
    DRAW_ONE_LINE(150.0, 125.0, 250.0, 125.0);
    glLineStipple(1, 0x1C47); /* dash/dot/dash */
    DRAW_ONE_LINE(250.0, 125.0, 350.0, 125.0);
    /* second row: wide lines */
    glLineWidth(1.0f + (GLfloat)width_step);
    glLineStipple(1, 0x0101);
    DRAW_ONE_LINE(50.0, 100.0, 150.0, 100.0);
    glLineStipple(1, 0x00FF);
    DRAW_ONE_LINE(150.0, 100.0, 250.0, 100.0);
    glLineStipple(1, 0x1C47);
    DRAW_ONE_LINE(250.0, 100.0, 350.0, 100.0);
    glLineWidth(1.0);
    /* third row: a strip of six lines, one stipple continuing */
    glLineStipple(1, 0x1C47);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 7; i++)
        glVertex2f(50.0 + ((GLfloat)i * 50.0), 75.0);
    glEnd();
    /* fourth row: separate lines, stipple restarting */
    for (int i = 0; i < 6; i++) {
        DRAW_ONE_LINE(50.0 + ((GLfloat)i * 50.0), 50.0, 50.0 + ((GLfloat)(i + 1) * 50.0), 50.0);
    }
    /* fifth row: stipple repeat factor 5 */
    glLineStipple(5, 0x1C47);
    DRAW_ONE_LINE(50.0, 25.0, 350.0, 25.0);
    glDisable(GL_LINE_STIPPLE);

    /* a loop and a fan of slanted lines */
    glColor3f(0.3, 1.0, 0.3);
    glBegin(GL_LINE_LOOP);
    glVertex2f(20.0, 150.0);
    glVertex2f(380.0, 150.0);
    glVertex2f(380.0, 190.0);
    glVertex2f(20.0, 190.0);
    glEnd();
    glColor3f(1.0, 0.6, 0.0);
    glBegin(GL_LINES);
    for (int i = 0; i <= 8; i++) {
        glVertex2f(200.0, 160.0);
        glVertex2f(30.0 + 42.5f * (GLfloat)i, 185.0);
    }
    glEnd();
    /* points of growing sizes */
    glColor3f(1.0, 1.0, 0.0);
    for (int i = 0; i < 6; i++) {
        glPointSize((GLfloat)(1 + i + point_step));
        glBegin(GL_POINTS);
        glVertex2f(60.0f + 55.0f * (GLfloat)i, 140.0f);
        glEnd();
    }
    glPointSize(1.0);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'w': width_step = (width_step + 1) % 4; break;
    case 'p': point_step = (point_step + 2) % 6; break;
    case 's': stipple = !stipple; break;
    case 'r': rects = !rects; break;
    case 27: exit(0);
    default: return;
    }
    printf("width %d point %d stipple %d rects %d\n", 1 + width_step, 1 + point_step, stipple, rects);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(400, 200);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
