/*
 * clip.h — clipping against the view volume as llvmpipe's draw module clips (llvmpipe-facts §2):
 * Sutherland-Hodgman against only the planes some vertex is outside of, in ascending plane order,
 * interpolating from the vertex nearer the plane.
 */
#ifndef MYGL_CLIP_H
#define MYGL_CLIP_H

#include "vertex/vertex.h"
#include "vertex/draw.h"

/* The clip-mask bits, in llvmpipe's plane order. */
enum {
    CLIP_RIGHT  = 1u << 0,   /* x > w      */
    CLIP_LEFT   = 1u << 1,   /* x < -w     */
    CLIP_TOP    = 1u << 2,   /* y > w      */
    CLIP_BOTTOM = 1u << 3,   /* y < -w     */
    CLIP_NEAR   = 1u << 4,   /* z < -w     */
    CLIP_FAR    = 1u << 5,   /* z > w      */
};

#define CLIP_USER_SHIFT 6     /* user plane i sets bit 6 + i (llvmpipe-fragment-facts §6) */
#define CLIP_MAX_POLYGON 24   /* 3 vertices + one per plane (6 + 8), with room to spare */

unsigned clip_mask(const float clip[4]);

/* User clip planes (user_clip.c): per draw, bring the enabled planes to clip space; per vertex, the
 * user clip-mask bits. */
struct gl_context;
void user_clip_prepare(struct gl_context *ctx);
unsigned user_clip_mask(const struct gl_context *ctx, const float clip[4]);

/* Clip triangle (v0, v1, v2) against the planes in `planes`.  Writes up to CLIP_MAX_POLYGON vertex pointers to out (new vertices
 * live in storage) and returns the vertex count, or 0 when nothing is left.
 * `edges`, when not NULL, carries the draw module's per-edge flags: on entry edges[0..2] say whether
 * the edges v0->v1, v1->v2, v2->v0 may be drawn (unfilled polygons); on return edges[i] belongs to
 * the edge out[i] -> out[i+1].  New vertices get edge_flag as draw_pipe_clip.c sets it: false where
 * the polygon leaves the volume, the previous vertex's where it comes back in. */
struct gl_context;
int clip_triangle(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                  const struct vertex *v2, unsigned planes,
                  struct vertex storage[CLIP_MAX_POLYGON], const struct vertex *out[CLIP_MAX_POLYGON],
                  bool edges[CLIP_MAX_POLYGON]);

/* Clip the line v0 -> v1 against the planes in `planes` as draw_pipe_clip.c's do_clip_line does:
 * parametric, t0 and t1 the largest entry and exit fractions over the planes, discarded when
 * t0 + t1 >= 1.  A clipped end is replaced by a new vertex in storage (window position in C).
 * Returns false when nothing is left. */
bool clip_line(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
               unsigned planes, struct vertex storage[2],
               const struct vertex **out0, const struct vertex **out1);

#endif
