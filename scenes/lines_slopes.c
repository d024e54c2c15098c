/* lines_slopes.c — 1-px lines at every slope (a fan of 72 directions) from a pixel centre, smooth colour. */
#include "scene.h"
#include <stddef.h>
#include <math.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glBegin(GL_LINES);
    for (int i = 0; i < 72; i++) {
        const float a = (float)i * (6.2831853f / 72.0f) + 0.01f;
        glColor3f(1, 1, 1);
        glVertex2f(64.5f + 6.0f * cosf(a), 64.5f + 6.0f * sinf(a));
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.2f);
        glVertex2f(64.5f + 60.3f * cosf(a), 64.5f + 60.3f * sinf(a));
    }
    glEnd();
}

const struct scene scene_lines_slopes = {
    "lines_slopes", "1-px lines at 72 slopes with smooth colour", 128, 128, OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
