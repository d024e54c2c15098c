/*
 * span_avx2.c — the AVX2 versions of the span kernels (span_kernels.h), chosen at run time when the CPU
 * has AVX2.  Eight lanes instead of the SSE2 version's four, with the same IEEE operations in the same
 * order as the scalar reference (vmulps/vaddps/vdivps/vcvtps2dq; no FMA: the functions are compiled for
 * "avx2" only, and the build has -ffp-contract=off).  The eval and conversion kernels work on whole
 * groups of 8, reading and writing up to n rounded up to 8 in their scratch arrays (span_kernels.h); the
 * depth test, which writes the depth buffer, finishes a span with a lane-masked load and store.  The
 * masked store has no wider form here: span_store_rgba8_avx2 is the SSE2 version.  tests/simd/ checks the bits
 * against the scalar reference.
 */
#include "rasterize/span_kernels.h"
#include "rasterize/span_direct_dispatch.h"

#include <string.h>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HAVE_AVX2_BUILD 1
#define AVX2_FN __attribute__((target("avx2,popcnt")))
#endif

#ifdef HAVE_AVX2_BUILD

bool span_cpu_has_avx2(void)
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
}

AVX2_FN static inline __m256 lane_x8(int x)
{
    return _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
}

/* plane(x0+i, fy) = dady*fy + (dadx*fx + a0), eight lanes at a time. */
AVX2_FN static inline __m256 plane8(__m256 va0, __m256 vdx, __m256 vdy, int x)
{
    return _mm256_add_ps(vdy, _mm256_add_ps(_mm256_mul_ps(vdx, lane_x8(x)), va0));
}

AVX2_FN void span_eval_z_avx2(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off,
                              float *z)
{
    const __m256 va0 = _mm256_set1_ps(a0), vdx = _mm256_set1_ps(dadx), vdy = _mm256_set1_ps(dady * fy);
    const __m256 voff = _mm256_set1_ps(off), zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    for (int i = 0; i < n; i += 8) {
        __m256 v = plane8(va0, vdx, vdy, x0 + i);
        if (offset)
            v = _mm256_add_ps(v, voff);
        /* vmaxps(v, 0) returns its second operand (+0) for NaN, -0 and negatives, like the SSE2 maxps. */
        _mm256_storeu_ps(z + i, _mm256_min_ps(_mm256_max_ps(v, zero), one));
    }
}

AVX2_FN void span_eval_rw_avx2(float a0, float dadx, float dady, float fy, int x0, int n, float *rw)
{
    const __m256 va0 = _mm256_set1_ps(a0), vdx = _mm256_set1_ps(dadx), vdy = _mm256_set1_ps(dady * fy);
    const __m256 one = _mm256_set1_ps(1.0f);
    for (int i = 0; i < n; i += 8)
        _mm256_storeu_ps(rw + i, _mm256_div_ps(one, plane8(va0, vdx, vdy, x0 + i)));
}

AVX2_FN void span_eval_attr_avx2(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw,
                                 float *dst)
{
    const __m256 va0 = _mm256_set1_ps(a0), vdx = _mm256_set1_ps(dadx), vdy = _mm256_set1_ps(dady * fy);
    for (int i = 0; i < n; i += 8)
        _mm256_storeu_ps(dst + i, _mm256_mul_ps(plane8(va0, vdx, vdy, x0 + i), _mm256_loadu_ps(rw + i)));
}

AVX2_FN void span_fill_avx2(float v, int n, float *dst)
{
    const __m256 vv = _mm256_set1_ps(v);
    for (int i = 0; i < n; i += 8)
        _mm256_storeu_ps(dst + i, vv);
}

/* live bytes (0 or 1) of eight fragments as lane masks, and back. */
AVX2_FN static inline __m256i live_mask8(const uint8_t *live)
{
    int64_t w;
    memcpy(&w, live, 8);
    return _mm256_cmpgt_epi32(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(w)), _mm256_setzero_si256());
}

AVX2_FN static inline void store_live8(uint8_t *live, __m256i mask)
{
    const __m128i halves = _mm_packs_epi32(_mm256_castsi256_si128(mask), _mm256_extracti128_si256(mask, 1));
    const __m128i bytes = _mm_and_si128(_mm_packs_epi16(halves, halves), _mm_set1_epi8(1));
    _mm_storel_epi64((__m128i *)(void *)live, bytes);
}

/* Eight Z24 or Z16 depth values of z (in [0, 1]), and whether each passes func (1..7) against the stored s. */
AVX2_FN static inline __m256i depth_value8(bool z16, __m256 zf)
{
    return z16 ? _mm256_and_si256(_mm256_castps_si256(_mm256_add_ps(_mm256_mul_ps(zf, _mm256_set1_ps(65535.0f / 65536.0f)),
                                                                    _mm256_set1_ps(128.0f))),
                                  _mm256_set1_epi32(0xffff))
               : _mm256_cvtps_epi32(_mm256_mul_ps(zf, _mm256_set1_ps(16777215.0f)));
}

AVX2_FN static inline __m256i depth_pass8(unsigned func, __m256i v, __m256i s)
{
    /* unsigned compares as signed ones on sign-flipped values */
    const __m256i sign = _mm256_set1_epi32((int)0x80000000u), ones = _mm256_set1_epi32(-1);
    const __m256i vs = _mm256_xor_si256(v, sign), ss = _mm256_xor_si256(s, sign);
    switch (func) {
    case 1: return _mm256_cmpgt_epi32(ss, vs);                              /* v <  s */
    case 2: return _mm256_cmpeq_epi32(vs, ss);                              /* v == s */
    case 3: return _mm256_xor_si256(_mm256_cmpgt_epi32(vs, ss), ones);      /* v <= s */
    case 4: return _mm256_cmpgt_epi32(vs, ss);                              /* v >  s */
    case 5: return _mm256_xor_si256(_mm256_cmpeq_epi32(vs, ss), ones);      /* v != s */
    case 6: return _mm256_xor_si256(_mm256_cmpgt_epi32(ss, vs), ones);      /* v >= s */
    default: return ones;                                                   /* always */
    }
}

/* One group of 8 fragments of the depth test; `lanes` marks the fragments that exist (all of them but
 * in a span's last, partial group), whose depth values are loaded and stored with lane masks so that
 * nothing outside the span's row is touched.  Returns the surviving lanes. */
AVX2_FN static inline __attribute__((always_inline)) __m256i depth_group8(unsigned func, bool z16, bool zwrite,
                                                                           const float *z, uint32_t *zrow,
                                                                           const uint8_t *live, __m256i lanes,
                                                                           bool partial)
{
    const __m256i v = depth_value8(z16, _mm256_loadu_ps(z));   /* z is scratch: readable up to SPAN_MAX */
    const __m256i s = partial ? _mm256_maskload_epi32((const int *)(const void *)zrow, lanes)
                              : _mm256_loadu_si256((const __m256i *)(const void *)zrow);
    __m256i pass = depth_pass8(func, v, s);
    pass = _mm256_and_si256(_mm256_and_si256(pass, live_mask8(live)), lanes);
    if (zwrite) {
        const __m256i out = _mm256_blendv_epi8(s, v, pass);
        if (partial)
            _mm256_maskstore_epi32((int *)(void *)zrow, lanes, out);
        else
            _mm256_storeu_si256((__m256i *)(void *)zrow, out);
    }
    return pass;
}

/* The whole span; func, z16 and zwrite are constants at each call site below, so every combination
 * gets its own loop without a branch on them inside. */
AVX2_FN static inline __attribute__((always_inline)) int depth_span8(unsigned func, bool z16, bool zwrite,
                                                                      const float *z, uint32_t *zrow,
                                                                      uint8_t *live, int n)
{
    const __m256i all = _mm256_set1_epi32(-1);
    int left = 0, i = 0;
    for (; i + 8 <= n; i += 8) {
        int64_t lw;
        memcpy(&lw, live + i, 8);
        if (!lw)
            continue;
        const __m256i pass = depth_group8(func, z16, zwrite, z + i, zrow + i, live + i, all, false);
        store_live8(live + i, pass);
        left += __builtin_popcount((unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(pass)));
    }
    if (i < n) {   /* the last n % 8 fragments; live is scratch, readable up to SPAN_MAX */
        const int rem = n - i;
        const __m256i lanes = _mm256_cmpgt_epi32(_mm256_set1_epi32(rem), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
        const __m256i pass = depth_group8(func, z16, zwrite, z + i, zrow + i, live + i, lanes, true);
        uint8_t bytes[8];
        store_live8(bytes, pass);
        memcpy(live + i, bytes, (size_t)rem);
        left += __builtin_popcount((unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(pass)));
    }
    return left;
}

#define DEPTH_FUNC_CASE(f)                                                                              \
    case f:                                                                                             \
        return z16 ? (zwrite ? depth_span8(f, true, true, z, zrow, live, n)                             \
                             : depth_span8(f, true, false, z, zrow, live, n))                           \
                   : (zwrite ? depth_span8(f, false, true, z, zrow, live, n)                            \
                             : depth_span8(f, false, false, z, zrow, live, n));

AVX2_FN int span_depth_test_avx2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow,
                                 uint8_t *live, int n)
{
    switch (func & 7u) {
    DEPTH_FUNC_CASE(1)
    DEPTH_FUNC_CASE(2)
    DEPTH_FUNC_CASE(3)
    DEPTH_FUNC_CASE(4)
    DEPTH_FUNC_CASE(5)
    DEPTH_FUNC_CASE(6)
    DEPTH_FUNC_CASE(7)   /* GL_ALWAYS */
    default:             /* GL_NEVER */
        return span_depth_test_scalar(func, z16, zwrite, z, zrow, live, n);
    }
}

/* Eight pixels: each channel min(c, 1) * 255 rounded to nearest even, packed with saturation (values not
 * > 0 become 0), as unorm8_4 in span_simd.c.  The packs work within each 128-bit half, which therefore
 * holds pixels 0-3 and 4-7 in the SSE2 version's layout. */
AVX2_FN static inline __m256i unorm8_8v(__m256 c)
{
    return _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_min_ps(c, _mm256_set1_ps(1.0f)), _mm256_set1_ps(255.0f)));
}

/* Eight pixels' RGBA8 bytes, in order, from the four channels' unorm8 values. */
AVX2_FN static inline __m256i pack_rgba8_8(__m256i r, __m256i g, __m256i b, __m256i a)
{
    const __m256i rg = _mm256_packs_epi32(r, g);   /* per half: r0..3 g0..3 */
    const __m256i ba = _mm256_packs_epi32(b, a);
    const __m256i p = _mm256_packus_epi16(rg, ba); /* r g b a x4, per half */
    const __m256i t = _mm256_unpacklo_epi8(p, _mm256_srli_si256(p, 8));
    return _mm256_unpacklo_epi8(t, _mm256_srli_si256(t, 8));
}

AVX2_FN void span_to_rgba8_avx2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out)
{
    for (int i = 0; i < n; i += 8)
        _mm256_storeu_si256((__m256i *)(out + 4 * i),
                            pack_rgba8_8(unorm8_8v(_mm256_loadu_ps(r + i)), unorm8_8v(_mm256_loadu_ps(g + i)),
                                         unorm8_8v(_mm256_loadu_ps(b + i)), unorm8_8v(_mm256_loadu_ps(a + i))));
}

/* The direct path's kernel (span_kernels.h).  Each group of 8 fragments goes from z to the stored pixel
 * in registers; a run's last, partial group loads and stores with lane masks, touching exactly the run's
 * depth values and pixels; a group whose fragments all fail the depth test ends there.  direct_runs8 is
 * instantiated per depth function and colour kind (span_direct_dispatch.h). */

/* One colour channel of eight fragments: plane * rw, or (SPAN_COLOR_MIXED) the constant where cmask is set. */
AVX2_FN static inline __attribute__((always_inline)) __m256i direct_channel8(__m256 dy, __m256 dx, __m256 a0, __m256 fx,
                                                                              __m256 rw, int kind, __m256 value,
                                                                              __m256 cmask)
{
    __m256 c = _mm256_mul_ps(_mm256_add_ps(dy, _mm256_add_ps(_mm256_mul_ps(dx, fx), a0)), rw);
    if (kind == SPAN_COLOR_MIXED)
        c = _mm256_blendv_ps(c, value, cmask);
    return unorm8_8v(c);
}

AVX2_FN static inline __attribute__((always_inline)) void direct_runs8(const struct span_direct *d,
                                                                        const struct span_run *runs, int nruns,
                                                                        uint32_t *depth, uint8_t *color,
                                                                        int stride, unsigned func, int kind)
{
    const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
    const __m256 za0 = _mm256_set1_ps(d->z.a0), zdx = _mm256_set1_ps(d->z.dadx), voff = _mm256_set1_ps(d->off);
    const __m256 wa0 = _mm256_set1_ps(d->w.a0), wdx = _mm256_set1_ps(d->w.dadx);
    const __m256i lane_index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), all = _mm256_set1_epi32(-1);
    __m256 ca0[4], cdx[4], cval[4], cmask[4];
    __m256i ucst[4];
    for (int ch = 0; ch < 4; ch++) {
        ca0[ch] = _mm256_set1_ps(d->c[ch].a0);
        cdx[ch] = _mm256_set1_ps(d->c[ch].dadx);
        cval[ch] = _mm256_set1_ps(d->value[ch]);
        cmask[ch] = _mm256_castsi256_ps(d->constant[ch] ? all : _mm256_setzero_si256());
        ucst[ch] = unorm8_8v(cval[ch]);
    }
    const __m256i flat_px = pack_rgba8_8(ucst[0], ucst[1], ucst[2], ucst[3]);
    for (int r = 0; r < nruns; r++) {
        const float fy = (float)runs[r].y;
        const int x0 = runs[r].x0, n = runs[r].n;
        const size_t base = (size_t)runs[r].y * (size_t)stride + (size_t)x0;
        const __m256 zdy = _mm256_set1_ps(d->z.dady * fy), wdy = _mm256_set1_ps(d->w.dady * fy);
        /* written out: a loop over the channels here kept the array in memory */
        const __m256 cdy[4] = { _mm256_set1_ps(d->c[0].dady * fy), _mm256_set1_ps(d->c[1].dady * fy),
                                _mm256_set1_ps(d->c[2].dady * fy), _mm256_set1_ps(d->c[3].dady * fy) };
        for (int i = 0; i < n; i += 8) {
            const bool partial = n - i < 8;
            const __m256i lanes = partial ? _mm256_cmpgt_epi32(_mm256_set1_epi32(n - i), lane_index) : all;
            const __m256 fx = lane_x8(x0 + i);
            __m256i pass = lanes;
            if (func != 0) {
                __m256 zf = _mm256_add_ps(zdy, _mm256_add_ps(_mm256_mul_ps(zdx, fx), za0));
                if (d->offset)
                    zf = _mm256_add_ps(zf, voff);
                const __m256i v = depth_value8(d->z16, _mm256_min_ps(_mm256_max_ps(zf, zero), one));
                int *zp = (int *)(void *)(depth + base + i);
                const __m256i s = partial ? _mm256_maskload_epi32(zp, lanes) : _mm256_loadu_si256((const __m256i *)(void *)zp);
                pass = _mm256_and_si256(depth_pass8(func, v, s), lanes);
                if (_mm256_testz_si256(pass, pass))
                    continue;
                if (d->zwrite)
                    _mm256_maskstore_epi32(zp, pass, v);
            }
            __m256i px;
            if (kind == SPAN_COLOR_FLAT) {
                px = flat_px;
            } else {
                const __m256 rw = _mm256_div_ps(one, _mm256_add_ps(wdy, _mm256_add_ps(_mm256_mul_ps(wdx, fx), wa0)));
                px = pack_rgba8_8(direct_channel8(cdy[0], cdx[0], ca0[0], fx, rw, kind, cval[0], cmask[0]),
                                  direct_channel8(cdy[1], cdx[1], ca0[1], fx, rw, kind, cval[1], cmask[1]),
                                  direct_channel8(cdy[2], cdx[2], ca0[2], fx, rw, kind, cval[2], cmask[2]),
                                  direct_channel8(cdy[3], cdx[3], ca0[3], fx, rw, kind, cval[3], cmask[3]));
            }
            uint8_t *cp = color + 4 * (base + (size_t)i);
            if (!partial && _mm256_movemask_ps(_mm256_castsi256_ps(pass)) == 0xff)
                _mm256_storeu_si256((__m256i *)(void *)cp, px);
            else
                _mm256_maskstore_epi32((int *)(void *)cp, pass, px);
        }
    }
}

#define DIRECT_RUN(f, kind) direct_runs8(d, runs, nruns, depth, color, stride, f, kind)

AVX2_FN void span_direct_rgba8_avx2(const struct span_direct *d, const struct span_run *runs, int nruns,
                                    uint32_t *depth, uint8_t *color, int stride)
{
    SPAN_DIRECT_DISPATCH(d, DIRECT_RUN);
}

#else /* not x86-64 with GCC/Clang: span_kernels.h maps the _avx2 names to the SSE2 versions */

bool span_cpu_has_avx2(void)
{
    return false;
}

#endif
