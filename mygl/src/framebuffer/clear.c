/*
 * clear.c — glClear, honouring the scissor and the masks as st_Clear on llvmpipe does
 * (llvmpipe-fragment-facts §5).  llvmpipe cannot clear a sub-rectangle, so a buffer is cleared by
 * drawing a quad when the scissor does not cover the buffer, when its colour mask is partial, or when
 * the stencil write mask is partial; depth cleared together with a quad-cleared stencil goes by quad
 * too.  The paths store the same colour and stencil, but depth differs:
 *   full clear (Z24/Z16): lrint((double)d * (2^bits - 1)), in double;
 *   quad clear: zq = (float)(d*2 - 1) (double arithmetic), z = zq*0.5f + 0.5f, then the fragment
 *   conversion of the depth stage.
 * Colour: RNE(clamp01(c) * 255); stencil: (clear & wmask) | (old & ~wmask).  Skipped: colour with mask
 * 0000, depth with glDepthMask(GL_FALSE), stencil with write mask 0.  The accumulation buffer is
 * cleared over the scissored area too (accum.c).
 */
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "fragment/fragment.h"
#include "framebuffer/accum.h"
#include "framebuffer/color_wide.h"
#include "framebuffer/deferred_clear.h"
#include "framebuffer/fill32.h"

#include <math.h>
#include <string.h>

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

static uint32_t quad_clear_depth(const struct framebuffer *fb, double d)
{
    const float zq = (float)(d * 2.0 - 1.0);
    const float z = zq * 0.5f + 0.5f;
    return fb->depth_bits == 16 ? fragment_z_to_z16(z) : fragment_z_to_z24(z);
}

/* GL_UNSIGNED_SHORT, GL_FLOAT and 565 buffers: the clear colour packed once (color_wide.c: 16 bits
 * round ties up, float keeps it unclamped), then stored under the colour mask. */
static void clear_wide(struct framebuffer *fb, const float color[4], const GLboolean *cm, const int r[4])
{
    uint32_t raw[4];
    color_wide_clear_raw(fb, color, raw);
    const unsigned char mask[4] = { cm[0] != 0, cm[1] != 0, cm[2] != 0, cm[3] != 0 };
    for (int y = r[1]; y < r[3]; y++)
        for (int x = r[0]; x < r[2]; x++)
            color_wide_store_raw(fb, (size_t)y * (size_t)fb->width + (size_t)x, raw, mask);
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
    bitmap_cache_flush(ctx);
    struct framebuffer *fb = &ctx->fb;
    if (!fb->color || ctx->feedback.render_mode != GL_RENDER)
        return;   /* glClear does nothing in feedback and selection modes (as Mesa's _mesa_Clear) */
    framebuffer_sync_draws(fb);   /* the queued triangles see the buffers as they were */
    const struct fragops_state *o = &ctx->ops;
    int r[4];
    fragment_scissor_rect(ctx, r);
    const bool scissored = !fragment_scissor_covers_buffer(ctx);
    if (r[0] >= r[2] || r[1] >= r[3])
        return;
    const size_t w = (size_t)fb->width;

    const GLboolean *cm = o->color_mask;
    const unsigned wmask = o->stencil[0].write_mask & 0xffu;
    const bool clear_color = (mask & GL_COLOR_BUFFER_BIT) && (cm[0] || cm[1] || cm[2] || cm[3]);
    const bool clear_stencil = (mask & GL_STENCIL_BUFFER_BIT) && fb->stencil && wmask != 0;
    const bool clear_depth = (mask & GL_DEPTH_BUFFER_BIT) && fb->depth && ctx->fragment.depth_mask;
    const bool stencil_quad = clear_stencil && (scissored || wmask != 0xffu);
    /* Whole-buffer clears of RGBA8 colour and of depth are deferred (deferred_clear.h); a partial one
     * first fills what earlier deferred clears still owe. */
    const bool defer_color = clear_color && fb->color_type == FB_COLOR_UNORM8 && cm[0] && cm[1] && cm[2] && cm[3] &&
                             !scissored;
    const bool defer_depth = clear_depth && !scissored && !stencil_quad;
    if ((clear_color && !defer_color) || (clear_depth && !defer_depth))
        framebuffer_resolve(fb);

    if (clear_color && fb->color_type != FB_COLOR_UNORM8) {
        clear_wide(fb, ctx->clear.color, cm, r);
    } else if (clear_color) {
        unsigned char px[4];
        for (int k = 0; k < 4; k++)
            px[k] = float_to_unorm8(clampf01(ctx->clear.color[k]));
        if (cm[0] && cm[1] && cm[2] && cm[3]) {
            uint32_t v;
            memcpy(&v, px, 4);
            if (defer_color)
                framebuffer_defer_clear(fb, FB_PENDING_COLOR, v, 0);
            else if (r[0] == 0 && (size_t)r[2] == w)     /* whole rows: one run */
                fill32((uint32_t *)(void *)(fb->color + (size_t)r[1] * w * 4), v, (size_t)(r[3] - r[1]) * w);
            else
                for (int y = r[1]; y < r[3]; y++)
                    fill32((uint32_t *)(void *)(fb->color + ((size_t)y * w + (size_t)r[0]) * 4), v,
                           (size_t)(r[2] - r[0]));
        } else {
            for (int y = r[1]; y < r[3]; y++) {
                unsigned char *row = fb->color + ((size_t)y * w + (size_t)r[0]) * 4;
                for (int x = r[0]; x < r[2]; x++, row += 4)
                    for (int k = 0; k < 4; k++)
                        if (cm[k])
                            row[k] = px[k];
            }
        }
    }

    if (clear_depth) {
        const double d = ctx->clear.depth;
        uint32_t z;
        if (scissored || stencil_quad) {
            z = quad_clear_depth(fb, d);
        } else {
            const uint32_t max = framebuffer_depth_max(fb);
            z = (uint32_t)lrint(d * (double)max);
        }
        if (defer_depth)
            framebuffer_defer_clear(fb, FB_PENDING_DEPTH, 0, z);
        else if (r[0] == 0 && (size_t)r[2] == w)
            fill32(fb->depth + (size_t)r[1] * w, z, (size_t)(r[3] - r[1]) * w);
        else
            for (int y = r[1]; y < r[3]; y++)
                fill32(fb->depth + (size_t)y * w + (size_t)r[0], z, (size_t)(r[2] - r[0]));
    }
    if (clear_stencil) {
        const unsigned v = (unsigned)o->clear_stencil & 0xffu;
        for (int y = r[1]; y < r[3]; y++) {
            uint8_t *row = fb->stencil + (size_t)y * w;
            if (wmask == 0xffu) {
                memset(row + r[0], (int)v, (size_t)(r[2] - r[0]));
                continue;
            }
            for (int x = r[0]; x < r[2]; x++)
                row[x] = (uint8_t)((v & wmask) | (row[x] & ~wmask));
        }
    }
    if ((mask & GL_ACCUM_BUFFER_BIT) && fb->accum)
        accum_clear(ctx, r);
    ctx->fb_needs_flush = true;
}
