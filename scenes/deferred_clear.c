/* deferred_clear — whole-buffer clears mixed with every kind of access that must see them: smooth
 * depth-tested triangles over part of the rows, a depth-only clear under a kept colour buffer, a
 * colour-only clear under a kept depth buffer, glReadPixels of rows nothing drew into and glDrawPixels
 * of what it read, a scissored clear, a line, glCopyPixels from untouched rows, and a clear to a depth of
 * 0.5 that a tilted triangle is half in front of, half behind.  Four stages draw in the lower-left
 * 96x80; the first three are read back (the lower rows only, so the upper ones still owe their clears)
 * and drawn into the other quarters at the end.  mygl stores a whole-buffer clear of colour or depth a
 * row at a time when first touched (framebuffer/deferred_clear.h): every pixel must be the one the
 * clears stored. */
#include "scene.h"

static void tri(float x0, float y0, float z0, float x1, float y1, float z1, float x2, float y2, float z2)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(x0, y0, z0);
    glColor3f(0.1f, 1.0f, 0.3f);
    glVertex3f(x1, y1, z1);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(x2, y2, z2);
    glEnd();
}

enum { W = 96, H = 80 };
static GLubyte stage[3][W * H * 4];

static void save_stage(int i)
{
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, stage[i]);
}

static void draw(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0 * W, 0.0, 2.0 * H, -1.0, 1.0);   /* window depth = (1 - z) / 2: larger z is nearer */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* colour and depth cleared; a triangle in rows 50..70 */
    glClearColor(0.3f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tri(5.0f, 50.0f, 0.5f, 40.0f, 52.0f, 0.5f, 20.0f, 70.0f, 0.5f);
    /* depth only: the colour stays; a triangle behind the first one still passes */
    glClear(GL_DEPTH_BUFFER_BIT);
    tri(10.0f, 45.0f, -0.5f, 50.0f, 48.0f, -0.5f, 30.0f, 66.0f, -0.5f);

    /* read rows nothing drew into, draw them back elsewhere */
    GLubyte block[8 * 8 * 4];
    glReadPixels(70, 20, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glDisable(GL_DEPTH_TEST);
    glRasterPos2f(60.0f, 60.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glEnable(GL_DEPTH_TEST);
    save_stage(0);

    /* colour only, the depth buffer kept: a triangle at the kept depths' far side fails where the
     * second triangle wrote depth */
    glClearColor(0.1f, 0.4f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(0.0f, 40.0f, -0.6f, 60.0f, 44.0f, -0.6f, 28.0f, 62.0f, -0.6f);
    /* a scissored clear of a rectangle across owed and drawn rows */
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 30, 40, 30);
    glClearColor(0.9f, 0.9f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    save_stage(1);

    /* both cleared again; a line (the general path), then a triangle */
    glClearColor(0.2f, 0.2f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex3f(2.0f, 30.5f, 0.0f);
    glVertex3f(90.0f, 35.5f, 0.0f);
    glEnd();
    tri(50.0f, 10.0f, 0.0f, 90.0f, 14.0f, 0.0f, 70.0f, 40.0f, 0.0f);

    /* colour cleared; copy untouched rows over a drawn triangle */
    glClearColor(0.6f, 0.3f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(4.0f, 20.0f, 0.2f, 30.0f, 22.0f, 0.2f, 16.0f, 34.0f, 0.2f);
    glDisable(GL_DEPTH_TEST);
    glRasterPos2f(10.0f, 24.0f);   /* a stripe of the clear colour across the triangle */
    glCopyPixels(0, 72, 20, 6, GL_COLOR);
    glEnable(GL_DEPTH_TEST);
    save_stage(2);

    /* depth cleared to 0.5: a tilted triangle is in front on one side, behind on the other */
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    tri(5.0f, 8.0f, 0.8f, 90.0f, 8.0f, -0.8f, 48.0f, 26.0f, 0.0f);
    glClearDepth(1.0);

    glDisable(GL_DEPTH_TEST);
    static const float at[3][2] = { { 0.0f, H }, { W, H }, { W, 0.0f } };
    for (int i = 0; i < 3; i++) {
        glRasterPos2f(at[i][0], at[i][1]);
        glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, stage[i]);
    }
}

const struct scene scene_deferred_clear = {
    .name = "deferred_clear",
    .summary = "whole-buffer clears against partial draws, reads, copies, scissored and depth-only clears",
    .width = 2 * W, .height = 2 * H, .depth_bits = 24,
    .draw = draw,
};
