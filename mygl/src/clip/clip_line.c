/*
 * clip_line.c — line clipping as llvmpipe's draw module does it (draw_pipe_clip.c do_clip_line):
 * for every plane some end is outside of, in ascending plane order, the plane distances
 * dp = ((x p0 + y p1) + z p2) + w p3 give t1 = max(t1, dp1 / (dp1 - dp0)) when the end is outside
 * and t0 = max(t0, dp0 / (dp0 - dp1)) when the start is; the line is gone once t0 + t1 >= 1.
 * A clipped end becomes v + t (other - v) in clip space and in every varying, with its window
 * position computed in C (no FMA).  A NaN or infinite distance discards the line.
 */
#include "clip/clip.h"
#include "context/context.h"

#include <math.h>

static const float line_planes[6][4] = {
    { -1, 0, 0, 1 }, { 1, 0, 0, 1 }, { 0, -1, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 }, { 0, 0, -1, 1 },
};

static float distance(const struct vertex *v, const float p[4])
{
    return v->clip[0] * p[0] + v->clip[1] * p[1] + v->clip[2] * p[2] + v->clip[3] * p[3];
}

/* dst = a + t (b - a), position and the draw's varyings. */
static void line_interp(struct vertex *dst, float t, const struct vertex *a, const struct vertex *b,
                        const struct draw_state *ds)
{
    *dst = *a;
    for (int i = 0; i < 4; i++)
        dst->clip[i] = a->clip[i] + t * (b->clip[i] - a->clip[i]);
    for (unsigned mask = ds->vary_mask; mask; mask &= mask - 1) {
        const int first = 4 * __builtin_ctz(mask);
        for (int i = first; i < first + 4; i++)
            dst->vary[i] = a->vary[i] + t * (b->vary[i] - a->vary[i]);
    }
    dst->clipmask = 0;
    draw_window_position(&ds->vp, dst);
}

bool clip_line(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
               unsigned planes, struct vertex storage[2],
               const struct vertex **out0, const struct vertex **out1)
{
    float t0 = 0.0f, t1 = 0.0f;
    while (planes) {
        const int plane = __builtin_ctz(planes);
        planes &= planes - 1;
        if (plane >= 6)
            continue;   /* user planes belong to another area; not reached today */
        const float dp0 = distance(v0, line_planes[plane]);
        const float dp1 = distance(v1, line_planes[plane]);
        if (!isfinite(dp0) || !isfinite(dp1))
            return false;
        if (dp1 < 0.0f) {
            const float t = dp1 / (dp1 - dp0);
            if (t > t1) t1 = t;
        }
        if (dp0 < 0.0f) {
            const float t = dp0 / (dp0 - dp1);
            if (t > t0) t0 = t;
        }
        if (t0 + t1 >= 1.0f)
            return false;
    }
    *out0 = v0;
    *out1 = v1;
    if (v0->clipmask) {
        line_interp(&storage[0], t0, v0, v1, &ctx->draw);
        *out0 = &storage[0];
    }
    if (v1->clipmask) {
        line_interp(&storage[1], t1, v1, v0, &ctx->draw);
        *out1 = &storage[1];
    }
    return true;
}
