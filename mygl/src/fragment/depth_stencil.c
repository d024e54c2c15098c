/*
 * depth_stencil.c — the stencil and depth tests, on llvmpipe's integer values.
 *
 * Depth (llvmpipe-facts §4): Z24 = rne(z * 16777215.0f); Z16 = the low 16 mantissa bits of
 * z * (65535/65536) + 128, i.e. rne(z * 65535) computed the way gallivm does it.
 * Stencil (llvmpipe-fragment-facts §3): ref clamped to [0,255], masks & 0xff; the test is
 * (ref & vmask) FUNC (stored & vmask) with the reference on the left; sfail / zfail / zpass ops on
 * 8-bit values; new = (op & wmask) | (old & ~wmask).  Depth is written only where both pass.
 * The face is chosen by the fragment's facing (glStencil*Separate).
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "rasterize/span_kernels.h"

#include <string.h>

uint32_t fragment_z_to_z24(float z)
{
    return (uint32_t)__builtin_lrintf(z * 16777215.0f);
}

uint32_t fragment_z_to_z16(float z)
{
    const float t = z * (65535.0f / 65536.0f) + 128.0f;
    uint32_t bits;
    memcpy(&bits, &t, sizeof(bits));
    return bits & 0xffffu;
}

static inline bool compare(GLenum func, uint32_t a, uint32_t b)
{
    switch (func) {
    case GL_NEVER:    return false;
    case GL_LESS:     return a < b;
    case GL_EQUAL:    return a == b;
    case GL_LEQUAL:   return a <= b;
    case GL_GREATER:  return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL:   return a >= b;
    default:          return true;  /* GL_ALWAYS */
    }
}

static inline unsigned stencil_apply(GLenum op, unsigned s, unsigned ref)
{
    switch (op) {
    case GL_ZERO:      return 0;
    case GL_REPLACE:   return ref;
    case GL_INCR:      return s < 255 ? s + 1 : 255;
    case GL_DECR:      return s > 0 ? s - 1 : 0;
    case GL_INCR_WRAP: return (s + 1) & 255;
    case GL_DECR_WRAP: return (s - 1) & 255;
    case GL_INVERT:    return ~s & 255;
    default:           return s;   /* GL_KEEP */
    }
}

unsigned fragment_stencil_ref(const struct stencil_face *f)
{
    return f->ref < 0 ? 0u : (f->ref > 255 ? 255u : (unsigned)f->ref);
}

void fragment_depth_stencil(struct gl_context *ctx, struct span *sp)
{
    struct framebuffer *fb = &ctx->fb;
    const bool depth_on = ctx->fragment.depth_test && fb->depth;
    const bool stencil_on = ctx->ops.stencil_test && fb->stencil;
    if (!depth_on && !stencil_on)
        return;
    const size_t base = (size_t)sp->y * (size_t)fb->width + (size_t)sp->x;
    uint32_t *zrow = fb->depth ? fb->depth + base : NULL;
    uint8_t *srow = fb->stencil ? fb->stencil + base : NULL;
    const bool zwrite = ctx->fragment.depth_mask;
    const GLenum zfunc = ctx->fragment.depth_func;
    const bool z16 = fb->depth_bits == 16;

    if (!stencil_on) {
        /* depth alone: one loop per function and format (span_kernels.c) */
        SPAN_KERNEL(span_depth_test)(zfunc - GL_NEVER, z16, zwrite, sp->z, zrow, sp->live, sp->count);
        return;
    }

    const struct stencil_face *sf = &ctx->ops.stencil[sp->front_facing ? 0 : 1];
    const unsigned ref = fragment_stencil_ref(sf);
    const unsigned vmask = sf->value_mask & 0xffu, wmask = sf->write_mask & 0xffu;

    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        if (stencil_on) {
            const unsigned s = srow[i];
            GLenum op;
            bool pass = compare(sf->func, ref & vmask, s & vmask);
            uint32_t z = 0;
            if (!pass) {
                op = sf->fail;
            } else if (depth_on) {
                z = z16 ? fragment_z_to_z16(sp->z[i]) : fragment_z_to_z24(sp->z[i]);
                pass = compare(zfunc, z, zrow[i]);
                op = pass ? sf->zpass : sf->zfail;
                if (pass && zwrite)
                    zrow[i] = z;
            } else {
                op = sf->zpass;
            }
            const unsigned nv = stencil_apply(op, s, ref);
            srow[i] = (uint8_t)((nv & wmask) | (s & ~wmask));
            if (!pass)
                sp->live[i] = 0;
        } else {
            const uint32_t z = z16 ? fragment_z_to_z16(sp->z[i]) : fragment_z_to_z24(sp->z[i]);
            if (!compare(zfunc, z, zrow[i])) {
                sp->live[i] = 0;
                continue;
            }
            if (zwrite)
                zrow[i] = z;
        }
    }
}
