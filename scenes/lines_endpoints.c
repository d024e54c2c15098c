/* lines_endpoints.c — lines whose endpoints lie on pixel centres, on integer (pixel corner)
 * coordinates, and half-way, in both directions, x- and y-major. */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 96, 0, 96, -1, 1);
    uint32_t seed = 7;
    glBegin(GL_LINES);
    for (int i = 0; i < 120; i++) {
        const float off = (i % 3 == 0) ? 0.5f : (i % 3 == 1) ? 0.0f : 0.25f;
        const float x0 = (float)(scene_rand_u32(&seed) % 90) + 3 + off, y0 = (float)(scene_rand_u32(&seed) % 90) + 3 + off;
        const float x1 = x0 + (float)(scene_rand_u32(&seed) % 13) - 6, y1 = y0 + (float)(scene_rand_u32(&seed) % 13) - 6;
        glColor3f(scene_rand_range(&seed, 0.2f, 1), scene_rand_range(&seed, 0.2f, 1), 0.5f);
        glVertex2f(x0, y0);
        glColor3f(0.1f, scene_rand_range(&seed, 0.2f, 1), 1);
        glVertex2f(x1, y1);
    }
    glEnd();
}

const struct scene scene_lines_endpoints = {
    "lines_endpoints", "short lines with endpoints on pixel centres, corners and quarter positions", 96, 96,
    OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
