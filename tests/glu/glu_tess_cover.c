/*
 * glu_tess_cover.c — tessellates hand-made and pseudo-random polygons (concave, holes, stars,
 * self-intersections, shared vertices and edges, duplicates) under every winding rule, in filled,
 * edge-flag and boundary-only modes, and prints the coverage of the result sampled on a 96 x 96 grid
 * (the number of output triangles covering each sample; boundary loops are sampled even-odd).
 * Built against Mesa's libGLU and libmygl: the coverage must be identical (triangle order and shape
 * may differ), and no sample may be covered twice.  The program also logs the tessellator's API
 * behaviour (errors, properties), which must match too.
 */
#include <GL/glu.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GRID 96
#define MAXV 200000

static double pool[MAXV][3];
static int pool_n;
static double *newv(double x, double y, double z)
{
    if (pool_n >= MAXV) { fprintf(stderr, "pool full\n"); exit(3); }
    pool[pool_n][0] = x; pool[pool_n][1] = y; pool[pool_n][2] = z;
    return pool[pool_n++];
}

/* triangle assembly from GL_TRIANGLES / FAN / STRIP and boundary loops */
static GLenum mode;
static const double *prim[4096 * 16];
static int prim_n;
static const double *(*tris)[3];
static int tri_n, tri_cap;
static const double *loops[65536];
static int loop_start[4096], loop_count, loop_vn;
static int errors_seen[16], nerr;

static void add_tri(const double *a, const double *b, const double *c)
{
    if (tri_n == tri_cap) {
        tri_cap = tri_cap ? tri_cap * 2 : 1024;
        tris = realloc(tris, (size_t)tri_cap * sizeof(*tris));
    }
    tris[tri_n][0] = a; tris[tri_n][1] = b; tris[tri_n][2] = c;
    tri_n++;
}

static void GLAPIENTRY cb_begin(GLenum m) { mode = m; prim_n = 0; if (m == GL_LINE_LOOP) loop_start[loop_count++] = loop_vn; }
static void GLAPIENTRY cb_vertex(void *d)
{
    const double *v = d;
    if (mode == GL_LINE_LOOP) { loops[loop_vn++] = v; return; }
    prim[prim_n++] = v;
    if (mode == GL_TRIANGLES && prim_n % 3 == 0) add_tri(prim[prim_n - 3], prim[prim_n - 2], prim[prim_n - 1]);
    if (mode == GL_TRIANGLE_FAN && prim_n >= 3) add_tri(prim[0], prim[prim_n - 2], prim[prim_n - 1]);
    if (mode == GL_TRIANGLE_STRIP && prim_n >= 3) add_tri(prim[prim_n - 3], prim[prim_n - 2], prim[prim_n - 1]);
}
static void GLAPIENTRY cb_end(void) {}
static void GLAPIENTRY cb_error(GLenum e) { printf("tess error %u\n", e); }
static void GLAPIENTRY cb_error_silent(GLenum e) { if (nerr < 16) errors_seen[nerr++] = (int)e; }
static void GLAPIENTRY cb_edge(GLboolean f) { (void)f; }
static void GLAPIENTRY cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d; (void)w;
    *out = newv(c[0], c[1], c[2]);
}

/* different odd offsets in x and y keep samples off the lines through the (often integer) vertices */
static double sample_x(int i) { return (i + 0.5) * (64.0 / GRID) + 0.0012345; }
static double sample_y(int j) { return (j + 0.5) * (64.0 / GRID) + 0.0031416; }

static int tri_covers(const double *a, const double *b, const double *c, double x, double y)
{
    const double d1 = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    const double d2 = (c[0] - b[0]) * (y - b[1]) - (c[1] - b[1]) * (x - b[0]);
    const double d3 = (a[0] - c[0]) * (y - c[1]) - (a[1] - c[1]) * (x - c[0]);
    return (d1 > 0 && d2 > 0 && d3 > 0) || (d1 < 0 && d2 < 0 && d3 < 0);
}

static int loops_cover(double x, double y)
{
    int in = 0;
    for (int l = 0; l < loop_count; l++) {
        const int a = loop_start[l], b = l + 1 < loop_count ? loop_start[l + 1] : loop_vn;
        for (int i = a; i < b; i++) {
            const double *p = loops[i], *q = loops[i + 1 < b ? i + 1 : a];
            if ((p[1] > y) != (q[1] > y) && p[0] + (y - p[1]) * (q[0] - p[0]) / (q[1] - p[1]) > x)
                in = !in;
        }
    }
    return in;
}

struct polygon {
    int ncont;
    int len[8];
    double pts[8][64][2];
};

static void print_coverage(int boundary)
{
    static unsigned char count[GRID][GRID];
    memset(count, 0, sizeof count);
    if (boundary) {
        for (int j = 0; j < GRID; j++)
            for (int i = 0; i < GRID; i++)
                count[j][i] = (unsigned char)loops_cover(sample_x(i), sample_y(j));
    } else {
        for (int t = 0; t < tri_n; t++) {
            const double *a = tris[t][0], *b = tris[t][1], *c = tris[t][2];
            double lo[2], hi[2];
            for (int k = 0; k < 2; k++) {
                lo[k] = a[k] < b[k] ? a[k] : b[k]; lo[k] = c[k] < lo[k] ? c[k] : lo[k];
                hi[k] = a[k] > b[k] ? a[k] : b[k]; hi[k] = c[k] > hi[k] ? c[k] : hi[k];
            }
            for (int j = 0; j < GRID; j++) {
                const double y = sample_y(j);
                if (y < lo[1] || y > hi[1]) continue;
                for (int i = 0; i < GRID; i++) {
                    const double x = sample_x(i);
                    if (x < lo[0] || x > hi[0]) continue;
                    if (tri_covers(a, b, c, x, y) && count[j][i] < 9) count[j][i]++;
                }
            }
        }
    }
    char row[GRID + 1];
    for (int j = 0; j < GRID; j++) {
        for (int i = 0; i < GRID; i++)
            row[i] = (char)('0' + count[j][i]);
        row[GRID] = 0;
        printf("%s\n", row);
    }
}

static void run(GLUtesselator *t, const struct polygon *p, GLenum rule, int variant, const double *normal)
{
    tri_n = 0; loop_count = 0; loop_vn = 0; nerr = 0;
    pool_n = 0;
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, variant == 2);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, variant == 1 ? (_GLUfuncptr)cb_edge : NULL);
    gluTessNormal(t, normal ? normal[0] : 0, normal ? normal[1] : 0, normal ? normal[2] : 0);
    gluTessBeginPolygon(t, NULL);
    for (int c = 0; c < p->ncont; c++) {
        gluTessBeginContour(t);
        for (int k = 0; k < p->len[c]; k++) {
            double *v = newv(p->pts[c][k][0], p->pts[c][k][1], 0);
            gluTessVertex(t, v, v);
        }
        gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
    printf("# rule %u variant %d errors %d\n", rule, variant, nerr);
    print_coverage(variant == 2);
}

static uint32_t rng = 987654321u;
static double rnd(double lo, double hi)
{
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * ((double)(rng >> 8) / (1 << 24));
}

static void add_contour(struct polygon *p, const double (*xy)[2], int n)
{
    p->len[p->ncont] = n;
    memcpy(p->pts[p->ncont], xy, (size_t)n * sizeof(*xy));
    p->ncont++;
}

static void api_checks(void)
{
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    GLdouble v = -1;
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &v); printf("winding %g\n", v);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &v); printf("boundary %g\n", v);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &v); printf("tolerance %g\n", v);
    gluGetTessProperty(t, GLU_TESS_BEGIN, &v); printf("bad get %g\n", v);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.5);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 1.5);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NEGATIVE);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 100130.5);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 7); /* GLU 9.0.2: sets boundary-only */
    gluTessProperty(t, GLU_TESS_BEGIN, 1);
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &v); printf("winding %g\n", v);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &v); printf("boundary %g\n", v);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &v); printf("tolerance %g\n", v);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessCallback(t, 12345, NULL);
    /* misplaced calls */
    double a[3] = { 0, 0, 0 }, b[3] = { 10, 0, 0 }, c[3] = { 0, 10, 0 }, big[3] = { 1e200, 0, 0 };
    printf("vertex outside polygon\n");
    gluTessVertex(t, a, a);
    gluTessVertex(t, b, b);
    gluTessVertex(t, c, c);
    printf("end polygon inside contour\n");
    gluTessEndPolygon(t);
    printf("begin polygon twice\n");
    gluTessBeginPolygon(t, NULL);
    gluTessBeginPolygon(t, NULL);
    printf("end contour without begin\n");
    gluTessEndContour(t);
    printf("too large\n");
    gluTessBeginContour(t);
    gluTessVertex(t, big, big);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("begin contour outside polygon\n");
    gluTessBeginContour(t);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("delete inside polygon\n");
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    gluDeleteTess(t);
    printf("api done\n");
}

static int data_calls;
static void *expect_poly = (void *)0x1234;
static void GLAPIENTRY d_begin(GLenum m, void *pd) { data_calls += pd == expect_poly; (void)m; }
static void GLAPIENTRY d_vertex(void *v, void *pd) { data_calls += pd == expect_poly; (void)v; }
static void GLAPIENTRY d_end(void *pd) { data_calls += pd == expect_poly; }
static void GLAPIENTRY d_error(GLenum e, void *pd) { printf("data error %u %d\n", e, pd == expect_poly); }
static void GLAPIENTRY plain_begin(GLenum m) { (void)m; printf("plain begin called\n"); }

static void data_checks(void)
{
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)plain_begin); /* the _DATA one takes precedence */
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)d_begin);
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)d_vertex);
    gluTessCallback(t, GLU_TESS_END_DATA, (_GLUfuncptr)d_end);
    gluTessCallback(t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)d_error);
    double q[4][3] = { { 0, 0, 0 }, { 4, 0, 0 }, { 4, 4, 0 }, { 0, 4, 0 } };
    gluTessBeginPolygon(t, expect_poly);
    gluTessBeginContour(t);
    for (int i = 0; i < 4; i++) gluTessVertex(t, q[i], q[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("data calls ok: %d\n", data_calls > 0);
    /* a self-intersecting polygon without a combine callback */
    double bow[4][3] = { { 0, 0, 0 }, { 4, 4, 0 }, { 4, 0, 0 }, { 0, 4, 0 } };
    data_calls = 0;
    gluTessBeginPolygon(t, expect_poly);
    gluTessBeginContour(t);
    for (int i = 0; i < 4; i++) gluTessVertex(t, bow[i], bow[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("output without combine: %d\n", data_calls > 0);
    /* GLU 1.0 interface */
    gluBeginPolygon(t);
    for (int i = 0; i < 4; i++) gluTessVertex(t, q[i], q[i]);
    gluNextContour(t, GLU_INTERIOR);
    gluEndPolygon(t);
    gluDeleteTess(t);
}

int main(void)
{
    api_checks();
    data_checks();
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error_silent);

    static struct polygon polys[200];
    int np = 0;
    /* hand-made */
    { static const double sq[4][2] = { { 8, 8 }, { 56, 8 }, { 56, 56 }, { 8, 56 } };
      static const double hole[4][2] = { { 20, 20 }, { 20, 44 }, { 44, 44 }, { 44, 20 } };
      static const double hole_ccw[4][2] = { { 20, 20 }, { 44, 20 }, { 44, 44 }, { 20, 44 } };
      static const double island[4][2] = { { 28, 28 }, { 36, 28 }, { 36, 36 }, { 28, 36 } };
      struct polygon *p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, hole, 4);
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, hole_ccw, 4);
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, hole, 4); add_contour(p, island, 4);
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, hole_ccw, 4); add_contour(p, island, 4);
      /* two squares overlapping, sharing an edge, touching at a corner */
      static const double s2[4][2] = { { 30, 30 }, { 60, 30 }, { 60, 60 }, { 30, 60 } };
      static const double s3[4][2] = { { 56, 8 }, { 62, 8 }, { 62, 30 }, { 56, 30 } };
      static const double s4[4][2] = { { 56, 56 }, { 62, 56 }, { 62, 62 }, { 56, 62 } };
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, s2, 4);
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, s3, 4);
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, s4, 4);
      /* the same square twice (winding 2) */
      p = &polys[np++]; add_contour(p, sq, 4); add_contour(p, sq, 4);
      /* concave comb */
      static const double comb[10][2] = { { 4, 4 }, { 60, 4 }, { 60, 60 }, { 50, 60 }, { 50, 14 },
                                          { 36, 14 }, { 36, 60 }, { 24, 60 }, { 24, 14 }, { 4, 14 } };
      p = &polys[np++]; add_contour(p, comb, 10);
      /* bow tie and a figure with a vertex visited twice */
      static const double bow[4][2] = { { 4, 4 }, { 60, 60 }, { 60, 4 }, { 4, 60 } };
      p = &polys[np++]; add_contour(p, bow, 4);
      static const double pinch[6][2] = { { 4, 4 }, { 32, 32 }, { 60, 4 }, { 60, 60 }, { 32, 32 }, { 4, 60 } };
      p = &polys[np++]; add_contour(p, pinch, 6);
      /* duplicated consecutive vertices and a spike */
      static const double dup[7][2] = { { 4, 4 }, { 4, 4 }, { 60, 4 }, { 60, 60 }, { 40, 60 }, { 40, 70 }, { 40, 60 } };
      p = &polys[np++]; add_contour(p, dup, 7);
      /* collinear overlapping edges going back and forth */
      static const double over[6][2] = { { 4, 30 }, { 60, 30 }, { 60, 50 }, { 20, 30 }, { 40, 30 }, { 30, 10 } };
      p = &polys[np++]; add_contour(p, over, 6);
    }
    /* star polygons {n/k} */
    for (int n = 5; n <= 13; n += 2)
        for (int k = 2; k < n / 2 + 1; k++) {
            struct polygon *p = &polys[np++];
            double pts[64][2];
            for (int i = 0; i < n; i++) {
                const double a = 2 * 3.14159265358979323846 * ((i * k) % n) / n + 0.1;
                pts[i][0] = 32 + 27 * __builtin_cos(a);
                pts[i][1] = 32 + 27 * __builtin_sin(a);
            }
            add_contour(p, pts, n);
        }
    /* random polygons: 1-3 contours of 3-14 vertices, then 1-5 contours of 3-42 */
    while (np < 150) {
        struct polygon *p = &polys[np++];
        const int big = np > 120;
        const int nc = 1 + (int)rnd(0, big ? 5 : 3);
        for (int c = 0; c < nc; c++) {
            double pts[64][2];
            const int n = 3 + (int)rnd(0, big ? 40 : 12);
            for (int i = 0; i < n; i++) {
                pts[i][0] = rnd(2, 62);
                pts[i][1] = rnd(2, 62);
                if (np % 4 == 0) { pts[i][0] = (int)pts[i][0]; pts[i][1] = (int)pts[i][1]; } /* grid: degeneracies */
            }
            add_contour(p, pts, n);
        }
    }
    static const GLenum rules[] = { GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                    GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO };
    const double down[3] = { 0, 0, -1 };
    for (int i = 0; i < np; i++) {
        printf("## polygon %d\n", i);
        for (int r = 0; r < 5; r++) {
            run(t, &polys[i], rules[r], 0, NULL);
            if (i % 3 == 0)
                run(t, &polys[i], rules[r], 1, NULL);
            if (i % 3 == 1)
                run(t, &polys[i], rules[r], 2, NULL);
            if (i % 5 == 2)
                run(t, &polys[i], rules[r], 0, down);
        }
    }
    gluDeleteTess(t);
    return 0;
}
