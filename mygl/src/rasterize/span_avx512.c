/*
 * span_avx512.c — the direct kernel (span_direct_rgba8, span_kernels.h) in 16 lanes, chosen at run time
 * when the CPU has AVX-512F (MYGL_SIMD=avx2 keeps the AVX2 version).  The same IEEE operations in the
 * same order as the scalar reference, lane by lane (vmulps/vaddps/vdivps/vminps/vmaxps/vcvtps2dq in the
 * default round-to-nearest-even mode; no FMA: compiled for "avx512f" only, and the build has
 * -ffp-contract=off).  Lane masks replace the AVX2 version's masked loads and stores: a run's last group
 * touches exactly its own depth values and pixels.  The other span kernels have no 16-lane form; with
 * this level they are the AVX2 ones.  tests/simd checks the bits against the scalar reference.
 */
#include "rasterize/span_kernels.h"
#include "rasterize/span_direct_dispatch.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define AVX512_FN __attribute__((target("avx512f")))

bool span_cpu_has_avx512(void)
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f");
}

AVX512_FN static inline __m512 plane16(__m512 dy, __m512 dx, __m512 a0, __m512 fx)
{
    return _mm512_add_ps(dy, _mm512_add_ps(_mm512_mul_ps(dx, fx), a0));
}

/* unorm8 of 16 values: min(c, 1) * 255 rounded to nearest even; vminps returns its second operand (1)
 * for NaN, like the scalar `c < 1 ? c : 1`.  Values not > 0 convert to <= 0 (INT_MIN for -inf and
 * huge negatives), which the max with 0 turns into 0, as the SSE2/AVX2 saturating packs do. */
AVX512_FN static inline __m512i unorm8_16(__m512 c)
{
    const __m512i v = _mm512_cvtps_epi32(_mm512_mul_ps(_mm512_min_ps(c, _mm512_set1_ps(1.0f)), _mm512_set1_ps(255.0f)));
    return _mm512_max_epi32(v, _mm512_setzero_si512());
}

AVX512_FN static inline __m512i pack16(__m512i r, __m512i g, __m512i b, __m512i a)
{
    return _mm512_or_si512(_mm512_or_si512(r, _mm512_slli_epi32(g, 8)),
                           _mm512_or_si512(_mm512_slli_epi32(b, 16), _mm512_slli_epi32(a, 24)));
}

AVX512_FN static inline __m512i channel16(__m512 dy, __m512 dx, __m512 a0, __m512 fx, __m512 rw, int kind,
                                          __m512 value, __mmask16 cmask)
{
    __m512 c = _mm512_mul_ps(plane16(dy, dx, a0, fx), rw);
    if (kind == SPAN_COLOR_MIXED)
        c = _mm512_mask_mov_ps(c, cmask, value);
    return unorm8_16(c);
}

/* Depth compares on llvmpipe's unsigned values, func 1..7 (span_depth_test). */
AVX512_FN static inline __mmask16 depth_pass16(unsigned func, __m512i v, __m512i s)
{
    switch (func) {
    case 1: return _mm512_cmplt_epu32_mask(v, s);
    case 2: return _mm512_cmpeq_epu32_mask(v, s);
    case 3: return _mm512_cmple_epu32_mask(v, s);
    case 4: return _mm512_cmpgt_epu32_mask(v, s);
    case 5: return _mm512_cmpneq_epu32_mask(v, s);
    case 6: return _mm512_cmpge_epu32_mask(v, s);
    default: return 0xffff;
    }
}

AVX512_FN static inline __attribute__((always_inline)) void direct_runs16(const struct span_direct *d,
                                                                           const struct span_run *runs, int nruns,
                                                                           uint32_t *depth, uint8_t *color,
                                                                           int stride, unsigned func, int kind)
{
    const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
    const __m512 za0 = _mm512_set1_ps(d->z.a0), zdx = _mm512_set1_ps(d->z.dadx), voff = _mm512_set1_ps(d->off);
    const __m512 wa0 = _mm512_set1_ps(d->w.a0), wdx = _mm512_set1_ps(d->w.dadx);
    const __m512 ca0[4] = { _mm512_set1_ps(d->c[0].a0), _mm512_set1_ps(d->c[1].a0), _mm512_set1_ps(d->c[2].a0),
                            _mm512_set1_ps(d->c[3].a0) };
    const __m512 cdx[4] = { _mm512_set1_ps(d->c[0].dadx), _mm512_set1_ps(d->c[1].dadx),
                            _mm512_set1_ps(d->c[2].dadx), _mm512_set1_ps(d->c[3].dadx) };
    const __m512 cval[4] = { _mm512_set1_ps(d->value[0]), _mm512_set1_ps(d->value[1]), _mm512_set1_ps(d->value[2]),
                             _mm512_set1_ps(d->value[3]) };
    const __mmask16 cmask[4] = { d->constant[0] ? 0xffff : 0, d->constant[1] ? 0xffff : 0,
                                 d->constant[2] ? 0xffff : 0, d->constant[3] ? 0xffff : 0 };
    const __m512i flat_px = pack16(unorm8_16(cval[0]), unorm8_16(cval[1]), unorm8_16(cval[2]), unorm8_16(cval[3]));
    const __m512i lane_index = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512 k24 = _mm512_set1_ps(16777215.0f), k16 = _mm512_set1_ps(65535.0f / 65536.0f);
    const __m512 k128 = _mm512_set1_ps(128.0f);
    const __m512i lo16 = _mm512_set1_epi32(0xffff);
    for (int r = 0; r < nruns; r++) {
        const float fy = (float)runs[r].y;
        const int x0 = runs[r].x0, n = runs[r].n;
        const size_t base = (size_t)runs[r].y * (size_t)stride + (size_t)x0;
        const __m512 zdy = _mm512_set1_ps(d->z.dady * fy), wdy = _mm512_set1_ps(d->w.dady * fy);
        const __m512 cdy[4] = { _mm512_set1_ps(d->c[0].dady * fy), _mm512_set1_ps(d->c[1].dady * fy),
                                _mm512_set1_ps(d->c[2].dady * fy), _mm512_set1_ps(d->c[3].dady * fy) };
        for (int i = 0; i < n; i += 16) {
            const __mmask16 lanes = n - i >= 16 ? (__mmask16)0xffff : (__mmask16)((1u << (n - i)) - 1u);
            const __m512 fx = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(x0 + i), lane_index));
            __mmask16 pass = lanes;
            if (func != 0) {
                __m512 zf = plane16(zdy, zdx, za0, fx);
                if (d->offset)
                    zf = _mm512_add_ps(zf, voff);
                zf = _mm512_min_ps(_mm512_max_ps(zf, zero), one);
                const __m512i v = d->z16 ? _mm512_and_si512(_mm512_castps_si512(_mm512_add_ps(_mm512_mul_ps(zf, k16), k128)), lo16)
                                         : _mm512_cvtps_epi32(_mm512_mul_ps(zf, k24));
                uint32_t *zp = depth + base + i;
                const __m512i s = _mm512_maskz_loadu_epi32(lanes, zp);
                pass = depth_pass16(func, v, s) & lanes;
                if (!pass)
                    continue;
                if (d->zwrite)
                    _mm512_mask_storeu_epi32(zp, pass, v);
            }
            __m512i px;
            if (kind == SPAN_COLOR_FLAT) {
                px = flat_px;
            } else {
                const __m512 rw = _mm512_div_ps(one, plane16(wdy, wdx, wa0, fx));
                px = pack16(channel16(cdy[0], cdx[0], ca0[0], fx, rw, kind, cval[0], cmask[0]),
                            channel16(cdy[1], cdx[1], ca0[1], fx, rw, kind, cval[1], cmask[1]),
                            channel16(cdy[2], cdx[2], ca0[2], fx, rw, kind, cval[2], cmask[2]),
                            channel16(cdy[3], cdx[3], ca0[3], fx, rw, kind, cval[3], cmask[3]));
            }
            _mm512_mask_storeu_epi32(color + 4 * (base + (size_t)i), pass, px);
        }
    }
}

#define DIRECT_RUN(f, kind) direct_runs16(d, runs, nruns, depth, color, stride, f, kind)

AVX512_FN void span_direct_rgba8_avx512(const struct span_direct *d, const struct span_run *runs, int nruns,
                                        uint32_t *depth, uint8_t *color, int stride)
{
    SPAN_DIRECT_DISPATCH(d, DIRECT_RUN);
}

#else /* not x86-64 with GCC/Clang: no 16-lane version (span_kernels.h maps the name to the AVX2 one) */

bool span_cpu_has_avx512(void)
{
    return false;
}

#endif
