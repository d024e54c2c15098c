/* simd_kernels: every SIMD span kernel (SSE2, AVX2 where the CPU has it, and the direct kernel's AVX-512
 * version where it has that; the direct kernels also against the separate kernels in sequence) must give
 * the scalar reference's bits, on random inputs mixed with special values (0, -0, 1, values just around 1 and
 * 0.5/255 steps, huge, inf, NaN), every span length 0..SPAN_MAX and every depth function and format. */
#include "rasterize/span_kernels.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define N 256
#define PAD 4

static uint32_t seed = 0x12345678u;
static uint32_t rnd(void)
{
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed;
}

static float rndf(void)
{
    static const float special[] = { 0.0f, -0.0f, 1.0f, 0.99999994f, 1.0000001f, 0.5f / 255.0f,
                                     1.5f / 255.0f, 254.5f / 255.0f, -1.0f, 1e30f, -1e30f, INFINITY,
                                     -INFINITY, NAN, 1e-40f, 0.5f };
    const uint32_t r = rnd();
    switch (r % 8) {
    case 0: return special[(r >> 8) % (sizeof(special) / sizeof(special[0]))];
    case 1: { float f; uint32_t b = rnd(); memcpy(&f, &b, 4); return f; }
    case 2: return (float)(rnd() % 256) / 255.0f;
    default: return (float)(rnd() & 0xffffff) / 16777216.0f * 1.5f - 0.25f;
    }
}

/* Same bits, or both NaN: when both factors of a product are NaN, which payload survives depends on
 * the operand order the compiler picks for the scalar `a * b` (x86 keeps the first operand's), and C
 * leaves it unspecified.  No later stage looks at a NaN's payload (conversions and clamps treat every
 * NaN alike), so only the NaN-ness has to match. */
static bool same_floats(const float *a, const float *b, int n)
{
    for (int i = 0; i < n; i++)
        if (memcmp(&a[i], &b[i], sizeof(float)) != 0 && !(isnan(a[i]) && isnan(b[i])))
            return false;
    return true;
}

static int failures;
static void check(bool ok, const char *set, const char *what, int n, int iter)
{
    if (!ok && failures++ < 20)
        fprintf(stderr, "MISMATCH %s %s n=%d iter=%d\n", set, what, n, iter);
}

/* One set of SIMD kernels under test. */
struct kernels {
    const char *name;
    void (*eval_z)(float, float, float, float, int, int, bool, float, float *);
    void (*eval_rw)(float, float, float, float, int, int, float *);
    void (*eval_attr)(float, float, float, float, int, int, const float *, float *);
    void (*fill)(float, int, float *);
    int (*depth_test)(unsigned, bool, bool, const float *, uint32_t *, uint8_t *, int);
    void (*to_rgba8)(const float *, const float *, const float *, const float *, int, uint8_t *);
    void (*store_rgba8)(const uint8_t *, const uint8_t *, int, uint8_t *);
    void (*direct_rgba8)(const struct span_direct *, const struct span_run *, int, uint32_t *, uint8_t *, int);
};

static long compare(const struct kernels *k)
{
    static float z1[N + PAD], z2[N + PAD], rw[N + PAD], a1[N + PAD], a2[N + PAD], c[4][N + PAD];
    static uint32_t zr1[N], zr2[N];
    static uint8_t l1[N], l2[N], o1[4 * N + 16], o2[4 * N + 16], d1[4 * N], d2[4 * N];
    long checks = 0;
    for (int iter = 0; iter < 4000; iter++) {
        const int n = iter % (N + 1);
        const float a0 = rndf(), dadx = (rnd() & 1) ? rndf() : rndf() * 1e-3f, dady = rndf();
        const float fy = (float)(rnd() % 2048);
        const int x0 = (int)(rnd() % 2048);
        const bool offset = rnd() & 1;
        const float off = rndf() * 0.01f;

        span_eval_z_scalar(a0, dadx, dady, fy, x0, n, offset, off, z1);
        k->eval_z(a0, dadx, dady, fy, x0, n, offset, off, z2);
        check(memcmp(z1, z2, sizeof(float) * n) == 0, k->name, "eval_z", n, iter);
        span_eval_rw_scalar(a0, dadx, dady, fy, x0, n, a1);
        k->eval_rw(a0, dadx, dady, fy, x0, n, a2);
        check(memcmp(a1, a2, sizeof(float) * n) == 0, k->name, "eval_rw", n, iter);
        for (int i = 0; i < N + PAD; i++)
            rw[i] = rndf();
        span_eval_attr_scalar(a0, dadx, dady, fy, x0, n, rw, a1);
        k->eval_attr(a0, dadx, dady, fy, x0, n, rw, a2);
        check(same_floats(a1, a2, n), k->name, "eval_attr", n, iter);
        const float fillv = rndf();
        span_fill_scalar(fillv, n, a1);
        k->fill(fillv, n, a2);
        check(memcmp(a1, a2, sizeof(float) * n) == 0, k->name, "fill", n, iter);

        /* depth: z in [0, 1] as the span producers give it */
        for (int i = 0; i < N; i++) {
            float v = rndf();
            z1[i] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
            if (rnd() % 4 == 0)
                z1[i] = (float)(rnd() % 65536) / 65535.0f;
        }
        const bool z16 = rnd() & 1, zwrite = rnd() & 1;
        const unsigned func = rnd() % 8;
        for (int i = 0; i < N; i++) {
            zr1[i] = zr2[i] = z16 ? rnd() & 0xffff : rnd() & 0xffffff;
            if (rnd() % 4 == 0)
                zr1[i] = zr2[i] = z16 ? (uint32_t)lrintf(z1[i] * 65535.0f) : (uint32_t)lrintf(z1[i] * 16777215.0f);
            l1[i] = l2[i] = (rnd() % 5) != 0;
        }
        const int k1 = span_depth_test_scalar(func, z16, zwrite, z1, zr1, l1, n);
        const int k2 = k->depth_test(func, z16, zwrite, z1, zr2, l2, n);
        check(k1 == k2 && memcmp(zr1, zr2, sizeof(zr1)) == 0 && memcmp(l1, l2, sizeof(l1)) == 0, k->name, "depth",
              n, iter);

        for (int ch = 0; ch < 4; ch++)
            for (int i = 0; i < N + PAD; i++)
                c[ch][i] = (rnd() & 3) ? (float)(rnd() % 100000) / 99000.0f - 0.005f : rndf();
        memset(o1, 0xaa, sizeof(o1));
        memset(o2, 0xaa, sizeof(o2));
        span_to_rgba8_scalar(c[0], c[1], c[2], c[3], n, o1);
        k->to_rgba8(c[0], c[1], c[2], c[3], n, o2);
        check(memcmp(o1, o2, 4 * (size_t)n) == 0, k->name, "to_rgba8", n, iter);
        for (int i = 0; i < 4 * N; i++)
            d1[i] = d2[i] = (uint8_t)rnd();
        for (int i = 0; i < N; i++)
            l1[i] = (rnd() % 3) != 0 || (iter & 1);
        span_store_rgba8_scalar(o1, l1, n, d1);
        k->store_rgba8(o1, l1, n, d2);
        check(memcmp(d1, d2, sizeof(d1)) == 0, k->name, "store_rgba8", n, iter);
        check(span_any_live(l1, n) == (memchr(l1, 1, (size_t)n) != NULL), k->name, "any_live", n, iter);
        checks += 8;
    }
    return checks;
}

static struct span_plane rnd_plane(void)
{
    const struct span_plane p = { rndf(), (rnd() & 1) ? rndf() : rndf() * 1e-3f, rndf() };
    return p;
}

/* The direct kernel (span_direct_rgba8) composed from the separate scalar kernels, as the general path
 * runs them: z, depth test, 1/w, varyings, unorm8, masked store. */
static void direct_run_by_parts(const struct span_direct *d, float fy, int x0, int n, uint32_t *zrow, uint8_t *crow)
{
    static float z[N + PAD], rw[N + PAD], c[4][N + PAD];
    static uint8_t live[N], px[4 * N + 16];
    memset(live, 1, sizeof(live));
    if (d->depth) {
        span_eval_z_scalar(d->z.a0, d->z.dadx, d->z.dady, fy, x0, n, d->offset, d->off, z);
        span_depth_test_scalar(d->func, d->z16, d->zwrite, z, zrow, live, n);
    }
    span_eval_rw_scalar(d->w.a0, d->w.dadx, d->w.dady, fy, x0, n, rw);
    for (int ch = 0; ch < 4; ch++) {
        if (d->constant[ch])
            span_fill_scalar(d->value[ch], n, c[ch]);
        else
            span_eval_attr_scalar(d->c[ch].a0, d->c[ch].dadx, d->c[ch].dady, fy, x0, n, rw, c[ch]);
    }
    span_to_rgba8_scalar(c[0], c[1], c[2], c[3], n, px);
    span_store_rgba8_scalar(px, live, n, crow);
}

static void direct_by_parts(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                            uint8_t *color, int stride)
{
    for (int r = 0; r < nruns; r++) {
        const size_t base = (size_t)runs[r].y * (size_t)stride + (size_t)runs[r].x0;
        direct_run_by_parts(d, (float)runs[r].y, runs[r].x0, runs[r].n, depth + base, color + 4 * base);
    }
}

/* The direct kernels against direct_by_parts: runs of every length 0..N on the rows of a small buffer,
 * every depth function and format; every depth value and pixel outside the runs must stay untouched. */
static long compare_direct(const struct kernels *k)
{
    enum { W = N + 8, H = 4, RUNS = 3 };   /* runs at x0 < 8 of rows y < H of a W x H buffer */
    static uint32_t zr1[W * H], zr2[W * H], zr3[W * H];
    static uint8_t cr1[4 * W * H], cr2[4 * W * H], cr3[4 * W * H];
    long checks = 0;
    for (int iter = 0; iter < 4000; iter++) {
        struct span_run runs[RUNS];
        const int nruns = 1 + (int)(rnd() % RUNS);
        for (int r = 0; r < nruns; r++) {
            runs[r].y = r;   /* distinct rows, as a triangle's runs are */
            runs[r].x0 = (int)(rnd() % 8);
            runs[r].n = r == 0 ? iter % (N + 1) : (int)(rnd() % (N + 1));
        }
        struct span_direct d;
        d.z = rnd_plane();
        if (rnd() & 1) {   /* mostly z in range, as geometry gives it */
            d.z.a0 = (float)(rnd() % 1000) / 1000.0f;
            d.z.dadx = ((float)(rnd() % 2001) - 1000.0f) * 1e-6f;
            d.z.dady = ((float)(rnd() % 2001) - 1000.0f) * 1e-6f;
        }
        d.w = rnd_plane();
        if (rnd() % 4 == 0) {   /* a w plane through 0 inside the runs (1/w infinite there), or zero */
            d.w.dadx = (rnd() & 1) ? 0.0f : 0.25f;
            d.w.dady = (rnd() & 1) ? -0.0f : 0.5f;
            d.w.a0 = -(d.w.dadx * (float)(rnd() % 16) + d.w.dady * (float)(rnd() % H));
        }
        const unsigned kind = rnd() % 3;   /* all interpolated, all constant, or a mix */
        for (int ch = 0; ch < 4; ch++) {
            d.constant[ch] = kind == 1 || (kind == 2 && (rnd() & 1));
            d.value[ch] = rndf();
            d.c[ch] = rnd_plane();
            if (rnd() & 1) {   /* colours in range for most pixels */
                d.c[ch].a0 = (float)(rnd() % 1000) / 1000.0f;
                d.c[ch].dadx = ((float)(rnd() % 2001) - 1000.0f) * 1e-5f;
                d.c[ch].dady = ((float)(rnd() % 2001) - 1000.0f) * 1e-5f;
            }
            /* the planes the 16-lane kernel takes short cuts for (span_direct_channel_modes): w's own
             * plane (every vertex 1.0), a zero plane of either signs (every vertex 0), and near misses */
            switch (rnd() % 6) {
            case 0: d.c[ch] = d.w; break;
            case 1: {
                const struct span_plane z = { (rnd() & 1) ? 0.0f : -0.0f, (rnd() & 1) ? 0.0f : -0.0f,
                                              (rnd() & 1) ? 0.0f : -0.0f };
                d.c[ch] = z;
                break;
            }
            case 2: {   /* w's plane but for the last bit of dady */
                uint32_t b;
                d.c[ch] = d.w;
                memcpy(&b, &d.c[ch].dady, 4);
                b ^= 1u;
                memcpy(&d.c[ch].dady, &b, 4);
                break;
            }
            case 3: d.c[ch].a0 = 0.0f; d.c[ch].dadx = 0.0f; d.c[ch].dady = (rnd() & 1) ? 1e-30f : NAN; break;
            default: break;
            }
        }
        d.offset = rnd() & 1;
        d.off = rndf() * 0.01f;
        d.depth = (rnd() % 4) != 0;
        d.z16 = rnd() & 1;
        d.zwrite = rnd() & 1;
        d.func = rnd() % 8;
        for (int i = 0; i < W * H; i++)
            zr1[i] = zr2[i] = zr3[i] = d.z16 ? rnd() & 0xffff : rnd() & 0xffffff;
        for (int i = 0; i < 4 * W * H; i++)
            cr1[i] = cr2[i] = cr3[i] = (uint8_t)rnd();
        direct_by_parts(&d, runs, nruns, zr1, cr1, W);
        span_direct_rgba8_scalar(&d, runs, nruns, zr2, cr2, W);
        k->direct_rgba8(&d, runs, nruns, zr3, cr3, W);
        check(memcmp(zr1, zr2, sizeof(zr1)) == 0 && memcmp(cr1, cr2, sizeof(cr1)) == 0, "scalar", "direct_rgba8",
              runs[0].n, iter);
        check(memcmp(zr1, zr3, sizeof(zr1)) == 0 && memcmp(cr1, cr3, sizeof(cr1)) == 0, k->name, "direct_rgba8",
              runs[0].n, iter);
        checks += 2;
    }
    return checks;
}

/* The facts span_direct_channel_modes rests on, with the scalar reference's unorm8 (span_to_rgba8): for
 * every float pw (here every 4093rd bit pattern and the special values; all 2^32 were checked once),
 * unorm8(pw * (1/pw)) is 255, and unorm8(+-0 * (1/pw)) is 255 where 1/pw is an infinity or NaN, else 0. */
static long check_channel_facts(void)
{
    enum { B = 256 };
    static float one[B], zp[B], zn[B];
    static uint8_t px[4 * B];
    long checks = 0;
    uint64_t bits = 0;
    while (bits <= 0xffffffffu) {
        float pw[B];
        for (int i = 0; i < B; i++, bits += 4093) {
            const uint32_t b = (uint32_t)bits;
            memcpy(&pw[i], &b, 4);
        }
        pw[0] = 0.0f, pw[1] = -0.0f, pw[2] = INFINITY, pw[3] = -INFINITY, pw[4] = NAN, pw[5] = 1e-45f;
        for (int i = 0; i < B; i++) {
            volatile float x = pw[i];
            const float rw = 1.0f / x;
            one[i] = x * rw;
            zp[i] = 0.0f * rw;
            zn[i] = -0.0f * rw;
        }
        span_to_rgba8_scalar(one, zp, zn, one, B, px);
        for (int i = 0; i < B; i++) {
            const float rw = 1.0f / pw[i];
            const uint8_t zero_byte = (isinf(rw) || isnan(rw)) ? 255 : 0;
            check(px[4 * i] == 255 && px[4 * i + 1] == zero_byte && px[4 * i + 2] == zero_byte, "scalar",
                  "channel facts", i, (int)(bits >> 12));
            checks++;
        }
    }
    return checks;
}

int main(void)
{
    static const struct kernels sse2 = { "sse2", span_eval_z_sse2, span_eval_rw_sse2, span_eval_attr_sse2,
                                         span_fill_sse2, span_depth_test_sse2, span_to_rgba8_sse2,
                                         span_store_rgba8_sse2, span_direct_rgba8_sse2 };
    static const struct kernels avx2 = { "avx2", span_eval_z_avx2, span_eval_rw_avx2, span_eval_attr_avx2,
                                         span_fill_avx2, span_depth_test_avx2, span_to_rgba8_avx2,
                                         span_store_rgba8_avx2, span_direct_rgba8_avx2 };
    long checks = check_channel_facts() + compare(&sse2) + compare_direct(&sse2);
    /* The AVX2 kernels can only run where the CPU has AVX2; say so when it does not. */
    if (span_cpu_has_avx2())
        checks += compare(&avx2) + compare_direct(&avx2);
    else
        printf("this CPU has no AVX2: only the SSE2 kernels were compared\n");
    /* The 16-lane direct kernel (span_avx512.c) likewise, where the CPU has AVX-512F. */
    static const struct kernels avx512 = { "avx512", NULL, NULL, NULL, NULL, NULL, NULL, NULL, span_direct_rgba8_avx512 };
    if (span_cpu_has_avx512())
        checks += compare_direct(&avx512);
    else
        printf("this CPU has no AVX-512F: the 16-lane direct kernel was not compared\n");
    printf("%ld kernel comparisons, %d mismatches\n", checks, failures);
    return failures != 0;
}
