/* quads_merged_batch — DELIBERATELY tests llvmpipe facts §8 item 4.  Consecutive glBegin(GL_QUADS)
 * blocks are merged into one draw; if any quad of the draw needs clipping, llvmpipe splits every quad
 * of it along v1-v3 instead of v0-v2.  Left: two visible quads, then a quad off the right of the view
 * in the same batch.  Middle: the same, but glFlush before the off-screen quad.  Right: a GL_TRIANGLES
 * block in between instead.  Corner colours make the diagonal obvious. */
#include "scene.h"

static void quad(float x, float y, float s)
{
    glColor3f(1, 0, 0); glVertex2f(x, y);
    glColor3f(0, 1, 0); glVertex2f(x + s, y);
    glColor3f(0, 0, 1); glVertex2f(x + s, y + s);
    glColor3f(1, 1, 1); glVertex2f(x, y + s);
}

static void visible_pair(float x)
{
    glBegin(GL_QUADS);
    quad(x, 6.0f, 30.0f);
    glEnd();
    glBegin(GL_QUADS);
    quad(x, 44.0f, 30.0f);
    glEnd();
}

static void offscreen_quad(void)
{
    glBegin(GL_QUADS);
    quad(150.0f, 30.0f, 40.0f); /* straddles x = 160, the right edge */
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 160.0, 0.0, 80.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    visible_pair(4.0f); /* merged with the clipped quad */
    offscreen_quad();
    glFlush();

    visible_pair(46.0f); /* separated by glFlush */
    glFlush();
    offscreen_quad();
    glFlush();

    visible_pair(88.0f); /* separated by another primitive type */
    glBegin(GL_TRIANGLES);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(124.0f, 2.0f); glVertex2f(130.0f, 2.0f); glVertex2f(127.0f, 8.0f);
    glEnd();
    offscreen_quad();
}

const struct scene scene_quads_merged_batch = {
    .name = "quads_merged_batch",
    .summary = "deliberate: a clipped quad in the same GL_QUADS batch flips the diagonal of visible ones",
    .width = 160, .height = 80,
    .draw = draw,
};
