/*
 * dlist_save.c — recording the commands whose client data needs more than copying a vector:
 *   images (glTexImage*, glTexSubImage*, glDrawPixels, glBitmap, glPolygonStipple, colour tables,
 *   convolution filters, compressed images): the client bytes are copied at compile time together with
 *   the unpack state, which is put back in force while the command replays (GL: images in a list are
 *   taken at compile time);
 *   evaluator maps (glMap1/glMap2): control points copied compactly;
 *   vertex-array draws: dereferenced into the vertices they would have produced.
 */
#include "dlist/dlist.h"
#include "context/context.h"
#include "generated/dlist_save_protos.h"

#include <string.h>

/* Commands replayed from here may not be implemented (yet): weak references, called only if present. */
#pragma weak exec_glPolygonStipple
#pragma weak exec_glBitmap
#pragma weak exec_glDrawPixels
#pragma weak exec_glTexImage1D
#pragma weak exec_glTexImage2D
#pragma weak exec_glTexImage3D
#pragma weak exec_glTexSubImage1D
#pragma weak exec_glTexSubImage2D
#pragma weak exec_glTexSubImage3D
#pragma weak exec_glColorTable
#pragma weak exec_glColorSubTable
#pragma weak exec_glConvolutionFilter1D
#pragma weak exec_glConvolutionFilter2D
#pragma weak exec_glSeparableFilter2D
#pragma weak exec_glCompressedTexImage1D
#pragma weak exec_glCompressedTexImage2D
#pragma weak exec_glCompressedTexImage3D
#pragma weak exec_glCompressedTexSubImage1D
#pragma weak exec_glCompressedTexSubImage2D
#pragma weak exec_glCompressedTexSubImage3D
#pragma weak exec_glMap1f
#pragma weak exec_glMap1d
#pragma weak exec_glMap2f
#pragma weak exec_glMap2d
#define CALL(fn, ...) do { if (fn) fn(__VA_ARGS__); } while (0)

/* ---- images -------------------------------------------------------------------------------- */

enum image_command {
    IMG_POLYGON_STIPPLE, IMG_BITMAP, IMG_DRAW_PIXELS, IMG_TEX_IMAGE_1D, IMG_TEX_IMAGE_2D, IMG_TEX_IMAGE_3D,
    IMG_TEX_SUB_IMAGE_1D, IMG_TEX_SUB_IMAGE_2D, IMG_TEX_SUB_IMAGE_3D, IMG_COLOR_TABLE, IMG_COLOR_SUB_TABLE,
    IMG_CONVOLUTION_1D, IMG_CONVOLUTION_2D, IMG_SEPARABLE_2D,
    IMG_COMPRESSED_1D, IMG_COMPRESSED_2D, IMG_COMPRESSED_3D,
    IMG_COMPRESSED_SUB_1D, IMG_COMPRESSED_SUB_2D, IMG_COMPRESSED_SUB_3D,
};

struct image_record {
    int command;
    GLint i[11];
    GLfloat f[4];
    struct pixel_store unpack;
    size_t bytes[2];         /* client data copied (two images for separable filters) */
    int present[2];          /* the pointer was non-NULL */
};

static int format_components(GLenum format)
{
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_INTENSITY: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
    }
}

/* Bytes per pixel (0 for GL_BITMAP and unknown types). */
static int pixel_bytes(GLenum format, GLenum type)
{
    const int c = format_components(format);
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return c;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2 * c;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4 * c;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 0;
    }
}

/* The number of client bytes an image of w x h x d pixels occupies under `p`, from its start pointer
 * to its last byte; 0 when the image is empty or its format/type is unknown. */
static size_t image_extent(const struct pixel_store *p, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type)
{
    if (w <= 0 || h <= 0 || d <= 0)
        return 0;
    const size_t row_pixels = (size_t)(p->row_length > 0 ? p->row_length : w);
    const size_t align = (size_t)(p->alignment > 0 ? p->alignment : 1);
    size_t stride, first_row_bytes;
    if (type == GL_BITMAP) {
        const int c = format_components(format) ? format_components(format) : 1;
        stride = (row_pixels * (size_t)c + 7) / 8;
        stride = (stride + align - 1) / align * align;
        first_row_bytes = (((size_t)p->skip_pixels + (size_t)w) * (size_t)c + 7) / 8; /* whole bytes holding the last bit */
    } else {
        const size_t bpp = (size_t)pixel_bytes(format, type);
        if (bpp == 0)
            return 0;
        stride = row_pixels * bpp;
        const size_t comp = (type == GL_SHORT || type == GL_UNSIGNED_SHORT) ? 2 :
                            (type == GL_INT || type == GL_UNSIGNED_INT || type == GL_FLOAT) ? 4 : 1;
        if (comp < align)
            stride = (stride + align - 1) / align * align;
        first_row_bytes = ((size_t)p->skip_pixels + (size_t)w) * bpp;
    }
    const size_t image_rows = (size_t)(p->image_height > 0 ? p->image_height : h);
    const size_t rows_before = (size_t)p->skip_images * image_rows + (size_t)(d - 1) * image_rows +
                               (size_t)p->skip_rows + (size_t)(h - 1);
    return rows_before * stride + first_row_bytes;
}

static void save_image(struct gl_context *ctx, const struct image_record *proto, const void *data0, size_t bytes0,
                       const void *data1, size_t bytes1)
{
    unsigned char *rec = dlist_append(ctx, DLOP_IMAGE_COMMAND, sizeof(struct image_record),
                                      dl_align(bytes0) + dl_align(bytes1));
    if (!rec)
        return;
    struct image_record *r = (struct image_record *)(void *)rec;
    *r = *proto;
    r->unpack = ctx->unpack;
    r->present[0] = data0 != NULL;
    r->present[1] = data1 != NULL;
    r->bytes[0] = data0 ? bytes0 : 0;
    r->bytes[1] = data1 ? bytes1 : 0;
    unsigned char *data = rec + dl_align(sizeof(*r));
    if (r->bytes[0])
        memcpy(data, data0, bytes0);
    if (r->bytes[1])
        memcpy(data + dl_align(r->bytes[0]), data1, bytes1);
}

static void replay_image(struct gl_context *ctx, const struct image_record *r)
{
    const unsigned char *base = (const unsigned char *)r + dl_align(sizeof(*r));
    const void *p0 = r->present[0] ? (r->bytes[0] ? (const void *)base : (const void *)dl_zeros) : NULL;
    const void *p1 = r->present[1] ? (r->bytes[1] ? (const void *)(base + dl_align(r->bytes[0])) : (const void *)dl_zeros) : NULL;
    const struct pixel_store saved = ctx->unpack;
    ctx->unpack = r->unpack;
    const GLint *i = r->i;
    switch (r->command) {
    case IMG_POLYGON_STIPPLE: CALL(glPolygonStipple, p0); break;
    case IMG_BITMAP: CALL(glBitmap, i[0], i[1], r->f[0], r->f[1], r->f[2], r->f[3], p0); break;
    case IMG_DRAW_PIXELS: CALL(glDrawPixels, i[0], i[1], (GLenum)i[2], (GLenum)i[3], p0); break;
    case IMG_TEX_IMAGE_1D: CALL(glTexImage1D, (GLenum)i[0], i[1], i[2], i[3], i[4], (GLenum)i[5], (GLenum)i[6], p0); break;
    case IMG_TEX_IMAGE_2D: CALL(glTexImage2D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], (GLenum)i[6], (GLenum)i[7], p0); break;
    case IMG_TEX_IMAGE_3D: CALL(glTexImage3D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], i[6], (GLenum)i[7], (GLenum)i[8], p0); break;
    case IMG_TEX_SUB_IMAGE_1D: CALL(glTexSubImage1D, (GLenum)i[0], i[1], i[2], i[3], (GLenum)i[4], (GLenum)i[5], p0); break;
    case IMG_TEX_SUB_IMAGE_2D: CALL(glTexSubImage2D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], (GLenum)i[6], (GLenum)i[7], p0); break;
    case IMG_TEX_SUB_IMAGE_3D: CALL(glTexSubImage3D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], i[6], i[7], (GLenum)i[8], (GLenum)i[9], p0); break;
    case IMG_COLOR_TABLE: CALL(glColorTable, (GLenum)i[0], (GLenum)i[1], i[2], (GLenum)i[3], (GLenum)i[4], p0); break;
    case IMG_COLOR_SUB_TABLE: CALL(glColorSubTable, (GLenum)i[0], i[1], i[2], (GLenum)i[3], (GLenum)i[4], p0); break;
    case IMG_CONVOLUTION_1D: CALL(glConvolutionFilter1D, (GLenum)i[0], (GLenum)i[1], i[2], (GLenum)i[3], (GLenum)i[4], p0); break;
    case IMG_CONVOLUTION_2D: CALL(glConvolutionFilter2D, (GLenum)i[0], (GLenum)i[1], i[2], i[3], (GLenum)i[4], (GLenum)i[5], p0); break;
    case IMG_SEPARABLE_2D: CALL(glSeparableFilter2D, (GLenum)i[0], (GLenum)i[1], i[2], i[3], (GLenum)i[4], (GLenum)i[5], p0, p1); break;
    case IMG_COMPRESSED_1D: CALL(glCompressedTexImage1D, (GLenum)i[0], i[1], (GLenum)i[2], i[3], i[4], i[5], p0); break;
    case IMG_COMPRESSED_2D: CALL(glCompressedTexImage2D, (GLenum)i[0], i[1], (GLenum)i[2], i[3], i[4], i[5], i[6], p0); break;
    case IMG_COMPRESSED_3D: CALL(glCompressedTexImage3D, (GLenum)i[0], i[1], (GLenum)i[2], i[3], i[4], i[5], i[6], i[7], p0); break;
    case IMG_COMPRESSED_SUB_1D: CALL(glCompressedTexSubImage1D, (GLenum)i[0], i[1], i[2], i[3], (GLenum)i[4], i[5], p0); break;
    case IMG_COMPRESSED_SUB_2D: CALL(glCompressedTexSubImage2D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], (GLenum)i[6], i[7], p0); break;
    case IMG_COMPRESSED_SUB_3D: CALL(glCompressedTexSubImage3D, (GLenum)i[0], i[1], i[2], i[3], i[4], i[5], i[6], i[7], (GLenum)i[8], i[9], p0); break;
    default: break;
    }
    ctx->unpack = saved;
}

/* Proxy targets are executed at once, never compiled (GL 1.5 §5.4). */
static bool is_proxy(GLenum target)
{
    return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
           target == GL_PROXY_TEXTURE_CUBE_MAP || target == GL_PROXY_COLOR_TABLE ||
           target == GL_PROXY_POST_CONVOLUTION_COLOR_TABLE || target == GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE;
}

/* Proxy commands run now; everything else may also run now under GL_COMPILE_AND_EXECUTE, which the
 * generated wrapper takes care of after the saver returns.  A proxy command must not run twice. */
#define SAVE_OR_RUN_PROXY(ctx, target, call) \
    do { if (is_proxy(target)) { if ((ctx)->dlist.mode == GL_COMPILE) { call; } return; } } while (0)

#define IMG(cmd, ...) (struct image_record){ .command = (cmd), .i = { __VA_ARGS__ } }

void dlist_save_glPolygonStipple(struct gl_context *ctx, const GLubyte *mask)
{
    const struct image_record r = IMG(IMG_POLYGON_STIPPLE, 0);
    save_image(ctx, &r, mask, image_extent(&ctx->unpack, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP), NULL, 0);
}

void dlist_save_glBitmap(struct gl_context *ctx, GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                         GLfloat xmove, GLfloat ymove, const GLubyte *bitmap)
{
    struct image_record r = IMG(IMG_BITMAP, width, height);
    r.f[0] = xorig; r.f[1] = yorig; r.f[2] = xmove; r.f[3] = ymove;
    save_image(ctx, &r, bitmap, image_extent(&ctx->unpack, width, height, 1, GL_COLOR_INDEX, GL_BITMAP), NULL, 0);
}

void dlist_save_glDrawPixels(struct gl_context *ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                             const GLvoid *pixels)
{
    const struct image_record r = IMG(IMG_DRAW_PIXELS, width, height, (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, height, 1, format, type), NULL, 0);
}

void dlist_save_glTexImage1D(struct gl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width,
                             GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glTexImage1D, target, level, internalformat, width, border, format, type, pixels));
    const struct image_record r = IMG(IMG_TEX_IMAGE_1D, (GLint)target, level, internalformat, width, border,
                                      (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, 1, 1, format, type), NULL, 0);
}

void dlist_save_glTexImage2D(struct gl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glTexImage2D, target, level, internalformat, width, height, border, format, type, pixels));
    const struct image_record r = IMG(IMG_TEX_IMAGE_2D, (GLint)target, level, internalformat, width, height, border,
                                      (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, height, 1, format, type), NULL, 0);
}

void dlist_save_glTexImage3D(struct gl_context *ctx, GLenum target, GLint level, GLint internalformat, GLsizei width,
                             GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid *pixels)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glTexImage3D, target, level, internalformat, width, height, depth, border, format, type, pixels));
    const struct image_record r = IMG(IMG_TEX_IMAGE_3D, (GLint)target, level, internalformat, width, height, depth,
                                      border, (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, height, depth, format, type), NULL, 0);
}

void dlist_save_glTexSubImage1D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset, GLsizei width,
                                GLenum format, GLenum type, const GLvoid *pixels)
{
    const struct image_record r = IMG(IMG_TEX_SUB_IMAGE_1D, (GLint)target, level, xoffset, width, (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, 1, 1, format, type), NULL, 0);
}

void dlist_save_glTexSubImage2D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid *pixels)
{
    const struct image_record r = IMG(IMG_TEX_SUB_IMAGE_2D, (GLint)target, level, xoffset, yoffset, width, height,
                                      (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, height, 1, format, type), NULL, 0);
}

void dlist_save_glTexSubImage3D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                const GLvoid *pixels)
{
    const struct image_record r = IMG(IMG_TEX_SUB_IMAGE_3D, (GLint)target, level, xoffset, yoffset, zoffset, width,
                                      height, depth, (GLint)format, (GLint)type);
    save_image(ctx, &r, pixels, image_extent(&ctx->unpack, width, height, depth, format, type), NULL, 0);
}

void dlist_save_glColorTable(struct gl_context *ctx, GLenum target, GLenum internalformat, GLsizei width,
                             GLenum format, GLenum type, const GLvoid *table)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glColorTable, target, internalformat, width, format, type, table));
    const struct image_record r = IMG(IMG_COLOR_TABLE, (GLint)target, (GLint)internalformat, width, (GLint)format, (GLint)type);
    save_image(ctx, &r, table, image_extent(&ctx->unpack, width, 1, 1, format, type), NULL, 0);
}

void dlist_save_glColorSubTable(struct gl_context *ctx, GLenum target, GLsizei start, GLsizei count, GLenum format,
                                GLenum type, const GLvoid *data)
{
    const struct image_record r = IMG(IMG_COLOR_SUB_TABLE, (GLint)target, start, count, (GLint)format, (GLint)type);
    save_image(ctx, &r, data, image_extent(&ctx->unpack, count, 1, 1, format, type), NULL, 0);
}

void dlist_save_glConvolutionFilter1D(struct gl_context *ctx, GLenum target, GLenum internalformat, GLsizei width,
                                      GLenum format, GLenum type, const GLvoid *image)
{
    const struct image_record r = IMG(IMG_CONVOLUTION_1D, (GLint)target, (GLint)internalformat, width, (GLint)format, (GLint)type);
    save_image(ctx, &r, image, image_extent(&ctx->unpack, width, 1, 1, format, type), NULL, 0);
}

void dlist_save_glConvolutionFilter2D(struct gl_context *ctx, GLenum target, GLenum internalformat, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const GLvoid *image)
{
    const struct image_record r = IMG(IMG_CONVOLUTION_2D, (GLint)target, (GLint)internalformat, width, height,
                                      (GLint)format, (GLint)type);
    save_image(ctx, &r, image, image_extent(&ctx->unpack, width, height, 1, format, type), NULL, 0);
}

void dlist_save_glSeparableFilter2D(struct gl_context *ctx, GLenum target, GLenum internalformat, GLsizei width,
                                    GLsizei height, GLenum format, GLenum type, const GLvoid *row, const GLvoid *column)
{
    const struct image_record r = IMG(IMG_SEPARABLE_2D, (GLint)target, (GLint)internalformat, width, height,
                                      (GLint)format, (GLint)type);
    save_image(ctx, &r, row, image_extent(&ctx->unpack, width, 1, 1, format, type), column,
               image_extent(&ctx->unpack, height, 1, 1, format, type));
}

void dlist_save_glCompressedTexImage1D(struct gl_context *ctx, GLenum target, GLint level, GLenum internalformat,
                                       GLsizei width, GLint border, GLsizei imageSize, const GLvoid *data)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glCompressedTexImage1D, target, level, internalformat, width, border, imageSize, data));
    const struct image_record r = IMG(IMG_COMPRESSED_1D, (GLint)target, level, (GLint)internalformat, width, border, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

void dlist_save_glCompressedTexImage2D(struct gl_context *ctx, GLenum target, GLint level, GLenum internalformat,
                                       GLsizei width, GLsizei height, GLint border, GLsizei imageSize, const GLvoid *data)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glCompressedTexImage2D, target, level, internalformat, width, height, border, imageSize, data));
    const struct image_record r = IMG(IMG_COMPRESSED_2D, (GLint)target, level, (GLint)internalformat, width, height,
                                      border, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

void dlist_save_glCompressedTexImage3D(struct gl_context *ctx, GLenum target, GLint level, GLenum internalformat,
                                       GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei imageSize,
                                       const GLvoid *data)
{
    SAVE_OR_RUN_PROXY(ctx, target, CALL(glCompressedTexImage3D, target, level, internalformat, width, height, depth, border, imageSize, data));
    const struct image_record r = IMG(IMG_COMPRESSED_3D, (GLint)target, level, (GLint)internalformat, width, height,
                                      depth, border, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

void dlist_save_glCompressedTexSubImage1D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset,
                                          GLsizei width, GLenum format, GLsizei imageSize, const GLvoid *data)
{
    const struct image_record r = IMG(IMG_COMPRESSED_SUB_1D, (GLint)target, level, xoffset, width, (GLint)format, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

void dlist_save_glCompressedTexSubImage2D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset,
                                          GLint yoffset, GLsizei width, GLsizei height, GLenum format,
                                          GLsizei imageSize, const GLvoid *data)
{
    const struct image_record r = IMG(IMG_COMPRESSED_SUB_2D, (GLint)target, level, xoffset, yoffset, width, height,
                                      (GLint)format, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

void dlist_save_glCompressedTexSubImage3D(struct gl_context *ctx, GLenum target, GLint level, GLint xoffset,
                                          GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth,
                                          GLenum format, GLsizei imageSize, const GLvoid *data)
{
    const struct image_record r = IMG(IMG_COMPRESSED_SUB_3D, (GLint)target, level, xoffset, yoffset, zoffset, width,
                                      height, depth, (GLint)format, imageSize);
    save_image(ctx, &r, data, imageSize > 0 ? (size_t)imageSize : 0, NULL, 0);
}

/* ---- evaluator maps -------------------------------------------------------------------------- */

struct map_record {
    GLenum target;
    int dims;                 /* 1 or 2 */
    int is_double;
    GLdouble u1, u2, v1, v2;
    GLint uorder, vorder;
    int components;           /* 0: target unknown, no points stored */
};

static int map_components(GLenum target)
{
    switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
    }
}

/* Copy the control points compactly (stride = components); invalid sizes record no points, and the
 * command raises its error when replayed. */
static void save_map(struct gl_context *ctx, struct map_record m, GLint ustride, GLint vstride, const void *points)
{
    const int k = map_components(m.target);
    const bool ok = points && k > 0 && m.uorder >= 1 && m.uorder <= 64 && m.vorder >= 1 && m.vorder <= 64 &&
                    ustride >= k && (m.dims == 1 || vstride >= k);
    m.components = ok ? k : 0;
    const size_t elem = m.is_double ? sizeof(GLdouble) : sizeof(GLfloat);
    const size_t n = ok ? (size_t)m.uorder * (size_t)m.vorder * (size_t)k : 0;
    unsigned char *rec = dlist_append(ctx, DLOP_MAP, sizeof(m), n * elem);
    if (!rec)
        return;
    memcpy(rec, &m, sizeof(m));
    unsigned char *dst = rec + dl_align(sizeof(m));
    for (GLint i = 0; ok && i < m.uorder; i++)
        for (GLint j = 0; j < m.vorder; j++)
            for (int c = 0; c < k; c++) {
                const size_t src_index = (size_t)i * (size_t)ustride + (size_t)j * (size_t)(m.dims == 2 ? vstride : 0) + (size_t)c;
                const size_t dst_index = ((size_t)i * (size_t)m.vorder + (size_t)j) * (size_t)k + (size_t)c;
                memcpy(dst + dst_index * elem, (const unsigned char *)points + src_index * elem, elem);
            }
}

void dlist_save_glMap1f(struct gl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                        const GLfloat *points)
{
    save_map(ctx, (struct map_record){ target, 1, 0, u1, u2, 0, 0, order, 1, 0 }, stride, 0, points);
}

void dlist_save_glMap1d(struct gl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                        const GLdouble *points)
{
    save_map(ctx, (struct map_record){ target, 1, 1, u1, u2, 0, 0, order, 1, 0 }, stride, 0, points);
}

void dlist_save_glMap2f(struct gl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                        GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{
    save_map(ctx, (struct map_record){ target, 2, 0, u1, u2, v1, v2, uorder, vorder, 0 }, ustride, vstride, points);
}

void dlist_save_glMap2d(struct gl_context *ctx, GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                        GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{
    save_map(ctx, (struct map_record){ target, 2, 1, u1, u2, v1, v2, uorder, vorder, 0 }, ustride, vstride, points);
}

static void replay_map(const struct map_record *m)
{
    const void *pts = m->components ? (const unsigned char *)m + dl_align(sizeof(*m)) : NULL;
    const GLint k = m->components ? m->components : 1;
    if (m->dims == 1) {
        if (m->is_double) CALL(glMap1d, m->target, m->u1, m->u2, k, m->uorder, pts);
        else CALL(glMap1f, m->target, (GLfloat)m->u1, (GLfloat)m->u2, k, m->uorder, pts);
    } else {
        if (m->is_double) CALL(glMap2d, m->target, m->u1, m->u2, k * m->vorder, m->uorder, m->v1, m->v2, k, m->vorder, pts);
        else CALL(glMap2f, m->target, (GLfloat)m->u1, (GLfloat)m->u2, k * m->vorder, m->uorder, (GLfloat)m->v1,
                     (GLfloat)m->v2, k, m->vorder, pts);
    }
}

/* ---- vertex-array draws ---------------------------------------------------------------------- */

struct array_vertex_record {
    struct current_attribs attribs;
    GLfloat pos[4];
};

void dlist_compile_array_draw(struct gl_context *ctx, GLenum mode, GLsizei count, const GLuint *indices, GLint first)
{
    const bool in_begin_end = mode == (GLenum)-1;   /* glArrayElement: one vertex, no Begin/End */
    if (!in_begin_end) {
        GLenum *m = (GLenum *)(void *)dlist_append(ctx, DLOP_ARRAY_BEGIN, sizeof(GLenum), 0);
        if (m)
            *m = mode;
    }
    arrays_resolve(ctx);
    for (GLsizei k = 0; k < count; k++) {
        struct array_vertex_record *v = (struct array_vertex_record *)(void *)
            dlist_append(ctx, DLOP_ARRAY_VERTEX, sizeof(struct array_vertex_record), 0);
        if (v)
            arrays_fetch(ctx, indices ? (GLint)indices[k] : first + k, &v->attribs, v->pos);
    }
    if (!in_begin_end)
        dlist_append(ctx, DLOP_ARRAY_END, 0, 0);
}

/* ---- replay ---------------------------------------------------------------------------------- */

void dlist_replay_custom(struct gl_context *ctx, int op, const unsigned char *rec)
{
    switch (op) {
    case DLOP_IMAGE_COMMAND:
        replay_image(ctx, (const struct image_record *)(const void *)rec);
        break;
    case DLOP_MAP:
        replay_map((const struct map_record *)(const void *)rec);
        break;
    case DLOP_ARRAY_BEGIN: {
        GLenum mode;
        memcpy(&mode, rec, sizeof(mode));
        glBegin(mode);
        break;
    }
    case DLOP_ARRAY_VERTEX: {
        const struct array_vertex_record *v = (const struct array_vertex_record *)(const void *)rec;
        if (!ctx->immediate.inside)
            break;
        ctx->current = v->attribs;
        immediate_emit_vertex(ctx, v->pos[0], v->pos[1], v->pos[2], v->pos[3]);
        break;
    }
    case DLOP_ARRAY_END:
        glEnd();
        break;
    default:
        break;
    }
}
