/*
 * glu_tess_winding.c — unit tests of the tessellator's winding rules (mygl only): for contours with
 * known winding numbers, the area of the output triangles (filled and edge-flag modes) and of the
 * boundary-only loops must equal the area the rule selects.
 */
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>

static int failures;
static GLenum mode;
static const double *prim[4096];
static int prim_n, loop_first;
static double area, loop_area;

static double tri(const double *a, const double *b, const double *c)
{
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}
static void GLAPIENTRY cb_begin(GLenum m) { mode = m; prim_n = 0; }
static void GLAPIENTRY cb_vertex(void *d)
{
    prim[prim_n++] = d;
    if (mode == GL_TRIANGLES && prim_n % 3 == 0) area += tri(prim[prim_n - 3], prim[prim_n - 2], prim[prim_n - 1]);
    if (mode == GL_TRIANGLE_FAN && prim_n >= 3) area += tri(prim[0], prim[prim_n - 2], prim[prim_n - 1]);
    if (mode == GL_TRIANGLE_STRIP && prim_n >= 3)
        area += (prim_n % 2 ? 1 : -1) * tri(prim[prim_n - 3], prim[prim_n - 2], prim[prim_n - 1]);
}
static void GLAPIENTRY cb_end(void)
{
    if (mode == GL_LINE_LOOP)
        for (int i = 0; i < prim_n; i++) {
            const double *p = prim[i], *q = prim[(i + 1) % prim_n];
            loop_area += 0.5 * (p[0] * q[1] - q[0] * p[1]);
        }
    (void)loop_first;
}
static void GLAPIENTRY cb_edge(GLboolean f) { (void)f; }
static double pool[4096][3];
static int pool_n;
static void GLAPIENTRY cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d; (void)w;
    double *p = pool[pool_n++];
    p[0] = c[0]; p[1] = c[1]; p[2] = c[2];
    *out = p;
}

struct contour { int n; double xy[16][2]; };

static void check(const char *name, const struct contour *c, int nc, GLenum rule, double want)
{
    for (int variant = 0; variant < 3; variant++) {
        GLUtesselator *t = gluNewTess();
        gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
        gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
        gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
        gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
        if (variant == 1)
            gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)cb_edge);
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
        gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, variant == 2);
        gluTessNormal(t, 0, 0, 1);
        area = loop_area = 0;
        pool_n = 0;
        gluTessBeginPolygon(t, NULL);
        for (int k = 0; k < nc; k++) {
            gluTessBeginContour(t);
            for (int i = 0; i < c[k].n; i++) {
                double *p = pool[pool_n++];
                p[0] = c[k].xy[i][0]; p[1] = c[k].xy[i][1]; p[2] = 0;
                gluTessVertex(t, p, p);
            }
            gluTessEndContour(t);
        }
        gluTessEndPolygon(t);
        gluDeleteTess(t);
        const double got = variant == 2 ? loop_area : area;
        if (fabs(got - want) > 1e-9 * (1 + fabs(want))) {
            failures++;
            printf("FAIL %s rule %u variant %d: area %.12g, want %.12g\n", name, rule, variant, got, want);
        }
    }
}

int main(void)
{
    const GLenum ODD = GLU_TESS_WINDING_ODD, NZ = GLU_TESS_WINDING_NONZERO, POS = GLU_TESS_WINDING_POSITIVE,
                 NEG = GLU_TESS_WINDING_NEGATIVE, GEQ2 = GLU_TESS_WINDING_ABS_GEQ_TWO;
    /* two overlapping counter-clockwise squares: windings 1 and 2 (overlap 4) */
    const struct contour ab[2] = { { 4, { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 } } },
                                   { 4, { { 2, 2 }, { 6, 2 }, { 6, 6 }, { 2, 6 } } } };
    check("ccw+ccw", ab, 2, ODD, 24); check("ccw+ccw", ab, 2, NZ, 28); check("ccw+ccw", ab, 2, POS, 28);
    check("ccw+ccw", ab, 2, NEG, 0); check("ccw+ccw", ab, 2, GEQ2, 4);
    /* the second one clockwise: windings +1, -1 and 0 in the overlap */
    const struct contour ac[2] = { ab[0], { 4, { { 2, 2 }, { 2, 6 }, { 6, 6 }, { 6, 2 } } } };
    check("ccw+cw", ac, 2, ODD, 24); check("ccw+cw", ac, 2, NZ, 24); check("ccw+cw", ac, 2, POS, 12);
    check("ccw+cw", ac, 2, NEG, 12); check("ccw+cw", ac, 2, GEQ2, 0);
    /* nested counter-clockwise squares: windings 1, 2, 3 */
    const struct contour nest[3] = { { 4, { { 0, 0 }, { 6, 0 }, { 6, 6 }, { 0, 6 } } },
                                     { 4, { { 1, 1 }, { 5, 1 }, { 5, 5 }, { 1, 5 } } },
                                     { 4, { { 2, 2 }, { 4, 2 }, { 4, 4 }, { 2, 4 } } } };
    check("nested", nest, 3, ODD, 24); check("nested", nest, 3, NZ, 36); check("nested", nest, 3, POS, 36);
    check("nested", nest, 3, NEG, 0); check("nested", nest, 3, GEQ2, 16);
    /* a clockwise square with a counter-clockwise hole: windings -1 and 0 */
    const struct contour hole[2] = { { 4, { { 0, 0 }, { 0, 6 }, { 6, 6 }, { 6, 0 } } },
                                     { 4, { { 2, 2 }, { 4, 2 }, { 4, 4 }, { 2, 4 } } } };
    check("cw with hole", hole, 2, ODD, 32); check("cw with hole", hole, 2, NZ, 32);
    check("cw with hole", hole, 2, POS, 0); check("cw with hole", hole, 2, NEG, 32);
    /* pentagram {5/2}: the centre pentagon has winding 2 */
    struct contour star = { 5, { { 0 } } };
    double pent_r = 0, outer[5][2];
    for (int i = 0; i < 5; i++) {
        const double a = 2 * 3.14159265358979323846 * ((2 * i) % 5) / 5 + 0.3;
        star.xy[i][0] = outer[i][0] = 10 * cos(a);
        star.xy[i][1] = outer[i][1] = 10 * sin(a);
    }
    /* inner pentagon radius: r cos(2pi/5) / cos(pi/5) */
    pent_r = 10 * cos(2 * 3.14159265358979323846 / 5) / cos(3.14159265358979323846 / 5);
    const double pent_area = 2.5 * pent_r * pent_r * sin(2 * 3.14159265358979323846 / 5);
    /* the star's area: ten triangles (centre, tip, inner corner) of 0.5 R r sin(pi/5) */
    const double outer_area = 5 * 10 * pent_r * sin(3.14159265358979323846 / 5);
    const double points = outer_area - pent_area;
    check("pentagram", &star, 1, ODD, points); check("pentagram", &star, 1, NZ, outer_area);
    check("pentagram", &star, 1, GEQ2, pent_area); check("pentagram", &star, 1, NEG, 0);
    (void)outer;
    if (failures)
        printf("%d failures\n", failures);
    else
        printf("winding rules: all areas as expected (filled, edge-flag and boundary-only)\n");
    return failures != 0;
}
