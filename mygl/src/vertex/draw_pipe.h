/*
 * draw_pipe.h — points, lines and (when llvmpipe would use it) the draw module's primitive
 * pipeline for triangles: clip, cull by the float determinant, unfilled polygon modes with edge
 * flags, line stipple, smooth points and lines (draw_pipe_*.c; llvmpipe-fragment-facts §4, §8).
 */
#ifndef MYGL_DRAW_PIPE_H
#define MYGL_DRAW_PIPE_H

#include <GL/gl.h>
#include <stdbool.h>

#include "vertex/vertex.h"

struct gl_context;

enum { SMOOTH_NONE = 0, SMOOTH_POINT = 1, SMOOTH_LINE = 2 };

/* True when this primitive type goes through draw_pipe_prim rather than the triangle setup path:
 * points and lines always, triangles when the state needs llvmpipe's draw pipeline. */
bool draw_pipe_takes(const struct gl_context *ctx, GLenum mode);

/* Decompose and draw one primitive of n vertices (already through the vertex stage). */
void draw_pipe_prim(struct gl_context *ctx, GLenum mode, const struct vertex *v, int n);

/* Smooth points and lines (smooth.c): two triangles each, with alpha coverage. */
void smooth_point(struct gl_context *ctx, const struct vertex *v);
void smooth_line(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1);

#endif
