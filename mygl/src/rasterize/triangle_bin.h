/*
 * triangle_bin.h — with several rasterizer threads, small triangles on the direct path are kept in a bin
 * and set up and drawn by the threads together, each band of rows by one thread, in submission order
 * (triangle_bin.c).  The bin is drawn by framebuffer_sync_draws (framebuffer.h) before anything else
 * reads or writes the buffers.
 */
#ifndef MYGL_TRIANGLE_BIN_H
#define MYGL_TRIANGLE_BIN_H

#include <stdbool.h>
#include <stdint.h>

struct gl_context;
struct tri_geometry;

/* Keep a snapped, culled direct-path triangle (g: positions and colours; area: its signed area) in the
 * context's bin; false to draw it now (it is split on its own, or there is no memory for the bin). */
bool tri_bin_add(struct gl_context *ctx, const struct tri_geometry *g, int64_t area, const float *provoking_color,
                 bool constant);

/* Free the context's bin (context destruction, after framebuffer_free drew it). */
void raster_triangle_bin_free(struct gl_context *ctx);

#endif
