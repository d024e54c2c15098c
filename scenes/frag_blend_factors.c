/* frag_blend_factors — every GL blend factor pair on a 15 x 15 grid (SRC_ALPHA_SATURATE as source
 * only... and as destination too, which Mesa accepts): each cell blends a shaded quad over a
 * shaded background, with a constant colour, so llvmpipe's 8-bit mulnorm arithmetic is pressed on. */
#include "frag_common.h"

static const GLenum factors[15] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE,
};

static void draw(void)
{
    const float d0[4] = { 0.9f, 0.2f, 0.1f, 0.3f }, d1[4] = { 0.1f, 0.5f, 0.9f, 0.9f };
    const float s0[4] = { 0.2f, 0.9f, 0.3f, 0.1f }, s1[4] = { 1.0f, 0.6f, 0.8f, 1.0f };
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    frag_ortho(240, 240);
    glBlendColor(0.3f, 0.55f, 0.8f, 0.45f);
    for (int i = 0; i < 15; i++)
        for (int j = 0; j < 15; j++) {
            const float x = 16.0f * (float)i, y = 16.0f * (float)j;
            glDisable(GL_BLEND);
            frag_quad(x, y, x + 16, y + 16, d0, d1);
            glEnable(GL_BLEND);
            glBlendFunc(factors[i], factors[j]);
            frag_quad(x + 1, y + 1, x + 15, y + 15, s0, s1);
        }
}

const struct scene scene_frag_blend_factors = {
    .name = "frag_blend_factors", .summary = "all 15 x 15 blend factor pairs, constant colour, 8-bit blending",
    .width = 240, .height = 240, .depth_bits = 0, .draw = draw,
};
