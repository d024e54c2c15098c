/*
 * lighting_shade_fast.c — lighting_shade_vertex (lighting_shade.c) for the common case: one side,
 * infinite viewer, no spot light, no attenuation, no GL_COLOR_MATERIAL and no glMaterial inside the
 * batch.  The results are the general function's bits: the same IEEE operations in the same order
 * (llvmpipe's vertex program, see lighting_shade.c), only arranged differently:
 *   - the products light colour x material colour and model ambient x material ambient + emission
 *     are made once a draw (a product computed once is the product computed per vertex);
 *   - the light geometry runs four lights at a time, one SSE2 lane a light, and POW is lp_pow_4
 *     (util/gallivm_math4.h), lane for lane lp_pow;
 *   - the colour sums run on r, g, b in three lanes, light after light in the general order.
 * MYGL_SIMD=0 keeps the general function (the reference); tests/lighting/lighting_fast_paths.c
 * compares the two on random states and vertices.
 */
#include "context/context.h"
#include "rasterize/span_kernels.h"
#include "util/gallivm_math4.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

static inline float clamp01(float c)
{
    const float t = c < 1.0f ? c : 1.0f;
    return t > 0.0f ? t : 0.0f;
}

void lighting_fast_prepare(struct gl_context *ctx)
{
    struct lighting_state *ls = &ctx->lighting;
    struct lighting_derived *d = &ls->derived;
    struct lighting_fast *fs = &d->fast;
    fs->on = false;
#if defined(__SSE2__)
    if (span_simd_level == SPAN_SCALAR || d->two_side || d->local_viewer || d->cm_mask != 0 ||
        ls->snapshot_count > 0)
        return;
    for (int i = 0; i < d->count; i++)
        if (d->l[i].spot || d->l[i].attenuated)
            return;

    const struct material *mat = &ls->material[0];
    const float *amb = mat->attr[MAT_AMBIENT], *dif = mat->attr[MAT_DIFFUSE];
    const float *spe = mat->attr[MAT_SPECULAR], *emi = mat->attr[MAT_EMISSION];
    for (int k = 0; k < 3; k++)
        fs->base[k] = ls->model_ambient[k] * amb[k] + emi[k];
    fs->base[3] = 0.0f;
    fs->alpha = clamp01(dif[3]);
    const float shin = mat->attr[MAT_SHININESS][0];
    const float e = shin < 128.0f ? shin : 128.0f;          /* LIT's clamp of w (lit_op) */
    fs->exponent = e > -128.0f ? e : -128.0f;

    const float *inv = ctx->transform.modelview.top->inv;
    for (int k = 0; k < 3; k++) {
        for (int j = 0; j < 3; j++)
            fs->normal_rows[k][j] = inv[4 * j + k];
        fs->normal_rows[k][3] = 0.0f;
    }

    memset(fs->group, 0, sizeof(fs->group));
    fs->any_positional = false;
    for (int i = 0; i < d->count; i++) {
        const struct light_derived *ld = &d->l[i];
        const struct light *l = ld->light;
        for (int k = 0; k < 3; k++) {
            fs->amb[i][k] = l->ambient[k] * amb[k];
            fs->dif[i][k] = l->diffuse[k] * dif[k];
            fs->spe[i][k] = l->specular[k] * spe[k];
        }
        fs->amb[i][3] = fs->dif[i][3] = fs->spe[i][3] = 0.0f;
        const int g = i / 4, lane = i % 4;
        for (int k = 0; k < 3; k++) {
            fs->group[g].pos[k][lane] = ld->position[k];
            fs->group[g].half[k][lane] = ld->half[k];
        }
        if (ld->positional) {
            const uint32_t ones = 0xffffffffu;
            memcpy(&fs->group[g].positional[lane], &ones, sizeof(ones));
            fs->any_positional = true;
        }
    }
    fs->on = true;
#endif
}

#if defined(__SSE2__)
/* dot3r (lighting_shade.c) lane-wise: a2*b2 + a1*b1 + a0*b0. */
static inline __m128 dot3r_4(__m128 a0, __m128 a1, __m128 a2, __m128 b0, __m128 b1, __m128 b2)
{
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a2, b2), _mm_mul_ps(a1, b1)), _mm_mul_ps(a0, b0));
}

/* rsq: 1 / sqrtf(|x|). */
static inline __m128 rsq_4(__m128 x)
{
    const __m128 abs = _mm_andnot_ps(_mm_set1_ps(-0.0f), x);
    return _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(abs));
}

static inline __m128 select_4(__m128 mask, __m128 a, __m128 b)
{
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

static inline __m128 clamp01_4(__m128 c)
{
    return _mm_max_ps(_mm_min_ps(c, _mm_set1_ps(1.0f)), _mm_setzero_ps());
}
#endif

bool lighting_shade_vertex_fast(const struct gl_context *ctx, struct vertex *v, float *eye_z)
{
#if defined(__SSE2__)
    const struct lighting_derived *d = &ctx->lighting.derived;
    const struct lighting_fast *fs = &d->fast;

    /* Eye position: ((x*m0 + y*m4) + z*m8) + w*m12, lane k. */
    __m128 vx = _mm_setzero_ps(), vy = vx, vz = vx;
    if (d->need_eye_position) {
        const float *m = ctx->transform.modelview.top->m;
        const __m128 ev = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(v->obj[0]), _mm_loadu_ps(m)),
                                                           _mm_mul_ps(_mm_set1_ps(v->obj[1]), _mm_loadu_ps(m + 4))),
                                                _mm_mul_ps(_mm_set1_ps(v->obj[2]), _mm_loadu_ps(m + 8))),
                                     _mm_mul_ps(_mm_set1_ps(v->obj[3]), _mm_loadu_ps(m + 12)));
        vx = _mm_shuffle_ps(ev, ev, _MM_SHUFFLE(0, 0, 0, 0));
        vy = _mm_shuffle_ps(ev, ev, _MM_SHUFFLE(1, 1, 1, 1));
        vz = _mm_shuffle_ps(ev, ev, _MM_SHUFFLE(2, 2, 2, 2));
        *eye_z = _mm_cvtss_f32(vz);
    }

    /* Normal: the transform's three dot3r at once (lane j), then normalise or rescale. */
    float n0 = v->normal[0], n1 = v->normal[1], n2 = v->normal[2];
    if (d->eye_space) {
        const __m128 t = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(n2), _mm_loadu_ps(fs->normal_rows[2])),
                                               _mm_mul_ps(_mm_set1_ps(n1), _mm_loadu_ps(fs->normal_rows[1]))),
                                    _mm_mul_ps(_mm_set1_ps(n0), _mm_loadu_ps(fs->normal_rows[0])));
        float tt[4];
        _mm_storeu_ps(tt, t);
        n0 = tt[0];
        n1 = tt[1];
        n2 = tt[2];
    }
    if (d->normalize) {
        const float s = 1.0f / sqrtf(fabsf(n2 * n2 + n1 * n1 + n0 * n0));
        n0 = n0 * s;
        n1 = n1 * s;
        n2 = n2 * s;
    } else if (d->eye_space && d->rescale) {
        n0 = n0 * d->normal_scale;
        n1 = n1 * d->normal_scale;
        n2 = n2 * d->normal_scale;
    }
    const __m128 nx = _mm_set1_ps(n0), ny = _mm_set1_ps(n1), nz = _mm_set1_ps(n2);

    /* LIT's y and z outputs per light, four lights a group. */
    _Alignas(16) float lit1[4 * LIGHT_GROUPS], lit2[4 * LIGHT_GROUPS];
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (int g = 0; 4 * g < d->count; g++) {
        __m128 px = _mm_loadu_ps(fs->group[g].pos[0]);
        __m128 py = _mm_loadu_ps(fs->group[g].pos[1]);
        __m128 pz = _mm_loadu_ps(fs->group[g].pos[2]);
        __m128 hx = _mm_loadu_ps(fs->group[g].half[0]);
        __m128 hy = _mm_loadu_ps(fs->group[g].half[1]);
        __m128 hz = _mm_loadu_ps(fs->group[g].half[2]);
        if (fs->any_positional) {
            /* VP = normalize(position - V); H = normalize(VP + (0, 0, 1)) */
            const __m128 pos = _mm_loadu_ps(fs->group[g].positional);
            __m128 qx = _mm_sub_ps(px, vx), qy = _mm_sub_ps(py, vy), qz = _mm_sub_ps(pz, vz);
            const __m128 r = rsq_4(dot3r_4(qx, qy, qz, qx, qy, qz));
            qx = _mm_mul_ps(qx, r);
            qy = _mm_mul_ps(qy, r);
            qz = _mm_mul_ps(qz, r);
            if (!d->shininess_zero) {
                __m128 gx = _mm_add_ps(qx, zero), gy = _mm_add_ps(qy, zero), gz = _mm_add_ps(qz, one);
                const __m128 s = rsq_4(dot3r_4(gx, gy, gz, gx, gy, gz));
                gx = _mm_mul_ps(gx, s);
                gy = _mm_mul_ps(gy, s);
                gz = _mm_mul_ps(gz, s);
                hx = select_4(pos, gx, hx);
                hy = select_4(pos, gy, hy);
                hz = select_4(pos, gz, hz);
            }
            px = select_4(pos, qx, px);
            py = select_4(pos, qy, py);
            pz = select_4(pos, qz, pz);
        }
        const __m128 ndl = dot3r_4(nx, ny, nz, px, py, pz);
        __m128 l1, l2;
        if (d->shininess_zero) {
            /* degenerate_lit: max(0, x), (0 < x) ? 1 : 0 */
            l1 = _mm_max_ps(zero, ndl);
            l2 = _mm_and_ps(_mm_cmplt_ps(zero, ndl), one);
        } else {
            /* lit_op: max(x, 0), x <= 0 ? 0 : pow(max(y, 0), exponent) */
            const __m128 ndh = dot3r_4(nx, ny, nz, hx, hy, hz);
            l1 = _mm_max_ps(ndl, zero);
            const __m128 p = lp_pow_4(_mm_max_ps(ndh, zero), _mm_set1_ps(fs->exponent));
            l2 = _mm_andnot_ps(_mm_cmple_ps(ndl, zero), p);
        }
        _mm_store_ps(&lit1[4 * g], l1);
        _mm_store_ps(&lit2[4 * g], l2);
    }

    /* c0 = base; per light c0 += amb, c0 += lit1 * dif, c1 (c0 unless separate) += lit2 * spe. */
    __m128 c0 = _mm_loadu_ps(fs->base), c1 = zero;
    if (d->separate) {
        for (int i = 0; i < d->count; i++) {
            c0 = _mm_add_ps(_mm_loadu_ps(fs->amb[i]), c0);
            c0 = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(lit1[i]), _mm_loadu_ps(fs->dif[i])), c0);
            c1 = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(lit2[i]), _mm_loadu_ps(fs->spe[i])), c1);
        }
    } else {
        for (int i = 0; i < d->count; i++) {
            c0 = _mm_add_ps(_mm_loadu_ps(fs->amb[i]), c0);
            c0 = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(lit1[i]), _mm_loadu_ps(fs->dif[i])), c0);
            c0 = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(lit2[i]), _mm_loadu_ps(fs->spe[i])), c0);
        }
    }
    float *o = &v->vary[VARY_COLOR0];
    _mm_storeu_ps(o, clamp01_4(c0));
    o[3] = fs->alpha;
    if (d->separate) {
        float *o1 = &v->vary[VARY_COLOR1];
        _mm_storeu_ps(o1, clamp01_4(c1));
        o1[3] = 1.0f;
    }
    return d->need_eye_position;
#else
    return lighting_shade_vertex(ctx, v, eye_z);
#endif
}
