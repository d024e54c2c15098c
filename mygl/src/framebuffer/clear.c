/*
 * clear.c — glClear for colour and depth (scissor and masks arrive with the fragment operations).
 * A full clear packs values on the CPU as llvmpipe does (llvmpipe-fragment-facts §5): colour
 * rne(clamp01(c) * 255); depth lrint(d * (2^bits - 1)) in double.
 */
#include "context/context.h"
#include "fragment/fragment.h"

#include <math.h>
#include <string.h>

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

GLAPI void GLAPIENTRY glClear(GLbitfield mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                             GL_ACCUM_BUFFER_BIT;
    if (mask & ~known) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    struct framebuffer *fb = &ctx->fb;
    if (!fb->color)
        return;
    const size_t n = (size_t)fb->width * (size_t)fb->height;

    if (mask & GL_COLOR_BUFFER_BIT) {
        unsigned char px[4];
        for (int k = 0; k < 4; k++)
            px[k] = float_to_unorm8(clampf01(ctx->clear.color[k]));
        uint32_t word;
        memcpy(&word, px, 4);
        uint32_t *dst = (uint32_t *)(void *)fb->color;
        for (size_t i = 0; i < n; i++)
            dst[i] = word;
    }
    if ((mask & GL_DEPTH_BUFFER_BIT) && fb->depth && ctx->fragment.depth_mask) {
        const double d = ctx->clear.depth;
        const uint32_t max = framebuffer_depth_max(fb);
        const uint32_t z = d == 1.0 ? max : (uint32_t)lrint(d * (double)max);
        for (size_t i = 0; i < n; i++)
            fb->depth[i] = z;
    }
    if ((mask & GL_STENCIL_BUFFER_BIT) && fb->stencil)
        memset(fb->stencil, 0, n);
    ctx->fb_needs_flush = true;
}
