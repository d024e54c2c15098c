/*
 * fragment.c — the per-fragment pipeline for one span, in the specification's order.  Each stage
 * works on the whole span and clears `live` for fragments it discards.
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "fragment/occlusion_query.h"

void fragment_process_span(struct gl_context *ctx, struct span *sp)
{
    /* 1. texture application      (GL 1.5 §3.8) */
    /* 2. colour sum and fog       (§3.9, §3.10) */
    /* 2b. smooth point/line coverage, the end of the fragment shader (smooth_coverage.c) */
    fragment_smooth_coverage(ctx, sp);
    /* polygon stipple: a fragment-shader kill in llvmpipe (only for polygons) */
    if (sp->stipple)
        fragment_polygon_stipple(ctx, sp);
    /* 3. scissor and alpha tests  (§4.1.2, §4.1.4) */
    fragment_scissor(ctx, sp);
    fragment_alpha_test(ctx, sp);
    /* 4. stencil and depth tests  (§4.1.5, §4.1.6) */
    fragment_depth_stencil(ctx, sp);
    queries_count_span(&ctx->queries, sp->count, sp->live);   /* GL_SAMPLES_PASSED */
    /* 5. blending, logic op, masks and the write (§4.1.8 - §4.2.2) */
    fragment_write_color(ctx, sp);
}
