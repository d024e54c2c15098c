/*
 * draw.h — drawing a batch of vertices: run the vertex stage, classify against the clip volume,
 * assemble primitives in the vertex order llvmpipe's setup sees, clip, and rasterise.
 */
#ifndef MYGL_DRAW_H
#define MYGL_DRAW_H

#include <stdbool.h>

#include "vertex/vertex.h"

struct gl_context;

/* The viewport transform in llvmpipe's y-down window space (llvmpipe-facts §2). */
struct viewport_xform {
    float scale[4];        /* x, y, z; [3] is 0 (loaded four at a time: draw_window_position) */
    float translate[4];
};

/* State derived once per draw and read by clipping, rasterisation and the fragment stage. */
struct draw_state {
    struct viewport_xform vp;
    unsigned vary_mask;        /* VARYMASK_* of the varyings this draw produces */
    bool two_sided;            /* back-facing triangles take the BCOLOR slots */
    bool indexed;              /* an indexed draw (glDrawElements): quads always decompose */
    unsigned uniform_attribs;  /* ATTRIB_* inputs no vertex of the draw specified (vertex.h) */
    /* VARYMASK_* varyings that are a copy of such a uniform input: Mesa's fixed-function vertex
     * program reads them from state and NIR's varying linking folds the constant into the fragment
     * shader, so llvmpipe does not interpolate them (measured: a constant glColor under perspective
     * is exact, not plane(c/w)*w). */
    unsigned uniform_vary_mask;
    unsigned tex_units;        /* texture units whose coordinates the vertex stage computes (bit u) */
    bool feedback_tex0;        /* GL_FEEDBACK with unit 0 off: its raw coordinate is passed through */
    int smooth_kind;           /* SMOOTH_NONE/POINT/LINE: which coverage VARY_AA feeds (draw_pipe.h) */
};

void draw_prims(struct gl_context *ctx, struct vertex *verts, int count,
                const struct immediate_prim *prims, int prim_count);

/* Window position of a vertex from its clip position: 1/w, then (c * 1/w) * scale + translate, each
 * product and sum rounded (no FMA; the references are rendered with GALLIUM_OVERRIDE_CPU_CAPS=sse4.1). */
void draw_window_position(const struct viewport_xform *vp, struct vertex *v);

#endif
