/*
 * triangle_setup.h — the parts of triangle setup (triangle.c) that the binned path (triangle_bin.c)
 * shares: fixed-point edges, the bounding box, the attribute planes, the covered runs of rows and the
 * direct kernel's set-up.  Internal to rasterize/.
 */
#ifndef MYGL_TRIANGLE_SETUP_H
#define MYGL_TRIANGLE_SETUP_H

#include "rasterize/span_kernels.h"
#include "rasterize/triangle.h"
#include "context/context.h"

#include <stdbool.h>
#include <stdint.h>

struct framebuffer;
struct vertex;
struct raster_pool;

struct edge {
    int64_t c, dcdx, dcdy;   /* dcdx and dcdy already scaled by 256 */
};

static inline int64_t floor_div(int64_t a, int64_t b)   /* b > 0 */
{
    int64_t q = a / b;
    if ((a % b != 0) && (a < 0))
        q--;
    return q;
}

static inline int64_t max64(int64_t a, int64_t b) { return a > b ? a : b; }
static inline int64_t min64(int64_t a, int64_t b) { return a < b ? a : b; }

/* Runs are produced in batches of at most TRI_RUN_BATCH rows. */
enum { TRI_RUN_BATCH = 64 };

/* The shared part of every attribute plane of one triangle (lp_state_setup.c's arithmetic). */
struct plane_basis {
    float x0, y0;
    float dx01o, dy01o, dx20o, dy20o;
};

static inline void plane_setup(struct plane *p, const struct plane_basis *b, float a0, float a1, float a2)
{
    const float da01 = a0 - a1;
    const float da20 = a2 - a0;
    p->dadx = da01 * b->dy20o - da20 * b->dy01o;
    p->dady = da20 * b->dx01o - da01 * b->dx20o;
    p->a0 = a0 - (p->dadx * (b->x0 - 0.5f) + p->dady * (b->y0 - 0.5f));
}

static inline struct span_plane span_plane_of(const struct plane *p)
{
    const struct span_plane sp = { p->a0, p->dadx, p->dady };
    return sp;
}

/* The state-free part of a triangle's setup: snapped positions, edges, bounding box and the plane
 * basis, in the vertex order setup uses after making the area positive. */
struct tri_geometry {
    const struct vertex *v[3];     /* NULL for a binned triangle (tri_bin_draw) */
    const float *win[3];           /* the vertices' window positions (x, y, z, 1/w) */
    const float *col[3];           /* the direct path's primary colours (rgba) */
    int64_t X[3], Y[3];
    struct edge e[3];
    int64_t px0, px1, py0, py1;
    struct plane_basis basis;
};

/* The covered runs of rows y0..y1 (at most TRI_RUN_BATCH of them) inside the box px0..px1, into out;
 * returns how many (rows with no covered pixel are left out). */
int stepped_runs(const struct edge e[3], int64_t px0, int64_t px1, int64_t y0, int64_t y1, struct span_run *out);

/* The covered runs of rows y0..y1, in batches of at most TRI_RUN_BATCH rows, to fn(data, runs, n). */
static inline __attribute__((always_inline)) void tri_edge_runs(const struct edge edges[3], int64_t px0, int64_t px1,
                                                                int64_t y0, int64_t y1,
                                 void (*fn)(void *data, const struct span_run *runs, int n), void *data)
{
    struct span_run runs[TRI_RUN_BATCH];
    for (int64_t b = y0; b <= y1; b += TRI_RUN_BATCH) {
        const int64_t e = min64(y1, b + TRI_RUN_BATCH - 1);
        const int n = stepped_runs(edges, px0, px1, b, e, runs);
        if (n)
            fn(data, runs, n);
    }
}

/* The pixel box of snapped positions X, Y (1/256 pixel), clipped to a buffer of fb_width x fb_height;
 * false when it is empty. */
static inline bool tri_pixel_box(const int64_t X[3], const int64_t Y[3], int fb_width, int fb_height, int64_t *px0,
                                 int64_t *px1, int64_t *py0, int64_t *py1)
{
    const int64_t xmin = min64(X[0], min64(X[1], X[2])), xmax = max64(X[0], max64(X[1], X[2]));
    const int64_t ymin = min64(Y[0], min64(Y[1], Y[2])), ymax = max64(Y[0], max64(Y[1], Y[2]));
    *px0 = max64(0, floor_div(xmin, 256));
    *px1 = min64(fb_width - 1, floor_div(xmax + 255, 256));
    *py0 = max64(0, floor_div(ymin, 256));
    *py1 = min64(fb_height - 1, floor_div(ymax + 255, 256));
    return *px0 <= *px1 && *py0 <= *py1;
}

/* Make the area positive (swapping two vertices as llvmpipe does), then the edges, the box clipped to
 * the buffer and the plane basis; false if no pixel of the buffer can be covered. */
bool tri_finish(struct tri_geometry *g, int64_t area, bool first_provoking, int fb_width, int fb_height);

/* The direct kernel's planes: z and 1/w from g's window positions, and the four primary colour channels
 * from g->col premultiplied by 1/w (the arithmetic of tri_varying_plane), or the constant colour `value`:
 * the values the general setup gives those slots. */
static inline void tri_direct_planes(struct span_direct *d, const struct tri_geometry *g, bool constant,
                                     const float *value)
{
    struct plane z, w;
    plane_setup(&z, &g->basis, g->win[0][2], g->win[1][2], g->win[2][2]);
    plane_setup(&w, &g->basis, g->win[0][3], g->win[1][3], g->win[2][3]);
    d->z = span_plane_of(&z);
    d->w = span_plane_of(&w);
    for (int c = 0; c < 4; c++) {
        d->constant[c] = constant;
        if (constant) {
            const struct span_plane fixed = { value[c], 0.0f, 0.0f };   /* not read: keeps d defined */
            d->value[c] = value[c];
            d->c[c] = fixed;
        } else {
            struct plane p;
            plane_setup(&p, &g->basis, g->col[0][c] * g->win[0][3], g->col[1][c] * g->win[1][3],
                        g->col[2][c] * g->win[2][3]);
            d->value[c] = 0.0f;
            d->c[c] = span_plane_of(&p);
        }
    }
}

/* The direct kernel's depth state. */
static inline void tri_direct_depth(struct span_direct *d, const struct gl_context *ctx)
{
    d->depth = ctx->fragment.depth_test && ctx->fb.depth;
    d->z16 = ctx->fb.depth_bits == 16;
    d->zwrite = ctx->fragment.depth_mask;
    d->func = ctx->fragment.depth_func - GL_NEVER;
}

struct tri_direct {
    struct framebuffer *fb;
    const struct span_direct *dk;
    int64_t box_width;
};

/* tri_edge_runs' fn for the direct path: data is a struct tri_direct. */
void tri_direct_runs(void *data, const struct span_run *runs, int n);

/* Whether a triangle's box is worth a fork-join of its own (the pool splits its rows). */
bool tri_splits(int64_t width, int64_t height);
/* The context's rasterizer pool, started on first use (NULL if it cannot be). */
struct raster_pool *tri_pool_get(struct gl_context *ctx);

#endif
