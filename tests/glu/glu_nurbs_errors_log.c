/*
 * glu_nurbs_errors_log.c — NURBS property defaults, property validation and the error codes of
 * misuse cases, each case on a fresh renderer (GLU 9.0.2 keeps odd state after some errors).
 * Built against Mesa's libGLU and libmygl; the logs must match.
 */
#include <GL/glu.h>
#include <stdio.h>
#include <string.h>

static void GLAPIENTRY err(GLenum e) { printf("  error %u\n", e); }

static float knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 }, ctl[12] = { 0, 0, 0, 1, 1, 0, 2, -1, 0, 3, 0, 0 };
static float dec[8] = { 0, 0, 0, 0, 1, 0.5f, 1, 1 }, flat[8] = { 0 }, mult[8] = { 0, 0, 0, 0, 0, 1, 1, 1 };
static float sk[8] = { 0, 0, 0, 0, 1, 1, 1, 1 }, sctl[48];
static float pwl[10] = { 0, 0, 1, 0, 1, 1, 0, 1, 0, 0 };

static GLUnurbs *fresh(const char *label)
{
    printf("%s\n", label);
    GLUnurbs *n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)err);
    gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR); /* no GL calls */
    /* no GL context here: GLU 9.0.2 would read garbage matrices (and hang or crash) if it loaded them */
    if (strcmp(label, "properties") != 0) {
        static const GLfloat id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        static const GLint view[4] = { 0, 0, 100, 100 };
        gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, 0);
        gluLoadSamplingMatrices(n, id, id, view);
    }
    return n;
}

#define CASE(label, ...) do { GLUnurbs *n = fresh(label); __VA_ARGS__; gluDeleteNurbsRenderer(n); } while (0)
#define SURF gluNurbsSurface(n, 8, sk, 8, sk, 12, 3, sctl, 4, 4, GL_MAP2_VERTEX_3)

int main(void)
{
    for (int i = 0; i < 48; i++) sctl[i] = (float)(i % 7);
    static const GLenum props[] = { GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_PARAMETRIC_TOLERANCE,
                                    GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD,
                                    GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE, 12345 };
    CASE("properties", {
        for (int i = 0; i < 10; i++) { float v = -7; gluGetNurbsProperty(n, props[i], &v); printf("  %u = %g\n", props[i], v); }
        gluNurbsProperty(n, 12345, 1);
        gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, -1);
        gluNurbsProperty(n, GLU_DISPLAY_MODE, 5);
        gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
        gluNurbsProperty(n, GLU_SAMPLING_METHOD, 5);
        gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
        gluNurbsProperty(n, GLU_U_STEP, 0);
        gluNurbsProperty(n, GLU_V_STEP, 12.5f);
        gluNurbsProperty(n, GLU_NURBS_MODE, 5);
        gluNurbsProperty(n, GLU_CULLING, 2);
        gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, 0);
        gluNurbsProperty(n, GLU_PARAMETRIC_TOLERANCE, 0);
        for (int i = 0; i < 9; i++) { float v = -7; gluGetNurbsProperty(n, props[i], &v); printf("  %u = %g\n", props[i], v); }
        gluNurbsCallback(n, 4242, (_GLUfuncptr)err);
    });
    CASE("end curve without begin", gluEndCurve(n));
    CASE("begin curve twice", gluBeginCurve(n); gluBeginCurve(n); gluEndCurve(n); gluEndCurve(n));
    CASE("curve outside begin", gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_VERTEX_3));
    CASE("order 0", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, 3, ctl, 0, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("order 40", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, 3, ctl, 40, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("too few knots", gluBeginCurve(n); gluNurbsCurve(n, 6, knots, 3, ctl, 4, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("decreasing knots", gluBeginCurve(n); gluNurbsCurve(n, 8, dec, 3, ctl, 4, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("empty knot range", gluBeginCurve(n); gluNurbsCurve(n, 8, flat, 3, ctl, 4, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("multiplicity", gluBeginCurve(n); gluNurbsCurve(n, 8, mult, 3, ctl, 3, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("bad curve type", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, 3, ctl, 4, 0x1234); gluEndCurve(n));
    CASE("no geometry", gluBeginCurve(n); gluEndCurve(n));
    CASE("only a normal curve", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_NORMAL); gluEndCurve(n));
    CASE("two position curves", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_VERTEX_3);
         gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("negative stride", gluBeginCurve(n); gluNurbsCurve(n, 8, knots, -3, ctl, 4, GL_MAP1_VERTEX_3); gluEndCurve(n));
    CASE("end surface without begin", gluEndSurface(n));
    CASE("begin surface twice", gluBeginSurface(n); gluBeginSurface(n); gluEndSurface(n); gluEndSurface(n));
    CASE("trim outside surface", gluBeginTrim(n); gluEndTrim(n));
    CASE("end trim outside", gluEndTrim(n));
    CASE("pwl outside trim", gluPwlCurve(n, 5, pwl, 2, GLU_MAP1_TRIM_2));
    CASE("surface", gluBeginSurface(n); SURF; gluEndSurface(n));
    CASE("surface without geometry", gluBeginSurface(n); gluEndSurface(n));
    CASE("trimmed surface", gluBeginSurface(n); SURF; gluBeginTrim(n); gluPwlCurve(n, 5, pwl, 2, GLU_MAP1_TRIM_2);
         gluEndTrim(n); gluEndSurface(n));
    CASE("end surface inside trim", gluBeginSurface(n); SURF; gluBeginTrim(n); gluPwlCurve(n, 5, pwl, 2, GLU_MAP1_TRIM_2);
         gluEndSurface(n); gluEndTrim(n); gluEndSurface(n));
    CASE("wrong curve type in trim", gluBeginSurface(n); SURF; gluBeginTrim(n);
         gluNurbsCurve(n, 8, knots, 3, ctl, 4, GL_MAP1_VERTEX_3); gluEndTrim(n); gluEndSurface(n));
    CASE("pwl negative count", gluBeginSurface(n); SURF; gluBeginTrim(n); gluPwlCurve(n, -5, pwl, 2, GLU_MAP1_TRIM_2);
         gluEndTrim(n); gluEndSurface(n));
    CASE("pwl bad type", gluBeginSurface(n); SURF; gluBeginTrim(n); gluPwlCurve(n, 5, pwl, 2, GL_MAP1_VERTEX_3);
         gluEndTrim(n); gluEndSurface(n));
    /* (an open trim loop is left out: GLU 9.0.2 sometimes crashes on it) */
    return 0;
}
