/* deferred_clear.c — clears owed by whole rows, stored when a row is first touched (deferred_clear.h). */
#include "framebuffer/deferred_clear.h"
#include "framebuffer/fill32.h"

#include <string.h>

void framebuffer_defer_clear(struct framebuffer *fb, unsigned bits, uint32_t color, uint32_t depth)
{
    if (bits & FB_PENDING_COLOR)
        fb->pending_color = color;
    if (bits & FB_PENDING_DEPTH)
        fb->pending_depth = depth;
    if (fb->pending_any) {
        for (int y = 0; y < fb->height; y++)
            fb->row_owes[y] = (uint8_t)(fb->row_owes[y] | bits);
    } else {
        memset(fb->row_owes, (int)bits, (size_t)fb->height);
    }
    fb->pending_any = fb->height > 0;
}

void framebuffer_store_row(struct framebuffer *fb, int y)
{
    const size_t first = (size_t)y * (size_t)fb->width, n = (size_t)fb->width;
    const unsigned bits = fb->row_owes[y];
    if (bits & FB_PENDING_COLOR)
        fill32((uint32_t *)(void *)fb->color + first, fb->pending_color, n);
    if (bits & FB_PENDING_DEPTH)
        fill32(fb->depth + first, fb->pending_depth, n);
    fb->row_owes[y] = 0;
}

void framebuffer_resolve_all(struct framebuffer *fb)
{
    for (int y = 0; y < fb->height; y++)
        framebuffer_resolve_row(fb, y);
    fb->pending_any = false;
}

void framebuffer_resolve_gl_rect(struct framebuffer *fb, int x, int y, int width, int height)
{
    framebuffer_sync_draws(fb);
    if (!fb->pending_any || width <= 0 || height <= 0)
        return;
    /* in 64 bits: x + width may pass INT_MAX */
    const int64_t last_x = (int64_t)x + width - 1, last_y = (int64_t)y + height - 1;
    const int64_t y0 = y < 0 ? 0 : y, y1 = last_y < fb->height - 1 ? last_y : fb->height - 1;
    if (last_x < 0 || x >= fb->width || y0 > y1)
        return;
    for (int64_t gy = y0; gy <= y1; gy++)   /* GL row gy is framebuffer row height-1-gy */
        framebuffer_resolve_row(fb, fb->height - 1 - (int)gy);
}
