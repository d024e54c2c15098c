/*
 * present.c — the copy from mygl's own top-down RGBA8 buffer into the user's buffer, done only on
 * glFlush/glFinish after drawing (OSMesa's flush_front), honouring OSMESA_Y_UP and OSMESA_ROW_LENGTH.
 */
#include "framebuffer/present.h"
#include "context/context.h"

#include <stdlib.h>
#include <string.h>

static void write_row(uint8_t *dst, const uint8_t *src, int width, GLenum format)
{
    switch (format) {
    case OSMESA_RGBA:
        memcpy(dst, src, (size_t)width * 4);
        break;
    case OSMESA_BGRA:
        for (int x = 0; x < width; x++, dst += 4, src += 4) {
            dst[0] = src[2]; dst[1] = src[1]; dst[2] = src[0]; dst[3] = src[3];
        }
        break;
    case OSMESA_ARGB:
        for (int x = 0; x < width; x++, dst += 4, src += 4) {
            dst[0] = src[3]; dst[1] = src[0]; dst[2] = src[1]; dst[3] = src[2];
        }
        break;
    case OSMESA_RGB:
        for (int x = 0; x < width; x++, dst += 3, src += 4) {
            dst[0] = src[0]; dst[1] = src[1]; dst[2] = src[2];
        }
        break;
    default:
        break;
    }
}

static int bytes_per_pixel(GLenum format)
{
    return format == OSMESA_RGB ? 3 : 4;
}

bool present_depth_copy(struct gl_context *ctx)
{
    const struct framebuffer *fb = &ctx->fb;
    if (!fb->depth)
        return false;
    const int bpv = fb->depth_bits == 16 ? 2 : 4;
    struct osmesa_binding *b = &ctx->osmesa;
    if (!b->depth_copy) {
        b->depth_copy = malloc((size_t)fb->width * fb->height * bpv);
        if (!b->depth_copy)
            return false;
    }
    for (int row = 0; row < fb->height; row++) {
        const uint32_t *src = fb->depth + (size_t)(fb->height - 1 - row) * fb->width;
        if (bpv == 2) {
            uint16_t *dst = (uint16_t *)b->depth_copy + (size_t)row * fb->width;
            for (int x = 0; x < fb->width; x++)
                dst[x] = (uint16_t)src[x];
        } else {
            uint32_t *dst = (uint32_t *)b->depth_copy + (size_t)row * fb->width;
            memcpy(dst, src, (size_t)fb->width * 4);
        }
    }
    return true;
}

void present_flush(struct gl_context *ctx)
{
    immediate_flush(ctx);
    if (!ctx->fb_needs_flush)
        return;
    ctx->fb_needs_flush = false;
    const struct osmesa_binding *b = &ctx->osmesa;
    const struct framebuffer *fb = &ctx->fb;
    if (b->buffer && fb->color) {
        const int width = b->width < fb->width ? b->width : fb->width;
        const int height = b->height < fb->height ? b->height : fb->height;
        const size_t stride = (size_t)(b->row_length ? b->row_length : b->width) * bytes_per_pixel(b->format);
        for (int gl_row = 0; gl_row < height; gl_row++) {
            const uint8_t *src = fb->color + (size_t)(fb->height - 1 - gl_row) * fb->width * 4;
            const int dst_row = b->y_up ? gl_row : height - 1 - gl_row;
            write_row((uint8_t *)b->buffer + (size_t)dst_row * stride, src, width, b->format);
        }
    }
    if (b->depth_copy)
        present_depth_copy(ctx);
}
