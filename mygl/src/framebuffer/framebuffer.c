/* framebuffer.c — allocation of mygl's colour, depth and stencil buffers. */
#include "framebuffer/framebuffer.h"

#include <stdlib.h>

void framebuffer_free(struct framebuffer *fb)
{
    framebuffer_sync_draws(fb);
    free(fb->color);
    free(fb->wide);
    fb->wide = NULL;
    free(fb->depth);
    free(fb->stencil);
    free(fb->accum);
    fb->accum = NULL;
    free(fb->row_owes);
    fb->row_owes = NULL;
    fb->pending_any = false;
    fb->color = NULL;
    fb->depth = NULL;
    fb->stencil = NULL;
    fb->width = fb->height = 0;
}

bool framebuffer_resize(struct framebuffer *fb, int width, int height, int depth_bits, int stencil_bits,
                        enum fb_color_type color_type)
{
    framebuffer_free(fb);
    const size_t n = (size_t)width * (size_t)height;
    fb->color = calloc(n, 4);
    fb->depth = depth_bits ? calloc(n, sizeof(uint32_t)) : NULL;
    fb->stencil = stencil_bits ? calloc(n, 1) : NULL;
    const int wide_bpp = framebuffer_wide_bpp(color_type);
    fb->wide = wide_bpp ? calloc(n, (size_t)wide_bpp) : NULL;
    const size_t rows = (size_t)(height > 0 ? height : 1);
    fb->row_owes = calloc(rows, 1);
    if (!fb->color || !fb->row_owes || (wide_bpp && !fb->wide) || (depth_bits && !fb->depth) ||
        (stencil_bits && !fb->stencil)) {
        framebuffer_free(fb);
        return false;
    }
    fb->width = width;
    fb->height = height;
    fb->depth_bits = depth_bits;
    fb->stencil_bits = stencil_bits;
    fb->color_type = color_type;
    return true;
}

bool framebuffer_add_accum(struct framebuffer *fb)
{
    free(fb->accum);
    fb->accum = calloc((size_t)fb->width * (size_t)fb->height * 4, sizeof(int16_t));
    return fb->accum != NULL;
}
