/* rand_tris_flat — 5000 seeded random small flat-shaded triangles in 1:1 orthographic, no depth buffer,
 * both windings, positions with arbitrary sub-pixel fractions.  Presses on coverage alone: snapping,
 * edge functions and the fill rule over many thousands of edges, and flat colour from the last vertex. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 320.0, 0.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    uint32_t seed = 5000u;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 5000; ++i) {
        float x = scene_rand_range(&seed, -4.0f, 324.0f);
        float y = scene_rand_range(&seed, -4.0f, 204.0f);
        float size = scene_rand_range(&seed, 0.5f, 9.0f);
        for (int k = 0; k < 3; ++k) {
            float r = scene_rand_range(&seed, 0.0f, 1.0f);
            float g = scene_rand_range(&seed, 0.0f, 1.0f);
            float b = scene_rand_range(&seed, 0.0f, 1.0f);
            float dx = scene_rand_range(&seed, -size, size);
            float dy = scene_rand_range(&seed, -size, size);
            glColor3f(r, g, b);
            glVertex2f(x + dx, y + dy);
        }
    }
    glEnd();
}

const struct scene scene_rand_tris_flat = {
    .name = "rand_tris_flat",
    .summary = "5000 seeded random small flat triangles, 1:1 ortho, no depth buffer",
    .width = 320, .height = 200,
    .draw = draw,
};
