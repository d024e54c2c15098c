/*
 * smooth_coverage.c — the coverage code Mesa's draw module adds to the fragment shader for smooth
 * points and lines (nir_lower_aapoint_impl, nir_lower_aaline; llvmpipe-fragment-facts §8).  It runs
 * at the end of the shader (after fog), before the alpha test, and changes alpha only.
 *   point: d = s s + t t; discard if 1 < d; cov = (1 / (1 - k)) (1 - d);
 *          alpha = min(1, alpha (k >= d ? cov : 1))   (the select is inverted in Mesa 22.3); the
 *          min(1, ..) is the fragment colour clamp: a float buffer keeps alpha above 1 unless
 *          OSMesaColorClamp(GL_TRUE) (measured: smooth_points_lines in a GL_FLOAT buffer)
 *   line:  alpha = sat(alpha sat(Y - |X|) sat(W - |Z|))
 */
#include "context/context.h"
#include "fragment/fragment.h"
#include "vertex/draw_pipe.h"

#include <math.h>

static inline float sat(float x)
{
    return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

void fragment_smooth_coverage(struct gl_context *ctx, struct span *sp)
{
    if (!(sp->vary_mask & VARYMASK_AA) || ctx->draw.smooth_kind == SMOOTH_NONE)
        return;
    float *alpha = sp->attr[VARY_COLOR0 + 3];
    const float *X = sp->attr[VARY_AA + 0], *Y = sp->attr[VARY_AA + 1];
    const float *Z = sp->attr[VARY_AA + 2], *W = sp->attr[VARY_AA + 3];
    const bool clamp = ctx->fb.color_type != FB_COLOR_FLOAT32 || ctx->fragment.clamp_fragment_color == GL_TRUE;
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        if (ctx->draw.smooth_kind == SMOOTH_POINT) {
            const float d = X[i] * X[i] + Y[i] * Y[i];
            const float one = W[i], k = Z[i];
            if (one < d) {
                sp->live[i] = 0;
                continue;
            }
            const float cov = (1.0f / (one - k)) * (one - d);
            const float sel = k >= d ? cov : one;
            const float a = alpha[i] * sel;
            alpha[i] = a < 1.0f || !clamp ? a : 1.0f;
        } else {
            const float cov = sat(Y[i] - fabsf(X[i])) * sat(W[i] - fabsf(Z[i]));
            alpha[i] = sat(alpha[i] * cov);
        }
    }
}
