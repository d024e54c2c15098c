/* rotate_paths.c: glRotatef's shortcuts (mygl/src/state/matrix_rotate.c) against the plain computation, bit for bit.
 *
 *   1. The vector-built R (rotation_build_lanes) equals the scalar R (rotation_build) for every finite input.
 *   2. matrix_rotate on a base matrix equals "scalar R, then the multiply the flags pick" (matrix_mul_kind): on the
 *      identity under every kind of sticky flags (matmul34 and matmul4), where the identity shortcut applies, and on
 *      bases the shortcut must not take (an identity with a -0, the identity loaded as a general matrix, random
 *      affine and general matrices).  Elements, flags and type must match; NaNs too, bit for bit (both sides run
 *      the same multiply whenever one can appear).
 *   3. The shortcut's premise on its own: I * R computed by the multiply is R whenever rotation_is_plain(R).
 *   4. matrix_is_identity and rotation_is_plain on every single-element change (-0, 1 ulp, infinity, NaN).
 *   5. MAT_IS_IDENTITY, the shortcut's test, is set only on a bitwise identity, over random chains of the calls
 *      that write a matrix.
 *   6. rotation_theta, the usual case's angle in radians, against Mesa's expression (see check_theta).
 * Inputs: seeded random angles and axes, and special values (zeros of both signs, axis-aligned axes, axes on both
 * sides of the 1e-4 threshold, tiny and huge values, denormals, infinities, NaNs).  The counts printed at the end
 * show that each path ran; the test fails if one never did. */
#include "state/matrix.h"
#include "state/matrix_rotation.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* splitmix64, fixed seed: deterministic inputs. */
static uint64_t rng_counter = 0x8A5CD789635D2DFFULL;

static uint64_t next_u64(void)
{
    uint64_t z = (rng_counter += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
static uint32_t below(uint32_t n) { return (uint32_t)(next_u64() % n); }
/* Uniform in [lo, hi): 24 random bits scaled. */
static float range_f(float lo, float hi) { return lo + (hi - lo) * ((float)(next_u64() >> 40) * 0x1p-24f); }

static float bits_f(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof(f));
    return f;
}
static uint32_t f_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof(u));
    return u;
}

static const float special[] = {
    0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.25f, 2.0f, 1e-4f, -1e-4f, 1.0001e-4f, 5e-5f, 1e-5f, 1e-20f, -1e-30f,
    1.4e-45f, -1.4e-45f, 1e-38f, 1e20f, -1e30f, 3.4e38f, -3.4e38f, INFINITY, -INFINITY, NAN, -NAN,
};
#define N_SPECIAL (sizeof(special) / sizeof(special[0]))

static const float special_angle[] = {
    0.0f, -0.0f, 90.0f, -90.0f, 180.0f, 270.0f, 360.0f, 720.0f, 45.0f, 1e-44f, -1e-44f, 1.4e-45f, 1e-38f, 1e-30f,
    1e-7f, 1e30f, -3.4e38f, INFINITY, -INFINITY, NAN,
};
#define N_SPECIAL_ANGLE (sizeof(special_angle) / sizeof(special_angle[0]))

static float pick_axis_component(void)
{
    switch (below(4)) {
    case 0: return special[below(N_SPECIAL)];
    case 1: return range_f(-1.0f, 1.0f) * powf(10.0f, range_f(-6.0f, 6.0f));
    default: return range_f(-2.0f, 2.0f);
    }
}

static float pick_angle(void)
{
    switch (below(6)) {
    case 0: return special_angle[below(N_SPECIAL_ANGLE)];
    case 1: return range_f(-1.0f, 1.0f) * powf(10.0f, range_f(-40.0f, 30.0f));
    default: return range_f(-720.0f, 720.0f);
    }
}

static int failures;

static int same_bits(const float *a, const float *b, int n)
{
    return memcmp(a, b, sizeof(float) * (size_t)n) == 0;
}

static void report(const char *what, float angle, float x, float y, float z, const float *got, const float *want)
{
    if (++failures > 20)
        return;
    printf("FAIL %s: glRotatef(%a, %a, %a, %a)\n", what, (double)angle, (double)x, (double)y, (double)z);
    for (int i = 0; i < 16; i++)
        if (f_bits(got[i]) != f_bits(want[i]))
            printf("  m[%d]: got %08x want %08x\n", i, f_bits(got[i]), f_bits(want[i]));
}

/* The bases a rotation is multiplied onto. */
enum { N_IDENTITY_FLAGS = 7 };
static const unsigned identity_flags[N_IDENTITY_FLAGS] = {
    0, MAT_FLAG_ROTATION, MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE, MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D,
    MAT_FLAG_GENERAL, MAT_FLAG_PERSPECTIVE, MAT_FLAG_ROTATION | MAT_FLAG_SINGULAR,
};

/* Bases are made through the library's own calls, so that MAT_IS_IDENTITY says what they hold. */
static void make_base(struct gl_matrix *base, int which)
{
    matrix_init(base);
    if (which < N_IDENTITY_FLAGS) {   /* glLoadIdentity under sticky flags */
        base->flags |= identity_flags[which];
        matrix_set_identity(base);
        return;
    }
    float m[16];
    mat4_identity(m);
    switch (which - N_IDENTITY_FLAGS) {
    case 0:   /* the identity but for one -0: not bitwise the identity */
        m[1 + 4 * below(3)] = -0.0f;
        break;
    case 1:   /* the identity through glLoadMatrixf: the flag does not know it (the multiply runs) */
        break;
    case 2:   /* a random affine matrix */
        for (int c = 0; c < 4; c++)
            for (int r = 0; r < 3; r++)
                m[c * 4 + r] = range_f(-3.0f, 3.0f);
        break;
    default:  /* a random general matrix, now and then with special values */
        for (int i = 0; i < 16; i++)
            m[i] = below(8) == 0 ? special[below(N_SPECIAL)] : range_f(-3.0f, 3.0f);
        break;
    }
    matrix_load(base, m);
    base->flags &= ~MAT_FLAG_GENERAL;
    base->flags |= which - N_IDENTITY_FLAGS == 3 ? MAT_FLAG_GENERAL : MAT_FLAG_ROTATION;
}
#define N_BASES (N_IDENTITY_FLAGS + 4)

/* MAT_IS_IDENTITY is only ever set on a bitwise identity: random chains of the calls that write a matrix. */
static long flag_checks;

static void check_identity_flag_chains(void)
{
    for (int chain = 0; chain < 20000; chain++) {
        struct gl_matrix mat, other, prod;
        matrix_init(&mat);
        for (int step = 0; step < 8; step++) {
            float m[16];
            mat4_identity(m);
            const float a = pick_angle(), x = range_f(-2.0f, 2.0f), y = below(3) ? 0.0f : range_f(-2.0f, 2.0f);
            switch (below(11)) {
            case 0: matrix_set_identity(&mat); break;
            case 1: matrix_load(&mat, m); break;
            case 2: m[below(16)] = special[below(N_SPECIAL)]; matrix_load(&mat, m); break;
            case 3: matrix_rotate(&mat, a, x, y, below(2) ? 0.0f : 1.0f); break;
            case 4: matrix_translate(&mat, x, y, 0.0f); break;
            case 5: matrix_scale(&mat, 1.0f, 1.0f, below(2) ? 1.0f : x); break;
            case 6: m[below(16)] = -0.0f; matrix_mul_floats(&mat, m); break;
            case 7: matrix_mul_kind(&mat, m, MAT_FLAG_ROTATION); break;
            case 8: matrix_ortho(&mat, -1.0f, 1.0f, -1.0f, 1.0f, 1.0f, -1.0f); break;
            case 9: matrix_init(&other); matrix_mul_matrix(&prod, &other, &mat); mat = prod; break;
            default: matrix_analyse(&mat); break;
            }
            flag_checks++;
            if ((mat.flags & MAT_IS_IDENTITY) && !matrix_is_identity(mat.m)) {
                if (++failures <= 20)
                    printf("FAIL MAT_IS_IDENTITY set on a matrix that is not the identity (chain %d step %d)\n",
                           chain, step);
            }
        }
    }
}

static long lanes_checked, shortcut_cases, identity_not_plain, product_differs_from_r, products_checked;

static void check_case(float angle, float x, float y, float z)
{
    struct rotation rot;
    const enum rotation_kind kind = rotation_prepare(&rot, angle, x, y, z);
    float r[16];
    if (kind != ROTATION_NONE)
        rotation_build(r, &rot, kind);

    /* 1. Lanes against scalar. */
    if (kind == ROTATION_GENERAL_FINITE) {
        float lanes[16];
        rotation_build_lanes(lanes, &rot);
        lanes_checked++;
        if (!same_bits(lanes, r, 16))
            report("lanes vs scalar R", angle, x, y, z, lanes, r);
    }

    /* 2. matrix_rotate against R and the full multiply. */
    for (int b = 0; b < N_BASES; b++) {
        struct gl_matrix base, got, want;
        make_base(&base, b);
        got = base;
        want = base;
        matrix_rotate(&got, angle, x, y, z);
        if (kind != ROTATION_NONE)
            matrix_mul_kind(&want, r, MAT_FLAG_ROTATION);
        products_checked++;
        if (!same_bits(got.m, want.m, 16) || got.flags != want.flags || got.type != want.type)
            report(b < N_IDENTITY_FLAGS ? "identity base" : "other base", angle, x, y, z, got.m, want.m);
        if (kind == ROTATION_NONE || b >= N_IDENTITY_FLAGS)
            continue;
        /* 3. The premise: I * R is R exactly when R is plain. */
        if (rotation_is_plain(r)) {
            shortcut_cases++;
            if (!same_bits(want.m, r, 16))
                report("I * R vs plain R", angle, x, y, z, want.m, r);
        } else {
            identity_not_plain++;
            if (!same_bits(want.m, r, 16))
                product_differs_from_r++;
        }
    }
}

/* 6. rotation_theta (the usual case's theta, a product in place of Mesa's division where that cannot change
 *    the float) against Mesa's expression: every 7th float bit pattern (all exponents and signs) and the
 *    special angles.  All 2^32 patterns were checked once the same way (0 differences). */
static long theta_checked, theta_window_hits;

static void check_theta_one(float angle)
{
    const double p = (double)angle * M_PI;
    const float want = (float)(p / 180.0);
    const float got = rotation_theta(angle);
    uint64_t qbits;
    const double q = p * (1.0 / 180.0);
    memcpy(&qbits, &q, sizeof(qbits));
    if (((uint32_t)qbits & 0x1fffffffu) - (0x10000000u - 8u) <= 16u)
        theta_window_hits++;
    theta_checked++;
    if (f_bits(got) != f_bits(want) && !(isnan(got) && isnan(want))) {
        if (++failures <= 20)
            printf("FAIL rotation_theta(%a) = %08x, want %08x\n", (double)angle, f_bits(got), f_bits(want));
    }
}

static void check_theta(void)
{
    for (uint64_t u = 0; u < (1ull << 32); u += 7)
        check_theta_one(bits_f((uint32_t)u));
    for (size_t a = 0; a < N_SPECIAL_ANGLE; a++)
        check_theta_one(special_angle[a]);
}

static void check_predicates(void)
{
    float id[16];
    mat4_identity(id);
    if (!matrix_is_identity(id)) {
        printf("FAIL matrix_is_identity(identity)\n");
        failures++;
    }
    const float replace[] = { -0.0f, 1.4e-45f, 1.0f, -1.0f, INFINITY, NAN };
    for (int i = 0; i < 16; i++) {
        for (size_t k = 0; k < sizeof(replace) / sizeof(replace[0]); k++) {
            float m[16];
            memcpy(m, id, sizeof(m));
            m[i] = f_bits(m[i]) == f_bits(replace[k]) ? bits_f(f_bits(m[i]) + 1) : replace[k];
            if (matrix_is_identity(m)) {
                printf("FAIL matrix_is_identity with m[%d] = %08x\n", i, f_bits(m[i]));
                failures++;
            }
        }
    }
    /* rotation_is_plain: only the 3x3 part counts; -0, infinities and NaNs there make R not plain. */
    const float bad[] = { -0.0f, INFINITY, -INFINITY, NAN, -NAN };
    const float good[] = { 0.0f, 1.4e-45f, -1.4e-45f, 3.4e38f, -1.0f };
    for (int col = 0; col < 4; col++) {
        for (int row = 0; row < 4; row++) {
            for (int k = 0; k < 5; k++) {
                float m[16];
                memcpy(m, id, sizeof(m));
                m[col * 4 + row] = bad[k];
                const int in_3x3 = col < 3 && row < 3;
                if (rotation_is_plain(m) == in_3x3) {
                    printf("FAIL rotation_is_plain with m[%d] = %08x\n", col * 4 + row, f_bits(bad[k]));
                    failures++;
                }
                m[col * 4 + row] = good[k];
                if (!rotation_is_plain(m)) {
                    printf("FAIL rotation_is_plain with m[%d] = %08x\n", col * 4 + row, f_bits(good[k]));
                    failures++;
                }
            }
        }
    }
}

int main(void)
{
    check_predicates();
    check_identity_flag_chains();
    check_theta();
    /* Every special angle with every special axis component pattern (one component varied at a time
     * around a few fixed axes, and all three from the special list). */
    for (size_t a = 0; a < N_SPECIAL_ANGLE; a++) {
        for (size_t i = 0; i < N_SPECIAL; i++) {
            const float v = special[i];
            check_case(special_angle[a], v, 0.0f, 0.0f);
            check_case(special_angle[a], 0.0f, v, 0.0f);
            check_case(special_angle[a], -0.0f, -0.0f, v);
            check_case(special_angle[a], v, 1.0f, 0.5f);
            check_case(special_angle[a], 1.0f, v, -0.5f);
            check_case(special_angle[a], -0.5f, 1.0f, v);
            check_case(special_angle[a], v, v, -0.0f);
            for (size_t j = 0; j < N_SPECIAL; j += 3)
                check_case(special_angle[a], v, special[j], special[(i + j) % N_SPECIAL]);
        }
    }
    for (int n = 0; n < 200000; n++)
        check_case(pick_angle(), pick_axis_component(), pick_axis_component(), pick_axis_component());

    printf("theta checked %ld (near a float boundary: %ld), identity-flag checks %ld, lanes checked %ld, products checked %ld, identity shortcut cases %ld, identity cases not plain %ld "
           "(of which I*R != R: %ld)\n", theta_checked, theta_window_hits, flag_checks, lanes_checked, products_checked, shortcut_cases, identity_not_plain,
           product_differs_from_r);
    if (theta_window_hits == 0 || lanes_checked < 100000 || shortcut_cases < 100000 || identity_not_plain < 1000 || product_differs_from_r == 0) {
        printf("FAIL: a path was not exercised enough\n");
        failures++;
    }
    if (failures) {
        printf("%d failures\n", failures);
        return 1;
    }
    printf("ok\n");
    return 0;
}
