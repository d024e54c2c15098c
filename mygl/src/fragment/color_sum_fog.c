/*
 * color_sum_fog.c — the colour sum and fog steps of the fragment program llvmpipe runs
 * (ff_fragment_shader.cpp; llvmpipe-lighting-facts §4, llvmpipe-fragment-facts §1):
 *   separate specular: rgb = COL0 + COL1 (alpha from COL0), clamped to <= 1 only after fog;
 *   fog factor: LINEAR fc*scale + bias, EXP exp2(-(fc*dexp)), EXP2 exp2(-(t*t)) with t = fc*dexp2,
 *   gallivm's exp2, clamped to [0, 1] with NaN -> 0;
 *   rgb = fogColor*(1 - f) + c*f (two products, one sum), alpha untouched.
 */
#include "fragment/fragment.h"
#include "context/context.h"
#include "util/gallivm_math.h"

/* COL0 + COL1 (rgb); the sum is not clamped before fog (measured: clamping it first gives 90 of 8192
 * lit pixels wrong with fog on). */
static void color_sum(struct span *sp)
{
    for (int k = 0; k < 3; k++) {
        float *c0 = sp->attr[VARY_COLOR0 + k];
        const float *c1 = sp->attr[VARY_COLOR1 + k];
        for (int i = 0; i < sp->count; i++)
            c0[i] = c0[i] + c1[i];
    }
}

/* min(c, 1) after the colour sum (and fog): llvmpipe-lighting-facts §4 measured it on a float
 * buffer; on RGBA8 the conversion clamps the same way. */
static void clamp_max1(struct span *sp)
{
    for (int k = 0; k < 3; k++) {
        float *c = sp->attr[VARY_COLOR0 + k];
        for (int i = 0; i < sp->count; i++)
            c[i] = c[i] < 1.0f ? c[i] : 1.0f;
    }
}

static void fog(const struct fog_state *fs, struct span *sp)
{
    const float *fc = sp->attr[VARY_FOG];
    for (int i = 0; i < sp->count; i++) {
        if (!sp->live[i])
            continue;
        float f;
        switch (fs->mode) {
        case GL_LINEAR:
            f = fc[i] * fs->linear_scale + fs->linear_bias;
            break;
        case GL_EXP:
            f = lp_exp2(-(fc[i] * fs->exp_scale));
            break;
        default: {
            const float t = fc[i] * fs->exp2_scale;
            f = lp_exp2(-(t * t));
            break;
        }
        }
        f = f > 0.0f ? f : 0.0f;
        f = f < 1.0f ? f : 1.0f;
        const float g = 1.0f - f;
        for (int k = 0; k < 3; k++) {
            float *c = &sp->attr[VARY_COLOR0 + k][i];
            *c = fs->color[k] * g + *c * f;
        }
    }
}

bool fragment_color_sum_on(const struct gl_context *ctx)
{
    return ctx->lighting.enabled && ctx->lighting.color_control == GL_SEPARATE_SPECULAR_COLOR;
}

void fragment_color_sum_fog(struct gl_context *ctx, struct span *sp)
{
    const bool sum = fragment_color_sum_on(ctx);
    if (sum)
        color_sum(sp);
    if (ctx->fog.enabled)
        fog(&ctx->fog, sp);
    if (sum)
        clamp_max1(sp);
}
