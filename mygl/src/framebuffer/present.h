/* present.h — copying mygl's buffers out to the user's memory (glFlush/glFinish, OSMesaGetDepthBuffer). */
#ifndef MYGL_PRESENT_H
#define MYGL_PRESENT_H

#include <stdbool.h>

struct gl_context;

/* Finish pending drawing and, if anything was drawn or cleared since the last copy, write the colour
 * buffer to the user's buffer in its format, row order and row length, and refresh the depth copy. */
void present_flush(struct gl_context *ctx);

/* (Re)build OSMesaGetDepthBuffer's private copy of the depth buffer, bottom row first. */
bool present_depth_copy(struct gl_context *ctx);

#endif
