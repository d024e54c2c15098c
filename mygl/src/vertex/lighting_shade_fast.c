/*
 * lighting_shade_fast.c — lighting_shade_vertex (lighting_shade.c) for the common case: one side,
 * infinite viewer, no spot light, no attenuation, no GL_COLOR_MATERIAL and no glMaterial inside the
 * batch.  The results are the general function's bits: every vertex gets the same IEEE operations in
 * the same order (llvmpipe's vertex program, see lighting_shade.c), only arranged differently:
 *   - four vertices at a time, one SSE2 lane a vertex (the per-vertex chain of divisions, square
 *     roots and POW is long; four independent chains side by side hide its latency);
 *   - the products light colour x material colour and model ambient x material ambient + emission
 *     are made once a draw (a product computed once is the product computed per vertex);
 *   - POW is lp_pow_4 (util/gallivm_math4.h), lane for lane lp_pow.
 * MYGL_SIMD=0 keeps the general function (the reference); tests/lighting/lighting_fast_paths.c
 * compares the two on random states and vertices.
 */
#include "context/context.h"
#include "rasterize/span_kernels.h"
#include "util/gallivm_math4.h"

#include <math.h>

static void splat(GLfloat out[4], float x)
{
    out[0] = out[1] = out[2] = out[3] = x;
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
        splat(fs->base[k], ls->model_ambient[k] * amb[k] + emi[k]);
    splat(fs->alpha, lighting_clamp01(dif[3]));
    const float shin = mat->attr[MAT_SHININESS][0];
    const float e = shin < 128.0f ? shin : 128.0f;          /* LIT's clamp of w (lit_op) */
    splat(fs->exponent, e > -128.0f ? e : -128.0f);

    const struct gl_matrix *mv = ctx->transform.modelview.top;
    for (int i = 0; i < 16; i++)
        splat(fs->mv[i], mv->m[i]);
    for (int i = 0; i < 12; i++)
        splat(fs->inv[i], mv->inv[i]);

    for (int i = 0; i < d->count; i++) {
        const struct light_derived *ld = &d->l[i];
        const struct light *l = ld->light;
        struct lighting_fast_light *fl = &fs->l[i];
        for (int k = 0; k < 3; k++) {
            splat(fl->amb[k], l->ambient[k] * amb[k]);
            splat(fl->dif[k], l->diffuse[k] * dif[k]);
            splat(fl->spe[k], l->specular[k] * spe[k]);
            splat(fl->pos[k], ld->position[k]);
            splat(fl->half[k], ld->half[k]);
        }
        fl->positional = ld->positional;
    }
    fs->on = true;
#endif
}

#if defined(__SSE2__)
#define LD(a) _mm_load_ps(a)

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

/* (x, y, z) * rsq(dot3r((x, y, z), (x, y, z))) */
static inline void normalize3_4(__m128 *x, __m128 *y, __m128 *z)
{
    const __m128 s = rsq_4(dot3r_4(*x, *y, *z, *x, *y, *z));
    *x = _mm_mul_ps(*x, s);
    *y = _mm_mul_ps(*y, s);
    *z = _mm_mul_ps(*z, s);
}

static inline __m128 clamp01_4(__m128 c)
{
    return _mm_max_ps(_mm_min_ps(c, _mm_set1_ps(1.0f)), _mm_setzero_ps());
}

/* Rows of four floats from p[i * stride] (i < n; the last repeated), transposed: lane i of out[k] is
 * p[i * stride + k]. */
static inline void gather4(const float *p, size_t stride, int n, __m128 out[4])
{
    __m128 r0 = _mm_loadu_ps(p);
    __m128 r1 = _mm_loadu_ps(p + (n > 1 ? 1 : 0) * stride);
    __m128 r2 = _mm_loadu_ps(p + (n > 2 ? 2 : n - 1) * stride);
    __m128 r3 = _mm_loadu_ps(p + (n > 3 ? 3 : n - 1) * stride);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    out[0] = r0;
    out[1] = r1;
    out[2] = r2;
    out[3] = r3;
}

/* Lane i of r, g, b, a to p[i * stride .. + 3], i < n. */
static inline void scatter4(float *p, size_t stride, int n, __m128 r, __m128 g, __m128 b, __m128 a)
{
    _MM_TRANSPOSE4_PS(r, g, b, a);
    _mm_storeu_ps(p, r);
    if (n > 1)
        _mm_storeu_ps(p + stride, g);
    if (n > 2)
        _mm_storeu_ps(p + 2 * stride, b);
    if (n > 3)
        _mm_storeu_ps(p + 3 * stride, a);
}
#endif

bool lighting_shade_vertices_fast(const struct gl_context *ctx, struct vertex *v, int n, float eye_z[4])
{
#if defined(__SSE2__)
    const struct lighting_derived *d = &ctx->lighting.derived;
    const struct lighting_fast *fs = &d->fast;
    const size_t stride = sizeof(struct vertex) / sizeof(float);
    _Static_assert(sizeof(struct vertex) % sizeof(float) == 0, "vertex is a whole number of floats");

    /* Eye position: ((x*m0 + y*m4) + z*m8) + w*m12 for each component. */
    __m128 vx = _mm_setzero_ps(), vy = vx, vz = vx;
    if (d->need_eye_position) {
        __m128 o[4];
        gather4(v->obj, stride, n, o);
        __m128 ev[3];
        for (int k = 0; k < 3; k++)
            ev[k] = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(o[0], LD(fs->mv[k])), _mm_mul_ps(o[1], LD(fs->mv[4 + k]))),
                                          _mm_mul_ps(o[2], LD(fs->mv[8 + k]))),
                               _mm_mul_ps(o[3], LD(fs->mv[12 + k])));
        vx = ev[0];
        vy = ev[1];
        vz = ev[2];
        _mm_storeu_ps(eye_z, vz);
    }

    /* Normal (get_transformed_normal): t_j = dot3r(N, inverse row j), then normalise or rescale.
     * normal[3] is read (the next field) and not used. */
    __m128 nv[4];
    gather4(v->normal, stride, n, nv);
    __m128 nx = nv[0], ny = nv[1], nz = nv[2];
    if (d->eye_space) {
        __m128 t[3];
        for (int j = 0; j < 3; j++)
            t[j] = dot3r_4(nx, ny, nz, LD(fs->inv[4 * j]), LD(fs->inv[4 * j + 1]), LD(fs->inv[4 * j + 2]));
        nx = t[0];
        ny = t[1];
        nz = t[2];
    }
    if (d->normalize) {
        normalize3_4(&nx, &ny, &nz);
    } else if (d->eye_space && d->rescale) {
        const __m128 s = _mm_set1_ps(d->normal_scale);
        nx = _mm_mul_ps(nx, s);
        ny = _mm_mul_ps(ny, s);
        nz = _mm_mul_ps(nz, s);
    }

    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    __m128 c0[3] = { LD(fs->base[0]), LD(fs->base[1]), LD(fs->base[2]) };
    __m128 c1[3] = { zero, zero, zero };
    __m128 *cs = d->separate ? c1 : c0;   /* where the specular term goes */
    for (int i = 0; i < d->count; i++) {
        const struct lighting_fast_light *fl = &fs->l[i];
        __m128 px = LD(fl->pos[0]), py = LD(fl->pos[1]), pz = LD(fl->pos[2]);
        __m128 hx = LD(fl->half[0]), hy = LD(fl->half[1]), hz = LD(fl->half[2]);
        if (fl->positional) {
            /* VP = normalize(position - V); H = normalize(VP + (0, 0, 1)) */
            px = _mm_sub_ps(px, vx);
            py = _mm_sub_ps(py, vy);
            pz = _mm_sub_ps(pz, vz);
            normalize3_4(&px, &py, &pz);
            if (!d->shininess_zero) {
                hx = _mm_add_ps(px, zero);
                hy = _mm_add_ps(py, zero);
                hz = _mm_add_ps(pz, one);
                normalize3_4(&hx, &hy, &hz);
            }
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
            const __m128 p = lp_pow_4(_mm_max_ps(ndh, zero), LD(fs->exponent));
            l2 = _mm_andnot_ps(_mm_cmple_ps(ndl, zero), p);
        }
        /* c0 += amb; c0 += lit1 * dif; c1 (c0 unless separate) += lit2 * spe */
        for (int k = 0; k < 3; k++) {
            c0[k] = _mm_add_ps(LD(fl->amb[k]), c0[k]);
            c0[k] = _mm_add_ps(_mm_mul_ps(l1, LD(fl->dif[k])), c0[k]);
            cs[k] = _mm_add_ps(_mm_mul_ps(l2, LD(fl->spe[k])), cs[k]);
        }
    }
    scatter4(&v->vary[VARY_COLOR0], stride, n, clamp01_4(c0[0]), clamp01_4(c0[1]), clamp01_4(c0[2]),
             LD(fs->alpha));
    if (d->separate)
        scatter4(&v->vary[VARY_COLOR1], stride, n, clamp01_4(c1[0]), clamp01_4(c1[1]), clamp01_4(c1[2]), one);
    return d->need_eye_position;
#else
    for (int i = 0; i < n; i++)
        lighting_shade_vertex(ctx, &v[i], &eye_z[i]);
    return ctx->lighting.derived.need_eye_position;
#endif
}
