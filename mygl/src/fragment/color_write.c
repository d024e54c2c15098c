/*
 * color_write.c — the end of the fragment path for the RGBA8 buffer, as llvmpipe's blend code does it
 * (llvmpipe-facts §4, llvmpipe-fragment-facts §5):
 *   1. src8 = RNE(min(c,1) * 255) per channel;
 *   2. the logic op on bytes (it overrides blending when both are on), or blending in 8-bit integers:
 *      term = mulnorm(x, factor), mulnorm(a,b) = ((t + (t >> 8)) + 128) >> 8 with t = a*b; ADD
 *      saturates at 255, the subtractions at 0, MIN/MAX use the unweighted colours; the constant
 *      colour is RNE(clamp01(c) * 255); SRC_ALPHA_SATURATE is min(As, 255 - Ad) for RGB, 255 for A;
 *   3. per channel, out = mask ? result : dst.
 * Every factor pair with every equation was measured against OSMesa: 0 of 11 091 968 channels.
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "rasterize/span_kernels.h"
#include "framebuffer/color_wide.h"
#include "fragment/logic_op.h"

static inline int mulnorm(int a, int b)
{
    const int t = a * b;
    return ((t + (t >> 8)) + 128) >> 8;
}

static inline int blend_factor(GLenum f, int ch, const unsigned char *s, const unsigned char *d,
                               const unsigned char *k)
{
    switch (f) {
    case GL_ZERO:                     return 0;
    case GL_ONE:                      return 255;
    case GL_SRC_COLOR:                return s[ch];
    case GL_ONE_MINUS_SRC_COLOR:      return 255 - s[ch];
    case GL_DST_COLOR:                return d[ch];
    case GL_ONE_MINUS_DST_COLOR:      return 255 - d[ch];
    case GL_SRC_ALPHA:                return s[3];
    case GL_ONE_MINUS_SRC_ALPHA:      return 255 - s[3];
    case GL_DST_ALPHA:                return d[3];
    case GL_ONE_MINUS_DST_ALPHA:      return 255 - d[3];
    case GL_CONSTANT_COLOR:           return k[ch];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255 - k[ch];
    case GL_CONSTANT_ALPHA:           return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255 - k[3];
    case GL_SRC_ALPHA_SATURATE:
        if (ch == 3)
            return 255;
        return s[3] < 255 - d[3] ? s[3] : 255 - d[3];
    default:                          return 0;
    }
}

static inline int blend_channel(GLenum eq, GLenum fs, GLenum fd, int ch, const unsigned char *s,
                                const unsigned char *d, const unsigned char *k)
{
    int r;
    switch (eq) {
    case GL_MIN: return s[ch] < d[ch] ? s[ch] : d[ch];
    case GL_MAX: return s[ch] > d[ch] ? s[ch] : d[ch];
    default: break;
    }
    const int st = mulnorm(s[ch], blend_factor(fs, ch, s, d, k));
    const int dt = mulnorm(d[ch], blend_factor(fd, ch, s, d, k));
    switch (eq) {
    case GL_FUNC_SUBTRACT:         r = st - dt; return r < 0 ? 0 : r;
    case GL_FUNC_REVERSE_SUBTRACT: r = dt - st; return r < 0 ? 0 : r;
    default:                       r = st + dt; return r > 255 ? 255 : r;
    }
}

static void write_color_rgba8(struct gl_context *ctx, struct span *sp)
{
    struct framebuffer *fb = &ctx->fb;
    const struct fragops_state *o = &ctx->ops;
    unsigned char *row = fb->color + ((size_t)sp->y * (size_t)fb->width + (size_t)sp->x) * 4;
    const float *c[4] = {
        sp->attr[VARY_COLOR0 + 0], sp->attr[VARY_COLOR0 + 1], sp->attr[VARY_COLOR0 + 2],
        sp->attr[VARY_COLOR0 + 3],
    };
    const GLboolean *mask = o->color_mask;
    const bool all = mask[0] && mask[1] && mask[2] && mask[3];
    if ((!mask[0] && !mask[1] && !mask[2] && !mask[3]) || ctx->misc.draw_buffer == GL_NONE)
        return;   /* nothing to write (glColorMask all off, or glDrawBuffer(GL_NONE)) */
    const bool logic = o->color_logic_op;
    const bool blend = !logic && o->blend;
    unsigned char k[4];
    for (int ch = 0; ch < 4; ch++) {
        const float v = o->blend_color[ch];
        k[ch] = float_to_unorm8(v > 0.0f ? v : 0.0f);
    }
    /* src8 of every fragment, in one pass (span_kernels.c) */
    uint8_t src8[SPAN_MAX * 4];
    SPAN_KERNEL(span_to_rgba8)(c[0], c[1], c[2], c[3], sp->count, src8);
    if (all && !logic && !blend) {
        SPAN_KERNEL(span_store_rgba8)(src8, sp->live, sp->count, row);
        return;
    }
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        unsigned char *dst = row + (size_t)i * 4;
        const unsigned char *s = src8 + (size_t)i * 4;
        unsigned char r[4];
        if (logic) {
            for (int ch = 0; ch < 4; ch++)
                r[ch] = (unsigned char)logic_op_bits(o->logic_op, s[ch], dst[ch], 255u);
        } else if (blend) {
            for (int ch = 0; ch < 3; ch++)
                r[ch] = (unsigned char)blend_channel(o->blend_eq_rgb, o->blend_src_rgb, o->blend_dst_rgb, ch,
                                                     s, dst, k);
            r[3] = (unsigned char)blend_channel(o->blend_eq_a, o->blend_src_a, o->blend_dst_a, 3, s, dst, k);
        } else {
            for (int ch = 0; ch < 4; ch++)
                r[ch] = s[ch];
        }
        if (all) {
            for (int ch = 0; ch < 4; ch++)
                dst[ch] = r[ch];
        } else {
            for (int ch = 0; ch < 4; ch++)
                if (mask[ch])
                    dst[ch] = r[ch];
        }
    }
}

/* The buffer's type picks the path once per span: RGBA8 above; 565 is blended like RGBA8 on its
 * 8-bit view and then truncated to 5/6 bits (llvmpipe packs its 8-bit result with shifts: measured,
 * RNE(c * 31) differs); GL_UNSIGNED_SHORT and GL_FLOAT in color_write_wide.c. */
void fragment_write_color(struct gl_context *ctx, struct span *sp)
{
    switch (ctx->fb.color_type) {
    case FB_COLOR_UNORM8:
        write_color_rgba8(ctx, sp);
        return;
    case FB_COLOR_B5G6R5:
        write_color_rgba8(ctx, sp);
        color_wide_b5g6r5_from_view(&ctx->fb, (size_t)sp->y * (size_t)ctx->fb.width + (size_t)sp->x,
                                    sp->count, sp->live);
        return;
    default:
        fragment_write_color_wide(ctx, sp);
        return;
    }
}
