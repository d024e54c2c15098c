/*
 * fragment.c — the per-fragment path for RGBA8 colour and Z16/Z24 depth, in GL's order:
 * depth test -> depth write -> colour write.  Depth uses the linear z plane clamped to [0,1] and
 * llvmpipe's conversions (llvmpipe-facts §4): Z24 = rne(z * 16777215.0f); Z16 = the low 16 mantissa
 * bits of z * (65535/65536) + 128.
 */
#include "fragment/fragment.h"
#include "context/context.h"

#include <string.h>

static inline uint32_t z_to_z24(float z)
{
    return (uint32_t)__builtin_lrintf(z * 16777215.0f);
}

static inline uint32_t z_to_z16(float z)
{
    const float t = z * (65535.0f / 65536.0f) + 128.0f;
    uint32_t bits;
    memcpy(&bits, &t, sizeof(bits));
    return bits & 0xffffu;
}

static inline bool depth_passes(GLenum func, uint32_t z, uint32_t stored)
{
    switch (func) {
    case GL_NEVER:    return false;
    case GL_LESS:     return z < stored;
    case GL_EQUAL:    return z == stored;
    case GL_LEQUAL:   return z <= stored;
    case GL_GREATER:  return z > stored;
    case GL_NOTEQUAL: return z != stored;
    case GL_GEQUAL:   return z >= stored;
    default:          return true;  /* GL_ALWAYS */
    }
}

void fragment_span(struct gl_context *ctx, const struct tri_planes *tp, int y, int x0, int x1)
{
    struct framebuffer *fb = &ctx->fb;
    const size_t row = (size_t)y * (size_t)fb->width;
    const bool depth_test = ctx->fragment.depth_test && fb->depth;
    const bool depth_write = depth_test && ctx->fragment.depth_mask;
    const GLenum func = ctx->fragment.depth_func;
    const bool z16 = fb->depth_bits == 16;
    const float fy = (float)y;

    unsigned char flat8[4];
    if (tp->flat)
        for (int k = 0; k < 4; k++)
            flat8[k] = float_to_unorm8(tp->flat_color[k]);

    for (int x = x0; x <= x1; x++) {
        const float fx = (float)x;
        if (depth_test) {
            float z = plane_eval(&tp->z, fx, fy);
            z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
            const uint32_t zi = z16 ? z_to_z16(z) : z_to_z24(z);
            if (!depth_passes(func, zi, fb->depth[row + x]))
                continue;
            if (depth_write)
                fb->depth[row + x] = zi;
        }
        unsigned char *dst = fb->color + (row + x) * 4;
        if (tp->flat) {
            memcpy(dst, flat8, 4);
        } else {
            const float rw = 1.0f / plane_eval(&tp->w, fx, fy);
            for (int k = 0; k < 4; k++)
                dst[k] = float_to_unorm8(plane_eval(&tp->color[k], fx, fy) * rw);
        }
    }
}
