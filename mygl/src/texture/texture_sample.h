/*
 * texture_sample.h — texture lookups as llvmpipe's sampler performs them (llvmpipe-texture-facts
 * §1-§4): one LOD per 2x2 quad, then either the 8-bit AoS path (formats of at most 8 bits, wrap
 * modes REPEAT / CLAMP_TO_EDGE only) or the float SoA path (everything else).
 */
#ifndef MYGL_TEXTURE_SAMPLE_H
#define MYGL_TEXTURE_SAMPLE_H

#include <stdbool.h>

#include "texture/texture.h"

/* Per-draw (per-span) sampler constants of one unit. */
struct sampler {
    const struct texture_object *tex;
    int dims;                       /* 1 or 2 */
    int first, last;                /* levels */
    bool aos;                       /* 8-bit AoS path */
    GLenum min_img, mag_img;        /* GL_NEAREST or GL_LINEAR */
    int mip;                        /* 0 none, 1 nearest, 2 linear */
    bool need_lod;
    bool fast;                      /* lp_build_lod_selector's integer "fast" path */
    float bias;                     /* quantised sampler + unit bias */
    bool apply_min, apply_max, min_max_equal;
    float min_lod, max_lod;
    float border[4];                /* adjusted to the base format and clamped to [0,1] */
};

/* The level choice of one quad. */
struct lod_choice {
    bool minified;
    int l0, l1;
    float frac;                     /* float-path blend weight (0: no blend) */
    int w8;                         /* AoS blend weight, (int)(frac * 256) */
};

void sampler_init(struct sampler *smp, const struct texture_object *t, int dims, float unit_bias);

/* Choose the levels from the projected coordinates at the quad's top-left, top-right and
 * bottom-left pixels. */
void sampler_quad_lod(const struct sampler *smp, const float tl[2], const float tr[2], const float bl[2],
                      struct lod_choice *lod);

/* Sample at projected (s, t) with the quad's level choice; rgba in [0,1] floats. */
void sampler_fetch(const struct sampler *smp, const struct lod_choice *lod, float s, float t, float rgba[4]);

#endif
