/*
 * span.h — a run of fragments on one framebuffer row, as the rasterisers hand them to the fragment
 * stage.  Every array is indexed by the fragment's position in the run; attr[] holds the varyings at
 * their slots (vertex.h), filled only for the slots in vary_mask.
 */
#ifndef MYGL_SPAN_H
#define MYGL_SPAN_H

#include <stdbool.h>
#include <stdint.h>

#include "vertex/vertex.h"

#define SPAN_MAX 256
/* The AVX2 span kernels round their scratch arrays up to groups of 8 (rasterize/span_kernels.h). */
_Static_assert(SPAN_MAX % 8 == 0, "SPAN_MAX must be a multiple of 8");

struct span {
    int x, y, count;             /* fragments (x .. x+count-1, y), y-down */
    bool front_facing;           /* for two-sided stencil and lighting */
    bool stipple;                /* polygon stipple applies (a polygon with GL_POLYGON_STIPPLE on) */
    unsigned vary_mask;          /* VARYMASK_* bits of the slots present */
    bool early_tested;           /* scissor, stencil and depth already applied (fragment_early_tests);
                                    fragment_process_span() clears it */
    uint8_t live[SPAN_MAX];      /* 1 while the fragment survives */
    float z[SPAN_MAX];           /* window depth in [0, 1] */
    float attr[VARY_COUNT][SPAN_MAX];
    /* Varyings anywhere in the primitive's planes.  Texture LOD needs the texcoords of the whole 2x2
     * quad of a fragment, including quad pixels the primitive does not cover (llvmpipe-texture-facts
     * §3.1), so the rasteriser lends its evaluator: eval(eval_data, slot, X, Y) returns slot's value at
     * integer pixel (X, Y), y-down, computed exactly as attr[] is.  NULL when a rasteriser offers none
     * (the texture stage then uses zero derivatives). */
    float (*eval)(const void *eval_data, int slot, int x, int y);
    const void *eval_data;
};

#endif
