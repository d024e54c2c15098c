/* sliver_subpixel — 1:1 orthographic: a fan of 100-px slivers 0.3 px and 0.05 px wide at 24 angles,
 * a 16x16 grid of 0.4-px triangles stepped by 1/16 px (only some cover a pixel centre), and nearly
 * collinear triangles.  Presses on 1/256-px snapping (round to even), the 64-bit edge functions and the
 * fill rule where coverage hangs on one sample. */
#include "scene.h"
#include <math.h>

static void sliver(float x, float y, float angle, float len, float width)
{
    float dx = cosf(angle), dy = sinf(angle);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(x, y);
    glColor3f(1.0f, 0.3f, 0.0f); glVertex2f(x + len * dx, y + len * dy);
    glColor3f(0.0f, 0.6f, 1.0f); glVertex2f(x + len * dx - width * dy, y + len * dy + width * dx);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 192.0, 0.0, 128.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 24; ++i) {
        float a = 0.0654498f * (float)i; /* 0 .. 86 degrees */
        sliver(2.3f, 2.7f, a, 120.0f, 0.3f);
        sliver(70.1f + 0.5f * (float)i, 4.2f, a + 0.02f, 100.0f, 0.05f);
    }
    for (int j = 0; j < 16; ++j) {
        for (int i = 0; i < 16; ++i) {
            float x = 130.0f + 3.0f * (float)i + (float)i / 16.0f;
            float y = 60.0f + 3.0f * (float)j + (float)j / 16.0f;
            glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(x, y);
            glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(x + 0.4f, y + 0.05f);
            glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(x + 0.1f, y + 0.4f);
        }
    }
    for (int i = 0; i < 12; ++i) { /* nearly collinear: the middle vertex off the line by i/64 px */
        float y = 8.0f + 4.0f * (float)i;
        glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(130.0f, y);
        glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(186.0f, y + 2.5f);
        glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(158.0f, y + 1.25f + (float)i / 64.0f);
    }
    glEnd();
}

const struct scene scene_sliver_subpixel = {
    .name = "sliver_subpixel",
    .summary = "0.3/0.05-px slivers, 0.4-px triangles at 1/16-px steps, nearly collinear triangles",
    .width = 192, .height = 128,
    .draw = draw,
};
