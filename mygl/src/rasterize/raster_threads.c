/*
 * raster_threads.c — the pool behind raster_threads.h: fork-join over a fixed set of threads.
 *
 * raster_pool_run publishes a job under the mutex and bumps `generation`; each worker runs the job
 * once per generation and counts itself in `finished`; the caller runs worker 0's share and then
 * waits until every worker has finished.  Workers spin briefly on the generation before sleeping
 * on the condition variable, so back-to-back jobs (the triangles of one draw) do not pay a wake-up
 * each.  Nothing here touches GL state: what a job reads and writes is the job's business.
 */
#include "rasterize/raster_threads.h"
#include "rasterize/span.h"
#include "config.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#define CPU_RELAX() _mm_pause()
#else
#define CPU_RELAX() ((void)0)
#endif

enum { SPIN_ITERATIONS = 1000 };

struct raster_worker {
    struct raster_pool *pool;
    int index;
    pthread_t thread;
    struct span *span;
};

struct raster_pool {
    int size;                       /* workers, the caller included */
    pthread_mutex_t lock;
    pthread_cond_t wake, done;
    atomic_uint generation;         /* bumped once per job */
    atomic_int finished;            /* workers 1..size-1 done with the current job */
    bool quit;
    raster_job_fn fn;
    void *arg;
    struct raster_worker *workers;  /* [1..size-1] are threads; [0] is unused */
};

int raster_threads_configured(void)
{
    const char *env = getenv("MYGL_NUM_THREADS");
    if (env && *env) {
        char *end;
        long n = strtol(env, &end, 10);
        if (*end == '\0' && n >= 1)
            return n > MYGL_MAX_RASTER_THREADS ? MYGL_MAX_RASTER_THREADS : (int)n;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
#ifdef CPU_COUNT
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) < cores)
        cores = CPU_COUNT(&set);
#endif
    if (cores < 1)
        cores = 1;
    return cores > MYGL_MAX_RASTER_THREADS ? MYGL_MAX_RASTER_THREADS : (int)cores;
}

static void *worker_main(void *p)
{
    struct raster_worker *w = p;
    struct raster_pool *pool = w->pool;
    unsigned seen = 0;
    for (;;) {
        unsigned gen = atomic_load_explicit(&pool->generation, memory_order_acquire);
        for (int i = 0; gen == seen && i < SPIN_ITERATIONS; i++) {
            CPU_RELAX();
            gen = atomic_load_explicit(&pool->generation, memory_order_acquire);
        }
        if (gen == seen) {
            pthread_mutex_lock(&pool->lock);
            while ((gen = atomic_load_explicit(&pool->generation, memory_order_acquire)) == seen && !pool->quit)
                pthread_cond_wait(&pool->wake, &pool->lock);
            pthread_mutex_unlock(&pool->lock);
        }
        if (gen == seen)   /* woken to quit with no job pending */
            return NULL;
        seen = gen;
        pthread_mutex_lock(&pool->lock);
        const bool quit = pool->quit;
        raster_job_fn fn = pool->fn;
        void *arg = pool->arg;
        pthread_mutex_unlock(&pool->lock);
        if (quit)
            return NULL;
        fn(arg, w->index, pool->size, w->span);
        if (atomic_fetch_add_explicit(&pool->finished, 1, memory_order_acq_rel) + 1 == pool->size - 1) {
            pthread_mutex_lock(&pool->lock);
            pthread_cond_signal(&pool->done);
            pthread_mutex_unlock(&pool->lock);
        }
    }
}

struct raster_pool *raster_pool_create(int threads)
{
    if (threads < 2)
        return NULL;
    struct raster_pool *pool = calloc(1, sizeof(*pool));
    if (!pool)
        return NULL;
    pool->workers = calloc((size_t)threads, sizeof(*pool->workers));
    if (!pool->workers) {
        free(pool);
        return NULL;
    }
    pthread_mutex_init(&pool->lock, NULL);
    pthread_cond_init(&pool->wake, NULL);
    pthread_cond_init(&pool->done, NULL);
    atomic_init(&pool->generation, 0u);
    atomic_init(&pool->finished, 0);
    pool->size = 1;
    for (int i = 1; i < threads; i++) {
        struct raster_worker *w = &pool->workers[i];
        w->pool = pool;
        w->index = i;
        w->span = calloc(1, sizeof(*w->span));
        if (!w->span || pthread_create(&w->thread, NULL, worker_main, w) != 0) {
            free(w->span);
            w->span = NULL;
            break;
        }
        pool->size = i + 1;
    }
    if (pool->size < 2) {
        raster_pool_destroy(pool);
        return NULL;
    }
    return pool;
}

void raster_pool_destroy(struct raster_pool *pool)
{
    if (!pool)
        return;
    pthread_mutex_lock(&pool->lock);
    pool->quit = true;
    pthread_cond_broadcast(&pool->wake);
    pthread_mutex_unlock(&pool->lock);
    for (int i = 1; i < pool->size; i++) {
        pthread_join(pool->workers[i].thread, NULL);
        free(pool->workers[i].span);
    }
    pthread_cond_destroy(&pool->done);
    pthread_cond_destroy(&pool->wake);
    pthread_mutex_destroy(&pool->lock);
    free(pool->workers);
    free(pool);
}

void raster_pool_start(struct raster_pool *pool, raster_job_fn fn, void *arg)
{
    pthread_mutex_lock(&pool->lock);
    pool->fn = fn;
    pool->arg = arg;
    atomic_store_explicit(&pool->finished, 0, memory_order_relaxed);
    atomic_fetch_add_explicit(&pool->generation, 1u, memory_order_release);
    pthread_cond_broadcast(&pool->wake);
    pthread_mutex_unlock(&pool->lock);
}

void raster_pool_wait(struct raster_pool *pool)
{
    const int others = pool->size - 1;
    for (int i = 0; i < SPIN_ITERATIONS; i++) {
        if (atomic_load_explicit(&pool->finished, memory_order_acquire) == others)
            return;
        CPU_RELAX();
    }
    pthread_mutex_lock(&pool->lock);
    while (atomic_load_explicit(&pool->finished, memory_order_acquire) != others)
        pthread_cond_wait(&pool->done, &pool->lock);
    pthread_mutex_unlock(&pool->lock);
}

void raster_pool_run(struct raster_pool *pool, raster_job_fn fn, void *arg, struct span *caller_span)
{
    raster_pool_start(pool, fn, arg);
    fn(arg, 0, pool->size, caller_span);
    raster_pool_wait(pool);
}

int raster_pool_size(const struct raster_pool *pool)
{
    return pool->size;
}
