/* eval_bezier_surface.c — two-dimensional evaluators: a bicubic Bezier patch (GL_MAP2_VERTEX_3) coloured
 * by a GL_MAP2_COLOR_4 map (unlit: mygl has no lighting yet), drawn with glEvalMesh2(GL_FILL) under a
 * perspective view with depth test, its grid overlaid with glEvalMesh2(GL_LINE); a second, rational
 * (GL_MAP2_VERTEX_4) 3 x 2 patch with AUTO_NORMAL on (which evaluates the point by de Casteljau). */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.25, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, -5.0, 3.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);

    GLfloat patch[4][4][3];
    uint32_t seed = 0xb33f;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = -1.5f + (float)i;
            patch[i][j][1] = -1.5f + (float)j;
            patch[i][j][2] = scene_rand_range(&seed, -1.2f, 1.2f);
        }
    static const GLfloat colours[2][2][4] = { { { 1, 0.2f, 0.1f, 1 }, { 1, 0.9f, 0.1f, 1 } },
                                              { { 0.1f, 0.3f, 1, 1 }, { 0.2f, 1, 0.6f, 1 } } };
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colours[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(16, 0.0f, 1.0f, 12, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 12);
    glDisable(GL_MAP2_COLOR_4);

    /* The grid lines, a little in front, on a coarser grid. */
    glColor3f(0.05f, 0.05f, 0.05f);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.02f);
    glMapGrid2d(8, 0.0, 1.0, 6, 0.0, 1.0);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glPopMatrix();
    glDisable(GL_MAP2_VERTEX_3);

    /* A rational 3 x 2 patch above, AUTO_NORMAL on, reversed v domain, its own colour map. */
    static const GLdouble rational[3][2][4] = {
        { { -1.0, -0.5, 1.6, 1.0 }, { -1.0, 0.5, 1.6, 1.0 } },
        { { 0.0, -0.35, 1.6, 0.7 }, { 0.0, 0.35, 2.3, 0.7 } },
        { { 1.0, -0.5, 1.6, 1.0 }, { 1.0, 0.5, 1.6, 1.0 } },
    };
    static const GLfloat rcolours[2][2][4] = { { { 1, 1, 1, 1 }, { 0.8f, 0.2f, 0.9f, 1 } },
                                               { { 0.9f, 0.6f, 0.2f, 1 }, { 0.2f, 0.8f, 0.9f, 1 } } };
    glMap2d(GL_MAP2_VERTEX_4, 0.0, 1.0, 8, 3, 1.0, -1.0, 4, 2, &rational[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 1.0f, -1.0f, 4, 2, &rcolours[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(10, 0.0f, 1.0f, 6, 1.0f, -1.0f);
    glEvalMesh2(GL_FILL, 0, 10, 0, 6);
    glDisable(GL_MAP2_COLOR_4);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPointSize(3.0f);
    glEvalMesh2(GL_POINT, 0, 10, 0, 6);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_DEPTH_TEST);
}

const struct scene scene_eval_bezier_surface = {
    "eval_bezier_surface",
    "2D evaluators: bicubic patch coloured by a MAP2_COLOR_4 map, glEvalMesh2 FILL and LINE; rational patch with AUTO_NORMAL",
    200, 160, OSMESA_RGBA, 24, 0, 0, draw, 0, NULL,
};
