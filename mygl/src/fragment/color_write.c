/*
 * color_write.c — the end of the fragment path: the final colour is converted to RGBA8 with
 * llvmpipe's rounding and stored (blending, logic op and the colour mask join here).
 */
#include "fragment/fragment.h"
#include "context/context.h"

void fragment_write_color(struct gl_context *ctx, struct span *sp)
{
    struct framebuffer *fb = &ctx->fb;
    unsigned char *row = fb->color + ((size_t)sp->y * (size_t)fb->width + (size_t)sp->x) * 4;
    const float *r = sp->attr[VARY_COLOR0 + 0];
    const float *g = sp->attr[VARY_COLOR0 + 1];
    const float *b = sp->attr[VARY_COLOR0 + 2];
    const float *a = sp->attr[VARY_COLOR0 + 3];
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        unsigned char *dst = row + (size_t)i * 4;
        dst[0] = float_to_unorm8(r[i]);
        dst[1] = float_to_unorm8(g[i]);
        dst[2] = float_to_unorm8(b[i]);
        dst[3] = float_to_unorm8(a[i]);
    }
}
