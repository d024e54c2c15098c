/*
 * span_simd.c — the SSE2 versions of the span kernels (span_kernels.h), lane for lane the scalar
 * reference's IEEE operations in span_kernels.c (see the exactness notes there); tests/simd/ checks
 * identical bits on random inputs.
 */
#include "rasterize/span_kernels.h"

#include <string.h>

#if defined(__x86_64__) || defined(__SSE2__)
#include <emmintrin.h>
#define HAVE_SSE2 1
#endif

/* ---- SSE2 -------------------------------------------------------------------------------------- */
/* The eval and conversion kernels process whole groups of 4 and may read and write up to n rounded up
 * to 4 (the span arrays have SPAN_MAX, a multiple of 4, entries); the kernels that touch the
 * framebuffer finish with the scalar code instead. */

#ifdef HAVE_SSE2

static inline __m128 lane_x(int x)
{
    return _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(x), _mm_setr_epi32(0, 1, 2, 3)));
}

void span_eval_z_sse2(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z)
{
    const __m128 va0 = _mm_set1_ps(a0), vdx = _mm_set1_ps(dadx), vdy = _mm_set1_ps(dady * fy);
    const __m128 voff = _mm_set1_ps(off), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    for (int i = 0; i < n; i += 4) {
        __m128 v = _mm_add_ps(vdy, _mm_add_ps(_mm_mul_ps(vdx, lane_x(x0 + i)), va0));
        if (offset)
            v = _mm_add_ps(v, voff);
        _mm_storeu_ps(z + i, _mm_min_ps(_mm_max_ps(v, zero), one));
    }
}

void span_eval_rw_sse2(float a0, float dadx, float dady, float fy, int x0, int n, float *rw)
{
    const __m128 va0 = _mm_set1_ps(a0), vdx = _mm_set1_ps(dadx), vdy = _mm_set1_ps(dady * fy);
    const __m128 one = _mm_set1_ps(1.0f);
    for (int i = 0; i < n; i += 4) {
        const __m128 v = _mm_add_ps(vdy, _mm_add_ps(_mm_mul_ps(vdx, lane_x(x0 + i)), va0));
        _mm_storeu_ps(rw + i, _mm_div_ps(one, v));
    }
}

void span_eval_attr_sse2(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst)
{
    const __m128 va0 = _mm_set1_ps(a0), vdx = _mm_set1_ps(dadx), vdy = _mm_set1_ps(dady * fy);
    for (int i = 0; i < n; i += 4) {
        const __m128 v = _mm_add_ps(vdy, _mm_add_ps(_mm_mul_ps(vdx, lane_x(x0 + i)), va0));
        _mm_storeu_ps(dst + i, _mm_mul_ps(v, _mm_loadu_ps(rw + i)));
    }
}

void span_fill_sse2(float v, int n, float *dst)
{
    const __m128 vv = _mm_set1_ps(v);
    for (int i = 0; i < n; i += 4)
        _mm_storeu_ps(dst + i, vv);
}

static inline __m128i live_mask4(const uint8_t *live)
{
    int32_t w;
    memcpy(&w, live, 4);
    const __m128i zero = _mm_setzero_si128();
    const __m128i b = _mm_cvtsi32_si128(w);
    const __m128i d = _mm_unpacklo_epi16(_mm_unpacklo_epi8(b, zero), zero);
    return _mm_cmpgt_epi32(d, zero);    /* live values are 0 or 1 */
}

static inline void store_live4(uint8_t *live, __m128i mask)
{
    const __m128i p = _mm_packs_epi16(_mm_packs_epi32(mask, mask), mask);
    const int32_t w = _mm_cvtsi128_si32(_mm_and_si128(p, _mm_set1_epi8(1)));
    memcpy(live, &w, 4);
}

/* Bits set in a 4-bit movemask (__builtin_popcount is a libgcc call without -mpopcnt). */
static const unsigned char live_count4[16] = { 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4 };

/* Four Z24 or Z16 depth values of z (in [0, 1]), and whether each passes func (1..7) against the stored s. */
static inline __m128i depth_value4(bool z16, __m128 zf)
{
    return z16 ? _mm_and_si128(_mm_castps_si128(_mm_add_ps(_mm_mul_ps(zf, _mm_set1_ps(65535.0f / 65536.0f)),
                                                           _mm_set1_ps(128.0f))),
                               _mm_set1_epi32(0xffff))
               : _mm_cvtps_epi32(_mm_mul_ps(zf, _mm_set1_ps(16777215.0f)));
}

static inline __m128i depth_pass4(unsigned func, __m128i v, __m128i s)
{
    /* unsigned compares as signed ones on sign-flipped values */
    const __m128i sign = _mm_set1_epi32((int)0x80000000u), ones = _mm_set1_epi32(-1);
    const __m128i vs = _mm_xor_si128(v, sign), ss = _mm_xor_si128(s, sign);
    switch (func) {
    case 1: return _mm_cmplt_epi32(vs, ss);
    case 2: return _mm_cmpeq_epi32(vs, ss);
    case 3: return _mm_xor_si128(_mm_cmpgt_epi32(vs, ss), ones);
    case 4: return _mm_cmpgt_epi32(vs, ss);
    case 5: return _mm_xor_si128(_mm_cmpeq_epi32(vs, ss), ones);
    case 6: return _mm_xor_si128(_mm_cmplt_epi32(vs, ss), ones);
    default: return ones;
    }
}

int span_depth_test_sse2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n)
{
    func &= 7u;
    if (func == 0)
        return span_depth_test_scalar(func, z16, zwrite, z, zrow, live, n);
    int left = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        int32_t lw;
        memcpy(&lw, live + i, 4);
        if (!lw)
            continue;
        const __m128i v = depth_value4(z16, _mm_loadu_ps(z + i));
        const __m128i s = _mm_loadu_si128((const __m128i *)(zrow + i));
        __m128i pass = depth_pass4(func, v, s);
        pass = _mm_and_si128(pass, live_mask4(live + i));
        if (zwrite)
            _mm_storeu_si128((__m128i *)(zrow + i),
                             _mm_or_si128(_mm_and_si128(pass, v), _mm_andnot_si128(pass, s)));
        store_live4(live + i, pass);
        left += live_count4[_mm_movemask_ps(_mm_castsi128_ps(pass))];
    }
    if (i < n)
        left += span_depth_test_scalar(func, z16, zwrite, z + i, zrow + i, live + i, n - i);
    return left;
}

static inline __m128i unorm8_4(const float *c)
{
    const __m128 t = _mm_mul_ps(_mm_min_ps(_mm_loadu_ps(c), _mm_set1_ps(1.0f)), _mm_set1_ps(255.0f));
    return _mm_cvtps_epi32(t);
}

static inline __m128i unorm8_4v(__m128 c)
{
    return _mm_cvtps_epi32(_mm_mul_ps(_mm_min_ps(c, _mm_set1_ps(1.0f)), _mm_set1_ps(255.0f)));
}

/* Four pixels' RGBA8 bytes from the four channels' unorm8 values (saturating packs). */
static inline __m128i pack_rgba8_4(__m128i r, __m128i g, __m128i b, __m128i a)
{
    const __m128i p = _mm_packus_epi16(_mm_packs_epi32(r, g), _mm_packs_epi32(b, a));   /* r0..3 g0..3 b0..3 a0..3 */
    const __m128i t = _mm_unpacklo_epi8(p, _mm_srli_si128(p, 8));    /* r0 b0 r1 b1 .. g0 a0 g1 a1 .. */
    return _mm_unpacklo_epi8(t, _mm_srli_si128(t, 8));
}

void span_to_rgba8_sse2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out)
{
    for (int i = 0; i < n; i += 4)
        _mm_storeu_si128((__m128i *)(out + 4 * i),
                         pack_rgba8_4(unorm8_4(r + i), unorm8_4(g + i), unorm8_4(b + i), unorm8_4(a + i)));
}

/* One run: whole groups of 4; the last n % 4 fragments by the scalar reference (same bits, at the same x). */
static void direct_run_sse2(const struct span_direct *d, const struct span_run *run, uint32_t *depth, uint8_t *color,
                            int stride)
{
    const float fy = (float)run->y;
    const int x0 = run->x0, n = run->n;
    const size_t base = (size_t)run->y * (size_t)stride + (size_t)x0;
    uint32_t *zrow = depth ? depth + base : NULL;
    uint8_t *crow = color + 4 * base;
    const unsigned func = d->func & 7u;
    if (d->depth && func == 0)
        return;   /* GL_NEVER */
    const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
    const __m128 za0 = _mm_set1_ps(d->z.a0), zdx = _mm_set1_ps(d->z.dadx), zdy = _mm_set1_ps(d->z.dady * fy);
    const __m128 wa0 = _mm_set1_ps(d->w.a0), wdx = _mm_set1_ps(d->w.dadx), wdy = _mm_set1_ps(d->w.dady * fy);
    const __m128 voff = _mm_set1_ps(d->off);
    __m128 ca0[4], cdx[4], cdy[4];
    for (int ch = 0; ch < 4; ch++) {
        ca0[ch] = _mm_set1_ps(d->constant[ch] ? d->value[ch] : d->c[ch].a0);
        cdx[ch] = _mm_set1_ps(d->c[ch].dadx);
        cdy[ch] = _mm_set1_ps(d->c[ch].dady * fy);
    }
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        const __m128 fx = lane_x(x0 + i);
        __m128i pass = _mm_set1_epi32(-1);
        if (d->depth) {
            __m128 zf = _mm_add_ps(zdy, _mm_add_ps(_mm_mul_ps(zdx, fx), za0));
            if (d->offset)
                zf = _mm_add_ps(zf, voff);
            const __m128i v = depth_value4(d->z16, _mm_min_ps(_mm_max_ps(zf, zero), one));
            const __m128i s = _mm_loadu_si128((const __m128i *)(zrow + i));
            pass = depth_pass4(func, v, s);
            const int m = _mm_movemask_ps(_mm_castsi128_ps(pass));
            if (!m)
                continue;
            if (d->zwrite)
                _mm_storeu_si128((__m128i *)(zrow + i), _mm_or_si128(_mm_and_si128(pass, v), _mm_andnot_si128(pass, s)));
        }
        const __m128 rw = _mm_div_ps(one, _mm_add_ps(wdy, _mm_add_ps(_mm_mul_ps(wdx, fx), wa0)));
        __m128i u[4];
        for (int ch = 0; ch < 4; ch++)
            u[ch] = unorm8_4v(d->constant[ch] ? ca0[ch]
                                              : _mm_mul_ps(_mm_add_ps(cdy[ch], _mm_add_ps(_mm_mul_ps(cdx[ch], fx), ca0[ch])), rw));
        const __m128i px = pack_rgba8_4(u[0], u[1], u[2], u[3]);
        __m128i *dst = (__m128i *)(void *)(crow + 4 * i);
        _mm_storeu_si128(dst, _mm_or_si128(_mm_and_si128(pass, px), _mm_andnot_si128(pass, _mm_loadu_si128(dst))));
    }
    if (i < n) {
        const struct span_run tail = { run->y, x0 + i, n - i };
        span_direct_rgba8_scalar(d, &tail, 1, depth, color, stride);
    }
}

void span_direct_rgba8_sse2(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                            uint8_t *color, int stride)
{
    for (int r = 0; r < nruns; r++)
        direct_run_sse2(d, &runs[r], depth, color, stride);
}

void span_store_rgba8_sse2(const uint8_t *src, const uint8_t *live, int n, uint8_t *dst)
{
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        uint32_t lw;
        memcpy(&lw, live + i, 4);
        if (!lw)
            continue;
        const __m128i s = _mm_loadu_si128((const __m128i *)(src + 4 * i));
        if (lw == 0x01010101u) {
            _mm_storeu_si128((__m128i *)(dst + 4 * i), s);
        } else {
            const __m128i m = live_mask4(live + i);
            const __m128i d = _mm_loadu_si128((const __m128i *)(dst + 4 * i));
            _mm_storeu_si128((__m128i *)(dst + 4 * i), _mm_or_si128(_mm_and_si128(m, s), _mm_andnot_si128(m, d)));
        }
    }
    if (i < n)
        span_store_rgba8_scalar(src + 4 * i, live + i, n - i, dst + 4 * i);
}

#else /* no SSE2: the SIMD names fall back to the reference */

void span_eval_z_sse2(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z)
{
    span_eval_z_scalar(a0, dadx, dady, fy, x0, n, offset, off, z);
}
void span_eval_rw_sse2(float a0, float dadx, float dady, float fy, int x0, int n, float *rw)
{
    span_eval_rw_scalar(a0, dadx, dady, fy, x0, n, rw);
}
void span_eval_attr_sse2(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst)
{
    span_eval_attr_scalar(a0, dadx, dady, fy, x0, n, rw, dst);
}
void span_fill_sse2(float v, int n, float *dst)
{
    span_fill_scalar(v, n, dst);
}
int span_depth_test_sse2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n)
{
    return span_depth_test_scalar(func, z16, zwrite, z, zrow, live, n);
}
void span_to_rgba8_sse2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out)
{
    span_to_rgba8_scalar(r, g, b, a, n, out);
}
void span_store_rgba8_sse2(const uint8_t *src, const uint8_t *live, int n, uint8_t *dst)
{
    span_store_rgba8_scalar(src, live, n, dst);
}
void span_direct_rgba8_sse2(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                            uint8_t *color, int stride)
{
    span_direct_rgba8_scalar(d, runs, nruns, depth, color, stride);
}

#endif
