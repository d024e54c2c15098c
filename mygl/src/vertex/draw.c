/*
 * draw.c — from a batch of immediate-mode vertices to triangles on the rasteriser.
 *
 *   1. derived state: analyse the modelview and projection, rebuild MVP = P x MV (Mesa's order)
 *   2. per vertex: clip = MVP x obj (summed left to right), clip mask, colour clamp, window position
 *   3. per primitive: triangles in the vertex order llvmpipe's setup receives (llvmpipe-facts §3)
 *   4. per triangle: trivially accept, reject, or clip
 */
#include "vertex/draw.h"
#include "clip/clip.h"
#include "context/context.h"
#include "rasterize/triangle.h"

#include <math.h>

static void update_mvp(struct gl_context *ctx)
{
    struct transform_state *t = &ctx->transform;
    struct gl_matrix *mv = stack_top(&t->modelview);
    struct gl_matrix *p = stack_top(&t->projection);
    if (mv->flags & MAT_DIRTY)
        matrix_analyse(mv);
    if (p->flags & MAT_DIRTY)
        matrix_analyse(p);
    if (t->mvp_dirty) {
        matrix_mul_matrix(&t->mvp, p, mv);
        t->mvp_dirty = false;
    }
}

/* Viewport constants as Mesa derives them and st flips them for the y-down framebuffer. */
static void viewport_xform(const struct gl_context *ctx, struct viewport_xform *vp)
{
    const struct transform_state *t = &ctx->transform;
    const float x = (float)t->viewport[0], y = (float)t->viewport[1];
    const float half_w = 0.5f * (float)t->viewport[2];
    const float half_h = 0.5f * (float)t->viewport[3];
    const double n = t->depth_range[0], f = t->depth_range[1];
    vp->scale[0] = half_w;
    vp->translate[0] = half_w + x;
    vp->scale[1] = -half_h;
    vp->translate[1] = (float)ctx->fb.height - (half_h + y);
    vp->scale[2] = (float)(0.5 * (f - n));
    vp->translate[2] = (float)(0.5 * (n + f));
}

void draw_window_position(const struct viewport_xform *vp, struct vertex *v)
{
    const float oow = 1.0f / v->clip[3];
    for (int i = 0; i < 3; i++)
        v->win[i] = v->clip[i] * oow * vp->scale[i] + vp->translate[i];
    v->win[3] = oow;
}

/* Vertex colour clamp (GL_CLAMP_VERTEX_COLOR) as llvmpipe's min-then-max evaluates it: NaN gives 1
 * (llvmpipe-lighting-facts §6). */
static inline float clamp01(float c)
{
    const float t = c < 1.0f ? c : 1.0f;
    return t > 0.0f ? t : 0.0f;
}

static void transform_vertices(struct gl_context *ctx, struct vertex *verts, int count,
                               const struct viewport_xform *vp)
{
    const float *m = ctx->transform.mvp.m;
    for (int i = 0; i < count; i++) {
        struct vertex *v = &verts[i];
        const float x = v->obj[0], y = v->obj[1], z = v->obj[2], w = v->obj[3];
        for (int k = 0; k < 4; k++)
            v->clip[k] = x * m[k] + y * m[4 + k] + z * m[8 + k] + w * m[12 + k];
        v->clipmask = clip_mask(v->clip);
        for (int k = 0; k < 4; k++)
            v->color[k] = clamp01(v->color[k]);
        if (v->clipmask == 0)
            draw_window_position(vp, v);
    }
}

struct tri_sink {
    struct gl_context *ctx;
    const struct viewport_xform *vp;
};

/* One triangle in setup order; the provoking (flat-shading) vertex is the last one. */
static void emit_triangle(const struct tri_sink *s, const struct vertex *a, const struct vertex *b,
                          const struct vertex *c)
{
    const unsigned or_mask = a->clipmask | b->clipmask | c->clipmask;
    if (or_mask == 0) {
        raster_triangle(s->ctx, a, b, c, c->color);
        return;
    }
    if (a->clipmask & b->clipmask & c->clipmask)
        return;
    struct vertex storage[CLIP_MAX_POLYGON];
    const struct vertex *poly[CLIP_MAX_POLYGON];
    const int n = clip_triangle(a, b, c, or_mask, s->vp, storage, poly);
    /* The clipped polygon goes out as the fan (p[i-1], p[i], p[0]); flat shading keeps the original
     * provoking vertex's colour. */
    for (int i = 2; i < n; i++)
        raster_triangle(s->ctx, poly[i - 1], poly[i], poly[0], c->color);
}

static bool any_clipped(const struct vertex *v, int count)
{
    for (int i = 0; i < count; i++)
        if (v[i].clipmask)
            return true;
    return false;
}

static void draw_triangles_of(const struct tri_sink *s, GLenum mode, const struct vertex *v, int n)
{
    switch (mode) {
    case GL_TRIANGLES:
        for (int i = 2; i < n; i += 3)
            emit_triangle(s, &v[i - 2], &v[i - 1], &v[i]);
        break;
    case GL_TRIANGLE_STRIP:
        for (int i = 2; i < n; i++) {
            if (i & 1)
                emit_triangle(s, &v[i - 1], &v[i - 2], &v[i]);
            else
                emit_triangle(s, &v[i - 2], &v[i - 1], &v[i]);
        }
        break;
    case GL_TRIANGLE_FAN:
        for (int i = 2; i < n; i++)
            emit_triangle(s, &v[0], &v[i - 1], &v[i]);
        break;
    case GL_POLYGON:
        /* (v[i-1], v[i], v0): the provoking vertex of a polygon is its first. */
        for (int i = 2; i < n; i++)
            emit_triangle(s, &v[i - 1], &v[i], &v[0]);
        break;
    case GL_QUADS: {
        /* llvmpipe's diagonal depends on the path (llvmpipe-facts §8 item 4): a smooth draw with no
         * vertex outside the volume goes through the rectangle fallback, (v0,v1,v2) (v0,v2,v3);
         * flat shading or any clipped vertex in the draw decomposes as (v0,v1,v3) (v1,v2,v3). */
        const bool decompose = s->ctx->polygon.shade_model == GL_FLAT || any_clipped(v, n - n % 4);
        for (int i = 3; i < n; i += 4) {
            const struct vertex *q = &v[i - 3];
            if (decompose) {
                emit_triangle(s, &q[0], &q[1], &q[3]);
                emit_triangle(s, &q[1], &q[2], &q[3]);
            } else {
                emit_triangle(s, &q[0], &q[1], &q[2]);
                emit_triangle(s, &q[0], &q[2], &q[3]);
            }
        }
        break;
    }
    case GL_QUAD_STRIP: {
        /* Both paths make the same two triangles per quad, but the draw pipeline (taken when a
         * vertex of the draw needs clipping) emits them in the other order. */
        const bool pipeline = any_clipped(v, n);
        for (int i = 3; i < n; i += 2) {
            if (pipeline) {
                emit_triangle(s, &v[i - 1], &v[i - 3], &v[i]);
                emit_triangle(s, &v[i - 3], &v[i - 2], &v[i]);
            } else {
                emit_triangle(s, &v[i - 3], &v[i - 2], &v[i]);
                emit_triangle(s, &v[i - 1], &v[i - 3], &v[i]);
            }
        }
        break;
    }
    default:
        /* Points and lines are drawn by their own rasterisers (not yet part of this pipeline). */
        break;
    }
}

void draw_prims(struct gl_context *ctx, struct vertex *verts, int count,
                const struct immediate_prim *prims, int prim_count)
{
    if (!ctx->fb.color || count == 0)
        return;
    update_mvp(ctx);
    struct viewport_xform vp;
    viewport_xform(ctx, &vp);
    transform_vertices(ctx, verts, count, &vp);
    const struct tri_sink sink = { ctx, &vp };
    for (int p = 0; p < prim_count; p++)
        draw_triangles_of(&sink, prims[p].mode, verts + prims[p].start, prims[p].count);
    ctx->fb_needs_flush = true;
}
