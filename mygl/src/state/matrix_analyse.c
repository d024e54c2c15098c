/*
 * matrix_analyse.c — classifying a matrix and computing its inverse, as Mesa does before drawing
 * (llvmpipe-lighting-facts §1.2-§1.3).  The classification decides which inverse formula runs, and the
 * inverse feeds eye-space normals, object-space light positions, clip planes and eye-linear texgen,
 * so each formula keeps Mesa's float evaluation order.
 */
#include "state/matrix.h"

#include <math.h>
#include <string.h>

#define MAT(m, row, col) (m)[(col) * 4 + (row)]
#define SQ(x) ((x) * (x))

/* Bit i: element i is exactly 0.  Bits 16+i: diagonal element i is exactly 1. */
#define ZERO(i) (1u << (i))
#define ONE(i)  (1u << ((i) + 16))

#define MASK_NO_TRX      (ZERO(12) | ZERO(13) | ZERO(14))
#define MASK_NO_2D_SCALE (ONE(0) | ONE(5))
#define MASK_IDENTITY    (ONE(0) | ZERO(4) | ZERO(8) | ZERO(12) | ZERO(1) | ONE(5) | ZERO(9) | ZERO(13) | \
                          ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) | ZERO(3) | ZERO(7) | ZERO(11) | ONE(15))
#define MASK_2D_NO_ROT   (ZERO(4) | ZERO(8) | ZERO(1) | ZERO(9) | ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) | \
                          ZERO(3) | ZERO(7) | ZERO(11) | ONE(15))
#define MASK_2D          (ZERO(8) | ZERO(9) | ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) | \
                          ZERO(3) | ZERO(7) | ZERO(11) | ONE(15))
#define MASK_3D_NO_ROT   (ZERO(4) | ZERO(8) | ZERO(1) | ZERO(9) | ZERO(2) | ZERO(6) | \
                          ZERO(3) | ZERO(7) | ZERO(11) | ONE(15))
#define MASK_3D          (ZERO(3) | ZERO(7) | ZERO(11) | ONE(15))
#define MASK_PERSPECTIVE (ZERO(4) | ZERO(12) | ZERO(1) | ZERO(13) | ZERO(2) | ZERO(6) | \
                          ZERO(3) | ZERO(7) | ZERO(15))

static float dot2(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1]; }
static float dot3(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* After glLoadMatrix/glMultMatrix: rebuild flags and type from the element values. */
static void analyse_from_scratch(struct gl_matrix *mat)
{
    const float *m = mat->m;
    unsigned mask = 0;
    for (int i = 0; i < 16; i++)
        if (m[i] == 0.0f)
            mask |= 1u << i;
    if (m[0] == 1.0f) mask |= ONE(0);
    if (m[5] == 1.0f) mask |= ONE(5);
    if (m[10] == 1.0f) mask |= ONE(10);
    if (m[15] == 1.0f) mask |= ONE(15);

    mat->flags &= ~MAT_FLAGS_GEOMETRY;
    if ((mask & MASK_NO_TRX) != MASK_NO_TRX)
        mat->flags |= MAT_FLAG_TRANSLATION;

    if (mask == MASK_IDENTITY) {
        mat->type = MATRIX_IDENTITY;
    } else if ((mask & MASK_2D_NO_ROT) == MASK_2D_NO_ROT) {
        mat->type = MATRIX_2D_NO_ROT;
        if ((mask & MASK_NO_2D_SCALE) != MASK_NO_2D_SCALE)
            mat->flags |= MAT_FLAG_GENERAL_SCALE;
    } else if ((mask & MASK_2D) == MASK_2D) {
        const float mm = dot2(m, m), m4m4 = dot2(m + 4, m + 4), mm4 = dot2(m, m + 4);
        mat->type = MATRIX_2D;
        if (SQ(mm - 1) > SQ(1e-6f) || SQ(m4m4 - 1) > SQ(1e-6f))
            mat->flags |= MAT_FLAG_GENERAL_SCALE;
        mat->flags |= SQ(mm4) > SQ(1e-6f) ? MAT_FLAG_GENERAL_3D : MAT_FLAG_ROTATION;
    } else if ((mask & MASK_3D_NO_ROT) == MASK_3D_NO_ROT) {
        mat->type = MATRIX_3D_NO_ROT;
        if (SQ(m[0] - m[5]) < SQ(1e-6f) && SQ(m[0] - m[10]) < SQ(1e-6f)) {
            if (SQ(m[0] - 1.0f) > SQ(1e-6f))
                mat->flags |= MAT_FLAG_UNIFORM_SCALE;
        } else {
            mat->flags |= MAT_FLAG_GENERAL_SCALE;
        }
    } else if ((mask & MASK_3D) == MASK_3D) {
        const float c1 = dot3(m, m), c2 = dot3(m + 4, m + 4), c3 = dot3(m + 8, m + 8);
        const float d1 = dot3(m, m + 4);
        mat->type = MATRIX_3D;
        if (SQ(c1 - c2) < SQ(1e-6f) && SQ(c1 - c3) < SQ(1e-6f)) {
            if (SQ(c1 - 1.0f) > SQ(1e-6f))
                mat->flags |= MAT_FLAG_UNIFORM_SCALE;
        } else {
            mat->flags |= MAT_FLAG_GENERAL_SCALE;
        }
        if (SQ(d1) < SQ(1e-6f)) {
            /* Is column 2 the cross product of columns 0 and 1? */
            float cp[3] = { m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4] };
            cp[0] -= m[8];
            cp[1] -= m[9];
            cp[2] -= m[10];
            mat->flags |= dot3(cp, cp) < SQ(1e-6f) ? MAT_FLAG_ROTATION : MAT_FLAG_GENERAL_3D;
        } else {
            mat->flags |= MAT_FLAG_GENERAL_3D;
        }
    } else if ((mask & MASK_PERSPECTIVE) == MASK_PERSPECTIVE && m[11] == -1.0f) {
        mat->type = MATRIX_PERSPECTIVE;
        mat->flags |= MAT_FLAG_GENERAL;
    } else {
        mat->type = MATRIX_GENERAL;
        mat->flags |= MAT_FLAG_GENERAL;
    }
}

/* The flags are accurate: derive the type from them and a few element tests. */
static void analyse_from_flags(struct gl_matrix *mat)
{
    const float *m = mat->m;
    if (MAT_FLAGS_WITHIN(mat, 0)) {
        mat->type = MATRIX_IDENTITY;
    } else if (MAT_FLAGS_WITHIN(mat, MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE)) {
        mat->type = (m[10] == 1.0f && m[14] == 0.0f) ? MATRIX_2D_NO_ROT : MATRIX_3D_NO_ROT;
    } else if (MAT_FLAGS_WITHIN(mat, MAT_FLAGS_3D)) {
        const bool flat = m[8] == 0.0f && m[9] == 0.0f && m[2] == 0.0f && m[6] == 0.0f &&
                          m[10] == 1.0f && m[14] == 0.0f;
        mat->type = flat ? MATRIX_2D : MATRIX_3D;
    } else if (m[4] == 0.0f && m[12] == 0.0f && m[1] == 0.0f && m[13] == 0.0f && m[2] == 0.0f &&
               m[6] == 0.0f && m[3] == 0.0f && m[7] == 0.0f && m[11] == -1.0f && m[15] == 0.0f) {
        mat->type = MATRIX_PERSPECTIVE;
    } else {
        mat->type = MATRIX_GENERAL;
    }
}

/* Gauss-Jordan elimination with partial pivoting on [M | I] (Mesa's util_invert_mat4x4 order):
 * row updates for the identity half are skipped where the source element is 0. */
static bool invert_general(float *out, const float *m)
{
    float rows[4][8];
    float *r[4] = { rows[0], rows[1], rows[2], rows[3] };
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
            r[i][j] = MAT(m, i, j);
            r[i][4 + j] = (i == j) ? 1.0f : 0.0f;
        }
    }
    for (int col = 0; col < 3; col++) {
        /* Choose the pivot by bubbling the largest |r[.][col]| upwards, bottom to top. */
        for (int i = 3; i > col; i--) {
            if (fabsf(r[i][col]) > fabsf(r[i - 1][col])) {
                float *t = r[i];
                r[i] = r[i - 1];
                r[i - 1] = t;
            }
        }
        if (r[col][col] == 0.0f)
            return false;
        float mult[4];
        for (int i = col + 1; i < 4; i++)
            mult[i] = r[i][col] / r[col][col];
        /* Columns of the left half right of the pivot: always; the identity half: only if non-zero.
         * The last elimination step updates every column unconditionally. */
        for (int j = col + 1; j < 8; j++) {
            const float s = r[col][j];
            if (j >= 4 && col < 2 && s == 0.0f)
                continue;
            for (int i = col + 1; i < 4; i++)
                r[i][j] -= mult[i] * s;
        }
    }
    if (r[3][3] == 0.0f)
        return false;

    /* Back substitution. */
    float s = 1.0f / r[3][3];
    for (int j = 4; j < 8; j++)
        r[3][j] *= s;
    for (int row = 2; row >= 0; row--) {
        const float m_here = r[row][row + 1];
        s = 1.0f / r[row][row];
        for (int j = 4; j < 8; j++)
            r[row][j] = s * (r[row][j] - r[row + 1][j] * m_here);
        for (int above = row - 1; above >= 0; above--) {
            const float m_above = r[above][row + 1];
            for (int j = 4; j < 8; j++)
                r[above][j] -= r[row + 1][j] * m_above;
        }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            MAT(out, i, j) = r[i][4 + j];
    return true;
}

/* The translation column of an inverse whose 3x3 part is already in `out`. */
static void invert_translation(float *out, const float *in)
{
    for (int i = 0; i < 3; i++)
        MAT(out, i, 3) = -(MAT(in, 0, 3) * MAT(out, i, 0) + MAT(in, 1, 3) * MAT(out, i, 1) +
                           MAT(in, 2, 3) * MAT(out, i, 2));
}

/* 3x3 adjugate over the determinant, the determinant summed as positive and negative parts. */
static bool invert_3d_general(float *out, const float *in)
{
    float pos = 0.0f, neg = 0.0f, t;
#define ACC(v) do { t = (v); if (t >= 0.0f) pos += t; else neg += t; } while (0)
    ACC(MAT(in, 0, 0) * MAT(in, 1, 1) * MAT(in, 2, 2));
    ACC(MAT(in, 1, 0) * MAT(in, 2, 1) * MAT(in, 0, 2));
    ACC(MAT(in, 2, 0) * MAT(in, 0, 1) * MAT(in, 1, 2));
    ACC(-MAT(in, 2, 0) * MAT(in, 1, 1) * MAT(in, 0, 2));
    ACC(-MAT(in, 1, 0) * MAT(in, 0, 1) * MAT(in, 2, 2));
    ACC(-MAT(in, 0, 0) * MAT(in, 2, 1) * MAT(in, 1, 2));
#undef ACC
    float det = pos + neg;
    if (fabsf(det) < 1e-25f)
        return false;
    det = 1.0f / det;
    MAT(out, 0, 0) = ((MAT(in, 1, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 1, 2)) * det);
    MAT(out, 0, 1) = (-(MAT(in, 0, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 0, 2)) * det);
    MAT(out, 0, 2) = ((MAT(in, 0, 1) * MAT(in, 1, 2) - MAT(in, 1, 1) * MAT(in, 0, 2)) * det);
    MAT(out, 1, 0) = (-(MAT(in, 1, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 1, 2)) * det);
    MAT(out, 1, 1) = ((MAT(in, 0, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 0, 2)) * det);
    MAT(out, 1, 2) = (-(MAT(in, 0, 0) * MAT(in, 1, 2) - MAT(in, 1, 0) * MAT(in, 0, 2)) * det);
    MAT(out, 2, 0) = ((MAT(in, 1, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 1, 1)) * det);
    MAT(out, 2, 1) = (-(MAT(in, 0, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 0, 1)) * det);
    MAT(out, 2, 2) = ((MAT(in, 0, 0) * MAT(in, 1, 1) - MAT(in, 1, 0) * MAT(in, 0, 1)) * det);
    invert_translation(out, in);
    return true;
}

static bool invert_3d(struct gl_matrix *mat)
{
    const float *in = mat->m;
    float *out = mat->inv;
    if (!MAT_FLAGS_WITHIN(mat, MAT_FLAGS_ANGLE_PRESERVING))
        return invert_3d_general(out, in);

    if (mat->flags & MAT_FLAG_UNIFORM_SCALE) {
        float scale = MAT(in, 0, 0) * MAT(in, 0, 0) + MAT(in, 0, 1) * MAT(in, 0, 1) + MAT(in, 0, 2) * MAT(in, 0, 2);
        if (scale == 0.0f)
            return false;
        scale = 1.0f / scale;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                MAT(out, i, j) = scale * MAT(in, j, i);
    } else if (mat->flags & MAT_FLAG_ROTATION) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                MAT(out, i, j) = MAT(in, j, i);
    } else {
        /* Pure translation. */
        mat4_identity(out);
        for (int i = 0; i < 3; i++)
            MAT(out, i, 3) = -MAT(in, i, 3);
        return true;
    }
    if (mat->flags & MAT_FLAG_TRANSLATION)
        invert_translation(out, in);
    else
        MAT(out, 0, 3) = MAT(out, 1, 3) = MAT(out, 2, 3) = 0.0f;
    return true;
}

static bool invert_no_rot(struct gl_matrix *mat, int dims)
{
    const float *in = mat->m;
    float *out = mat->inv;
    for (int i = 0; i < dims; i++)
        if (MAT(in, i, i) == 0)
            return false;
    mat4_identity(out);
    for (int i = 0; i < dims; i++)
        MAT(out, i, i) = 1.0f / MAT(in, i, i);
    if (mat->flags & MAT_FLAG_TRANSLATION)
        for (int i = 0; i < dims; i++)
            MAT(out, i, 3) = -(MAT(in, i, 3) * MAT(out, i, i));
    return true;
}

static void matrix_invert(struct gl_matrix *mat)
{
    bool ok;
    switch (mat->type) {
    case MATRIX_IDENTITY:  mat4_identity(mat->inv); ok = true; break;
    case MATRIX_3D_NO_ROT: ok = invert_no_rot(mat, 3); break;
    case MATRIX_2D_NO_ROT: ok = invert_no_rot(mat, 2); break;
    case MATRIX_2D:
    case MATRIX_3D:        ok = invert_3d(mat); break;
    default:               ok = invert_general(mat->inv, mat->m); break;
    }
    if (ok) {
        mat->flags &= ~MAT_FLAG_SINGULAR;
    } else {
        mat->flags |= MAT_FLAG_SINGULAR;
        mat4_identity(mat->inv);
    }
}

void matrix_analyse(struct gl_matrix *mat)
{
    if (mat->flags & MAT_DIRTY_TYPE) {
        if (mat->flags & MAT_DIRTY_FLAGS)
            analyse_from_scratch(mat);
        else
            analyse_from_flags(mat);
    }
    if (mat->flags & MAT_DIRTY_INVERSE) {
        matrix_invert(mat);
        mat->flags &= ~MAT_DIRTY_INVERSE;
    }
    mat->flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE);
}
