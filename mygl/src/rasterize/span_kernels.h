/*
 * span_kernels.h — the per-pixel loops of the triangle and fragment paths, each in versions that give
 * identical bits: a scalar reference (`_scalar`), an SSE2 version (`_sse2`, the x86-64 baseline) and an
 * AVX2 version (`_avx2`, span_avx2.c, used when the CPU has AVX2), doing exactly the same IEEE
 * operations in the same order, lane by lane (mulps/addps/divps/cvtps2dq: never rcpps, rsqrtps or FMA;
 * the build has -ffp-contract=off).  tests/simd/ runs them on random inputs and requires identical
 * results.  MYGL_SIMD in the environment picks at run time: 0 the scalar versions, sse2 the SSE2 ones, avx2
 * the AVX2 ones (without the 16-lane direct kernel),
 * anything else (or unset) the widest the CPU has.
 *
 * The file is standalone (no GL headers) so that the test can compile it directly.
 *
 * Planes are a(X, Y) = dady*Y + (dadx*X + a0) (rasterize/triangle.h), evaluated at X = x0 + i.
 *
 * The eval kernels and span_to_rgba8 may read and write their arrays up to n rounded up to 8: every
 * array handed to them has SPAN_MAX (a multiple of 8) entries or pixels.  The kernels that write the
 * framebuffer (depth test, store) touch exactly n entries.
 */
#ifndef MYGL_SPAN_KERNELS_H
#define MYGL_SPAN_KERNELS_H

#include <stdbool.h>
#include <stdint.h>

/* The AVX2 versions exist on x86-64 built by GCC or Clang (span_avx2.c); elsewhere, and for the masked
 * store, which has no wider form, the _avx2 names are the SSE2 versions. */
#if !(defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)))
#define span_eval_z_avx2 span_eval_z_sse2
#define span_eval_rw_avx2 span_eval_rw_sse2
#define span_eval_attr_avx2 span_eval_attr_sse2
#define span_fill_avx2 span_fill_sse2
#define span_depth_test_avx2 span_depth_test_sse2
#define span_to_rgba8_avx2 span_to_rgba8_sse2
#define span_direct_rgba8_avx2 span_direct_rgba8_sse2
#define span_direct_rgba8_avx512 span_direct_rgba8_sse2
#endif
#define span_store_rgba8_avx2 span_store_rgba8_sse2

/* The kernels in use: SPAN_SCALAR, SPAN_SSE2, SPAN_AVX2 or SPAN_AVX512 (set once, by span_kernels_init()).
 * SPAN_AVX512 (AVX-512F, BW and DQ) only adds a 16-lane direct kernel (span_avx512.c); every other kernel is
 * then the AVX2 one. */
enum { SPAN_SCALAR, SPAN_SSE2, SPAN_AVX2, SPAN_AVX512 };
extern int span_simd_level;
void span_kernels_init(void);
bool span_cpu_has_avx2(void);
bool span_cpu_has_avx512(void);

/* z[i] = clamp01(plane(x0+i, fy) [+ off]); clamp01(v) = v > 0 ? (v < 1 ? v : 1) : 0. */
void span_eval_z_scalar(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z);
void span_eval_z_sse2(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z);
void span_eval_z_avx2(float a0, float dadx, float dady, float fy, int x0, int n, bool offset, float off, float *z);

/* rw[i] = 1 / plane(x0+i, fy). */
void span_eval_rw_scalar(float a0, float dadx, float dady, float fy, int x0, int n, float *rw);
void span_eval_rw_sse2(float a0, float dadx, float dady, float fy, int x0, int n, float *rw);
void span_eval_rw_avx2(float a0, float dadx, float dady, float fy, int x0, int n, float *rw);

/* dst[i] = plane(x0+i, fy) * rw[i]. */
void span_eval_attr_scalar(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst);
void span_eval_attr_sse2(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst);
void span_eval_attr_avx2(float a0, float dadx, float dady, float fy, int x0, int n, const float *rw, float *dst);

/* dst[i] = v for all i (a varying that is constant over the primitive: flat colour, uniform input). */
void span_fill_scalar(float v, int n, float *dst);
void span_fill_sse2(float v, int n, float *dst);
void span_fill_avx2(float v, int n, float *dst);

/* The depth test alone (no stencil) over live fragments: value = Z24 rne(z * 16777215) or Z16 (the low
 * 16 bits of z * (65535/65536) + 128); pass = value FUNC stored (func = GL_NEVER..GL_ALWAYS minus
 * GL_NEVER, i.e. 0..7); failing fragments get live = 0; passing ones store the value when zwrite.
 * Returns the number of live fragments left. */
int span_depth_test_scalar(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n);
int span_depth_test_sse2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n);
int span_depth_test_avx2(unsigned func, bool z16, bool zwrite, const float *z, uint32_t *zrow, uint8_t *live, int n);

/* out[4i + ch] = unorm8(c[ch][i]) for all i: min(c, 1) * 255, round to nearest even, 0 when not > 0
 * (fragment.h's float_to_unorm8). */
void span_to_rgba8_scalar(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out);
void span_to_rgba8_sse2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out);
void span_to_rgba8_avx2(const float *r, const float *g, const float *b, const float *a, int n, uint8_t *out);

/* dst pixel i = src pixel i (4 bytes) where live[i]. */
void span_store_rgba8_scalar(const uint8_t *src, const uint8_t *live, int n, uint8_t *dst);
void span_store_rgba8_sse2(const uint8_t *src, const uint8_t *live, int n, uint8_t *dst);

/* The direct path: a primitive's runs written straight into an RGBA8 colour buffer, for draws whose
 * fragment stages reduce to the depth test and a plain colour write (no texture, fog, colour sum,
 * coverage, stipple, alpha, stencil or scissor test, blend, logic op, colour mask or occlusion query:
 * fragment_direct_rgba8_ok decides).  A run is fragments x0 .. x0+n-1 of row y (y-down); its depth
 * values are depth[y*stride + x] and its pixels color[4*(y*stride + x)].  Per fragment, with
 * plane(p) = p.dady*fy + (p.dadx*fx + p.a0) at fx = x, fy = y, exactly as the kernels above compute it:
 *   when depth: z = clamp01(plane(z) [+ off]), value as span_depth_test; a fragment failing `func`
 *               (0..7 as there) is skipped; a passing one stores its value when zwrite;
 *   rw = 1 / plane(w); colour channel ch = value[ch] when constant[ch], else plane(c[ch]) * rw;
 *   the pixel = unorm8 of the four channels (span_to_rgba8).
 * The bits are those of eval_z + depth_test + eval_rw + eval_attr/fill + to_rgba8 + store_rgba8 in
 * sequence; the kernels touch exactly the runs' depth values and pixels, and one call shades many runs
 * (all the rows of a small triangle), so the per-primitive set-up is paid once. */
struct span_plane {
    float a0, dadx, dady;
};
struct span_direct {
    struct span_plane z, w, c[4];
    bool constant[4];
    float value[4];
    bool offset;
    float off;
    bool depth, z16, zwrite;
    unsigned func;
};
struct span_run {
    int y, x0, n;
};
void span_direct_rgba8_scalar(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                              uint8_t *color, int stride);
void span_direct_rgba8_sse2(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                            uint8_t *color, int stride);
void span_direct_rgba8_avx2(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                            uint8_t *color, int stride);
void span_direct_rgba8_avx512(const struct span_direct *d, const struct span_run *runs, int nruns, uint32_t *depth,
                              uint8_t *color, int stride);

/* Whether any live[i] is set, i < n. */
bool span_any_live(const uint8_t *live, int n);

#if defined(__x86_64__) || defined(__SSE2__)
#define SPAN_KERNEL(name) \
    (span_simd_level >= SPAN_AVX2 ? name##_avx2 : span_simd_level == SPAN_SSE2 ? name##_sse2 : name##_scalar)
/* The 16-lane kernel pays off for runs that can fill its lanes: measured, it is 4 % slower than the
 * 8-lane one on triangles of 1-12 pixels and 5-13 % faster on wider ones; `width` is the primitive's box. */
#define SPAN_DIRECT_KERNEL(width) \
    (span_simd_level == SPAN_AVX512 && (width) >= 16 ? span_direct_rgba8_avx512 : SPAN_KERNEL(span_direct_rgba8))
#else
#define SPAN_KERNEL(name) name##_scalar
#define SPAN_DIRECT_KERNEL(width) span_direct_rgba8_scalar
#endif

#endif
