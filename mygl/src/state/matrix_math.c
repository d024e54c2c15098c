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
    mat->flags = MAT_IS_IDENTITY;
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
void matrix_mul_kind(struct gl_matrix *mat, const float m[16], unsigned flags)
{
    mat->flags = (mat->flags | flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
    if (MAT_FLAGS_WITHIN(mat, MAT_FLAGS_3D))
        matmul34(mat->m, mat->m, m);
    else
        matmul4(mat->m, mat->m, m);
}

/* glMultMatrix: a general matrix; its flags are rebuilt from the values at the next analysis. */
void matrix_mul_floats(struct gl_matrix *mat, const float m[16])
{
    mat->flags = (mat->flags | MAT_FLAG_GENERAL | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE | MAT_DIRTY_FLAGS) &
                 ~MAT_IS_IDENTITY;
    matmul4(mat->m, mat->m, m);
}

void matrix_mul_matrix(struct gl_matrix *dest, const struct gl_matrix *a, const struct gl_matrix *b)
{
    dest->flags = (a->flags | b->flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
    if (MAT_FLAGS_WITHIN(dest, MAT_FLAGS_3D))
        matmul34(dest->m, a->m, b->m);
    else
        matmul4(dest->m, a->m, b->m);
}

/* glTranslatef: the translation column, updated in place. */
void matrix_translate(struct gl_matrix *mat, float x, float y, float z)
{
    float *m = mat->m;
    for (int i = 0; i < 4; i++)
        m[12 + i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i];
    mat->flags = (mat->flags | MAT_FLAG_TRANSLATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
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
    mat->flags = (mat->flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE) & ~MAT_IS_IDENTITY;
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
    matrix_mul_kind(mat, m, MAT_FLAG_PERSPECTIVE);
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
    matrix_mul_kind(mat, m, MAT_FLAG_GENERAL_SCALE | MAT_FLAG_TRANSLATION);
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
