/*
 * glu_nurbs_eval.c — checks mygl's NURBS evaluation and trimming (mygl only; the tessellation is our
 * own, so there is nothing to compare with Mesa): a cubic Bezier curve against Bernstein
 * polynomials, a rational quadratic quarter circle, a planar patch with and without a square hole
 * trimmed out (area and normals of the triangles), and a render through the OSMesa context with
 * quadrics and NURBS in renderer mode (no GL error, pixels drawn).
 */
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int failures;
#define CHECK(cond, ...) do { if (!(cond)) { failures++; printf("FAIL: " __VA_ARGS__); printf("\n"); } } while (0)

static float pts[20000][3], nrm[20000][3];
static int npts, nnrm;
static GLenum prim[1000];
static int nprim;
static void GLAPIENTRY cb_begin(GLenum m) { prim[nprim++ % 1000] = m; }
static void GLAPIENTRY cb_vertex(GLfloat *v) { if (npts < 20000) { pts[npts][0] = v[0]; pts[npts][1] = v[1]; pts[npts][2] = v[2]; npts++; } }
static void GLAPIENTRY cb_normal(GLfloat *v) { if (nnrm < 20000) { nrm[nnrm][0] = v[0]; nrm[nnrm][1] = v[1]; nrm[nnrm][2] = v[2]; nnrm++; } }
static void GLAPIENTRY cb_end(void) {}
static int nerrors;
static void GLAPIENTRY cb_error(GLenum e) { nerrors++; printf("nurbs error %u\n", e); }

static GLUnurbs *tess_renderer(void)
{
    GLUnurbs *n = gluNewNurbsRenderer();
    gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsCallback(n, GLU_NURBS_BEGIN, (_GLUfuncptr)cb_begin);
    gluNurbsCallback(n, GLU_NURBS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluNurbsCallback(n, GLU_NURBS_NORMAL, (_GLUfuncptr)cb_normal);
    gluNurbsCallback(n, GLU_NURBS_END, (_GLUfuncptr)cb_end);
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)cb_error);
    npts = nnrm = nprim = 0;
    return n;
}

static double tri_area_sum(void)
{
    double a = 0;
    for (int i = 0; i + 2 < npts; i += 3)
        a += 0.5 * ((pts[i + 1][0] - pts[i][0]) * (pts[i + 2][1] - pts[i][1]) -
                    (pts[i + 1][1] - pts[i][1]) * (pts[i + 2][0] - pts[i][0]));
    return a;
}

int main(void)
{
    /* cubic Bezier */
    GLUnurbs *n = tess_renderer();
    gluNurbsProperty(n, GLU_U_STEP, 10);
    float knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    float ctl[12] = { 0, 0, 0, 1, 2, 0, 3, -1, 1, 4, 0, 0 };
    gluBeginCurve(n);
    gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_VERTEX_3);
    gluEndCurve(n);
    CHECK(nprim == 1 && prim[0] == GL_LINE_STRIP, "curve primitive");
    CHECK(npts == 11, "curve samples %d", npts);
    for (int i = 0; i < npts; i++) {
        const double t = i / 10.0, b[4] = { (1 - t) * (1 - t) * (1 - t), 3 * t * (1 - t) * (1 - t), 3 * t * t * (1 - t), t * t * t };
        for (int c = 0; c < 3; c++) {
            const double want = b[0] * ctl[c] + b[1] * ctl[3 + c] + b[2] * ctl[6 + c] + b[3] * ctl[9 + c];
            CHECK(fabs(pts[i][c] - want) < 1e-5, "bezier sample %d coord %d: %g vs %g", i, c, pts[i][c], want);
        }
    }
    gluDeleteNurbsRenderer(n);

    /* rational quarter circle */
    n = tess_renderer();
    gluNurbsProperty(n, GLU_U_STEP, 16);
    const float w = (float)(sqrt(2.0) / 2);
    float k3[6] = { 0, 0, 0, 1, 1, 1 }, circ[12] = { 1, 0, 0, 1, w, w, 0, w, 0, 1, 0, 1 };
    gluBeginCurve(n);
    gluNurbsCurve(n, 6, k3, 4, circ, 3, GL_MAP1_VERTEX_4);
    gluEndCurve(n);
    CHECK(npts == 17, "circle samples %d", npts);
    for (int i = 0; i < npts; i++)
        CHECK(fabs(hypot(pts[i][0], pts[i][1]) - 1) < 1e-5, "circle sample %d off the circle", i);
    gluDeleteNurbsRenderer(n);

    /* planar patch x = u, y = v, untrimmed then with a square hole */
    float k2[4] = { 0, 0, 1, 1 };
    float patch[12] = { 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0 }; /* [s][t]: sStride 6, tStride 3 */
    for (int trimmed = 0; trimmed < 2; trimmed++) {
        n = tess_renderer();
        gluNurbsProperty(n, GLU_U_STEP, 7);
        gluNurbsProperty(n, GLU_V_STEP, 5);
        gluBeginSurface(n);
        gluNurbsSurface(n, 4, k2, 4, k2, 6, 3, patch, 2, 2, GL_MAP2_VERTEX_3);
        if (trimmed) {
            float outer[10] = { 0, 0, 1, 0, 1, 1, 0, 1, 0, 0 };
            float hole[10] = { 0.25f, 0.25f, 0.25f, 0.75f, 0.75f, 0.75f, 0.75f, 0.25f, 0.25f, 0.25f };
            gluBeginTrim(n);
            gluPwlCurve(n, 5, outer, 2, GLU_MAP1_TRIM_2);
            gluEndTrim(n);
            gluBeginTrim(n);
            gluPwlCurve(n, 5, hole, 2, GLU_MAP1_TRIM_2);
            gluEndTrim(n);
        }
        gluEndSurface(n);
        if (!trimmed) {
            CHECK(nprim == 5 && prim[0] == GL_QUAD_STRIP, "untrimmed strips %d", nprim);
            CHECK(npts == 5 * 16, "untrimmed vertices %d", npts);
        } else {
            CHECK(nprim == 1 && prim[0] == GL_TRIANGLES, "trimmed primitive");
            const double a = tri_area_sum();
            CHECK(fabs(a - 0.75) < 1e-6, "trimmed area %.9g, want 0.75", a);
            for (int i = 0; i < npts; i++)
                CHECK(!(pts[i][0] > 0.25 + 1e-6 && pts[i][0] < 0.75 - 1e-6 && pts[i][1] > 0.25 + 1e-6 && pts[i][1] < 0.75 - 1e-6),
                      "vertex %d inside the hole", i);
        }
        CHECK(nnrm == npts, "normals %d for %d vertices", nnrm, npts);
        for (int i = 0; i < nnrm; i++)
            CHECK(fabs(nrm[i][2] - 1) < 1e-5, "normal %d not +z", i);
        gluDeleteNurbsRenderer(n);
    }
    CHECK(nerrors == 0, "%d NURBS errors", nerrors);

    /* renderer mode and quadrics through the library's own GL */
    static unsigned char buf[32 * 32 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32), "context");
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, 1, 0, 1);
    glColor4f(1, 1, 1, 1);
    n = gluNewNurbsRenderer();
    gluBeginSurface(n);
    gluNurbsSurface(n, 4, k2, 4, k2, 6, 3, patch, 2, 2, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
    glFinish();
    int lit = 0;
    for (int i = 0; i < 32 * 32; i++)
        lit += buf[4 * i] != 0;
    CHECK(lit == 32 * 32, "NURBS patch covers %d of 1024 pixels", lit);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    GLUquadric *q = gluNewQuadric();
    gluDisk(q, 0, 0.5, 16, 2);
    gluDeleteQuadric(q);
    glFinish();
    lit = 0;
    for (int i = 0; i < 32 * 32; i++)
        lit += buf[4 * i] != 0;
    CHECK(lit > 100 && lit < 300, "disk covers %d pixels", lit);
    CHECK(glGetError() == GL_NO_ERROR, "GL error");
    OSMesaDestroyContext(ctx);
    if (failures)
        printf("%d failures\n", failures);
    else
        printf("NURBS evaluation, trimming and rendering: all checks passed\n");
    return failures != 0;
}
