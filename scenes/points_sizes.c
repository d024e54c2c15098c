/* points_sizes.c — aliased points of sizes 1 to 10 (and .5 sizes) at sub-pixel positions, plus
 * points whose centre is outside the viewport (dropped whole). */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 160, -1, 1);
    for (int s = 1; s <= 20; s++) {
        glPointSize(0.5f * (float)s + 0.5f);
        glBegin(GL_POINTS);
        for (int k = 0; k < 6; k++) {
            glColor3f(0.05f * (float)s, 0.15f * (float)k, 1.0f - 0.05f * (float)s);
            glVertex2f(6.0f + 25.0f * (float)k + 0.17f * (float)k + 0.5f * (float)(s & 1), 4.0f + 7.6f * (float)s + 0.13f * (float)k);
        }
        glEnd();
    }
    glPointSize(9);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(-0.5f, 80);
    glVertex2f(160.2f, 40);
    glVertex2f(2.0f, 158.9f);
    glEnd();
}

const struct scene scene_points_sizes = {
    "points_sizes", "aliased points of sizes 1-10 at sub-pixel positions, centre clipping", 160, 160, OSMESA_RGBA, 0, 0,
    0, draw, 0, NULL,
};
