/* eval_bezier_curve.c — one-dimensional evaluators: cubic and higher-order Bezier curves drawn with
 * glEvalMesh1(GL_LINE) over several grids (polynomial GL_MAP1_VERTEX_3 and rational GL_MAP1_VERTEX_4
 * maps, a GL_MAP1_COLOR_4 map shading one of them), and their points evaluated one by one with
 * glEvalCoord1f / glEvalPoint1 inside glBegin(GL_POINTS). */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.1, 1.1, -1.1, 1.1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* A cubic, domain [0, 1], coloured by a colour map. */
    static const GLfloat cubic[4][3] = { { -0.9f, -0.8f, 0 }, { -0.6f, 0.9f, 0 }, { 0.2f, -0.9f, 0 }, { 0.9f, 0.7f, 0 } };
    static const GLfloat colours[3][4] = { { 1, 0.2f, 0.2f, 1 }, { 0.2f, 1, 0.2f, 1 }, { 0.3f, 0.4f, 1, 1 } };
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &cubic[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colours[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(40, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glDisable(GL_MAP1_COLOR_4);

    /* An order-7 curve with a reversed domain [2, -1] drawn on part of a coarse grid, wide lines. */
    uint32_t seed = 0x5eed;
    GLfloat wild[7][3];
    for (int i = 0; i < 7; i++) {
        wild[i][0] = -0.95f + 0.3f * (float)i + scene_rand_range(&seed, -0.1f, 0.1f);
        wild[i][1] = scene_rand_range(&seed, -1.0f, 1.0f);
        wild[i][2] = 0;
    }
    glColor3f(1.0f, 0.8f, 0.2f);
    glLineWidth(2.0f);
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, -1.0f, 3, 7, &wild[0][0]);
    glMapGrid1d(12, 2.0, -1.0);
    glEvalMesh1(GL_LINE, 1, 11);
    glLineWidth(1.0f);

    /* A rational quadratic (a circular arc, w = cos 45 deg in the middle), double-precision points. */
    static const GLdouble arc[3][4] = { { 0.8, 0.0, 0, 1 }, { 0.8 * 0.70710678, 0.8 * 0.70710678, 0, 0.70710678 },
                                        { 0.0, 0.8, 0, 1 } };
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_VERTEX_4);
    glMap1d(GL_MAP1_VERTEX_4, 0.0, 1.0, 4, 3, &arc[0][0]);
    glColor3f(0.3f, 1.0f, 1.0f);   /* 0.3 is 76.5 in 8 bits: exact only because the uniform colour is not interpolated */
    glMapGrid1f(16, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 16);

    /* The arc's and the cubic's points one by one. */
    glPointSize(5.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 8; i++)
        glEvalCoord1f((float)i / 8.0f);
    glEnd();
    glDisable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_VERTEX_3);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &cubic[0][0]);
    glMapGrid1f(10, 0.0f, 1.0f);
    glPointSize(3.0f);
    glColor3f(1.0f, 0.4f, 1.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 10; i++)
        glEvalPoint1(i);
    glEnd();
    glEvalMesh1(GL_POINT, 0, 10);
    glDisable(GL_MAP1_VERTEX_3);
}

const struct scene scene_eval_bezier_curve = {
    "eval_bezier_curve", "1D evaluators: Bezier and rational curves by glEvalMesh1 lines, glEvalCoord1/glEvalPoint1 points",
    160, 160, OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
