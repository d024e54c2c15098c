/* pixel_zoom.h — where a zoomed glDrawPixels/glCopyPixels image lands (pixel_zoom.c). */
#ifndef MYGL_PIXEL_ZOOM_H
#define MYGL_PIXEL_ZOOM_H

#include <stdbool.h>

struct gl_context;

/* One run of covered pixels on GL row gl_y (y up), columns x .. x+n-1, with the image column and row
 * each takes. */
typedef void (*pixel_zoom_run_fn)(void *data, int gl_y, int x, int n, const int *src_i, const int *src_j);

/* Every pixel a width x height image drawn at window (x, y) under the current glPixelZoom covers, in
 * the order llvmpipe draws them.  top_down: the texture llvmpipe samples holds the image's rows top
 * first (glCopyPixels), which changes how its t coordinate rounds. */
void pixel_zoom_runs(struct gl_context *ctx, int x, int y, int width, int height, bool top_down,
                     pixel_zoom_run_fn emit, void *data);

#endif
