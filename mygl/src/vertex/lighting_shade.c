/*
 * lighting_shade.c — per-vertex lighting in the arithmetic of the vertex program Mesa generates
 * (ffvertex_prog.c:build_lighting, calculate_light_attenuation, get_transformed_normal) as llvmpipe
 * runs it under GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 (llvmpipe-facts §6, llvmpipe-lighting-facts §1-§6):
 *   DP3 summed in reverse order, RSQ = 1/sqrtf(|x|), MAD = multiply then add, no fusion anywhere;
 *   POW is gallivm's polynomial pair (util/gallivm_math.h);
 *   attenuation s = (k2*d2 + k1*sqrt(d2)) + k0*(r*sqrt(d2)), att = 1/s (NIR's rewrite, facts §2);
 *   spot = (cosCutoff < dot(-VP, dir)) * pow(|dot|, exponent);
 *   shininess 0: degenerate LIT without attenuation, LIT of (ndl, ndl, ndl, ndl) with it (§6);
 *   outputs clamped per vertex with NaN -> 1.
 * The common case (one side, infinite viewer, no spot/attenuation/colour material) runs in
 * lighting_shade_fast.c, four vertices at a time with the same bits; this function is its reference.
 */
#include "context/context.h"
#include "util/gallivm_math.h"

#include <math.h>

static inline float dot3r(const float *a, const float *b)
{
    return a[2] * b[2] + a[1] * b[1] + a[0] * b[0];
}

static inline float rsq(float x)
{
    return 1.0f / sqrtf(fabsf(x));
}

static inline float max_ps(float a, float b) { return a > b ? a : b; }   /* maxps(a, b) */
static inline float min_ps(float a, float b) { return a < b ? a : b; }   /* minps(a, b) */

/* LIT (prog_to_nir.c:ptn_lit): (1, max(x, 0), x <= 0 ? 0 : pow(max(y, 0), clamp(w, -128, 128))). */
static void lit_op(float x, float y, float w, float out[3])
{
    out[0] = 1.0f;
    out[1] = max_ps(x, 0.0f);
    const float e = max_ps(min_ps(w, 128.0f), -128.0f);
    const float p = lp_pow(max_ps(y, 0.0f), e);
    out[2] = (x <= 0.0f) ? 0.0f : p;
}

/* emit_degenerate_lit: MAX lit, (0,0,0,1), dots; SLT lit.z, 0, dots. */
static void degenerate_lit(float x, float out[3])
{
    out[0] = max_ps(0.0f, x);
    out[1] = max_ps(0.0f, x);
    out[2] = (0.0f < x) ? 1.0f : 0.0f;
}

/* The material attribute a vertex sees: the vertex colour where GL_COLOR_MATERIAL tracks it, the
 * batch snapshot where glMaterial ran between glBegin and glEnd, else the state. */
static const float *material_of(const struct lighting_state *ls, const struct vertex *v, int face, int attr)
{
    if (ls->derived.cm_mask & MAT_BIT(face, attr))
        return v->color;
    if (ls->snapshot_count > 0)
        return ls->snapshots[v->material_snapshot][face].attr[attr];
    return ls->material[face].attr[attr];
}

bool lighting_shade_vertex(const struct gl_context *ctx, struct vertex *v, float *eye_z)
{
    const struct lighting_state *ls = &ctx->lighting;
    const struct lighting_derived *d = &ls->derived;
    const struct gl_matrix *mv = &ctx->transform.modelview.stack[ctx->transform.modelview.depth];
    const float *m = mv->m;

    /* Eye position: MUL + 3 MAD against the transposed modelview. */
    float V[3] = { 0, 0, 0 };
    if (d->need_eye_position) {
        const float x = v->obj[0], y = v->obj[1], z = v->obj[2], w = v->obj[3];
        for (int k = 0; k < 3; k++)
            V[k] = x * m[k] + y * m[4 + k] + z * m[8 + k] + w * m[12 + k];
        *eye_z = V[2];
    }

    /* Normal (get_transformed_normal). */
    float N[3] = { v->normal[0], v->normal[1], v->normal[2] };
    if (d->eye_space) {
        const float *inv = mv->inv;
        float t[3];
        for (int j = 0; j < 3; j++)
            t[j] = dot3r(N, &inv[4 * j]);
        N[0] = t[0];
        N[1] = t[1];
        N[2] = t[2];
    }
    if (d->normalize) {
        const float s = rsq(dot3r(N, N));
        for (int k = 0; k < 3; k++)
            N[k] = N[k] * s;
    } else if (d->eye_space && d->rescale) {
        for (int k = 0; k < 3; k++)
            N[k] = N[k] * d->normal_scale;
    }

    /* Local viewer: the normalised eye position. */
    float eye_hat[3] = { 0, 0, 0 };
    if (d->local_viewer && !d->shininess_zero) {
        const float s = rsq(dot3r(V, V));
        for (int k = 0; k < 3; k++)
            eye_hat[k] = V[k] * s;
    }

    const int sides = d->two_side ? 2 : 1;
    float col0[2][3], col1[2][3], alpha[2], shin[2];
    const float *lm = ls->model_ambient;
    for (int f = 0; f < sides; f++) {
        const float *amb = material_of(ls, v, f, MAT_AMBIENT);
        const float *emi = material_of(ls, v, f, MAT_EMISSION);
        const float *dif = material_of(ls, v, f, MAT_DIFFUSE);
        for (int k = 0; k < 3; k++) {
            col0[f][k] = lm[k] * amb[k] + emi[k];
            col1[f][k] = 0.0f;
        }
        alpha[f] = dif[3];
        shin[f] = material_of(ls, v, f, MAT_SHININESS)[0];
    }

    for (int i = 0; i < d->count; i++) {
        const struct light_derived *ld = &d->l[i];
        const struct light *l = ld->light;
        float VP[3], d2 = 0.0f, r = 0.0f;
        if (ld->positional) {
            for (int k = 0; k < 3; k++)
                VP[k] = ld->position[k] - V[k];
            d2 = dot3r(VP, VP);
            r = rsq(d2);
            for (int k = 0; k < 3; k++)
                VP[k] = VP[k] * r;
        } else {
            for (int k = 0; k < 3; k++)
                VP[k] = ld->position[k];
        }

        /* Attenuation (calculate_light_attenuation). */
        bool has_att = false;
        float att = 1.0f;
        if (ld->spot) {
            const float nvp[3] = { -VP[0], -VP[1], -VP[2] };
            const float spot = dot3r(nvp, ld->spot_dir);
            const float slt = (l->cos_cutoff < spot) ? 1.0f : 0.0f;
            const float sp = lp_pow(fabsf(spot), l->spot_exponent);
            att = slt * sp;
            has_att = true;
        }
        if (ld->attenuated && ld->positional) {
            const float dist = sqrtf(fabsf(d2));
            const float one = r * dist;
            const float s = l->attenuation[2] * fabsf(d2) + l->attenuation[1] * dist + l->attenuation[0] * one;
            const float inv_s = 1.0f / s;
            att = has_att ? inv_s * att : inv_s;
            has_att = true;
        }

        /* Half vector. */
        float H[3] = { 0, 0, 0 };
        if (!d->shininess_zero) {
            if (d->local_viewer) {
                for (int k = 0; k < 3; k++)
                    H[k] = VP[k] - eye_hat[k];
            } else if (!ld->positional) {
                H[0] = ld->half[0];
                H[1] = ld->half[1];
                H[2] = ld->half[2];
            } else {
                H[0] = VP[0] + 0.0f;
                H[1] = VP[1] + 0.0f;
                H[2] = VP[2] + 1.0f;
            }
            if (d->local_viewer || ld->positional) {
                const float s = rsq(dot3r(H, H));
                for (int k = 0; k < 3; k++)
                    H[k] = H[k] * s;
            }
        }

        const float ndl = dot3r(N, VP);
        const float ndh = d->shininess_zero ? ndl : dot3r(N, H);

        for (int f = 0; f < sides; f++) {
            const float sign = f ? -1.0f : 1.0f;
            const float x = sign * ndl;
            float lit[3];
            if (d->shininess_zero) {
                if (has_att)
                    lit_op(x, x, x, lit);
                else
                    degenerate_lit(x, lit);
            } else {
                /* dots = (ndl, ndh, -back_shininess, front_shininess); the back side reads the
                 * negated (x, y, w, z) swizzle. */
                lit_op(x, sign * ndh, shin[f], lit);
            }
            const float *mamb = material_of(ls, v, f, MAT_AMBIENT);
            const float *mdif = material_of(ls, v, f, MAT_DIFFUSE);
            const float *mspe = material_of(ls, v, f, MAT_SPECULAR);
            float *c0 = col0[f];
            float *c1 = d->separate ? col1[f] : col0[f];
            if (has_att) {
                lit[0] = lit[0] * att;
                lit[1] = lit[1] * att;
                lit[2] = lit[2] * att;
                for (int k = 0; k < 3; k++)
                    c0[k] = lit[0] * (l->ambient[k] * mamb[k]) + c0[k];
            } else {
                for (int k = 0; k < 3; k++)
                    c0[k] = l->ambient[k] * mamb[k] + c0[k];
            }
            for (int k = 0; k < 3; k++)
                c0[k] = lit[1] * (l->diffuse[k] * mdif[k]) + c0[k];
            for (int k = 0; k < 3; k++)
                c1[k] = lit[2] * (l->specular[k] * mspe[k]) + c1[k];
        }
    }

    static const int slot0[2] = { VARY_COLOR0, VARY_BCOLOR0 };
    static const int slot1[2] = { VARY_COLOR1, VARY_BCOLOR1 };
    for (int f = 0; f < sides; f++) {
        float *o = &v->vary[slot0[f]];
        for (int k = 0; k < 3; k++)
            o[k] = lighting_clamp01(col0[f][k]);
        o[3] = lighting_clamp01(alpha[f]);
        if (d->separate) {
            float *o1 = &v->vary[slot1[f]];
            for (int k = 0; k < 3; k++)
                o1[k] = lighting_clamp01(col1[f][k]);
            o1[3] = 1.0f;
        }
    }
    return d->need_eye_position;
}
