/* frag_scissor_clear — scissored colour, depth and stencil clears (llvmpipe clears them by drawing a
 * quad, so the depth value differs from a full clear), partial stencil write masks, then depth- and
 * stencil-tested triangles that reveal the stored values. */
#include "frag_common.h"

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    frag_ortho(160, 120);
    glEnable(GL_SCISSOR_TEST);
    uint32_t seed = 99;
    for (int i = 0; i < 12; i++) {
        glScissor((int)scene_rand_range(&seed, -10, 150), (int)scene_rand_range(&seed, -10, 110),
                  (int)scene_rand_range(&seed, 5, 60), (int)scene_rand_range(&seed, 5, 50));
        glClearColor(scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), 1);
        glClearDepth(scene_rand_range(&seed, 0.3f, 0.7f));
        glClearStencil(i + 1);
        glStencilMask(i % 3 == 0 ? 0x0f : 0xff);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }
    glStencilMask(0xff);
    glDisable(GL_SCISSOR_TEST);
    /* A flat triangle at a depth right at the clear values: EQUAL passes only where it matches. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    for (int k = 0; k < 40; k++) {
        const float z = 1.0f - 2.0f * (0.3f + 0.01f * (float)k);
        glColor3f((float)(k % 5) * 0.25f, (float)(k % 7) * 0.15f, 1.0f - (float)k * 0.02f);
        glBegin(GL_QUADS);
        glVertex3f(0, 0, z); glVertex3f(160, 0, z); glVertex3f(160, 120, z); glVertex3f(0, 120, z);
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 4, 0xff);
    frag_flat_quad(0, 0, 160, 120, 1, 1, 1, 1);
    glDisable(GL_STENCIL_TEST);
}

const struct scene scene_frag_scissor_clear = {
    .name = "frag_scissor_clear", .summary = "scissored clears of colour, depth (quad-clear value) and stencil with write masks",
    .width = 160, .height = 120, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
