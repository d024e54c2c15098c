/*
 * gallivm_math.h — llvmpipe's polynomial log2, exp2 and pow (gallivm lp_bld_arit.c) as they run under
 * GALLIUM_OVERRIDE_CPU_CAPS=sse4.1: every multiply-add is a separate multiply and add
 * (llvmpipe-facts §6, llvmpipe-lighting-facts §3, llvmpipe-fragment-facts §1).  Used by specular
 * and spot lighting (POW) and by EXP/EXP2 fog (EX2).
 */
#ifndef MYGL_GALLIVM_MATH_H
#define MYGL_GALLIVM_MATH_H

#include <math.h>
#include <stdint.h>
#include <string.h>

static inline uint32_t lp_float_bits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }
static inline float lp_bits_float(uint32_t u) { float f; memcpy(&f, &u, 4); return f; }

/* lp_build_polynomial: even and odd halves in x^2, each step x2 * acc + c, then odd * x + even. */
static inline float lp_polynomial(float x, const float *c, int n)
{
    const float x2 = x * x;
    float even = 0.0f, odd = 0.0f;
    int have_even = 0, have_odd = 0;
    for (int i = n - 1; i >= 0; i--) {
        if (i & 1) {
            odd = have_odd ? x2 * odd + c[i] : c[i];
            have_odd = 1;
        } else {
            even = have_even ? x2 * even + c[i] : c[i];
            have_even = 1;
        }
    }
    return have_odd ? odd * x + even : even;
}

/* lp_build_exp2: clamp to [-126.99999, 128] (a NaN becomes 128), 2^floor(x) from the exponent bits
 * times P(x - floor(x)). */
static inline float lp_exp2(float x)
{
    static const float c[6] = {
        1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
        0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f,
    };
    x = (x < 128.0f) ? x : 128.0f;          /* minps: NaN takes the constant */
    x = (x > -126.99999f) ? x : -126.99999f;
    const float fl = floorf(x);
    const int32_t ip = (int32_t)fl;
    const float fp = x - fl;
    const float expipart = lp_bits_float((uint32_t)(ip + 127) << 23);
    return expipart * lp_polynomial(fp, c, 6);
}

/* lp_build_log2_approx with edge cases: exponent from the bits, mantissa m in [1, 2),
 * y = (m - 1)/(m + 1), result y * P(y^2) + e; x < 0 gives NaN, 0 gives -inf, +inf gives +inf. */
static inline float lp_log2(float x)
{
    static const float c[5] = {
        2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
        0.403343858251329912514f, 0.406718052498846252698f,
    };
    const uint32_t bits = lp_float_bits(x);
    const float logexp = (float)((int32_t)((bits & 0x7f800000u) >> 23) - 127);
    const float mant = lp_bits_float((bits & 0x007fffffu) | 0x3f800000u);
    const float y = (mant - 1.0f) / (mant + 1.0f);
    const float z = y * y;
    float res = y * lp_polynomial(z, c, 5) + logexp;
    if (x < 0.0f)
        res = NAN;
    if (x == 0.0f)
        res = -INFINITY;
    if (x == INFINITY)
        res = INFINITY;
    return res;
}

/* lp_build_pow: x == 0 ? 0 : exp2(log2(x) * y). */
static inline float lp_pow(float x, float y)
{
    if (x == 0.0f)
        return 0.0f;
    return lp_exp2(lp_log2(x) * y);
}

#endif
