/*
 * span_avx512.c — the direct kernel (span_direct_rgba8, span_kernels.h) in 16 lanes, chosen at run time
 * when the CPU has AVX-512F, BW and DQ (MYGL_SIMD=avx2 keeps the AVX2 version).  The same IEEE
 * operations in the same order as the scalar reference, lane by lane (vmulps/vaddps/vdivps/vminps/vmaxps/
 * vcvtps2dq in the default round-to-nearest-even mode; no FMA: compiled for "avx512f,avx512bw,avx512dq" only, and
 * the build has -ffp-contract=off).  Lane masks replace the AVX2 version's masked loads and stores: a
 * run's last group touches exactly its own depth values and pixels.  The other span kernels have no
 * 16-lane form; with this level they are the AVX2 ones.  tests/simd checks the bits against the scalar
 * reference.
 *
 * Fewer operations for the same bits: a colour channel whose bytes are known without its plane (a
 * constant, a plane equal to w's, a zero plane: span_direct_channel_modes) is not computed per pixel, 1/w
 * is not computed when no channel needs it, the lanes' x is stepped by 16.0f (exact: the buffers are at
 * most 16384 < 2^24 pixels wide), the four channels are packed with saturating packs (which also give
 * the 0 of values not > 0), and the usual depth state (Z24, no polygon offset, depth writes on) has loops
 * of its own.
 */
#include "rasterize/span_kernels.h"
#include "rasterize/span_direct_dispatch.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define AVX512_FN __attribute__((target("avx512f,avx512bw,avx512dq")))

bool span_cpu_has_avx512(void)
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512dq");
}

AVX512_FN static inline __m512 plane16(__m512 dy, __m512 dx, __m512 a0, __m512 fx)
{
    return _mm512_add_ps(dy, _mm512_add_ps(_mm512_mul_ps(dx, fx), a0));
}

/* min(c, 1) * 255 rounded to nearest even, as a signed 32-bit value; vminps returns its second operand (1)
 * for NaN, like the scalar `c < 1 ? c : 1`.  Values not > 0 convert to <= 0 (INT_MIN for -inf and huge
 * negatives), which pack16's unsigned saturation turns into 0, the scalar's `!(t > 0) -> 0`. */
AVX512_FN static inline __m512i unorm8_16(__m512 c)
{
    return _mm512_cvtps_epi32(_mm512_mul_ps(_mm512_min_ps(c, _mm512_set1_ps(1.0f)), _mm512_set1_ps(255.0f)));
}

/* Sixteen RGBA8 pixels from the channels' values (each <= 255): per 128-bit lane, the signed saturating
 * pack to 16 bits and the unsigned one to 8 bits give r0..3 g0..3 b0..3 a0..3 (negatives 0), and one byte
 * shuffle puts them in pixel order. */
AVX512_FN static inline __m512i pack16(__m512i r, __m512i g, __m512i b, __m512i a, __m512i order)
{
    return _mm512_shuffle_epi8(_mm512_packus_epi16(_mm512_packs_epi32(r, g), _mm512_packs_epi32(b, a)), order);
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

/* One colour channel's 32-bit values for pack16, by its mode (span_direct_channel_modes). */
AVX512_FN static inline __attribute__((always_inline)) __m512i channel16(int mode, __m512 dy, __m512 dx, __m512 a0,
                                                                          __m512 fx, __m512 rw, __mmask16 rw_nan,
                                                                          __m512i fixed)
{
    if (__builtin_expect(mode == SPAN_CH_PLANE, 1))
        return unorm8_16(_mm512_mul_ps(plane16(dy, dx, a0, fx), rw));
    if (mode == SPAN_CH_ZERO)
        return _mm512_maskz_mov_epi32(rw_nan, _mm512_set1_epi32(255));
    return fixed;
}

/* The runs, for depth function func (0: no depth test) and the depth state z16 / offset / zwrite (the
 * constants of an instantiation, or d's values); computed: some channel needs 1/w, else every pixel is
 * the fixed one. */
AVX512_FN static inline __attribute__((always_inline)) void direct_runs16(const struct span_direct *d,
                                                                           const struct span_run *runs, int nruns,
                                                                           uint32_t *depth, uint8_t *color,
                                                                           int stride, const struct span_channel_modes *m,
                                                                           unsigned func, bool computed, bool z16,
                                                                           bool offset, bool zwrite)
{
    const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps(), step = _mm512_set1_ps(16.0f);
    const __m512 za0 = _mm512_set1_ps(d->z.a0), zdx = _mm512_set1_ps(d->z.dadx), voff = _mm512_set1_ps(d->off);
    const __m512 wa0 = _mm512_set1_ps(d->w.a0), wdx = _mm512_set1_ps(d->w.dadx);
    const __m512 ca0[4] = { _mm512_set1_ps(d->c[0].a0), _mm512_set1_ps(d->c[1].a0), _mm512_set1_ps(d->c[2].a0),
                            _mm512_set1_ps(d->c[3].a0) };
    const __m512 cdx[4] = { _mm512_set1_ps(d->c[0].dadx), _mm512_set1_ps(d->c[1].dadx),
                            _mm512_set1_ps(d->c[2].dadx), _mm512_set1_ps(d->c[3].dadx) };
    const __m512i fixed[4] = { _mm512_set1_epi32(m->fixed[0]), _mm512_set1_epi32(m->fixed[1]),
                               _mm512_set1_epi32(m->fixed[2]), _mm512_set1_epi32(m->fixed[3]) };
    const __m512i order = _mm512_broadcast_i32x4(_mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15));
    const __m512i fixed_px = pack16(fixed[0], fixed[1], fixed[2], fixed[3], order);
    const __m512i lane_index = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512 k24 = _mm512_set1_ps(16777215.0f), k16 = _mm512_set1_ps(65535.0f / 65536.0f);
    const __m512 k128 = _mm512_set1_ps(128.0f);
    const __m512i lo16 = _mm512_set1_epi32(0xffff);
    const int mode0 = m->mode[0], mode1 = m->mode[1], mode2 = m->mode[2], mode3 = m->mode[3];
    const bool has_zero = mode0 == SPAN_CH_ZERO || mode1 == SPAN_CH_ZERO || mode2 == SPAN_CH_ZERO || mode3 == SPAN_CH_ZERO;
    for (int r = 0; r < nruns; r++) {
        const float fy = (float)runs[r].y;
        const int x0 = runs[r].x0, n = runs[r].n;
        const size_t base = (size_t)runs[r].y * (size_t)stride + (size_t)x0;
        const __m512 zdy = _mm512_set1_ps(d->z.dady * fy), wdy = _mm512_set1_ps(d->w.dady * fy);
        const __m512 cdy[4] = { _mm512_set1_ps(d->c[0].dady * fy), _mm512_set1_ps(d->c[1].dady * fy),
                                _mm512_set1_ps(d->c[2].dady * fy), _mm512_set1_ps(d->c[3].dady * fy) };
        __m512 fx = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(x0), lane_index));
        for (int i = 0; i < n; i += 16, fx = _mm512_add_ps(fx, step)) {
            const __mmask16 lanes = n - i >= 16 ? (__mmask16)0xffff : (__mmask16)((1u << (n - i)) - 1u);
            __mmask16 pass = lanes;
            if (func != 0) {
                __m512 zf = plane16(zdy, zdx, za0, fx);
                if (offset)
                    zf = _mm512_add_ps(zf, voff);
                zf = _mm512_min_ps(_mm512_max_ps(zf, zero), one);
                const __m512i v = z16 ? _mm512_and_si512(_mm512_castps_si512(_mm512_add_ps(_mm512_mul_ps(zf, k16), k128)), lo16)
                                      : _mm512_cvtps_epi32(_mm512_mul_ps(zf, k24));
                uint32_t *zp = depth + base + i;   /* depth is NULL without a depth test */
                const __m512i s = _mm512_maskz_loadu_epi32(lanes, zp);
                pass = depth_pass16(func, v, s) & lanes;
                if (!pass)
                    continue;
                if (zwrite)
                    _mm512_mask_storeu_epi32(zp, pass, v);
            }
            __m512i px = fixed_px;
            if (computed) {
                const __m512 rw = _mm512_div_ps(one, plane16(wdy, wdx, wa0, fx));
                /* where 0 * rw is NaN: rw a NaN or an infinity (SPAN_CH_ZERO) */
                const __mmask16 rw_nan = has_zero ? _mm512_fpclass_ps_mask(rw, 0x99) : 0;
                px = pack16(channel16(mode0, cdy[0], cdx[0], ca0[0], fx, rw, rw_nan, fixed[0]),
                            channel16(mode1, cdy[1], cdx[1], ca0[1], fx, rw, rw_nan, fixed[1]),
                            channel16(mode2, cdy[2], cdx[2], ca0[2], fx, rw, rw_nan, fixed[2]),
                            channel16(mode3, cdy[3], cdx[3], ca0[3], fx, rw, rw_nan, fixed[3]), order);
            }
            _mm512_mask_storeu_epi32(color + 4 * (base + (size_t)i), pass, px);
        }
    }
}

/* func constant; the colour as computed or fixed; the usual depth state as constants, any other from d. */
#define DIRECT_RUN16(f)                                                                                        \
    do {                                                                                                      \
        if (f != 0 && !d->z16 && !d->offset && d->zwrite) {                                                   \
            if (computed)                                                                                     \
                direct_runs16(d, runs, nruns, depth, color, stride, &m, f, true, false, false, true);            \
            else                                                                                              \
                direct_runs16(d, runs, nruns, depth, color, stride, &m, f, false, false, false, true);           \
        } else if (computed) {                                                                                \
            direct_runs16(d, runs, nruns, depth, color, stride, &m, f, true, d->z16, d->offset, d->zwrite);      \
        } else {                                                                                              \
            direct_runs16(d, runs, nruns, depth, color, stride, &m, f, false, d->z16, d->offset, d->zwrite);     \
        }                                                                                                     \
        return;                                                                                               \
    } while (0)

AVX512_FN void span_direct_rgba8_avx512(const struct span_direct *d, const struct span_run *runs, int nruns,
                                        uint32_t *depth, uint8_t *color, int stride)
{
    struct span_channel_modes m;
    span_direct_channel_modes(d, &m);
    const bool computed = m.need_rw;
    switch (d->depth ? d->func & 7u : 8u) {
    case 0: return; /* GL_NEVER */
    case 1: DIRECT_RUN16(1);
    case 2: DIRECT_RUN16(2);
    case 3: DIRECT_RUN16(3);
    case 4: DIRECT_RUN16(4);
    case 5: DIRECT_RUN16(5);
    case 6: DIRECT_RUN16(6);
    case 7: DIRECT_RUN16(7);
    default: DIRECT_RUN16(0); /* no depth test */
    }
}

#else /* not x86-64 with GCC/Clang: no 16-lane version (span_kernels.h maps the name to the AVX2 one) */

bool span_cpu_has_avx512(void)
{
    return false;
}

#endif
