/* rand_clip — 1500 seeded random triangles given directly in clip space with glVertex4f (identity
 * matrices): x, y, z in [-2,2], w in [-0.4,2], so most vertices are outside some plane and many have
 * w < 0 or tiny w.  16-bit depth, GL_LEQUAL.  Presses on the clipper: trivial reject and accept, every
 * plane combination, NaN-free intersection math, and Z16 for the survivors. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.05f, 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    uint32_t seed = 0xC11Fu;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 4500; ++i) {
        float v[4], rgb[3];
        for (int k = 0; k < 3; ++k)
            v[k] = scene_rand_range(&seed, -2.0f, 2.0f);
        v[3] = scene_rand_range(&seed, -0.4f, 2.0f);
        for (int k = 0; k < 3; ++k)
            rgb[k] = scene_rand_range(&seed, 0.0f, 1.0f);
        glColor3fv(rgb);
        glVertex4fv(v);
    }
    glEnd();
}

const struct scene scene_rand_clip = {
    .name = "rand_clip",
    .summary = "1500 random clip-space triangles (glVertex4f, w in [-0.4,2]), depth 16 GL_LEQUAL",
    .width = 192, .height = 192, .depth_bits = 16,
    .draw = draw,
};
