/*
 * span_direct_dispatch.h — how the SIMD direct kernels (span_avx2.c, span_avx512.c) pick their
 * instantiation: one loop per depth function (0: no depth test) and colour kind, so that neither is a
 * branch inside the loop.
 *   SPAN_COLOR_SMOOTH: every channel interpolated;
 *   SPAN_COLOR_FLAT:   every channel constant, so the packed pixel is computed once (1/w is not needed);
 *   SPAN_COLOR_MIXED:  some channels constant.
 * SPAN_DIRECT_DISPATCH(d, RUN) expands to a switch calling RUN(func, kind) with constants, and returns
 * (span_avx2.c; span_avx512.c has a switch of its own).
 *
 * span_direct_channel_modes() sorts a draw's colour channels by how their bytes can be had with fewer
 * operations and the same bits (span_avx512.c; in span_avx2.c, the kernel for boxes narrower than 16
 * pixels, the per-call choice cost the 10 000 small triangles more than it saved: measured +5 %).
 */
#ifndef MYGL_SPAN_DIRECT_DISPATCH_H
#define MYGL_SPAN_DIRECT_DISPATCH_H

#include "rasterize/span_kernels.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

enum { SPAN_COLOR_SMOOTH, SPAN_COLOR_FLAT, SPAN_COLOR_MIXED };

#define SPAN_DIRECT_KINDS(RUN, f)                                                                              \
    switch (kind_) {                                                                                          \
    case SPAN_COLOR_SMOOTH: RUN(f, SPAN_COLOR_SMOOTH); return;                                                \
    case SPAN_COLOR_FLAT: RUN(f, SPAN_COLOR_FLAT); return;                                                    \
    default: RUN(f, SPAN_COLOR_MIXED); return;                                                                \
    }

#define SPAN_DIRECT_DISPATCH(d, RUN)                                                                           \
    do {                                                                                                      \
        const int nconst_ = (d)->constant[0] + (d)->constant[1] + (d)->constant[2] + (d)->constant[3];        \
        const int kind_ = nconst_ == 0 ? SPAN_COLOR_SMOOTH : nconst_ == 4 ? SPAN_COLOR_FLAT : SPAN_COLOR_MIXED; \
        switch ((d)->depth ? (d)->func & 7u : 8u) {                                                           \
        case 0: return; /* GL_NEVER */                                                                        \
        case 1: SPAN_DIRECT_KINDS(RUN, 1)                                                                     \
        case 2: SPAN_DIRECT_KINDS(RUN, 2)                                                                     \
        case 3: SPAN_DIRECT_KINDS(RUN, 3)                                                                     \
        case 4: SPAN_DIRECT_KINDS(RUN, 4)                                                                     \
        case 5: SPAN_DIRECT_KINDS(RUN, 5)                                                                     \
        case 6: SPAN_DIRECT_KINDS(RUN, 6)                                                                     \
        case 7: SPAN_DIRECT_KINDS(RUN, 7)                                                                     \
        default: SPAN_DIRECT_KINDS(RUN, 0) /* no depth test */                                                \
        }                                                                                                     \
    } while (0)

/* How a colour channel's byte is had, each the byte that unorm8(plane(c) * rw) (or unorm8(value) for a
 * constant channel) gives, for every pixel:
 *   SPAN_CH_PLANE: computed so, plane, product, min 1, * 255, rounded;
 *   SPAN_CH_FIXED: one byte for the whole call: a constant channel's unorm8(value), or 255 for a channel
 *                  whose plane has w's bits (every vertex's value 1.0, premultiplied by w, gives w's own
 *                  plane): c = pw * (1/pw) for the same float pw, and unorm8 of that is 255 for every
 *                  float pw, 0, denormals, infinities and NaN included (measured over all 2^32 floats:
 *                  the product is within 2^-22 of 1 or NaN or +inf, each 255);
 *   SPAN_CH_ZERO:  a plane that is zero (a0, dadx and dady all +-0, as every vertex's value 0 gives):
 *                  plane(c) is +-0 at every pixel, so c = +-0 * rw is +-0 (byte 0) unless rw is an
 *                  infinity or NaN, where c is NaN (byte 255, unorm8's NaN rule): the byte is 255
 *                  exactly where 0 * rw is NaN (also checked over all 2^32 floats pw). */
enum { SPAN_CH_PLANE, SPAN_CH_FIXED, SPAN_CH_ZERO };

struct span_channel_modes {
    int mode[4];
    uint8_t fixed[4];   /* SPAN_CH_FIXED's byte */
    bool need_rw;       /* some channel is SPAN_CH_PLANE or SPAN_CH_ZERO */
};

static inline uint8_t span_unorm8_1(float c)
{
    const float t = (c < 1.0f ? c : 1.0f) * 255.0f;
    if (!(t > 0.0f))
        return 0;
    return (uint8_t)__builtin_lrintf(t);
}

static inline void span_direct_channel_modes(const struct span_direct *d, struct span_channel_modes *m)
{
    m->need_rw = false;
    for (int ch = 0; ch < 4; ch++) {
        const struct span_plane *p = &d->c[ch];
        m->fixed[ch] = 0;
        if (d->constant[ch]) {
            m->mode[ch] = SPAN_CH_FIXED;
            m->fixed[ch] = span_unorm8_1(d->value[ch]);
        } else if (memcmp(p, &d->w, sizeof(*p)) == 0) {
            m->mode[ch] = SPAN_CH_FIXED;
            m->fixed[ch] = 255;
        } else if (p->a0 == 0.0f && p->dadx == 0.0f && p->dady == 0.0f) {
            m->mode[ch] = SPAN_CH_ZERO;
            m->need_rw = true;
        } else {
            m->mode[ch] = SPAN_CH_PLANE;
            m->need_rw = true;
        }
    }
}

#endif
