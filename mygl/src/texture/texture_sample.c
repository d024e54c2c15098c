/*
 * texture_sample.c — llvmpipe's texture sampler, reproduced (llvmpipe-texture-facts §1-§4,
 * llvmpipe-facts §4 "Texturing").
 *
 * LOD (§3): per quad, rho² from the base-level-scaled differences TR-TL and BL-TL (no square root);
 * the integer "fast" path when there is no bias, no LOD clamp and no linear mip filter, otherwise
 * the piecewise-linear log2 ((exponent - 128) + mantissa) * 0.5.  Minification iff rho² > 1 (fast)
 * or lod > 0.
 * AoS path (§3.5): 8.8 fixed-point coordinates, pmulhrsw-style lerp, mip weight truncated to 8 bits.
 * Float path (§4): per-wrap-mode coordinate rules, GL_CLAMP's border colour, float lerps.
 */
#include "texture/texture_sample.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* cvtps2dq: round to nearest even; out of range (or NaN) gives INT32_MIN. */
static inline int32_t cvt_rne(float f)
{
    if (!(f >= -2147483648.0f && f < 2147483648.0f))
        return INT32_MIN;
    return (int32_t)lrintf(f);
}

/* cvttps2dq: truncation, same out-of-range rule. */
static int32_t cvt_trunc(float f)
{
    if (!(f >= -2147483648.0f && f < 2147483648.0f))
        return INT32_MIN;
    return (int32_t)f;
}

static int32_t ifloor(float f)
{
    return cvt_trunc(floorf(f));
}

static bool is_pot(int n)
{
    return (n & (n - 1)) == 0;
}

static float quantize_bias(float b)
{
    if (b < -16.0f) b = -16.0f;
    if (b > 16.0f) b = 16.0f;
    return roundf(b * 256.0f) / 256.0f;
}

void sampler_init(struct sampler *smp, const struct texture_object *t, int dims, float unit_bias)
{
    const struct sampler_state *s = &t->sampler;
    memset(smp, 0, sizeof(*smp));
    smp->tex = t;
    smp->dims = dims;
    smp->first = s->base_level;
    smp->last = texture_last_level(t);
    if (smp->last < smp->first)
        smp->last = smp->first;
    const struct texture_image *base = &t->image[smp->first];

    switch (s->min_filter) {
    case GL_NEAREST:                smp->min_img = GL_NEAREST; smp->mip = 0; break;
    case GL_LINEAR:                 smp->min_img = GL_LINEAR;  smp->mip = 0; break;
    case GL_NEAREST_MIPMAP_NEAREST: smp->min_img = GL_NEAREST; smp->mip = 1; break;
    case GL_LINEAR_MIPMAP_NEAREST:  smp->min_img = GL_LINEAR;  smp->mip = 1; break;
    case GL_NEAREST_MIPMAP_LINEAR:  smp->min_img = GL_NEAREST; smp->mip = 2; break;
    default:                        smp->min_img = GL_LINEAR;  smp->mip = 2; break;
    }
    smp->mag_img = s->mag_filter;
    smp->need_lod = smp->mip != 0 || smp->min_img != smp->mag_img;

    /* §1: the AoS path needs an 8-bit format and only REPEAT / CLAMP_TO_EDGE on the used axes. */
    const bool simple_s = s->wrap_s == GL_REPEAT || s->wrap_s == GL_CLAMP_TO_EDGE;
    const bool simple_t = dims == 1 || s->wrap_t == GL_REPEAT || s->wrap_t == GL_CLAMP_TO_EDGE;
    smp->aos = !base->wide && simple_s && simple_t;

    /* §3.3: bias and LOD clamps as st_convert_sampler / lp_sampler_static_sampler_state set them. */
    /* Measured: the texture's and the unit's biases are quantised each (a single quantisation of their
     * sum differs), then added; the sum is clamped again (not measured beyond +-16). */
    smp->bias = quantize_bias(quantize_bias(s->lod_bias) + quantize_bias(unit_bias));
    float min_lod = s->min_lod > 0.0f ? s->min_lod : 0.0f;
    float max_lod = s->max_lod;
    smp->min_lod = min_lod;
    smp->max_lod = max_lod;
    if (min_lod == max_lod) {
        smp->min_max_equal = true;
    } else {
        smp->apply_min = min_lod > 0.0f;
        smp->apply_max = max_lod < 15.0f;   /* PIPE_MAX_TEXTURE_LEVELS - 1 */
    }
    smp->fast = smp->bias == 0.0f && !smp->apply_min && !smp->apply_max && !smp->min_max_equal && smp->mip != 2;

    /* §4.3: the border colour adjusted to the base format (st_translate_color), clamped for unorm. */
    float bc[4];
    memcpy(bc, s->border_color, sizeof(bc));
    switch (base->base_format) {
    case GL_ALPHA:           bc[0] = bc[1] = bc[2] = 0.0f; break;
    case GL_LUMINANCE:       bc[1] = bc[2] = bc[0]; bc[3] = 1.0f; break;
    case GL_LUMINANCE_ALPHA: bc[1] = bc[2] = bc[0]; break;
    case GL_INTENSITY:       bc[1] = bc[2] = bc[3] = bc[0]; break;
    case GL_RGB:             bc[3] = 1.0f; break;
    default: break;
    }
    for (int c = 0; c < 4; c++) {
        const float v = bc[c];
        smp->border[c] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    }
}

/* ---- LOD ----------------------------------------------------------------------------------- */

static uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    return u;
}

/* lp_build_fast_log2: ((float)(exponent - 128) + mantissa in [1,2)) — here with the 0.5 of sqrt. */
static float fast_log2_half(float rho2)
{
    const uint32_t b = float_bits(rho2);
    const int e = (int)((b >> 23) & 255u);
    const uint32_t mb = (b & 0x007fffffu) | 0x3f800000u;
    float m;
    memcpy(&m, &mb, 4);
    return ((float)(e - 128) + m) * 0.5f;
}

void sampler_quad_lod(const struct sampler *smp, const float tl[2], const float tr[2], const float bl[2],
                      struct lod_choice *lod)
{
    lod->minified = false;
    lod->l0 = lod->l1 = smp->first;
    lod->frac = 0.0f;
    lod->w8 = 0;
    if (!smp->need_lod)
        return;
    const struct texture_image *base = &smp->tex->image[smp->first];
    const float wb = (float)base->width, hb = (float)base->height;
    const float dsdx = tr[0] - tl[0], dsdy = bl[0] - tl[0];
    float rho2, rho = 0.0f;
    if (smp->dims == 2) {
        const float dtdx = tr[1] - tl[1], dtdy = bl[1] - tl[1];
        float a = dsdx * wb, b = dsdy * wb, c = dtdx * hb, d = dtdy * hb;
        a = a * a;
        b = b * b;
        c = c * c;
        d = d * d;
        const float rx = a + c, ry = b + d;
        rho2 = rx > ry ? rx : ry;
    } else {
        const float ax = fabsf(dsdx), ay = fabsf(dsdy);
        rho = (ax > ay ? ax : ay) * wb;
        rho2 = rho * rho;
    }

    if (smp->fast) {
        int offset;
        if (smp->dims == 2) {
            lod->minified = rho2 > 1.0f;
            const int e = (int)((float_bits(rho2) >> 23) & 255u);
            offset = (e - 127 + 1) >> 1;
        } else {
            lod->minified = rho > 1.0f;
            const float r = rho * (float)M_SQRT2;
            offset = (int)((float_bits(r) >> 23) & 255u) - 127;
        }
        if (!lod->minified || smp->mip == 0)
            return;
        int level = smp->first + offset;
        if (level < smp->first) level = smp->first;
        if (level > smp->last) level = smp->last;
        lod->l0 = lod->l1 = level;
        return;
    }

    float l;
    if (smp->min_max_equal) {
        l = smp->min_lod;
    } else {
        l = fast_log2_half(rho2);
        l = l + smp->bias;
        if (smp->apply_max)
            l = l < smp->max_lod ? l : smp->max_lod;
        if (smp->apply_min)
            l = l > smp->min_lod ? l : smp->min_lod;
    }
    lod->minified = l > 0.0f;
    if (!lod->minified || smp->mip == 0)
        return;
    if (smp->mip == 1) {
        int level = smp->first + cvt_rne(l);
        if (level < smp->first) level = smp->first;
        if (level > smp->last) level = smp->last;
        lod->l0 = lod->l1 = level;
        return;
    }
    const float ip = floorf(l);
    const float fp = l - ip;
    const int l0 = smp->first + cvt_trunc(ip);
    if (l0 < smp->first) {
        lod->l0 = lod->l1 = smp->first;
    } else if (l0 >= smp->last) {
        lod->l0 = lod->l1 = smp->last;
    } else {
        lod->l0 = l0;
        lod->l1 = l0 + 1;
        lod->frac = fp;
        lod->w8 = cvt_trunc(fp * 256.0f);
    }
}

/* ---- AoS (8-bit) path ---------------------------------------------------------------------- */

static inline int lerp8(int w, int a, int b)
{
    const int t = w * (b - a) * 128 + 16384;
    return (a + (t >> 15)) & 255;   /* arithmetic shift (pmulhrsw) */
}

static int aos_nearest_index(float s, int n, GLenum wrap)
{
    const float nf = (float)n;
    if (wrap == GL_REPEAT) {
        if (is_pot(n))
            return ifloor(s * nf) & (n - 1);
        float f = s - floorf(s);
        if (f > 0.99999994f) f = 0.99999994f;
        return cvt_trunc(f * nf);
    }
    int i = ifloor(s * nf);   /* CLAMP_TO_EDGE */
    if (i < 0) i = 0;
    if (i > n - 1) i = n - 1;
    return i;
}

static inline void aos_linear_index(float s, int n, GLenum wrap, int *i0, int *i1, int *w)
{
    if (wrap == GL_REPEAT && !is_pot(n)) {
        const float f = s - floorf(s);
        const int u = cvt_rne(f * (float)n * 256.0f) - 128;
        *w = u & 255;
        int x0 = u >> 8;
        if (x0 < 0) x0 = n - 1;
        if (x0 > n - 1) x0 = n - 1;
        *i0 = x0;
        *i1 = x0 == n - 1 ? 0 : x0 + 1;
        return;
    }
    const int u = cvt_rne(s * (float)(n * 256)) - 128;
    *w = u & 255;
    int x0 = u >> 8, x1 = x0 + 1;
    if (wrap == GL_REPEAT) {
        x0 &= n - 1;
        x1 &= n - 1;
    } else {
        if (x0 < 0) x0 = 0;
        if (x0 > n - 1) x0 = n - 1;
        if (x1 < 0) x1 = 0;
        if (x1 > n - 1) x1 = n - 1;
    }
    *i0 = x0;
    *i1 = x1;
}

#if defined(__SSE2__)
/* lerp8 on the four channels at once, in 32-bit lanes: the same integers.  pmaddwd multiplies the low
 * 16 bits of each lane (b - a, within +-255, and w * 128 <= 32640, whose high half is 0) exactly. */
static inline __m128i lerp8_4(__m128i w128, __m128i a, __m128i b)
{
    const __m128i t = _mm_add_epi32(_mm_madd_epi16(_mm_sub_epi32(b, a), w128), _mm_set1_epi32(16384));
    return _mm_and_si128(_mm_add_epi32(a, _mm_srai_epi32(t, 15)), _mm_set1_epi32(255));
}

static inline __m128i texel4(const uint8_t *p)
{
    int32_t v;
    memcpy(&v, p, 4);
    const __m128i zero = _mm_setzero_si128();
    return _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(v), zero), zero);
}

/* The bilinear blend of texels p00 p01 (row y0) and p10 p11 (row y1): lerp across, then down. */
static void aos_bilinear_sse2(const uint8_t *p00, const uint8_t *p01, const uint8_t *p10, const uint8_t *p11,
                              int ws, int wt, int out[4])
{
    const __m128i vws = _mm_set1_epi32(ws * 128), vwt = _mm_set1_epi32(wt * 128);
    const __m128i v0 = lerp8_4(vws, texel4(p00), texel4(p01));
    const __m128i v1 = lerp8_4(vws, texel4(p10), texel4(p11));
    _mm_storeu_si128((__m128i *)(void *)out, lerp8_4(vwt, v0, v1));
}
#endif

static void aos_level(const struct sampler *smp, int level, GLenum filter, float s, float t, int out[4])
{
    const struct texture_image *img = &smp->tex->image[level];
    const struct sampler_state *ss = &smp->tex->sampler;
    const int w = img->width, h = img->height;
    const uint8_t *tx = img->texels8;
    if (filter == GL_NEAREST) {
        const int x = aos_nearest_index(s, w, ss->wrap_s);
        const int y = smp->dims == 2 ? aos_nearest_index(t, h, ss->wrap_t) : 0;
        const uint8_t *p = tx + ((size_t)y * (size_t)w + (size_t)x) * 4;
        for (int c = 0; c < 4; c++)
            out[c] = p[c];
        return;
    }
    int x0, x1, ws;
    aos_linear_index(s, w, ss->wrap_s, &x0, &x1, &ws);
    if (smp->dims == 1) {
        const uint8_t *a = tx + (size_t)x0 * 4, *b = tx + (size_t)x1 * 4;
        for (int c = 0; c < 4; c++)
            out[c] = lerp8(ws, a[c], b[c]);
        return;
    }
    int y0, y1, wt;
    aos_linear_index(t, h, ss->wrap_t, &y0, &y1, &wt);
    const uint8_t *r0 = tx + (size_t)y0 * (size_t)w * 4, *r1 = tx + (size_t)y1 * (size_t)w * 4;
#if defined(__SSE2__)
    aos_bilinear_sse2(r0 + x0 * 4, r0 + x1 * 4, r1 + x0 * 4, r1 + x1 * 4, ws, wt, out);
#else
    for (int c = 0; c < 4; c++) {
        const int v0 = lerp8(ws, r0[x0 * 4 + c], r0[x1 * 4 + c]);
        const int v1 = lerp8(ws, r1[x0 * 4 + c], r1[x1 * 4 + c]);
        out[c] = lerp8(wt, v0, v1);
    }
#endif
}

/* ---- float (SoA) path ---------------------------------------------------------------------- */

static float mirror(float x)
{
    const float h = x * 0.5f;
    const float v = fabsf(2.0f * (h - rintf(h)));
    return v > 0.0f ? v : 0.0f;
}

static float fract(float x)
{
    return x - floorf(x);
}

static int soa_nearest_index(float s, int n, GLenum wrap)
{
    const float nf = (float)n;
    switch (wrap) {
    case GL_REPEAT:
        if (is_pot(n))
            return ifloor(s * nf) & (n - 1);
        {
            float f = fract(s);
            if (f > 0.99999994f) f = 0.99999994f;
            return cvt_trunc(f * nf);
        }
    case GL_MIRRORED_REPEAT: {
        int i = cvt_trunc(mirror(s) * nf);
        return i < n - 1 ? i : n - 1;
    }
    default: {   /* CLAMP, CLAMP_TO_EDGE (and CLAMP_TO_BORDER treated alike) */
        int i = cvt_trunc(s * nf);
        if (i < 0) i = 0;
        if (i > n - 1) i = n - 1;
        return i;
    }
    }
}

/* x0, x1 (may be out of range for GL_CLAMP: then the border colour is used) and the weight. */
static void soa_linear_index(float s, int n, GLenum wrap, int *i0, int *i1, float *w)
{
    const float nf = (float)n;
    switch (wrap) {
    case GL_REPEAT:
        if (is_pot(n)) {
            const float c = s * nf - 0.5f;
            const float fl = floorf(c);
            const int x = cvt_trunc(fl);
            *i0 = x & (n - 1);
            *i1 = (x + 1) & (n - 1);
            *w = c - fl;
        } else {
            const float c = fract(s) * nf - 0.5f;
            const float fl = floorf(c);
            int x0 = cvt_trunc(fl);
            *w = c - fl;
            if (c < 0.0f) x0 = n - 1;
            *i0 = x0;
            *i1 = x0 == n - 1 ? 0 : x0 + 1;
        }
        return;
    case GL_CLAMP: {
        float c = s * nf;
        c = c > 0.0f ? (c < nf ? c : nf) : 0.0f;
        c = c - 0.5f;
        const float fl = floorf(c);
        *i0 = cvt_trunc(fl);
        *i1 = *i0 + 1;
        *w = c - fl;
        return;
    }
    case GL_MIRRORED_REPEAT: {
        const float c = mirror(s) * nf - 0.5f;
        const float fl = floorf(c);
        int x0 = cvt_trunc(fl), x1 = x0 + 1;
        *w = c - fl;
        if (x0 < 0) x0 = 0;
        if (x1 > n - 1) x1 = n - 1;
        *i0 = x0;
        *i1 = x1;
        return;
    }
    default: {   /* CLAMP_TO_EDGE */
        float c = s * nf;
        c = c < nf ? c : nf;
        c = c - 0.5f;
        c = c > 0.0f ? c : 0.0f;
        const float fl = floorf(c);
        int x0 = cvt_trunc(fl);
        *w = c - fl;
        *i0 = x0;
        *i1 = x0 + 1 < n - 1 ? x0 + 1 : n - 1;
        return;
    }
    }
}

static void soa_texel(const struct sampler *smp, const struct texture_image *img, int x, int y, float out[4])
{
    if (x < 0 || x >= img->width || y < 0 || y >= img->height) {
        memcpy(out, smp->border, 4 * sizeof(float));
        return;
    }
    const uint16_t *p = img->raw + ((size_t)y * (size_t)img->width + (size_t)x) * 4;
    for (int c = 0; c < 4; c++)
        out[c] = (float)p[c] * (float)(1.0 / (double)img->max[c]);
}

static inline float flerp(float w, float a, float b)
{
    return w * (b - a) + a;
}

static void soa_level(const struct sampler *smp, int level, GLenum filter, float s, float t, float out[4])
{
    const struct texture_image *img = &smp->tex->image[level];
    const struct sampler_state *ss = &smp->tex->sampler;
    if (filter == GL_NEAREST) {
        const int x = soa_nearest_index(s, img->width, ss->wrap_s);
        const int y = smp->dims == 2 ? soa_nearest_index(t, img->height, ss->wrap_t) : 0;
        soa_texel(smp, img, x, y, out);
        return;
    }
    int x0, x1;
    float ws;
    soa_linear_index(s, img->width, ss->wrap_s, &x0, &x1, &ws);
    float a[4], b[4];
    if (smp->dims == 1) {
        soa_texel(smp, img, x0, 0, a);
        soa_texel(smp, img, x1, 0, b);
        for (int c = 0; c < 4; c++)
            out[c] = flerp(ws, a[c], b[c]);
        return;
    }
    int y0, y1;
    float wt;
    soa_linear_index(t, img->height, ss->wrap_t, &y0, &y1, &wt);
    float cc[4], d[4];
    soa_texel(smp, img, x0, y0, a);
    soa_texel(smp, img, x1, y0, b);
    soa_texel(smp, img, x0, y1, cc);
    soa_texel(smp, img, x1, y1, d);
    for (int c = 0; c < 4; c++) {
        const float v0 = flerp(ws, a[c], b[c]);
        const float v1 = flerp(ws, cc[c], d[c]);
        out[c] = flerp(wt, v0, v1);
    }
}

void sampler_fetch(const struct sampler *smp, const struct lod_choice *lod, float s, float t, float rgba[4])
{
    const GLenum filter = lod->minified ? smp->min_img : smp->mag_img;
    if (smp->aos) {
        int c0[4];
        aos_level(smp, lod->l0, filter, s, t, c0);
        if (lod->minified && smp->mip == 2 && lod->w8 > 0 && lod->l1 != lod->l0) {
            int c1[4];
            aos_level(smp, lod->l1, filter, s, t, c1);
            for (int c = 0; c < 4; c++)
                c0[c] = lerp8(lod->w8, c0[c], c1[c]);
        }
#if defined(__SSE2__)
        /* the same conversion and product in each lane (cvtdq2ps, mulps) */
        _mm_storeu_ps(rgba, _mm_mul_ps(_mm_cvtepi32_ps(_mm_loadu_si128((const __m128i *)(const void *)c0)),
                                       _mm_set1_ps((float)(1.0 / 255.0))));
#else
        for (int c = 0; c < 4; c++)
            rgba[c] = (float)c0[c] * (float)(1.0 / 255.0);
#endif
        return;
    }
    soa_level(smp, lod->l0, filter, s, t, rgba);
    if (lod->minified && smp->mip == 2 && lod->frac > 0.0f && lod->l1 != lod->l0) {
        float c1[4];
        soa_level(smp, lod->l1, filter, s, t, c1);
        for (int c = 0; c < 4; c++)
            rgba[c] = flerp(lod->frac, rgba[c], c1[c]);
    }
}
