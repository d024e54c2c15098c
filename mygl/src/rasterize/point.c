/*
 * point.c — aliased GL points as llvmpipe's legacy point setup draws them (lp_setup_point.c;
 * llvmpipe-facts §5): an integer-sized square positioned from the vertex snapped to 1/256 pixel
 * (rounding half away from zero), with constant attributes.
 *
 * Size: width = max(1, (iround(256 size) + 127) & ~255) / 256, i.e. round to nearest with .5 going
 * down.  Width 1 lights the pixel holding the vertex (y taken one unit up, the bottom-left rule);
 * odd widths centre on it, even widths on the nearest pixel corner.
 */
#include "rasterize/line.h"
#include "context/context.h"
#include "fragment/fragment.h"

void raster_point(struct gl_context *ctx, const struct vertex *v, float size)
{
    if (!lp_snappable(v->win[0]) || !lp_snappable(v->win[1]))
        return;   /* a non-finite or out-of-range position cannot be snapped: nothing is drawn */
    if (size > 255.0f)       /* LP_MAX_POINT_WIDTH */
        size = 255.0f;
    const int x0 = lp_iround(256.0f * v->win[0]);
    const int y0 = lp_iround(256.0f * v->win[1]) - 1;
    int fixed_width = (lp_iround(256.0f * size) + 127) & ~255;
    if (fixed_width < 256)
        fixed_width = 256;
    const int w = fixed_width >> 8;
    int bx0, by0;
    if (w == 1) {
        bx0 = x0 >> 8;
        by0 = y0 >> 8;
    } else if (w & 1) {
        bx0 = (x0 >> 8) - (w - 1) / 2;
        by0 = (y0 >> 8) - (w - 1) / 2;
    } else {
        bx0 = ((x0 + 128) >> 8) - w / 2;
        by0 = ((y0 + 128) >> 8) - w / 2;
    }
    int bx1 = bx0 + w - 1, by1 = by0 + w - 1;
    if (bx0 < 0) bx0 = 0;
    if (by0 < 0) by0 = 0;
    if (bx1 > ctx->fb.width - 1) bx1 = ctx->fb.width - 1;
    if (by1 > ctx->fb.height - 1) by1 = ctx->fb.height - 1;
    if (bx0 > bx1 || by0 > by1)
        return;

    /* Constant attributes; perspective ones are premultiplied by 1/w and divided again
     * (point_persp_coeff). */
    const float rw = 1.0f / v->win[3];
    const float z = v->win[2] > 0.0f ? (v->win[2] < 1.0f ? v->win[2] : 1.0f) : 0.0f;
    struct span *sp = ctx->span;
    for (int yy = by0; yy <= by1; yy++) {
        for (int start = bx0; start <= bx1; start += SPAN_MAX) {
            const int n = (bx1 - start + 1) < SPAN_MAX ? (bx1 - start + 1) : SPAN_MAX;
            sp->x = start;
            sp->y = yy;
            sp->count = n;
            sp->front_facing = true;
            sp->stipple = false;   /* polygon stipple is for polygons */
            sp->vary_mask = ctx->draw.vary_mask;
            for (int i = 0; i < n; i++) {
                sp->z[i] = z;
                sp->live[i] = 1;
            }
            for (unsigned mask = ctx->draw.vary_mask & ~(VARYMASK_BCOLOR0 | VARYMASK_BCOLOR1); mask; mask &= mask - 1) {
                const int group = __builtin_ctz(mask);
                const int nc = group == 4 ? 1 : 4;
                /* flat colours, and varyings that are a uniform of the draw (draw.h), as lines and
                 * triangles do: llvmpipe folds them, so no 1/w round trip (measured: evaluated white
                 * points with VERTEX_4 w in a float buffer read 0.99999994 in 23 of 211 px before) */
                const bool constant = ((group == 0 || group == 1) && ctx->polygon.shade_model == GL_FLAT) ||
                                      (ctx->draw.uniform_vary_mask & (1u << group));
                for (int c = 0; c < nc; c++) {
                    const int slot = group * 4 + c;
                    const float value = constant ? v->vary[slot] : (v->vary[slot] * v->win[3]) * rw;
                    for (int i = 0; i < n; i++)
                        sp->attr[slot][i] = value;
                }
            }
            fragment_process_span(ctx, sp);
        }
    }
}
