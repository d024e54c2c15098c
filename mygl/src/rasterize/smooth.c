/*
 * smooth.c — GL_POINT_SMOOTH and GL_LINE_SMOOTH as Mesa's draw module stages draw them
 * (draw_pipe_aapoint.c, draw_pipe_aaline.c; llvmpipe-fragment-facts §8): each point or line becomes
 * two triangles through the ordinary triangle rules, carrying a coverage varying in VARY_AA that the
 * fragment stage turns into an alpha factor (fragment_smooth_coverage).  RGB is not touched.
 */
#include "context/context.h"
#include "rasterize/triangle.h"
#include "vertex/draw_pipe.h"

#include <math.h>

static void draw_quad_tris(struct gl_context *ctx, int kind, const struct vertex *a, const struct vertex *b,
                           const struct vertex *c, const struct vertex *d, const struct vertex *e,
                           const struct vertex *f)
{
    const unsigned saved_mask = ctx->draw.vary_mask;
    const int saved_kind = ctx->draw.smooth_kind;
    const bool saved_cull = ctx->polygon.cull_enabled;
    ctx->draw.vary_mask |= VARYMASK_AA;
    ctx->draw.smooth_kind = kind;
    ctx->polygon.cull_enabled = false;
    /* These triangles are a point's or a line's: polygon stipple and offset do not apply. */
    const bool was = ctx->ops.raster_non_polygon;
    ctx->ops.raster_non_polygon = true;
    raster_triangle(ctx, a, b, c, c);
    raster_triangle(ctx, d, e, f, f);
    ctx->ops.raster_non_polygon = was;
    ctx->draw.vary_mask = saved_mask;
    ctx->draw.smooth_kind = saved_kind;
    ctx->polygon.cull_enabled = saved_cull;
}

static void set_aa(struct vertex *v, float x, float y, float z, float w)
{
    v->vary[VARY_AA + 0] = x;
    v->vary[VARY_AA + 1] = y;
    v->vary[VARY_AA + 2] = z;
    v->vary[VARY_AA + 3] = w;
}

void smooth_point(struct gl_context *ctx, const struct vertex *v)
{
    float size = ctx->lines_points.point_size;
    if (size > 255.0f)
        size = 255.0f;
    const float r = size <= 2.0f ? 1.0f : 0.5f * size;
    float k = 1.0f / r;
    k = 1.0f - 2.0f * k + k * k;
    struct vertex q[4];
    static const float sx[4] = { -1, 1, 1, -1 }, sy[4] = { -1, -1, 1, 1 };
    for (int i = 0; i < 4; i++) {
        q[i] = *v;
        q[i].win[0] = sx[i] < 0 ? v->win[0] - r : v->win[0] + r;
        q[i].win[1] = sy[i] < 0 ? v->win[1] - r : v->win[1] + r;
        set_aa(&q[i], sx[i], sy[i], k, 1.0f);
    }
    draw_quad_tris(ctx, SMOOTH_POINT, &q[0], &q[1], &q[2], &q[0], &q[2], &q[3]);
}

void smooth_line(struct gl_context *ctx, const struct vertex *p0, const struct vertex *p1)
{
    float width = ctx->lines_points.line_width;
    if (width > 255.0f)
        width = 255.0f;
    const float dx = p1->win[0] - p0->win[0];
    const float dy = p1->win[1] - p0->win[1];
    const float a = atan2f(dy, dx);
    const float c = cosf(a), s = sinf(a);
    float hl = 0.5f * sqrtf(dx * dx + dy * dy);
    hl = hl < 0.5f ? 2.0f * hl : hl + 0.5f;
    const float hw = width <= 1.0f ? 1.0f : 0.5f * width + 0.5f;
    const float tl = 0.5f, tw = hw;
    struct vertex q[4];
    q[0] = *p0;
    q[1] = *p0;
    q[2] = *p1;
    q[3] = *p1;
    q[0].win[0] += -tl * c - tw * s;
    q[0].win[1] += -tl * s + tw * c;
    q[1].win[0] += -tl * c - (-tw) * s;
    q[1].win[1] += -tl * s + (-tw) * c;
    q[2].win[0] += tl * c - tw * s;
    q[2].win[1] += tl * s + tw * c;
    q[3].win[0] += tl * c - (-tw) * s;
    q[3].win[1] += tl * s + (-tw) * c;
    set_aa(&q[0], -hw, hw, -hl, hl);
    set_aa(&q[1], hw, hw, -hl, hl);
    set_aa(&q[2], -hw, hw, hl, hl);
    set_aa(&q[3], hw, hw, hl, hl);
    draw_quad_tris(ctx, SMOOTH_LINE, &q[2], &q[1], &q[0], &q[3], &q[1], &q[2]);
}
