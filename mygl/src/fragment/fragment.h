/*
 * fragment.h — the per-fragment operations, in the specification's order, for a run of covered
 * pixels of one row: attribute evaluation, depth test, colour conversion and write.
 */
#ifndef MYGL_FRAGMENT_H
#define MYGL_FRAGMENT_H

#include "rasterize/triangle.h"

struct gl_context;

/* Shade and write pixels x0..x1 (inclusive) of framebuffer row y (y-down). */
void fragment_span(struct gl_context *ctx, const struct tri_planes *tp, int y, int x0, int x1);

/* Float colour to an 8-bit channel as llvmpipe packs it: min(c, 1) * 255, round to nearest even,
 * saturate (llvmpipe-facts §4). */
static inline unsigned char float_to_unorm8(float c)
{
    const float t = (c < 1.0f ? c : 1.0f) * 255.0f;
    if (!(t > 0.0f))
        return 0;
    return (unsigned char)__builtin_lrintf(t);
}

#endif
