/*
 * vertex_stage.h — the fixed-function vertex stage: what llvmpipe's generated vertex program computes
 * for each vertex (position, colours, fog coordinate, texture coordinates), plus the clip mask and,
 * for vertices inside the volume, the window position.
 */
#ifndef MYGL_VERTEX_STAGE_H
#define MYGL_VERTEX_STAGE_H

#include "vertex/vertex.h"

struct gl_context;

/* Bring derived state up to date for a draw (MVP, viewport constants, the varying set). */
void vertex_stage_prepare(struct gl_context *ctx);

/* Run the vertex stage on `count` vertices. */
void vertex_stage_run(struct gl_context *ctx, struct vertex *verts, int count);

#endif
