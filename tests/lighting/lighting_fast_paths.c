/* lighting_fast_paths: the common-case lighting (vertex/lighting_shade_fast.c) against the general
 * lighting_shade_vertex, and lp_pow_4 (util/gallivm_math4.h) against lp_pow, bit for bit.
 *
 * Part 1: lp_pow_4 lane by lane against lp_pow on random bit patterns, special values, and the
 *         arguments lighting gives it (x in [0, 1.5], exponents in [-128, 128], integers and 0).
 * Part 2: random lighting states set through the GL API of a mygl context (1-8 lights, directional and
 *         positional, random colours outside [0, 1] too, material, shininess 0 or not, separate
 *         specular, GL_NORMALIZE / GL_RESCALE_NORMAL, modelviews with and without scales), then
 *         groups of 1-4 random vertices and normals: colour varyings, eye z and return value of both
 *         functions must match, and the fast one must write nothing else.  States the fast path must
 *         refuse (two-sided, local viewer, spot, attenuation, colour material) must leave
 *         derived.fast.on false.  Same bits or both NaN (see tests/simd for why a
 *         NaN's payload is not compared). */
#include "context/context.h"
#include "rasterize/span_kernels.h"
#include "util/gallivm_math.h"
#include "util/gallivm_math4.h"
#include "vertex/vertex_stage.h"

#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

/* splitmix64, the upper half */
static uint64_t seed = 0x2468ace13579bdfull;
static uint32_t rnd(void)
{
    uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return (uint32_t)((z ^ (z >> 31)) >> 32);
}
static float frand(float lo, float hi) { return lo + (hi - lo) * (float)(rnd() >> 8) * (1.0f / 16777216.0f); }
static float fbits(uint32_t b) { float f; memcpy(&f, &b, 4); return f; }

static bool same(float a, float b)
{
    return memcmp(&a, &b, sizeof(float)) == 0 || (isnan(a) && isnan(b));
}

static int failures;
static long checked;

static float special(void)
{
    static const float s[] = { 0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, 1e-40f, -1e-40f, 1e30f, 1e38f,
                               INFINITY, -INFINITY, NAN, 128.0f, -128.0f, 127.9999f, -126.99999f,
                               -127.0f, 0.99999994f, 1.0000001f, 3.4028235e38f, 1.1754944e-38f };
    return s[rnd() % (sizeof(s) / sizeof(s[0]))];
}

static float pow_input(int which)
{
    switch (rnd() % 6) {
    case 0: return special();
    case 1: return fbits(rnd());
    case 2: return which ? (float)((int)(rnd() % 257) - 128) : frand(0.0f, 1.0f);
    case 3: return which ? frand(-128.0f, 128.0f) : frand(0.0f, 1.5f);
    case 4: return which ? frand(0.0f, 4.0f) : fbits(rnd() & 0x3fffffffu);
    default: return which ? frand(-200.0f, 200.0f) : frand(-1.0f, 100.0f);
    }
}

static void test_pow(void)
{
    for (int iter = 0; iter < 2000000; iter++) {
        float x[4], y[4], r[4];
        for (int i = 0; i < 4; i++) {
            x[i] = pow_input(0);
            y[i] = pow_input(1);
        }
        _mm_storeu_ps(r, lp_pow_4(_mm_loadu_ps(x), _mm_loadu_ps(y)));
        for (int i = 0; i < 4; i++) {
            const float e = lp_pow(x[i], y[i]);
            checked++;
            if (!same(e, r[i]) && failures++ < 20)
                fprintf(stderr, "MISMATCH lp_pow(%a, %a) = %a, lp_pow_4 %a\n", x[i], y[i], e, r[i]);
        }
    }
    /* every float in [0, 1] (the lighting range of max(ndh, 0)) with a few exponents */
    static const float ex[] = { 40.0f, 1.0f, 0.5f, 128.0f, -3.0f };
    for (uint32_t b = 0; b <= 0x3f800000u; b += 61) {
        const float x = fbits(b);
        for (unsigned k = 0; k < sizeof(ex) / sizeof(ex[0]); k++) {
            float r[4];
            _mm_storeu_ps(r, lp_pow_4(_mm_set1_ps(x), _mm_set1_ps(ex[k])));
            const float e = lp_pow(x, ex[k]);
            checked++;
            if (!same(e, r[0]) && failures++ < 20)
                fprintf(stderr, "MISMATCH lp_pow(%a, %a) = %a, lp_pow_4 %a\n", x, ex[k], e, r[0]);
        }
    }
}

static void rand4(GLfloat *v, float lo, float hi)
{
    for (int i = 0; i < 4; i++)
        v[i] = frand(lo, hi);
}

/* A random state; *expect_fast says whether the common-case path must take it. */
static void random_state(bool *expect_fast)
{
    GLfloat v[4];
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const int lights = 1 + (int)(rnd() % 8);
    for (int i = 0; i < 8; i++) {
        const GLenum l = GL_LIGHT0 + (GLenum)i;
        if (i >= lights) {
            glDisable(l);
            continue;
        }
        glEnable(l);
        static const GLenum colours[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR };
        for (int c = 0; c < 3; c++) {
            rand4(v, -0.5f, 1.5f);
            glLightfv(l, colours[c], v);
        }
        rand4(v, -5.0f, 5.0f);
        if (rnd() % 2)
            v[3] = 0.0f;
        else if (rnd() % 2)
            v[3] = 1.0f;
        glLightfv(l, GL_POSITION, v);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
    }
    rand4(v, -0.2f, 1.2f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    static const GLenum mats[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION };
    for (int c = 0; c < 4; c++) {
        rand4(v, -0.2f, c == 3 ? 0.5f : 1.2f);
        glMaterialfv(GL_FRONT_AND_BACK, mats[c], v);
    }
    const float shin[] = { 0.0f, 128.0f, 0.5f, 40.0f, 1.0f };
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, rnd() % 3 ? frand(0.0f, 128.0f) : shin[rnd() % 5]);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, rnd() % 2 ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_COLOR_MATERIAL);
    if (rnd() % 2) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
    if (rnd() % 2) glEnable(GL_RESCALE_NORMAL); else glDisable(GL_RESCALE_NORMAL);

    /* the draw's modelview: rotation and translation, sometimes scales */
    glLoadIdentity();
    glTranslatef(frand(-3, 3), frand(-3, 3), frand(-8, 0));
    glRotatef(frand(-180, 180), frand(-1, 1), frand(-1, 1), frand(-1, 1));
    switch (rnd() % 3) {
    case 0: glScalef(frand(0.2f, 3.0f), frand(0.2f, 3.0f), frand(0.2f, 3.0f)); break;
    case 1: { const float s = frand(0.2f, 3.0f); glScalef(s, s, s); break; }
    default: break;
    }

    *expect_fast = true;
    switch (rnd() % 10) {
    case 0: glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); *expect_fast = false; break;
    case 1: glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE); *expect_fast = false; break;
    case 2: glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f); *expect_fast = false; break;
    case 3: glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f); *expect_fast = false; break;
    case 4: glEnable(GL_COLOR_MATERIAL); *expect_fast = false; break;
    default: break;
    }
}

static float vertex_input(float lo, float hi)
{
    return rnd() % 64 == 0 ? special() : frand(lo, hi);
}

static void test_lighting(struct gl_context *ctx)
{
    int fast_states = 0;
    for (int state = 0; state < 3000; state++) {
        bool expect_fast;
        random_state(&expect_fast);
        glEnable(GL_LIGHTING);
        vertex_stage_prepare(ctx);
        if (ctx->lighting.derived.fast.on != expect_fast) {
            if (failures++ < 20)
                fprintf(stderr, "state %d: fast path %s, expected %s\n", state,
                        ctx->lighting.derived.fast.on ? "on" : "off", expect_fast ? "on" : "off");
            continue;
        }
        if (!expect_fast)
            continue;
        fast_states++;
        for (int iter = 0; iter < 50; iter++) {
            const int n = 1 + (int)(rnd() % 4);
            struct vertex a[4], b[4];
            memset(a, 0, sizeof(a));
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 3; k++) {
                    a[i].obj[k] = vertex_input(-2.0f, 2.0f);
                    a[i].normal[k] = vertex_input(-1.5f, 1.5f);
                }
                a[i].obj[3] = rnd() % 4 ? 1.0f : vertex_input(-2.0f, 2.0f);
                a[i].texcoord[0][0] = special();   /* read with the normal, not used */
            }
            memcpy(b, a, sizeof(a));
            float za[4] = { 0 }, zb[4] = { 0 };
            bool ra = false;
            for (int i = 0; i < n; i++)
                ra = lighting_shade_vertex(ctx, &a[i], &za[i]);
            const bool rb = lighting_shade_vertices_fast(ctx, b, n, zb);
            for (int i = 0; i < 4; i++) {
                bool ok = ra == rb && (!ra || i >= n || same(za[i], zb[i]));
                for (int k = 0; k < VARY_COUNT; k++)
                    ok = ok && same(a[i].vary[k], b[i].vary[k]);   /* nothing else written, nor past n */
                checked++;
                if (!ok && failures++ < 20) {
                    fprintf(stderr, "MISMATCH state %d vertex %d of %d: eye z %a / %a, return %d / %d\n", state, i,
                            n, za[i], zb[i], ra, rb);
                    for (int k = 0; k < 8; k++)
                        fprintf(stderr, "  vary[%d] %a / %a\n", k, a[i].vary[k], b[i].vary[k]);
                }
            }
        }
    }
    if (fast_states < 1000) {
        fprintf(stderr, "only %d states took the fast path\n", fast_states);
        failures++;
    }
}

int main(void)
{
    test_pow();

    OSMesaContext om = OSMesaCreateContext(OSMESA_RGBA, NULL);
    static unsigned char buf[16 * 16 * 4];
    if (!om || !OSMesaMakeCurrent(om, buf, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    span_simd_level = SPAN_SSE2;   /* MYGL_SIMD=0 in the environment would keep the fast path off */
    test_lighting(context_current());
    OSMesaDestroyContext(om);

    printf("%ld comparisons, %d failures\n", checked, failures);
    return failures ? 1 : 0;
}
