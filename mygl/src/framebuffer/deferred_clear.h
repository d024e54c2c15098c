/*
 * deferred_clear.h — whole-buffer clears of the RGBA8 colour buffer and of the depth buffer, stored a
 * row at a time when something first touches the row.  llvmpipe clears lazily too (a clear is a
 * command in each tile's bin, done in the tile's cache).  Here a glClear records its value and marks
 * every row as owing it (framebuffer.h: row_owes); then
 *   - the direct triangle path stores a row's owed clears before drawing a run in it
 *     (framebuffer_resolve_row), and so does a read of a rectangle for its rows
 *     (framebuffer_resolve_gl_rect);
 *   - every other reader or writer of the buffers' memory first stores everything owed
 *     (framebuffer_resolve);
 *   - present writes a row still owing the colour clear as the clear colour, without reading it.
 * Nothing observable changes: every value read is the one the clear would have stored.  Whole rows, not
 * pieces of rows: one check a run, and present's streaming stores write whole lines (measured: finer
 * intervals cost the 10 000-triangle and sphere workloads 4-7 % in checks and scattered fills).
 */
#ifndef MYGL_DEFERRED_CLEAR_H
#define MYGL_DEFERRED_CLEAR_H

#include "framebuffer/framebuffer.h"

/* Record a clear of the whole buffer: `bits` (FB_PENDING_*) say which of colour (RGBA8 pixel `color`)
 * and depth (`depth`) it clears. */
void framebuffer_defer_clear(struct framebuffer *fb, unsigned bits, uint32_t color, uint32_t depth);

/* Store everything owed (the clears then are as if done at glClear). */
void framebuffer_resolve_all(struct framebuffer *fb);

/* Store what framebuffer row y owes. */
void framebuffer_store_row(struct framebuffer *fb, int y);

/* Before drawing into row y on the direct triangle path (a row belongs to one rasterizer thread, and
 * so does its row_owes byte; pending_any is not written). */
static inline void framebuffer_resolve_row(struct framebuffer *fb, int y)
{
    if (fb->row_owes[y])
        framebuffer_store_row(fb, y);
}

/* The rows of a rectangle in GL window coordinates (bottom row first), clipped to the buffer: what a
 * read of that rectangle needs (after the queued triangles are drawn). */
void framebuffer_resolve_gl_rect(struct framebuffer *fb, int x, int y, int width, int height);

/* Before any other access to the colour, depth or stencil memory: the queued triangles drawn
 * (framebuffer_sync_draws), then everything owed stored. */
static inline void framebuffer_resolve(struct framebuffer *fb)
{
    framebuffer_sync_draws(fb);
    if (fb->pending_any)
        framebuffer_resolve_all(fb);
}

#endif
