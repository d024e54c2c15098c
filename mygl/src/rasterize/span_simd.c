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

int span_depth_test_sse2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n)
{
    func &= 7u;
    if (func == 0)
        return span_depth_test_scalar(func, z16, zwrite, z, zrow, live, n);
    const __m128i sign = _mm_set1_epi32((int)0x80000000u), lo16 = _mm_set1_epi32(0xffff);
    const __m128 k24 = _mm_set1_ps(16777215.0f), k16 = _mm_set1_ps(65535.0f / 65536.0f);
    const __m128 k128 = _mm_set1_ps(128.0f);
    int left = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        int32_t lw;
        memcpy(&lw, live + i, 4);
        if (!lw)
            continue;
        const __m128 zf = _mm_loadu_ps(z + i);
        const __m128i v = z16 ? _mm_and_si128(_mm_castps_si128(_mm_add_ps(_mm_mul_ps(zf, k16), k128)), lo16)
                              : _mm_cvtps_epi32(_mm_mul_ps(zf, k24));
        const __m128i s = _mm_loadu_si128((const __m128i *)(zrow + i));
        const __m128i vs = _mm_xor_si128(v, sign), ss = _mm_xor_si128(s, sign);
        __m128i pass;
        switch (func) {
        case 1: pass = _mm_cmplt_epi32(vs, ss); break;
        case 2: pass = _mm_cmpeq_epi32(vs, ss); break;
        case 3: pass = _mm_xor_si128(_mm_cmpgt_epi32(vs, ss), _mm_set1_epi32(-1)); break;
        case 4: pass = _mm_cmpgt_epi32(vs, ss); break;
        case 5: pass = _mm_xor_si128(_mm_cmpeq_epi32(vs, ss), _mm_set1_epi32(-1)); break;
        case 6: pass = _mm_xor_si128(_mm_cmplt_epi32(vs, ss), _mm_set1_epi32(-1)); break;
        default: pass = _mm_set1_epi32(-1); break;
        }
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

void span_to_rgba8_sse2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out)
{
    for (int i = 0; i < n; i += 4) {
        const __m128i rg = _mm_packs_epi32(unorm8_4(r + i), unorm8_4(g + i));
        const __m128i ba = _mm_packs_epi32(unorm8_4(b + i), unorm8_4(a + i));
        const __m128i p = _mm_packus_epi16(rg, ba);                      /* r0..3 g0..3 b0..3 a0..3 */
        const __m128i t = _mm_unpacklo_epi8(p, _mm_srli_si128(p, 8));    /* r0 b0 r1 b1 .. g0 a0 g1 a1 .. */
        _mm_storeu_si128((__m128i *)(out + 4 * i), _mm_unpacklo_epi8(t, _mm_srli_si128(t, 8)));
    }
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

#endif
