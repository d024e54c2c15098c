/* fuzz_gen.c — the call-kind table, the generator, the text form and the executor (see fuzz_gen.h).
 * Compiled against whichever GL the including target links: mygl's headers or the system's. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#ifndef GL_FIRST_VERTEX_CONVENTION
#include <GL/glext.h>
#endif

#include "fuzz_gen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------------------------------------------------
 * Byte source
 * ---------------------------------------------------------------------------------------------------------- */
void fz_src_seed(struct fz_src *s, uint64_t seed)
{
    memset(s, 0, sizeof *s);
    /* Scramble the seed (one splitmix64 step): neighbouring seeds must not give shifted copies of one stream. */
    uint64_t z = seed + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    s->state = z ^ (z >> 31);
}

void fz_src_bytes(struct fz_src *s, const uint8_t *data, size_t len)
{
    memset(s, 0, sizeof *s);
    s->data = data;
    s->len = len;
    s->from_bytes = 1;
}

static uint32_t src_u32(struct fz_src *s)
{
    if (s->from_bytes) {
        uint32_t v = 0;
        for (int k = 0; k < 4; k++) {
            if (s->pos < s->len) v = (v << 8) | s->data[s->pos++];
            else { v <<= 8; s->exhausted = 1; }
        }
        return v;
    }
    uint64_t z = (s->state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (uint32_t)((z ^ (z >> 31)) >> 16);
}

/* A choice among n: one byte from a libFuzzer input (cheap to mutate), 32 bits from the PRNG. */
static int pick(struct fz_src *s, int n)
{
    if (n <= 1) return 0;
    if (s->from_bytes) {
        if (s->pos < s->len) return s->data[s->pos++] % n;
        s->exhausted = 1;
        return 0;
    }
    return (int)(src_u32(s) % (uint32_t)n);
}

static int chance(struct fz_src *s, int percent) { return pick(s, 100) < percent; }

static float unit(struct fz_src *s) { return (float)(src_u32(s) >> 8) * (1.0f / 16777216.0f); }

static float range(struct fz_src *s, float lo, float hi) { return lo + (hi - lo) * unit(s); }

int fz_feature_enabled[FZ_FEAT_COUNT] = { 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1 };
const char *const FZ_FEATURE_NAMES[FZ_FEAT_COUNT] = { "specials", "errors", "lines_points", "clear_range",
                                                      "provoking_first", "read_bitmap", "read_depth",
                                                      "read_badformat", "nonfinite_coords", "nonfinite_matrix",
                                                      "draw_error_order", "nonfinite_colors",
                                                      "nonfinite_lines_points" };

static int errors_on(struct fz_src *s, int percent) { return fz_feature_enabled[FZ_FEAT_ERRORS] && chance(s, percent); }

/* Special values: NaN, infinities, 1e30, denormals, signed zeros. */
static float special(struct fz_src *s)
{
    static const float SPECIAL[] = { 0.0f, -0.0f, 1e30f, -1e30f, 1e-40f, -1e-40f, 1.17549435e-38f, 3.4e38f,
                                     -3.4e38f, 1e10f, -1e10f, 65536.5f };
    switch (pick(s, 4)) {
    case 0: return NAN;
    case 1: return pick(s, 2) ? INFINITY : -INFINITY;
    default: return SPECIAL[pick(s, (int)(sizeof SPECIAL / sizeof SPECIAL[0]))];
    }
}

static int specials_on(struct fz_src *s, int percent) { return fz_feature_enabled[FZ_FEAT_SPECIALS] && chance(s, percent); }

/* A special value where the feature allows NaN, infinities and overflowing magnitudes; otherwise a denormal, a
 * signed zero or FLT_MIN. */
static float special_if(struct fz_src *s, int feature)
{
    float v = special(s);
    if (!fz_feature_enabled[feature] && !(fabsf(v) < 1e10f)) {
        static const float TAME[] = { 1e-40f, -1e-40f, 0.0f, -0.0f, 1.17549435e-38f, 65536.5f };
        v = TAME[pick(s, 6)];
    }
    return v;
}
static float coord_special(struct fz_src *s) { return special_if(s, FZ_FEAT_NONFINITE_COORDS); }
static float matrix_special(struct fz_src *s) { return special_if(s, FZ_FEAT_NONFINITE_MATRIX); }

/* A coordinate: mostly inside or near the view volume, sometimes far, sometimes on a 1/8 grid, sometimes special. */
static float coord(struct fz_src *s)
{
    if (specials_on(s, 4)) return coord_special(s);
    switch (pick(s, 10)) {
    case 0: return range(s, -20.0f, 20.0f);
    case 1: return (float)(pick(s, 33) - 16) / 8.0f;
    default: return range(s, -1.3f, 1.3f);
    }
}

static float wcoord(struct fz_src *s)
{
    if (specials_on(s, 4)) return coord_special(s);
    switch (pick(s, 12)) {
    case 0: return 0.0f;
    case 1: return range(s, -2.0f, 0.0f);
    case 2: case 3: return range(s, 0.25f, 3.0f);
    default: return 1.0f;
    }
}

static float colorv(struct fz_src *s)
{
    if (specials_on(s, 2)) return special_if(s, FZ_FEAT_NONFINITE_COLORS);
    if (chance(s, 8)) return range(s, -1.0f, 2.0f);
    return unit(s);
}

/* A matrix entry: near the identity, otherwise random, rarely special. */
static void gen_matrix(struct fz_src *s, float *m)
{
    int style = pick(s, 4);
    for (int k = 0; k < 16; k++) {
        float id = (k % 5 == 0) ? 1.0f : 0.0f;
        if (specials_on(s, 2)) m[k] = matrix_special(s);
        else if (style == 0) m[k] = range(s, -2.0f, 2.0f);
        else if (style == 1 && k >= 12) m[k] = range(s, -1.0f, 1.0f) + id;
        else m[k] = id + (chance(s, 30) ? range(s, -0.5f, 0.5f) : 0.0f);
    }
}

/* Pick from a list of valid enums, or (deliberate error) an invalid one. */
static int pick_enum(struct fz_src *s, const GLenum *list, int n, int err_percent)
{
    if (errors_on(s, err_percent)) {
        static const GLenum BAD[] = { 0, 0x1234, 0xFFFF, GL_TRIANGLES, GL_FLOAT, 0x7FFFFFFF };
        return (int)BAD[pick(s, 6)];
    }
    return (int)list[pick(s, n)];
}

static const GLenum TRI_MODES[] = { GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
                                    GL_POLYGON };
static const GLenum LP_MODES[] = { GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP };

static int pick_mode(struct fz_src *s)
{
    if (fz_feature_enabled[FZ_FEAT_LINES_POINTS] && chance(s, 20)) return (int)LP_MODES[pick(s, 4)];
    if (errors_on(s, 3)) return pick(s, 2) ? 0x20 : 0x1234;   /* not a primitive (10..14 are GL 3/4 modes Mesa accepts) */
    return (int)TRI_MODES[pick(s, 6)];
}

static void gen_vertex(struct fz_src *s, struct fz_vertex *v, int size)
{
    v->size = size;
    v->has_color = chance(s, 60);
    v->pos[0] = coord(s);
    v->pos[1] = coord(s);
    v->pos[2] = size >= 3 ? coord(s) : 0.0f;
    v->pos[3] = size == 4 ? wcoord(s) : 1.0f;
    for (int k = 0; k < 4; k++) v->col[k] = colorv(s);
}

static int is_line_or_point(int mode)
{
    for (int k = 0; k < 4; k++) if (mode == (int)LP_MODES[k]) return 1;
    return 0;
}

/* Without nonfinite_lines_points, points and lines get finite, moderate coordinates only. */
static void tame_lines_points(struct fz_call *c, int mode)
{
    if (fz_feature_enabled[FZ_FEAT_NONFINITE_LINES_POINTS] || !is_line_or_point(mode)) return;
    for (int k = 0; k < c->nv; k++)
        for (int q = 0; q < 4; q++)
            if (!(fabsf(c->v[k].pos[q]) < 1e10f)) c->v[k].pos[q] = 0.0f;
}

static int pick_size(struct fz_src *s)
{
    int r = pick(s, 10);
    return r < 2 ? 2 : r < 7 ? 3 : 4;
}

/* ------------------------------------------------------------------------------------------------------------
 * Executor state
 * ---------------------------------------------------------------------------------------------------------- */
#define FZ_SELECT_SIZE 64
#define FZ_FEEDBACK_SIZE 256

struct fz_exec {
    FILE *out;
    int in_begin;                       /* a loose glBegin was issued and not yet closed by a loose glEnd */
    int index;                          /* of the call being run */
    GLuint select_buf[FZ_SELECT_SIZE];
    GLfloat feedback_buf[FZ_FEEDBACK_SIZE];
};

static void q_begin(struct fz_exec *x) { if (x->out) fprintf(x->out, "Q %d", x->index); }
static void q_int(struct fz_exec *x, long v) { if (x->out) fprintf(x->out, " %ld", v); }
/* Floats print as their bits, except NaN: its sign and payload are not specified by IEEE 754 for most
 * operations and differ between Mesa's and mygl's code paths without any effect on pixels. */
static uint32_t print_bits(float v)
{
    uint32_t u;
    if (v != v) return 0x7fc00000u;
    memcpy(&u, &v, 4);
    return u;
}
static void q_float(struct fz_exec *x, float v)
{
    uint32_t u = print_bits(v);
    if (x->out) fprintf(x->out, " %08x", (unsigned)u);
}
static void q_end(struct fz_exec *x) { if (x->out) fputc('\n', x->out); }

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t k = 0; k < n; k++) h = (h ^ b[k]) * 0x100000001B3ull;
    return h;
}
#define FNV_INIT 0xCBF29CE484222325ull

/* ------------------------------------------------------------------------------------------------------------
 * Call kinds: generators and executors
 * ---------------------------------------------------------------------------------------------------------- */
static const GLenum CAPS[] = { GL_DEPTH_TEST, GL_CULL_FACE, GL_DITHER };

static void g_enable(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick_enum(s, CAPS, 3, 4);
    c->i[1] = pick(s, 2);
}
static void x_enable(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    if (c->i[1]) glEnable((GLenum)c->i[0]); else glDisable((GLenum)c->i[0]);
}

static const GLenum FUNCS[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
                                GL_ALWAYS };
static void g_depth_func(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, FUNCS, 8, 5); }
static void x_depth_func(struct fz_exec *x, const struct fz_call *c) { (void)x; glDepthFunc((GLenum)c->i[0]); }

/* 0 or 1 only: Mesa stores any other GLboolean as given and glGetIntegerv returns it (7 for 7), mygl returns 1. */
static void g_bool(struct fz_src *s, struct fz_call *c) { c->i[0] = pick(s, 2); }
static void x_depth_mask(struct fz_exec *x, const struct fz_call *c) { (void)x; glDepthMask((GLboolean)c->i[0]); }

static const GLenum FACES[] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
static void g_cull_face(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, FACES, 3, 5); }
static void x_cull_face(struct fz_exec *x, const struct fz_call *c) { (void)x; glCullFace((GLenum)c->i[0]); }

static const GLenum WINDINGS[] = { GL_CW, GL_CCW };
static void g_front_face(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, WINDINGS, 2, 5); }
static void x_front_face(struct fz_exec *x, const struct fz_call *c) { (void)x; glFrontFace((GLenum)c->i[0]); }

static const GLenum SHADES[] = { GL_FLAT, GL_SMOOTH };
static void g_shade_model(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, SHADES, 2, 5); }
static void x_shade_model(struct fz_exec *x, const struct fz_call *c) { (void)x; glShadeModel((GLenum)c->i[0]); }

static const GLenum PROVOKING[] = { GL_FIRST_VERTEX_CONVENTION, GL_LAST_VERTEX_CONVENTION };
static void g_provoking(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick_enum(s, PROVOKING, 2, 5);
    if (!fz_feature_enabled[FZ_FEAT_PROVOKING_FIRST] && c->i[0] == GL_FIRST_VERTEX_CONVENTION)
        c->i[0] = GL_LAST_VERTEX_CONVENTION;
}
static void x_provoking(struct fz_exec *x, const struct fz_call *c) { (void)x; glProvokingVertex((GLenum)c->i[0]); }

static void g_color4(struct fz_src *s, struct fz_call *c) { for (int k = 0; k < 4; k++) c->f[k] = colorv(s); }
static void g_clear_color(struct fz_src *s, struct fz_call *c)
{
    g_color4(s, c);
    if (!fz_feature_enabled[FZ_FEAT_CLEAR_RANGE])
        for (int k = 0; k < 4; k++) c->f[k] = c->f[k] >= 0.0f && c->f[k] <= 1.0f ? c->f[k] : unit(s);
}
static void x_clear_color(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    glClearColor(c->f[0], c->f[1], c->f[2], c->f[3]);
}
static void x_color(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    glColor4f(c->f[0], c->f[1], c->f[2], c->f[3]);
}

static void g_clear_depth(struct fz_src *s, struct fz_call *c)
{
    c->f[0] = specials_on(s, 5) ? special(s) : chance(s, 10) ? range(s, -1.0f, 2.0f) : unit(s);
}
static void x_clear_depth(struct fz_exec *x, const struct fz_call *c) { (void)x; glClearDepth(c->f[0]); }

static void g_clear(struct fz_src *s, struct fz_call *c)
{
    static const GLbitfield MASKS[] = { GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_COLOR_BUFFER_BIT,
                                        GL_DEPTH_BUFFER_BIT, 0, GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT };
    c->i[0] = errors_on(s, 4) ? (int)(GL_COLOR_BUFFER_BIT | 0x1) : (int)MASKS[pick(s, 5)];
}
static void x_clear(struct fz_exec *x, const struct fz_call *c) { (void)x; glClear((GLbitfield)c->i[0]); }

static void g_depth_range(struct fz_src *s, struct fz_call *c)
{
    for (int k = 0; k < 2; k++)
        c->f[k] = specials_on(s, 4) ? special(s) : chance(s, 10) ? range(s, -1.0f, 2.0f) : unit(s);
}
static void x_depth_range(struct fz_exec *x, const struct fz_call *c) { (void)x; glDepthRange(c->f[0], c->f[1]); }

static void g_viewport(struct fz_src *s, struct fz_call *c)
{
    switch (pick(s, 8)) {
    case 0:   /* huge and far */
        c->i[0] = (int)(src_u32(s) % 2000001u) - 1000000;
        c->i[1] = (int)(src_u32(s) % 2000001u) - 1000000;
        c->i[2] = (int)(src_u32(s) % 100000u);
        c->i[3] = (int)(src_u32(s) % 100000u);
        break;
    case 1:   /* zero or negative size (the latter: GL_INVALID_VALUE) */
        c->i[0] = pick(s, 9) - 4;
        c->i[1] = pick(s, 9) - 4;
        c->i[2] = errors_on(s, 50) ? -1 - pick(s, 5) : 0;
        c->i[3] = pick(s, 3) == 0 ? 0 : pick(s, 40);
        break;
    default:  /* near the buffer */
        c->i[0] = pick(s, 41) - 20;
        c->i[1] = pick(s, 41) - 20;
        c->i[2] = 1 + pick(s, 80);
        c->i[3] = 1 + pick(s, 80);
        break;
    }
}
static void x_viewport(struct fz_exec *x, const struct fz_call *c) { (void)x; glViewport(c->i[0], c->i[1], c->i[2], c->i[3]); }

static const GLenum MODES[] = { GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE };
static void g_matrix_mode(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, MODES, 3, 5); }
static void x_matrix_mode(struct fz_exec *x, const struct fz_call *c) { (void)x; glMatrixMode((GLenum)c->i[0]); }

static void g_none(struct fz_src *s, struct fz_call *c) { (void)s; (void)c; }
static void x_load_identity(struct fz_exec *x, const struct fz_call *c) { (void)x; (void)c; glLoadIdentity(); }
static void x_push_matrix(struct fz_exec *x, const struct fz_call *c) { (void)x; (void)c; glPushMatrix(); }
static void x_pop_matrix(struct fz_exec *x, const struct fz_call *c) { (void)x; (void)c; glPopMatrix(); }
static void x_flush(struct fz_exec *x, const struct fz_call *c) { (void)x; if (c->i[0]) glFinish(); else glFlush(); }
static void g_flush(struct fz_src *s, struct fz_call *c) { c->i[0] = pick(s, 2); }

static void g_vec3(struct fz_src *s, struct fz_call *c)
{
    for (int k = 0; k < 4; k++) c->f[k] = specials_on(s, 3) ? matrix_special(s) : range(s, -2.0f, 2.0f);
    if (chance(s, 30)) c->f[0] = range(s, -360.0f, 360.0f);   /* an angle for glRotatef */
    if (chance(s, 5)) c->f[1] = c->f[2] = c->f[3] = 0.0f;     /* zero rotation axis */
}
static void x_translate(struct fz_exec *x, const struct fz_call *c) { (void)x; glTranslatef(c->f[1], c->f[2], c->f[3]); }
static void x_scale(struct fz_exec *x, const struct fz_call *c) { (void)x; glScalef(c->f[1], c->f[2], c->f[3]); }
static void x_rotate(struct fz_exec *x, const struct fz_call *c) { (void)x; glRotatef(c->f[0], c->f[1], c->f[2], c->f[3]); }

static void g_frustum(struct fz_src *s, struct fz_call *c)
{
    float l = range(s, -2.0f, 0.0f), r = range(s, 0.01f, 2.0f), b = range(s, -2.0f, 0.0f), t = range(s, 0.01f, 2.0f);
    float n = range(s, 0.05f, 2.0f), f = n + range(s, 0.1f, 50.0f);
    float v[6] = { l, r, b, t, n, f };
    if (errors_on(s, 10)) {
        switch (pick(s, 4)) {
        case 0: v[1] = v[0]; break;          /* left == right */
        case 1: v[4] = -v[4]; break;         /* near <= 0 (frustum) */
        case 2: v[5] = v[4]; break;          /* near == far */
        default: v[3] = v[2]; break;         /* bottom == top */
        }
    }
    if (specials_on(s, 4)) v[pick(s, 6)] = matrix_special(s);
    memcpy(c->f, v, sizeof v);
}
static void x_frustum(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    glFrustum(c->f[0], c->f[1], c->f[2], c->f[3], c->f[4], c->f[5]);
}
static void x_ortho(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    glOrtho(c->f[0], c->f[1], c->f[2], c->f[3], -c->f[4], c->f[5]);
}

static void g_matrix(struct fz_src *s, struct fz_call *c) { gen_matrix(s, c->f); }
static void x_load_matrix(struct fz_exec *x, const struct fz_call *c) { (void)x; glLoadMatrixf(c->f); }
static void x_mult_matrix(struct fz_exec *x, const struct fz_call *c) { (void)x; glMultMatrixf(c->f); }

static void g_perspective(struct fz_src *s, struct fz_call *c)
{
    c->f[0] = range(s, 1.0f, 170.0f);
    c->f[1] = range(s, 0.2f, 3.0f);
    c->f[2] = range(s, 0.01f, 2.0f);
    c->f[3] = c->f[2] + range(s, 0.1f, 100.0f);
    if (specials_on(s, 5)) c->f[pick(s, 4)] = matrix_special(s);
    if (errors_on(s, 5)) c->f[3] = c->f[2];      /* zNear == zFar: GLU returns without a call */
}
static void x_perspective(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    gluPerspective(c->f[0], c->f[1], c->f[2], c->f[3]);
}

static void g_lookat(struct fz_src *s, struct fz_call *c)
{
    for (int k = 0; k < 9; k++) c->f[k] = specials_on(s, 2) ? matrix_special(s) : range(s, -3.0f, 3.0f);
    if (chance(s, 5)) { c->f[3] = c->f[0]; c->f[4] = c->f[1]; c->f[5] = c->f[2]; }   /* eye == centre */
}
static void x_lookat(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    gluLookAt(c->f[0], c->f[1], c->f[2], c->f[3], c->f[4], c->f[5], c->f[6], c->f[7], c->f[8]);
}

/* glBegin, glColor/glVertex for every vertex, glEnd: one record. */
static void g_prim(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick_mode(s);
    int size = pick_size(s);
    c->nv = pick(s, 13);
    for (int k = 0; k < c->nv; k++) gen_vertex(s, &c->v[k], chance(s, 10) ? pick_size(s) : size);
    tame_lines_points(c, c->i[0]);
}
static void emit_vertex(const struct fz_vertex *v)
{
    if (v->has_color) glColor4f(v->col[0], v->col[1], v->col[2], v->col[3]);
    switch (v->size) {
    case 2: glVertex2f(v->pos[0], v->pos[1]); break;
    case 3: glVertex3f(v->pos[0], v->pos[1], v->pos[2]); break;
    default: glVertex4f(v->pos[0], v->pos[1], v->pos[2], v->pos[3]); break;
    }
}
static void x_prim(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    glBegin((GLenum)c->i[0]);
    for (int k = 0; k < c->nv; k++) emit_vertex(&c->v[k]);
    glEnd();
}

/* Loose glBegin / glVertex / glEnd: unbalanced sequences and calls inside glBegin/glEnd. */
static void g_begin(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick_mode(s);
    /* loose vertices do not know the mode: without nonfinite_lines_points, no loose point/line primitive */
    if (!fz_feature_enabled[FZ_FEAT_NONFINITE_LINES_POINTS] && is_line_or_point(c->i[0])) c->i[0] = GL_TRIANGLES;
}
static void x_begin(struct fz_exec *x, const struct fz_call *c) { x->in_begin = 1; glBegin((GLenum)c->i[0]); }
static void x_end(struct fz_exec *x, const struct fz_call *c) { (void)c; x->in_begin = 0; glEnd(); }
static void g_vertex(struct fz_src *s, struct fz_call *c)
{
    c->nv = 1;
    gen_vertex(s, &c->v[0], pick_size(s));
}
static void x_vertex(struct fz_exec *x, const struct fz_call *c) { (void)x; emit_vertex(&c->v[0]); }

/* Vertex arrays: the data lives in the record; pointers and enables are restored after the draw so no later
 * call can read a dangling array. */
static void g_arrays(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick_mode(s);
    c->i[1] = pick_size(s);             /* vertex size */
    c->i[2] = pick(s, 2);               /* with a colour array */
    c->nv = 1 + pick(s, FZ_MAX_VERTS);
    for (int k = 0; k < c->nv; k++) gen_vertex(s, &c->v[k], c->i[1]);
    tame_lines_points(c, c->i[0]);
    c->i[3] = pick(s, c->nv);           /* first */
    c->i[4] = pick(s, c->nv - c->i[3] + 1);   /* count */
    if (errors_on(s, 4)) c->i[4] = -1;  /* GL_INVALID_VALUE */
    static const GLenum TYPES[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT };
    c->i[5] = pick_enum(s, TYPES, 3, 4);
    if (!fz_feature_enabled[FZ_FEAT_DRAW_ERROR_ORDER] && c->i[4] < 0) {
        int valid_mode = 0;
        for (int k = 0; k < 6; k++) valid_mode |= c->i[0] == (int)TRI_MODES[k];
        for (int k = 0; k < 4; k++) valid_mode |= c->i[0] == (int)LP_MODES[k];
        if (!valid_mode) c->i[0] = GL_TRIANGLES;
        if (c->i[5] != GL_UNSIGNED_BYTE && c->i[5] != GL_UNSIGNED_SHORT) c->i[5] = GL_UNSIGNED_INT;
    }
    c->ni = pick(s, FZ_MAX_VERTS + 1);
    for (int k = 0; k < c->ni; k++) c->idx[k] = pick(s, c->nv);
}
static void arrays_setup(const struct fz_call *c, GLfloat *pos, GLfloat *col)
{
    int size = c->i[1] < 2 || c->i[1] > 4 ? 4 : c->i[1];
    for (int k = 0; k < c->nv && k < FZ_MAX_VERTS; k++) {
        memcpy(pos + size * k, c->v[k].pos, sizeof(GLfloat) * (size_t)size);
        memcpy(col + 4 * k, c->v[k].col, sizeof(GLfloat) * 4);
    }
    glVertexPointer(size, GL_FLOAT, 0, pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    if (c->i[2]) {
        glColorPointer(4, GL_FLOAT, 0, col);
        glEnableClientState(GL_COLOR_ARRAY);
    }
}
static void arrays_restore(void)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, NULL);
    glColorPointer(4, GL_FLOAT, 0, NULL);
}
static void x_draw_arrays(struct fz_exec *x, const struct fz_call *c)
{
    GLfloat pos[4 * FZ_MAX_VERTS], col[4 * FZ_MAX_VERTS];
    (void)x;
    arrays_setup(c, pos, col);
    int first = c->i[3], count = c->i[4];
    if (count > 0 && first + count > c->nv) count = c->nv - first;   /* stay inside the array */
    if (count > 0 && first < 0) first = 0;
    glDrawArrays((GLenum)c->i[0], first, count);
    arrays_restore();
}
static void x_draw_elements(struct fz_exec *x, const struct fz_call *c)
{
    GLfloat pos[4 * FZ_MAX_VERTS], col[4 * FZ_MAX_VERTS];
    GLubyte ub[FZ_MAX_VERTS];
    GLushort us[FZ_MAX_VERTS];
    GLuint ui[FZ_MAX_VERTS];
    (void)x;
    int n = c->ni < 0 ? 0 : c->ni > FZ_MAX_VERTS ? FZ_MAX_VERTS : c->ni;
    for (int k = 0; k < n; k++) {
        int v = c->idx[k] < 0 || c->idx[k] >= c->nv ? 0 : c->idx[k];   /* never outside the array */
        ub[k] = (GLubyte)v; us[k] = (GLushort)v; ui[k] = (GLuint)v;
    }
    arrays_setup(c, pos, col);
    const void *ind = c->i[5] == GL_UNSIGNED_BYTE ? (const void *)ub : c->i[5] == GL_UNSIGNED_SHORT ? (const void *)us
                                                                                                  : (const void *)ui;
    glDrawElements((GLenum)c->i[0], c->i[4] < 0 ? -1 : n, (GLenum)c->i[5], ind);
    arrays_restore();
}

/* Queries: the values are printed; unwritten slots keep a sentinel so a short write shows. */
static const GLenum QUERY_ENUMS[] = {
    GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_VIEWPORT,
    GL_DEPTH_FUNC, GL_DEPTH_TEST, GL_CULL_FACE, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_SHADE_MODEL,
    GL_DEPTH_WRITEMASK, GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_PROVOKING_VERTEX, GL_PACK_ALIGNMENT,
    GL_CURRENT_COLOR, GL_DEPTH_RANGE, GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE, GL_MODELVIEW_MATRIX,
    GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX, GL_MAX_VIEWPORT_DIMS, GL_SUBPIXEL_BITS, GL_DITHER,
    GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_COLOR_ARRAY_SIZE,
    GL_RED_BITS, GL_DEPTH_BITS, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH,
    GL_FEEDBACK_BUFFER_SIZE, GL_SELECTION_BUFFER_SIZE, GL_CLIENT_ATTRIB_STACK_DEPTH,
};
#define N_QUERY ((int)(sizeof QUERY_ENUMS / sizeof QUERY_ENUMS[0]))
static void g_query(struct fz_src *s, struct fz_call *c) { c->i[0] = pick_enum(s, QUERY_ENUMS, N_QUERY, 4); }
static void x_get_integer(struct fz_exec *x, const struct fz_call *c)
{
    GLint v[16];
    for (int k = 0; k < 16; k++) v[k] = 0x5EADBEEF;
    glGetIntegerv((GLenum)c->i[0], v);
    q_begin(x);
    for (int k = 0; k < 16; k++) q_int(x, v[k]);
    q_end(x);
}
static void x_get_float(struct fz_exec *x, const struct fz_call *c)
{
    GLfloat v[16];
    for (int k = 0; k < 16; k++) v[k] = -12345.5f;
    glGetFloatv((GLenum)c->i[0], v);
    q_begin(x);
    for (int k = 0; k < 16; k++) q_float(x, v[k]);
    q_end(x);
}
static void x_is_enabled(struct fz_exec *x, const struct fz_call *c)
{
    GLboolean b = glIsEnabled((GLenum)c->i[0]);
    q_begin(x);
    q_int(x, b);
    q_end(x);
}

static void g_read_pixels(struct fz_src *s, struct fz_call *c)
{
    static const GLenum FORMATS[] = { GL_RGBA, GL_RGB, GL_BGRA, GL_RED, GL_ALPHA, GL_LUMINANCE, GL_GREEN,
                                      GL_BLUE, GL_LUMINANCE_ALPHA, GL_BGR };
    c->i[0] = pick(s, 40) - 4;
    c->i[1] = pick(s, 40) - 4;
    c->i[2] = pick(s, 9);
    c->i[3] = pick(s, 9);
    if (errors_on(s, 5)) c->i[2] = -1;
    c->i[4] = (int)FORMATS[pick(s, 10)];
    if (fz_feature_enabled[FZ_FEAT_READ_DEPTH] && chance(s, 5)) c->i[4] = GL_DEPTH_COMPONENT;
    if (fz_feature_enabled[FZ_FEAT_READ_BADFORMAT] && errors_on(s, 4)) c->i[4] = 0x1234;
    c->i[5] = GL_UNSIGNED_BYTE;
    if (errors_on(s, 4)) c->i[5] = 0x1234;
    if (fz_feature_enabled[FZ_FEAT_READ_BITMAP] && errors_on(s, 4)) c->i[5] = GL_BITMAP;
}
static void x_read_pixels(struct fz_exec *x, const struct fz_call *c)
{
    GLubyte buf[8 * 8 * 16 + 64];
    memset(buf, 0xCD, sizeof buf);
    int w = c->i[2] > 8 ? 8 : c->i[2], h = c->i[3] > 8 ? 8 : c->i[3];
    glReadPixels(c->i[0], c->i[1], w, h, (GLenum)c->i[4], (GLenum)c->i[5], buf);
    q_begin(x);
    uint64_t d = fnv(FNV_INIT, buf, sizeof buf);
    if (x->out) fprintf(x->out, " %016llx", (unsigned long long)d);
    q_end(x);
}

static void g_pixel_store(struct fz_src *s, struct fz_call *c)
{
    static const int ALIGN[] = { 1, 2, 4, 8 };
    c->i[0] = ALIGN[pick(s, 4)];
    if (errors_on(s, 10)) c->i[0] = 3;
    c->i[1] = errors_on(s, 3) ? 0x1234 : GL_PACK_ALIGNMENT;
}
static void x_pixel_store(struct fz_exec *x, const struct fz_call *c) { (void)x; glPixelStorei((GLenum)c->i[1], c->i[0]); }

/* Selection and feedback. */
static void g_render_mode(struct fz_src *s, struct fz_call *c)
{
    static const GLenum RM[] = { GL_RENDER, GL_SELECT, GL_FEEDBACK, GL_RENDER };
    c->i[0] = pick_enum(s, RM, 4, 4);
}
static void x_render_mode(struct fz_exec *x, const struct fz_call *c)
{
    GLint prev = 0;
    glGetIntegerv(GL_RENDER_MODE, &prev);
    GLint r = glRenderMode((GLenum)c->i[0]);
    q_begin(x);
    q_int(x, r);
    if (r > 0 && prev == GL_SELECT)
        for (int k = 0; k < r && k < FZ_SELECT_SIZE; k++) q_int(x, (long)x->select_buf[k]);
    if (r > 0 && prev == GL_FEEDBACK)
        for (int k = 0; k < r && k < FZ_FEEDBACK_SIZE; k++) q_float(x, x->feedback_buf[k]);
    q_end(x);
}
static void g_select_buffer(struct fz_src *s, struct fz_call *c) { c->i[0] = errors_on(s, 5) ? -1 : pick(s, FZ_SELECT_SIZE + 1); }
static void x_select_buffer(struct fz_exec *x, const struct fz_call *c) { glSelectBuffer(c->i[0], x->select_buf); }
static void g_feedback_buffer(struct fz_src *s, struct fz_call *c)
{
    static const GLenum FT[] = { GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE };
    c->i[0] = errors_on(s, 5) ? -1 : pick(s, FZ_FEEDBACK_SIZE + 1);
    c->i[1] = pick_enum(s, FT, 5, 4);
}
static void x_feedback_buffer(struct fz_exec *x, const struct fz_call *c)
{
    glFeedbackBuffer(c->i[0], (GLenum)c->i[1], x->feedback_buf);
}
static void g_names(struct fz_src *s, struct fz_call *c)
{
    c->i[0] = pick(s, 5);
    c->i[1] = (int)(src_u32(s) % 1000u);
    c->f[0] = coord(s);
}
static void x_names(struct fz_exec *x, const struct fz_call *c)
{
    (void)x;
    switch (c->i[0]) {
    case 0: glInitNames(); break;
    case 1: glPushName((GLuint)c->i[1]); break;
    case 2: glPopName(); break;
    case 3: glLoadName((GLuint)c->i[1]); break;
    default: glPassThrough(c->f[0]); break;
    }
}

/* The table: one line per call kind. enabled = 0 for kinds whose feature a library does not have yet. */
struct fz_kind FZ_KINDS[] = {
    { "enable",          1, 6, g_enable,          x_enable },
    { "depth_func",      1, 3, g_depth_func,      x_depth_func },
    { "depth_mask",      1, 2, g_bool,            x_depth_mask },
    { "cull_face",       1, 2, g_cull_face,       x_cull_face },
    { "front_face",      1, 2, g_front_face,      x_front_face },
    { "shade_model",     1, 3, g_shade_model,     x_shade_model },
    { "provoking",       1, 1, g_provoking,       x_provoking },
    { "clear_color",     1, 2, g_clear_color,     x_clear_color },
    { "clear_depth",     1, 2, g_clear_depth,     x_clear_depth },
    { "clear",           1, 3, g_clear,           x_clear },
    { "depth_range",     1, 2, g_depth_range,     x_depth_range },
    { "viewport",        1, 3, g_viewport,        x_viewport },
    { "color",           1, 2, g_color4,          x_color },
    { "matrix_mode",     1, 3, g_matrix_mode,     x_matrix_mode },
    { "load_identity",   1, 2, g_none,            x_load_identity },
    { "push_matrix",     1, 3, g_none,            x_push_matrix },
    { "pop_matrix",      1, 3, g_none,            x_pop_matrix },
    { "translate",       1, 3, g_vec3,            x_translate },
    { "rotate",          1, 3, g_vec3,            x_rotate },
    { "scale",           1, 2, g_vec3,            x_scale },
    { "frustum",         1, 2, g_frustum,         x_frustum },
    { "ortho",           1, 2, g_frustum,         x_ortho },
    { "load_matrix",     1, 1, g_matrix,          x_load_matrix },
    { "mult_matrix",     1, 2, g_matrix,          x_mult_matrix },
    { "glu_perspective", 1, 1, g_perspective,     x_perspective },
    { "glu_lookat",      1, 1, g_lookat,          x_lookat },
    { "prim",            1, 14, g_prim,           x_prim },
    { "begin",           1, 1, g_begin,           x_begin },
    { "vertex",          1, 1, g_vertex,          x_vertex },
    { "end",             1, 1, g_none,            x_end },
    { "draw_arrays",     1, 4, g_arrays,          x_draw_arrays },
    { "draw_elements",   1, 4, g_arrays,          x_draw_elements },
    { "get_integer",     1, 2, g_query,           x_get_integer },
    { "get_float",       1, 2, g_query,           x_get_float },
    { "is_enabled",      1, 1, g_query,           x_is_enabled },
    { "read_pixels",     1, 2, g_read_pixels,     x_read_pixels },
    { "pixel_store",     1, 1, g_pixel_store,     x_pixel_store },
    { "flush",           1, 1, g_flush,           x_flush },
    { "render_mode",     1, 1, g_render_mode,     x_render_mode },
    { "select_buffer",   1, 1, g_select_buffer,   x_select_buffer },
    { "feedback_buffer", 1, 1, g_feedback_buffer, x_feedback_buffer },
    { "names",           1, 1, g_names,           x_names },
};
const int FZ_NKINDS = (int)(sizeof FZ_KINDS / sizeof FZ_KINDS[0]);

int fz_set_enabled(const char *name, int on)
{
    int found = 0;
    for (int f = 0; f < FZ_FEAT_COUNT; f++)
        if (!strcmp(name, FZ_FEATURE_NAMES[f])) { fz_feature_enabled[f] = on; found = 1; }
    for (int k = 0; k < FZ_NKINDS; k++)
        if (!strcmp(name, "all") || !strcmp(name, FZ_KINDS[k].name)) { FZ_KINDS[k].enabled = on; found = 1; }
    return found;
}

/* ------------------------------------------------------------------------------------------------------------
 * Generation
 * ---------------------------------------------------------------------------------------------------------- */
void fz_generate(struct fz_src *s, struct fz_seq *seq, int max_calls)
{
    static const int SIZES[][2] = { { 16, 16 }, { 32, 24 }, { 17, 13 }, { 1, 1 }, { 48, 40 }, { 64, 9 } };
    static const int DEPTHS[] = { 24, 16, 0, 24 };
    memset(seq, 0, sizeof *seq);
    int sz = pick(s, 6);
    seq->width = SIZES[sz][0];
    seq->height = SIZES[sz][1];
    seq->depth_bits = DEPTHS[pick(s, 4)];
    if (max_calls > FZ_MAX_CALLS) max_calls = FZ_MAX_CALLS;
    int n = s->from_bytes ? max_calls : 1 + pick(s, max_calls);
    int total = 0;
    for (int k = 0; k < FZ_NKINDS; k++) if (FZ_KINDS[k].enabled) total += FZ_KINDS[k].weight;
    if (total == 0) return;
    for (int c = 0; c < n && !s->exhausted; c++) {
        int r = (int)(src_u32(s) % (uint32_t)total), kind = 0;
        for (kind = 0; kind < FZ_NKINDS; kind++) {
            if (!FZ_KINDS[kind].enabled) continue;
            if (r < FZ_KINDS[kind].weight) break;
            r -= FZ_KINDS[kind].weight;
        }
        struct fz_call *call = &seq->calls[seq->n];
        memset(call, 0, sizeof *call);
        call->kind = kind;
        FZ_KINDS[kind].gen(s, call);
        if (s->exhausted) break;
        seq->n++;
    }
}

/* ------------------------------------------------------------------------------------------------------------
 * Text form:  buffer W H DEPTH  /  call NAME i:... f:<hex>... v:N <size> <col?> <8 hex>... x:N <idx>...
 * ---------------------------------------------------------------------------------------------------------- */
static unsigned fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return (unsigned)u; }
static float bitsf(unsigned long u) { uint32_t v = (uint32_t)u; float f; memcpy(&f, &v, 4); return f; }

void fz_write(FILE *f, const struct fz_seq *seq)
{
    fprintf(f, "buffer %d %d %d\n", seq->width, seq->height, seq->depth_bits);
    for (int c = 0; c < seq->n; c++) {
        const struct fz_call *k = &seq->calls[c];
        fprintf(f, "call %s i", FZ_KINDS[k->kind].name);
        for (int j = 0; j < FZ_NI; j++) fprintf(f, " %d", k->i[j]);
        fprintf(f, " f");
        for (int j = 0; j < FZ_NF; j++) fprintf(f, " %08x", fbits(k->f[j]));
        fprintf(f, " v %d", k->nv);
        for (int j = 0; j < k->nv; j++) {
            fprintf(f, " %d %d", k->v[j].size, k->v[j].has_color);
            for (int q = 0; q < 4; q++) fprintf(f, " %08x", fbits(k->v[j].pos[q]));
            for (int q = 0; q < 4; q++) fprintf(f, " %08x", fbits(k->v[j].col[q]));
        }
        fprintf(f, " x %d", k->ni);
        for (int j = 0; j < k->ni; j++) fprintf(f, " %d", k->idx[j]);
        fputc('\n', f);
    }
}

int fz_read(FILE *f, struct fz_seq *seq)
{
    char word[64];
    memset(seq, 0, sizeof *seq);
    seq->width = 16; seq->height = 16; seq->depth_bits = 24;
    while (fscanf(f, "%63s", word) == 1) {
        if (word[0] == '#') { int ch; while ((ch = fgetc(f)) != EOF && ch != '\n') {} continue; }
        if (!strcmp(word, "buffer")) {
            if (fscanf(f, "%d %d %d", &seq->width, &seq->height, &seq->depth_bits) != 3) return 0;
            continue;
        }
        if (strcmp(word, "call") || seq->n >= FZ_MAX_CALLS) return 0;
        struct fz_call *k = &seq->calls[seq->n];
        if (fscanf(f, "%63s", word) != 1) return 0;
        k->kind = -1;
        for (int j = 0; j < FZ_NKINDS; j++) if (!strcmp(word, FZ_KINDS[j].name)) k->kind = j;
        if (k->kind < 0) return 0;
        unsigned long u;
        if (fscanf(f, " i") != 0) return 0;
        for (int j = 0; j < FZ_NI; j++) if (fscanf(f, "%d", &k->i[j]) != 1) return 0;
        if (fscanf(f, " f") != 0) return 0;
        for (int j = 0; j < FZ_NF; j++) { if (fscanf(f, "%lx", &u) != 1) return 0; k->f[j] = bitsf(u); }
        if (fscanf(f, " v %d", &k->nv) != 1 || k->nv < 0 || k->nv > FZ_MAX_VERTS) return 0;
        for (int j = 0; j < k->nv; j++) {
            if (fscanf(f, "%d %d", &k->v[j].size, &k->v[j].has_color) != 2) return 0;
            for (int q = 0; q < 4; q++) { if (fscanf(f, "%lx", &u) != 1) return 0; k->v[j].pos[q] = bitsf(u); }
            for (int q = 0; q < 4; q++) { if (fscanf(f, "%lx", &u) != 1) return 0; k->v[j].col[q] = bitsf(u); }
        }
        if (fscanf(f, " x %d", &k->ni) != 1 || k->ni < 0 || k->ni > FZ_MAX_VERTS) return 0;
        for (int j = 0; j < k->ni; j++) if (fscanf(f, "%d", &k->idx[j]) != 1) return 0;
        seq->n++;
    }
    return 1;
}

/* ------------------------------------------------------------------------------------------------------------
 * Execution
 * ---------------------------------------------------------------------------------------------------------- */
static void state_ints(FILE *out, const char *name, GLenum e, int n)
{
    GLint v[16];
    for (int k = 0; k < 16; k++) v[k] = 0x5EADBEEF;
    glGetIntegerv(e, v);
    fprintf(out, "S %s", name);
    for (int k = 0; k < n; k++) fprintf(out, " %d", v[k]);
    fputc('\n', out);
}

static void state_floats(FILE *out, const char *name, GLenum e, int n)
{
    GLfloat v[16];
    for (int k = 0; k < 16; k++) v[k] = -12345.5f;
    glGetFloatv(e, v);
    fprintf(out, "S %s", name);
    for (int k = 0; k < n; k++) fprintf(out, " %08x", (unsigned)print_bits(v[k]));
    fputc('\n', out);
}

int fz_run(const struct fz_seq *seq, FILE *out, int full_image)
{
    static struct fz_exec x;
    memset(&x, 0, sizeof x);
    x.out = out;
    int w = seq->width < 1 ? 1 : seq->width > 256 ? 256 : seq->width;
    int h = seq->height < 1 ? 1 : seq->height > 256 ? 256 : seq->height;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, seq->depth_bits, 0, 0, NULL);
    if (!ctx) { if (out) fprintf(out, "X no context\n"); return 0; }
    unsigned char *buf = calloc((size_t)w * (size_t)h, 4);
    if (!buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        if (out) fprintf(out, "X MakeCurrent failed\n");
        OSMesaDestroyContext(ctx);
        free(buf);
        return 0;
    }
    for (int c = 0; c < seq->n; c++) {
        const struct fz_call *k = &seq->calls[c];
        if (k->kind < 0 || k->kind >= FZ_NKINDS) continue;
        x.index = c;
        FZ_KINDS[k->kind].exec(&x, k);
        if (x.in_begin) {
            if (out) fprintf(out, "E %d %s -\n", c, FZ_KINDS[k->kind].name);
        } else {
            GLenum e = glGetError();
            if (out) fprintf(out, "E %d %s %x\n", c, FZ_KINDS[k->kind].name, (unsigned)e);
        }
    }
    if (x.in_begin) glEnd();
    GLenum e = glGetError();
    if (out) fprintf(out, "F %x\n", (unsigned)e);
    if (out) {
        state_ints(out, "matrix_mode", GL_MATRIX_MODE, 1);
        state_ints(out, "stack_depths_mv", GL_MODELVIEW_STACK_DEPTH, 1);
        state_ints(out, "stack_depths_proj", GL_PROJECTION_STACK_DEPTH, 1);
        state_ints(out, "stack_depths_tex", GL_TEXTURE_STACK_DEPTH, 1);
        state_ints(out, "viewport", GL_VIEWPORT, 4);
        state_ints(out, "depth_func", GL_DEPTH_FUNC, 1);
        state_ints(out, "depth_test", GL_DEPTH_TEST, 1);
        state_ints(out, "cull_face", GL_CULL_FACE, 1);
        state_ints(out, "cull_face_mode", GL_CULL_FACE_MODE, 1);
        state_ints(out, "front_face", GL_FRONT_FACE, 1);
        state_ints(out, "shade_model", GL_SHADE_MODEL, 1);
        state_ints(out, "depth_writemask", GL_DEPTH_WRITEMASK, 1);
        state_ints(out, "render_mode", GL_RENDER_MODE, 1);
        state_ints(out, "name_stack_depth", GL_NAME_STACK_DEPTH, 1);
        state_ints(out, "provoking_vertex", GL_PROVOKING_VERTEX, 1);
        state_ints(out, "pack_alignment", GL_PACK_ALIGNMENT, 1);
        state_floats(out, "current_color", GL_CURRENT_COLOR, 4);
        state_floats(out, "depth_range", GL_DEPTH_RANGE, 2);
        state_floats(out, "color_clear_value", GL_COLOR_CLEAR_VALUE, 4);
        state_floats(out, "depth_clear_value", GL_DEPTH_CLEAR_VALUE, 1);
        state_floats(out, "modelview", GL_MODELVIEW_MATRIX, 16);
        state_floats(out, "projection", GL_PROJECTION_MATRIX, 16);
        state_floats(out, "texture", GL_TEXTURE_MATRIX, 16);
        e = glGetError();
        fprintf(out, "S final_error %x\n", (unsigned)e);
    }
    /* Back to render mode so glFinish writes the image in both implementations. */
    GLint mode = GL_RENDER;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    if (mode != GL_RENDER) glRenderMode(GL_RENDER);
    glFinish();
    if (out) {
        fprintf(out, "I %016llx\n", (unsigned long long)fnv(FNV_INIT, buf, (size_t)w * (size_t)h * 4));
        GLint dw = 0, dh = 0, bpv = 0;
        void *db = NULL;
        if (OSMesaGetDepthBuffer(ctx, &dw, &dh, &bpv, &db) && db && dw > 0 && dh > 0 && bpv > 0)
            fprintf(out, "D %d %016llx\n", bpv, (unsigned long long)fnv(FNV_INIT, db, (size_t)dw * (size_t)dh * (size_t)bpv));
        else
            fprintf(out, "D none\n");
        if (full_image && db && bpv > 0)
            for (int y = 0; y < dh; y++) {
                fprintf(out, "Z %d", y);
                for (int xx = 0; xx < dw; xx++) {
                    uint32_t z = 0;
                    memcpy(&z, (const unsigned char *)db + ((size_t)y * (size_t)dw + (size_t)xx) * (size_t)bpv,
                           bpv >= 4 ? 4 : (size_t)bpv);
                    fprintf(out, " %x", (unsigned)z);
                }
                fputc('\n', out);
            }
        if (full_image)
            for (int y = 0; y < h; y++) {
                fprintf(out, "P %d", y);
                for (int xx = 0; xx < w; xx++) {
                    const unsigned char *p = buf + 4 * ((size_t)y * (size_t)w + (size_t)xx);
                    fprintf(out, " %02x%02x%02x%02x", p[0], p[1], p[2], p[3]);
                }
                fputc('\n', out);
            }
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 1;
}
