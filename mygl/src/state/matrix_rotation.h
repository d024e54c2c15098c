/*
 * matrix_rotation.h — the pieces of glRotatef (state/matrix_rotate.c), visible to the tests that prove its
 * fast paths bit-identical to the plain computation (tests/matrix/rotate_paths.c).
 *
 *   rotation_prepare       — sine, cosine and which way R is built (Mesa's tests, in Mesa's order)
 *   rotation_theta         — the angle in radians as matrix_rotate's usual case computes it
 *   rotation_build         — R as a 4x4 matrix, scalar: the reference for every input
 *   rotation_build_lanes   — the same R four lanes at a time (ROTATION_GENERAL_FINITE only)
 *   matrix_is_identity     — the 16 floats are bitwise the identity's
 *   rotation_is_plain      — R's 3x3 part is finite and holds no -0: I * R is then R exactly
 */
#ifndef MYGL_MATRIX_ROTATION_H
#define MYGL_MATRIX_ROTATION_H

#include <stdbool.h>

enum rotation_kind {
    ROTATION_NONE,            /* axis shorter than 1e-4: the matrix is left unchanged */
    ROTATION_AXIS_ALIGNED,    /* exactly one axis component is non-zero: only its sign is used */
    ROTATION_GENERAL,         /* normalised axis, some input (or |axis|) not finite */
    ROTATION_GENERAL_FINITE   /* normalised axis, angle and |axis| finite */
};

struct rotation {
    float s, c;        /* sinf and cosf of the angle in radians */
    float x, y, z;     /* the axis as given */
    float mag;         /* sqrtf((x*x + y*y) + z*z), for the general kinds */
};

/* (float)((double)angle_degrees * M_PI / 180.0), bit for bit, mostly without the division. */
float rotation_theta(float angle_degrees);
enum rotation_kind rotation_prepare(struct rotation *rot, float angle_degrees, float x, float y, float z);
/* R for any kind but ROTATION_NONE, element by element as Mesa computes it. */
void rotation_build(float r[16], const struct rotation *rot, enum rotation_kind kind);
/* R for ROTATION_GENERAL_FINITE, built by the vector code matrix_rotate uses (the scalar code where
 * SSE2 is missing). */
void rotation_build_lanes(float r[16], const struct rotation *rot);
bool matrix_is_identity(const float m[16]);
bool rotation_is_plain(const float r[16]);

#endif
