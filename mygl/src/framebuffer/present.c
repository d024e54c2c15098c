/*
 * present.c — the copy from mygl's own top-down RGBA8 buffer into the user's buffer, done only on
 * glFlush/glFinish after drawing (OSMesa's flush_front), honouring OSMESA_Y_UP and OSMESA_ROW_LENGTH.
 */
#include "framebuffer/present.h"
#include "context/context.h"
#include "framebuffer/deferred_clear.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Frames of at least this many bytes are presented with streaming stores (copy_streaming). */
enum { PRESENT_STREAMING_BYTES = 1 << 20 };

/* n bytes to the user's buffer with streaming (non-temporal) stores where 16-byte aligned: a large frame
 * is then written without first reading every line of the destination into the caches (present_flush
 * fences them).  The bytes are memcpy's. */
static void copy_streaming(uint8_t *dst, const uint8_t *src, size_t n)
{
#if defined(__SSE2__)
    size_t i = (16 - ((uintptr_t)dst & 15u)) & 15u;
    if (i > n)
        i = n;
    memcpy(dst, src, i);
    for (; i + 64 <= n; i += 64) {
        const __m128i a = _mm_loadu_si128((const __m128i *)(const void *)(src + i));
        const __m128i b = _mm_loadu_si128((const __m128i *)(const void *)(src + i + 16));
        const __m128i c = _mm_loadu_si128((const __m128i *)(const void *)(src + i + 32));
        const __m128i d = _mm_loadu_si128((const __m128i *)(const void *)(src + i + 48));
        _mm_stream_si128((__m128i *)(void *)(dst + i), a);
        _mm_stream_si128((__m128i *)(void *)(dst + i + 16), b);
        _mm_stream_si128((__m128i *)(void *)(dst + i + 32), c);
        _mm_stream_si128((__m128i *)(void *)(dst + i + 48), d);
    }
    for (; i + 16 <= n; i += 16)
        _mm_stream_si128((__m128i *)(void *)(dst + i), _mm_loadu_si128((const __m128i *)(const void *)(src + i)));
    memcpy(dst + i, src + i, n - i);
#else
    memcpy(dst, src, n);
#endif
}

static void write_row(uint8_t *dst, const uint8_t *src, int width, GLenum format, bool streaming)
{
    switch (format) {
    case OSMESA_RGBA:
        if (streaming)
            copy_streaming(dst, src, (size_t)width * 4);
        else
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

static int bytes_per_pixel(GLenum format, GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_SHORT:         return format == OSMESA_RGB ? 6 : 8;
    case GL_FLOAT:                  return format == OSMESA_RGB ? 12 : 16;
    case GL_UNSIGNED_SHORT_5_6_5:   return 2;
    default:                        return format == OSMESA_RGB ? 3 : 4;
    }
}

/* A wide buffer's row (color_wide.c).  OSMesa maps RGBA, BGRA and ARGB alike to R16G16B16A16 or
 * R32G32B32A32 (measured: the three give identical user buffers, red first), RGB to 3 channels. */
static void write_wide_row(uint8_t *dst, const struct framebuffer *fb, int fb_row, int width, GLenum format)
{
    const int channels = format == OSMESA_RGB ? 3 : 4;
    const size_t first = (size_t)fb_row * (size_t)fb->width;
    switch (fb->color_type) {
    case FB_COLOR_UNORM16: {
        const uint16_t *src = (const uint16_t *)fb->wide + first * 4;
        for (int x = 0; x < width; x++, src += 4, dst += (size_t)channels * 2)
            memcpy(dst, src, (size_t)channels * 2);
        break;
    }
    case FB_COLOR_FLOAT32: {
        const float *src = (const float *)fb->wide + first * 4;
        for (int x = 0; x < width; x++, src += 4, dst += (size_t)channels * 4)
            memcpy(dst, src, (size_t)channels * 4);
        break;
    }
    case FB_COLOR_B5G6R5:
        memcpy(dst, (const uint16_t *)fb->wide + first, (size_t)width * 2);
        break;
    default:
        break;
    }
}

bool present_depth_copy(struct gl_context *ctx)
{
    struct framebuffer *fb = &ctx->fb;
    if (!fb->depth)
        return false;
    framebuffer_resolve(fb);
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

/* The row of the clear colour that owed columns are written from, in pieces of at most this many pixels. */
enum { PRESENT_CLEAR_ROW = 256 };

/* A row still owing the deferred colour clear (deferred_clear.h), from a row of the clear colour. */
static void write_clear_row(uint8_t *dst, int width, GLenum format, bool streaming, const uint8_t *clear_row)
{
    const size_t dst_bpp = format == OSMESA_RGB ? 3 : 4;
    for (int x = 0; x < width; x += PRESENT_CLEAR_ROW)
        write_row(dst + (size_t)x * dst_bpp, clear_row, width - x < PRESENT_CLEAR_ROW ? width - x : PRESENT_CLEAR_ROW,
                  format, streaming);
}

/* What present_band needs: the user's buffer and how the rows go there. */
struct present_job {
    const struct framebuffer *fb;
    const struct osmesa_binding *b;
    int width, height;             /* the part of the user's buffer written */
    size_t stride;
    bool streaming;
    bool pending;                  /* rows may still owe the colour clear */
    uint32_t clear_row[PRESENT_CLEAR_ROW];
};

/* The rows of framebuffer band `band` (FB_BAND_ROWS) that go to the user's buffer. */
static void present_band(void *arg, int band)
{
    const struct present_job *j = arg;
    const struct framebuffer *fb = j->fb;
    const struct osmesa_binding *b = j->b;
    const int first = fb->height - j->height;   /* the top framebuffer row that is presented */
    const int y0 = band * FB_BAND_ROWS < first ? first : band * FB_BAND_ROWS;
    const int y1 = band * FB_BAND_ROWS + FB_BAND_ROWS < fb->height ? band * FB_BAND_ROWS + FB_BAND_ROWS : fb->height;
    for (int y = y1 - 1; y >= y0; y--) {   /* bottom up: top down made 640x480 gears 5 % slower */
        const int gl_row = fb->height - 1 - y;
        const uint8_t *src = fb->color + (size_t)y * fb->width * 4;
        const int dst_row = b->y_up ? gl_row : j->height - 1 - gl_row;
        uint8_t *dst = (uint8_t *)b->buffer + (size_t)dst_row * j->stride;
        if (fb->color_type != FB_COLOR_UNORM8)
            write_wide_row(dst, fb, y, j->width, b->format);
        else if (j->pending && (fb->row_owes[y] & FB_PENDING_COLOR))
            write_clear_row(dst, j->width, b->format, j->streaming, (const uint8_t *)j->clear_row);
        else
            write_row(dst, src, j->width, b->format, j->streaming);
    }
}

/* After a thread's last band. */
static void present_done(void *arg)
{
    const struct present_job *j = arg;
#if defined(__SSE2__)
    if (j->streaming)
        _mm_sfence();   /* the streaming stores are visible before glFinish returns */
#else
    (void)j;
#endif
}

/* The colour buffer to the user's buffer, after the binned triangles are drawn: by the threads that draw
 * them when there are any, band by band (framebuffer_sync_draws_then), else here. */
static void present_color(struct gl_context *ctx)
{
    const struct osmesa_binding *b = &ctx->osmesa;
    struct framebuffer *fb = &ctx->fb;
    struct present_job job;
    job.fb = fb;
    job.b = b;
    job.width = b->width < fb->width ? b->width : fb->width;
    job.height = b->height < fb->height ? b->height : fb->height;
    job.stride = (size_t)(b->row_length ? b->row_length : b->width) * bytes_per_pixel(b->format, b->type);
    /* Streaming stores once the frame is larger than the caches would hold with the buffers
     * rendered into (measured: 640x480 gears and 1024x1024 fill gain, a 256x256 cube does not). */
    job.streaming = (size_t)job.width * (size_t)job.height * 4u >= PRESENT_STREAMING_BYTES;
    /* Drawing the binned triangles stores no owed row it does not draw into, and clears none. */
    job.pending = fb->pending_any && fb->color_type == FB_COLOR_UNORM8;
    if (job.pending)
        for (int i = 0; i < PRESENT_CLEAR_ROW; i++)
            job.clear_row[i] = fb->pending_color;
    const struct fb_band_job then = { present_band, present_done, &job };
    if (!framebuffer_sync_draws_then(fb, &then)) {
        for (int band = (fb->height - 1) / FB_BAND_ROWS; band >= 0; band--)
            present_band(&job, band);
        present_done(&job);
    }
}

void present_flush(struct gl_context *ctx)
{
    immediate_flush(ctx);
    const bool needed = ctx->fb_needs_flush;
    ctx->fb_needs_flush = false;
    if (needed && ctx->osmesa.buffer && ctx->fb.color)
        present_color(ctx);
    else
        framebuffer_sync_draws(&ctx->fb);
    if (needed && ctx->osmesa.depth_copy)
        present_depth_copy(ctx);
}
