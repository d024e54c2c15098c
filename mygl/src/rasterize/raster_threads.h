/*
 * raster_threads.h — the rasterizer's worker threads (MYGL_NUM_THREADS, default: the cores available).
 *
 * A context's pool runs one job on every worker at once and returns when all are done: the caller is
 * worker 0 and shades with the context's own span, workers 1..n-1 with spans of their own.  A job
 * splits the rows of one primitive between the workers (rasterize/triangle.c), so every pixel is
 * written by exactly one thread and the primitive is finished before the next one starts: the output
 * is bit-identical for any thread count.
 */
#ifndef MYGL_RASTER_THREADS_H
#define MYGL_RASTER_THREADS_H

struct span;
struct raster_pool;

/* One worker's share of a job: `worker` in 0..workers-1, `sp` its scratch span. */
typedef void (*raster_job_fn)(void *arg, int worker, int workers, struct span *sp);

/* The thread count for new contexts: MYGL_NUM_THREADS when it is a number from 1 to
 * MYGL_MAX_RASTER_THREADS, else the online cores (at most MYGL_MAX_RASTER_THREADS). */
int raster_threads_configured(void);

/* A pool of `threads` workers including the caller (threads >= 2), or NULL if threads cannot be
 * started (the caller then rasterizes alone). */
struct raster_pool *raster_pool_create(int threads);
void raster_pool_destroy(struct raster_pool *pool);

/* Run fn on every worker, the calling thread as worker 0 with `caller_span`; returns when all are done. */
void raster_pool_run(struct raster_pool *pool, raster_job_fn fn, void *arg, struct span *caller_span);

/* The same in two steps: start fn on workers 1..n-1 and return at once (the caller does worker 0's
 * share in between, if it has one), then wait until they are done.  No other job starts in between. */
void raster_pool_start(struct raster_pool *pool, raster_job_fn fn, void *arg);
void raster_pool_wait(struct raster_pool *pool);

/* Workers, the caller included (fewer than asked for when threads could not be started). */
int raster_pool_size(const struct raster_pool *pool);

#endif
