/*
 * color_write_wide.c — the end of the fragment path for OSMesa's GL_UNSIGNED_SHORT, GL_FLOAT and 565
 * buffers (framebuffer.h).  llvmpipe blends these formats in float, not in 8-bit integers
 * (docs/llvmpipe-measured.md, "Buffer types"):
 *   1. the source colour: clamped to [0, 1] for the unorm formats; for float buffers only when
 *      GL_CLAMP_FRAGMENT_COLOR is GL_TRUE (OSMesaColorClamp);
 *   2. the logic op on the stored integers (unorm formats; float buffers ignore it), or blending in
 *      float with the destination read back as float (s * (1/65535) for 16 bits); the constant
 *      colour is clamped for unorm formats;
 *   3. conversion to the storage (RNE(c * 65535) for 16 bits, the float itself), per-channel masks.
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "framebuffer/color_formats.h"
#include "framebuffer/color_wide.h"
#include "fragment/logic_op.h"

#include <string.h>

/* A blend factor in the units of `one`: 1.0f for float blending, 65535 for 16-bit integers held in
 * floats (exact: every value and 65535 - value is an integer below 2^24). */
static float blend_factor(GLenum f, int ch, const float *s, const float *d, const float *k, float one)
{
    switch (f) {
    case GL_ZERO:                     return 0.0f;
    case GL_ONE:                      return one;
    case GL_SRC_COLOR:                return s[ch];
    case GL_ONE_MINUS_SRC_COLOR:      return one - s[ch];
    case GL_DST_COLOR:                return d[ch];
    case GL_ONE_MINUS_DST_COLOR:      return one - d[ch];
    case GL_SRC_ALPHA:                return s[3];
    case GL_ONE_MINUS_SRC_ALPHA:      return one - s[3];
    case GL_DST_ALPHA:                return d[3];
    case GL_ONE_MINUS_DST_ALPHA:      return one - d[3];
    case GL_CONSTANT_COLOR:           return k[ch];
    case GL_ONE_MINUS_CONSTANT_COLOR: return one - k[ch];
    case GL_CONSTANT_ALPHA:           return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return one - k[3];
    case GL_SRC_ALPHA_SATURATE: {
        if (ch == 3)
            return one;
        const float one_minus_da = one - d[3];
        return s[3] < one_minus_da ? s[3] : one_minus_da;
    }
    default:                          return 0.0f;
    }
}

static float blend_channel_f(GLenum eq, GLenum fs, GLenum fd, int ch, const float *s, const float *d,
                             const float *k)
{
    switch (eq) {
    case GL_MIN: return s[ch] < d[ch] ? s[ch] : d[ch];
    case GL_MAX: return s[ch] > d[ch] ? s[ch] : d[ch];
    default: break;
    }
    if (fs == fd) {
        /* llvmpipe factors equal factors out: (s + d) * f, not s * f + d * f (measured:
         * frag_blend_factors in a float buffer, every cell of the diagonal, 1-2 ulps otherwise) */
        const float f = blend_factor(fs, ch, s, d, k, 1.0f);
        switch (eq) {
        case GL_FUNC_SUBTRACT:         return (s[ch] - d[ch]) * f;
        case GL_FUNC_REVERSE_SUBTRACT: return (d[ch] - s[ch]) * f;
        default:                       return (s[ch] + d[ch]) * f;
        }
    }
    const float st = s[ch] * blend_factor(fs, ch, s, d, k, 1.0f);
    const float dt = d[ch] * blend_factor(fd, ch, s, d, k, 1.0f);
    switch (eq) {
    case GL_FUNC_SUBTRACT:         return st - dt;
    case GL_FUNC_REVERSE_SUBTRACT: return dt - st;
    default:                       return st + dt;
    }
}

/* 16-bit unorm blending in integers, the 16-bit form of the 8-bit rule (color_write.c): mulnorm16(a, b)
 * = ((t + (t >> 16)) + 32768) >> 16 with t = a * b, factors in 16 bits (ONE = 65535), ADD saturating,
 * the subtractions clamped at 0. */
static uint32_t mulnorm16(uint32_t a, uint32_t b)
{
    const uint64_t t = (uint64_t)a * b;
    return (uint32_t)(((t + (t >> 16)) + 32768u) >> 16);
}

static uint32_t blend_channel16(GLenum eq, GLenum fs, GLenum fd, int ch, const float *s, const float *d,
                                const float *k)
{
    switch (eq) {
    case GL_MIN: return (uint32_t)(s[ch] < d[ch] ? s[ch] : d[ch]);
    case GL_MAX: return (uint32_t)(s[ch] > d[ch] ? s[ch] : d[ch]);
    default: break;
    }
    const int64_t st = mulnorm16((uint32_t)s[ch], (uint32_t)blend_factor(fs, ch, s, d, k, 65535.0f));
    const int64_t dt = mulnorm16((uint32_t)d[ch], (uint32_t)blend_factor(fd, ch, s, d, k, 65535.0f));
    int64_t r;
    switch (eq) {
    case GL_FUNC_SUBTRACT:         r = st - dt; return r < 0 ? 0 : (uint32_t)r;
    case GL_FUNC_REVERSE_SUBTRACT: r = dt - st; return r < 0 ? 0 : (uint32_t)r;
    default:                       r = st + dt; return r > 65535 ? 65535 : (uint32_t)r;
    }
}

void fragment_write_color_wide(struct gl_context *ctx, struct span *sp)
{
    struct framebuffer *fb = &ctx->fb;
    const struct fragops_state *o = &ctx->ops;
    const GLboolean *cm = o->color_mask;
    if ((!cm[0] && !cm[1] && !cm[2] && !cm[3]) || ctx->misc.draw_buffer == GL_NONE)
        return;
    const unsigned char mask[4] = { cm[0] != 0, cm[1] != 0, cm[2] != 0, cm[3] != 0 };
    const bool is_float = fb->color_type == FB_COLOR_FLOAT32;
    const bool clamp_src = !is_float || ctx->fragment.clamp_fragment_color == GL_TRUE;
    const bool logic = o->color_logic_op && !is_float;
    const bool blend = !o->color_logic_op && o->blend;
    float k[4];
    for (int ch = 0; ch < 4; ch++)
        k[ch] = is_float ? o->blend_color[ch] : color_clamp01(o->blend_color[ch]);
    float k16[4];
    for (int ch = 0; ch < 4; ch++)
        k16[ch] = (float)unorm16_from_fragment(k[ch]);
    const uint32_t bits_max[4] = {
        fb->color_type == FB_COLOR_B5G6R5 ? 31u : 65535u, fb->color_type == FB_COLOR_B5G6R5 ? 63u : 65535u,
        fb->color_type == FB_COLOR_B5G6R5 ? 31u : 65535u, fb->color_type == FB_COLOR_B5G6R5 ? 0u : 65535u,
    };
    const size_t row = (size_t)sp->y * (size_t)fb->width + (size_t)sp->x;
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        float s[4];
        for (int ch = 0; ch < 4; ch++) {
            const float v = sp->attr[VARY_COLOR0 + ch][i];
            s[ch] = clamp_src ? color_clamp01(v) : v;
        }
        const size_t index = row + (size_t)i;
        uint32_t raw[4];
        if (blend && fb->color_type == FB_COLOR_UNORM16) {
            uint32_t s_raw[4], d_raw[4];
            float s16[4], d16[4];
            color_wide_fragment_raw(fb, s, s_raw);
            color_wide_load_raw(fb, index, d_raw);
            for (int ch = 0; ch < 4; ch++) {
                s16[ch] = (float)s_raw[ch];
                d16[ch] = (float)d_raw[ch];
            }
            for (int ch = 0; ch < 3; ch++)
                raw[ch] = blend_channel16(o->blend_eq_rgb, o->blend_src_rgb, o->blend_dst_rgb, ch, s16, d16, k16);
            raw[3] = blend_channel16(o->blend_eq_a, o->blend_src_a, o->blend_dst_a, 3, s16, d16, k16);
        } else if (blend) {
            float d[4], r[4];
            color_wide_load(fb, index, d);
            for (int ch = 0; ch < 3; ch++)
                r[ch] = blend_channel_f(o->blend_eq_rgb, o->blend_src_rgb, o->blend_dst_rgb, ch, s, d, k);
            r[3] = blend_channel_f(o->blend_eq_a, o->blend_src_a, o->blend_dst_a, 3, s, d, k);
            color_wide_fragment_raw(fb, r, raw);
        } else {
            color_wide_fragment_raw(fb, s, raw);
            if (logic) {
                uint32_t d[4];
                color_wide_load_raw(fb, index, d);
                for (int ch = 0; ch < 4; ch++)
                    raw[ch] = logic_op_bits(o->logic_op, raw[ch], d[ch], bits_max[ch]);
            }
        }
        color_wide_store_raw(fb, index, raw, mask);
    }
}
