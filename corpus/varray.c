/* varray.c — vertex arrays: a rippling height-field mesh drawn with glDrawElements (indexed triangle
 * strips per row, GL_UNSIGNED_SHORT), interleaved colour and position arrays, and its grid points drawn
 * with glDrawArrays.  The idle callback advances the ripple; 'w' toggles wireframe, 'p' the points,
 * 'i' switches to glInterleavedArrays(GL_C4UB_V3F). */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define N 24

struct vtx {
    GLubyte rgba[4];
    GLfloat xyz[3];
};

static struct vtx verts[N * N];
static GLfloat positions[N * N][3];
static GLfloat colors[N * N][3];
static GLushort strips[N - 1][2 * N];
static int phase = 0, wire = 0, points = 1, interleaved = 0;

static void build(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int k = j * N + i;
            GLfloat x = -1.0f + 2.0f * (GLfloat)i / (N - 1), y = -1.0f + 2.0f * (GLfloat)j / (N - 1);
            GLfloat r = sqrtf(x * x + y * y);
            GLfloat z = 0.15f * sinf(6.0f * r - 0.3f * (GLfloat)phase);
            positions[k][0] = x;
            positions[k][1] = y;
            positions[k][2] = z;
            colors[k][0] = 0.5f + 0.5f * x;
            colors[k][1] = 0.5f + 2.5f * z;
            colors[k][2] = 0.5f - 0.5f * y;
            verts[k].rgba[0] = (GLubyte)(colors[k][0] * 255.0f);
            verts[k].rgba[1] = (GLubyte)(colors[k][1] < 0 ? 0 : colors[k][1] > 1 ? 255 : colors[k][1] * 255.0f);
            verts[k].rgba[2] = (GLubyte)(colors[k][2] * 255.0f);
            verts[k].rgba[3] = 255;
            verts[k].xyz[0] = x;
            verts[k].xyz[1] = y;
            verts[k].xyz[2] = z;
        }
    for (int j = 0; j < N - 1; j++)
        for (int i = 0; i < N; i++) {
            strips[j][2 * i] = (GLushort)((j + 1) * N + i);
            strips[j][2 * i + 1] = (GLushort)(j * N + i);
        }
}

static void set_arrays(void)
{
    if (interleaved) {
        glInterleavedArrays(GL_C4UB_V3F, 0, verts);
    } else {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, positions);
        glColorPointer(3, GL_FLOAT, 0, colors);
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f + 3.0f * (GLfloat)phase, 0.0f, 0.0f, 1.0f);
    set_arrays();
    glPolygonMode(GL_FRONT_AND_BACK, wire ? GL_LINE : GL_FILL);
    for (int j = 0; j < N - 1; j++)
        glDrawElements(GL_TRIANGLE_STRIP, 2 * N, GL_UNSIGNED_SHORT, strips[j]);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (points) {
        glDisableClientState(GL_COLOR_ARRAY);
        glColor3f(1.0f, 1.0f, 1.0f);
        glPointSize(2.0f);
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, 0.02f);
        glDrawArrays(GL_POINTS, 0, N * N);
        glPopMatrix();
        glPointSize(1.0f);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    phase++;
    build();
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.5f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'w': wire = !wire; break;
    case 'p': points = !points; break;
    case 'i': interleaved = !interleaved; break;
    case 27: exit(0);
    }
    printf("wire %d points %d interleaved %d\n", wire, points, interleaved);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 240);
    glutCreateWindow("varray");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    build();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
