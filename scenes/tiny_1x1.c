/* tiny_1x1 — a 1x1 buffer.  Its one pixel centre is covered by a large smooth triangle, then tested
 * against a nearer triangle that misses the centre by 1/256 px, a farther one that covers it, and a
 * nearer one whose edge runs exactly through the centre (left edge: covered).  Presses on the smallest
 * framebuffer, the viewport transform at W = H = 1 and the fill rule at a single sample. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.1f, 0.3f); glVertex3f(-3.0f, -2.0f, 0.0f);
    glColor3f(0.2f, 0.8f, 0.1f); glVertex3f(4.0f, -1.0f, 0.2f);
    glColor3f(0.1f, 0.3f, 0.7f); glVertex3f(0.2f, 5.0f, -0.1f);
    /* nearer, but its right edge x = 0.5 - 1/256 misses the centre */
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-2.0f, -2.0f, 0.9f);
    glVertex3f(0.49609375f, -2.0f, 0.9f); glVertex3f(0.49609375f, 3.0f, 0.9f);
    /* farther: fails GL_LESS */
    glColor3f(0.0f, 0.0f, 0.0f); glVertex3f(-2.0f, -2.0f, -0.9f);
    glVertex3f(3.0f, -2.0f, -0.9f); glVertex3f(0.5f, 3.0f, -0.9f);
    /* nearer, left edge exactly on x = 0.5: covers the centre */
    glColor3f(0.3f, 0.6f, 0.45f); glVertex3f(0.5f, -1.0f, 0.5f);
    glColor3f(0.7f, 0.2f, 0.35f); glVertex3f(3.0f, 0.5f, 0.5f);
    glColor3f(0.1f, 0.9f, 0.65f); glVertex3f(0.5f, 2.0f, 0.5f);
    glEnd();
}

const struct scene scene_tiny_1x1 = {
    .name = "tiny_1x1",
    .summary = "1x1 buffer: depth-tested triangles missing/hitting the single pixel centre",
    .width = 1, .height = 1, .depth_bits = 24,
    .draw = draw,
};
