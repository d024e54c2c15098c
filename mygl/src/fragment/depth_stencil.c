/*
 * depth_stencil.c — the depth test (stencil joins it here), on llvmpipe's integer depth values
 * (llvmpipe-facts §4): Z24 = rne(z * 16777215.0f); Z16 = the low 16 mantissa bits of
 * z * (65535/65536) + 128, i.e. rne(z * 65535) computed the way gallivm does it.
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

void fragment_depth_stencil(struct gl_context *ctx, struct span *sp)
{
    struct framebuffer *fb = &ctx->fb;
    if (!ctx->fragment.depth_test || !fb->depth)
        return;
    uint32_t *zrow = fb->depth + (size_t)sp->y * (size_t)fb->width + sp->x;
    const bool write = ctx->fragment.depth_mask;
    const GLenum func = ctx->fragment.depth_func;
    const bool z16 = fb->depth_bits == 16;
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        const uint32_t z = z16 ? z_to_z16(sp->z[i]) : z_to_z24(sp->z[i]);
        if (!depth_passes(func, z, zrow[i])) {
            sp->live[i] = 0;
            continue;
        }
        if (write)
            zrow[i] = z;
    }
}
