/* frag_logic_ops — all 16 glLogicOp modes on a 4 x 4 grid over a smooth background, with blending also
 * enabled (the logic op must override it). */
#include "frag_common.h"

static void draw(void)
{
    const float b0[4] = { 0.1f, 0.8f, 0.3f, 0.6f }, b1[4] = { 0.9f, 0.2f, 0.7f, 0.2f };
    const float s0[4] = { 0.7f, 0.1f, 0.9f, 1.0f }, s1[4] = { 0.2f, 0.9f, 0.4f, 0.3f };
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    frag_ortho(160, 160);
    frag_quad(0, 0, 160, 160, b0, b1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_COLOR_LOGIC_OP);
    for (int op = 0; op < 16; op++) {
        glLogicOp(GL_CLEAR + op);
        const float x = 40.0f * (float)(op % 4), y = 40.0f * (float)(op / 4);
        frag_quad(x + 4, y + 4, x + 36, y + 36, s0, s1);
    }
    glDisable(GL_COLOR_LOGIC_OP);
    frag_flat_quad(60, 60, 100, 100, 1, 1, 1, 0.5f);   /* blending again */
}

const struct scene scene_frag_logic_ops = {
    .name = "frag_logic_ops", .summary = "16 logic ops over a gradient, overriding blending",
    .width = 160, .height = 160, .depth_bits = 0, .draw = draw,
};
