/* pick.c — selection in the red book's picksquare style: a 3x3 board of squares; a left click picks with
 * gluPickMatrix and glRenderMode(GL_SELECT), the name stack holds row and column, the hits are printed and
 * the picked square's colour advances.  Also picks a row of overlapping 3D squares (depth-sorted hits).
 * Scripted with -keys "<click X Y>..."; 'r' resets the board. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define BUFSIZE 512

static int board[3][3];

static void init(void)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            board[i][j] = 0;
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

static void draw_squares(GLenum mode)
{
    for (GLuint i = 0; i < 3; i++) {
        if (mode == GL_SELECT)
            glLoadName(i);
        for (GLuint j = 0; j < 3; j++) {
            if (mode == GL_SELECT)
                glPushName(j);
            glColor3f((GLfloat)i / 3.0f, (GLfloat)j / 3.0f, (GLfloat)board[i][j] / 3.0f);
            glRecti((GLint)i, (GLint)j, (GLint)(i + 1), (GLint)(j + 1));
            if (mode == GL_SELECT)
                glPopName();
        }
    }
    /* overlapping squares at three depths on the right (names 10, 11, 12) */
    for (GLuint k = 0; k < 3; k++) {
        if (mode == GL_SELECT)
            glLoadName(10 + k);
        glColor3f(0.3f + 0.3f * (GLfloat)k, 0.2f, 0.6f);
        glBegin(GL_QUADS);
        GLfloat z = -0.2f - 0.3f * (GLfloat)k, x = 3.2f + 0.15f * (GLfloat)k;
        glVertex3f(x, 0.5f, z);
        glVertex3f(x + 0.5f, 0.5f, z);
        glVertex3f(x + 0.5f, 2.5f, z);
        glVertex3f(x, 2.5f, z);
        glEnd();
    }
}

static void process_hits(GLint hits, const GLuint buffer[])
{
    printf("hits = %d\n", hits);
    const GLuint *ptr = buffer;
    for (GLint i = 0; i < hits; i++) {
        GLuint names = *ptr++;
        GLuint z1 = *ptr++, z2 = *ptr++;
        printf(" number of names for this hit = %u; z1 = %u; z2 = %u; names:", names, z1, z2);
        int ii = -1, jj = -1;
        for (GLuint j = 0; j < names; j++) {
            printf(" %u", *ptr);
            if (j == 0)
                ii = (int)*ptr;
            else if (j == 1)
                jj = (int)*ptr;
            ptr++;
        }
        printf("\n");
        if (names == 2 && ii >= 0 && ii < 3 && jj >= 0 && jj < 3)
            board[ii][jj] = (board[ii][jj] + 1) % 3;
    }
}

static void pick_squares(int button, int state, int x, int y)
{
    GLuint select_buf[BUFSIZE];
    GLint viewport[4];
    if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN)
        return;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, select_buf);
    (void)glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    /* a 5x5 pixel picking region around the cursor */
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
    glOrtho(0.0, 4.0, 0.0, 3.0, 0.0, 2.0);
    draw_squares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glFlush();
    GLint hits = glRenderMode(GL_RENDER);
    printf("click at %d %d: ", x, y);
    process_hits(hits, select_buf);
    glutPostRedisplay();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    draw_squares(GL_RENDER);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 4.0, 0.0, 3.0, 0.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    if (key == 'r') {
        init();
        glutPostRedisplay();
    } else if (key == 27) {
        exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 180);
    glutCreateWindow(argv[0]);
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMouseFunc(pick_squares);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
