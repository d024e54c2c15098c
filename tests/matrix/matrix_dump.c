/* matrix_dump.c: every fixed-function matrix call, its results printed as bit patterns.
 *
 * Built twice from this one source: against the reference (Debian 12 OSMesa + GLU) and against mygl. The two
 * executables run in separate processes; compare_outputs.py requires their outputs to be identical line for
 * line. Plain C11 using only the GL, GLU and OSMesa APIs, so the same file compiles against either set of
 * headers. Deterministic: one fixed xorshift64* seed, no clock, no addresses printed.
 *
 * Sections:
 *   1. 20 000 glRotatef/glRotated cases in 18 categories (general, axis-aligned, tiny axes on both sides of the
 *      1e-4 threshold, zero axis, zero angle, huge angles, denormals, double arguments, loaded and built bases).
 *   2. 3000 random chains of 1-12 matrix calls, the current matrix printed after every call.
 *   3. 500 chains that also contain glBegin/glEnd (state validation, calls that are illegal inside Begin/End).
 *   4. queries: glGetIntegerv/Floatv/Doublev/Booleanv of stack depths, maximum depths, GL_MATRIX_MODE and
 *      matrices (Mesa converts a matrix to integers like a colour, so the integer form is worth comparing).
 *   5. 400 calls with infinite or NaN arguments. The result's NaNs are printed as one canonical pattern: which
 *      NaN payload and sign x86 propagates depends on operand order, which a compiler may swap for a commutative
 *      operation, so only "NaN here" is required to match; infinities and finite values are compared bit for bit.
 *   6. two contexts: each has its own matrix stacks, kept across OSMesaMakeCurrent switches.
 *
 * Chains use every matrix call, glLoadTransposeMatrix* and glMultTransposeMatrix* included, and the state after
 * a chain is also read as GL_TRANSPOSE_*_MATRIX, as doubles and as integers.
 * Output format (see compare_outputs.py): "## group", "# case", then "<tag>:<kind> tokens"; kind f = float bits,
 * d = double bits, i = int32 bits, e = GL error codes, b = booleans. Last line "cases N".
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { N_ROTATE = 20000, N_CHAINS = 3000, N_VALIDATE_CHAINS = 500, MAX_CHAIN = 12, N_ROT_CATEGORIES = 18 };

/* ------------------------------------------------------------------------------------------------------------
 * Deterministic random numbers (xorshift64*, fixed seed)
 * ---------------------------------------------------------------------------------------------------------- */
static uint64_t rng_state = 0x9E3779B97F4A7C15ULL;

static uint64_t next_u64(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 0x2545F4914F6CDD1DULL;
}
static uint32_t below(uint32_t n) { return (uint32_t)((next_u64() >> 32) % n); }
static double unit_d(void) { return (double)(next_u64() >> 11) * (1.0 / 9007199254740992.0); } /* [0,1) */
static double range_d(double lo, double hi) { return lo + (hi - lo) * unit_d(); }
static float range_f(float lo, float hi) { return (float)range_d(lo, hi); }
static int chance(unsigned percent) { return below(100) < percent; }
static float pick_f(const float *v, size_t n) { return v[below((uint32_t)n)]; }
#define PICK(arr) pick_f(arr, sizeof(arr) / sizeof(arr[0]))

/* ------------------------------------------------------------------------------------------------------------
 * Printing
 * ---------------------------------------------------------------------------------------------------------- */
static unsigned long long n_cases;

static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, sizeof u); return u; }
static uint64_t dbits(double d) { uint64_t u; memcpy(&u, &d, sizeof u); return u; }
static float f_from_bits(uint32_t u) { float f; memcpy(&f, &u, sizeof f); return f; }

static void put_f(const char *tag, const GLfloat *v, int n)
{
    printf("%s:f", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)fbits(v[i]));
    putchar('\n');
}
static void put_d(const char *tag, const GLdouble *v, int n)
{
    printf("%s:d", tag);
    for (int i = 0; i < n; i++) printf(" %016llx", (unsigned long long)dbits(v[i]));
    putchar('\n');
}
static void put_i(const char *tag, const GLint *v, int n)
{
    printf("%s:i", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)(uint32_t)v[i]);
    putchar('\n');
}
static void put_b(const char *tag, const GLboolean *v, int n)
{
    printf("%s:b", tag);
    for (int i = 0; i < n; i++) printf(" %x", (unsigned)v[i]);
    putchar('\n');
}
static void put_err(const char *tag) { printf("%s:e %x\n", tag, (unsigned)glGetError()); }

static void put_mat_args(const char *name, const GLfloat *m)
{
    printf("%s(", name);
    for (int i = 0; i < 16; i++) printf("%s%.9g", i ? "," : "", (double)m[i]);
    printf(")");
}
static void put_matd_args(const char *name, const GLdouble *m)
{
    printf("%s(", name);
    for (int i = 0; i < 16; i++) printf("%s%.17g", i ? "," : "", m[i]);
    printf(")");
}

/* Queries fill their output with a sentinel first, so an implementation that does not write is seen
 * deterministically instead of printing stack garbage. */
static void get_f(GLenum pname, GLfloat *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = f_from_bits(0xDEADBEEFu);
    glGetFloatv(pname, out);
}
static void get_d(GLenum pname, GLdouble *out, int n)
{
    for (int i = 0; i < n; i++) memcpy(&out[i], &(uint64_t){0xDEADBEEFDEADBEEFULL}, sizeof(double));
    glGetDoublev(pname, out);
}
static void get_i(GLenum pname, GLint *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = (GLint)0x5EADBEEF;
    glGetIntegerv(pname, out);
}
static void get_b(GLenum pname, GLboolean *out, int n)
{
    for (int i = 0; i < n; i++) out[i] = 0xA5;
    glGetBooleanv(pname, out);
}

static const GLenum MODE_ENUM[3] = { GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE };
static const GLenum MATRIX_ENUM[3] = { GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX };
static const GLenum DEPTH_ENUM[3] = { GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH };
static const GLenum MAXDEPTH_ENUM[3] = { GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                         GL_MAX_TEXTURE_STACK_DEPTH };
static const char *const MODE_NAME[3] = { "GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE" };
static const char *const MAT_TAG[3] = { "mv", "proj", "tex" };

static void put_matrix(int which, const char *tag)
{
    GLfloat m[16];
    get_f(MATRIX_ENUM[which], m, 16);
    put_f(tag, m, 16);
}

/* The matrix the current GL_MATRIX_MODE selects, printed as "cur". */
static void put_current(void)
{
    GLint mode;
    get_i(GL_MATRIX_MODE, &mode, 1);
    for (int k = 0; k < 3; k++)
        if ((GLenum)mode == MODE_ENUM[k]) { put_matrix(k, "cur"); return; }
    put_i("cur-mode-unexpected", &mode, 1);
}

/* ------------------------------------------------------------------------------------------------------------
 * Random inputs
 * ---------------------------------------------------------------------------------------------------------- */
static const float SPECIAL_ENTRY[] = { 0.0f, -0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 0.5f, -0.5f, 3.0f };
static const float DENORMALS[] = { 1e-40f, -1e-40f, 1.4e-45f, -1.4e-45f, 5e-39f, 1.17549421e-38f /* < FLT_MIN */ };

static float wide_f(void)
{
    float v = ldexpf(range_f(1.0f, 2.0f), (int)below(61) - 30);
    return chance(50) ? -v : v;
}

static void random_matrix_f(GLfloat m[16])
{
    unsigned kind = below(9);
    for (int i = 0; i < 16; i++) {
        switch (kind) {
        case 0: m[i] = range_f(-4.0f, 4.0f); break;
        case 1: m[i] = PICK(SPECIAL_ENTRY); break;
        case 2: m[i] = range_f(-4.0f, 4.0f); break;              /* made affine below */
        case 3: m[i] = (i % 5 == 0) ? 1.0f : 0.0f; break;        /* exactly the identity */
        case 4: m[i] = (i % 5 == 0) ? 1.0f : (chance(50) ? -0.0f : 0.0f); break;
        case 5: m[i] = wide_f(); break;
        case 6: m[i] = range_f(-4.0f, 4.0f); break;              /* one denormal below */
        case 7: m[i] = PICK(SPECIAL_ENTRY); break;               /* affine below */
        default: m[i] = chance(40) ? PICK(SPECIAL_ENTRY) : range_f(-10.0f, 10.0f); break;
        }
    }
    if (kind == 2 || kind == 7) { m[3] = m[7] = m[11] = 0.0f; m[15] = 1.0f; }
    if (kind == 6) m[below(16)] = PICK(DENORMALS);
}

static void random_matrix_d(GLdouble m[16])
{
    GLfloat f[16];
    random_matrix_f(f);
    unsigned kind = below(4);
    for (int i = 0; i < 16; i++) {
        m[i] = f[i];
        if (kind == 0 && m[i] != 0.0) m[i] *= 1.0 + range_d(-1e-9, 1e-9);  /* not representable in float */
        if (kind == 1 && chance(20)) m[i] = chance(50) ? 1e-50 : -1e-50;   /* casts to +0 / -0 */
        if (kind == 2) m[i] = (double)(i + 1) * 0.1 - 0.8;                 /* decimal fractions */
    }
}

/* Angle and axis for a chain's rotation, a mix of the cases the rotation section covers in detail. */
static void random_rotation(float *a, float *x, float *y, float *z)
{
    unsigned k = below(20);
    *a = range_f(-360.0f, 360.0f);
    *x = range_f(-1.0f, 1.0f); *y = range_f(-1.0f, 1.0f); *z = range_f(-1.0f, 1.0f);
    if (k < 4) {                          /* axis-aligned, any magnitude and sign */
        float v = chance(50) ? PICK(SPECIAL_ENTRY) : wide_f();
        if (v == 0.0f) v = -3.0f;
        unsigned c = below(3);
        *x = c == 0 ? v : (chance(50) ? 0.0f : -0.0f);
        *y = c == 1 ? v : (chance(50) ? 0.0f : -0.0f);
        *z = c == 2 ? v : (chance(50) ? 0.0f : -0.0f);
    } else if (k < 7) {
        *a = (float)((int)below(25) - 12) * 90.0f;
    } else if (k == 7) {
        *a = chance(50) ? 1e-45f : -3e-39f;  /* radians round to (almost) zero: s = 0 and -0 entries */
    } else if (k == 8) {
        *a = chance(50) ? 0.0f : -0.0f;
    } else if (k == 9) {
        *x *= 1e-4f; *y *= 1e-4f; *z *= 1e-4f;
    }
}

static float translate_component(void)
{
    unsigned k = below(10);
    if (k < 6) return range_f(-10.0f, 10.0f);
    if (k < 9) return PICK(SPECIAL_ENTRY);
    return wide_f();
}

static void random_scale(float *x, float *y, float *z)
{
    static const float S[] = { 0.0f, -0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 0.5f, 1e-20f, 1e20f };
    unsigned k = below(10);
    if (k < 4) { *x = range_f(-3.0f, 3.0f); *y = range_f(-3.0f, 3.0f); *z = range_f(-3.0f, 3.0f); }
    else if (k < 7) { *x = PICK(S); *y = PICK(S); *z = PICK(S); }
    else { *x = *y = *z = chance(50) ? PICK(S) : range_f(-3.0f, 3.0f); }  /* uniform scale */
}

/* ------------------------------------------------------------------------------------------------------------
 * Section 1: glRotatef / glRotated
 * ---------------------------------------------------------------------------------------------------------- */
static const char *const ROT_CATEGORY[N_ROT_CATEGORIES] = {
    "general unit-cube axis", "general non-unit axis", "normalized axis", "axis-aligned",
    "axis-aligned, multiples of 15 degrees", "negative and tiny angles", "tiny axis around |axis| = 1e-4",
    "zero axis", "zero angle", "huge angle", "denormal components", "glRotated",
    "loaded general base", "loaded affine base", "translated and scaled base",
    "one dominant component, others tiny", "components that are -0", "radians underflowing to 0",
};

static void rotate_case(int idx)
{
    int cat = idx % N_ROT_CATEGORIES;
    int sub = idx / N_ROT_CATEGORIES;
    float a = range_f(-360.0f, 360.0f);
    float x = range_f(-1.0f, 1.0f), y = range_f(-1.0f, 1.0f), z = range_f(-1.0f, 1.0f);
    int use_double = 0;
    double da = 0, dx = 0, dy = 0, dz = 0;
    enum { BASE_IDENTITY, BASE_LOADED, BASE_BUILT } base = chance(10) ? BASE_LOADED : BASE_IDENTITY;
    GLfloat bm[16];

    switch (cat) {
    case 0: break;
    case 1:
        a = range_f(-720.0f, 720.0f);
        x = range_f(-100.0f, 100.0f); y = range_f(-100.0f, 100.0f); z = range_f(-100.0f, 100.0f);
        break;
    case 2: {
        float mag = sqrtf(x * x + y * y + z * z);
        if (mag > 0.0f) { x /= mag; y /= mag; z /= mag; } else { x = 1.0f; }
        a = range_f(-180.0f, 180.0f);
        break;
    }
    case 3: case 4: {
        static const float MAG[] = { 1.0f, -1.0f, 5.0f, -5.0f, 0.25f, -1e-5f, 1e-30f, 1e30f, -7.0f };
        float v = chance(60) ? PICK(MAG) : wide_f();
        unsigned c = (unsigned)sub % 3;
        x = c == 0 ? v : (chance(50) ? 0.0f : -0.0f);
        y = c == 1 ? v : (chance(50) ? 0.0f : -0.0f);
        z = c == 2 ? v : (chance(50) ? 0.0f : -0.0f);
        if (cat == 4) a = (float)((int)below(145) - 72) * 15.0f;
        break;
    }
    case 5: {
        static const float TINY[] = { -1e-3f, -1e-7f, -1e-20f, -1.4e-45f, -FLT_MIN, 1e-7f, 1.4e-45f };
        a = chance(50) ? -range_f(0.0f, 720.0f) : PICK(TINY);
        break;
    }
    case 6: {
        /* |axis| computed by the implementation as sqrtf((x*x + y*y) + z*z); <= 1e-4 leaves the matrix
         * unchanged. Sweep 41 ulp steps around the threshold for three shapes, plus random magnitudes. */
        int shape = sub % 4;
        int step = (sub / 4) % 41 - 20;
        if (shape == 3) {
            float f = range_f(0.5f, 2.0f) * 1e-4f;
            float mag = sqrtf(x * x + y * y + z * z);
            x = x / mag * f; y = y / mag * f; z = z / mag * f;
        } else {
            float t = shape == 2 ? 1e-4f / sqrtf(3.0f) : 1e-4f / sqrtf(2.0f);
            for (int s = 0; s < abs(step); s++) t = nextafterf(t, step > 0 ? 1.0f : 0.0f);
            x = t;
            y = shape == 1 ? 0.0f : (chance(50) ? t : -t);
            z = shape == 0 ? 0.0f : t;
        }
        if (sub % 97 == 0) { x = 1e-5f; y = 0.0f; z = 1e-5f; }  /* the probe's example: identity */
        break;
    }
    case 7:
        x = chance(50) ? 0.0f : -0.0f; y = chance(50) ? 0.0f : -0.0f; z = chance(50) ? 0.0f : -0.0f;
        break;
    case 8:
        a = chance(50) ? 0.0f : -0.0f;
        break;
    case 9: {
        static const float HUGE_ANGLE[] = { 1e6f, -1e6f, 1e20f, -1e20f, 1e30f, 3.4e38f, -3.4e38f, 123456.789f,
                                            16777217.0f, 36000.0001f, 1e7f + 0.5f, 8.5e37f };
        a = PICK(HUGE_ANGLE);
        if (chance(30)) { y = 0.0f; z = 0.0f; x = chance(50) ? 1.0f : -2.0f; }
        break;
    }
    case 10: {
        float d = PICK(DENORMALS);
        switch (sub % 7) {
        case 0: x = d; y = 0.0f; z = 0.0f; break;       /* axis-aligned: only the sign matters */
        case 1: x = d; y = d; z = 1.0f; break;
        case 2: x = 1.0f; y = d; z = -d; break;
        case 3: x = d; y = d; z = d; break;              /* |axis| tiny: unchanged */
        case 4: x = d; y = 1.0f; z = 0.0f; break;
        case 5: a = PICK(DENORMALS); break;              /* denormal angle */
        default: x = range_f(-1.0f, 1.0f) * 1e-20f; y = 1e-20f; z = d; break;
        }
        break;
    }
    case 11: {
        use_double = 1;
        da = range_d(-720.0, 720.0);
        dx = range_d(-2.0, 2.0); dy = range_d(-2.0, 2.0); dz = range_d(-2.0, 2.0);
        switch (sub % 6) {
        case 0: break;
        case 1: dx = chance(50) ? 1e-50 : -1e-50; dy = 0.0; break;  /* casts to +-0: axis-aligned on z */
        case 2: dx = 1e300; dy = 0.0; dz = 0.0; break;              /* casts to +inf: axis-aligned, sign only */
        case 3: dx = 0.1; dy = 0.2; dz = 0.3; da = 33.3; break;     /* not representable in float */
        case 4: da = 1e-300; break;                                 /* casts to 0: no rotation */
        default: da = 1e20 + range_d(0.0, 1e6); break;
        }
        break;
    }
    case 12: base = BASE_LOADED; break;
    case 13: base = BASE_LOADED; break;
    case 14: base = BASE_BUILT; break;
    case 15: {
        float tiny = chance(50) ? 1e-30f : -1e-8f;
        x = 1.0f; y = tiny; z = chance(50) ? 0.0f : tiny;
        if (sub % 2) { x = tiny; y = -1.0f; }
        break;
    }
    case 16:
        if (chance(50)) x = -0.0f;
        if (chance(50)) y = -0.0f;
        if (chance(50)) z = -0.0f;
        break;
    default: /* 17 */
        a = ldexpf(range_f(1.0f, 2.0f), -(int)below(30) - 120) * (chance(50) ? 1.0f : -1.0f);
        if (chance(50)) { x = 0.0f; y = 0.0f; z = chance(50) ? 1.0f : -1.0f; }
        break;
    }

    printf("# rot %d (%s): ", idx, ROT_CATEGORY[cat]);
    if (use_double) printf("glRotated(%.17g, %.17g, %.17g, %.17g)", da, dx, dy, dz);
    else printf("glRotatef(%.9g, %.9g, %.9g, %.9g)", (double)a, (double)x, (double)y, (double)z);

    if (base == BASE_IDENTITY) {
        printf(" on identity\n");
        glLoadIdentity();
    } else if (base == BASE_LOADED) {
        random_matrix_f(bm);
        if (cat == 13) { bm[3] = bm[7] = bm[11] = 0.0f; bm[15] = 1.0f; }
        put_mat_args(" on glLoadMatrixf", bm);
        printf("\n");
        glLoadMatrixf(bm);
    } else {
        float tx = translate_component(), ty = translate_component(), tz = translate_component();
        float sx, sy, sz;
        random_scale(&sx, &sy, &sz);
        printf(" on glLoadIdentity; glTranslatef(%.9g, %.9g, %.9g); glScalef(%.9g, %.9g, %.9g)\n",
               (double)tx, (double)ty, (double)tz, (double)sx, (double)sy, (double)sz);
        glLoadIdentity();
        glTranslatef(tx, ty, tz);
        glScalef(sx, sy, sz);
    }
    if (base != BASE_IDENTITY) put_matrix(0, "base");

    if (use_double) glRotated(da, dx, dy, dz);
    else glRotatef(a, x, y, z);
    put_matrix(0, "mv");
    n_cases++;
}

static void rotate_section(void)
{
    printf("## section rotate: %d cases\n", N_ROTATE);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < N_ROTATE; i++) rotate_case(i);
    put_err("rotate-section");
}

/* ------------------------------------------------------------------------------------------------------------
 * Sections 2 and 3: chains
 * ---------------------------------------------------------------------------------------------------------- */
static GLint depth_of(int which)
{
    GLint d;
    get_i(DEPTH_ENUM[which], &d, 1);
    return d;
}

/* Every stack back to depth 1 and the identity, modelview selected, no error pending. */
static void reset_state(void)
{
    for (int k = 0; k < 8 && glGetError() != GL_NO_ERROR; k++) {}
    for (int s = 2; s >= 0; s--) {
        glMatrixMode(MODE_ENUM[s]);
        for (int k = 0; k < 40 && depth_of(s) > 1; k++) glPopMatrix();
        glLoadIdentity();
    }
    for (int k = 0; k < 8 && glGetError() != GL_NO_ERROR; k++) {}
}

static void frustum_args(double v[6])
{
    v[0] = -range_d(0.01, 5.0); v[1] = range_d(0.01, 5.0);
    v[2] = -range_d(0.01, 5.0); v[3] = range_d(0.01, 5.0);
    v[4] = range_d(0.01, 10.0); v[5] = v[4] + range_d(0.1, 1000.0);
    switch (below(16)) {
    case 0: v[4] = 0.0; break;                      /* near = 0 */
    case 1: v[4] = -1.0; break;                     /* near < 0 */
    case 2: v[5] = 0.0; break;                      /* far = 0 */
    case 3: v[5] = -2.0; break;                     /* far < 0 */
    case 4: v[5] = v[4]; break;                     /* near == far */
    case 5: v[1] = v[0]; break;                     /* left == right */
    case 6: v[3] = v[2]; break;                     /* bottom == top */
    case 7: v[4] = 1e-50; break;                    /* casts to 0 */
    case 8: v[0] = 1.0; v[1] = 1.0 + 1e-12; break;  /* equal once cast to float */
    case 9: { double t = v[0]; v[0] = v[1]; v[1] = t; } break;  /* left > right: valid */
    case 10: v[5] = v[4] * 0.5; break;              /* far < near: valid */
    default: break;
    }
}

static void ortho_args(double v[6])
{
    for (int i = 0; i < 6; i++) v[i] = range_d(-20.0, 20.0);
    switch (below(12)) {
    case 0: v[1] = v[0]; break;
    case 1: v[3] = v[2]; break;
    case 2: v[5] = v[4]; break;
    case 3: v[4] = 5.0; v[5] = 5.0 + 1e-13; break;  /* equal once cast to float */
    case 4: v[0] = -1.0; v[1] = 1.0; v[2] = -1.0; v[3] = 1.0; v[4] = -1.0; v[5] = 1.0; break;
    default: break;
    }
}

static int chain_op(int j, int allow_begin_end)
{
    GLfloat m[16], a, x, y, z;
    GLdouble md[16], v[9];
    unsigned op = below(allow_begin_end ? 29 : 26);
    printf("# op %d: ", j);
    switch (op) {
    case 0: case 1: {
        unsigned k = below(30);
        GLenum mode = k < 9 ? MODE_ENUM[0] : k < 18 ? MODE_ENUM[1] : k < 27 ? MODE_ENUM[2]
                    : k == 27 ? 0x1703u : k == 28 ? 0u : (GLenum)GL_TEXTURE_2D;  /* invalid: GL_INVALID_ENUM */
        printf("glMatrixMode(0x%x)\n", (unsigned)mode);
        glMatrixMode(mode);
        break;
    }
    case 2: printf("glLoadIdentity()\n"); glLoadIdentity(); break;
    case 3:
        random_matrix_f(m);
        put_mat_args("glLoadMatrixf", m); printf("\n");
        glLoadMatrixf(m);
        break;
    case 4: {
        GLint mode;
        get_i(GL_MATRIX_MODE, &mode, 1);
        int w = (GLenum)mode == GL_PROJECTION ? 1 : (GLenum)mode == GL_TEXTURE ? 2 : 0;
        get_f(MATRIX_ENUM[w], m, 16);
        printf("glLoadMatrixf(the current matrix)\n");
        glLoadMatrixf(m);
        break;
    }
    case 5:
        random_matrix_d(md);
        put_matd_args("glLoadMatrixd", md); printf("\n");
        glLoadMatrixd(md);
        break;
    case 6: case 7:
        random_matrix_f(m);
        put_mat_args("glMultMatrixf", m); printf("\n");
        glMultMatrixf(m);
        break;
    case 8: {
        static const GLfloat I[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        static const GLdouble ID[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        if (chance(50)) { printf("glMultMatrixf(identity)\n"); glMultMatrixf(I); }
        else { printf("glMultMatrixd(identity)\n"); glMultMatrixd(ID); }
        break;
    }
    case 9:
        random_matrix_d(md);
        put_matd_args("glMultMatrixd", md); printf("\n");
        glMultMatrixd(md);
        break;
    case 10: case 11: printf("glPushMatrix()\n"); glPushMatrix(); break;
    case 12: case 13: printf("glPopMatrix()\n"); glPopMatrix(); break;
    case 14:
        random_rotation(&a, &x, &y, &z);
        printf("glRotatef(%.9g, %.9g, %.9g, %.9g)\n", (double)a, (double)x, (double)y, (double)z);
        glRotatef(a, x, y, z);
        break;
    case 15:
        random_rotation(&a, &x, &y, &z);
        v[0] = a + range_d(-1e-6, 1e-6); v[1] = x; v[2] = y * (1.0 + 1e-10); v[3] = z;
        printf("glRotated(%.17g, %.17g, %.17g, %.17g)\n", v[0], v[1], v[2], v[3]);
        glRotated(v[0], v[1], v[2], v[3]);
        break;
    case 16:
        x = translate_component(); y = translate_component(); z = translate_component();
        printf("glTranslatef(%.9g, %.9g, %.9g)\n", (double)x, (double)y, (double)z);
        glTranslatef(x, y, z);
        break;
    case 17:
        v[0] = range_d(-10.0, 10.0); v[1] = range_d(-10.0, 10.0); v[2] = chance(20) ? -1e-50 : range_d(-10.0, 10.0);
        printf("glTranslated(%.17g, %.17g, %.17g)\n", v[0], v[1], v[2]);
        glTranslated(v[0], v[1], v[2]);
        break;
    case 18:
        random_scale(&x, &y, &z);
        printf("glScalef(%.9g, %.9g, %.9g)\n", (double)x, (double)y, (double)z);
        glScalef(x, y, z);
        break;
    case 19:
        random_scale(&x, &y, &z);
        v[0] = x * (1.0 + 1e-10); v[1] = y; v[2] = z;
        printf("glScaled(%.17g, %.17g, %.17g)\n", v[0], v[1], v[2]);
        glScaled(v[0], v[1], v[2]);
        break;
    case 20:
        if (chance(50)) {
            frustum_args(v);
            printf("glFrustum(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)\n", v[0], v[1], v[2], v[3], v[4], v[5]);
            glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
        } else {
            ortho_args(v);
            printf("glOrtho(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)\n", v[0], v[1], v[2], v[3], v[4], v[5]);
            glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
        }
        break;
    case 21: {
        v[0] = range_d(1.0, 179.0); v[1] = range_d(0.1, 4.0); v[2] = range_d(0.01, 10.0);
        v[3] = v[2] + range_d(0.1, 1000.0);
        switch (below(12)) {
        case 0: v[1] = 0.0; break;            /* aspect 0: GLU returns silently */
        case 1: v[3] = v[2]; break;           /* near == far: silent */
        case 2: v[0] = 0.0; break;            /* sine 0: silent */
        case 3: v[0] = 360.0; break;          /* sine tiny, not 0 */
        case 4: v[0] = -v[0]; break;
        case 5: v[1] = -v[1]; break;
        case 6: v[2] = 0.0; break;
        default: break;
        }
        printf("gluPerspective(%.17g, %.17g, %.17g, %.17g)\n", v[0], v[1], v[2], v[3]);
        gluPerspective(v[0], v[1], v[2], v[3]);
        break;
    }
    case 22: {
        for (int i = 0; i < 9; i++) v[i] = range_d(-10.0, 10.0);
        switch (below(10)) {
        case 0: v[3] = v[0]; v[4] = v[1]; v[5] = v[2]; break;                      /* eye == center */
        case 1: v[6] = v[3] - v[0]; v[7] = v[4] - v[1]; v[8] = v[5] - v[2]; break; /* up parallel */
        case 2: v[6] = v[7] = v[8] = 0.0; break;                                    /* up = 0 */
        case 3: v[0] = v[1] = 0.0; v[2] = 5.0; v[3] = v[4] = v[5] = 0.0;            /* the classic */
                v[6] = 0.0; v[7] = 1.0; v[8] = 0.0; break;
        default: break;
        }
        printf("gluLookAt(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g, %.17g, %.17g, %.17g)\n",
               v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        break;
    }
    case 23:
        for (int i = 0; i < 4; i++) v[i] = range_d(-20.0, 20.0);
        if (chance(15)) v[1] = v[0];
        else if (chance(15)) v[3] = v[2];
        printf("gluOrtho2D(%.17g, %.17g, %.17g, %.17g)\n", v[0], v[1], v[2], v[3]);
        gluOrtho2D(v[0], v[1], v[2], v[3]);
        break;
    case 24:
        if (chance(50)) {
            random_matrix_f(m);
            put_mat_args("glLoadTransposeMatrixf", m); printf("\n");
            glLoadTransposeMatrixf(m);
        } else {
            random_matrix_d(md);
            put_matd_args("glLoadTransposeMatrixd", md); printf("\n");
            glLoadTransposeMatrixd(md);
        }
        break;
    case 25:
        if (chance(50)) {
            random_matrix_f(m);
            put_mat_args("glMultTransposeMatrixf", m); printf("\n");
            glMultTransposeMatrixf(m);
        } else {
            random_matrix_d(md);
            put_matd_args("glMultTransposeMatrixd", md); printf("\n");
            glMultTransposeMatrixd(md);
        }
        break;
    /* Only in the begin/end family: state validation (Mesa re-classifies matrices there) and matrix calls
     * that are illegal between glBegin and glEnd (GL_INVALID_OPERATION, no effect). */
    case 26:
        printf("glBegin(GL_POINTS); glEnd()\n");
        glBegin(GL_POINTS);
        glEnd();
        break;
    case 27:
        printf("glBegin(GL_POINTS); glVertex3f(0.25, -0.5, 0); glEnd()\n");
        glBegin(GL_POINTS);
        glVertex3f(0.25f, -0.5f, 0.0f);
        glEnd();
        break;
    default: {
        unsigned k = below(5);
        static const char *const WHAT[5] = { "glRotatef(30, 1, 2, 3)", "glTranslatef(1, 2, 3)", "glPushMatrix()",
                                             "glLoadIdentity()", "glMatrixMode(GL_PROJECTION)" };
        printf("glBegin(GL_TRIANGLES); %s; glEnd()\n", WHAT[k]);
        glBegin(GL_TRIANGLES);
        switch (k) {
        case 0: glRotatef(30.0f, 1.0f, 2.0f, 3.0f); break;
        case 1: glTranslatef(1.0f, 2.0f, 3.0f); break;
        case 2: glPushMatrix(); break;
        case 3: glLoadIdentity(); break;
        default: glMatrixMode(GL_PROJECTION); break;
        }
        glEnd();
        break;
    }
    }
    return (int)op;
}

static const GLenum TRANSPOSE_ENUM[3] = { GL_TRANSPOSE_MODELVIEW_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX,
                                          GL_TRANSPOSE_TEXTURE_MATRIX };

static void put_full_state(void)
{
    GLint depth[3], mode, iv[16];
    GLdouble dv[16];
    GLfloat fv[16];
    for (int k = 0; k < 3; k++) put_matrix(k, MAT_TAG[k]);
    for (int k = 0; k < 3; k++) {
        char tag[24];
        get_f(TRANSPOSE_ENUM[k], fv, 16);
        snprintf(tag, sizeof tag, "%s-transpose", MAT_TAG[k]);
        put_f(tag, fv, 16);
    }
    for (int k = 0; k < 3; k++) depth[k] = depth_of(k);
    put_i("depth", depth, 3);
    get_i(GL_MATRIX_MODE, &mode, 1);
    put_i("mode", &mode, 1);
    for (int k = 0; k < 3; k++) {
        char tag[16];
        get_d(MATRIX_ENUM[k], dv, 16);
        snprintf(tag, sizeof tag, "%s-as-double", MAT_TAG[k]);
        put_d(tag, dv, 16);
        get_i(MATRIX_ENUM[k], iv, 16);
        snprintf(tag, sizeof tag, "%s-as-int", MAT_TAG[k]);
        put_i(tag, iv, 16);
    }
}

static void chain(int idx, int allow_begin_end)
{
    int len = 1 + (int)below(MAX_CHAIN);
    int errors_each_op = chance(50);
    int prefill = chance(25) ? (int)below(3) : -1;
    int prefill_count = 0;

    reset_state();
    if (prefill >= 0) {
        /* Start close to the top of one stack so overflow happens within the chain. */
        GLint maxd;
        get_i(MAXDEPTH_ENUM[prefill], &maxd, 1);
        prefill_count = (int)maxd - 1 - (int)below(4);
        if (prefill_count > 64) prefill_count = 64;
        glMatrixMode(MODE_ENUM[prefill]);
        for (int k = 0; k < prefill_count; k++) glPushMatrix();
    }
    printf("## %s %d: %d calls, %s", allow_begin_end ? "begin/end chain" : "chain", idx, len,
           errors_each_op ? "glGetError after each" : "glGetError at the end only");
    if (prefill >= 0) printf(", prefilled %s with %d glPushMatrix", MODE_NAME[prefill], prefill_count);
    printf("\n");
    for (int j = 0; j < len; j++) {
        chain_op(j, allow_begin_end);
        put_current();
        if (errors_each_op) put_err("err");
    }
    printf("# end of %s %d\n", allow_begin_end ? "begin/end chain" : "chain", idx);
    put_err("err");
    put_full_state();
    put_err("query-err");
    n_cases++;
}

/* ------------------------------------------------------------------------------------------------------------
 * Section 4: queries
 * ---------------------------------------------------------------------------------------------------------- */
static void put_query_all_types(const char *what, GLenum pname, int n)
{
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    char tag[48];
    printf("# query %s (0x%x) as int, float, double, boolean\n", what, (unsigned)pname);
    get_i(pname, iv, n); snprintf(tag, sizeof tag, "%s", what); put_i(tag, iv, n);
    get_f(pname, fv, n); put_f(tag, fv, n);
    get_d(pname, dv, n); put_d(tag, dv, n);
    get_b(pname, bv, n); put_b(tag, bv, n);
    put_err("err");
    n_cases++;
}

static void query_section(void)
{
    static const char *const MAXNAME[3] = { "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH",
                                            "GL_MAX_TEXTURE_STACK_DEPTH" };
    static const char *const DEPTHNAME[3] = { "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH",
                                              "GL_TEXTURE_STACK_DEPTH" };
    static const char *const MATNAME[3] = { "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX" };
    printf("## section queries\n");
    reset_state();
    for (int k = 0; k < 3; k++) put_query_all_types(MAXNAME[k], MAXDEPTH_ENUM[k], 1);

    /* Depths after pushes, GL_MATRIX_MODE in each mode. */
    for (int s = 0; s < 3; s++) {
        GLint maxd;
        get_i(MAXDEPTH_ENUM[s], &maxd, 1);
        glMatrixMode(MODE_ENUM[s]);
        put_query_all_types("GL_MATRIX_MODE", GL_MATRIX_MODE, 1);
        int pushes = 0;
        const int targets[5] = { 0, 1, 5, (int)maxd - 1, (int)maxd + 2 };
        for (int t = 0; t < 5; t++) {
            while (pushes < targets[t] && pushes < 80) { glPushMatrix(); pushes++; }
            printf("# after %d glPushMatrix on %s\n", pushes, MODE_NAME[s]);
            put_err("err");
            put_query_all_types(DEPTHNAME[s], DEPTH_ENUM[s], 1);
        }
        for (int p = 0; p < pushes + 2; p++) glPopMatrix();
        printf("# after popping back below the bottom of %s\n", MODE_NAME[s]);
        put_err("err");
        put_query_all_types(DEPTHNAME[s], DEPTH_ENUM[s], 1);
    }

    /* Matrices read back as every type: the integer and boolean conversions of matrix elements. */
    static const GLfloat VALUES[] = { 0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 0.25f, 1e-10f, 0.999999f, -0.999999f,
                                      0.49f, 0.51f, 1.5f, -1.5f, 2.0f, -2.5f, 1e10f, -1e10f, 100.0f, 1e-45f,
                                      3.0e9f, 0.75f, 4.6566e-10f, 2.3283064e-10f };
    const int nv = (int)(sizeof VALUES / sizeof VALUES[0]);
    for (int q = 0; q < 12; q++) {
        int s = q % 3;
        GLfloat m[16];
        for (int i = 0; i < 16; i++) m[i] = VALUES[(q * 16 + i * 7) % nv];
        glMatrixMode(MODE_ENUM[s]);
        glLoadMatrixf(m);
        printf("# %s loaded with ", MATNAME[s]);
        put_mat_args("glLoadMatrixf", m);
        printf("\n");
        put_query_all_types(MATNAME[s], MATRIX_ENUM[s], 16);
    }
    reset_state();
}

/* ------------------------------------------------------------------------------------------------------------
 * Section 5: non-finite arguments
 * ---------------------------------------------------------------------------------------------------------- */
enum { N_NONFINITE = 400 };

static void put_f_nan_canonical(const char *tag, const GLfloat *v, int n)
{
    GLfloat c[16];
    for (int i = 0; i < n; i++) c[i] = isnan(v[i]) ? f_from_bits(0x7FC00000u) : v[i];
    put_f(tag, c, n);
}

static void nonfinite_case(int idx)
{
    const float inf = INFINITY, nan = NAN;
    const float bad = chance(50) ? (chance(50) ? inf : -inf) : nan;
    GLfloat m[16], out[16];
    double v[9];
    int base_loaded = chance(50);
    unsigned op = (unsigned)idx % 12;

    reset_state();
    printf("# nonfinite %d: ", idx);
    if (base_loaded) {
        random_matrix_f(m);
        put_mat_args("on glLoadMatrixf", m);
        glLoadMatrixf(m);
    } else {
        printf("on identity");
    }
    printf(", then ");
    switch (op) {
    case 0: printf("glRotatef(%g, 0.3, 0.4, 0.5)\n", (double)bad); glRotatef(bad, 0.3f, 0.4f, 0.5f); break;
    case 1: printf("glRotatef(30, %g, 0, 0)\n", (double)bad); glRotatef(30.0f, bad, 0.0f, 0.0f); break;
    case 2: printf("glRotatef(30, %g, 1, 0)\n", (double)bad); glRotatef(30.0f, bad, 1.0f, 0.0f); break;
    case 3: printf("glRotated(1e300, 0, 0, 1)\n"); glRotated(1e300, 0.0, 0.0, 1.0); break;
    case 4: printf("glTranslatef(1, %g, 2)\n", (double)bad); glTranslatef(1.0f, bad, 2.0f); break;
    case 5: printf("glScalef(%g, 1, 0)\n", (double)bad); glScalef(bad, 1.0f, 0.0f); break;
    case 6:
        random_matrix_f(m);
        m[below(16)] = bad;
        put_mat_args("glLoadMatrixf", m); printf("\n");
        glLoadMatrixf(m);
        break;
    case 7:
        random_matrix_f(m);
        m[below(16)] = bad;
        put_mat_args("glMultMatrixf", m); printf("\n");
        glMultMatrixf(m);
        break;
    case 8:
        printf("glFrustum(-1, 1, -1, 1, 1, %g)\n", (double)bad);
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, (double)bad);
        break;
    case 9:
        printf("glOrtho(%g, 1, -1, 1, -1, 1)\n", (double)bad);
        glOrtho((double)bad, 1.0, -1.0, 1.0, -1.0, 1.0);
        break;
    case 10:
        printf("gluPerspective(60, 1, 1, %g)\n", (double)bad);
        gluPerspective(60.0, 1.0, 1.0, (double)bad);
        break;
    default:
        for (int i = 0; i < 9; i++) v[i] = range_d(-5.0, 5.0);
        v[below(9)] = (double)bad;
        printf("gluLookAt(%g, %g, %g, %g, %g, %g, %g, %g, %g)\n", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        break;
    }
    get_f(GL_MODELVIEW_MATRIX, out, 16);
    put_f_nan_canonical("mv-nan-canonical", out, 16);
    put_err("err");
    n_cases++;
}

/* ------------------------------------------------------------------------------------------------------------
 * Section 6: two contexts
 * ---------------------------------------------------------------------------------------------------------- */
static void contexts_section(OSMesaContext first, GLubyte *first_buffer)
{
    static GLubyte second_buffer[8 * 8 * 4];
    printf("## section contexts\n");
    reset_state();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);

    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!second || !OSMesaMakeCurrent(second, second_buffer, GL_UNSIGNED_BYTE, 8, 8)) {
        printf("second-context:raw failed\n");
        return;
    }
    printf("# a second context: fresh state of its own\n");
    put_full_state();
    put_err("query-err");
    n_cases++;
    glMatrixMode(GL_MODELVIEW);
    glScalef(2.0f, 3.0f, 4.0f);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef(0.5f, 0.0f, 0.0f);

    OSMesaMakeCurrent(first, first_buffer, GL_UNSIGNED_BYTE, 16, 16);
    printf("# back to the first context: its matrices, depths and mode are as it left them\n");
    put_full_state();
    put_err("query-err");
    n_cases++;

    OSMesaMakeCurrent(second, second_buffer, GL_UNSIGNED_BYTE, 8, 8);
    printf("# the second context again\n");
    put_full_state();
    put_err("query-err");
    n_cases++;

    OSMesaMakeCurrent(first, first_buffer, GL_UNSIGNED_BYTE, 16, 16);
    OSMesaDestroyContext(second);
    printf("# the first context after the second was destroyed\n");
    put_full_state();
    put_err("query-err");
    n_cases++;
    reset_state();
}

/* ------------------------------------------------------------------------------------------------------------ */
int main(void)
{
    static GLubyte buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) { fprintf(stderr, "OSMesaCreateContextExt failed\n"); return 1; }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    printf("## initial state\n# fresh context\n");
    put_full_state();
    put_err("query-err");
    n_cases++;

    rotate_section();
    printf("## section chains: %d chains\n", N_CHAINS);
    for (int i = 0; i < N_CHAINS; i++) chain(i, 0);
    printf("## section begin/end chains: %d chains\n", N_VALIDATE_CHAINS);
    for (int i = 0; i < N_VALIDATE_CHAINS; i++) chain(i, 1);
    unsigned long long before_queries = n_cases;
    query_section();
    unsigned long long n_queries = n_cases - before_queries;
    printf("## section non-finite arguments: %d cases\n", N_NONFINITE);
    for (int i = 0; i < N_NONFINITE; i++) nonfinite_case(i);
    contexts_section(ctx, buffer);
    printf("summary %d rotate cases + %d chains + %d begin/end chains + %llu query cases + %d non-finite cases"
           " + 4 two-context cases\n", N_ROTATE, N_CHAINS, N_VALIDATE_CHAINS, n_queries, N_NONFINITE);

    OSMesaDestroyContext(ctx);
    printf("cases %llu\n", n_cases);
    return 0;
}
