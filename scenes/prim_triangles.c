/* prim_triangles — GL_TRIANGLES of many shapes and both windings in one batch, smooth in the top half
 * and GL_FLAT in the bottom half (the colour of the last vertex).  Presses on the clockwise swap of
 * v0/v1 before plane setup, and on which vertex provokes the flat colour. */
#include "scene.h"
#include <math.h>

static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 10; ++i) {
        float cx = 20.3f + 40.0f * (float)(i % 5), cy = 18.7f + 37.0f * (float)(i / 5);
        float a = 0.61f * (float)i, r = 11.0f + (float)(i % 3) * 3.5f;
        float dir = (i % 2) ? -1.0f : 1.0f; /* odd triangles are clockwise */
        for (int k = 0; k < 3; ++k) {
            float t = a + dir * 2.0943951f * (float)k * (1.0f - 0.15f * (float)(i % 4));
            glColor3f(k == 0 ? 1.0f : 0.1f, k == 1 ? 1.0f : 0.15f, k == 2 ? 1.0f : 0.2f * (float)(i % 5));
            glVertex2f(cx + r * cosf(t), cy + r * sinf(t));
        }
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 150.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 75.0f, 0.0f);
    triangles();
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    triangles();
}

const struct scene scene_prim_triangles = {
    .name = "prim_triangles",
    .summary = "GL_TRIANGLES, CCW and CW, smooth (top) and flat (bottom)",
    .width = 200, .height = 150,
    .draw = draw,
};
