/*
 * matrix.h — 4x4 matrices as Mesa keeps them: the elements (column-major, m[col*4+row]), the inverse,
 * and the flags that say what kind of transform it is.  The flags decide which multiply runs (the
 * 3x4 multiply gives different signs of zero) and which inverse formula lighting sees, so they are
 * tracked exactly as Mesa tracks them (llvmpipe-lighting-facts §1.2).
 *
 *   matrix_init, matrix_set_identity, matrix_load, matrix_mul_floats  — loading and general products
 *   matrix_mul_kind        — Current = Current * m for an m of a known kind (the multiply the flags pick)
 *   matrix_rotate          — glRotatef by the derived arbitrary-axis formula (state/matrix_rotate.c)
 *   matrix_translate, matrix_scale, matrix_frustum, matrix_ortho
 *   matrix_analyse         — recompute type/inverse if dirty (run at push, draw and spot-direction time)
 *   matrix_mul_matrix      — dest = a * b with flag union (used for the MVP)
 *   matrix_is_length_preserving
 */
#ifndef MYGL_MATRIX_H
#define MYGL_MATRIX_H

#include <stdbool.h>
#include <string.h>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

/* Flags (what the transform is made of). */
#define MAT_FLAG_GENERAL        0x1u
#define MAT_FLAG_ROTATION       0x2u
#define MAT_FLAG_TRANSLATION    0x4u
#define MAT_FLAG_UNIFORM_SCALE  0x8u
#define MAT_FLAG_GENERAL_SCALE  0x10u
#define MAT_FLAG_GENERAL_3D     0x20u
#define MAT_FLAG_PERSPECTIVE    0x40u
#define MAT_FLAG_SINGULAR       0x80u
#define MAT_DIRTY_TYPE          0x100u
#define MAT_DIRTY_FLAGS         0x200u
#define MAT_DIRTY_INVERSE       0x400u
/* Not Mesa's: the elements are bitwise the identity's.  Set only by matrix_init and matrix_set_identity,
 * cleared by everything that writes the elements (all of it in state/matrix_*.c), so that glRotatef can
 * tell an identity base with one test (state/matrix_rotate.c).  Outside the geometry and dirt masks. */
#define MAT_IS_IDENTITY         0x800u

#define MAT_FLAGS_ANGLE_PRESERVING (MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE)
#define MAT_FLAGS_GEOMETRY (MAT_FLAG_GENERAL | MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | \
                            MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D | \
                            MAT_FLAG_PERSPECTIVE | MAT_FLAG_SINGULAR)
#define MAT_FLAGS_LENGTH_PRESERVING (MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION)
#define MAT_FLAGS_3D (MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE | \
                      MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D)
#define MAT_DIRTY (MAT_DIRTY_TYPE | MAT_DIRTY_FLAGS | MAT_DIRTY_INVERSE)

/* True when every geometry flag of the matrix lies inside `allowed`. */
#define MAT_FLAGS_WITHIN(mat, allowed) ((MAT_FLAGS_GEOMETRY & ~(allowed) & (mat)->flags) == 0)

/* Matrix types (which inverse formula applies). */
enum matrix_type {
    MATRIX_GENERAL,
    MATRIX_IDENTITY,
    MATRIX_3D_NO_ROT,
    MATRIX_PERSPECTIVE,
    MATRIX_2D,
    MATRIX_2D_NO_ROT,
    MATRIX_3D
};

struct gl_matrix {
    float m[16];
    float inv[16];
    unsigned flags;
    enum matrix_type type;
};

void matrix_init(struct gl_matrix *mat);
void matrix_load(struct gl_matrix *mat, const float m[16]);
void matrix_mul_kind(struct gl_matrix *mat, const float m[16], unsigned flags);
void matrix_mul_floats(struct gl_matrix *mat, const float m[16]);
void matrix_mul_matrix(struct gl_matrix *dest, const struct gl_matrix *a, const struct gl_matrix *b);
void matrix_rotate(struct gl_matrix *mat, float angle_degrees, float x, float y, float z);
void matrix_translate(struct gl_matrix *mat, float x, float y, float z);
void matrix_scale(struct gl_matrix *mat, float x, float y, float z);
void matrix_frustum(struct gl_matrix *mat, float l, float r, float b, float t, float n, float f);
void matrix_ortho(struct gl_matrix *mat, float l, float r, float b, float t, float n, float f);
void matrix_analyse(struct gl_matrix *mat);
bool matrix_is_length_preserving(const struct gl_matrix *mat);

/* glLoadIdentity (inline: it runs once per call of a hot entry point): the elements and the inverse
 * become the identity, as Mesa's _math_matrix_set_identity writes both; the geometry flags are kept
 * (they are "sticky", lighting-facts §1.2) and the dirt is cleared.  Whole-column stores, so that a
 * later 16-byte load of a column (matrix_rotate's identity test) is forwarded from one store. */
static inline void matrix_set_identity(struct gl_matrix *mat)
{
#if defined(__SSE2__)
    const __m128 e0 = _mm_setr_ps(1.0f, 0.0f, 0.0f, 0.0f), e1 = _mm_setr_ps(0.0f, 1.0f, 0.0f, 0.0f);
    const __m128 e2 = _mm_setr_ps(0.0f, 0.0f, 1.0f, 0.0f), e3 = _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f);
    _mm_storeu_ps(mat->m, e0);
    _mm_storeu_ps(mat->m + 4, e1);
    _mm_storeu_ps(mat->m + 8, e2);
    _mm_storeu_ps(mat->m + 12, e3);
    _mm_storeu_ps(mat->inv, e0);
    _mm_storeu_ps(mat->inv + 4, e1);
    _mm_storeu_ps(mat->inv + 8, e2);
    _mm_storeu_ps(mat->inv + 12, e3);
#else
    static const float identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    memcpy(mat->m, identity, sizeof(identity));
    memcpy(mat->inv, identity, sizeof(identity));
#endif
    mat->type = MATRIX_IDENTITY;
    mat->flags = (mat->flags & ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE)) | MAT_IS_IDENTITY;
}

/* Plain float helpers on raw column-major arrays. */
void mat4_identity(float m[16]);
/* u = v * m (row vector times matrix), summed left to right: clip planes, eye planes. */
void mat4_transform_row_vector(float u[4], const float v[4], const float m[16]);

#endif
