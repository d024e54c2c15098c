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
 */
#include "framebuffer/accum.h"
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "fragment/fragment.h"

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
    int r[4];
    fragment_scissor_rect(ctx, r);
    const GLboolean *cm = ctx->ops.color_mask;
    for (int y = r[1]; y < r[3]; y++) {
        int16_t *acc = fb->accum + ((size_t)y * (size_t)fb->width) * 4;
        unsigned char *col = fb->color + ((size_t)y * (size_t)fb->width) * 4;
        for (int x = r[0]; x < r[2]; x++) {
            int16_t *a = acc + x * 4;
            unsigned char *c = col + x * 4;
            for (int k = 0; k < 4; k++) {
                switch (op) {
                case GL_LOAD:
                    a[k] = to_short(value * (unorm8_to_float(c[k]) * 32767.0f));
                    break;
                case GL_ACCUM:
                    a[k] = (int16_t)(a[k] + to_short(value * (unorm8_to_float(c[k]) * 32767.0f)));
                    break;
                case GL_MULT:
                    a[k] = to_short((float)a[k] * value);
                    break;
                case GL_ADD:
                    a[k] = (int16_t)(a[k] + to_short(value * 32767.0f));
                    break;
                default: /* GL_RETURN */
                    if (cm[k]) {
                        const float f = (float)a[k] * (value / 32767.0f);
                        c[k] = float_to_unorm8(f > 0.0f ? f : 0.0f);
                    }
                    break;
                }
            }
        }
    }
    if (op == GL_RETURN)
        ctx->fb_needs_flush = true;
}
