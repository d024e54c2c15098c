/* lines_clipped.c — lines crossing the view volume's planes (x, y and z) in perspective, with smooth
 * colour and depth, so the clipper's new endpoints and their interpolated colours show. */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 6);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    uint32_t seed = 4242;
    glBegin(GL_LINES);
    for (int i = 0; i < 150; i++) {
        glColor3f(scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1));
        glVertex3f(scene_rand_range(&seed, -4, 4), scene_rand_range(&seed, -4, 4), scene_rand_range(&seed, -4, 3.5f));
        glColor3f(scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1));
        glVertex3f(scene_rand_range(&seed, -4, 4), scene_rand_range(&seed, -4, 4), scene_rand_range(&seed, -4, 3.5f));
    }
    glEnd();
}

const struct scene scene_lines_clipped = {
    "lines_clipped", "perspective lines clipped by the six frustum planes, with depth", 128, 128, OSMESA_RGBA, 24, 0, 0,
    draw, 0, NULL,
};
