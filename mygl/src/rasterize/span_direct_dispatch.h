/*
 * span_direct_dispatch.h — how the SIMD direct kernels (span_avx2.c, span_avx512.c) pick their
 * instantiation: one loop per depth function (0: no depth test) and colour kind, so that neither is a
 * branch inside the loop.
 *   SPAN_COLOR_SMOOTH: every channel interpolated;
 *   SPAN_COLOR_FLAT:   every channel constant, so the packed pixel is computed once (1/w is not needed);
 *   SPAN_COLOR_MIXED:  interpolated, then the constant channels selected.
 * SPAN_DIRECT_DISPATCH(d, RUN) expands to a switch calling RUN(func, kind) with constants, and returns.
 */
#ifndef MYGL_SPAN_DIRECT_DISPATCH_H
#define MYGL_SPAN_DIRECT_DISPATCH_H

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

#endif
