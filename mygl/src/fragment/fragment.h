/*
 * fragment.h — the per-fragment operations, applied to a span of fragments in the order GL 1.5
 * chapter 4 gives them (texturing, colour sum, fog, then scissor, alpha, stencil and depth tests,
 * then blending, logic op and masks).  The driver is fragment_process_span(); each stage lives in its
 * own file.
 */
#ifndef MYGL_FRAGMENT_H
#define MYGL_FRAGMENT_H

#include "rasterize/span.h"

struct gl_context;

/* Shade, test and write the live fragments of a span. */
void fragment_process_span(struct gl_context *ctx, struct span *sp);

/* Early depth (fragment.c): whether no stage before the depth test can discard, and the scissor,
 * stencil and depth tests run ahead of the varyings; returns whether any fragment is still live
 * (if so, fragment_process_span() on this span skips those tests). */
bool fragment_early_depth_ok(const struct gl_context *ctx);
/* Whether the current draw's fragment stages reduce to the depth test and a plain RGBA8 colour write,
 * so that a rasteriser may hand its spans to span_direct_rgba8 (rasterize/span_kernels.h) instead of
 * fragment_process_span(); the pixels and depth values are the same. */
bool fragment_direct_rgba8_ok(const struct gl_context *ctx);
bool fragment_early_tests(struct gl_context *ctx, struct span *sp);

/* Stages (each ignores fragments whose live flag is 0). */
void fragment_color_sum_fog(struct gl_context *ctx, struct span *sp);   /* color_sum_fog.c */
bool fragment_color_sum_on(const struct gl_context *ctx);               /* the separate specular sum runs */
void fragment_smooth_coverage(struct gl_context *ctx, struct span *sp); /* smooth_coverage.c */
void fragment_scissor(struct gl_context *ctx, struct span *sp);         /* scissor_alpha.c */
void fragment_polygon_stipple(struct gl_context *ctx, struct span *sp);
void fragment_alpha_test(struct gl_context *ctx, struct span *sp);
void fragment_depth_stencil(struct gl_context *ctx, struct span *sp);   /* depth_stencil.c */
void fragment_write_color(struct gl_context *ctx, struct span *sp);     /* color_write.c */
/* The same for GL_UNSIGNED_SHORT, GL_FLOAT and 565 buffers (color_write_wide.c); fragment_write_color()
 * hands the span over once, by the buffer's type. */
void fragment_write_color_wide(struct gl_context *ctx, struct span *sp);

/* The scissor rectangle clipped to the buffer, in y-down rows: x0, y0, x1, y1 (exclusive ends).
 * Without the scissor test it is the whole buffer. */
void fragment_scissor_rect(const struct gl_context *ctx, int rect[4]);
bool fragment_scissor_covers_buffer(const struct gl_context *ctx);

struct stencil_face;
unsigned fragment_stencil_ref(const struct stencil_face *f);

/* Depth conversions of llvmpipe (llvmpipe-facts §4). */
uint32_t fragment_z_to_z24(float z);
uint32_t fragment_z_to_z16(float z);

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
