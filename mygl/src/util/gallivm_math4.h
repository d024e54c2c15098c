/*
 * gallivm_math4.h — lp_pow (util/gallivm_math.h) on four lanes with SSE2: every lane gives the scalar
 * function's bits (the same IEEE operations in the same order, no FMA; the clamps as minps/maxps with
 * the scalar ternaries' NaN behaviour; floorf by truncation, a correction and the sign of the input,
 * exact on the clamped range).  tests/lighting/lighting_fast_paths.c compares it with lp_pow.
 */
#ifndef MYGL_GALLIVM_MATH4_H
#define MYGL_GALLIVM_MATH4_H

#if defined(__SSE2__)
#include <emmintrin.h>
#include <math.h>

/* One step of lp_polynomial: x2 * acc + c. */
static inline __m128 lp_poly_step_4(__m128 x2, __m128 acc, float c)
{
    return _mm_add_ps(_mm_mul_ps(x2, acc), _mm_set1_ps(c));
}

/* lp_polynomial with n = 6 (exp2) and n = 5 (log2): even and odd halves in x^2, then odd * x + even. */
static inline __m128 lp_polynomial6_4(__m128 x, const float *c)
{
    const __m128 x2 = _mm_mul_ps(x, x);
    const __m128 odd = lp_poly_step_4(x2, lp_poly_step_4(x2, _mm_set1_ps(c[5]), c[3]), c[1]);
    const __m128 even = lp_poly_step_4(x2, lp_poly_step_4(x2, _mm_set1_ps(c[4]), c[2]), c[0]);
    return _mm_add_ps(_mm_mul_ps(odd, x), even);
}

static inline __m128 lp_polynomial5_4(__m128 x, const float *c)
{
    const __m128 x2 = _mm_mul_ps(x, x);
    const __m128 odd = lp_poly_step_4(x2, _mm_set1_ps(c[3]), c[1]);
    const __m128 even = lp_poly_step_4(x2, lp_poly_step_4(x2, _mm_set1_ps(c[4]), c[2]), c[0]);
    return _mm_add_ps(_mm_mul_ps(odd, x), even);
}

/* lp_exp2: clamp (NaN -> 128), floor, 2^floor from the exponent bits times P(x - floor). */
static inline __m128 lp_exp2_4(__m128 x)
{
    static const float c[6] = {
        1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
        0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f,
    };
    x = _mm_min_ps(x, _mm_set1_ps(128.0f));          /* x < 128 ? x : 128 */
    x = _mm_max_ps(x, _mm_set1_ps(-126.99999f));     /* x > -126.99999 ? x : -126.99999 */
    /* floorf on [-127, 128]: the truncation, one less where it is above x; -0 keeps its sign. */
    __m128i ip = _mm_cvttps_epi32(x);
    __m128 fl = _mm_cvtepi32_ps(ip);
    const __m128 above = _mm_cmpgt_ps(fl, x);
    ip = _mm_add_epi32(ip, _mm_castps_si128(above));   /* -1 where above */
    fl = _mm_sub_ps(fl, _mm_and_ps(above, _mm_set1_ps(1.0f)));
    fl = _mm_or_ps(fl, _mm_and_ps(x, _mm_set1_ps(-0.0f)));
    const __m128 fp = _mm_sub_ps(x, fl);
    const __m128 expipart = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(ip, _mm_set1_epi32(127)), 23));
    return _mm_mul_ps(expipart, lp_polynomial6_4(fp, c));
}

/* lp_log2 with its edge cases: x < 0 -> NaN, 0 -> -inf, +inf -> +inf. */
static inline __m128 lp_log2_4(__m128 x)
{
    static const float c[5] = {
        2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
        0.403343858251329912514f, 0.406718052498846252698f,
    };
    const __m128i bits = _mm_castps_si128(x);
    const __m128i e = _mm_sub_epi32(_mm_srli_epi32(_mm_and_si128(bits, _mm_set1_epi32(0x7f800000)), 23),
                                    _mm_set1_epi32(127));
    const __m128 logexp = _mm_cvtepi32_ps(e);
    const __m128 mant = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007fffff)),
                                                      _mm_set1_epi32(0x3f800000)));
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 y = _mm_div_ps(_mm_sub_ps(mant, one), _mm_add_ps(mant, one));
    const __m128 z = _mm_mul_ps(y, y);
    __m128 res = _mm_add_ps(_mm_mul_ps(y, lp_polynomial5_4(z, c)), logexp);
    const __m128 zero = _mm_setzero_ps();
    const __m128 neg = _mm_cmplt_ps(x, zero);
    res = _mm_or_ps(_mm_andnot_ps(neg, res), _mm_and_ps(neg, _mm_set1_ps(NAN)));
    const __m128 is0 = _mm_cmpeq_ps(x, zero);
    res = _mm_or_ps(_mm_andnot_ps(is0, res), _mm_and_ps(is0, _mm_set1_ps(-INFINITY)));
    const __m128 isinf = _mm_cmpeq_ps(x, _mm_set1_ps(INFINITY));
    res = _mm_or_ps(_mm_andnot_ps(isinf, res), _mm_and_ps(isinf, _mm_set1_ps(INFINITY)));
    return res;
}

/* lp_pow: x == 0 ? 0 : exp2(log2(x) * y). */
static inline __m128 lp_pow_4(__m128 x, __m128 y)
{
    const __m128 p = lp_exp2_4(_mm_mul_ps(lp_log2_4(x), y));
    return _mm_andnot_ps(_mm_cmpeq_ps(x, _mm_setzero_ps()), p);
}

#endif
#endif
