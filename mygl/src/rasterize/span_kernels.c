/*
 * span_kernels.c — the scalar reference versions of the per-pixel loops (span_kernels.h); span_simd.c
 * holds the SSE2 versions.
 *
 * Exactness: every SSE2 lane performs the scalar expression's IEEE operations in the same order:
 *   plane:   dady*fy + (dadx*fx + a0)   (mulps, addps, addps; dady*fy is the same product in every lane)
 *   1/w:     divps (never rcpps)
 *   clamp01: v > 0 ? (v < 1 ? v : 1) : 0 == minps(maxps(v, 0), 1): maxps(v, 0) returns its second operand
 *            (+0) when v is NaN, -0 or negative, as the scalar select does;
 *   unorm8:  minps(c, 1) is c < 1 ? c : 1 (NaN -> 1, as the scalar); cvtps2dq rounds to nearest even
 *            like lrintf; values not > 0 become <= 0 (or INT_MIN for -inf), which the saturating packs
 *            turn into 0, the scalar's `!(t > 0) -> 0`;
 *   Z24:     cvtps2dq(z * 16777215) (z is in [0, 1]: every span producer clamps it);
 *   Z16:     the float bits of z * (65535/65536) + 128, masked to 16 bits.
 * Depth values compare as unsigned (sign-flipped signed compares).
 */
#include "rasterize/span_kernels.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#if defined(__x86_64__) || defined(__SSE2__)
#define HAVE_SSE2 1
int span_simd_level = SPAN_SSE2;
#else
int span_simd_level = SPAN_SCALAR;
#endif

#ifdef HAVE_SSE2
static void read_simd_setting(void)
{
    const char *e = getenv("MYGL_SIMD");
    if (e && strcmp(e, "0") == 0)
        span_simd_level = SPAN_SCALAR;
    else if (e && strcmp(e, "sse2") == 0)
        span_simd_level = SPAN_SSE2;
    else if (!span_cpu_has_avx2())
        span_simd_level = SPAN_SSE2;
    else if (e && strcmp(e, "avx2") == 0)
        span_simd_level = SPAN_AVX2;
    else
        span_simd_level = span_cpu_has_avx512() ? SPAN_AVX512 : SPAN_AVX2;
}
#endif

/* Read MYGL_SIMD once per process: contexts may be created on several threads at once. */
void span_kernels_init(void)
{
#ifdef HAVE_SSE2
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, read_simd_setting);
#endif
}

static inline float plane_at(float a0, float dadx, float dyterm, float fx)
{
    return dyterm + (dadx * fx + a0);
}

/* ---- scalar reference ------------------------------------------------------------------------- */

void span_eval_z_scalar(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z)
{
    const float dy = dady * fy;
    for (int i = 0; i < n; i++) {
        float v = plane_at(a0, dadx, dy, (float)(x0 + i));
        if (offset)
            v = v + off;
        z[i] = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    }
}

void span_eval_rw_scalar(float a0, float dadx, float dady, float fy, int x0, int n, float *rw)
{
    const float dy = dady * fy;
    for (int i = 0; i < n; i++)
        rw[i] = 1.0f / plane_at(a0, dadx, dy, (float)(x0 + i));
}

void span_eval_attr_scalar(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst)
{
    const float dy = dady * fy;
    for (int i = 0; i < n; i++)
        dst[i] = plane_at(a0, dadx, dy, (float)(x0 + i)) * rw[i];
}

static inline uint32_t z_value(bool z16, float z)
{
    if (z16) {
        const float t = z * (65535.0f / 65536.0f) + 128.0f;
        uint32_t bits;
        memcpy(&bits, &t, sizeof(bits));
        return bits & 0xffffu;
    }
    return (uint32_t)__builtin_lrintf(z * 16777215.0f);
}

void span_fill_scalar(float v, int n, float *dst)
{
    for (int i = 0; i < n; i++)
        dst[i] = v;
}

static inline bool depth_pass(unsigned func, uint32_t v, uint32_t stored)
{
    switch (func & 7u) {
    case 0: return false;
    case 1: return v < stored;
    case 2: return v == stored;
    case 3: return v <= stored;
    case 4: return v > stored;
    case 5: return v != stored;
    case 6: return v >= stored;
    default: return true;
    }
}

/* One loop per depth function (the switch is outside the loop). */
#define DEPTH_LOOP(OP)                                                                              \
    for (int i = 0; i < n; i++) {                                                                   \
        if (!live[i])                                                                               \
            continue;                                                                               \
        const uint32_t v = z_value(z16, z[i]);                                                      \
        if (!(v OP zrow[i])) {                                                                      \
            live[i] = 0;                                                                            \
            continue;                                                                               \
        }                                                                                           \
        if (zwrite)                                                                                 \
            zrow[i] = v;                                                                            \
        left++;                                                                                     \
    }

int span_depth_test_scalar(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n)
{
    int left = 0;
    switch (func & 7u) {
    case 0: /* GL_NEVER */
        memset(live, 0, (size_t)n);
        return 0;
    case 1: DEPTH_LOOP(<) break;
    case 2: DEPTH_LOOP(==) break;
    case 3: DEPTH_LOOP(<=) break;
    case 4: DEPTH_LOOP(>) break;
    case 5: DEPTH_LOOP(!=) break;
    case 6: DEPTH_LOOP(>=) break;
    default: /* GL_ALWAYS */
        for (int i = 0; i < n; i++) {
            if (!live[i])
                continue;
            if (zwrite)
                zrow[i] = z_value(z16, z[i]);
            left++;
        }
        break;
    }
    return left;
}

static inline uint8_t unorm8(float c)
{
    const float t = (c < 1.0f ? c : 1.0f) * 255.0f;
    if (!(t > 0.0f))
        return 0;
    return (uint8_t)__builtin_lrintf(t);
}

void span_to_rgba8_scalar(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out)
{
    for (int i = 0; i < n; i++) {
        out[4 * i + 0] = unorm8(r[i]);
        out[4 * i + 1] = unorm8(g[i]);
        out[4 * i + 2] = unorm8(b[i]);
        out[4 * i + 3] = unorm8(a[i]);
    }
}

void span_store_rgba8_scalar(const uint8_t *src, const uint8_t *live, int n, uint8_t *dst)
{
    for (int i = 0; i < n; i++)
        if (live[i])
            memcpy(dst + 4 * i, src + 4 * i, 4);
}

static void direct_run_scalar(const struct span_direct *d, float fy, int x0, int n, uint32_t *zrow, uint8_t *crow)
{
    const float zdy = d->z.dady * fy, wdy = d->w.dady * fy;
    float cdy[4];
    for (int ch = 0; ch < 4; ch++)
        cdy[ch] = d->c[ch].dady * fy;
    for (int i = 0; i < n; i++) {
        const float fx = (float)(x0 + i);
        if (d->depth) {
            float v = plane_at(d->z.a0, d->z.dadx, zdy, fx);
            if (d->offset)
                v = v + d->off;
            v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
            const uint32_t zv = z_value(d->z16, v);
            if (!depth_pass(d->func, zv, zrow[i]))
                continue;
            if (d->zwrite)
                zrow[i] = zv;
        }
        const float rw = 1.0f / plane_at(d->w.a0, d->w.dadx, wdy, fx);
        for (int ch = 0; ch < 4; ch++) {
            const float c = d->constant[ch] ? d->value[ch] : plane_at(d->c[ch].a0, d->c[ch].dadx, cdy[ch], fx) * rw;
            crow[4 * i + ch] = unorm8(c);
        }
    }
}

void span_direct_rgba8_scalar(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                              uint8_t *color, int stride)
{
    for (int r = 0; r < nruns; r++) {
        const size_t base = (size_t)runs[r].y * (size_t)stride + (size_t)runs[r].x0;
        direct_run_scalar(d, (float)runs[r].y, runs[r].x0, runs[r].n, depth ? depth + base : NULL, color + 4 * base);
    }
}

bool span_any_live(const uint8_t *live, int n)
{
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        uint64_t w;
        memcpy(&w, live + i, 8);
        if (w)
            return true;
    }
    for (; i < n; i++)
        if (live[i])
            return true;
    return false;
}
