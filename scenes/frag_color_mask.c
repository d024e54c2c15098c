/* frag_color_mask — glColorMask in all 16 combinations for drawing, blending under a mask, and masked
 * colour clears (which llvmpipe does by drawing a quad). */
#include "frag_common.h"

static void draw(void)
{
    const float c0[4] = { 0.9f, 0.7f, 0.1f, 0.8f }, c1[4] = { 0.1f, 0.3f, 0.9f, 0.4f };
    glClearColor(0.3f, 0.5f, 0.7f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT);
    frag_ortho(160, 120);
    for (int m = 0; m < 16; m++) {
        glColorMask(m & 1, (m >> 1) & 1, (m >> 2) & 1, (m >> 3) & 1);
        const float x = 40.0f * (float)(m % 4), y = 30.0f * (float)(m / 4);
        frag_quad(x + 2, y + 2, x + 38, y + 28, c0, c1);
    }
    glColorMask(1, 0, 1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    frag_tri(10, 10, 150, 40, 70, 110, 1, 0.5f, 0.2f, 0.5f);
    glDisable(GL_BLEND);
    glColorMask(0, 1, 0, 1);
    glClearColor(0.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 70, 50, 40);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(1, 1, 1, 1);
}

const struct scene scene_frag_color_mask = {
    .name = "frag_color_mask", .summary = "glColorMask combinations for drawing, blending and clears",
    .width = 160, .height = 120, .depth_bits = 0, .draw = draw,
};
