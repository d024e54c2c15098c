/*
 * draw_pipe.c — the draw module's path for points, lines and pipeline triangles, in its stage
 * order: decompose (draw_decompose_tmp.h) -> clip -> cull (float determinant) -> [polygon offset,
 * another area] -> flat shading -> unfilled -> line stipple -> smooth/aliased rasterisation.
 *
 * Measured and read facts (llvmpipe-facts §5, llvmpipe-fragment-facts §4/§8,
 * docs/llvmpipe-measured.md "Lines, points and polygon modes"):
 *   - lines are decomposed in order; a loop closes with (v[n-1], v[0]); strips and loops reset the
 *     stipple counter at their first segment only, GL_LINES at every line;
 *   - in the pipeline, quads split (v0,v1,v3) (v1,v2,v3), polygons (v[i-1], v[i], v0), each triangle
 *     carrying edge bits (E0 = v0->v1, E1 = v1->v2, E2 = v2->v0) for its outer edges only;
 *   - a triangle's facing is the sign of det = ex fy - ey fx (e = v0 - v2, f = v1 - v2, window
 *     y-down; det = 0 counts as clockwise); the face's polygon mode then applies: LINE draws the
 *     flagged edges in the order E2, E0, E1 whose start vertex has its edge flag set, POINT the
 *     flagged vertices v0, v1, v2;
 *   - the stipple counter advances by ceil(length) per line (measured; not by length) and is reset by points, filled
 *     triangles and the first edge group of a primitive; a fully clipped line does not touch it.
 */
#include "vertex/draw_pipe.h"
#include "feedback/feedback.h"
#include "clip/clip.h"
#include "context/context.h"
#include "rasterize/line.h"
#include "rasterize/triangle.h"
#include "rasterize/polygon_offset.h"
#include "state/lines_points.h"

#include <math.h>

enum {
    EDGE0 = 1u << 0,
    EDGE1 = 1u << 1,
    EDGE2 = 1u << 2,
    EDGE_ALL = EDGE0 | EDGE1 | EDGE2,
    RESET_STIPPLE = 1u << 3,
};

bool draw_pipe_takes(const struct gl_context *ctx, GLenum mode)
{
    if (mode == GL_POINTS || mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP)
        return true;
    if (ctx->feedback.render_mode != GL_RENDER)   /* st's feedback/select stage sits in this pipeline */
        return true;
    return fragops_needs_pipeline(ctx);   /* polygon modes, smooth points/lines, stipples */
}

/* ---- after clipping: points and lines ---------------------------------------------------- */

static void final_point(struct gl_context *ctx, const struct vertex *v)
{
    ctx->lines_points.stipple_counter = 0.0f;
    if (ctx->feedback.render_mode != GL_RENDER) {
        feedback_point(ctx, v);
        return;
    }
    if (ctx->lines_points.point_smooth)
        smooth_point(ctx, v);
    else
        raster_point(ctx, v, ctx->lines_points.point_size);
}

static void final_line(struct gl_context *ctx, const struct vertex *a, const struct vertex *b,
                       const struct vertex *provoking)
{
    if (ctx->feedback.render_mode != GL_RENDER) {
        feedback_line(ctx, a, b);
        return;
    }
    if (ctx->lines_points.line_smooth)
        smooth_line(ctx, a, b);
    else
        raster_line(ctx, a, b, lines_points_aliased_width(ctx), provoking);
}

/* Screen-space interpolation of a stipple sub-line end (draw_pipe_stipple.c screen_interp). */
static void screen_interp(const struct gl_context *ctx, struct vertex *dst, float t,
                          const struct vertex *a, const struct vertex *b)
{
    *dst = *a;
    for (int i = 0; i < 4; i++)
        dst->win[i] = a->win[i] + t * (b->win[i] - a->win[i]);
    for (unsigned mask = ctx->draw.vary_mask; mask; mask &= mask - 1) {
        const int first = 4 * __builtin_ctz(mask);
        for (int i = first; i < first + 4; i++)
            dst->vary[i] = a->vary[i] + t * (b->vary[i] - a->vary[i]);
    }
}

static void stipple_segment(struct gl_context *ctx, const struct vertex *a, const struct vertex *b,
                            const struct vertex *provoking, float t0, float t1)
{
    struct vertex na, nb;
    const struct vertex *pa = a, *pb = b;
    if (t0 > 0.0f) {
        screen_interp(ctx, &na, t0, a, b);
        pa = &na;
    }
    if (t1 < 1.0f) {
        screen_interp(ctx, &nb, t1, a, b);
        pb = &nb;
    }
    final_line(ctx, pa, pb, provoking);
}

/* Line stipple as the draw module cuts lines (draw_pipe_stipple.c stipple_line). */
static void stipple_line(struct gl_context *ctx, const struct vertex *a, const struct vertex *b,
                         unsigned flags, const struct vertex *provoking)
{
    struct lines_points_state *s = &ctx->lines_points;
    if (flags & RESET_STIPPLE)
        s->stipple_counter = 0.0f;
    const float x0 = a->win[0], x1 = b->win[0], y0 = a->win[1], y1 = b->win[1];
    float length;
    if (s->line_smooth) {   /* line_rectangular */
        const float dx = x1 - x0, dy = y1 - y0;
        length = sqrtf(dx * dx + dy * dy);
    } else {
        const float dx = x0 > x1 ? x0 - x1 : x1 - x0;
        const float dy = y0 > y1 ? y0 - y1 : y1 - y0;
        length = dx > dy ? dx : dy;
    }
    const int intlength = isfinite(length) ? (int)ceilf(length) : 0;
    const int counter = (int)s->stipple_counter;
    float start = 0.0f;
    bool state = false;
    for (int i = 0; i < intlength; i++) {
        const int bit = ((counter + i) / s->stipple_factor) & 15;
        const bool on = (s->stipple_pattern >> bit) & 1;
        if (on != state) {
            if (state)
                stipple_segment(ctx, a, b, provoking, start / length, (float)i / length);
            else
                start = (float)i;
            state = on;
        }
    }
    if (state && start < length)
        stipple_segment(ctx, a, b, provoking, start / length, 1.0f);
    s->stipple_counter += (float)intlength;
}

static void post_clip_line(struct gl_context *ctx, const struct vertex *a, const struct vertex *b,
                           unsigned flags, const struct vertex *provoking)
{
    if (lines_points_stipple_active(ctx))
        stipple_line(ctx, a, b, flags, provoking);
    else
        final_line(ctx, a, b, provoking);
}

/* ---- clipping of points and lines -------------------------------------------------------- */

static void pipe_point(struct gl_context *ctx, const struct vertex *v)
{
    if (v->clipmask == 0)   /* desktop GL points are clipped by their centre */
        final_point(ctx, v);
}

static void pipe_line(struct gl_context *ctx, const struct vertex *a, const struct vertex *b, unsigned flags)
{
    /* Line primitives never report GL_LINE_RESET_TOKEN in feedback (measured on OSMesa: every segment of
     * GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP is GL_LINE_TOKEN, stipple on or off; the draw module's
     * stipple reset does not reach its feedback stage); only unfilled polygons reset it, per polygon.
     * docs/llvmpipe-measured.md, "Evaluators".  A reset left pending by filled triangles is dropped. */
    ctx->feedback.line_reset = false;
    const unsigned or_mask = a->clipmask | b->clipmask;
    /* The provoking vertex of a line is its last (flat shading copies its colour). */
    if (or_mask == 0) {
        post_clip_line(ctx, a, b, flags, b);
        return;
    }
    if (a->clipmask & b->clipmask)
        return;
    struct vertex storage[2];
    const struct vertex *ca, *cb;
    if (clip_line(ctx, a, b, or_mask, storage, &ca, &cb))
        post_clip_line(ctx, ca, cb, flags, b);
}

/* ---- triangles in the pipeline ----------------------------------------------------------- */

/* A copy of v whose colours are what the unfilled stage's lines and points see: the provoking
 * vertex's under GL_FLAT (the flat-shade stage runs first), the back colours for a back face with
 * two-sided lighting. */
static void edge_vertex(const struct gl_context *ctx, struct vertex *dst, const struct vertex *v,
                        const struct vertex *provoking, bool back)
{
    *dst = *v;
    const struct vertex *src = ctx->polygon.shade_model == GL_FLAT ? provoking : v;
    const int from = (ctx->draw.two_sided && back) ? VARY_BCOLOR0 : VARY_COLOR0;
    for (int i = 0; i < 8; i++)
        dst->vary[VARY_COLOR0 + i] = src->vary[from + i];
}

static void unfilled_tri(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                         const struct vertex *v2, unsigned flags, const struct vertex *provoking,
                         GLenum mode, bool back)
{
    struct vertex e[3];
    edge_vertex(ctx, &e[0], v0, provoking, back);
    edge_vertex(ctx, &e[1], v1, provoking, back);
    edge_vertex(ctx, &e[2], v2, provoking, back);
    if (mode == GL_LINE) {
        if (flags & RESET_STIPPLE)
            ctx->lines_points.stipple_counter = 0.0f;
        if ((flags & EDGE2) && v2->edge_flag)
            post_clip_line(ctx, &e[2], &e[0], 0, &e[0]);
        if ((flags & EDGE0) && v0->edge_flag)
            post_clip_line(ctx, &e[0], &e[1], 0, &e[1]);
        if ((flags & EDGE1) && v1->edge_flag)
            post_clip_line(ctx, &e[1], &e[2], 0, &e[2]);
    } else {
        if ((flags & EDGE0) && v0->edge_flag)
            final_point(ctx, &e[0]);
        if ((flags & EDGE1) && v1->edge_flag)
            final_point(ctx, &e[1]);
        if ((flags & EDGE2) && v2->edge_flag)
            final_point(ctx, &e[2]);
    }
}

/* Cull and unfilled stages for one (clipped) triangle. */
static void post_clip_tri(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                          const struct vertex *v2, unsigned flags, const struct vertex *provoking)
{
    const float ex = v0->win[0] - v2->win[0], ey = v0->win[1] - v2->win[1];
    const float fx = v1->win[0] - v2->win[0], fy = v1->win[1] - v2->win[1];
    const float det = ex * fy - ey * fx;
    /* det < 0 is counter-clockwise in GL window coordinates (y up); det = 0 counts as clockwise. */
    const bool ccw = det < 0.0f;
    const bool front = (ctx->polygon.front_face == GL_CCW) == ccw;
    if (ctx->polygon.cull_enabled) {
        /* The cull stage takes a zero-area triangle for a back face whatever glFrontFace says
         * (measured in feedback: culled by GL_BACK, kept by GL_FRONT, with GL_CW and GL_CCW fronts). */
        const bool cull_front = front && det != 0.0f;
        const GLenum cull = ctx->polygon.cull_face;
        if (cull == GL_FRONT_AND_BACK || (cull == GL_FRONT && cull_front) || (cull == GL_BACK && !cull_front))
            return;
    }
    const GLenum mode = ctx->lines_points.polygon_mode[front ? 0 : 1];
    if (mode != GL_FILL) {
        /* The offset stage runs before the unfilled stage, per vertex, with the enable of the
         * face's mode (llvmpipe-fragment-facts §4, draw path); filled triangles get theirs in
         * raster_triangle. */
        struct vertex ov[3] = { *v0, *v1, *v2 };
        polygon_offset_vertices(ctx, mode, &ov[0], &ov[1], &ov[2]);
        const struct vertex *pv = provoking == v0 ? &ov[0] : provoking == v1 ? &ov[1] : provoking == v2 ? &ov[2] : provoking;
        /* The twoside stage's test is det * sign < 0 (sign -1 for CCW fronts): a zero-area triangle
         * takes the back polygon mode above but the FRONT colours (measured). */
        const bool back_colors = ctx->polygon.front_face == GL_CCW ? det > 0.0f : det < 0.0f;
        unfilled_tri(ctx, &ov[0], &ov[1], &ov[2], flags, pv, mode, back_colors);
        return;
    }
    {
        ctx->lines_points.stipple_counter = 0.0f;
        if (ctx->feedback.render_mode != GL_RENDER)
            feedback_triangle(ctx, v0, v1, v2);
        else
            raster_triangle(ctx, v0, v1, v2, provoking);
        return;
    }
}

static void pipe_tri(struct gl_context *ctx, const struct vertex *a, const struct vertex *b,
                     const struct vertex *c, unsigned flags)
{
    if (flags & RESET_STIPPLE)
        feedback_new_primitive(ctx);   /* the next edge in feedback is GL_LINE_RESET_TOKEN */
    const unsigned or_mask = a->clipmask | b->clipmask | c->clipmask;
    if (or_mask == 0) {
        post_clip_tri(ctx, a, b, c, flags, c);
        return;
    }
    if (a->clipmask & b->clipmask & c->clipmask)
        return;
    struct vertex storage[CLIP_MAX_POLYGON];
    const struct vertex *poly[CLIP_MAX_POLYGON];
    bool edges[CLIP_MAX_POLYGON] = { (flags & EDGE0) != 0, (flags & EDGE1) != 0, (flags & EDGE2) != 0 };
    const int n = clip_triangle(ctx, a, b, c, or_mask, storage, poly, edges);
    /* emit_poly: the fan (p[i-1], p[i], p[0]); E2 of the first triangle is the edge p0->p1, E0 of
     * each the edge p[i-1]->p[i], E1 of the last p[n-1]->p0. */
    for (int i = 2; i < n; i++) {
        unsigned f = i == 2 ? RESET_STIPPLE | (edges[0] ? EDGE2 : 0) : 0;
        if (edges[i - 1])
            f |= EDGE0;
        if (i == n - 1 && edges[i])
            f |= EDGE1;
        post_clip_tri(ctx, poly[i - 1], poly[i], poly[0], f, c);
    }
}

/* ---- decomposition ------------------------------------------------------------------------- */

void draw_pipe_prim(struct gl_context *ctx, GLenum mode, const struct vertex *v, int n)
{
    switch (mode) {
    case GL_POINTS:
        for (int i = 0; i < n; i++)
            pipe_point(ctx, &v[i]);
        break;
    case GL_LINES:
        for (int i = 0; i + 1 < n; i += 2)
            pipe_line(ctx, &v[i], &v[i + 1], RESET_STIPPLE);
        break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
        if (n < 2)
            break;
        for (int i = 1; i < n; i++)
            pipe_line(ctx, &v[i - 1], &v[i], i == 1 ? RESET_STIPPLE : 0);
        if (mode == GL_LINE_LOOP)
            pipe_line(ctx, &v[n - 1], &v[0], 0);
        break;
    case GL_TRIANGLES:
        for (int i = 0; i + 2 < n; i += 3)
            pipe_tri(ctx, &v[i], &v[i + 1], &v[i + 2], RESET_STIPPLE | EDGE_ALL);
        break;
    case GL_TRIANGLE_STRIP:
        for (int i = 0; i + 2 < n; i++) {
            if (i & 1)
                pipe_tri(ctx, &v[i + 1], &v[i], &v[i + 2], RESET_STIPPLE | EDGE_ALL);
            else
                pipe_tri(ctx, &v[i], &v[i + 1], &v[i + 2], RESET_STIPPLE | EDGE_ALL);
        }
        break;
    case GL_TRIANGLE_FAN:
        for (int i = 0; i + 2 < n; i++)
            pipe_tri(ctx, &v[0], &v[i + 1], &v[i + 2], RESET_STIPPLE | EDGE_ALL);
        break;
    case GL_QUADS:
        for (int i = 0; i + 3 < n; i += 4) {
            pipe_tri(ctx, &v[i], &v[i + 1], &v[i + 3], RESET_STIPPLE | EDGE0 | EDGE2);
            pipe_tri(ctx, &v[i + 1], &v[i + 2], &v[i + 3], EDGE0 | EDGE1);
        }
        break;
    case GL_QUAD_STRIP:
        for (int i = 0; i + 3 < n; i += 2) {
            pipe_tri(ctx, &v[i + 2], &v[i], &v[i + 3], RESET_STIPPLE | EDGE0 | EDGE2);
            pipe_tri(ctx, &v[i], &v[i + 1], &v[i + 3], EDGE0 | EDGE1);
        }
        break;
    case GL_POLYGON:
        for (int i = 0; i + 2 < n; i++) {
            unsigned f = i == 0 ? RESET_STIPPLE | EDGE0 | EDGE2 : EDGE0;
            if (i + 3 == n)
                f |= EDGE1;
            pipe_tri(ctx, &v[i + 1], &v[i + 2], &v[0], f);
        }
        break;
    default:
        break;
    }
}
