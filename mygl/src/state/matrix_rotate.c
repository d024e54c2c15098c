/*
 * matrix_rotate.c — glRotatef: Current = Current * R, where R turns by `angle_degrees` about the axis
 * (x, y, z), counter-clockwise when seen from the tip of the axis looking back at the origin (the
 * right-hand rule).  Every element is bit-identical to Mesa's (llvmpipe-facts §1 "glRotatef").
 *
 * The derivation (../shared/seed/rotation-about-an-arbitrary-axis.md):
 *   1. Normalise the axis: u = (x, y, z) / |(x, y, z)|.
 *   2. Split any vector v into the part along u and the part perpendicular to it:
 *          v_par  = (v.u) u          v_perp = v - v_par
 *   3. v_par does not move.  v_perp turns in the plane perpendicular to u, spanned by v_perp and
 *          w = u x v_perp  (= u x v, since u x v_par = 0),
 *      which has the same length as v_perp and lies 90 degrees ahead of it:
 *          v_perp' = cos(theta) v_perp + sin(theta) w
 *   4. v' = v_par + v_perp' = cos(theta) v + (1 - cos(theta)) (v.u) u + sin(theta) (u x v).
 *   5. A matrix times e_j is its column j, so the columns of R are the images of e_x, e_y, e_z.
 *
 * To be bit-identical with Mesa, the products are grouped as Mesa groups them: (1-c)*(u_i*u_j) and
 * u_i*s, each term rounded before the single add; theta is computed in double, rounded once to float
 * and handed to sinf/cosf; a single non-zero axis component skips the normalisation (only its sign is
 * used); an axis shorter than 1e-4 leaves the matrix unchanged.  The zero-angle no-op is the caller's
 * (glRotatef's) rule.
 *
 * Two shortcuts give the same bits as that plain computation (tests/matrix/rotate_paths.c compares them
 * on random and special inputs, bit for bit):
 *   - Lanes.  With a finite angle and a finite |axis|, R is built a column at a time in SSE2 registers.
 *     Each lane does the scalar expression's operations on the same operands, each rounded once; a - b
 *     is a + (-b) exactly when no operand is NaN (IEEE 754 defines subtraction so), and none arises:
 *     u = axis / |axis| is finite (|axis| > 1e-4), |s| and |c| are at most 1, so every term is finite.
 *   - Identity.  When the current matrix is bitwise the identity, its multiply (matmul34 or matmul4)
 *     computes P(i,j) = ((1*R(i,j) + 0*R(k,j)) + 0*R(l,j)) [+ 0*R(3,j)], the terms in some order.  With R
 *     finite, 1*R(i,j) is R(i,j) and each 0*R(k,j) is a zero with R(k,j)'s sign: a non-zero R(i,j) plus
 *     zeros is R(i,j), and a +0 R(i,j) makes the sum of zeros +0 (round to nearest: only -0 + -0 is -0).
 *     Column 3 sums +0 terms and I(i,3) = +0 (matmul34) or I(i,3)*1 (matmul4): +0.  Row 3 is (0, 0, 0, 1)
 *     in both (matmul4: the last term 1*R(3,j) is +0 or 1).  So P = R exactly when R's 3x3 part is finite
 *     and holds no -0 ("plain"); otherwise (an infinity or NaN makes NaNs, a -0 can become +0) the
 *     multiply runs.
 */
#include "state/matrix.h"
#include "state/matrix_rotation.h"

#include <math.h>
#include <stdint.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#define MAT(m, row, col) (m)[(col) * 4 + (row)]

/* Mesa's theta is (float)(angle * M_PI / 180.0), product and quotient in double.  The usual case avoids
 * the division's latency where that cannot change the float.  q' = p * RN(1/180) differs from Mesa's
 * q = RN(p / 180) by at most 3 double ulps (RN(1/180) and the product each round by at most 2^-53
 * relative, q by half an ulp), so (float)q' is (float)q unless a float rounding boundary lies that close:
 * boundaries are the midpoints between floats, whose double mantissa ends in the 29 bits 1 << 28.  When
 * q' is within 8 ulps of one, or outside [2^-125, 2^127) (float denormals have other midpoints; infinities
 * and NaNs), the plain computation runs (rotate_plain).  Checked on all 2^32 float angles: 0 differences;
 * the product is not used for 3 % of them, nearly all tiny angles.  (No float angle actually needs the
 * window, 494 fall in it, but the argument above does.)  tests/matrix/rotate_paths.c repeats the check on
 * every 7th float through rotation_theta, which applies the same test. */
static inline bool theta_product_is_exact_enough(double q)
{
    uint64_t bits;
    memcpy(&bits, &q, sizeof(bits));
    const uint32_t low = (uint32_t)bits & 0x1fffffffu;
    const uint32_t biased_exponent = (uint32_t)(bits >> 52) & 0x7ffu;
    return low - (0x10000000u - 8u) > 16u && biased_exponent - 898u < 1150u - 898u;
}

float rotation_theta(float angle_degrees)
{
    const double p = (double)angle_degrees * M_PI;
    const double q = p * (1.0 / 180.0);
    return theta_product_is_exact_enough(q) ? (float)q : (float)(p / 180.0);
}

/* Inline in matrix_rotate, exported for the tests (below). */
static inline enum rotation_kind prepare(struct rotation *rot, float angle_degrees, float x, float y, float z)
{
    const float theta = (float)((double)angle_degrees * M_PI / 180.0);
    rot->s = sinf(theta);
    rot->c = cosf(theta);
    rot->x = x;
    rot->y = y;
    rot->z = z;
    /* Bit k: component k compares unequal to 0 (a NaN does, as with Mesa's `== 0.0F` tests). */
#if defined(__SSE2__)
    const unsigned nonzero =
        (unsigned)_mm_movemask_ps(_mm_cmpneq_ps(_mm_setr_ps(x, y, z, 0.0f), _mm_setzero_ps()));
#else
    const unsigned nonzero = (unsigned)(x != 0.0f) | (unsigned)(y != 0.0f) << 1 | (unsigned)(z != 0.0f) << 2;
#endif
    if (nonzero != 0 && (nonzero & (nonzero - 1)) == 0)   /* exactly one bit */
        return ROTATION_AXIS_ALIGNED;
    rot->mag = sqrtf(x * x + y * y + z * z);
    if (rot->mag <= 1.0e-4f)
        return ROTATION_NONE;
    /* A finite theta gives a finite sine: the test is false for an infinite or NaN angle. */
    return (rot->mag < INFINITY && fabsf(rot->s) <= 1.0f) ? ROTATION_GENERAL_FINITE : ROTATION_GENERAL;
}

enum rotation_kind rotation_prepare(struct rotation *rot, float angle_degrees, float x, float y, float z)
{
    return prepare(rot, angle_degrees, x, y, z);
}

void rotation_build(float r[16], const struct rotation *rot, enum rotation_kind kind)
{
    const float s = rot->s, c = rot->c, x = rot->x, y = rot->y, z = rot->z;
    mat4_identity(r);
    if (kind == ROTATION_AXIS_ALIGNED) {
        /* u = +-e_k, so v.u and u x v reduce to sign changes.  The basis vectors in the rotation plane
         * map to (c, +-s) and (-+s, c); the axis column stays e_k. */
        const bool only_x = x != 0.0f, only_y = y != 0.0f;
        const float sg = (only_x ? x : only_y ? y : z) < 0.0f ? -s : s;
        const int k = only_x ? 0 : only_y ? 1 : 2;     /* axis index */
        const int a = (k + 1) % 3, b = (k + 2) % 3;    /* the plane (a, b), in right-handed order */
        MAT(r, a, a) = c;
        MAT(r, b, b) = c;
        MAT(r, b, a) = sg;   /* image of e_a: c e_a + s e_b */
        MAT(r, a, b) = -sg;  /* image of e_b: -s e_a + c e_b */
        return;
    }
    /* Step 1: the unit axis u. */
    const float mag = rot->mag;
    const float u[3] = { x / mag, y / mag, z / mag };
    const float one_c = 1.0f - c;
    /* sin(theta) * u, the coefficients of the cross product u x v. */
    const float su[3] = { u[0] * s, u[1] * s, u[2] * s };
    /* Steps 2-5 for v = e_j: v.u = u_j, so (1-c)(v.u)u has components (1-c)*(u_i*u_j); u x e_j has
     * components +su_k when (j, i, k) is an even permutation, -su_k when odd; cos(theta) e_j adds c on
     * the diagonal. */
    MAT(r, 0, 0) = one_c * (u[0] * u[0]) + c;
    MAT(r, 1, 0) = one_c * (u[1] * u[0]) + su[2];
    MAT(r, 2, 0) = one_c * (u[2] * u[0]) - su[1];
    MAT(r, 0, 1) = one_c * (u[0] * u[1]) - su[2];
    MAT(r, 1, 1) = one_c * (u[1] * u[1]) + c;
    MAT(r, 2, 1) = one_c * (u[2] * u[1]) + su[0];
    MAT(r, 0, 2) = one_c * (u[0] * u[2]) + su[1];
    MAT(r, 1, 2) = one_c * (u[1] * u[2]) - su[0];
    MAT(r, 2, 2) = one_c * (u[2] * u[2]) + c;
}

bool rotation_is_plain(const float r[16])
{
    for (int j = 0; j < 3; j++) {
        for (int i = 0; i < 3; i++) {
            uint32_t bits;
            memcpy(&bits, &MAT(r, i, j), sizeof(bits));
            if (bits == 0x80000000u || (bits & 0x7f800000u) == 0x7f800000u)
                return false;
        }
    }
    return true;
}

#if defined(__SSE2__)

static inline bool is_identity(const float m[16])
{
    const __m128i one = _mm_set_epi32(0, 0, 0, 0x3f800000);   /* lane 0 = 1.0f */
    const __m128i c0 = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)m), one);
    const __m128i c1 = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(m + 4)),
                                       _mm_slli_si128(one, 4));
    const __m128i c2 = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(m + 8)),
                                       _mm_slli_si128(one, 8));
    const __m128i c3 = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(m + 12)),
                                       _mm_slli_si128(one, 12));
    return _mm_movemask_epi8(_mm_and_si128(_mm_and_si128(c0, c1), _mm_and_si128(c2, c3))) == 0xffff;
}

/* Step 1, three divisions at once: u = (x, y, z, 0) / mag (lane 3: 0 / mag = +0). */
static inline __m128 unit_axis(__m128 axis, float mag)
{
    return _mm_div_ps(axis, _mm_set1_ps(mag));
}

/* R's columns 0-2 for ROTATION_GENERAL_FINITE from u = unit_axis(), s and c; rows in lanes 0-2, lane 3 +0
 * (row 3 of R). */
static inline void rotation_columns(__m128 col[3], __m128 u, float s_in, float c_in)
{
    /* su = u * s; lane 3 (-0 when s < 0) is cleared so that every addend below has a +0 there, which
     * makes lane 3 of each column +0 whatever the sign of the product beside it. */
    const __m128 lanes012 = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
    const __m128 su = _mm_and_ps(_mm_mul_ps(u, _mm_set1_ps(s_in)), lanes012);
    const __m128 one_c = _mm_set1_ps(1.0f - c_in);
    const __m128 c = _mm_set_ss(c_in);
    const __m128 neg1 = _mm_castsi128_ps(_mm_setr_epi32(0, INT32_MIN, 0, 0));
    const __m128 neg2 = _mm_castsi128_ps(_mm_setr_epi32(0, 0, INT32_MIN, 0));
    /* The term added to (1-c)*(u_i*u_j) in column j, rows 0-2: c on the diagonal, +-su_k of the cross
     * product elsewhere: column 0 (c, su2, -su1), column 1 (-su2, c, su0), column 2 (su1, -su0, c).
     * Each is made as (c, ., ., 0) by _mm_move_ss and then put in row order. */
    const __m128 add0 = _mm_move_ss(_mm_xor_ps(_mm_shuffle_ps(su, su, _MM_SHUFFLE(3, 1, 2, 3)), neg2), c);
    const __m128 t1 = _mm_move_ss(_mm_xor_ps(_mm_shuffle_ps(su, su, _MM_SHUFFLE(3, 0, 2, 3)), neg1), c);
    const __m128 add1 = _mm_shuffle_ps(t1, t1, _MM_SHUFFLE(3, 2, 0, 1));
    const __m128 t2 = _mm_move_ss(_mm_xor_ps(_mm_shuffle_ps(su, su, _MM_SHUFFLE(3, 0, 1, 3)), neg2), c);
    const __m128 add2 = _mm_shuffle_ps(t2, t2, _MM_SHUFFLE(3, 0, 2, 1));
    /* Column j: one_c * (u_i * u_j) + addend_i. */
    col[0] = _mm_add_ps(_mm_mul_ps(one_c, _mm_mul_ps(u, _mm_shuffle_ps(u, u, 0x00))), add0);
    col[1] = _mm_add_ps(_mm_mul_ps(one_c, _mm_mul_ps(u, _mm_shuffle_ps(u, u, 0x55))), add1);
    col[2] = _mm_add_ps(_mm_mul_ps(one_c, _mm_mul_ps(u, _mm_shuffle_ps(u, u, 0xaa))), add2);
}

static inline void store_columns(float *m, const __m128 col[3])
{
    _mm_storeu_ps(m, col[0]);
    _mm_storeu_ps(m + 4, col[1]);
    _mm_storeu_ps(m + 8, col[2]);
    _mm_storeu_ps(m + 12, _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f));
}

void rotation_build_lanes(float r[16], const struct rotation *rot)
{
    __m128 col[3];
    rotation_columns(col, unit_axis(_mm_setr_ps(rot->x, rot->y, rot->z, 0.0f), rot->mag), rot->s, rot->c);
    store_columns(r, col);
}

#else

static inline bool is_identity(const float m[16])
{
    float identity[16];
    mat4_identity(identity);
    return memcmp(m, identity, sizeof(identity)) == 0;
}

void rotation_build_lanes(float r[16], const struct rotation *rot)
{
    rotation_build(r, rot, ROTATION_GENERAL_FINITE);
}

#endif

bool matrix_is_identity(const float m[16])
{
    return is_identity(m);
}

/* Any input, from rotation_prepare's plain computation: the axis-aligned, too short and non-finite cases
 * (and every case without SSE2). */
static __attribute__((noinline)) void rotate_plain(struct gl_matrix *mat, float angle_degrees, float x, float y,
                                                   float z)
{
    struct rotation rot;
    const enum rotation_kind kind = prepare(&rot, angle_degrees, x, y, z);
    if (kind == ROTATION_NONE)
        return;
    float r[16];
    rotation_build(r, &rot, kind);
    if ((mat->flags & MAT_IS_IDENTITY) && rotation_is_plain(r)) {
        memcpy(mat->m, r, sizeof(r));
        mat->flags = (mat->flags | MAT_FLAG_ROTATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
        return;
    }
    matrix_mul_kind(mat, r, MAT_FLAG_ROTATION);
}

void matrix_rotate(struct gl_matrix *mat, float angle_degrees, float x, float y, float z)
{
#if defined(__SSE2__)
    /* The usual case, ROTATION_GENERAL_FINITE: two or three components compare unequal to 0, |axis| is
     * finite and above 1e-4, and theta comes from the product (so it is finite, and so are s and c).
     * Everything but the sine and cosine is decided before they are computed, so that the axis work
     * overlaps them and nothing else has to survive the call. */
    const __m128 axis = _mm_setr_ps(x, y, z, 0.0f);
    const unsigned nonzero = (unsigned)_mm_movemask_ps(_mm_cmpneq_ps(axis, _mm_setzero_ps()));
    const float mag = sqrtf(x * x + y * y + z * z);
    const double p = (double)angle_degrees * M_PI;
    const double q = p * (1.0 / 180.0);
    if ((nonzero & (nonzero - 1)) != 0 && mag > 1.0e-4f && mag < INFINITY && theta_product_is_exact_enough(q)) {
        const __m128 u = unit_axis(axis, mag);
        const float theta = (float)q;
        const float s = sinf(theta), c = cosf(theta);
        __m128 col[3];
        rotation_columns(col, u, s, c);
        if (mat->flags & MAT_IS_IDENTITY) {
            /* The columns are finite (see above); plain when no lane is -0 (lane 3 is +0). */
            const __m128i neg0 = _mm_set1_epi32(INT32_MIN);
            const __m128i z0 = _mm_cmpeq_epi32(_mm_castps_si128(col[0]), neg0);
            const __m128i z1 = _mm_cmpeq_epi32(_mm_castps_si128(col[1]), neg0);
            const __m128i z2 = _mm_cmpeq_epi32(_mm_castps_si128(col[2]), neg0);
            if (_mm_movemask_epi8(_mm_or_si128(_mm_or_si128(z0, z1), z2)) == 0) {
                store_columns(mat->m, col);
                mat->flags = (mat->flags | MAT_FLAG_ROTATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
                return;
            }
        }
        float r[16];
        store_columns(r, col);
        matrix_mul_kind(mat, r, MAT_FLAG_ROTATION);
        return;
    }
#endif
    rotate_plain(mat, angle_degrees, x, y, z);
}
