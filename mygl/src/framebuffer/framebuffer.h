/*
 * framebuffer.h — the buffers mygl renders into.  Like llvmpipe, mygl never renders into the user's
 * buffer: it keeps its own, stored top row first (llvmpipe's y-down space), and copies to the user's
 * memory on glFlush/glFinish (llvmpipe-facts §7).
 *
 *   color   RGBA8, 4 bytes per pixel, row 0 = top
 *   wide    for OSMesa's GL_UNSIGNED_SHORT, GL_FLOAT and 565 buffers (color_type != FB_COLOR_UNORM8),
 *           the buffer llvmpipe renders into: R16G16B16A16_UNORM (4 uint16), R32G32B32A32_FLOAT
 *           (4 floats) or B5G6R5_UNORM (one uint16: B in the low 5 bits), row 0 = top.  `color` then
 *           holds its 8-bit view (each write converts, color_formats.h) for the paths that read bytes.
 *   depth   one uint32 per pixel: Z24 in the low 24 bits, or Z16 in the low 16 bits
 *   stencil one byte per pixel
 *
 * Deferred clears (deferred_clear.h): a whole-buffer glClear of the RGBA8 colour or of depth may only
 * record its value; each row owing it is stored when something first touches the row, and present
 * writes a row still owing the colour clear without reading it.
 */
#ifndef MYGL_FRAMEBUFFER_H
#define MYGL_FRAMEBUFFER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum fb_color_type {
    FB_COLOR_UNORM8 = 0,   /* GL_UNSIGNED_BYTE buffers: only `color` */
    FB_COLOR_UNORM16,      /* GL_UNSIGNED_SHORT */
    FB_COLOR_FLOAT32,      /* GL_FLOAT */
    FB_COLOR_B5G6R5,       /* OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5 */
};

/* Work on the rows of one band (FB_BAND_ROWS), done by the thread that has just drawn the band; each
 * thread that did any then calls done (if not NULL) once. */
struct fb_band_job {
    void (*band)(void *arg, int band);
    void (*done)(void *arg);
    void *arg;
};

struct framebuffer {
    int width, height;
    uint8_t *color;
    enum fb_color_type color_type;
    void *wide;            /* NULL for FB_COLOR_UNORM8 */
    bool no_alpha;         /* OSMESA_RGB with a wide type: three channels, alpha reads 1 */
    uint32_t *depth;       /* NULL when depth_bits == 0 */
    uint8_t *stencil;      /* NULL when stencil_bits == 0 */
    int16_t *accum;        /* RGBA_SNORM16 accumulation buffer (4 per pixel), NULL without one */
    int depth_bits;        /* 0, 16 or 24 */
    int stencil_bits;      /* 0 or 8 */
    /* deferred clears (deferred_clear.c): per row the FB_PENDING_* bits of the clears it still owes;
     * pending_any is false when no row owes one */
    uint8_t *row_owes;
    bool pending_any;
    uint32_t pending_color;   /* the RGBA8 pixel the colour clear stores */
    uint32_t pending_depth;   /* the depth value the depth clear stores */
    /* binned draws (rasterize/triangle_bin.c): triangles kept to be drawn together, their rows split over the
     * rasterizer threads; while draws_pending, flush_draws(draws_owner, then) draws them */
    bool draws_pending;
    bool (*flush_draws)(void *owner, const struct fb_band_job *then);
    void *draws_owner;
};

enum { FB_PENDING_COLOR = 1, FB_PENDING_DEPTH = 2 };

/* Threads that share the drawing of a frame take its rows in bands of FB_BAND_ROWS: band k is
 * framebuffer rows k * FB_BAND_ROWS to k * FB_BAND_ROWS + FB_BAND_ROWS - 1 (y down). */
enum { FB_BAND_ROWS = 32 };

/* Draw the binned triangles: before anything else reads or writes the buffers (framebuffer_resolve,
 * deferred_clear.h, does it).  On the rasterizer pool's workers it does nothing: the calling thread
 * drew them before the pool started. */
static inline void framebuffer_sync_draws(struct framebuffer *fb)
{
    if (fb->draws_pending)
        fb->flush_draws(fb->draws_owner, NULL);
}

/* The same, and when the rasterizer threads draw them, the thread that draws a band then runs
 * then->band for it (present.c: the rows it has just drawn are in its cache).  Returns whether that was
 * done for every band; if not, the caller does them all itself. */
static inline bool framebuffer_sync_draws_then(struct framebuffer *fb, const struct fb_band_job *then)
{
    return fb->draws_pending && fb->flush_draws(fb->draws_owner, then);
}

/* (Re)allocate for a size; contents start zeroed.  Returns false when out of memory. */
bool framebuffer_resize(struct framebuffer *fb, int width, int height, int depth_bits, int stencil_bits,
                        enum fb_color_type color_type);
/* Give the framebuffer an accumulation buffer (zeroed) of its current size. */
bool framebuffer_add_accum(struct framebuffer *fb);
void framebuffer_free(struct framebuffer *fb);

static inline uint32_t framebuffer_depth_max(const struct framebuffer *fb)
{
    return fb->depth_bits == 16 ? 0xffffu : 0xffffffu;
}

/* Bytes per pixel of the wide buffer (0 for FB_COLOR_UNORM8). */
static inline int framebuffer_wide_bpp(enum fb_color_type t)
{
    return t == FB_COLOR_UNORM16 ? 8 : t == FB_COLOR_FLOAT32 ? 16 : t == FB_COLOR_B5G6R5 ? 2 : 0;
}

#endif
