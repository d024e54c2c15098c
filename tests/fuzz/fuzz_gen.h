/* fuzz_gen.h — random but valid-ish GL call sequences, shared by the differential fuzzer (fuzz_main.c, built
 * once against mygl and once against OSMesa + GLU) and the libFuzzer target (fuzz_libfuzzer.c, mygl only).
 *
 * A sequence is a list of plain records (struct fz_call); every record carries all the data its GL calls need
 * (vertex data included), so any sub-list is again a runnable sequence: that is what the reducer in
 * fuzz_driver.py relies on. The records come from a byte source: a seeded PRNG, or the libFuzzer input.
 *
 * Adding a call kind = one entry in FZ_KINDS (fuzz_gen.c): a name, a feature flag, a weight, a generator and an
 * executor. Kinds for features a library does not have yet are listed with enabled = 0.
 */
#ifndef MYGL_FUZZ_GEN_H
#define MYGL_FUZZ_GEN_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define FZ_MAX_CALLS 160
#define FZ_MAX_VERTS 16
#define FZ_NI 8
#define FZ_NF 16

struct fz_vertex {
    int size;        /* 2, 3 or 4 position components */
    int has_color;   /* immediate mode: a glColor4f before the glVertex */
    float pos[4];
    float col[4];
};

struct fz_call {
    int kind;                     /* index into FZ_KINDS */
    int i[FZ_NI];
    float f[FZ_NF];
    int nv;                       /* vertices used */
    struct fz_vertex v[FZ_MAX_VERTS];
    int ni;                       /* indices used (glDrawElements) */
    int idx[FZ_MAX_VERTS];
};

struct fz_seq {
    int width, height, depth_bits;
    int n;
    struct fz_call calls[FZ_MAX_CALLS];
};

/* Byte source: a splitmix64 stream from a seed, or the bytes of a libFuzzer input (0 once exhausted). */
struct fz_src {
    const uint8_t *data;
    size_t len, pos;
    uint64_t state;
    int from_bytes;
    int exhausted;
};

void fz_src_seed(struct fz_src *s, uint64_t seed);
void fz_src_bytes(struct fz_src *s, const uint8_t *data, size_t len);

/* Feature flags that cut across kinds. */
/* Features that cut across kinds, or single argument choices that hit a known divergence (so a run can leave
 * exactly that out; docs/fuzzing.md lists why each one diverges). */
enum fz_feature {
    FZ_FEAT_SPECIALS,         /* NaN, Inf, 1e30, denormals among coordinates and matrices */
    FZ_FEAT_ERRORS,           /* deliberately invalid enums and values */
    FZ_FEAT_LINES_POINTS,     /* GL_POINTS / GL_LINES* primitives */
    FZ_FEAT_CLEAR_RANGE,      /* glClearColor with components outside [0, 1] (fixed on main) */
    FZ_FEAT_PROVOKING_FIRST,  /* glProvokingVertex(GL_FIRST_VERTEX_CONVENTION) (known 2) */
    FZ_FEAT_READ_BITMAP,      /* glReadPixels(type GL_BITMAP) (known 3) */
    FZ_FEAT_READ_DEPTH,       /* glReadPixels(GL_DEPTH_COMPONENT) (known 4) */
    FZ_FEAT_READ_BADFORMAT,   /* glReadPixels with an unknown format (Mesa quirk, see docs) */
    FZ_FEAT_NONFINITE_COORDS, /* NaN, +-Inf, |x| >= 1e10 among vertex coordinates (known 6) */
    FZ_FEAT_NONFINITE_MATRIX, /* NaN, +-Inf, |x| >= 1e10 among matrix-call arguments (known 7) */
    FZ_FEAT_DRAW_ERROR_ORDER, /* a draw call with count < 0 AND an invalid mode or type (known 5) */
    FZ_FEAT_NONFINITE_COLORS, /* NaN, +-Inf, |x| >= 1e10 among colour components (known 8) */
    FZ_FEAT_NONFINITE_LINES_POINTS, /* the same in GL_POINTS / GL_LINES* primitives (known L1: UB, libFuzzer) */
    FZ_FEAT_COUNT
};

struct fz_exec;
struct fz_kind {
    const char *name;
    int enabled;                  /* default: 1 when the library under test has the feature */
    int weight;
    void (*gen)(struct fz_src *, struct fz_call *);
    void (*exec)(struct fz_exec *, const struct fz_call *);
};

extern struct fz_kind FZ_KINDS[];
extern const int FZ_NKINDS;
extern int fz_feature_enabled[FZ_FEAT_COUNT];
extern const char *const FZ_FEATURE_NAMES[FZ_FEAT_COUNT];

/* Enable or disable a kind or a feature by name ("all" = every kind); returns 0 when the name is unknown. */
int fz_set_enabled(const char *name, int on);

/* Fill seq from the source: buffer size, depth bits and up to max_calls calls (max_calls <= FZ_MAX_CALLS). */
void fz_generate(struct fz_src *s, struct fz_seq *seq, int max_calls);

/* Text form of a sequence, one call per line; fz_read returns 0 on a malformed file. */
void fz_write(FILE *f, const struct fz_seq *seq);
int fz_read(FILE *f, struct fz_seq *seq);

/* Run the sequence on a fresh context of the current library and print (to out, unless NULL):
 *   E <index> <kind> <glGetError after the call, hex>   ('-' while inside a loose glBegin)
 *   Q <index> <values...>                               (what a query call returned)
 *   S <name> <values...>                                (final state)
 *   I <digest of the final colour buffer>  D <digest of the depth buffer>
 *   P <row> <hex pixels>                                (full image, when full_image)
 * Returns 0 when the context could not be made (printed as 'X ...'). */
int fz_run(const struct fz_seq *seq, FILE *out, int full_image);

#endif
