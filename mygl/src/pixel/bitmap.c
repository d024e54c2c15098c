/*
 * bitmap.c — glBitmap (llvmpipe-texture-facts §9): origin x = floor(raster x + 0.0001 - xorig), the
 * same for y; set bits become fragments with the raster colour (latched at glRasterPos/glWindowPos
 * time) and the raster z, through the whole fragment pipeline; then the raster position moves by
 * (xmove, ymove) in float.  Nothing happens while the raster position is invalid.
 *
 * st's bitmap cache (measured, docs/llvmpipe-measured.md): bitmaps of at most 512x32 are merged into a
 * 512x32 cache whose left edge is the first bitmap's x and which is centred vertically on it (the first
 * bitmap sits (32 - height) / 2 rows above the cache's bottom), while the raster colour is the same and
 * z within 1e-6 and the new bitmap fits inside; the cache is drawn once — each set pixel a single
 * fragment — when something else draws, clears, reads or flushes, when a bitmap does not fit, when
 * GL_SCISSOR_TEST changes or the scissor box changes while it is on.  A bitmap too big for the cache is
 * drawn at once, before the pending ones.  Other state changes do not flush it, and the cache is drawn with the
 * fragment state of the last glBitmap call that drew (llvmpipe validates state in glBitmap and draws
 * the cache before validating for the next draw).  So overlapping bitmaps of one colour blend once.
 */
#include "pixel/pixel_path.h"
#include "pixel/bitmap_unpack.h"
#include "context/context.h"
#include "rasterize/polygon_stipple.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BITMAP_CACHE_WIDTH 512
#define BITMAP_CACHE_HEIGHT 32

struct bitmap_cache {
    bool busy;
    int xpos, ypos;
    float zpos;
    float color[4];
    int xmin, ymin, xmax, ymax;     /* touched area, cache coordinates, inclusive */
    unsigned char bits[BITMAP_CACHE_HEIGHT][BITMAP_CACHE_WIDTH];
    /* the fragment state at the last glBitmap call that drew: the cache is drawn with it */
    struct fragops_state ops;
    struct fragment_state fragment;
    struct fog_state fog;
};

static _Thread_local struct bitmap_cache *cache_of_ctx;
static _Thread_local const struct gl_context *cache_owner;

static struct bitmap_cache *cache_get(const struct gl_context *ctx)
{
    if (cache_owner != ctx) {
        return NULL;
    }
    return cache_of_ctx;
}

void bitmap_cache_flush(struct gl_context *ctx)
{
    struct bitmap_cache *c = cache_get(ctx);
    if (!c || !c->busy)
        return;
    c->busy = false;
    /* draw with the cached colour and z, under the fragment state of the last glBitmap */
    struct fragops_state *now_ops = malloc(sizeof(*now_ops));
    if (!now_ops) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    *now_ops = ctx->ops;
    const struct fragment_state now_fragment = ctx->fragment;
    const struct fog_state now_fog = ctx->fog;
    ctx->ops = c->ops;
    ctx->ops.raster = now_ops->raster;
    ctx->fragment = c->fragment;
    ctx->fog = c->fog;
    memcpy(ctx->ops.raster.color, c->color, sizeof(c->color));
    ctx->ops.raster.win[2] = c->zpos;
    for (int j = c->ymin; j <= c->ymax; j++)
        pixel_emit_run(ctx, c->xpos + c->xmin, c->ypos + j, c->xmax - c->xmin + 1, NULL, NULL,
                       &c->bits[j][c->xmin]);
    ctx->ops = *now_ops;
    ctx->fragment = now_fragment;
    ctx->fog = now_fog;
    free(now_ops);
}

/* The state a later flush draws the cache with: taken at every glBitmap call that draws. */
static void cache_take_state(struct gl_context *ctx)
{
    struct bitmap_cache *c = cache_get(ctx);
    if (!c || !c->busy)
        return;
    c->ops = ctx->ops;
    c->fragment = ctx->fragment;
    c->fog = ctx->fog;
}

/* Merge a bitmap into the cache; false if it cannot be cached. */
static bool cache_bitmap(struct gl_context *ctx, int x, int y, int width, int height, const GLubyte *bitmap)
{
    if (width > BITMAP_CACHE_WIDTH || height > BITMAP_CACHE_HEIGHT)
        return false;
    if (cache_owner != ctx) {
        if (cache_owner == NULL || !cache_of_ctx || !cache_of_ctx->busy) {
            if (!cache_of_ctx)
                cache_of_ctx = calloc(1, sizeof(*cache_of_ctx));
            if (!cache_of_ctx)
                return false;
            cache_of_ctx->busy = false;
            cache_owner = ctx;
        } else {
            return false;
        }
    }
    struct bitmap_cache *c = cache_of_ctx;
    const struct raster_pos *rp = &ctx->ops.raster;
    if (c->busy) {
        const int px = x - c->xpos, py = y - c->ypos;
        if (px < 0 || px + width > BITMAP_CACHE_WIDTH || py < 0 || py + height > BITMAP_CACHE_HEIGHT ||
            memcmp(rp->color, c->color, sizeof(c->color)) != 0 || fabsf(rp->win[2] - c->zpos) > 1e-06f) {
            bitmap_cache_flush(ctx);
            return cache_bitmap(ctx, x, y, width, height, bitmap);
        }
    } else {
        /* the first bitmap is centred vertically in the cache */
        c->busy = true;
        c->xpos = x;
        c->ypos = y - (BITMAP_CACHE_HEIGHT - height) / 2;
        c->zpos = rp->win[2];
        memcpy(c->color, rp->color, sizeof(c->color));
        memset(c->bits, 0, sizeof(c->bits));
        c->xmin = BITMAP_CACHE_WIDTH;
        c->ymin = BITMAP_CACHE_HEIGHT;
        c->xmax = c->ymax = -1;
    }
    cache_take_state(ctx);
    const int px = x - c->xpos, py = y - c->ypos;
    for (int j = 0; j < height; j++)
        for (int i = 0; i < width; i++)
            if (bitmap_bit(&ctx->unpack, bitmap, width, i, j))
                c->bits[py + j][px + i] = 1;
    if (px < c->xmin) c->xmin = px;
    if (py < c->ymin) c->ymin = py;
    if (px + width - 1 > c->xmax) c->xmax = px + width - 1;
    if (py + height - 1 > c->ymax) c->ymax = py + height - 1;
    return true;
}

GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                               GLfloat ymove, const GLubyte *bitmap)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    struct raster_pos *rp = &ctx->ops.raster;
    if (!rp->valid)
        return;
    if (ctx->fb.color && bitmap && width > 0 && height > 0) {
        polygon_stipple_validate(ctx);
        const float epsilon = 0.0001f;
        const int x = (int)floorf(rp->win[0] + epsilon - xorig);
        const int y = (int)floorf(rp->win[1] + epsilon - yorig);
        /* llvmpipe validates the state here: the cached bitmaps, whenever drawn, get it */
        cache_take_state(ctx);
        if (cache_bitmap(ctx, x, y, width, height, bitmap)) {
            rp->win[0] += xmove;
            rp->win[1] += ymove;
            return;
        }
        /* too big for the cache: drawn at once, and the cache is not flushed first (measured) */
        unsigned char *keep = malloc((size_t)width);
        if (!keep) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        for (int j = 0; j < height; j++) {
            bool any = false;
            for (int i = 0; i < width; i++) {
                keep[i] = bitmap_bit(&ctx->unpack, bitmap, width, i, j) ? 1 : 0;
                any = any || keep[i];
            }
            if (any)
                pixel_emit_run(ctx, x, y + j, width, NULL, NULL, keep);
        }
        free(keep);
    }
    rp->win[0] += xmove;
    rp->win[1] += ymove;
}
