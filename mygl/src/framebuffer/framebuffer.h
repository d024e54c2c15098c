/*
 * framebuffer.h — the buffers mygl renders into.  Like llvmpipe, mygl never renders into the user's
 * buffer: it keeps its own, stored top row first (llvmpipe's y-down space), and copies to the user's
 * memory on glFlush/glFinish (llvmpipe-facts §7).
 *
 *   color   RGBA8, 4 bytes per pixel, row 0 = top
 *   depth   one uint32 per pixel: Z24 in the low 24 bits, or Z16 in the low 16 bits
 *   stencil one byte per pixel
 */
#ifndef MYGL_FRAMEBUFFER_H
#define MYGL_FRAMEBUFFER_H

#include <stdbool.h>
#include <stdint.h>

struct framebuffer {
    int width, height;
    uint8_t *color;
    uint32_t *depth;       /* NULL when depth_bits == 0 */
    uint8_t *stencil;      /* NULL when stencil_bits == 0 */
    int16_t *accum;        /* RGBA_SNORM16 accumulation buffer (4 per pixel), NULL without one */
    int depth_bits;        /* 0, 16 or 24 */
    int stencil_bits;      /* 0 or 8 */
};

/* (Re)allocate for a size; contents start zeroed.  Returns false when out of memory. */
bool framebuffer_resize(struct framebuffer *fb, int width, int height, int depth_bits, int stencil_bits);
/* Give the framebuffer an accumulation buffer (zeroed) of its current size. */
bool framebuffer_add_accum(struct framebuffer *fb);
void framebuffer_free(struct framebuffer *fb);

static inline uint32_t framebuffer_depth_max(const struct framebuffer *fb)
{
    return fb->depth_bits == 16 ? 0xffffu : 0xffffffu;
}

#endif
