/*
 * polygon_stipple.c — glPolygonStipple / glGetPolygonStipple and llvmpipe's handling of the pattern
 * (llvmpipe-fragment-facts §7).  The pattern is kept as 32 rows of 4 bytes, GL row 0 at the bottom,
 * MSB = leftmost pixel.  st hands llvmpipe a copy flipped for the y-down buffer, y-down row i using
 * pattern row (H - 1 - i) & 31, and re-sends it only when the pattern differs from the last one sent:
 * the height H is that of the buffer at that moment, and stays stale after a MakeCurrent to a buffer
 * of another height.  The stipple kill itself is fragment_polygon_stipple() (scissor_alpha.c).
 */
#include "rasterize/polygon_stipple.h"
#include "context/context.h"
#include "pixel/bitmap_unpack.h"

#include <string.h>

void polygon_stipple_validate(struct gl_context *ctx)
{
    struct fragops_state *o = &ctx->ops;
    if (memcmp(o->stipple_uploaded, o->stipple, sizeof(o->stipple)) == 0)
        return;
    memcpy(o->stipple_uploaded, o->stipple, sizeof(o->stipple));
    o->stipple_height = ctx->fb.height;
}

GLAPI void GLAPIENTRY glPolygonStipple(const GLubyte *mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!mask)
        return;
    GLubyte pat[32 * 4];
    memset(pat, 0, sizeof(pat));
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++)
            if (bitmap_bit(&ctx->unpack, mask, 32, i, j))
                pat[j * 4 + i / 8] = (GLubyte)(pat[j * 4 + i / 8] | (0x80u >> (i & 7)));
    if (memcmp(pat, ctx->ops.stipple, sizeof(pat)) == 0)
        return;
    FLUSH_VERTICES(ctx);
    memcpy(ctx->ops.stipple, pat, sizeof(pat));
}

GLAPI void GLAPIENTRY glGetPolygonStipple(GLubyte *mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!mask)
        return;
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++)
            bitmap_set_bit(&ctx->pack, mask, 32, i, j, (ctx->ops.stipple[j * 4 + i / 8] >> (7 - (i & 7))) & 1);
}
