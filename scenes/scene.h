/*
 * scene.h — one test scene: plain GL 1.x drawing code, written once and built twice,
 * into a runner linked against libmygl and one linked against Mesa's libOSMesa + libGLU.
 *
 * A scene file (scenes/<name>.c) includes this header and defines exactly one
 *     const struct scene scene_<name> = { ... };
 * and one line SCENE(<name>) in scenes/scene_list.h registers it.  Nothing else is needed.
 *
 * The runner creates the context with OSMesaCreateContextExt(format, depth_bits, stencil_bits,
 * accum_bits, NULL), makes it current on a width x height GL_UNSIGNED_BYTE buffer, calls draw()
 * and then glFinish(), and saves the buffer.  draw() must be deterministic: any randomness comes
 * from scene_rand() below, seeded by the scene itself.
 */
#ifndef MYGL_SCENE_H
#define MYGL_SCENE_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdint.h>

struct scene {
    const char *name;      /* equals the file name and the SCENE() entry */
    const char *summary;   /* one line: what the scene presses on */
    int width, height;     /* buffer size passed to OSMesaMakeCurrent */
    GLenum format;         /* OSMESA_RGBA (0 means OSMESA_RGBA), OSMESA_BGRA, ... */
    int depth_bits;        /* passed to OSMesaCreateContextExt */
    int stencil_bits;
    int accum_bits;
    void (*draw)(void);
    /* Tolerance: 0 differing pixels unless a written reason names the llvmpipe behaviour
     * that mygl does not reproduce.  A non-zero max_diff_pixels without a reason is an error. */
    int max_diff_pixels;
    const char *tolerance_reason;
};

/* Deterministic pseudo-random numbers for scenes (xorshift32; identical on every platform). */
static inline uint32_t scene_rand_u32(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}

/* Uniform float in [lo, hi). */
static inline float scene_rand_range(uint32_t *state, float lo, float hi)
{
    return lo + (hi - lo) * (float)(scene_rand_u32(state) >> 8) * (1.0f / 16777216.0f);
}

#endif
