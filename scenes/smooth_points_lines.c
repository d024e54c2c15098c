/* smooth_points_lines.c — GL_POINT_SMOOTH and GL_LINE_SMOOTH without blending: the quads' RGB is
 * written unmodified and the coverage lands in the stored alpha. */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    uint32_t seed = 31337;
    glEnable(GL_POINT_SMOOTH);
    for (int i = 0; i < 30; i++) {
        glPointSize(scene_rand_range(&seed, 0.5f, 12));
        glBegin(GL_POINTS);
        glColor4f(scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), 1, scene_rand_range(&seed, 0.2f, 1));
        glVertex2f(scene_rand_range(&seed, 0, 128), scene_rand_range(&seed, 0, 64));
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    for (int i = 0; i < 20; i++) {
        glLineWidth(scene_rand_range(&seed, 0.5f, 6));
        glBegin(GL_LINES);
        glColor4f(1, scene_rand_range(&seed, 0, 1), 0, scene_rand_range(&seed, 0.2f, 1));
        glVertex2f(scene_rand_range(&seed, 0, 128), scene_rand_range(&seed, 64, 128));
        glColor4f(0, scene_rand_range(&seed, 0, 1), 1, scene_rand_range(&seed, 0.2f, 1));
        glVertex2f(scene_rand_range(&seed, 0, 128), scene_rand_range(&seed, 64, 128));
        glEnd();
    }
}

const struct scene scene_smooth_points_lines = {
    "smooth_points_lines", "smooth points and lines without blending (coverage in alpha)", 128, 128, OSMESA_RGBA, 0, 0,
    0, draw, 0, NULL,
};
