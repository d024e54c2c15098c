/*
 * matrix_math.c — the arithmetic of GL's matrix calls, in Mesa's float evaluation order so that every
 * element is bit-identical to OSMesa's (llvmpipe-facts §1).  All math is single precision, evaluated
 * left to right, with no fused multiply-add (the build uses -ffp-contract=off).
 */
#include "state/matrix.h"

#include <math.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#define MAT(m, row, col) (m)[(col) * 4 + (row)]

void mat4_identity(float m[16])
{
    static const float identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    memcpy(m, identity, sizeof(identity));
}

void matrix_init(struct gl_matrix *mat)
{
    mat4_identity(mat->m);
    mat4_identity(mat->inv);
    mat->type = MATRIX_IDENTITY;
    mat->flags = 0;
}

/* glLoadIdentity: keeps the geometry flags (they are "sticky", lighting-facts §1.2), clears dirt. */
void matrix_set_identity(struct gl_matrix *mat)
{
    mat4_identity(mat->m);
    mat4_identity(mat->inv);
    mat->type = MATRIX_IDENTITY;
    mat->flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE);
}

/* glLoadMatrix: the flags must be rebuilt from the values at the next analysis. */
void matrix_load(struct gl_matrix *mat, const float m[16])
{
    memcpy(mat->m, m, sizeof(mat->m));
    mat->flags = MAT_FLAG_GENERAL | MAT_DIRTY;
}

/* P = A * B, full 4x4; P may alias A (each row of A is read before it is written). */
static void matmul4(float *p, const float *a, const float *b)
{
    for (int i = 0; i < 4; i++) {
        const float ai0 = MAT(a, i, 0), ai1 = MAT(a, i, 1), ai2 = MAT(a, i, 2), ai3 = MAT(a, i, 3);
        for (int j = 0; j < 4; j++)
            MAT(p, i, j) = ai0 * MAT(b, 0, j) + ai1 * MAT(b, 1, j) + ai2 * MAT(b, 2, j) + ai3 * MAT(b, 3, j);
    }
}

/* P = A * B for affine matrices (bottom row 0,0,0,1): the translation column adds A(i,3) directly. */
static void matmul34(float *p, const float *a, const float *b)
{
#if defined(__SSE2__)
    /* The same per-element sums as the loop below, four rows (one column of p) at a time:
     * ((a_i0*b_0j + a_i1*b_1j) + a_i2*b_2j) [+ a_i3]; row 3 is then set to 0 0 0 1.  a is read whole
     * before p is written (p may be a). */
    const __m128 c0 = _mm_loadu_ps(a), c1 = _mm_loadu_ps(a + 4), c2 = _mm_loadu_ps(a + 8);
    const __m128 c3 = _mm_loadu_ps(a + 12);
    __m128 col[4];
    for (int j = 0; j < 4; j++) {
        __m128 v = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, _mm_set1_ps(MAT(b, 0, j))),
                                         _mm_mul_ps(c1, _mm_set1_ps(MAT(b, 1, j)))),
                              _mm_mul_ps(c2, _mm_set1_ps(MAT(b, 2, j))));
        if (j == 3)
            v = _mm_add_ps(v, c3);
        col[j] = v;
    }
    for (int j = 0; j < 4; j++)
        _mm_storeu_ps(p + 4 * j, col[j]);
#else
    for (int i = 0; i < 3; i++) {
        const float ai0 = MAT(a, i, 0), ai1 = MAT(a, i, 1), ai2 = MAT(a, i, 2), ai3 = MAT(a, i, 3);
        for (int j = 0; j < 3; j++)
            MAT(p, i, j) = ai0 * MAT(b, 0, j) + ai1 * MAT(b, 1, j) + ai2 * MAT(b, 2, j);
        MAT(p, i, 3) = ai0 * MAT(b, 0, 3) + ai1 * MAT(b, 1, 3) + ai2 * MAT(b, 2, 3) + ai3;
    }
#endif
    MAT(p, 3, 0) = 0.0f;
    MAT(p, 3, 1) = 0.0f;
    MAT(p, 3, 2) = 0.0f;
    MAT(p, 3, 3) = 1.0f;
}

/* Current = Current * m, where m is known to be of the kind `flags` describes. */
static void matrix_multf(struct gl_matrix *mat, const float m[16], unsigned flags)
{
    mat->flags |= flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
    if (MAT_FLAGS_WITHIN(mat, MAT_FLAGS_3D))
        matmul34(mat->m, mat->m, m);
    else
        matmul4(mat->m, mat->m, m);
}

/* glMultMatrix: a general matrix; its flags are rebuilt from the values at the next analysis. */
void matrix_mul_floats(struct gl_matrix *mat, const float m[16])
{
    mat->flags |= MAT_FLAG_GENERAL | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE | MAT_DIRTY_FLAGS;
    matmul4(mat->m, mat->m, m);
}

void matrix_mul_matrix(struct gl_matrix *dest, const struct gl_matrix *a, const struct gl_matrix *b)
{
    dest->flags = a->flags | b->flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
    if (MAT_FLAGS_WITHIN(dest, MAT_FLAGS_3D))
        matmul34(dest->m, a->m, b->m);
    else
        matmul4(dest->m, a->m, b->m);
}

/*
 * glRotatef: rotation by `angle_degrees` about the axis (x, y, z), counter-clockwise when seen from
 * the tip of the axis looking back at the origin (the right-hand rule).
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
 * To be bit-identical with Mesa (llvmpipe-facts §1), the products are grouped as Mesa groups them:
 * (1-c)*(u_i*u_j) and u_i*s, each term rounded before the single add; theta is computed in double,
 * rounded once to float and handed to sinf/cosf; a single non-zero axis component skips the
 * normalisation (only its sign is used); an axis shorter than 1e-4 leaves the matrix unchanged.
 * The zero-angle no-op is the caller's (glRotatef's) rule.
 */
void matrix_rotate(struct gl_matrix *mat, float angle_degrees, float x, float y, float z)
{
    const float theta = (float)((double)angle_degrees * M_PI / 180.0);
    const float s = sinf(theta);
    const float c = cosf(theta);
    float r[16];
    mat4_identity(r);

    const bool only_x = x != 0.0f && y == 0.0f && z == 0.0f;
    const bool only_y = x == 0.0f && y != 0.0f && z == 0.0f;
    const bool only_z = x == 0.0f && y == 0.0f && z != 0.0f;

    if (only_x || only_y || only_z) {
        /* Axis-aligned: u = +-e_k, so v.u and u x v reduce to sign changes.  The basis vectors in
         * the rotation plane map to (c, +-s) and (-+s, c); the axis column stays e_k. */
        const float sg = (only_x ? x : only_y ? y : z) < 0.0f ? -s : s;
        const int k = only_x ? 0 : only_y ? 1 : 2;     /* axis index */
        const int a = (k + 1) % 3, b = (k + 2) % 3;    /* the plane (a, b), in right-handed order */
        MAT(r, a, a) = c;
        MAT(r, b, b) = c;
        MAT(r, b, a) = sg;   /* image of e_a: c e_a + s e_b */
        MAT(r, a, b) = -sg;  /* image of e_b: -s e_a + c e_b */
    } else {
        /* Step 1: the unit axis u. */
        const float mag = sqrtf(x * x + y * y + z * z);
        if (mag <= 1.0e-4f)
            return;
        const float u[3] = { x / mag, y / mag, z / mag };
        const float one_c = 1.0f - c;
        /* sin(theta) * u, the coefficients of the cross product u x v. */
        const float su[3] = { u[0] * s, u[1] * s, u[2] * s };

        /* Steps 2-5 for v = e_j: v.u = u_j, so (1-c)(v.u)u has components (1-c)*(u_i*u_j);
         * u x e_j has components su[...] with the signs of the cross product; cos(theta) e_j adds c
         * on the diagonal. */
        /* Written out per element (the same expressions as the loop over (j, i) they replace):
         * (u x e_j)_i = +su_k when (j, i, k) is an even permutation, -su_k when odd. */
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
    matrix_multf(mat, r, MAT_FLAG_ROTATION);
}

/* glTranslatef: the translation column, updated in place. */
void matrix_translate(struct gl_matrix *mat, float x, float y, float z)
{
    float *m = mat->m;
    for (int i = 0; i < 4; i++)
        m[12 + i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i];
    mat->flags |= MAT_FLAG_TRANSLATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

/* glScalef: columns scaled in place (not a matrix multiply). */
void matrix_scale(struct gl_matrix *mat, float x, float y, float z)
{
    float *m = mat->m;
    for (int i = 0; i < 4; i++) {
        m[i] *= x;
        m[4 + i] *= y;
        m[8 + i] *= z;
    }
    if (fabsf(x - y) < 1e-8f && fabsf(x - z) < 1e-8f)
        mat->flags |= MAT_FLAG_UNIFORM_SCALE;
    else
        mat->flags |= MAT_FLAG_GENERAL_SCALE;
    mat->flags |= MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

void matrix_frustum(struct gl_matrix *mat, float l, float r, float b, float t, float n, float f)
{
    float m[16] = { 0 };
    MAT(m, 0, 0) = (2.0f * n) / (r - l);
    MAT(m, 1, 1) = (2.0f * n) / (t - b);
    MAT(m, 0, 2) = (r + l) / (r - l);
    MAT(m, 1, 2) = (t + b) / (t - b);
    MAT(m, 2, 2) = -(f + n) / (f - n);
    MAT(m, 2, 3) = -(2.0f * f * n) / (f - n);
    MAT(m, 3, 2) = -1.0f;
    matrix_multf(mat, m, MAT_FLAG_PERSPECTIVE);
}

void matrix_ortho(struct gl_matrix *mat, float l, float r, float b, float t, float n, float f)
{
    float m[16];
    mat4_identity(m);
    MAT(m, 0, 0) = 2.0f / (r - l);
    MAT(m, 0, 3) = -(r + l) / (r - l);
    MAT(m, 1, 1) = 2.0f / (t - b);
    MAT(m, 1, 3) = -(t + b) / (t - b);
    MAT(m, 2, 2) = -2.0f / (f - n);
    MAT(m, 2, 3) = -(f + n) / (f - n);
    matrix_multf(mat, m, MAT_FLAG_GENERAL_SCALE | MAT_FLAG_TRANSLATION);
}

void mat4_transform_row_vector(float u[4], const float v[4], const float m[16])
{
    for (int c = 0; c < 4; c++)
        u[c] = v[0] * m[c * 4 + 0] + v[1] * m[c * 4 + 1] + v[2] * m[c * 4 + 2] + v[3] * m[c * 4 + 3];
}

bool matrix_is_length_preserving(const struct gl_matrix *mat)
{
    return MAT_FLAGS_WITHIN(mat, MAT_FLAGS_LENGTH_PRESERVING);
}
