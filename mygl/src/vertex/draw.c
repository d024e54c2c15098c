/*
 * draw.c — from a batch of vertices to primitives on the rasterisers:
 *   1. the vertex stage (vertex_stage.c) shades every vertex and classifies it against the volume;
 *   2. per primitive: triangles in the vertex order llvmpipe's setup receives (llvmpipe-facts §3);
 *   3. per triangle: trivially accept, reject, or clip.
 */
#include "vertex/draw.h"
#include "clip/clip.h"
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "rasterize/triangle.h"
#include "vertex/draw_pipe.h"
#include "vertex/vertex_stage.h"

#include <math.h>

struct tri_sink {
    struct gl_context *ctx;
};

/* One triangle in setup order; the provoking (flat-shading) vertex is the last one. */
static void emit_triangle(const struct tri_sink *s, const struct vertex *a, const struct vertex *b,
                          const struct vertex *c)
{
    const unsigned or_mask = a->clipmask | b->clipmask | c->clipmask;
    if (or_mask == 0) {
        raster_triangle(s->ctx, a, b, c, c);
        return;
    }
    if (a->clipmask & b->clipmask & c->clipmask)
        return;
    struct vertex storage[CLIP_MAX_POLYGON];
    const struct vertex *poly[CLIP_MAX_POLYGON];
    const int n = clip_triangle(s->ctx, a, b, c, or_mask, storage, poly, NULL);
    /* The clipped polygon goes out as the fan (p[i-1], p[i], p[0]); flat shading keeps the original
     * provoking vertex's colour. */
    for (int i = 2; i < n; i++)
        raster_triangle(s->ctx, poly[i - 1], poly[i], poly[0], c);
}

static bool any_clipped(const struct vertex *v, int count)
{
    for (int i = 0; i < count; i++)
        if (v[i].clipmask)
            return true;
    return false;
}

/* llvmpipe sends a draw through the draw module's pipeline (instead of straight to setup) when a
 * vertex needs clipping; the order of some decompositions depends on it.  (The state-dependent
 * reasons, feedback and fragops_needs_pipeline() included, send the whole draw to
 * vertex/draw_pipe.c instead.) */
static bool uses_draw_pipeline(const struct gl_context *ctx, const struct vertex *v, int count)
{
    (void)ctx;
    return any_clipped(v, count);
}

/* GL_FLAT sends quads through the draw pipeline's flat-shade stage only when there is a colour
 * varying to make flat: a uniform colour (draw.h) is folded into the fragment shader instead, and the
 * quads keep the rectangle path's diagonal (measured: the red book's flat-shaded checker quads). */
static bool flat_varyings(const struct gl_context *ctx)
{
    const unsigned colours = VARYMASK_COLOR0 | VARYMASK_COLOR1 | VARYMASK_BCOLOR0 | VARYMASK_BCOLOR1;
    return ctx->polygon.shade_model == GL_FLAT && (ctx->draw.vary_mask & colours & ~ctx->draw.uniform_vary_mask);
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
         * an indexed draw, flat shading or any clipped vertex in the draw decomposes as
         * (v0,v1,v3) (v1,v2,v3). */
        const bool decompose = s->ctx->draw.indexed || flat_varyings(s->ctx) ||
                               uses_draw_pipeline(s->ctx, v, n - n % 4);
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
        const bool pipeline = uses_draw_pipeline(s->ctx, v, n);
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
    bitmap_cache_flush(ctx);   /* st's bitmap cache draws before anything else (not at glRasterPos) */
    vertex_stage_prepare(ctx);
    vertex_stage_run(ctx, verts, count);
    const struct tri_sink sink = { ctx };
    ctx->draw.smooth_kind = SMOOTH_NONE;
    for (int p = 0; p < prim_count; p++) {
        /* Mesa's state tracker draws each run of primitives of one mode as one multi-draw, and
         * llvmpipe returns from a multi-draw whose first draw has no vertices without drawing any
         * of it (measured: glBegin/glEnd with no vertex, then a polygon of the same mode, in one
         * batch: the polygon is not drawn; glMultiDrawArrays with counts {0, 4} draws nothing). */
        if (prims[p].count == 0 && (p == 0 || prims[p - 1].mode != prims[p].mode)) {
            while (p + 1 < prim_count && prims[p + 1].mode == prims[p].mode)
                p++;
            continue;
        }
        /* Points, lines, feedback/selection, and triangles when llvmpipe runs its draw pipeline
         * (vertex/draw_pipe.c). */
        if (draw_pipe_takes(ctx, prims[p].mode))
            draw_pipe_prim(ctx, prims[p].mode, verts + prims[p].start, prims[p].count);
        else
            draw_triangles_of(&sink, prims[p].mode, verts + prims[p].start, prims[p].count);
    }
    ctx->fb_needs_flush = true;
}
