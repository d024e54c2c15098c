/*
 * read_pixels.c — glReadPixels of the colour buffer, laid out by the GL_PACK_* state (alignment, row
 * length, skip pixels and rows).  Rows are returned bottom first; the source is mygl's top-down
 * buffer, so GL row y is buffer row height-1-y.  Pixels outside the framebuffer are left untouched.
 */
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "framebuffer/read_pixels.h"
#include "framebuffer/color_formats.h"
#include "framebuffer/color_wide.h"
#include "framebuffer/deferred_clear.h"

#include <math.h>
#include <string.h>

static int format_components(GLenum format)
{
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
    }
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: return 1;
    case GL_UNSIGNED_SHORT: return 2;
    case GL_FLOAT: return 4;
    default: return 0;
    }
}

/* The channels of `format`, as indices into an RGBA pixel (4 = luminance R+G+B). */
static void format_channels(GLenum format, int ch[4])
{
    switch (format) {
    case GL_RED:             ch[0] = 0; break;
    case GL_GREEN:           ch[0] = 1; break;
    case GL_BLUE:            ch[0] = 2; break;
    case GL_ALPHA:           ch[0] = 3; break;
    case GL_LUMINANCE:       ch[0] = 4; break;
    case GL_LUMINANCE_ALPHA: ch[0] = 4; ch[1] = 3; break;
    case GL_RGB:             ch[0] = 0; ch[1] = 1; ch[2] = 2; break;
    case GL_BGR:             ch[0] = 2; ch[1] = 1; ch[2] = 0; break;
    case GL_RGBA:            ch[0] = 0; ch[1] = 1; ch[2] = 2; ch[3] = 3; break;
    case GL_BGRA:            ch[0] = 2; ch[1] = 1; ch[2] = 0; ch[3] = 3; break;
    default: break;
    }
}

static bool is_pixel_format(GLenum format)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT:
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_RGBA:
    case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: case GL_BGR: case GL_BGRA:
        return true;
    default:
        return false;
    }
}

static bool is_pixel_type(GLenum type)
{
    switch (type) {
    case GL_BITMAP: case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT:
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT:
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
        return true;
    default:
        return false;
    }
}

/* One pixel with colour scale/bias or GL_MAP_COLOR on: Mesa's float path (_mesa_readpixels): the
 * stored byte / 255, then the transfer operations; measured against OSMesa: GL_FLOAT reads keep the
 * result unclamped unless the format has luminance (then every channel is clamped, luminance being
 * R + G + B of the clamped channels, clamped), and bytes are v * 255 of the clamped value rounded half
 * to even. */
static void read_transferred(const struct gl_context *ctx, const unsigned char *px, const int ch[4], int comps,
                             GLenum type, unsigned char *dst)
{
    float rgba[4];
    for (int k = 0; k < 4; k++)
        rgba[k] = (float)px[k] * (1.0f / 255.0f);
    pixel_transfer_rgba(ctx, rgba, 1);
    bool luminance = false;
    for (int c = 0; c < comps; c++)
        luminance = luminance || ch[c] == 4;
    float clamped[4];
    for (int k = 0; k < 4; k++)
        clamped[k] = rgba[k] > 0.0f ? (rgba[k] < 1.0f ? rgba[k] : 1.0f) : 0.0f;
    for (int c = 0; c < comps; c++) {
        float v;
        if (ch[c] == 4) {
            v = clamped[0] + clamped[1] + clamped[2];
            if (v > 1.0f)
                v = 1.0f;
        } else {
            v = type == GL_FLOAT && !luminance ? rgba[ch[c]] : clamped[ch[c]];
        }
        if (type == GL_UNSIGNED_BYTE)
            dst[c] = (unsigned char)rintf(v * 255.0f);
        else
            memcpy(dst + (size_t)c * 4, &v, 4);
    }
}

/* One source pixel in the three destination types, as Mesa 22.3 converts each buffer type (measured,
 * docs/llvmpipe-measured.md "Buffer types"): an 8-bit channel b reads b / 255 as float and b * 257 as
 * ushort; a 16-bit channel s reads s * (1/65535) and (s * 255 + 32767) / 65535 as a byte; a float
 * channel is clamped to [0, 1] and rounded to nearest even (c * 65535, c * 255); 5/6-bit channels go
 * through their float value.  Luminance is R + G + B clamped to 1. */
struct read_pixel {
    float f[5];
    uint16_t us[5];
    uint8_t ub[5];
};

static void read_source_pixel(const struct framebuffer *fb, size_t index, struct read_pixel *p)
{
    if (fb->color_type == FB_COLOR_UNORM8) {
        const unsigned char *px = fb->color + index * 4;
        for (int c = 0; c < 4; c++) {
            p->ub[c] = px[c];
            p->us[c] = (uint16_t)(px[c] * 257u);
            p->f[c] = (float)px[c] * (1.0f / 255.0f);
        }
    } else if (fb->color_type == FB_COLOR_UNORM16) {
        uint32_t raw[4];
        color_wide_load_raw(fb, index, raw);
        for (int c = 0; c < 4; c++) {
            p->us[c] = (uint16_t)raw[c];
            p->ub[c] = unorm16_to_unorm8((uint16_t)raw[c]);
            p->f[c] = unorm16_to_float((uint16_t)raw[c]);
        }
    } else {
        float v[4];
        color_wide_load(fb, index, v);
        for (int c = 0; c < 4; c++) {
            p->f[c] = color_clamp01(v[c]);
            p->us[c] = (uint16_t)__builtin_lrintf(p->f[c] * 65535.0f);
            p->ub[c] = (uint8_t)__builtin_lrintf(p->f[c] * 255.0f);
        }
        if (fb->color_type == FB_COLOR_B5G6R5)   /* bytes by bit replication: the 8-bit view */
            memcpy(p->ub, fb->color + index * 4, 4);
    }
    const int lum8 = p->ub[0] + p->ub[1] + p->ub[2];
    p->ub[4] = (uint8_t)(lum8 > 255 ? 255 : lum8);
    const unsigned lum16 = (unsigned)p->us[0] + p->us[1] + p->us[2];
    p->us[4] = (uint16_t)(lum16 > 65535u ? 65535u : lum16);
    float lum = p->f[0] + p->f[1] + p->f[2];
    p->f[4] = lum > 1.0f ? 1.0f : lum;
}

/* Reads through read_source_pixel(): GL_UNSIGNED_SHORT destinations and the wide buffers. */
static void read_generic(const struct framebuffer *fb, int x, int y, int width, int height, int comps,
                         const int ch[4], GLenum type, unsigned char *base, size_t stride, size_t bpp)
{
    for (int j = 0; j < height; j++) {
        const int gy = y + j;
        if (gy < 0 || gy >= fb->height)
            continue;
        const size_t row = (size_t)(fb->height - 1 - gy) * (size_t)fb->width;
        unsigned char *dst_row = base + (size_t)j * stride;
        for (int i = 0; i < width; i++) {
            const int gx = x + i;
            if (gx < 0 || gx >= fb->width)
                continue;
            struct read_pixel p;
            read_source_pixel(fb, row + (size_t)gx, &p);
            unsigned char *dst = dst_row + (size_t)i * bpp;
            for (int c = 0; c < comps; c++) {
                if (type == GL_UNSIGNED_BYTE)
                    dst[c] = p.ub[ch[c]];
                else if (type == GL_UNSIGNED_SHORT)
                    memcpy(dst + (size_t)c * 2, &p.us[ch[c]], 2);
                else
                    memcpy(dst + (size_t)c * 4, &p.f[ch[c]], 4);
            }
        }
    }
}

GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                   GLenum type, GLvoid *pixels)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!is_pixel_format(format) || !is_pixel_type(type)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) {
        const bool is_depth = format == GL_DEPTH_COMPONENT;
        if (type == GL_BITMAP && is_depth) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if ((is_depth && !ctx->fb.depth && ctx->fb.color) || (!is_depth && !ctx->fb.stencil && ctx->fb.color) ||
            type > GL_FLOAT) {
            gl_error(ctx, GL_INVALID_OPERATION);
            return;
        }
        FLUSH_VERTICES(ctx);
        bitmap_cache_flush(ctx);
        framebuffer_resolve_gl_rect(&ctx->fb, x, y, width, height);
        if (pixels && ctx->fb.color)
            read_depth_stencil(ctx, x, y, width, height, format, type, pixels);
        return;
    }
    if (type == GL_BITMAP && format != GL_COLOR_INDEX) {
        gl_error(ctx, GL_INVALID_ENUM);   /* GL_BITMAP goes only with index formats */
        return;
    }
    const int comps = format_components(format);
    const int size = type_size(type);
    if (comps == 0 || size == 0) {
        /* Depth, stencil, index and packed-type reads come with the pixel-path work. */
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    bitmap_cache_flush(ctx);
    framebuffer_resolve_gl_rect(&ctx->fb, x, y, width, height);
    if (!pixels || !ctx->fb.color)
        return;

    const struct pixel_store *pk = &ctx->pack;
    const size_t row_pixels = (size_t)(pk->row_length > 0 ? pk->row_length : width);
    const size_t bpp = (size_t)comps * (size_t)size;
    size_t stride = row_pixels * bpp;
    if ((size_t)size < (size_t)pk->alignment)
        stride = (stride + (size_t)pk->alignment - 1) / (size_t)pk->alignment * (size_t)pk->alignment;
    unsigned char *base = (unsigned char *)pixels + (size_t)pk->skip_rows * stride + (size_t)pk->skip_pixels * bpp;

    int ch[4];
    format_channels(format, ch);
    const bool transfer = pixel_transfer_active(ctx);
    const struct framebuffer *fb = &ctx->fb;
    if (type == GL_UNSIGNED_SHORT || fb->color_type != FB_COLOR_UNORM8) {
        read_generic(fb, x, y, width, height, comps, ch, type, base, stride, bpp);
        return;
    }
    for (int j = 0; j < height; j++) {
        const int gy = y + j;
        if (gy < 0 || gy >= fb->height)
            continue;
        const unsigned char *src_row = fb->color + (size_t)(fb->height - 1 - gy) * fb->width * 4;
        unsigned char *dst_row = base + (size_t)j * stride;
        for (int i = 0; i < width; i++) {
            const int gx = x + i;
            if (gx < 0 || gx >= fb->width)
                continue;
            const unsigned char *px = src_row + (size_t)gx * 4;
            unsigned char *dst = dst_row + (size_t)i * bpp;
            if (transfer) {
                read_transferred(ctx, px, ch, comps, type, dst);
                continue;
            }
            for (int c = 0; c < comps; c++) {
                const bool lum = ch[c] == 4;
                if (type == GL_UNSIGNED_BYTE) {
                    const int v = lum ? px[0] + px[1] + px[2] : px[ch[c]];
                    dst[c] = (unsigned char)(v > 255 ? 255 : v);
                } else {
                    float v;
                    if (lum) {
                        v = (float)px[0] * (1.0f / 255.0f) + (float)px[1] * (1.0f / 255.0f) +
                            (float)px[2] * (1.0f / 255.0f);
                        if (v > 1.0f) v = 1.0f;
                    } else {
                        v = (float)px[ch[c]] * (1.0f / 255.0f);
                    }
                    memcpy(dst + (size_t)c * 4, &v, 4);
                }
            }
        }
    }
}
