/* frag_stencil_outline — the classic stencil outline: shapes write 1 into the stencil buffer, then
 * larger copies are drawn only where the stencil is not 1 (NOTEQUAL), leaving a rim; INCR/DECR and
 * INVERT ops and a partial write mask join in. */
#include "frag_common.h"

static void star(float cx, float cy, float r, float s)
{
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 10; i++) {
        const float a = (float)i * 0.6283185f;
        const float rr = (i & 1) ? r * 0.45f * s : r * s;
        glVertex2f(cx + rr * __builtin_cosf(a), cy + rr * __builtin_sinf(a));
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    frag_ortho(160, 120);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.9f, 0.8f, 0.2f);
    star(50, 60, 40, 1.0f);
    glColor3f(0.2f, 0.7f, 0.9f);
    star(115, 55, 35, 1.0f);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1, 0.2f, 0.2f);
    star(50, 60, 40, 1.18f);
    star(115, 55, 35, 1.2f);
    /* counting overlaps with INCR and a masked INVERT */
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColorMask(0, 0, 0, 0);
    for (int i = 0; i < 4; i++)
        frag_flat_quad(10 + 12 * i, 95, 70 + 12 * i, 115, 0, 0, 0, 1);
    glStencilMask(0x02);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    frag_flat_quad(30, 90, 130, 118, 0, 0, 0, 1);
    glStencilMask(0xff);
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int k = 1; k <= 6; k++) {
        glStencilFunc(GL_EQUAL, k, 0xff);
        frag_flat_quad(0, 88, 160, 120, (float)(k & 1), (float)((k >> 1) & 1), (float)((k >> 2) & 1), 1);
    }
}

const struct scene scene_frag_stencil_outline = {
    .name = "frag_stencil_outline", .summary = "stencil REPLACE then NOTEQUAL outlines, INCR counts, masked INVERT",
    .width = 160, .height = 120, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
