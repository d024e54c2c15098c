/*
 * triangle_bin.c — small triangles drawn together by the rasterizer threads (triangle_bin.h).
 *
 * With more than one rasterizer thread, a direct-path triangle that is not split on its own
 * (tri_splits) is only snapped and culled here: its positions and colours go to the context's bin, and
 * the rest of its setup and its drawing are done by the pool's threads.
 *
 * The bin keeps, for each band of rows (FB_BAND_ROWS), the list of its triangles that touch the band,
 * in submission order.  Drawing takes two steps:
 *   1. setup (tri_bin_prepare: edges, box, planes), triangle by triangle in any order.  Once the bin
 *      holds TRI_BIN_STREAM_MIN triangles the workers start on it (tri_bin_job), taking chunks of the
 *      triangles published so far while this thread goes on transforming, lighting and binning;
 *   2. when anything needs the buffers (framebuffer_sync_draws: framebuffer_resolve, glClear, present,
 *      framebuffer_free) or the bin is full, this thread joins them: the setups left are shared out,
 *      then each thread draws bands, each band's list and only the rows of that band: first the bands
 *      that are its own by default (band k is thread k % threads': a band's lines then stay in one
 *      thread's cache from frame to frame), then any band no thread has taken yet.  The thread that
 *      draws a band also does what the flush asked for it (present.c copies it to the user's buffer).
 * Each row thus sees the writes of drawing the triangles one by one, in their order, whatever the
 * thread count and whichever thread takes the band.  Taking work as it comes keeps every thread busy
 * even when one of them runs slowly (a busy host).  A bin that never reached TRI_BIN_STREAM_MIN is
 * drawn here alone: waking the workers costs tens of microseconds.
 */
#include "rasterize/triangle_bin.h"
#include "config.h"
#include "context/context.h"
#include "framebuffer/framebuffer.h"
#include "rasterize/raster_threads.h"
#include "rasterize/triangle_setup.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#define CPU_RELAX() _mm_pause()
#else
#define CPU_RELAX() ((void)0)
#endif

enum {
    TRI_BIN_CAPACITY = 16384,
    TRI_BIN_ENTRIES = 4 * TRI_BIN_CAPACITY,                         /* (triangle, band) pairs */
    TRI_BIN_RUNS = 8 * TRI_BIN_CAPACITY,                            /* covered runs kept by setup */
    TRI_BIN_MAX_BANDS = (MYGL_MAX_VIEWPORT_DIM + FB_BAND_ROWS - 1) / FB_BAND_ROWS,
    TRI_BIN_STREAM_MIN = 256,
    TRI_BIN_PUBLISH = 32,        /* triangles between two publications to the workers */
    TRI_BIN_CHUNK = 32,          /* triangles a thread sets up at a time */
    TRI_BIN_SPIN = 4000,         /* polls before a waiting worker sleeps */
};
#define TRI_BIN_NONE UINT32_MAX

/* What this thread keeps of a triangle. */
struct tri_binned {
    int32_t X[3], Y[3];          /* snapped positions, submission order (|X|, |Y| < 2^30: snap) */
    float win[3][4];
    float col[3][4];             /* primary colours; only col[0], the provoking vertex's, when constant */
    bool negative;               /* the area's sign (tri_finish swaps two vertices) */
    bool first_provoking, constant;
    bool depth, z16, zwrite;
    unsigned char func;
};

/* Its setup. */
struct tri_prepared {
    struct edge e[3];
    int32_t px0, px1, py0, py1;
    bool visible;                /* false: no pixel of the buffer (tri_finish) */
    uint32_t run0, nruns;        /* its covered runs, bin->runs[run0 ...], ascending y (TRI_BIN_NONE:
                                  * none kept, found when drawing) */
    struct span_direct dk;
};

struct tri_bin_entry {
    uint32_t tri;                /* index in t */
    uint32_t next;               /* the band's next entry, TRI_BIN_NONE at its end */
};

struct tri_bin {
    struct gl_context *ctx;
    int count, entries;
    int bands;                   /* head[0..bands - 1] may be in use */
    bool streaming;              /* the workers are running tri_bin_job */
    const struct fb_band_job *then;   /* what a thread does for a band once it has drawn it */
    uint32_t head[TRI_BIN_MAX_BANDS], tail[TRI_BIN_MAX_BANDS];   /* each band's first and last entry */
    struct tri_bin_entry entry[TRI_BIN_ENTRIES];
    /* shared with the workers, each on a line of its own */
    _Alignas(64) atomic_int published;   /* triangles the workers may set up */
    _Alignas(64) atomic_bool closed;     /* published is final: set up what is left, then draw */
    _Alignas(64) atomic_int claimed;     /* triangles taken for setup */
    _Alignas(64) atomic_int prepared;    /* triangles set up */
    _Alignas(64) atomic_int runs_used;   /* of runs */
    _Alignas(64) atomic_bool taken[TRI_BIN_MAX_BANDS];   /* bands a thread has started drawing */
    _Alignas(64) atomic_int asleep;      /* workers waiting on `more` */
    pthread_mutex_t lock;
    pthread_cond_t more;
    _Alignas(64) struct tri_binned t[TRI_BIN_CAPACITY];
    struct tri_prepared p[TRI_BIN_CAPACITY];
    struct span_run runs[TRI_BIN_RUNS];
};

/* The setup of a binned triangle: what raster_triangle does for one on the direct path. */
static void tri_bin_prepare(const struct framebuffer *fb, const struct tri_binned *q, struct tri_prepared *p)
{
    struct tri_geometry g;
    for (int i = 0; i < 3; i++) {
        g.v[i] = NULL;
        g.X[i] = q->X[i];
        g.Y[i] = q->Y[i];
        g.win[i] = q->win[i];
        g.col[i] = q->constant ? q->col[0] : q->col[i];
    }
    p->visible = tri_finish(&g, q->negative ? -1 : 1, q->first_provoking, fb->width, fb->height);
    if (!p->visible)
        return;
    memcpy(p->e, g.e, sizeof(p->e));
    p->px0 = (int32_t)g.px0;
    p->px1 = (int32_t)g.px1;
    p->py0 = (int32_t)g.py0;
    p->py1 = (int32_t)g.py1;
    struct span_direct *dk = &p->dk;
    tri_direct_planes(dk, &g, q->constant, q->col[0]);
    dk->offset = false;   /* polygon offset is never binned */
    dk->off = 0.0f;
    dk->depth = q->depth;
    dk->z16 = q->z16;
    dk->zwrite = q->zwrite;
    dk->func = q->func;
}

/* Rows y0..y1 of a set-up triangle. */
static void tri_prepared_rows(struct framebuffer *fb, const struct tri_prepared *p, int64_t y0, int64_t y1)
{
    if (!p->visible)
        return;
    y0 = max64(y0, p->py0);
    y1 = min64(y1, p->py1);
    if (y0 > y1)
        return;
    struct tri_direct d = { fb, &p->dk, (int64_t)p->px1 - p->px0 + 1 };
    tri_edge_runs(p->e, p->px0, p->px1, y0, y1, tri_direct_runs, &d);
}

/* The covered runs of set-up triangles first..last - 1, kept in bin->runs when there is room. */
static void tri_bin_keep_runs(struct tri_bin *bin, int first, int last)
{
    int64_t need = 0;
    for (int i = first; i < last; i++)
        if (bin->p[i].visible)
            need += (int64_t)bin->p[i].py1 - bin->p[i].py0 + 1;
    const int r0 = atomic_fetch_add_explicit(&bin->runs_used, (int)need, memory_order_relaxed);
    const bool room = r0 + need <= TRI_BIN_RUNS;
    uint32_t at = (uint32_t)r0;
    for (int i = first; i < last; i++) {
        struct tri_prepared *p = &bin->p[i];
        p->run0 = TRI_BIN_NONE;
        if (!p->visible || !room)
            continue;
        p->run0 = at;
        int n = 0;
        for (int64_t b = p->py0; b <= p->py1; b += TRI_RUN_BATCH)
            n += stepped_runs(p->e, p->px0, p->px1, b, min64(p->py1, b + TRI_RUN_BATCH - 1), bin->runs + at + n);
        p->nruns = (uint32_t)n;
        at += (uint32_t)(p->py1 - p->py0 + 1);
    }
}

/* Rows y0..y1 of set-up triangle p, from its kept runs if it has them. */
static void tri_bin_rows(struct tri_bin *bin, struct framebuffer *fb, const struct tri_prepared *p, int64_t y0, int64_t y1)
{
    if (!p->visible)
        return;
    if (p->run0 == TRI_BIN_NONE) {
        tri_prepared_rows(fb, p, y0, y1);
        return;
    }
    const struct span_run *r = bin->runs + p->run0;
    const int n = (int)p->nruns;
    int i = 0;
    while (i < n && r[i].y < y0)
        i++;
    int j = i;
    while (j < n && r[j].y <= y1)
        j++;
    if (j > i) {
        struct tri_direct d = { fb, &p->dk, (int64_t)p->px1 - p->px0 + 1 };
        tri_direct_runs(&d, r + i, j - i);
    }
}

/* Set up triangles in chunks while there are published ones left; false when there were none. */
static bool tri_bin_prepare_some(struct tri_bin *bin, const struct framebuffer *fb)
{
    bool any = false;
    for (;;) {
        const int n = atomic_load_explicit(&bin->published, memory_order_acquire);
        int c = atomic_load_explicit(&bin->claimed, memory_order_relaxed);
        if (c >= n)
            return any;
        const int e = c + TRI_BIN_CHUNK < n ? c + TRI_BIN_CHUNK : n;
        if (!atomic_compare_exchange_weak_explicit(&bin->claimed, &c, e, memory_order_relaxed, memory_order_relaxed))
            continue;
        for (int i = c; i < e; i++)
            tri_bin_prepare(fb, &bin->t[i], &bin->p[i]);
        tri_bin_keep_runs(bin, c, e);
        atomic_fetch_add_explicit(&bin->prepared, e - c, memory_order_release);
        any = true;
    }
}

/* Draw band `band` unless a thread has taken it, then do `then` for it; whether this thread drew it. */
static bool tri_bin_band(struct tri_bin *bin, struct framebuffer *fb, int band)
{
    if (atomic_load_explicit(&bin->taken[band], memory_order_relaxed) ||
        atomic_exchange_explicit(&bin->taken[band], true, memory_order_relaxed))
        return false;
    const int64_t y0 = (int64_t)band * FB_BAND_ROWS, y1 = y0 + FB_BAND_ROWS - 1;
    for (uint32_t e = bin->head[band]; e != TRI_BIN_NONE; e = bin->entry[e].next)
        tri_bin_rows(bin, fb, &bin->p[bin->entry[e].tri], y0, y1);
    if (bin->then)
        bin->then->band(bin->then->arg, band);
    return true;
}

/* Every thread's part, this one's from tri_bin_flush: setups until the bin is closed and all are done,
 * then bands until there are none left. */
static void tri_bin_job(void *arg, int worker, int workers, struct span *sp)
{
    (void)sp;
    struct tri_bin *bin = arg;
    struct framebuffer *fb = &bin->ctx->fb;
    for (;;) {
        const bool closed = atomic_load_explicit(&bin->closed, memory_order_acquire);
        if (tri_bin_prepare_some(bin, fb) || !closed) {
            if (closed || worker == 0)
                continue;
            /* wait for more: spin, then sleep (announced before the last look, as tri_bin_publish
             * publishes before it looks) */
            const int seen = atomic_load_explicit(&bin->published, memory_order_acquire);
            int spins = 0;
            while (atomic_load_explicit(&bin->published, memory_order_acquire) == seen &&
                   !atomic_load_explicit(&bin->closed, memory_order_acquire) && ++spins < TRI_BIN_SPIN)
                CPU_RELAX();
            if (spins == TRI_BIN_SPIN) {
                pthread_mutex_lock(&bin->lock);
                atomic_fetch_add(&bin->asleep, 1);
                while (atomic_load(&bin->published) == seen && !atomic_load(&bin->closed))
                    pthread_cond_wait(&bin->more, &bin->lock);
                atomic_fetch_sub(&bin->asleep, 1);
                pthread_mutex_unlock(&bin->lock);
            }
            continue;
        }
        break;
    }
    /* every setup done (the others finish theirs) */
    const int count = atomic_load_explicit(&bin->published, memory_order_acquire);
    while (atomic_load_explicit(&bin->prepared, memory_order_acquire) != count)
        CPU_RELAX();
    /* its own bands first (band k is thread k % workers' by default: a band's lines then stay in one
     * thread's cache from frame to frame), then, from the bottom up, any band no thread has taken */
    const int bands = (fb->height + FB_BAND_ROWS - 1) / FB_BAND_ROWS;
    bool any = false;
    for (int band = worker; band < bands; band += workers)
        any |= tri_bin_band(bin, fb, band);
    for (int band = bands - 1; band >= 0; band--)
        any |= tri_bin_band(bin, fb, band);
    if (any && bin->then && bin->then->done)
        bin->then->done(bin->then->arg);
}

/* Make the triangles so far visible to the workers (and close the bin when `close`), waking any that
 * sleep.  The lists and `then` are read only after the close. */
static void tri_bin_publish(struct tri_bin *bin, bool close)
{
    atomic_store(&bin->published, bin->count);
    if (close)
        atomic_store(&bin->closed, true);
    if (atomic_load(&bin->asleep)) {
        pthread_mutex_lock(&bin->lock);
        pthread_cond_broadcast(&bin->more);
        pthread_mutex_unlock(&bin->lock);
    }
}

static void tri_bin_empty(struct tri_bin *bin)
{
    for (int k = 0; k < bin->bands; k++)
        bin->head[k] = TRI_BIN_NONE;
    if (bin->streaming)   /* the threads took every band of the buffer (tri_bin_job) */
        for (int k = 0; k * FB_BAND_ROWS < bin->ctx->fb.height; k++)
            atomic_store_explicit(&bin->taken[k], false, memory_order_relaxed);
    bin->count = 0;
    bin->entries = 0;
    bin->bands = 0;
    bin->streaming = false;
    bin->then = NULL;
    atomic_store_explicit(&bin->published, 0, memory_order_relaxed);
    atomic_store_explicit(&bin->closed, false, memory_order_relaxed);
    atomic_store_explicit(&bin->claimed, 0, memory_order_relaxed);
    atomic_store_explicit(&bin->prepared, 0, memory_order_relaxed);
    atomic_store_explicit(&bin->runs_used, 0, memory_order_relaxed);
}

/* framebuffer_sync_draws' flush_draws: draw the bin and empty it.  When the pool drew it, `then` (if
 * any) was done for every band and this returns true. */
static bool tri_bin_flush(void *owner, const struct fb_band_job *then)
{
    struct tri_bin *bin = owner;
    struct gl_context *ctx = bin->ctx;
    ctx->fb.draws_pending = false;
    const bool banded = bin->streaming;
    if (banded) {
        bin->then = then;
        tri_bin_publish(bin, true);
        tri_bin_job(bin, 0, raster_pool_size(ctx->raster_pool), ctx->span);
        raster_pool_wait(ctx->raster_pool);
    } else {
        for (int i = 0; i < bin->count; i++) {
            struct tri_prepared p;
            tri_bin_prepare(&ctx->fb, &bin->t[i], &p);
            tri_prepared_rows(&ctx->fb, &p, 0, ctx->fb.height - 1);
        }
    }
    tri_bin_empty(bin);
    return banded && then;
}

static struct tri_bin *tri_bin_get(struct gl_context *ctx)
{
    if (!ctx->tri_bin) {
        struct tri_bin *bin = aligned_alloc(64, (sizeof(*bin) + 63) & ~(size_t)63);
        if (!bin)
            return NULL;
        bin->ctx = ctx;
        bin->bands = TRI_BIN_MAX_BANDS;
        bin->streaming = false;
        atomic_init(&bin->published, 0);
        atomic_init(&bin->closed, false);
        atomic_init(&bin->claimed, 0);
        atomic_init(&bin->prepared, 0);
        atomic_init(&bin->runs_used, 0);
        for (int k = 0; k < TRI_BIN_MAX_BANDS; k++)
            atomic_init(&bin->taken[k], false);
        atomic_init(&bin->asleep, 0);
        pthread_mutex_init(&bin->lock, NULL);
        pthread_cond_init(&bin->more, NULL);
        tri_bin_empty(bin);
        ctx->tri_bin = bin;
    }
    return ctx->tri_bin;
}

void raster_triangle_bin_free(struct gl_context *ctx)
{
    struct tri_bin *bin = ctx->tri_bin;
    if (!bin)
        return;
    pthread_cond_destroy(&bin->more);
    pthread_mutex_destroy(&bin->lock);
    free(bin);
    ctx->tri_bin = NULL;
}

/* Keep a snapped, culled direct-path triangle (g: positions, colours; area its signed area) in the bin;
 * false to draw it now (it is split on its own, or there is no memory for the bin). */
bool tri_bin_add(struct gl_context *ctx, const struct tri_geometry *g, int64_t area, const float *provoking_color,
                 bool constant)
{
    struct framebuffer *fb = &ctx->fb;
    /* the box tri_finish gives: empty, nothing to draw */
    const int64_t *X = g->X, *Y = g->Y;
    int64_t px0, px1, py0, py1;
    if (!tri_pixel_box(X, Y, fb->width, fb->height, &px0, &px1, &py0, &py1))
        return true;
    if (tri_splits(px1 - px0 + 1, py1 - py0 + 1) || fb->height > MYGL_MAX_VIEWPORT_DIM)
        return false;
    struct tri_bin *bin = tri_bin_get(ctx);
    if (!bin)
        return false;
    const int b0 = (int)(py0 / FB_BAND_ROWS), b1 = (int)(py1 / FB_BAND_ROWS);
    if (bin->count == TRI_BIN_CAPACITY || bin->entries + (b1 - b0 + 1) > TRI_BIN_ENTRIES)
        framebuffer_sync_draws(fb);
    const uint32_t index = (uint32_t)bin->count++;
    struct tri_binned *q = &bin->t[index];
    for (int i = 0; i < 3; i++) {
        q->X[i] = (int32_t)X[i];
        q->Y[i] = (int32_t)Y[i];
        memcpy(q->win[i], g->win[i], sizeof(q->win[i]));
    }
    if (constant)
        memcpy(q->col[0], provoking_color, sizeof(q->col[0]));
    else
        for (int i = 0; i < 3; i++)
            memcpy(q->col[i], g->col[i], sizeof(q->col[i]));
    q->negative = area < 0;
    q->first_provoking = ctx->polygon.provoking_vertex == GL_FIRST_VERTEX_CONVENTION;
    q->constant = constant;
    struct span_direct state;
    tri_direct_depth(&state, ctx);
    q->depth = state.depth;
    q->z16 = state.z16;
    q->zwrite = state.zwrite;
    q->func = (unsigned char)state.func;
    if (b1 >= bin->bands)
        bin->bands = b1 + 1;
    for (int k = b0; k <= b1; k++) {
        const uint32_t e = (uint32_t)bin->entries++;
        bin->entry[e].tri = index;
        bin->entry[e].next = TRI_BIN_NONE;
        if (bin->head[k] == TRI_BIN_NONE)
            bin->head[k] = e;
        else
            bin->entry[bin->tail[k]].next = e;
        bin->tail[k] = e;
    }
    if (!fb->draws_pending) {
        fb->draws_pending = true;
        fb->flush_draws = tri_bin_flush;
        fb->draws_owner = bin;
    }
    if (bin->streaming) {
        if (bin->count % TRI_BIN_PUBLISH == 0)
            tri_bin_publish(bin, false);
    } else if (bin->count == TRI_BIN_STREAM_MIN) {
        struct raster_pool *pool = tri_pool_get(ctx);
        if (pool) {
            bin->streaming = true;
            tri_bin_publish(bin, false);
            raster_pool_start(pool, tri_bin_job, bin);
        }
    }
    return true;
}
