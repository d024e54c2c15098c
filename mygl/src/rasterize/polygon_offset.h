/*
 * polygon_offset.h — glPolygonOffset and llvmpipe's two implementations of it
 * (llvmpipe-fragment-facts §4), plus the rule that picks between them.
 */
#ifndef MYGL_POLYGON_OFFSET_H
#define MYGL_POLYGON_OFFSET_H

#include <GL/gl.h>
#include <stdbool.h>

#include "vertex/vertex.h"

struct gl_context;

/* True when llvmpipe would send triangles through the draw module's pipeline: a polygon mode other
 * than FILL, GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_LINE_STIPPLE with a pattern other than 0xFFFF, or
 * GL_POLYGON_STIPPLE.  The flags for points, lines and polygon modes live in ctx->ops (hooks for the
 * code that owns those enables). */
bool fragops_needs_pipeline(const struct gl_context *ctx);

/* Setup path (no pipeline): the offset added to every fragment's z of a triangle, from the setup
 * vertices after the CCW swap.  Returns false when no offset applies.  Note llvmpipe's bug: any of
 * the three enables offsets filled triangles here. */
bool polygon_offset_setup(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                          const struct vertex *v2, float *offset);

/* Draw path (pipeline): offset the three vertices' window z in place, in the order the pipeline
 * emits them; `fill_mode` is the polygon mode of the triangle's face (GL_FILL, GL_LINE, GL_POINT) and
 * selects the enable that applies.  For the polygon-mode code to call before it decomposes a
 * triangle into lines or points; raster_triangle calls it for filled triangles. */
void polygon_offset_vertices(const struct gl_context *ctx, GLenum fill_mode, struct vertex *v0,
                             struct vertex *v1, struct vertex *v2);

#endif
