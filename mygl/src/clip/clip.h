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

#define CLIP_MAX_POLYGON 16   /* 3 vertices + one per plane, with room to spare */

unsigned clip_mask(const float clip[4]);

/* Clip triangle (v0, v1, v2) against the planes in `planes`.  Writes up to CLIP_MAX_POLYGON vertex pointers to out (new vertices
 * live in storage) and returns the vertex count, or 0 when nothing is left. */
struct gl_context;
int clip_triangle(const struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                  const struct vertex *v2, unsigned planes,
                  struct vertex storage[CLIP_MAX_POLYGON], const struct vertex *out[CLIP_MAX_POLYGON]);

#endif
