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
 * glPixelZoom other than (1, 1): llvmpipe draws a textured quad; pixel_zoom.c says which pixels it
 * covers and which image pixel each takes.
 */
#include "pixel/pixel_path.h"
#include "pixel/pixel_zoom.h"
#include "context/context.h"
#include "fragment/fragment.h"
#include "framebuffer/deferred_clear.h"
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

/* Gather one run of image pixels (image column src_i[k], row src_j[k] for fragment k) and send it. */
struct image_run {
    struct gl_context *ctx;
    const struct image *im;
    float *rgba, *depth;
    GLuint *index;
};

static void image_run_emit(void *data, int gl_y, int x, int n, const int *src_i, const int *src_j)
{
    struct image_run *r = data;
    const struct image *im = r->im;
    for (int c = 0; c < n; c++) {
        const size_t s = (size_t)src_j[c] * (size_t)im->width + (size_t)src_i[c];
        if (im->kind == IMAGE_COLOR)
            memcpy(r->rgba + (size_t)c * 4, im->rgba + s * 4, 4 * sizeof(float));
        else if (im->kind == IMAGE_DEPTH)
            r->depth[c] = im->depth[s];
        else
            r->index[c] = im->index[s];
    }
    if (im->kind == IMAGE_COLOR)
        pixel_emit_run(r->ctx, x, gl_y, n, r->rgba, NULL, NULL);
    else if (im->kind == IMAGE_DEPTH)
        pixel_emit_run(r->ctx, x, gl_y, n, NULL, r->depth, NULL);
    else
        stencil_run(r->ctx, x, gl_y, n, r->index);
}

static void draw_image(struct gl_context *ctx, int x, int y, const struct image *im, bool top_down)
{
    const int w = im->width, h = im->height;
    if (ctx->ops.zoom_x != 1.0f || ctx->ops.zoom_y != 1.0f) {
        /* zoomed: the pixels of llvmpipe's textured quad, in runs of at most SPAN_MAX */
        float rgba[SPAN_MAX * 4], depth[SPAN_MAX];
        GLuint index[SPAN_MAX];
        struct image_run r = { ctx, im, rgba, depth, index };
        pixel_zoom_runs(ctx, x, y, w, h, top_down, image_run_emit, &r);
        return;
    }
    /* image pixel (i, j) at (x + i, y + j) */
    int *cols = malloc((size_t)w * sizeof(int));
    if (!cols) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (int i = 0; i < w; i++)
        cols[i] = i;
    struct image_run r = { ctx, im, NULL, NULL, NULL };
    if (im->kind == IMAGE_COLOR)
        r.rgba = malloc((size_t)w * 4 * sizeof(float));
    else if (im->kind == IMAGE_DEPTH)
        r.depth = malloc((size_t)w * sizeof(float));
    else
        r.index = malloc((size_t)w * sizeof(GLuint));
    int *rows = malloc((size_t)w * sizeof(int));
    if ((r.rgba || r.depth || r.index) && rows) {
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++)
                rows[i] = j;
            image_run_emit(&r, y + j, x, w, cols, rows);
        }
    } else {
        gl_error(ctx, GL_OUT_OF_MEMORY);
    }
    free(r.rgba);
    free(r.depth);
    free(r.index);
    free(rows);
    free(cols);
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
    framebuffer_resolve(&ctx->fb);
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
    draw_image(ctx, round_half_away(ctx->ops.raster.win[0]), round_half_away(ctx->ops.raster.win[1]), &im, false);
    free(im.rgba);
    free(im.depth);
    free(im.index);
}

/* llvmpipe's blit: the bytes go straight into the colour buffer, inside the scissor box; the colour
 * mask, stencil and depth (a GL_NEVER test) do not apply (measured). */
static void blit_color(struct gl_context *ctx, int x, int y, const struct image *im)
{
    struct framebuffer *fb = &ctx->fb;
    int r[4];
    fragment_scissor_rect(ctx, r);
    for (int j = 0; j < im->height; j++) {
        const int gl_y = y + j, row = fb->height - 1 - gl_y;
        if (gl_y < 0 || gl_y >= fb->height || row < r[1] || row >= r[3])
            continue;
        for (int i = 0; i < im->width; i++) {
            const int px = x + i;
            if (px < 0 || px >= fb->width || px < r[0] || px >= r[2])
                continue;
            const float *src = im->rgba + ((size_t)j * (size_t)im->width + (size_t)i) * 4;
            uint8_t *dst = fb->color + ((size_t)row * (size_t)fb->width + (size_t)px) * 4;
            for (int c = 0; c < 4; c++)
                dst[c] = (uint8_t)lrintf(src[c] * 255.0f);   /* the bytes read, unchanged */
        }
    }
    ctx->fb_needs_flush = true;
}

/* Whether llvmpipe copies with a blit rather than its textured quad (measured with sources partly
 * outside the buffer, docs/llvmpipe-measured.md): colour only, unzoomed, and no blending, alpha test,
 * depth test (but GL_NEVER), fog, logic op other than GL_COPY, occlusion query or pixel transfer. */
static bool copy_pixels_blits(const struct gl_context *ctx, GLenum type)
{
    const struct fragops_state *o = &ctx->ops;
    return type == GL_COLOR && o->zoom_x == 1.0f && o->zoom_y == 1.0f && !o->blend && !o->alpha_test &&
           !(ctx->fragment.depth_test && ctx->fragment.depth_func != GL_NEVER) && !ctx->fog.enabled &&
           !(o->color_logic_op && o->logic_op != GL_COPY) && ctx->queries.active == 0 &&
           !pixel_transfer_active(ctx);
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
    framebuffer_resolve(fb);
    polygon_stipple_validate(ctx);
    /* Read the whole source first (it may overlap the destination).  On llvmpipe's blit path the
     * pixels outside the buffer are dropped: the source rectangle is clipped to the buffer and the
     * destination moves with it.  On its textured-quad path the source goes into a texture of the full
     * size whose texels outside the buffer read as zero (measured), all of it drawn at the raster
     * position. */
    const bool quad = !copy_pixels_blits(ctx, type);
    int x0 = srcx, y0 = srcy, x1 = srcx + width, y1 = srcy + height;
    int dx = round_half_away(ctx->ops.raster.win[0]), dy = round_half_away(ctx->ops.raster.win[1]);
    if (!quad) {
        if (x0 < 0) { dx += -x0; x0 = 0; }
        if (y0 < 0) { dy += -y0; y0 = 0; }
        if (x1 > fb->width) x1 = fb->width;
        if (y1 > fb->height) y1 = fb->height;
        if (x0 >= x1 || y0 >= y1)
            return;
    } else if (x1 <= 0 || y1 <= 0 || x0 >= fb->width || y0 >= fb->height) {
        return;   /* nothing of the source is in the buffer: Mesa draws nothing */
    }
    const int w = x1 - x0, h = y1 - y0;
    struct image im = { IMAGE_COLOR, w, h, NULL, NULL, NULL };
    const size_t n = (size_t)w * (size_t)h;
    if (type == GL_COLOR) im.rgba = calloc(n * 4, sizeof(float));
    else if (type == GL_DEPTH) { im.kind = IMAGE_DEPTH; im.depth = calloc(n, sizeof(float)); }
    else { im.kind = IMAGE_STENCIL; im.index = calloc(n, sizeof(GLuint)); }
    if (!im.rgba && !im.depth && !im.index) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (int j = 0; j < h; j++) {
        const int sy = y0 + j;
        const size_t row = (size_t)(fb->height - 1 - sy) * (size_t)fb->width;
        for (int i = 0; i < w; i++) {
            const int sx = x0 + i;
            if (sx < 0 || sx >= fb->width || sy < 0 || sy >= fb->height)
                continue;   /* quad path only: stays zero */
            const size_t s = row + (size_t)sx, d = (size_t)j * (size_t)w + (size_t)i;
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
    if (quad) {
        ctx->texture.copy_pixels = true;   /* glCopyPixels fragments are not textured (measured) */
        draw_image(ctx, dx, dy, &im, true);
        ctx->texture.copy_pixels = false;
    } else {
        blit_color(ctx, dx, dy, &im);
    }
    free(im.rgba);
    free(im.depth);
    free(im.index);
}
