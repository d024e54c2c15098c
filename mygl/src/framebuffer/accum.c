/*
 * accum.c — the accumulation buffer as Mesa's main/accum.c runs it on the CPU over an RGBA_SNORM16
 * buffer (llvmpipe-fragment-facts §9).  The region is the scissored buffer.
 *   clear:  c clamped to [-1,1]; s = (((int)(65535.0f*c)) - 1) / 2   (C integer division)
 *   colour: c8 * (1.0f/255.0f)
 *   LOAD    acc = (short)(f * (v * 32767.0f))
 *   ACCUM   acc = (short)(acc + (short)(f * (v * 32767.0f)))      (wraps)
 *   MULT    acc = (short)(acc * v)
 *   ADD     acc = (short)(acc + (short)(v * 32767.0f))            (wraps)
 *   RETURN  f = acc * (v / 32767.0f), packed to unorm8 (clamp, RNE); the colour mask applies.
 * 16-bit and float buffers (measured, frag_accum_motion_blur in each type): the colour is read as the
 * buffer's float (s * (1/65535), or the float), and RETURN packs f as a clear packs (16 bits: clamp,
 * (int)(f * 65535 + 0.5); float: f itself).
 */
#include "framebuffer/accum.h"
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "fragment/fragment.h"
#include "framebuffer/color_wide.h"
#include "framebuffer/deferred_clear.h"

static float clampf(float v, float lo, float hi)
{
    return v > lo ? (v < hi ? v : hi) : lo;
}

void accum_clear(struct gl_context *ctx, const int r[4])
{
    struct framebuffer *fb = &ctx->fb;
    int16_t v[4];
    for (int k = 0; k < 4; k++) {
        const float c = clampf(ctx->ops.clear_accum[k], -1.0f, 1.0f);
        v[k] = (int16_t)((((int)(65535.0f * c)) - 1) / 2);
    }
    for (int y = r[1]; y < r[3]; y++) {
        int16_t *row = fb->accum + ((size_t)y * (size_t)fb->width) * 4;
        for (int x = r[0]; x < r[2]; x++)
            for (int k = 0; k < 4; k++)
                row[x * 4 + k] = v[k];
    }
}

GLAPI void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->ops.clear_accum[0] = clampf(red, -1.0f, 1.0f);
    ctx->ops.clear_accum[1] = clampf(green, -1.0f, 1.0f);
    ctx->ops.clear_accum[2] = clampf(blue, -1.0f, 1.0f);
    ctx->ops.clear_accum[3] = clampf(alpha, -1.0f, 1.0f);
}

/* C's (short) of a float as x86 compiles it: to int32 by truncation, then the low 16 bits. */
static inline int16_t to_short(float f)
{
    return (int16_t)(int32_t)f;
}

static inline float unorm8_to_float(unsigned char c)
{
    return (float)c * (1.0f / 255.0f);
}

/* One accumulation step on a float colour: the rules above with the colour as a float. */
static inline void accum_channel(GLenum op, GLfloat value, float colour, int16_t *a)
{
    switch (op) {
    case GL_LOAD:  *a = to_short(value * (colour * 32767.0f)); break;
    case GL_ACCUM: *a = (int16_t)(*a + to_short(value * (colour * 32767.0f))); break;
    case GL_MULT:  *a = to_short((float)*a * value); break;
    case GL_ADD:   *a = (int16_t)(*a + to_short(value * 32767.0f)); break;
    default: break;
    }
}

static void accum_wide(struct framebuffer *fb, GLenum op, GLfloat value, const GLboolean *cm, const int r[4])
{
    const unsigned char mask[4] = { cm[0] != 0, cm[1] != 0, cm[2] != 0, cm[3] != 0 };
    for (int y = r[1]; y < r[3]; y++) {
        for (int x = r[0]; x < r[2]; x++) {
            const size_t index = (size_t)y * (size_t)fb->width + (size_t)x;
            int16_t *a = fb->accum + index * 4;
            if (op == GL_RETURN) {
                float f[4];
                uint32_t raw[4];
                for (int k = 0; k < 4; k++)
                    f[k] = (float)a[k] * (value / 32767.0f);
                color_wide_clear_raw(fb, f, raw);
                color_wide_store_raw(fb, index, raw, mask);
                continue;
            }
            float c[4];
            color_wide_load(fb, index, c);
            for (int k = 0; k < 4; k++)
                accum_channel(op, value, c[k], &a[k]);
        }
    }
}

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    switch (op) {
    case GL_ACCUM: case GL_LOAD: case GL_RETURN: case GL_MULT: case GL_ADD:
        break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct framebuffer *fb = &ctx->fb;
    if (!fb->accum || !fb->color) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    bitmap_cache_flush(ctx);
    framebuffer_resolve(fb);
    int r[4];
    fragment_scissor_rect(ctx, r);
    const GLboolean *cm = ctx->ops.color_mask;
    if (fb->color_type != FB_COLOR_UNORM8) {
        accum_wide(fb, op, value, cm, r);
        if (op == GL_RETURN)
            ctx->fb_needs_flush = true;
        return;
    }
    for (int y = r[1]; y < r[3]; y++) {
        int16_t *acc = fb->accum + ((size_t)y * (size_t)fb->width) * 4;
        unsigned char *col = fb->color + ((size_t)y * (size_t)fb->width) * 4;
        for (int x = r[0]; x < r[2]; x++) {
            int16_t *a = acc + x * 4;
            unsigned char *c = col + x * 4;
            for (int k = 0; k < 4; k++) {
                if (op != GL_RETURN) {
                    accum_channel(op, value, unorm8_to_float(c[k]), &a[k]);
                } else if (cm[k]) {
                    const float f = (float)a[k] * (value / 32767.0f);
                    c[k] = float_to_unorm8(f > 0.0f ? f : 0.0f);
                }
            }
        }
    }
    if (op == GL_RETURN)
        ctx->fb_needs_flush = true;
}
