/* frag_blend_equations — glBlendEquation ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX with several factor
 * pairs, glBlendFuncSeparate with different alpha factors, and overlapping translucent triangles. */
#include "frag_common.h"

static void draw(void)
{
    static const GLenum eqs[5] = { GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX };
    static const GLenum pairs[4][4] = {
        { GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO },
        { GL_ONE, GL_ONE, GL_SRC_ALPHA, GL_DST_ALPHA },
        { GL_DST_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_DST_ALPHA, GL_ONE },
        { GL_CONSTANT_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_ZERO, GL_CONSTANT_ALPHA },
    };
    uint32_t seed = 4242;
    glClearColor(0.4f, 0.4f, 0.4f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    frag_ortho(200, 160);
    glEnable(GL_BLEND);
    glBlendColor(0.7f, 0.2f, 0.5f, 0.6f);
    for (int e = 0; e < 5; e++)
        for (int p = 0; p < 4; p++) {
            glBlendEquation(eqs[e]);
            glBlendFuncSeparate(pairs[p][0], pairs[p][1], pairs[p][2], pairs[p][3]);
            const float x = 40.0f * (float)e, y = 40.0f * (float)p;
            for (int k = 0; k < 3; k++)
                frag_tri(x + scene_rand_range(&seed, 0, 20), y + scene_rand_range(&seed, 0, 15),
                         x + scene_rand_range(&seed, 20, 40), y + scene_rand_range(&seed, 0, 20),
                         x + scene_rand_range(&seed, 5, 35), y + scene_rand_range(&seed, 25, 40),
                         scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1), scene_rand_range(&seed, 0, 1),
                         scene_rand_range(&seed, 0, 1));
        }
}

const struct scene scene_frag_blend_equations = {
    .name = "frag_blend_equations", .summary = "blend equations x factor pairs, separate alpha factors",
    .width = 200, .height = 160, .depth_bits = 0, .draw = draw,
};
