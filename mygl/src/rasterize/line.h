/*
 * line.h — aliased line and point rasterisation as llvmpipe's setup does it (lp_setup_line.c,
 * lp_setup_point.c; llvmpipe-facts §5, llvmpipe-lighting-facts §7).
 */
#ifndef MYGL_LINE_H
#define MYGL_LINE_H

#include <stdbool.h>

#include "vertex/vertex.h"

struct gl_context;

/* Rasterise the line v1 -> v2 (window positions y-down) with the given integer width.
 * `provoking` supplies the colours under GL_FLAT. */
void raster_line(struct gl_context *ctx, const struct vertex *v1, const struct vertex *v2,
                 int width, const struct vertex *provoking);

/* Rasterise an aliased (legacy, non-sprite) point of the given size. */
void raster_point(struct gl_context *ctx, const struct vertex *v, float size);

/* Whether 256 * f can be snapped to the fixed-point grid without overflow (false for NaN, Inf and
 * positions millions of pixels away, which clipping keeps from happening for real geometry). */
static inline bool lp_snappable(float f)
{
    return f > -4194304.0f && f < 4194304.0f;
}

/* util_iround: round half away from zero, each step in float as the C code evaluates it. */
static inline int lp_iround(float f)
{
    return f >= 0.0f ? (int)(f + 0.5f) : (int)(f - 0.5f);
}

#endif
