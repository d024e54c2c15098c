/*
 * triangle.c — triangle setup and coverage, bit-exact with llvmpipe (lp_setup_tri.c, lp_rast_tri,
 * lp_state_setup.c; llvmpipe-facts §3-§4).
 *
 * Coverage is computed in fixed point: each vertex snaps to 1/256 pixel with round-to-nearest-even,
 * the signed area decides facing and culling, and a pixel (X, Y) (integer indices, y-down) is inside
 * when all three edge functions E = c - dcdx*(256X) + dcdy*(256Y) are > 0, c carrying the fill-rule
 * bias.  Because each E is linear in X, the covered run of a row is found exactly with integer
 * division instead of testing pixel by pixel.
 *
 * Attributes use the unsnapped float positions of the same (possibly swapped) vertices: one plane
 * per varying, premultiplied by 1/w, divided at each pixel by the interpolated 1/w.  Each span also
 * carries an evaluator of these planes (span->eval, valid only while the span is being shaded) so that
 * the texture stage can evaluate texcoords at the pixels of a fragment's 2x2 quad that the triangle
 * does not cover (texture LOD, llvmpipe-texture-facts §3.1).
 */
#include "rasterize/triangle.h"
#include "context/context.h"
#include "fragment/fragment.h"
#include "framebuffer/deferred_clear.h"
#include "rasterize/polygon_offset.h"
#include "rasterize/span_kernels.h"
#include "rasterize/raster_threads.h"
#include "rasterize/triangle_bin.h"
#include "rasterize/triangle_setup.h"

#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <stdint.h>
#include <string.h>

/* Snap a window coordinate: (v - 0.5) * 256 rounded to nearest even (cvtps2dq). */
static bool snap(float v, int64_t *out)
{
    const float t = (v - 0.5f) * 256.0f;
    if (!(fabsf(t) < 1073741824.0f))   /* beyond llvmpipe's fixed-point range, or NaN */
        return false;
    *out = (int64_t)lrintf(t);
    return true;
}

/* One edge's bound on the covered pixels X of row Y, stepped exactly from row to row.  With
 * E(X) = k - dcdx*X, k = c + dcdy*Y:
 *   dcdx > 0: X <= floor((k - 1) / dcdx)          (an upper bound)
 *   dcdx < 0: X >= floor(-k / -dcdx) + 1          (a lower bound)
 *   dcdx = 0: all or nothing, as k > 0            (a range of rows, found once)
 * The quotient q and remainder r (0 <= r < d) of the numerator by the divisor d are kept; one row adds
 * dcdy (or -dcdy) to the numerator, i.e. dq = floor(step / d) to q and dr = step - dq*d to r, carrying
 * when r reaches d: the same integers as dividing on every row, without a division. */
struct edge_bound {
    int64_t q, r, d, dq, dr;   /* r is kept as remainder - d, in [-d, 0): a carry is r >= 0 */
};

static void edge_bound_init(struct edge_bound *b, int64_t num, int64_t step, int64_t d)
{
    b->d = d;
    b->q = floor_div(num, d);
    b->r = num - b->q * d - d;
    b->dq = floor_div(step, d);
    b->dr = step - b->dq * d;
}

static inline void edge_bound_next(struct edge_bound *b)
{
    b->q += b->dq;
    b->r += b->dr;
    const int64_t carry = -(int64_t)(b->r >= 0);   /* all ones when r >= 0, else 0: no branch */
    b->q -= carry;
    b->r -= b->d & carry;
}

/* The row loop of stepped_runs for nup upper and nlow lower bounds (constants at each call site, so
 * the bounds are locals the compiler keeps in registers; an unused one is not stepped). */
static inline __attribute__((always_inline)) int step_rows(struct edge_bound u0, struct edge_bound u1,
                                                           struct edge_bound l0, struct edge_bound l1, int nup,
                                                           int nlow, int64_t px0, int64_t px1, int64_t y0,
                                                           int64_t y1, struct span_run *out)
{
    int n = 0;
    for (int64_t y = y0; y <= y1; y++) {
        int64_t lo = max64(px0, l0.q + 1), hi = min64(px1, u0.q);
        if (nlow == 2)
            lo = max64(lo, l1.q + 1);
        if (nup == 2)
            hi = min64(hi, u1.q);
        /* written always, kept when not empty (out has room for a run per row) */
        out[n].y = (int)y;
        out[n].x0 = (int)lo;
        out[n].n = (int)(hi - lo + 1);
        n += lo <= hi;
        edge_bound_next(&u0);
        edge_bound_next(&l0);
        if (nup == 2)
            edge_bound_next(&u1);
        if (nlow == 2)
            edge_bound_next(&l1);
    }
    return n;
}

#if defined(__SSE2__)
/* step_rows with the four bounds in two registers of two 64-bit lanes, (u0, u1) and (l0, l1), the same
 * integers: q += dq + 1 + neg and r -= d & ~neg, neg being all ones where r + dr < 0 (its sign
 * broadcast from the upper 32 bits, as SSE2 has no 64-bit compare).  A missing bound is fixed at the
 * box (dq = dr = 0, r = -1: never a carry).  The scalar step_rows stays the reference (MYGL_SIMD=0). */
static int step_rows_sse2(const struct edge_bound *up, int nup, const struct edge_bound *low, int nlow,
                          int64_t px0, int64_t px1, int64_t y0, int64_t y1, struct span_run *out)
{
    const struct edge_bound fixed_up = { px1, -1, 1, 0, 0 }, fixed_low = { px0 - 1, -1, 1, 0, 0 };
    const struct edge_bound *u1 = nup == 2 ? &up[1] : &fixed_up, *l1 = nlow == 2 ? &low[1] : &fixed_low;
    __m128i qu = _mm_set_epi64x(u1->q, up[0].q), ru = _mm_set_epi64x(u1->r, up[0].r);
    __m128i ql = _mm_set_epi64x(l1->q, low[0].q), rl = _mm_set_epi64x(l1->r, low[0].r);
    const __m128i du = _mm_set_epi64x(u1->d, up[0].d), dl = _mm_set_epi64x(l1->d, low[0].d);
    const __m128i dqu = _mm_set_epi64x(u1->dq + 1, up[0].dq + 1), dql = _mm_set_epi64x(l1->dq + 1, low[0].dq + 1);
    const __m128i dru = _mm_set_epi64x(u1->dr, up[0].dr), drl = _mm_set_epi64x(l1->dr, low[0].dr);
    int n = 0;
    for (int64_t y = y0; y <= y1; y++) {
        const int64_t hi = min64(px1, min64(_mm_cvtsi128_si64(qu), _mm_cvtsi128_si64(_mm_unpackhi_epi64(qu, qu))));
        const int64_t lo = max64(px0, max64(_mm_cvtsi128_si64(ql), _mm_cvtsi128_si64(_mm_unpackhi_epi64(ql, ql))) + 1);
        out[n].y = (int)y;
        out[n].x0 = (int)lo;
        out[n].n = (int)(hi - lo + 1);
        n += lo <= hi;
        ru = _mm_add_epi64(ru, dru);
        rl = _mm_add_epi64(rl, drl);
        const __m128i negu = _mm_srai_epi32(_mm_shuffle_epi32(ru, _MM_SHUFFLE(3, 3, 1, 1)), 31);
        const __m128i negl = _mm_srai_epi32(_mm_shuffle_epi32(rl, _MM_SHUFFLE(3, 3, 1, 1)), 31);
        qu = _mm_add_epi64(_mm_add_epi64(qu, dqu), negu);
        ql = _mm_add_epi64(_mm_add_epi64(ql, dql), negl);
        ru = _mm_sub_epi64(ru, _mm_andnot_si128(negu, du));
        rl = _mm_sub_epi64(rl, _mm_andnot_si128(negl, dl));
    }
    return n;
}
#endif

/* The covered runs of rows y0..y1 (at most TRI_RUN_BATCH of them) inside the box px0..px1, into out;
 * returns their number.  The edge bounds are exact integers, so starting the stepping at any row gives
 * the runs that stepping there from the first row gives (batches and the rasterizer threads' bands
 * start at their own rows).  Of the three edges' dcdx, which sum to zero, at most two are positive and
 * at most two negative, and one is zero only when the other two have opposite signs: two upper bounds
 * and one lower, one upper and two lower, or one of each. */
int stepped_runs(const struct edge e[3], int64_t px0, int64_t px1, int64_t y0, int64_t y1,
                        struct span_run *out)
{
    for (int i = 0; i < 3; i++) {
        if (e[i].dcdx != 0)
            continue;
        /* k(y) = k0 + dcdy*t > 0 with t = y - y0 */
        const int64_t k0 = e[i].c + e[i].dcdy * y0;
        if (e[i].dcdy == 0) {
            if (k0 <= 0)
                return 0;
        } else if (e[i].dcdy > 0) {
            y0 = max64(y0, y0 + floor_div(-k0, e[i].dcdy) + 1);   /* t > -k0/dcdy */
        } else {
            y1 = min64(y1, y0 + floor_div(k0 - 1, -e[i].dcdy));   /* t < k0/-dcdy */
        }
    }
    struct edge_bound up[2], low[2];
    int nup = 0, nlow = 0;
    for (int i = 0; i < 3; i++) {
        const int64_t k = e[i].c + e[i].dcdy * y0;
        if (e[i].dcdx > 0)
            edge_bound_init(&up[nup++], k - 1, e[i].dcdy, e[i].dcdx);
        else if (e[i].dcdx < 0)
            edge_bound_init(&low[nlow++], -k, -e[i].dcdy, -e[i].dcdx);
    }
#if defined(__SSE2__)
    if (span_simd_level != SPAN_SCALAR)
        return step_rows_sse2(up, nup, low, nlow, px0, px1, y0, y1, out);
#endif
    if (nup == 2)
        return step_rows(up[0], up[1], low[0], low[0], 2, 1, px0, px1, y0, y1, out);
    if (nlow == 2)
        return step_rows(up[0], up[0], low[0], low[1], 1, 2, px0, px1, y0, y1, out);
    return step_rows(up[0], up[0], low[0], low[0], 1, 1, px0, px1, y0, y1, out);
}

/* One triangle's planes, ready for its spans. */
struct tri_shader {
    struct plane z, w;
    bool offset;                       /* polygon offset, setup path: z = clamp01(plane + off) */
    float off;
    int count;                         /* active varying slots */
    unsigned char dst[VARY_COUNT];     /* slot written */
    bool constant[VARY_COUNT];         /* flat: value fixed */
    float value[VARY_COUNT];           /* the flat value */
    struct plane p[VARY_COUNT];
    signed char index[VARY_COUNT];     /* slot -> k, -1 if the slot is not active */
    bool direct;                       /* spans go to span_direct_rgba8 (fragment_direct_rgba8_ok) */
    struct span_direct dk;             /* its planes and depth state */
};

/* span->eval: a varying at any pixel, the same arithmetic as shade_run (for texture LOD). */
static float tri_eval(const void *data, int slot, int x, int y)
{
    const struct tri_shader *ts = data;
    const int k = ts->index[slot];
    if (k < 0)
        return 0.0f;
    if (ts->constant[k])
        return ts->value[k];
    const float fx = (float)x, fy = (float)y;
    const float rw = 1.0f / plane_eval(&ts->w, fx, fy);
    return plane_eval(&ts->p[k], fx, fy) * rw;
}

/* Fill a span of the triangle and hand it to the fragment stage.  Steps (one row, up to SPAN_MAX):
 *   1. z (with the setup-path polygon offset) and live for every fragment;
 *   2. early tests: when fragment_early_depth_ok(ctx) (nothing before the depth test can discard),
 *      the scissor, stencil and depth tests run here, before the varyings exist, and a span with no
 *      live fragment left ends (llvmpipe's early depth; the surviving set and the buffers' contents
 *      are the same as in spec order since none of these tests reads a varying);
 *   3. 1/w and the active varyings (only the slots of ctx->draw.vary_mask), perspective-divided;
 *   4. fragment_process_span() for the remaining stages.
 * The per-pixel loops are span_kernels.h's (scalar reference or SIMD, identical bits). */
static void shade_run(struct gl_context *ctx, struct span *sp, const struct tri_shader *ts, bool front, int y, int x0,
                      int x1)
{
    const float fy = (float)y;
    const bool early = fragment_early_depth_ok(ctx);
    for (int start = x0; start <= x1; start += SPAN_MAX) {
        const int n = (x1 - start + 1) < SPAN_MAX ? (x1 - start + 1) : SPAN_MAX;
        sp->x = start;
        sp->y = y;
        sp->count = n;
        sp->front_facing = front;
        sp->stipple = ctx->ops.poly_stipple && !ctx->ops.raster_non_polygon;
        sp->vary_mask = ctx->draw.vary_mask;
        sp->eval = tri_eval;
        sp->eval_data = ts;
        SPAN_KERNEL(span_eval_z)(ts->z.a0, ts->z.dadx, ts->z.dady, fy, start, n, ts->offset, ts->off, sp->z);
        memset(sp->live, 1, (size_t)n);
        if (early && !fragment_early_tests(ctx, sp)) {
            sp->eval = NULL;
            sp->eval_data = NULL;
            continue;
        }
        float rw[SPAN_MAX];
        SPAN_KERNEL(span_eval_rw)(ts->w.a0, ts->w.dadx, ts->w.dady, fy, start, n, rw);
        for (int k = 0; k < ts->count; k++) {
            float *dst = sp->attr[ts->dst[k]];
            if (ts->constant[k]) {
                SPAN_KERNEL(span_fill)(ts->value[k], n, dst);
            } else {
                const struct plane *p = &ts->p[k];
                SPAN_KERNEL(span_eval_attr)(p->a0, p->dadx, p->dady, fy, start, n, rw, dst);
            }
        }
        fragment_process_span(ctx, sp);
        sp->eval = NULL;   /* the evaluator points into this triangle's setup: never let it outlive it */
        sp->eval_data = NULL;
    }
}

/* Flat colours, and varyings that are a uniform for the draw (draw.h), are constant. */
static inline bool tri_varying_constant(const struct gl_context *ctx, bool flat, int group)
{
    return (flat && (group == 0 || group == 1)) || (ctx->draw.uniform_vary_mask & (1u << group));
}

/* A varying's plane, premultiplied by 1/w. */
static inline void tri_varying_plane(struct plane *p, const struct plane_basis *basis, const struct vertex *const *v,
                                     int src)
{
    plane_setup(p, basis, v[0]->vary[src] * v[0]->win[3], v[1]->vary[src] * v[1]->win[3],
                v[2]->vary[src] * v[2]->win[3]);
}

/* The direct kernel's planes and state (polygon offset as in ts). */
static void tri_direct_setup(const struct gl_context *ctx, struct tri_shader *ts, const struct tri_geometry *g,
                             const float *provoking_color, bool constant)
{
    struct span_direct *d = &ts->dk;
    tri_direct_planes(d, g, constant, provoking_color);
    d->offset = ts->offset;
    d->off = ts->offset ? ts->off : 0.0f;
    tri_direct_depth(d, ctx);
}

static bool is_front(const struct gl_context *ctx, bool ccw)
{
    return (ctx->polygon.front_face == GL_CCW) == ccw;
}

/* The covered runs of rows y0..y1 of g, in batches of at most TRI_RUN_BATCH rows, to fn(data, runs, n). */
static void tri_runs(const struct tri_geometry *g, int64_t y0, int64_t y1,
                     void (*fn)(void *data, const struct span_run *runs, int n), void *data)
{
    tri_edge_runs(g->e, g->px0, g->px1, y0, y1, fn, data);
}

/* Snap the vertices and compute the signed fixed-point area; false if a position is out of range. */
static bool tri_snap(struct tri_geometry *g, int64_t *area)
{
    for (int i = 0; i < 3; i++)
        if (!snap(g->win[i][0], &g->X[i]) || !snap(g->win[i][1], &g->Y[i]))
            return false;
    const int64_t *X = g->X, *Y = g->Y;
    *area = (X[0] - X[1]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[0] - Y[1]);
    return true;
}

/* Make the area positive, then the edges, the box clipped to the buffer and the plane basis; false
 * if no pixel of the buffer can be covered. */
bool tri_finish(struct tri_geometry *g, int64_t area, bool first_provoking, int fb_width, int fb_height)
{
    int64_t *X = g->X, *Y = g->Y;
    if (area < 0) {
        /* llvmpipe makes every triangle positive by swapping v0 and v1 (last-vertex provoking) or
         * v1 and v2 (first-vertex provoking); attributes see the swapped order too. */
        const int a = first_provoking ? 1 : 0;
        const int b = a + 1;
        const struct vertex *tv = g->v[a]; g->v[a] = g->v[b]; g->v[b] = tv;
        const float *tw = g->win[a]; g->win[a] = g->win[b]; g->win[b] = tw;
        const float *tc = g->col[a]; g->col[a] = g->col[b]; g->col[b] = tc;
        int64_t t = X[a]; X[a] = X[b]; X[b] = t;
        t = Y[a]; Y[a] = Y[b]; Y[b] = t;
    }

    /* Edge functions with the bottom-left fill rule (bottom_edge_rule = 1). */
    for (int i = 0; i < 3; i++) {
        const int j = (i + 1) % 3;
        int64_t dcdx = Y[i] - Y[j];
        int64_t dcdy = X[i] - X[j];
        int64_t c = dcdx * X[i] - dcdy * Y[i];
        if (dcdx < 0 || (dcdx == 0 && dcdy < 0))
            c += 1;
        g->e[i].c = c;
        g->e[i].dcdx = dcdx * 256;
        g->e[i].dcdy = dcdy * 256;
    }

    /* Pixel bounding box, clipped to the framebuffer. */
    if (!tri_pixel_box(X, Y, fb_width, fb_height, &g->px0, &g->px1, &g->py0, &g->py1))
        return false;

    /* Attribute planes from the float window positions. */
    const float *const *w = g->win;
    const float x0 = w[0][0], y0 = w[0][1];
    const float dx01 = x0 - w[1][0], dy01 = y0 - w[1][1];
    const float dx20 = w[2][0] - x0, dy20 = w[2][1] - y0;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const struct plane_basis basis = {
        x0, y0, dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa,
    };
    g->basis = basis;
    return true;
}

/* One triangle's rows after setup: what every worker needs to shade its share. */
struct tri_job {
    struct gl_context *ctx;
    const struct tri_shader *ts;
    const struct tri_geometry *g;  /* edges and the bounding box, clipped to the framebuffer */
    bool front;
};

/* The direct path (fragment_direct_rgba8_ok): a batch of runs goes to one kernel call, so a small
 * triangle pays the kernel's set-up once instead of once a row. */
void tri_direct_runs(void *data, const struct span_run *runs, int n)
{
    const struct tri_direct *t = data;
    struct framebuffer *fb = t->fb;
    /* Deferred clears: the rows the runs are in (a row belongs to one worker, tri_job_worker and
     * triangle_bin.c's bands). */
    if (fb->pending_any)
        for (int r = 0; r < n; r++)
            framebuffer_resolve_row(fb, runs[r].y);
    SPAN_DIRECT_KERNEL(t->box_width)(t->dk, runs, n, fb->depth, fb->color, fb->width);
}

/* The general path: each run through shade_run, with the shading thread's span. */
struct tri_general {
    const struct tri_job *job;
    struct span *sp;
};

static void tri_general_runs(void *data, const struct span_run *runs, int n)
{
    const struct tri_general *w = data;
    const struct tri_job *t = w->job;
    for (int r = 0; r < n; r++)
        shade_run(t->ctx, w->sp, t->ts, t->front, runs[r].y, runs[r].x0, runs[r].x0 + runs[r].n - 1);
}

/* Shade rows y0..y1 of a job with span sp. */
static void tri_job_shade(const struct tri_job *t, struct span *sp, int64_t y0, int64_t y1)
{
    if (t->ts->direct) {
        struct tri_direct d = { &t->ctx->fb, &t->ts->dk, t->g->px1 - t->g->px0 + 1 };
        tri_runs(t->g, y0, y1, tri_direct_runs, &d);
        return;
    }
    struct tri_general w = { t, sp };
    tri_runs(t->g, y0, y1, tri_general_runs, &w);
}

/* Rows are dealt out in bands of TRI_BAND_ROWS, band b to worker b % workers: each framebuffer row
 * belongs to one worker, so the pixels and the order in which each is written do not depend on the
 * thread count.  A band is an even number of rows, keeping each 2x2 quad's two rows together.
 * Only a triangle whose box has at least TRI_PARALLEL_MIN_PIXELS is split: a fork-join costs tens of
 * microseconds on a busy machine (measured, default threads on 2 vCPUs: with 4 096 the 256x256 cube took
 * 156 us a frame against 50 us on one thread, with 16 384 92 us, with 65 536 52 us, while 1024x1024 fill
 * still went from 99 ms to 54 ms). */
enum { TRI_BAND_ROWS = 8, TRI_PARALLEL_MIN_PIXELS = 65536 };

static void tri_job_worker(void *arg, int worker, int workers, struct span *sp)
{
    const struct tri_job *t = arg;
    const int64_t py0 = t->g->py0, py1 = t->g->py1;
    const int64_t first = py0 - (py0 % TRI_BAND_ROWS);   /* bands are aligned to framebuffer rows */
    for (int64_t b = first + (int64_t)worker * TRI_BAND_ROWS; b <= py1; b += (int64_t)workers * TRI_BAND_ROWS) {
        const int64_t y0 = b < py0 ? py0 : b;
        const int64_t y1 = b + TRI_BAND_ROWS - 1 < py1 ? b + TRI_BAND_ROWS - 1 : py1;
        tri_job_shade(t, sp, y0, y1);
    }
}

/* Whether a triangle's box is worth a fork-join of its own. */
bool tri_splits(int64_t width, int64_t height)
{
    return height > TRI_BAND_ROWS && width * height >= TRI_PARALLEL_MIN_PIXELS;
}

/* The context's pool, started on first use (NULL if it cannot be). */
struct raster_pool *tri_pool_get(struct gl_context *ctx)
{
    if (!ctx->raster_pool_tried) {
        ctx->raster_pool_tried = true;
        ctx->raster_pool = raster_pool_create(ctx->raster_threads);
    }
    return ctx->raster_pool;
}

/* The pool to spread a triangle over, or NULL to shade it on this thread: small triangles are not
 * worth a fork-join, and an active occlusion query counts into one shared total. */
static struct raster_pool *tri_pool(struct gl_context *ctx, int64_t width, int64_t height)
{
    if (ctx->raster_threads < 2 || !tri_splits(width, height) || ctx->queries.active)
        return NULL;
    return tri_pool_get(ctx);
}

void raster_triangle(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                     const struct vertex *v2, const struct vertex *provoking)
{
    struct tri_geometry g;
    g.v[0] = v0;
    g.v[1] = v1;
    g.v[2] = v2;
    /* Polygon offset on the draw path is per vertex, before setup (polygon_offset.c). */
    struct vertex offset_copy[3];
    /* Without polygon offset, whether the draw takes the pipeline path does not matter here. */
    const bool any_offset = ctx->ops.offset_fill || ctx->ops.offset_line || ctx->ops.offset_point;
    const bool pipeline = any_offset && fragops_needs_pipeline(ctx);
    if (pipeline && (ctx->ops.offset_fill) && !ctx->ops.raster_non_polygon) {
        offset_copy[0] = *v0;
        offset_copy[1] = *v1;
        offset_copy[2] = *v2;
        polygon_offset_vertices(ctx, GL_FILL, &offset_copy[0], &offset_copy[1], &offset_copy[2]);
        g.v[0] = &offset_copy[0];
        g.v[1] = &offset_copy[1];
        g.v[2] = &offset_copy[2];
    }
    for (int i = 0; i < 3; i++)
        g.win[i] = g.v[i]->win;
    int64_t area;
    if (!tri_snap(&g, &area) || area == 0)
        return;
    /* Positive area in the y-down framebuffer is counter-clockwise in GL window coordinates. */
    const bool front = is_front(ctx, area > 0);
    if (ctx->polygon.cull_enabled) {
        const GLenum cull = ctx->polygon.cull_face;
        if (cull == GL_FRONT_AND_BACK || (cull == GL_FRONT && front) || (cull == GL_BACK && !front))
            return;
    }
    /* Two-sided lighting: a back-facing triangle reads its colours from the back slots. */
    const bool flat = ctx->polygon.shade_model == GL_FLAT;
    const int color_offset = (ctx->draw.two_sided && !front) ? VARY_BCOLOR0 - VARY_COLOR0 : 0;
    for (int i = 0; i < 3; i++)
        g.col[i] = g.v[i]->vary + VARY_COLOR0 + color_offset;
    const float *provoking_color = provoking->vary + VARY_COLOR0 + color_offset;
    const bool constant_color = tri_varying_constant(ctx, flat, 0);
    const bool direct = fragment_direct_rgba8_ok(ctx);
    /* With several rasterizer threads a small direct-path triangle waits in the bin, to be set up and
     * drawn with the others by all the threads (triangle_bin.h). */
    if (direct && !any_offset && ctx->raster_threads > 1 &&
        tri_bin_add(ctx, &g, area, provoking_color, constant_color))
        return;
    framebuffer_sync_draws(&ctx->fb);   /* the binned triangles come first */
    if (!tri_finish(&g, area, ctx->polygon.provoking_vertex == GL_FIRST_VERTEX_CONVENTION, ctx->fb.width,
                    ctx->fb.height))
        return;
    const struct vertex *const *v = g.v;
    const struct plane_basis *basis = &g.basis;
    struct tri_shader ts;
    ts.offset = any_offset && !pipeline && !ctx->ops.raster_non_polygon &&
                polygon_offset_setup(ctx, v[0], v[1], v[2], &ts.off);

    ts.direct = direct;
    if (ts.direct) {
        tri_direct_setup(ctx, &ts, &g, provoking_color, constant_color);
    } else {
        plane_setup(&ts.z, basis, v[0]->win[2], v[1]->win[2], v[2]->win[2]);
        plane_setup(&ts.w, basis, v[0]->win[3], v[1]->win[3], v[2]->win[3]);
        ts.count = 0;
        for (int slot = 0; slot < VARY_COUNT; slot++)
            ts.index[slot] = -1;
        for (unsigned mask = ctx->draw.vary_mask & ~(VARYMASK_BCOLOR0 | VARYMASK_BCOLOR1); mask; mask &= mask - 1) {
            const int group = __builtin_ctz(mask);
            const bool is_color = group == 0 || group == 1;
            const int width = group == 4 ? 1 : 4;   /* the fog group has a single float */
            for (int c = 0; c < width; c++) {
                const int slot = group * 4 + c;
                const int src = is_color ? slot + color_offset : slot;
                const int k = ts.count++;
                ts.dst[k] = (unsigned char)slot;
                ts.index[slot] = (signed char)k;
                ts.constant[k] = tri_varying_constant(ctx, flat, group);
                if (ts.constant[k])
                    ts.value[k] = provoking->vary[src];
                else
                    tri_varying_plane(&ts.p[k], basis, v, src);
            }
        }
    }

    /* Deferred clears: the direct path stores the rows its runs are in (tri_direct_runs); the general
     * path's stages may read anywhere, so everything is stored here, before any worker starts. */
    if (!ts.direct)
        framebuffer_resolve(&ctx->fb);
    const struct tri_job job = { ctx, &ts, &g, front };
    struct raster_pool *pool = tri_pool(ctx, g.px1 - g.px0 + 1, g.py1 - g.py0 + 1);
    if (pool)
        raster_pool_run(pool, tri_job_worker, (void *)&job, ctx->span);
    else
        tri_job_shade(&job, ctx->span, g.py0, g.py1);
}

/* raster_triangle_cover's caller wants one call a row. */
struct cover_rows {
    void (*fn)(void *data, int y, int x0, int x1);
    void *data;
};

static void cover_runs(void *data, const struct span_run *runs, int n)
{
    const struct cover_rows *c = data;
    for (int r = 0; r < n; r++)
        c->fn(c->data, runs[r].y, runs[r].x0, runs[r].x0 + runs[r].n - 1);
}

bool raster_triangle_cover(int fb_width, int fb_height, const struct vertex *v0, const struct vertex *v1,
                           const struct vertex *v2, int nslots, const int *slots, struct plane *planes,
                           void (*run)(void *data, int y, int x0, int x1), void *data)
{
    struct tri_geometry g;
    g.v[0] = v0;
    g.v[1] = v1;
    g.v[2] = v2;
    for (int i = 0; i < 3; i++) {
        g.win[i] = g.v[i]->win;
        g.col[i] = g.v[i]->vary;   /* not read */
    }
    int64_t area;
    if (!tri_snap(&g, &area) || area == 0 || !tri_finish(&g, area, false, fb_width, fb_height))
        return false;
    const struct vertex *const *v = g.v;
    for (int k = 0; k < nslots; k++)
        plane_setup(&planes[k], &g.basis, v[0]->vary[slots[k]], v[1]->vary[slots[k]], v[2]->vary[slots[k]]);
    struct cover_rows rows = { run, data };
    tri_runs(&g, g.py0, g.py1, cover_runs, &rows);
    return true;
}
