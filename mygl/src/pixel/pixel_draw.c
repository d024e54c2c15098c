/*
 * pixel_draw.c — glDrawPixels and glCopyPixels (llvmpipe-texture-facts §9; measured additions in
 * docs/llvmpipe-measured.md).
 *
 * The origin is (lroundf(raster x), lroundf(raster y)); image pixel (i, j), row 0 at the bottom, lands
 * at (x+i, y+j), clipped to the buffer.  Every pixel becomes a real fragment (scissor, alpha, stencil,
 * depth, blending, logic op and masks apply), with the raster z unless the image is depth.
 *   GL_DEPTH_COMPONENT: the fragments carry the image depth and the raster colour, and take the normal
 *     depth test (measured).
 *   GL_STENCIL_INDEX: llvmpipe exports stencil from the shader: scissor and the stencil write mask
 *     apply, colour and depth are untouched (measured).
 * glPixelZoom: llvmpipe draws a textured quad over x in [x, x + w*zx] and, in GL rows, y from
 * (int)(y + h*zy) - h*zy to (int)(y + h*zy); a pixel is covered if its centre is inside (left/bottom
 * edges inclusive) and takes texel floor((centre - edge)/zoom).  Exact for integer zooms; non-integer
 * zooms differ from llvmpipe in about 2% of pixels (its quad goes through clip space and 1/256
 * snapping; see docs/llvmpipe-measured.md).
 */
#include "pixel/pixel_path.h"
#include "context/context.h"
#include "fragment/fragment.h"
#include "framebuffer/pixel_unpack.h"
#include "framebuffer/read_pixels.h"
#include "rasterize/polygon_stipple.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void pixel_emit_run(struct gl_context *ctx, int x, int gl_y, int count, const float *rgba,
                    const float *depth, const unsigned char *keep)
{
    const struct framebuffer *fb = &ctx->fb;
    if (gl_y < 0 || gl_y >= fb->height)
        return;
    int skip = 0;
    if (x < 0) {
        skip = -x;
        x = 0;
    }
    if (x + (count - skip) > fb->width)
        count = fb->width - x + skip;
    struct span *sp = ctx->span;
    const struct raster_pos *rp = &ctx->ops.raster;
    for (int start = skip; start < count; start += SPAN_MAX) {
        const int n = (count - start) < SPAN_MAX ? (count - start) : SPAN_MAX;
        sp->x = x + (start - skip);
        sp->y = fb->height - 1 - gl_y;
        sp->count = n;
        sp->front_facing = true;
        sp->stipple = false;
        sp->vary_mask = VARYMASK_COLOR0;
        for (int i = 0; i < n; i++) {
            const int k = start + i;
            sp->live[i] = keep ? keep[k] : 1;
            const float z = depth ? depth[k] : rp->win[2];
            sp->z[i] = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
            for (int c = 0; c < 4; c++)
                sp->attr[VARY_COLOR0 + c][i] = rgba ? rgba[(size_t)k * 4 + c] : rp->color[c];
        }
        /* DrawPixels and Bitmap fragments are textured with the raster texcoord (texture-facts §9) */
        texture_span_raster_coords(ctx, sp, rp->texcoord);
        fragment_process_span(ctx, sp);
    }
    ctx->fb_needs_flush = true;
}

/* Write stencil values as llvmpipe's stencil export does: scissor and write mask apply. */
static void stencil_run(struct gl_context *ctx, int x, int gl_y, int count, const GLuint *values)
{
    struct framebuffer *fb = &ctx->fb;
    if (gl_y < 0 || gl_y >= fb->height || !fb->stencil)
        return;
    int r[4];
    fragment_scissor_rect(ctx, r);
    const int y = fb->height - 1 - gl_y;
    if (y < r[1] || y >= r[3])
        return;
    const unsigned wmask = ctx->ops.stencil[0].write_mask & 0xffu;
    uint8_t *row = fb->stencil + (size_t)y * (size_t)fb->width;
    for (int i = 0; i < count; i++) {
        const int px = x + i;
        if (px < r[0] || px >= r[2])
            continue;
        const unsigned v = values[i] & 0xffu;
        row[px] = (uint8_t)((v & wmask) | (row[px] & ~wmask));
    }
    ctx->fb_needs_flush = true;
}

/* An image in one of three kinds, row 0 at the bottom. */
enum image_kind { IMAGE_COLOR, IMAGE_DEPTH, IMAGE_STENCIL };

struct image {
    enum image_kind kind;
    int width, height;
    float *rgba;      /* IMAGE_COLOR: 4 floats per pixel */
    float *depth;     /* IMAGE_DEPTH */
    GLuint *index;    /* IMAGE_STENCIL */
};

/* The destination columns (or rows) [first, last] covered by a zoomed extent starting at `origin`,
 * and the source index of each; returns the count (0 if none). */
static int zoom_map(float origin, int size, float zoom, int limit, int *first, int **src)
{
    const float a = origin, b = origin + (float)size * zoom;
    const float lo = a < b ? a : b, hi = a < b ? b : a;
    int p0 = (int)ceilf(lo - 0.5f), p1 = (int)ceilf(hi - 0.5f) - 1;   /* lo <= p + 0.5 < hi */
    if (p0 < 0) p0 = 0;
    if (p1 > limit - 1) p1 = limit - 1;
    if (p1 < p0)
        return 0;
    const int n = p1 - p0 + 1;
    int *map = malloc((size_t)n * sizeof(int));
    if (!map)
        return 0;
    for (int k = 0; k < n; k++) {
        const float c = (float)(p0 + k) + 0.5f;
        int t = (int)floorf((c - a) / zoom);
        if (t < 0) t = 0;
        if (t > size - 1) t = size - 1;
        map[k] = t;
    }
    *first = p0;
    *src = map;
    return n;
}

static void draw_image(struct gl_context *ctx, int x, int y, const struct image *im)
{
    const float zx = ctx->ops.zoom_x, zy = ctx->ops.zoom_y;
    const struct framebuffer *fb = &ctx->fb;
    const int w = im->width, h = im->height;
    int col0, row0, *cols = NULL, *rows = NULL;
    int ncols, nrows;
    if (zx == 1.0f && zy == 1.0f) {
        ncols = w;
        col0 = x;
        nrows = h;
        row0 = y;
    } else {
        ncols = zoom_map((float)x, w, zx, fb->width, &col0, &cols);
        /* llvmpipe's quad top edge is the truncated float top edge (llvmpipe-texture-facts §9) */
        float ybase = (float)y;
        if (zy > 0.0f)
            ybase = (float)(int)((float)y + (float)h * zy) - (float)h * zy;
        nrows = zoom_map(ybase, h, zy, fb->height, &row0, &rows);
        if (!ncols || !nrows) {
            free(cols);
            free(rows);
            return;
        }
    }
    float *rgba = NULL, *depth = NULL;
    GLuint *index = NULL;
    if (im->kind == IMAGE_COLOR)
        rgba = malloc((size_t)ncols * 4 * sizeof(float));
    else if (im->kind == IMAGE_DEPTH)
        depth = malloc((size_t)ncols * sizeof(float));
    else
        index = malloc((size_t)ncols * sizeof(GLuint));
    if (rgba || depth || index) {
        for (int r = 0; r < nrows; r++) {
            const int j = rows ? rows[r] : r;
            for (int c = 0; c < ncols; c++) {
                const int i = cols ? cols[c] : c;
                const size_t s = (size_t)j * (size_t)w + (size_t)i;
                if (rgba)
                    memcpy(rgba + (size_t)c * 4, im->rgba + s * 4, 4 * sizeof(float));
                else if (depth)
                    depth[c] = im->depth[s];
                else
                    index[c] = im->index[s];
            }
            if (im->kind == IMAGE_COLOR)
                pixel_emit_run(ctx, col0, row0 + r, ncols, rgba, NULL, NULL);
            else if (im->kind == IMAGE_DEPTH)
                pixel_emit_run(ctx, col0, row0 + r, ncols, NULL, depth, NULL);
            else
                stencil_run(ctx, col0, row0 + r, ncols, index);
        }
    }
    free(rgba);
    free(depth);
    free(index);
    free(cols);
    free(rows);
}

static int round_half_away(float v)
{
    return (int)lroundf(v);
}

GLAPI void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   const GLvoid *pixels)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct pixel_unpack u;
    const GLenum err = pixel_unpack_init(&u, &ctx->unpack, width, height, format, type, pixels);
    if (err != GL_NO_ERROR) {
        gl_error(ctx, err);
        return;
    }
    if ((format == GL_DEPTH_COMPONENT && !ctx->fb.depth && ctx->fb.color) ||
        (format == GL_STENCIL_INDEX && !ctx->fb.stencil && ctx->fb.color)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    if (!ctx->fb.color || !ctx->ops.raster.valid || width == 0 || height == 0 || !pixels)
        return;
    bitmap_cache_flush(ctx);
    polygon_stipple_validate(ctx);
    struct image im = { IMAGE_COLOR, width, height, NULL, NULL, NULL };
    const size_t n = (size_t)width * (size_t)height;
    if (format == GL_DEPTH_COMPONENT) {
        im.kind = IMAGE_DEPTH;
        im.depth = malloc(n * sizeof(float));
        if (!im.depth) { gl_error(ctx, GL_OUT_OF_MEMORY); return; }
        for (int j = 0; j < height; j++) {
            float *row = im.depth + (size_t)j * (size_t)width;
            pixel_unpack_row_depth(&u, j, row);
            for (int i = 0; i < width; i++)
                row[i] = pixel_transfer_depth(ctx, row[i]);
        }
    } else if (format == GL_STENCIL_INDEX) {
        im.kind = IMAGE_STENCIL;
        im.index = malloc(n * sizeof(GLuint));
        if (!im.index) { gl_error(ctx, GL_OUT_OF_MEMORY); return; }
        for (int j = 0; j < height; j++) {
            GLuint *row = im.index + (size_t)j * (size_t)width;
            pixel_unpack_row_index(&u, j, row);
            for (int i = 0; i < width; i++)
                row[i] = pixel_stencil_transfer(ctx, row[i]);
        }
    } else {
        im.rgba = malloc(n * 4 * sizeof(float));
        if (!im.rgba) { gl_error(ctx, GL_OUT_OF_MEMORY); return; }
        for (int j = 0; j < height; j++) {
            float *row = im.rgba + (size_t)j * (size_t)width * 4;
            pixel_unpack_row_rgba(&u, j, row);
            if (pixel_transfer_active(ctx))
                pixel_transfer_rgba(ctx, row, width);
        }
    }
    draw_image(ctx, round_half_away(ctx->ops.raster.win[0]), round_half_away(ctx->ops.raster.win[1]), &im);
    free(im.rgba);
    free(im.depth);
    free(im.index);
}

GLAPI void GLAPIENTRY glCopyPixels(GLint srcx, GLint srcy, GLsizei width, GLsizei height, GLenum type)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct framebuffer *fb = &ctx->fb;
    if ((type == GL_DEPTH && !fb->depth && fb->color) || (type == GL_STENCIL && !fb->stencil && fb->color)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    if (!fb->color || !ctx->ops.raster.valid || width == 0 || height == 0)
        return;
    bitmap_cache_flush(ctx);
    polygon_stipple_validate(ctx);
    /* Read the whole source first (it may overlap the destination); pixels outside the buffer are
     * dropped, as Mesa clips the source rectangle to the buffer and moves the destination with it. */
    int x0 = srcx, y0 = srcy, x1 = srcx + width, y1 = srcy + height;
    int dx = round_half_away(ctx->ops.raster.win[0]), dy = round_half_away(ctx->ops.raster.win[1]);
    if (x0 < 0) { dx += (int)((-x0) * 1); x0 = 0; }
    if (y0 < 0) { dy += -y0; y0 = 0; }
    if (x1 > fb->width) x1 = fb->width;
    if (y1 > fb->height) y1 = fb->height;
    if (x0 >= x1 || y0 >= y1)
        return;
    const int w = x1 - x0, h = y1 - y0;
    struct image im = { IMAGE_COLOR, w, h, NULL, NULL, NULL };
    const size_t n = (size_t)w * (size_t)h;
    if (type == GL_COLOR) im.rgba = malloc(n * 4 * sizeof(float));
    else if (type == GL_DEPTH) { im.kind = IMAGE_DEPTH; im.depth = malloc(n * sizeof(float)); }
    else { im.kind = IMAGE_STENCIL; im.index = malloc(n * sizeof(GLuint)); }
    if (!im.rgba && !im.depth && !im.index) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (int j = 0; j < h; j++) {
        const size_t row = (size_t)(fb->height - 1 - (y0 + j)) * (size_t)fb->width;
        for (int i = 0; i < w; i++) {
            const size_t s = row + (size_t)(x0 + i), d = (size_t)j * (size_t)w + (size_t)i;
            if (type == GL_COLOR) {
                for (int c = 0; c < 4; c++)
                    im.rgba[d * 4 + c] = (float)fb->color[s * 4 + c] * (1.0f / 255.0f);
            } else if (type == GL_DEPTH) {
                const uint32_t z = fb->depth[s];
                im.depth[d] = pixel_transfer_depth(
                    ctx, fb->depth_bits == 16 ? (float)z * (1.0f / 65535.0f) : (float)((double)z * (1.0 / 16777215.0)));
            } else {
                im.index[d] = pixel_stencil_transfer(ctx, fb->stencil[s]);
            }
        }
        if (type == GL_COLOR && pixel_transfer_active(ctx))
            pixel_transfer_rgba(ctx, im.rgba + (size_t)j * (size_t)w * 4, w);
    }
    ctx->texture.copy_pixels = true;   /* glCopyPixels fragments are not textured (measured) */
    draw_image(ctx, dx, dy, &im);
    ctx->texture.copy_pixels = false;
    free(im.rgba);
    free(im.depth);
    free(im.index);
}
