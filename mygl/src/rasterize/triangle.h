/*
 * triangle.h — triangle rasterisation as llvmpipe does it (llvmpipe-facts §3-§4): 8-bit sub-pixel
 * snapping with round-to-nearest-even, 64-bit edge functions with the bottom-left fill rule in the
 * y-down framebuffer, and attribute planes in float evaluated at each pixel.
 */
#ifndef MYGL_TRIANGLE_H
#define MYGL_TRIANGLE_H

#include "vertex/vertex.h"

#include <stdbool.h>

struct gl_context;

/* An attribute plane: a(X, Y) = dady*Y + (dadx*X + a0) at integer pixel (X, Y), y-down. */
struct plane {
    float a0, dadx, dady;
};

static inline float plane_eval(const struct plane *p, float x, float y)
{
    return p->dady * y + (p->dadx * x + p->a0);
}

/* Rasterise a triangle whose vertices carry window positions (y-down) and varyings, in setup order.
 * `provoking` supplies the colours under GL_FLAT (for a clipped triangle: the original one's). */
void raster_triangle(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                     const struct vertex *v2, const struct vertex *provoking);

/* The pixels a triangle covers, without any GL state (no culling, offset, stipple or shading): for
 * the quads llvmpipe draws glDrawPixels/glCopyPixels with under glPixelZoom (pixel/pixel_zoom.c).
 * Vertex order as setup receives it, last vertex provoking.  planes[k] becomes the plane of
 * vary[slots[k]] (no 1/w: the quads have w = 1); then run(data, y, x0, x1) gets every covered run,
 * y-down, x0..x1 inclusive, while the planes are valid.  False if nothing is covered. */
bool raster_triangle_cover(int fb_width, int fb_height, const struct vertex *v0, const struct vertex *v1,
                           const struct vertex *v2, int nslots, const int *slots, struct plane *planes,
                           void (*run)(void *data, int y, int x0, int x1), void *data);

#endif
