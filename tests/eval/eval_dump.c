/*
 * eval_dump.c — evaluators through GL_FEEDBACK (GL_4D_COLOR_TEXTURE), printed as float bits so that the
 * mygl and OSMesa builds of this one source can be compared line by line (tests/matrix/compare_outputs.py).
 *
 * Seeded random control points, orders 1..8, every GL_MAP1_* / GL_MAP2_* target (index maps included:
 * they must not change anything), float and double entry points, glEvalCoord / glEvalPoint inside
 * glBegin/glEnd, glEvalMesh1 (GL_POINT, GL_LINE) and glEvalMesh2 (GL_POINT, GL_LINE, GL_FILL) over random
 * grids, GL_AUTO_NORMAL on and off (it changes how the point itself is computed), display lists, then
 * glGetMap* and the evaluator glGet state, and the errors of bad calls.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t seed = 0x2545f491u;
static uint32_t next_u32(void)
{
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed;
}
static float next_float(float lo, float hi) { return lo + (hi - lo) * (float)(next_u32() >> 8) / 16777216.0f; }
static int next_int(int lo, int hi) { return lo + (int)(next_u32() % (uint32_t)(hi - lo + 1)); }
static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }

#define FB_SIZE (1 << 20)
static GLfloat fb[FB_SIZE];
static long values_compared;
static int cases;

/* Sets the current colour, normal and texture coordinate.  Mesa's vbo leaves whatever was in its vertex
 * memory in an attribute that an evaluator adds to the vertex format inside glBegin/glEnd (the evaluated
 * value is restored away afterwards), and that stale value becomes current at the next flush; every case
 * therefore sets them anew and emits no plain glVertex after an evaluation.  glTexCoord4f(0, 0, 0, 1)
 * sets the default (mygl has no glTexCoord yet: its error is cleared). */
static void reset_current(float r, float g, float b, float a)
{
    glColor4f(r, g, b, a);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
    (void)glGetError();
}

static void begin_feedback(void)
{
    glFeedbackBuffer(FB_SIZE, GL_4D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
}

static void end_feedback(const char *what)
{
    const GLint n = glRenderMode(GL_RENDER);
    printf("# %s\n", what);
    printf("count:i %08x\n", (uint32_t)n);
    for (GLint i = 0; i < n; i += 16) {
        printf("fb:f");
        for (GLint k = i; k < n && k < i + 16; k++)
            printf(" %08x", fbits(fb[k]));
        printf("\n");
    }
    printf("err:e %x\n", glGetError());
    values_compared += n > 0 ? n : 0;
    cases++;
}

static const int comps1[9] = { 4, 1, 3, 1, 2, 3, 4, 3, 4 };

/* A random control point of a target (index in COLOR_4..VERTEX_4 order). */
static void random_point(int t, float *p)
{
    switch (t) {
    case 0: for (int c = 0; c < 4; c++) p[c] = next_float(0.0f, 1.0f); break;            /* colour */
    case 7: for (int c = 0; c < 3; c++) p[c] = next_float(-0.9f, 0.9f); break;           /* vertex 3 */
    case 8: {                                                                         /* vertex 4 */
        const float w = next_float(0.7f, 1.6f);
        for (int c = 0; c < 3; c++) p[c] = next_float(-0.6f, 0.6f);
        p[3] = w;
        break;
    }
    default: for (int c = 0; c < comps1[t]; c++) p[c] = next_float(-2.0f, 2.0f); break;
    }
}

static float points[30 * 30 * 8];
static double dpoints[30 * 30 * 8];

/* Loads a random map of target index t (dims 1 or 2) with random strides, in float or double. */
static void load_map(int dims, int t, int uorder, int vorder, float u1, float u2, float v1, float v2, int use_double)
{
    const int k = comps1[t];
    const int vstride = k + next_int(0, 2);
    const int ustride = dims == 1 ? k + next_int(0, 2) : vstride * vorder + next_int(0, 3);
    for (int i = 0; i < uorder; i++)
        for (int j = 0; j < (dims == 1 ? 1 : vorder); j++) {
            float p[4];
            random_point(t, p);
            for (int c = 0; c < k; c++) {
                const int at = i * ustride + j * (dims == 1 ? 0 : vstride) + c;
                points[at] = p[c];
                dpoints[at] = (double)p[c] + (use_double ? 1e-9 * next_float(-1.0f, 1.0f) : 0.0);
            }
        }
    if (dims == 1) {
        const GLenum target = GL_MAP1_COLOR_4 + (GLenum)t;
        if (use_double) glMap1d(target, u1, u2, ustride, uorder, dpoints);
        else glMap1f(target, u1, u2, ustride, uorder, points);
    } else {
        const GLenum target = GL_MAP2_COLOR_4 + (GLenum)t;
        if (use_double) glMap2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, dpoints);
        else glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
    }
}

static void disable_all(void)
{
    for (int t = 0; t < 9; t++) {
        glDisable(GL_MAP1_COLOR_4 + (GLenum)t);
        glDisable(GL_MAP2_COLOR_4 + (GLenum)t);
    }
    glDisable(GL_AUTO_NORMAL);
}

/* Random set of enabled maps for one dimension; returns a description. */
static void setup_maps(int dims, int min_order, char *desc, size_t desc_size)
{
    disable_all();
    size_t len = 0;
    desc[0] = 0;
    const float u1 = next_float(-2.0f, 2.0f), u2 = u1 + (next_u32() & 1 ? 1.0f : -1.0f) * next_float(0.3f, 3.0f);
    const float v1 = next_float(-2.0f, 2.0f), v2 = v1 + (next_u32() & 1 ? 1.0f : -1.0f) * next_float(0.3f, 3.0f);
    for (int t = 0; t < 9; t++) {
        if (t < 7 && (next_u32() % 3) != 0)
            continue;
        if (t == 7 && (next_u32() & 1))   /* vertex 3 or vertex 4 (or both: 4 wins) */
            continue;
        const int uo = next_int(min_order, 8), vo = next_int(min_order, 8);
        /* each map has its own domain half of the time */
        const int own = next_u32() & 1;
        load_map(dims, t, uo, vo, own ? u1 + 0.5f : u1, own ? u2 - 0.25f : u2, v1, own ? v2 + 0.125f : v2,
                 (int)(next_u32() & 1));
        glEnable((dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4) + (GLenum)t);
        len += (size_t)snprintf(desc + len, desc_size - len, " t%d:%dx%d", t, uo, dims == 1 ? 1 : vo);
    }
    if (!glIsEnabled(dims == 1 ? GL_MAP1_VERTEX_3 : GL_MAP2_VERTEX_3) &&
        !glIsEnabled(dims == 1 ? GL_MAP1_VERTEX_4 : GL_MAP2_VERTEX_4)) {
        const int uo = next_int(min_order, 8), vo = next_int(min_order, 8);
        load_map(dims, 8, uo, vo, u1, u2, v1, v2, 0);
        glEnable(dims == 1 ? GL_MAP1_VERTEX_4 : GL_MAP2_VERTEX_4);
        snprintf(desc + len, desc_size - len, " t8:%dx%d", uo, vo);
    }
}

static void test_1d(int round)
{
    char desc[512], what[600];
    setup_maps(1, 1, desc, sizeof(desc));
    const int un = next_int(1, 12);
    const float g1 = next_float(-2.5f, 2.5f), g2 = next_float(-2.5f, 2.5f);
    if (next_u32() & 1) glMapGrid1f(un, g1, g2);
    else glMapGrid1d(un, g1, g2);
    const GLenum mode = (next_u32() & 1) ? GL_POINT : GL_LINE;
    const int i1 = next_int(-2, 3), i2 = next_int(i1, 14);
    reset_current(0.25f, 0.5f, 0.75f, 1.0f);
    begin_feedback();
    glEvalMesh1(mode, i1, i2);
    glBegin(GL_POINTS);
    for (int k = 0; k < 4; k++) {
        const float u = next_float(-3.0f, 3.0f);
        switch (k) {
        case 0: glEvalCoord1f(u); break;
        case 1: glEvalCoord1d(u); break;
        case 2: glEvalCoord1fv(&u); break;
        default: { const double d = u; glEvalCoord1dv(&d); } break;
        }
    }
    glEvalPoint1(next_int(-3, 15));
    glEnd();
    snprintf(what, sizeof(what), "1d round %d maps%s grid %d [%g %g] mesh %s %d..%d", round, desc, un, g1, g2,
             mode == GL_POINT ? "POINT" : "LINE", i1, i2);
    end_feedback(what);
}

static void test_2d(int round, int auto_normal)
{
    char desc[512], what[700];
    setup_maps(2, auto_normal ? 2 : 1, desc, sizeof(desc));
    if (auto_normal)
        glEnable(GL_AUTO_NORMAL);
    const int un = next_int(1, 8), vn = next_int(1, 8);
    const float g1 = next_float(-2.5f, 2.5f), g2 = next_float(-2.5f, 2.5f);
    const float h1 = next_float(-2.5f, 2.5f), h2 = next_float(-2.5f, 2.5f);
    if (next_u32() & 1) glMapGrid2f(un, g1, g2, vn, h1, h2);
    else glMapGrid2d(un, g1, g2, vn, h1, h2);
    const GLenum modes[3] = { GL_POINT, GL_LINE, GL_FILL };
    const GLenum mode = modes[next_u32() % 3];
    const int i1 = next_int(-1, 2), i2 = next_int(i1, 9), j1 = next_int(-1, 2), j2 = next_int(j1, 9);
    reset_current(0.75f, 0.5f, 0.25f, 0.5f);
    begin_feedback();
    glEvalMesh2(mode, i1, i2, j1, j2);
    glBegin(GL_POINTS);
    for (int k = 0; k < 4; k++) {
        const float uv[2] = { next_float(-3.0f, 3.0f), next_float(-3.0f, 3.0f) };
        const double duv[2] = { uv[0], uv[1] };
        switch (k) {
        case 0: glEvalCoord2f(uv[0], uv[1]); break;
        case 1: glEvalCoord2d(duv[0], duv[1]); break;
        case 2: glEvalCoord2fv(uv); break;
        default: glEvalCoord2dv(duv); break;
        }
    }
    glEvalPoint2(next_int(-2, 10), next_int(-2, 10));
    glEnd();
    snprintf(what, sizeof(what), "2d round %d auto_normal %d maps%s grid %dx%d [%g %g]x[%g %g] mesh %s %d..%d %d..%d",
             round, auto_normal, desc, un, vn, g1, g2, h1, h2,
             mode == GL_POINT ? "POINT" : mode == GL_LINE ? "LINE" : "FILL", i1, i2, j1, j2);
    end_feedback(what);
}

static void print_map_queries(void)
{
    static const GLenum queries[3] = { GL_COEFF, GL_ORDER, GL_DOMAIN };
    for (int dims = 1; dims <= 2; dims++)
        for (int t = 0; t < 9; t++)
            for (int q = 0; q < 3; q++) {
                const GLenum target = (dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4) + (GLenum)t;
                static GLfloat f[30 * 30 * 4 + 4];
                static GLdouble d[30 * 30 * 4 + 4];
                static GLint iv[30 * 30 * 4 + 4];
                memset(f, 0xcd, sizeof(f));
                memset(d, 0xcd, sizeof(d));
                memset(iv, 0xcd, sizeof(iv));
                glGetMapfv(target, queries[q], f);
                glGetMapdv(target, queries[q], d);
                glGetMapiv(target, queries[q], iv);
                printf("# glGetMap %04x %04x\n", target, queries[q]);
                int n = 0;
                while (n < 30 * 30 * 4 && fbits(f[n]) != 0xcdcdcdcdu) n++;
                printf("mapf:f");
                for (int i = 0; i < n; i++) printf(" %08x", fbits(f[i]));
                printf("\nmapd:d");
                for (int i = 0; i < n; i++) { uint64_t u; memcpy(&u, &d[i], 8); printf(" %016llx", (unsigned long long)u); }
                printf("\nmapi:i");
                for (int i = 0; i < n; i++) printf(" %08x", (uint32_t)iv[i]);
                printf("\nerr:e %x\n", glGetError());
                values_compared += 3 * n;
                cases++;
            }
}

static void print_state(const char *when)
{
    static const GLenum pnames[] = {
        GL_MAX_EVAL_ORDER, GL_AUTO_NORMAL, GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS, GL_MAP2_GRID_DOMAIN,
        GL_MAP2_GRID_SEGMENTS,
        GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
        GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
        GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
        GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
    };
    for (size_t p = 0; p < sizeof(pnames) / sizeof(pnames[0]); p++) {
        GLboolean b[4]; GLint iv[4]; GLfloat f[4]; GLdouble d[4];
        memset(b, 0xcd, sizeof(b)); memset(iv, 0xcd, sizeof(iv)); memset(f, 0xcd, sizeof(f)); memset(d, 0xcd, sizeof(d));
        glGetBooleanv(pnames[p], b);
        glGetIntegerv(pnames[p], iv);
        glGetFloatv(pnames[p], f);
        glGetDoublev(pnames[p], d);
        printf("# %s glGet %04x\nget:i", when, pnames[p]);
        for (int i = 0; i < 4; i++) printf(" %08x %08x", (uint32_t)b[i], (uint32_t)iv[i]);
        printf("\nget:f");
        for (int i = 0; i < 4; i++) printf(" %08x", fbits(f[i]));
        printf("\nget:d");
        for (int i = 0; i < 4; i++) { uint64_t u; memcpy(&u, &d[i], 8); printf(" %016llx", (unsigned long long)u); }
        printf("\nisen:i %08x\nerr:e %x\n", (uint32_t)glIsEnabled(pnames[p]), glGetError());
        cases++;
    }
}

static void test_errors(void)
{
    static const float pts[64] = { 0.5f, 0.25f, 0.125f, 1, 0.75f, -0.5f, 0.0f, 1, 0.1f, 0.2f, 0.3f, 1, 0.4f, 0.5f, 0.6f, 1 };
    static const double dpts[64] = { 0.5, 0.25, 0.125, 1, 0.75, -0.5, 0.0, 1 };
#define ERR(call) do { call; printf("# %s\nerr:e %x\n", #call, glGetError()); cases++; } while (0)
    ERR(glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 2, pts));
    ERR(glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, pts));
    ERR(glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 31, pts));
    ERR(glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 2, pts));
    ERR(glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap1f(GL_TEXTURE_2D, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap1f(GL_TEXTURE_2D, 1.0f, 1.0f, 3, 2, pts));
    ERR(glMap1f(GL_TEXTURE_2D, 0.0f, 1.0f, 0, 2, pts));
    ERR(glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, NULL));
    ERR(glMap1d(GL_MAP1_TEXTURE_COORD_1, 2.0, 2.0, 1, 2, dpts));
    ERR(glMap1d(GL_MAP1_TEXTURE_COORD_1, 0.0, 2.0, 1, 2, dpts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 1.0f, 1.0f, 3, 2, pts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 0.0f, 6, 2, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 0, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 31, pts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 2, 2, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 2, 2, pts));
    ERR(glMap2f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMap2d(GL_MAP2_INDEX, 0.0, 1.0, 2, 2, 0.0, 1.0, 1, 2, dpts));
    ERR(glMapGrid1f(0, 0.0f, 1.0f));
    ERR(glMapGrid1d(-1, 0.0, 1.0));
    ERR(glMapGrid2f(0, 0.0f, 1.0f, 2, 0.0f, 1.0f));
    ERR(glMapGrid2f(2, 0.0f, 1.0f, 0, 0.0f, 1.0f));
    ERR(glMapGrid2d(3, 0.5, 0.5, 2, 1.0, 1.0));   /* an empty domain is accepted */
    ERR(glEvalMesh1(GL_FILL, 0, 2));
    ERR(glEvalMesh1(GL_LINE_STRIP, 0, 2));
    ERR(glEvalMesh2(GL_POLYGON, 0, 2, 0, 2));
    ERR(glEnable(GL_MAP1_VERTEX_3 + 0x10));
    {
        GLfloat f[4] = { 0 };
        ERR(glGetMapfv(GL_TEXTURE_2D, GL_COEFF, f));
        ERR(glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, f));
        ERR(glGetMapiv(GL_MAP2_INDEX, GL_ORDER, (GLint *)f));
    }
    glBegin(GL_POINTS);
    ERR(glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, pts));
    ERR(glMapGrid1f(2, 0.0f, 1.0f));
    ERR(glEvalMesh1(GL_POINT, 0, 2));
    ERR(glEvalCoord1f(0.5f));
    ERR(glEvalPoint1(1));
    glEnd();
    ERR((void)0);
#undef ERR
}

int main(void)
{
    static GLubyte color[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, color, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    print_state("initial");
    print_map_queries();

    /* Before any glMapGrid: the grid step is whatever the context starts with. */
    {
        static const float line[6] = { -0.5f, -0.5f, 0.0f, 0.5f, 0.25f, 0.5f };
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, line);
        glEnable(GL_MAP1_VERTEX_3);
        begin_feedback();
        glEvalMesh1(GL_POINT, 0, 3);
        glBegin(GL_POINTS);
        glEvalPoint1(1);
        glEnd();
        end_feedback("EvalMesh1 and EvalPoint1 before glMapGrid1");
        static const float quad[12] = { -0.5f, -0.5f, 0, 0.5f, -0.5f, 0, -0.5f, 0.5f, 0, 0.5f, 0.5f, 0.5f };
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, quad);
        glEnable(GL_MAP2_VERTEX_3);
        begin_feedback();
        glEvalMesh2(GL_FILL, 0, 2, 0, 2);
        end_feedback("EvalMesh2 before glMapGrid2");
        /* Evaluation without a vertex map: nothing at all. */
        disable_all();
        glEnable(GL_MAP1_COLOR_4);
        begin_feedback();
        glEvalMesh1(GL_LINE, 0, 3);
        glBegin(GL_POINTS);
        glEvalCoord1f(0.5f);
        glEnd();
        end_feedback("colour map only");
    }

    for (int round = 0; round < 120; round++)
        test_1d(round);
    for (int round = 0; round < 120; round++)
        test_2d(round, 0);
    for (int round = 0; round < 120; round++)
        test_2d(round, 1);

    /* A display list holding maps and meshes plays back like immediate calls. */
    {
        char desc[512];
        reset_current(0.5f, 0.5f, 0.5f, 1.0f);
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        setup_maps(2, 2, desc, sizeof(desc));
        glMapGrid2f(5, 0.0f, 1.0f, 4, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 5, 0, 4);
        glEvalMesh2(GL_LINE, 1, 3, 0, 2);
        glEndList();
        begin_feedback();
        glCallList(list);
        end_feedback("display list: maps, grid and meshes");
    }

    print_state("final");
    print_map_queries();
    test_errors();
    printf("summary %ld evaluator feedback/query values, bit for bit,\n", values_compared);
    printf("cases %d\n", cases);
    OSMesaDestroyContext(ctx);
    return 0;
}
