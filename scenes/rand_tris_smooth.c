/* rand_tris_smooth — 3000 seeded random smooth triangles in a box seen through gluPerspective from a
 * rotated camera, 24-bit depth with GL_LESS, many of them crossing the side planes.  Presses on
 * everything at once: transform, clipping, snapping, the fill rule, perspective colour, Z24. */
#include "scene.h"

static void rand_fill(uint32_t *seed, float *out, int n, float lo, float hi)
{
    for (int i = 0; i < n; ++i)
        out[i] = scene_rand_range(seed, lo, hi);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, 1.0, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(33.0f, 1.0f, 0.7f, -0.2f);
    uint32_t seed = 20240601u;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3000; ++i) {
        float centre[3], v[3], rgb[3];
        rand_fill(&seed, centre, 3, -2.8f, 2.8f);
        for (int k = 0; k < 3; ++k) {
            rand_fill(&seed, v, 3, -0.45f, 0.45f);
            rand_fill(&seed, rgb, 3, 0.0f, 1.0f);
            glColor3fv(rgb);
            glVertex3f(centre[0] + v[0], centre[1] + v[1], centre[2] + v[2]);
        }
    }
    glEnd();
}

const struct scene scene_rand_tris_smooth = {
    .name = "rand_tris_smooth",
    .summary = "3000 seeded random smooth triangles, perspective, depth 24",
    .width = 256, .height = 256, .depth_bits = 24,
    .draw = draw,
};
