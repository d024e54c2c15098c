/*
 * color_wide.h — pixel access to the wide colour buffers (GL_UNSIGNED_SHORT, GL_FLOAT and 565 OSMesa
 * buffers, framebuffer.h).  Every store also refreshes the pixel's 8-bit view in fb->color.
 */
#ifndef MYGL_COLOR_WIDE_H
#define MYGL_COLOR_WIDE_H

#include "framebuffer/framebuffer.h"
#include <stddef.h>

/* The stored pixel as float RGBA (565 reads alpha 1). */
void color_wide_load(const struct framebuffer *fb, size_t index, float rgba[4]);
/* The raw stored channels: unorm16 values (565: 5/6-bit values, alpha 0), or float bits. */
void color_wide_load_raw(const struct framebuffer *fb, size_t index, uint32_t raw[4]);
void color_wide_store_raw(struct framebuffer *fb, size_t index, const uint32_t raw[4], const unsigned char mask[4]);
/* Converts a fragment colour (already clamped where the buffer clamps) into the storage. */
void color_wide_fragment_raw(const struct framebuffer *fb, const float rgba[4], uint32_t raw[4]);
/* The clear value's storage (util's CPU pack). */
void color_wide_clear_raw(const struct framebuffer *fb, const float rgba[4], uint32_t raw[4]);

/* 565: truncates the 8-bit view of `count` pixels from `index` (those with live[i]) to 5/6 bits
 * (r8 >> 3, g8 >> 2, b8 >> 3), stores them and writes the expanded bytes back to the view. */
void color_wide_b5g6r5_from_view(struct framebuffer *fb, size_t index, int count, const uint8_t *live);

#endif
