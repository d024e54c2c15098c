/*
 * texture_image.c — glTexImage1D/2D, glTexSubImage1D/2D, glCopyTexImage1D/2D,
 * glCopyTexSubImage1D/2D: specifying texture levels from client memory or the framebuffer.
 *
 * Errors follow Mesa's texture_error_check / subtexture_error_check (GL 1.5 §3.8.1): bad target
 * GL_INVALID_ENUM; level outside [0, log2(16384)], unknown internal format, border not 0 or 1, or a
 * size outside [2*border, 16384 >> level + 2*border] GL_INVALID_VALUE; format/type as the pixel
 * unpacker checks them.  Proxy targets never raise size errors: a size that does not fit clears the
 * proxy level instead.  Non-power-of-two sizes are accepted (ARB_texture_non_power_of_two).
 * Borders are stripped at upload, as Mesa's state tracker does: the level then is the inner image,
 * reported with GL_TEXTURE_BORDER 0 and its inner width (measured).
 */
#include "texture/texture.h"
#include "texture/texture_format.h"
#include "context/context.h"
#include "framebuffer/pixel_unpack.h"
#include "framebuffer/deferred_clear.h"

#include <stdlib.h>
#include <string.h>

static bool is_proxy(GLenum target)
{
    return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
}

static bool level_size_ok(int level, int size, int border)
{
    const int inner = size - 2 * border;
    return inner >= 0 && inner <= (MYGL_MAX_TEXTURE_SIZE >> level);
}

/* Convert a client image into level storage, rows from y0.  Unsigned bytes and shorts keep their
 * integer values (Mesa's integer conversions); every other type goes through float. */
static void store_client_rows(struct texture_image *img, const struct pixel_unpack *u, int x0, int y0,
                              int skip_x, int skip_y, int count_x, int count_y)
{
    const int kind = u->type == GL_UNSIGNED_BYTE ? 8 : u->type == GL_UNSIGNED_SHORT ? 16 : 0;
    const bool direct = u->format == GL_RGBA && kind != 16;   /* Mesa packs RGBA ubyte/float rows directly */
    const size_t n = (size_t)u->width * 4;
    uint32_t *row = malloc(n * sizeof(uint32_t));
    float *frow = malloc(n * sizeof(float));
    GLushort *tmp16 = malloc(n * sizeof(GLushort));
    GLubyte *tmp8 = malloc(n);
    if (row && frow && tmp16 && tmp8) {
        for (int j = 0; j < count_y; j++) {
            if (kind == 8) {
                pixel_unpack_row_rgba8(u, skip_y + j, tmp8);
                for (size_t i = 0; i < n; i++)
                    row[i] = tmp8[i];
                texture_store_row(img, x0, y0 + j, count_x, row + 4 * skip_x, 8, NULL, direct);
            } else if (kind == 16) {
                pixel_unpack_row_rgba16(u, skip_y + j, tmp16);
                for (size_t i = 0; i < n; i++)
                    row[i] = tmp16[i];
                texture_store_row(img, x0, y0 + j, count_x, row + 4 * skip_x, 16, NULL, direct);
            } else {
                pixel_unpack_row_rgba(u, skip_y + j, frow);
                texture_store_row(img, x0, y0 + j, count_x, NULL, 0, frow + 4 * skip_x, direct);
            }
        }
    }
    free(row);
    free(frow);
    free(tmp16);
    free(tmp8);
}

/* Common part of glTexImage1D/2D.  dims is 1 or 2. */
static void tex_image(int dims, GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height,
                      GLint border, GLenum format, GLenum type, const void *pixels)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLenum plain = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    const GLenum proxy = dims == 1 ? GL_PROXY_TEXTURE_1D : GL_PROXY_TEXTURE_2D;
    if (target != plain && target != proxy) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (level < 0 || level >= TEXTURE_MAX_LEVELS) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct texture_format f;
    if (!texture_choose_format(internal, format, type, &f)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (border != 0 && border != 1) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const GLenum ferr = pixel_unpack_check(format, type);
    if (ferr != GL_NO_ERROR) {
        gl_error(ctx, ferr);
        return;
    }
    if (!pixel_format_is_color(format)) {   /* depth/stencil data for a colour texture */
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (dims == 1)
        height = 1 + 2 * border;
    const bool size_ok = level_size_ok(level, width, border) && level_size_ok(level, height, border) &&
                         (dims == 2 || height == 1 + 2 * border);
    struct texture_object *t = texture_get_bound(ctx, target);
    struct texture_image *img = &t->image[level];
    if (is_proxy(target)) {
        texture_image_clear(img);
        if (size_ok) {
            img->width = width - 2 * border;
            img->height = dims == 1 ? 1 : height - 2 * border;
            img->border = 0;   /* stripped, as for real images */
            img->internal_format = internal;
            img->base_format = f.base;
            memcpy(img->bits, f.bits, sizeof(img->bits));
        }
        return;
    }
    if (!size_ok) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const int w = width - 2 * border, h = dims == 1 ? 1 : height - 2 * border;
    struct pixel_unpack u;
    const GLenum uerr = pixel_unpack_init(&u, &ctx->unpack, width, dims == 1 ? 1 : height, format, type, pixels);
    if (uerr != GL_NO_ERROR) {
        gl_error(ctx, uerr);
        return;
    }
    FLUSH_VERTICES(ctx);
    if (!texture_image_alloc(img, &f, w, h)) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    img->border = 0;   /* Mesa strips the border and reports the inner image with border 0 (measured) */
    img->internal_format = internal;
    if (pixels && w > 0 && h > 0)
        store_client_rows(img, &u, 0, 0, border, dims == 1 ? 0 : border, w, h);
}

GLAPI void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                                   GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_image(1, target, level, internalformat, width, 1, border, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                                   GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_image(2, target, level, internalformat, width, height, border, format, type, pixels);
}

/* Validate a sub-image region of an existing level; returns the level or NULL after raising. */
static struct texture_image *sub_image_target(struct gl_context *ctx, int dims, GLenum target, GLint level,
                                              GLint xoffset, GLint yoffset, GLsizei width, GLsizei height)
{
    const GLenum plain = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    if (target != plain) {
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    if (level < 0 || level >= TEXTURE_MAX_LEVELS) {
        gl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    struct texture_image *img = &texture_get_bound(ctx, target)->image[level];
    if (!img->raw) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    const int b = img->border;
    if (xoffset < -b || xoffset + width > img->width + b) {
        gl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    if (dims == 2 && (yoffset < -b || yoffset + height > img->height + b)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    return img;
}

/* Clip a border-inclusive region [off, off+len) to the stored texels [0, size). */
static void clip_region(int off, int len, int size, int *dst, int *skip, int *count)
{
    int lo = off, hi = off + len;
    if (lo < 0) lo = 0;
    if (hi > size) hi = size;
    *dst = lo;
    *skip = lo - off;
    *count = hi > lo ? hi - lo : 0;
}

static void tex_sub_image(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                          GLsizei height, GLenum format, GLenum type, const void *pixels)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLenum ferr = pixel_unpack_check(format, type);
    if (ferr != GL_NO_ERROR) {
        gl_error(ctx, ferr);
        return;
    }
    struct texture_image *img = sub_image_target(ctx, dims, target, level, xoffset, yoffset, width, height);
    if (!img)
        return;
    if (!pixel_format_is_color(format)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    struct pixel_unpack u;
    const GLenum uerr = pixel_unpack_init(&u, &ctx->unpack, width, height, format, type, pixels);
    if (uerr != GL_NO_ERROR) {
        gl_error(ctx, uerr);
        return;
    }
    if (!pixels || width == 0 || height == 0)
        return;
    FLUSH_VERTICES(ctx);
    int dx, sx, cx, dy = 0, sy = 0, cy = 1;
    clip_region(xoffset, width, img->width, &dx, &sx, &cx);
    if (dims == 2)
        clip_region(yoffset, height, img->height, &dy, &sy, &cy);
    if (cx > 0 && cy > 0)
        store_client_rows(img, &u, dx, dy, sx, sy, cx, cy);
}

GLAPI void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                      GLenum type, const GLvoid *pixels)
{
    tex_sub_image(1, target, level, xoffset, 0, width, 1, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const GLvoid *pixels)
{
    tex_sub_image(2, target, level, xoffset, yoffset, width, height, format, type, pixels);
}

/* ---- from the framebuffer ------------------------------------------------------------------ */

/* Read a framebuffer rectangle (GL window coordinates, bottom row first) as RGBA unorm8 values;
 * pixels outside the framebuffer read as 0. */
static uint32_t *read_framebuffer(struct gl_context *ctx, int x, int y, int w, int h)
{
    uint32_t *out = calloc((size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1) * 4, sizeof(uint32_t));
    if (!out)
        return NULL;
    struct framebuffer *fb = &ctx->fb;
    framebuffer_resolve_gl_rect(fb, x, y, w, h);
    for (int j = 0; j < h; j++) {
        const int gy = y + j;
        if (gy < 0 || gy >= fb->height || !fb->color)
            continue;
        const uint8_t *src = fb->color + (size_t)(fb->height - 1 - gy) * (size_t)fb->width * 4;
        for (int i = 0; i < w; i++) {
            const int gx = x + i;
            if (gx < 0 || gx >= fb->width)
                continue;
            for (int c = 0; c < 4; c++)
                out[((size_t)j * (size_t)w + (size_t)i) * 4 + c] = src[(size_t)gx * 4 + c];
        }
    }
    return out;
}

static void copy_tex_image(int dims, GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width,
                           GLsizei height, GLint border)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLenum plain = dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    if (target != plain) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (level < 0 || level >= TEXTURE_MAX_LEVELS) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (internal >= 1 && internal <= 4) {
        gl_error(ctx, GL_INVALID_ENUM);   /* glCopyTexImage does not take the legacy 1..4 (measured) */
        return;
    }
    struct texture_format f;
    if (!texture_choose_format((GLint)internal, GL_RGBA, GL_UNSIGNED_BYTE, &f)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (border != 0 && border != 1) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (dims == 1)
        height = 1 + 2 * border;
    if (!level_size_ok(level, width, border) || !level_size_ok(level, height, border)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    const int w = width - 2 * border, h = dims == 1 ? 1 : height - 2 * border;
    const int ry = dims == 1 ? y : y + border;
    uint32_t *rgba = read_framebuffer(ctx, x + border, ry, w, h);
    struct texture_image *img = &texture_get_bound(ctx, target)->image[level];
    if (!rgba || !texture_image_alloc(img, &f, w, h)) {
        free(rgba);
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    img->border = 0;
    img->internal_format = (GLint)internal;
    for (int j = 0; j < h; j++)
        texture_store_row(img, 0, j, w, rgba + (size_t)j * (size_t)w * 4, 8, NULL, false);
    free(rgba);
}

GLAPI void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLint border)
{
    copy_tex_image(1, target, level, internalformat, x, y, width, 1, border);
}

GLAPI void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                       GLsizei width, GLsizei height, GLint border)
{
    copy_tex_image(2, target, level, internalformat, x, y, width, height, border);
}

static void copy_tex_sub_image(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                               GLsizei width, GLsizei height)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct texture_image *img = sub_image_target(ctx, dims, target, level, xoffset, yoffset, width, height);
    if (!img)
        return;
    if (width == 0 || height == 0)
        return;
    FLUSH_VERTICES(ctx);
    int dx, sx, cx, dy = 0, sy = 0, cy = 1;
    clip_region(xoffset, width, img->width, &dx, &sx, &cx);
    if (dims == 2)
        clip_region(yoffset, height, img->height, &dy, &sy, &cy);
    if (cx <= 0 || cy <= 0)
        return;
    uint32_t *rgba = read_framebuffer(ctx, x + sx, y + sy, cx, cy);
    if (!rgba) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (int j = 0; j < cy; j++)
        texture_store_row(img, dx, dy + j, cx, rgba + (size_t)j * (size_t)cx * 4, 8, NULL, false);
    free(rgba);
}

GLAPI void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width)
{
    copy_tex_sub_image(1, target, level, xoffset, 0, x, y, width, 1);
}

GLAPI void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                          GLsizei width, GLsizei height)
{
    copy_tex_sub_image(2, target, level, xoffset, yoffset, x, y, width, height);
}
