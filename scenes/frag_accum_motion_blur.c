/* frag_accum_motion_blur — motion blur with the accumulation buffer: eight positions of a moving shape
 * accumulated with GL_LOAD/GL_ACCUM, a GL_MULT and GL_ADD, then GL_RETURN under a scissor. */
#include "frag_common.h"

static void draw(void)
{
    frag_ortho(160, 120);
    glClearAccum(0.1f, 0.0f, -0.2f, 0.5f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int i = 0; i < 8; i++) {
        glClearColor(0.05f, 0.05f, 0.15f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        const float dx = 10.0f * (float)i;
        frag_tri(10 + dx, 20, 60 + dx, 30 + 0.5f * dx, 30 + dx, 100, 1.0f, 0.8f, 0.2f, 1);
        frag_flat_quad(90, 10 + 8.0f * (float)i, 150, 30 + 8.0f * (float)i, 0.2f, 0.9f, 0.5f, 1);
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 0.125f);
    }
    glAccum(GL_MULT, 1.1f);
    glAccum(GL_ADD, 0.02f);
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 50, 40);
    glAccum(GL_RETURN, 1.6f);
    glDisable(GL_SCISSOR_TEST);
}

const struct scene scene_frag_accum_motion_blur = {
    .name = "frag_accum_motion_blur", .summary = "accumulation buffer motion blur: LOAD, ACCUM, MULT, ADD, RETURN",
    .width = 160, .height = 120, .depth_bits = 0, .accum_bits = 16, .draw = draw,
};
