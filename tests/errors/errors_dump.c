/* errors_dump.c: scripted error sequences, every glGetError result printed.
 *
 * Built twice from this one source (OSMesa + GLU, and mygl) and compared line for line by
 * tests/matrix/compare_outputs.py (CTest errors_vs_osmesa). errors_expected.cpp asserts the GL-specified values
 * of the same behaviour directly, so an expectation that both implementations get wrong cannot hide.
 *
 * Covered: stack overflow and underflow on all three stacks (and the stack left unchanged), invalid enums to
 * glMatrixMode, invalid glFrustum / glOrtho / gluOrtho2D arguments, silent gluPerspective degeneracies, every
 * matrix call between glBegin and glEnd, glGetError and glGet between glBegin and glEnd, the sticky first error,
 * glEnd without glBegin, glBegin inside glBegin, glBegin with an invalid mode, glGet with an unknown enum.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static unsigned long long n_cases;

static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, sizeof u); return u; }

static void put_err(const char *tag) { printf("%s:e %x\n", tag, (unsigned)glGetError()); }

static void put_f(const char *tag, const GLfloat *v, int n)
{
    printf("%s:f", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)fbits(v[i]));
    putchar('\n');
}

static void put_i(const char *tag, const GLint *v, int n)
{
    printf("%s:i", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)(uint32_t)v[i]);
    putchar('\n');
}

static GLint get_int(GLenum pname)
{
    GLint v = 0x5EADBEEF;
    glGetIntegerv(pname, &v);
    return v;
}

static const GLenum MODE_ENUM[3] = { GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE };
static const GLenum MATRIX_ENUM[3] = { GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX };
static const GLenum DEPTH_ENUM[3] = { GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH };
static const GLenum MAX_ENUM[3] = { GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                    GL_MAX_TEXTURE_STACK_DEPTH };
static const char *const MODE_NAME[3] = { "GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE" };

/* Matrix mode, the three depths and the three matrices. */
static void put_state(void)
{
    GLint v[3];
    GLfloat m[16];
    v[0] = get_int(GL_MATRIX_MODE);
    put_i("mode", v, 1);
    for (int k = 0; k < 3; k++) v[k] = get_int(DEPTH_ENUM[k]);
    put_i("depth", v, 3);
    for (int k = 0; k < 3; k++) {
        static const char *const TAG[3] = { "mv", "proj", "tex" };
        memset(m, 0x5A, sizeof m);
        glGetFloatv(MATRIX_ENUM[k], m);
        put_f(TAG[k], m, 16);
    }
}

static void begin_case(const char *fmt, const char *arg)
{
    printf("# ");
    printf(fmt, arg);
    printf("\n");
    n_cases++;
}

static void reset(void)
{
    while (glGetError() != GL_NO_ERROR) {}
    for (int s = 2; s >= 0; s--) {
        glMatrixMode(MODE_ENUM[s]);
        for (int k = 0; k < 40 && get_int(DEPTH_ENUM[s]) > 1; k++) glPopMatrix();
        glLoadIdentity();
    }
    while (glGetError() != GL_NO_ERROR) {}
}

/* A matrix that differs from level to level, so a failed push or pop that moved anything is visible. */
static void load_level(int level)
{
    GLfloat m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    m[12] = (GLfloat)level;
    m[13] = (GLfloat)level * 0.5f;
    m[14] = -(GLfloat)level;
    glLoadMatrixf(m);
}

static void stack_cases(void)
{
    for (int s = 0; s < 3; s++) {
        printf("## stack %s\n", MODE_NAME[s]);
        reset();
        glMatrixMode(MODE_ENUM[s]);
        GLint maxd = get_int(MAX_ENUM[s]);
        begin_case("maximum depth of %s", MODE_NAME[s]);
        put_i("max", &maxd, 1);
        put_err("err");

        begin_case("push on %s until the first error, a new matrix at each level", MODE_NAME[s]);
        int ok = 0;
        GLenum e = GL_NO_ERROR;
        load_level(1);
        for (int k = 0; k < 64; k++) {
            glPushMatrix();
            e = glGetError();
            if (e != GL_NO_ERROR) break;
            ok++;
            load_level(ok + 1);
        }
        GLint v[2] = { ok, (GLint)e };
        put_i("pushes-ok,error", v, 2);
        put_state();
        put_err("err-after");

        begin_case("one more push on the full %s stack: error again, nothing changes", MODE_NAME[s]);
        glPushMatrix();
        put_err("err");
        put_state();
        put_err("err-after");

        begin_case("pop %s down to depth 1, the matrix of each level restored", MODE_NAME[s]);
        for (int k = 0; k < ok; k++) {
            glPopMatrix();
            GLfloat m[16];
            memset(m, 0x5A, sizeof m);
            glGetFloatv(MATRIX_ENUM[s], m);
            put_f("top", m, 16);
            put_err("err");
        }
        put_state();

        begin_case("pop %s at depth 1: underflow, nothing changes", MODE_NAME[s]);
        glPopMatrix();
        put_err("err");
        put_state();
        put_err("err-after");
        glPopMatrix();
        glPopMatrix();
        put_err("err-two-more-pops");
    }
}

static void matrix_mode_cases(void)
{
    static const GLenum BAD[] = { 0u, 0x1703u, 0x1800u /* GL_COLOR, needs ARB_imaging */, GL_TEXTURE_2D,
                                  0xFFFFFFFFu, 0x11700u, GL_MODELVIEW_MATRIX };
    printf("## glMatrixMode with invalid enums\n");
    reset();
    glMatrixMode(GL_PROJECTION);
    for (size_t k = 0; k < sizeof BAD / sizeof BAD[0]; k++) {
        char what[64];
        snprintf(what, sizeof what, "glMatrixMode(0x%x) while GL_PROJECTION is current", (unsigned)BAD[k]);
        begin_case("%s", what);
        glMatrixMode(BAD[k]);
        put_err("err");
        glLoadIdentity();
        glTranslatef(1.0f, 2.0f, 3.0f);  /* still goes to the projection matrix */
        put_state();
        glLoadIdentity();
    }
}

static void projection_cases(void)
{
    struct { const char *what; int ortho; double v[6]; } C[] = {
        { "glFrustum near = 0", 0, { -1, 1, -1, 1, 0, 10 } },
        { "glFrustum near < 0", 0, { -1, 1, -1, 1, -1, 10 } },
        { "glFrustum far = 0", 0, { -1, 1, -1, 1, 1, 0 } },
        { "glFrustum far < 0", 0, { -1, 1, -1, 1, 1, -10 } },
        { "glFrustum near = far", 0, { -1, 1, -1, 1, 2, 2 } },
        { "glFrustum left = right", 0, { 1, 1, -1, 1, 1, 10 } },
        { "glFrustum bottom = top", 0, { -1, 1, 3, 3, 1, 10 } },
        { "glFrustum near = 1e-50 (0 as a float)", 0, { -1, 1, -1, 1, 1e-50, 10 } },
        { "glFrustum left, right equal as floats", 0, { 1, 1 + 1e-12, -1, 1, 1, 10 } },
        { "glFrustum valid, left > right, far < near", 0, { 1, -1, -1, 1, 10, 1 } },
        { "glFrustum valid", 0, { -2, 1, -1, 3, 0.5, 100 } },
        { "glOrtho left = right", 1, { 2, 2, -1, 1, -1, 1 } },
        { "glOrtho bottom = top", 1, { -1, 1, 0, 0, -1, 1 } },
        { "glOrtho near = far", 1, { -1, 1, -1, 1, 5, 5 } },
        { "glOrtho near, far equal as floats", 1, { -1, 1, -1, 1, 5, 5 + 1e-13 } },
        { "glOrtho valid, near > far, negative", 1, { -3, 2, -1, 4, 5, -7 } },
        { "glOrtho valid, near = 0 (allowed for ortho)", 1, { 0, 640, 480, 0, 0, 1 } },
    };
    printf("## glFrustum and glOrtho arguments\n");
    for (size_t k = 0; k < sizeof C / sizeof C[0]; k++) {
        reset();
        glMatrixMode(GL_PROJECTION);
        glTranslatef(0.5f, 0.25f, 0.125f);
        begin_case("%s, on a translated projection matrix", C[k].what);
        if (C[k].ortho) glOrtho(C[k].v[0], C[k].v[1], C[k].v[2], C[k].v[3], C[k].v[4], C[k].v[5]);
        else glFrustum(C[k].v[0], C[k].v[1], C[k].v[2], C[k].v[3], C[k].v[4], C[k].v[5]);
        put_err("err");
        put_state();
        put_err("err-after");
    }

    printf("## GLU helpers\n");
    reset();
    glMatrixMode(GL_PROJECTION);
    begin_case("%s", "gluOrtho2D(1, 1, 0, 1): glOrtho with left = right");
    gluOrtho2D(1.0, 1.0, 0.0, 1.0);
    put_err("err");
    put_state();
    begin_case("%s", "gluOrtho2D(0, 1, 2, 2): bottom = top");
    gluOrtho2D(0.0, 1.0, 2.0, 2.0);
    put_err("err");
    put_state();
    static const double P[][4] = { { 45, 0, 1, 10 }, { 45, 1, 2, 2 }, { 0, 1, 1, 10 }, { 45, 1.5, 1, 10 } };
    static const char *const PWHAT[] = { "aspect 0", "near = far", "fovy 0 (sine 0)", "valid" };
    for (int k = 0; k < 4; k++) {
        reset();
        glMatrixMode(GL_PROJECTION);
        begin_case("gluPerspective %s: GLU returns silently on the degenerate ones, no GL error", PWHAT[k]);
        gluPerspective(P[k][0], P[k][1], P[k][2], P[k][3]);
        put_err("err");
        put_state();
    }
}

/* Every matrix call between glBegin and glEnd: GL_INVALID_OPERATION and no effect. */
static void begin_end_cases(void)
{
    static const char *const CALLS[] = {
        "glMatrixMode(GL_PROJECTION)", "glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf",
        "glMultMatrixd", "glPushMatrix", "glPopMatrix", "glRotatef", "glRotated", "glTranslatef", "glTranslated",
        "glScalef", "glScaled", "glFrustum", "glOrtho", "gluPerspective", "gluLookAt", "gluOrtho2D",
    };
    const GLfloat mf[16] = { 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1 };
    const GLdouble md[16] = { 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1 };
    printf("## matrix calls between glBegin and glEnd\n");
    for (int k = 0; k < (int)(sizeof CALLS / sizeof CALLS[0]); k++) {
        reset();
        glMatrixMode(GL_MODELVIEW);
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        glPushMatrix();
        glTranslatef(1.0f, 0.0f, 0.0f);
        begin_case("glBegin(GL_TRIANGLES); %s; glEnd(): depth 2 on the modelview stack", CALLS[k]);
        glBegin(GL_TRIANGLES);
        switch (k) {
        case 0: glMatrixMode(GL_PROJECTION); break;
        case 1: glLoadIdentity(); break;
        case 2: glLoadMatrixf(mf); break;
        case 3: glLoadMatrixd(md); break;
        case 4: glMultMatrixf(mf); break;
        case 5: glMultMatrixd(md); break;
        case 6: glPushMatrix(); break;
        case 7: glPopMatrix(); break;
        case 8: glRotatef(45.0f, 1.0f, 1.0f, 0.0f); break;
        case 9: glRotated(45.0, 1.0, 1.0, 0.0); break;
        case 10: glTranslatef(1.0f, 2.0f, 3.0f); break;
        case 11: glTranslated(1.0, 2.0, 3.0); break;
        case 12: glScalef(2.0f, 2.0f, 2.0f); break;
        case 13: glScaled(2.0, 2.0, 2.0); break;
        case 14: glFrustum(-1, 1, -1, 1, 1, 10); break;
        case 15: glOrtho(-1, 1, -1, 1, -1, 1); break;
        case 16: gluPerspective(60.0, 1.0, 1.0, 10.0); break;
        case 17: gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0); break;
        default: gluOrtho2D(0, 1, 0, 1); break;
        }
        glEnd();
        put_err("err");
        put_state();
        put_err("err-after");
    }
}

static void get_inside_begin_end_cases(void)
{
    GLfloat m[16];
    GLint iv[4];
    printf("## glGetError and glGet between glBegin and glEnd\n");
    reset();
    begin_case("%s", "glBegin; e = glGetError(); glEnd: the value returned inside, then the error after glEnd");
    glBegin(GL_TRIANGLES);
    GLenum inside = glGetError();
    glEnd();
    printf("inside:e %x\n", (unsigned)inside);
    put_err("err");
    put_err("err-after");

    reset();
    begin_case("%s", "pending GL_INVALID_ENUM; glBegin; glGetError(); glEnd: the pending error is kept");
    glMatrixMode(0x1703);
    glBegin(GL_POINTS);
    inside = glGetError();
    glEnd();
    printf("inside:e %x\n", (unsigned)inside);
    put_err("err");
    put_err("err-after");

    reset();
    begin_case("%s", "glGetFloatv(GL_MODELVIEW_MATRIX) between glBegin and glEnd: output untouched");
    memset(m, 0x5A, sizeof m);
    glBegin(GL_LINES);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glEnd();
    put_f("out", m, 16);
    put_err("err");

    reset();
    begin_case("%s", "glGetIntegerv(GL_MATRIX_MODE) between glBegin and glEnd: output untouched");
    iv[0] = 0x5EADBEEF;
    glBegin(GL_QUADS);
    glGetIntegerv(GL_MATRIX_MODE, iv);
    glEnd();
    put_i("out", iv, 1);
    put_err("err");

    reset();
    begin_case("%s", "vertices and glGetError between glBegin and glEnd, then a normal primitive");
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    inside = glGetError();
    glVertex3f(0.5f, 0.0f, 0.0f);
    glEnd();
    printf("inside:e %x\n", (unsigned)inside);
    put_err("err");
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    put_err("err-normal-primitive");
}

static void sticky_cases(void)
{
    printf("## the first error is kept until glGetError reads it\n");
    reset();
    begin_case("%s", "GL_INVALID_ENUM, then GL_INVALID_VALUE, then GL_STACK_UNDERFLOW");
    glMatrixMode(0x1703);
    glFrustum(-1, 1, -1, 1, 0, 1);
    glPopMatrix();
    put_err("first");
    put_err("second");

    reset();
    begin_case("%s", "GL_STACK_UNDERFLOW, then GL_INVALID_ENUM, then GL_INVALID_VALUE, then a valid call");
    glPopMatrix();
    glMatrixMode(0);
    glOrtho(0, 0, 0, 1, 0, 1);
    glLoadIdentity();
    put_err("first");
    put_err("second");

    reset();
    begin_case("%s", "GL_INVALID_OPERATION (glEnd without glBegin), then GL_STACK_OVERFLOW");
    glEnd();
    glMatrixMode(GL_TEXTURE);
    for (int k = 0; k < 12; k++) glPushMatrix();
    put_err("first");
    put_err("second");
    GLint d = get_int(GL_TEXTURE_STACK_DEPTH);
    put_i("texture-depth", &d, 1);

    reset();
    begin_case("%s", "a failing call after reading: a fresh error is recorded");
    glMatrixMode(0x1703);
    put_err("first");
    glFrustum(-1, 1, -1, 1, 1, 1);
    put_err("second");
    put_err("third");
}

static void begin_end_errors(void)
{
    printf("## glBegin / glEnd misuse\n");
    reset();
    begin_case("%s", "glEnd without glBegin, twice");
    glEnd();
    put_err("err");
    glEnd();
    put_err("err");
    put_state();

    reset();
    begin_case("%s", "glBegin inside glBegin; glEnd closes the first; a second glEnd is an error");
    glBegin(GL_POINTS);
    glBegin(GL_LINES);
    glEnd();
    put_err("err-after-nested");
    glEnd();
    put_err("err-second-end");
    glTranslatef(1.0f, 0.0f, 0.0f);
    put_err("err-matrix-call-after");
    put_state();

    static const GLenum BADMODE[] = { 0x000Fu, 0x0010u, 0x0020u, 0xFFFFu, 0x1700u };
    for (size_t k = 0; k < sizeof BADMODE / sizeof BADMODE[0]; k++) {
        char what[96];
        snprintf(what, sizeof what,
                 "glBegin(0x%x): invalid mode; not inside afterwards (glEnd is an error, matrix calls work)",
                 (unsigned)BADMODE[k]);
        reset();
        begin_case("%s", what);
        glBegin(BADMODE[k]);
        put_err("err-begin");
        glTranslatef(2.0f, 0.0f, 0.0f);
        put_err("err-matrix-call");
        glEnd();
        put_err("err-end");
        put_state();
    }
}

static void unknown_get_cases(void)
{
    static const GLenum BAD[] = { 0x1234u, 0u, 0xFFFFFFFFu, GL_MODELVIEW /* a mode, not a state name */ };
    printf("## glGet with unknown enums\n");
    for (size_t k = 0; k < sizeof BAD / sizeof BAD[0]; k++) {
        GLfloat f[4];
        GLint i[4];
        GLdouble d[4];
        GLboolean b[4];
        char what[64];
        snprintf(what, sizeof what, "glGet*v(0x%x): GL_INVALID_ENUM, outputs untouched", (unsigned)BAD[k]);
        reset();
        begin_case("%s", what);
        memset(f, 0x5A, sizeof f);
        memset(i, 0x5A, sizeof i);
        memset(d, 0x5A, sizeof d);
        memset(b, 0x5A, sizeof b);
        glGetFloatv(BAD[k], f);
        put_err("err-float");
        glGetIntegerv(BAD[k], i);
        put_err("err-int");
        glGetDoublev(BAD[k], d);
        put_err("err-double");
        glGetBooleanv(BAD[k], b);
        put_err("err-boolean");
        put_f("float-out", f, 4);
        put_i("int-out", i, 4);
        printf("double-out:raw");
        for (int q = 0; q < 4; q++) { uint64_t u; memcpy(&u, &d[q], sizeof u); printf(" %016llx", (unsigned long long)u); }
        printf("\nboolean-out:raw %x %x %x %x\n", b[0], b[1], b[2], b[3]);
    }
}

int main(void)
{
    static GLubyte buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "cannot create or bind an OSMesa context\n");
        return 1;
    }
    printf("## fresh context\n");
    begin_case("%s", "glGetError on a fresh context");
    put_err("err");
    put_state();

    stack_cases();
    matrix_mode_cases();
    projection_cases();
    begin_end_cases();
    get_inside_begin_end_cases();
    sticky_cases();
    begin_end_errors();
    unknown_get_cases();

    OSMesaDestroyContext(ctx);
    printf("summary %llu error cases\n", n_cases);
    printf("cases %llu\n", n_cases);
    return 0;
}
