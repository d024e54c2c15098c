/* pixel_path.h — fragments made by glDrawPixels, glBitmap and glCopyPixels (pixel_draw.c). */
#ifndef MYGL_PIXEL_PATH_H
#define MYGL_PIXEL_PATH_H

#include <GL/gl.h>
#include <stdbool.h>

struct gl_context;

/* Send one run of fragments on GL row gl_y (y up), columns x .. x+count-1 (clipped to the buffer),
 * through the fragment pipeline.  rgba: 4 floats per fragment, or NULL for the raster colour;
 * depth: one window z per fragment, or NULL for the raster z; keep: NULL or 0/1 per fragment. */
void pixel_emit_run(struct gl_context *ctx, int x, int gl_y, int count, const float *rgba,
                    const float *depth, const unsigned char *keep);

/* Draw the bitmaps waiting in the bitmap cache (bitmap.c); every draw, clear, read, accum and flush
 * calls it first. */
void bitmap_cache_flush(struct gl_context *ctx);

/* Colour scale/bias and GL_MAP_COLOR on RGBA floats (pixel_transfer.c). */
bool pixel_transfer_active(const struct gl_context *ctx);
void pixel_transfer_rgba(const struct gl_context *ctx, float *rgba, int n);
float pixel_transfer_depth(const struct gl_context *ctx, float z);

#endif
