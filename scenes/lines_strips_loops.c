/* lines_strips_loops.c — line strips and loops (the closing segment), flat and smooth colour. */
#include "scene.h"
#include <stddef.h>
#include <math.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    for (int k = 0; k < 4; k++) {
        glShadeModel(k & 1 ? GL_FLAT : GL_SMOOTH);
        glBegin(k < 2 ? GL_LINE_LOOP : GL_LINE_STRIP);
        for (int i = 0; i < 7; i++) {
            const float a = (float)i * 0.897f + 0.3f * (float)k;
            const float r = 0.25f + 0.18f * (float)k + 0.05f * (float)(i & 1);
            glColor3f((float)(i % 3) * 0.5f, (float)((i + 1) % 3) * 0.5f, 1.0f - 0.12f * (float)i);
            glVertex2f(r * cosf(a) + 0.013f * (float)k, r * sinf(a) - 0.011f * (float)k);
        }
        glEnd();
    }
}

const struct scene scene_lines_strips_loops = {
    "lines_strips_loops", "line strips and loops, smooth and flat", 128, 128, OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
