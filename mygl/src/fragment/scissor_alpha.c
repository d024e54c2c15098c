/*
 * scissor_alpha.c — the scissor test, the polygon-stipple kill and the alpha test over a span.
 *
 * Scissor: the GL rectangle x in [X, X+W), y in [Y, Y+H) (GL rows, y up), clipped to the buffer.
 * Polygon stipple: llvmpipe kills fragments in the fragment shader through a 32x32 pattern anchored
 *   to GL window coordinates, flipped for the y-down buffer with the height of the buffer at the time
 *   the pattern was last uploaded (llvmpipe-fragment-facts §7, including the stale-height quirk).
 * Alpha test: for RGBA8 buffers an 8-bit compare of RNE(a*255) against RNE(ref*255), both clamped to
 *   [0,1] first (llvmpipe-fragment-facts §2).
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "framebuffer/color_formats.h"

void fragment_scissor_rect(const struct gl_context *ctx, int rect[4])
{
    const struct framebuffer *fb = &ctx->fb;
    int x0 = 0, x1 = fb->width, y0 = 0, y1 = fb->height;     /* GL rows, y up, exclusive end */
    if (ctx->ops.scissor_test) {
        const GLint *s = ctx->ops.scissor;
        const long sx1 = (long)s[0] + s[2], sy1 = (long)s[1] + s[3];
        if (s[0] > x0) x0 = s[0];
        if (s[1] > y0) y0 = s[1];
        if (sx1 < x1) x1 = (int)(sx1 < x0 ? x0 : sx1);
        if (sy1 < y1) y1 = (int)(sy1 < y0 ? y0 : sy1);
        if (x1 < x0) x1 = x0;
        if (y1 < y0) y1 = y0;
    }
    /* to y-down rows */
    rect[0] = x0;
    rect[1] = fb->height - y1;
    rect[2] = x1;
    rect[3] = fb->height - y0;
}

bool fragment_scissor_covers_buffer(const struct gl_context *ctx)
{
    int r[4];
    fragment_scissor_rect(ctx, r);
    return r[0] == 0 && r[1] == 0 && r[2] == ctx->fb.width && r[3] == ctx->fb.height;
}

void fragment_scissor(struct gl_context *ctx, struct span *sp)
{
    if (!ctx->ops.scissor_test)
        return;
    int r[4];
    fragment_scissor_rect(ctx, r);
    if (sp->y < r[1] || sp->y >= r[3]) {
        for (int i = 0; i < sp->count; i++)
            sp->live[i] = 0;
        return;
    }
    for (int i = 0; i < sp->count; i++) {
        const int x = sp->x + i;
        if (x < r[0] || x >= r[2])
            sp->live[i] = 0;
    }
}

void fragment_polygon_stipple(struct gl_context *ctx, struct span *sp)
{
    const struct fragops_state *o = &ctx->ops;
    /* llvmpipe's y-down row i uses pattern row (H_upload - 1 - i) & 31. */
    const int row = (o->stipple_height - 1 - sp->y) & 31;
    const GLubyte *bits = &o->stipple[row * 4];
    for (int i = 0; i < sp->count; i++) {
        const int x = (sp->x + i) & 31;
        if (!((bits[x >> 3] >> (7 - (x & 7))) & 1))
            sp->live[i] = 0;
    }
}

static inline bool compare8(GLenum func, int a, int b)
{
    switch (func) {
    case GL_NEVER:    return false;
    case GL_LESS:     return a < b;
    case GL_EQUAL:    return a == b;
    case GL_LEQUAL:   return a <= b;
    case GL_GREATER:  return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL:   return a >= b;
    default:          return true;
    }
}

/* The alpha test compares in the colour buffer's precision (measured: frag_alpha_foliage, near k/255
 * references): 16-bit buffers compare RNE(a * 65535); float buffers, and 565 (no alpha channel;
 * buffer_types_vs_osmesa mode 11), the floats themselves. */
static void alpha_test_wide(struct gl_context *ctx, struct span *sp)
{
    const GLenum func = ctx->ops.alpha_func;
    const float *a = sp->attr[VARY_COLOR0 + 3];
    if (ctx->fb.color_type == FB_COLOR_UNORM16) {
        const int ref16 = unorm16_from_fragment(ctx->ops.alpha_ref);
        for (int i = 0; i < sp->count; i++)
            if (sp->live[i] && !compare8(func, unorm16_from_fragment(a[i]), ref16))
                sp->live[i] = 0;
        return;
    }
    const float ref = ctx->ops.alpha_ref;
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        const float v = a[i];
        bool pass;
        switch (func) {
        case GL_NEVER:    pass = false; break;
        case GL_LESS:     pass = v < ref; break;
        case GL_EQUAL:    pass = v == ref; break;
        case GL_LEQUAL:   pass = v <= ref; break;
        case GL_GREATER:  pass = v > ref; break;
        case GL_NOTEQUAL: pass = v != ref; break;
        case GL_GEQUAL:   pass = v >= ref; break;
        default:          pass = true; break;
        }
        if (!pass)
            sp->live[i] = 0;
    }
}

void fragment_alpha_test(struct gl_context *ctx, struct span *sp)
{
    if (!ctx->ops.alpha_test)
        return;
    if (ctx->fb.color_type != FB_COLOR_UNORM8) {
        alpha_test_wide(ctx, sp);
        return;
    }
    const GLenum func = ctx->ops.alpha_func;
    const int ref8 = float_to_unorm8(ctx->ops.alpha_ref);
    const float *a = sp->attr[VARY_COLOR0 + 3];
    for (int i = 0; i < sp->count; i++)
        if (sp->live[i] && !compare8(func, float_to_unorm8(a[i]), ref8))
            sp->live[i] = 0;
}
