/* frag_scissor_draw — drawing under moving scissor rectangles, including ones partly outside the
 * buffer, empty ones and one larger than the buffer; perspective triangles with depth. */
#include "frag_common.h"

static void draw(void)
{
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    uint32_t seed = 5150;
    for (int i = 0; i < 60; i++) {
        if (i % 5 == 0)
            glScissor((int)scene_rand_range(&seed, -40, 170), (int)scene_rand_range(&seed, -40, 130),
                      (int)scene_rand_range(&seed, 0, 120), (int)scene_rand_range(&seed, 0, 90));
        if (i == 30)
            glScissor(-5, -5, 500, 500);
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 3; v++) {
            glColor3f(scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1));
            glVertex3f(scene_rand_range(&seed, -3, 3), scene_rand_range(&seed, -2, 2), scene_rand_range(&seed, -2, 2));
        }
        glEnd();
    }
}

const struct scene scene_frag_scissor_draw = {
    .name = "frag_scissor_draw", .summary = "triangles through changing scissor boxes",
    .width = 160, .height = 120, .depth_bits = 24, .draw = draw,
};
