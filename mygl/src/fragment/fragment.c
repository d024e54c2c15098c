/*
 * fragment.c — the per-fragment pipeline for one span, in the specification's order.  Each stage
 * works on the whole span and clears `live` for fragments it discards.
 *
 * Early depth: a rasteriser may run the scissor, stencil and depth tests before it computes the
 * varyings (fragment_early_tests), when fragment_early_depth_ok(ctx) says no stage before the depth
 * test can discard a fragment; fragment_process_span() then skips those tests.  The result is the same
 * as in spec order: those tests read only the position and depth, and the fragments reaching them are
 * the same.
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "fragment/occlusion_query.h"
#include "framebuffer/deferred_clear.h"
#include "vertex/draw_pipe.h"
#include "rasterize/span_kernels.h"

/* Whether nothing before the depth test can discard a fragment of the current draw.  A stage that adds
 * a discard before the depth test (texturing with alpha that feeds the alpha test, a shader kill) must
 * add its condition here. */
bool fragment_early_depth_ok(const struct gl_context *ctx)
{
    if (ctx->ops.alpha_test)
        return false;
    if (ctx->ops.poly_stipple && !ctx->ops.raster_non_polygon)     /* polygon stipple kill */
        return false;
    if ((ctx->draw.vary_mask & VARYMASK_AA) && ctx->draw.smooth_kind != SMOOTH_NONE)   /* smooth coverage */
        return false;
    return true;
}

bool fragment_direct_rgba8_ok(const struct gl_context *ctx)
{
    const struct fragops_state *o = &ctx->ops;
    const GLboolean *mask = o->color_mask;
    return ctx->fb.color_type == FB_COLOR_UNORM8 && fragment_early_depth_ok(ctx) &&
           (ctx->draw.vary_mask & VARYMASK_COLOR0) && !(ctx->draw.vary_mask & VARYMASK_TEX_ALL) &&   /* no texturing */
           !ctx->fog.enabled &&
           !fragment_color_sum_on(ctx) &&
           !o->scissor_test && !(o->stencil_test && ctx->fb.stencil) && !ctx->queries.active &&
           mask[0] && mask[1] && mask[2] && mask[3] && ctx->misc.draw_buffer != GL_NONE && !o->color_logic_op &&
           !o->blend;
}

bool fragment_early_tests(struct gl_context *ctx, struct span *sp)
{
    framebuffer_resolve(&ctx->fb);
    sp->early_tested = true;
    fragment_scissor(ctx, sp);
    fragment_depth_stencil(ctx, sp);
    if (span_any_live(sp->live, sp->count))
        return true;
    sp->early_tested = false;
    return false;
}

void fragment_process_span(struct gl_context *ctx, struct span *sp)
{
    framebuffer_resolve(&ctx->fb);   /* a no-op on the rasterizer threads: raster_triangle resolved */
    /* 1. texture application      (GL 1.5 §3.8) */
    fragment_texture(ctx, sp);
    /* 2. colour sum and fog       (§3.9, §3.10) */
    fragment_color_sum_fog(ctx, sp);
    /* 2b. smooth point/line coverage, the end of the fragment shader (smooth_coverage.c) */
    fragment_smooth_coverage(ctx, sp);
    /* polygon stipple: a fragment-shader kill in llvmpipe (only for polygons) */
    if (sp->stipple)
        fragment_polygon_stipple(ctx, sp);
    if (!sp->early_tested) {
        /* 3. scissor and alpha tests  (§4.1.2, §4.1.4) */
        fragment_scissor(ctx, sp);
        fragment_alpha_test(ctx, sp);
        /* 4. stencil and depth tests  (§4.1.5, §4.1.6) */
        fragment_depth_stencil(ctx, sp);
    }
    queries_count_span(&ctx->queries, sp->count, sp->live);   /* GL_SAMPLES_PASSED, after the tests */
    /* 5. blending, logic op, masks and the write (§4.1.8 - §4.2.2) */
    fragment_write_color(ctx, sp);
    sp->early_tested = false;
}
