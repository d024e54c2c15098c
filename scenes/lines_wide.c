/* lines_wide.c — wide aliased lines, widths 1..10 (and fractional widths), x- and y-major. */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 200, -1, 1);
    for (int w = 1; w <= 10; w++) {
        glLineWidth((float)w + (w % 3 == 0 ? 0.4f : 0.0f));
        glBegin(GL_LINES);
        glColor3f(1, 0.1f * (float)w, 0);
        glVertex2f(5.3f, 8.0f + 18.0f * (float)w);
        glColor3f(0, 0.1f * (float)w, 1);
        glVertex2f(95.7f, 12.4f + 18.5f * (float)w);
        glColor3f(0.2f, 1, 0.1f * (float)w);
        glVertex2f(108.0f + 8.7f * (float)w, 6.2f);
        glColor3f(1, 1, 1);
        glVertex2f(112.3f + 7.9f * (float)w, 190.1f);
        glEnd();
    }
}

const struct scene scene_lines_wide = {
    "lines_wide", "wide aliased lines of widths 1 to 10", 200, 200, OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
