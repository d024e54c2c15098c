/* lines_stipple.c — stippled strips, loops and separate lines with several patterns and factors,
 * including 0xFFFF (which does not enable the stipple stage) and wide stippled lines. */
#include "scene.h"
#include <stddef.h>
#include <math.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 160, -1, 1);
    glEnable(GL_LINE_STIPPLE);
    static const GLushort patterns[6] = { 0x0F0F, 0x00FF, 0xAAAA, 0x1C47, 0xFFFF, 0x8001 };
    uint32_t seed = 99;
    for (int i = 0; i < 24; i++) {
        glLineStipple(1 + i % 4, patterns[i % 6]);
        glLineWidth((float)(1 + (i / 8)));
        glBegin(i % 3 == 0 ? GL_LINE_STRIP : i % 3 == 1 ? GL_LINE_LOOP : GL_LINES);
        for (int k = 0; k < 4; k++) {
            glColor3f(scene_rand_range(&seed, 0.3f, 1), scene_rand_range(&seed, 0.3f, 1), scene_rand_range(&seed, 0.3f, 1));
            glVertex2f(scene_rand_range(&seed, -4, 164), scene_rand_range(&seed, -4, 164));
        }
        glEnd();
    }
}

const struct scene scene_lines_stipple = {
    "lines_stipple", "line stipple on strips, loops and lines, several patterns, factors and widths", 160, 160,
    OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
