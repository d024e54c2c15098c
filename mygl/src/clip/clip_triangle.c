/*
 * clip_triangle.c — triangle clipping exactly as llvmpipe's draw module does it
 * (draw_pipe_clip.c; llvmpipe-facts §2): the plane distance summed left to right in float, a vertex
 * inside when its distance is >= 0, and each intersection interpolated from the vertex closer to the
 * plane with new = a + t * (b - a), the same t for position and colour.
 */
#include "clip/clip.h"
#include "context/context.h"

#include <math.h>

/* Plane vectors, in clip-mask bit order. */
static const float planes_xyzw[6][4] = {
    { -1, 0, 0, 1 }, { 1, 0, 0, 1 }, { 0, -1, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 }, { 0, 0, -1, 1 },
};

unsigned clip_mask(const float c[4])
{
    unsigned m = 0;
    if (c[0] > c[3]) m |= CLIP_RIGHT;
    if (0.0f > c[0] + c[3]) m |= CLIP_LEFT;
    if (c[1] > c[3]) m |= CLIP_TOP;
    if (0.0f > c[1] + c[3]) m |= CLIP_BOTTOM;
    if (0.0f > c[2] + c[3]) m |= CLIP_NEAR;
    if (c[2] > c[3]) m |= CLIP_FAR;
    return m;
}

static float plane_distance(const struct vertex *v, const float p[4])
{
    return v->clip[0] * p[0] + v->clip[1] * p[1] + v->clip[2] * p[2] + v->clip[3] * p[3];
}

static inline float lerp(float t, float a, float b)
{
    return a + t * (b - a);
}

/* dst = a + t * (b - a) for the position and every varying of the draw, then a fresh window
 * position. */
static void interpolate(struct vertex *dst, float t, const struct vertex *a, const struct vertex *b,
                        const struct draw_state *ds)
{
    for (int i = 0; i < 4; i++)
        dst->clip[i] = lerp(t, a->clip[i], b->clip[i]);
    for (unsigned mask = ds->vary_mask; mask; mask &= mask - 1) {
        const int first = 4 * __builtin_ctz(mask);
        for (int i = first; i < first + 4; i++)
            dst->vary[i] = lerp(t, a->vary[i], b->vary[i]);
    }
    dst->clipmask = 0;
    dst->edge_flag = GL_TRUE;
    draw_window_position(&ds->vp, dst);
}

int clip_triangle(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                  const struct vertex *v2, unsigned planes,
                  struct vertex storage[CLIP_MAX_POLYGON], const struct vertex *out[CLIP_MAX_POLYGON],
                  bool edges[CLIP_MAX_POLYGON])
{
    const struct draw_state *ds = &ctx->draw;
    const struct vertex *list_a[CLIP_MAX_POLYGON + 1], *list_b[CLIP_MAX_POLYGON + 1];
    const struct vertex **in = list_a, **outl = list_b;
    int n = 3, used = 0;
    bool edge_a[CLIP_MAX_POLYGON + 1] = { true, true, true }, edge_b[CLIP_MAX_POLYGON + 1];
    bool *in_edge = edge_a, *out_edge = edge_b;
    if (edges) {
        edge_a[0] = edges[0];
        edge_a[1] = edges[1];
        edge_a[2] = edges[2];
    }
    in[0] = v0;
    in[1] = v1;
    in[2] = v2;

    while (planes && n >= 3) {
        const int plane = __builtin_ctz(planes);
        planes &= planes - 1;
        const float *p = plane < CLIP_USER_SHIFT ? planes_xyzw[plane]
                                                 : ctx->ops.clip_user[plane - CLIP_USER_SHIFT];
        int count = 0;

        in[n] = in[0];
        in_edge[n] = in_edge[0];
        const struct vertex *prev = in[0];
        bool edge_prev = in_edge[0];
        float dp_prev = plane_distance(prev, p);
        if (!isfinite(dp_prev))
            return 0;
        for (int i = 1; i <= n; i++) {
            const struct vertex *cur = in[i];
            const float dp = plane_distance(cur, p);
            if (!isfinite(dp))
                return 0;
            bool crossing;
            if (dp_prev >= 0.0f) {
                out_edge[count] = edge_prev;
                outl[count++] = prev;
                crossing = dp < 0.0f;
            } else {
                crossing = !(dp < 0.0f);
            }
            if (crossing) {
                if (used == CLIP_MAX_POLYGON || count == CLIP_MAX_POLYGON)
                    return 0;
                struct vertex *nv = &storage[used++];
                const float denom = dp - dp_prev;
                if (dp < 0.0f) {
                    /* Leaving the volume: start from whichever end is nearer the plane. */
                    if (-dp < dp_prev)
                        interpolate(nv, dp / denom, cur, prev, ds);
                    else
                        interpolate(nv, -dp_prev / denom, prev, cur, ds);
                    /* no edge along a frustum plane */
                    nv->edge_flag = GL_FALSE;
                } else {
                    /* Coming back in. */
                    if (-dp_prev < dp)
                        interpolate(nv, -dp_prev / denom, prev, cur, ds);
                    else
                        interpolate(nv, dp / denom, cur, prev, ds);
                    nv->edge_flag = prev->edge_flag;
                }
                out_edge[count] = edge_prev;
                outl[count++] = nv;
            }
            prev = cur;
            edge_prev = in_edge[i];
            dp_prev = dp;
        }
        const struct vertex **t = in;
        in = outl;
        outl = t;
        bool *te = in_edge;
        in_edge = out_edge;
        out_edge = te;
        n = count;
    }
    if (n < 3)
        return 0;
    for (int i = 0; i < n; i++) {
        out[i] = in[i];
        if (edges)
            edges[i] = in_edge[i];
    }
    return n;
}
