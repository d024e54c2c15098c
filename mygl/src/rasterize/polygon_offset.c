/*
 * polygon_offset.c — glPolygonOffset and the two offset computations of llvmpipe
 * (llvmpipe-fragment-facts §4).  Units scale r = (float)((double)units * mrd * 2) with
 * mrd = 1/(2^24-1) (Z24) or 1/65535 (Z16).
 *   setup path (lp_state_setup.c): on the swapped setup vertices, ooa = 1/(dx01*dy20 - dy01*dx20),
 *     rx = dz20*dy01 - dy20*dz01, ry = dx20*dz01 - dz20*dx01, dzdx = |rx*ooa|, dzdy = |ry*ooa|,
 *     m = (dzdx > dzdy or NaN) ? dzdx : dzdy, off = r + m*factor; per pixel z = clamp01(plane + off).
 *   draw path (draw_pipe_offset.c): e = v0 - v2, f = v1 - v2, det = ex*fy - ey*fx, inv = 1/det,
 *     a = ey*fz - ez*fy, b = ez*fx - ex*fz, off = r + max(|a*inv|, |b*inv|)*factor, and each vertex
 *     z = saturate(z + off).
 */
#include "rasterize/polygon_offset.h"
#include "context/context.h"
#include "state/lines_points.h"

#include <math.h>

GLAPI void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->ops.offset_factor == factor && ctx->ops.offset_units == units)
        return;
    FLUSH_VERTICES(ctx);
    ctx->ops.offset_factor = factor;
    ctx->ops.offset_units = units;
}

bool fragops_needs_pipeline(const struct gl_context *ctx)
{
    /* Polygon modes, smooth points/lines and line stipple are the lines/points state's part. */
    return lines_points_need_pipeline(ctx) || ctx->ops.poly_stipple;
}

static float units_scale(const struct gl_context *ctx)
{
    const double mrd = ctx->fb.depth_bits == 16 ? 1.0 / 65535.0 : 1.0 / 16777215.0;
    return (float)((double)ctx->ops.offset_units * mrd * 2.0);
}

bool polygon_offset_setup(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                          const struct vertex *v2, float *offset)
{
    const struct fragops_state *o = &ctx->ops;
    if (!(o->offset_fill || o->offset_line || o->offset_point) || fragops_needs_pipeline(ctx))
        return false;
    const float dx01 = v0->win[0] - v1->win[0], dy01 = v0->win[1] - v1->win[1];
    const float dz01 = v0->win[2] - v1->win[2];
    const float dx20 = v2->win[0] - v0->win[0], dy20 = v2->win[1] - v0->win[1];
    const float dz20 = v2->win[2] - v0->win[2];
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const float rx = dz20 * dy01 - dy20 * dz01;
    const float ry = dx20 * dz01 - dz20 * dx01;
    const float dzdx = fabsf(rx * ooa), dzdy = fabsf(ry * ooa);
    const float m = (dzdx > dzdy || isnan(dzdx) || isnan(dzdy)) ? dzdx : dzdy;
    *offset = units_scale(ctx) + m * o->offset_factor;
    return true;
}

static float saturate(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

void polygon_offset_vertices(const struct gl_context *ctx, GLenum fill_mode, struct vertex *v0,
                             struct vertex *v1, struct vertex *v2)
{
    const struct fragops_state *o = &ctx->ops;
    const bool on = fill_mode == GL_FILL ? o->offset_fill : fill_mode == GL_LINE ? o->offset_line : o->offset_point;
    if (!on)
        return;
    const float ex = v0->win[0] - v2->win[0], ey = v0->win[1] - v2->win[1], ez = v0->win[2] - v2->win[2];
    const float fx = v1->win[0] - v2->win[0], fy = v1->win[1] - v2->win[1], fz = v1->win[2] - v2->win[2];
    const float det = ex * fy - ey * fx;
    const float inv = 1.0f / det;
    const float a = ey * fz - ez * fy;
    const float b = ez * fx - ex * fz;
    const float dzdx = fabsf(a * inv), dzdy = fabsf(b * inv);
    const float off = units_scale(ctx) + (dzdx > dzdy ? dzdx : dzdy) * o->offset_factor;
    v0->win[2] = saturate(v0->win[2] + off);
    v1->win[2] = saturate(v1->win[2] + off);
    v2->win[2] = saturate(v2->win[2] + off);
}
