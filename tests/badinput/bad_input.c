/* bad_input.c — hostile input must never crash mygl, and must give the GL error a real GL gives.
 *
 * Every case runs in a child process of its own (fork), on a fresh context, so one crash is reported as that
 * case's failure ("<case>:crash signal N") and the other cases still run. Built three times:
 *   bad_input_mygl         every case, on mygl; the CTest bad_input runs it and fails on any crash or failed
 *                          expectation (lines 'FAIL ...')
 *   bad_input_cmp_mygl     -DBAD_INPUT_COMPARABLE: only the cases OSMesa itself survives and that have a
 *   bad_input_cmp_osmesa   defined answer; the two outputs are compared line by line (bad_input_vs_osmesa)
 * Output lines follow tests/matrix/compare_outputs.py: '# case', 'tag:e <hex error>', 'tag:i <hex ints>',
 * 'tag:b <boolean>', last line 'cases N'.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static int n_cases, n_failed;

/* ---------------------------------------------------------------------------------------------------------- */
static void put_err(const char *tag) { printf("%s:e %x\n", tag, (unsigned)glGetError()); }
static void put_bool(const char *tag, int b) { printf("%s:b %d\n", tag, b ? 1 : 0); }
static void put_ints(const char *tag, const GLint *v, int n)
{
    printf("%s:i", tag);
    for (int k = 0; k < n; k++) printf(" %08x", (unsigned)v[k]);
    putchar('\n');
}
static uint64_t digest(const void *p, size_t n)
{
    const unsigned char *b = p;
    uint64_t h = 0xCBF29CE484222325ull;
    for (size_t k = 0; k < n; k++) h = (h ^ b[k]) * 0x100000001B3ull;
    return h;
}

/* mygl-only expectations (never compiled into the comparison builds). */
#ifndef BAD_INPUT_COMPARABLE
static void expect_err(const char *tag, GLenum want)
{
    GLenum got = glGetError();
    printf("%s:e %x\n", tag, (unsigned)got);
    if (got != want) printf("FAIL %s: error 0x%x, expected 0x%x\n", tag, (unsigned)got, (unsigned)want);
}
#endif

/* A context of the given size, current; the buffer is returned (freed by the case's process exit). */
static unsigned char *make_current(OSMesaContext *out, int w, int h)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc((size_t)w * (size_t)h, 4);
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, w, h)) {
        printf("setup failed\n");
        exit(3);
    }
    *out = c;
    return buf;
}

static void tri(GLenum mode, const float (*v)[4], int n)
{
    glBegin(mode);
    for (int k = 0; k < n; k++) {
        glColor4f(0.2f + 0.1f * (float)k, 0.5f, 0.7f, 1.0f);
        glVertex4f(v[k][0], v[k][1], v[k][2], v[k][3]);
    }
    glEnd();
}

/* ---------------------------------------------------------------------------------------------------------- */
/* Cases that OSMesa survives: compared with OSMesa (errors, queries; images only where the inputs are finite). */

static void case_special_coords(void)
{
    OSMesaContext c;
    make_current(&c, 16, 16);
    static const float S[] = { NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 1e-40f, -1e-40f, 0.0f, 3.4e38f };
    char tag[64];
    for (unsigned k = 0; k < sizeof S / sizeof S[0]; k++)
        for (int slot = 0; slot < 4; slot++) {
            float v[3][4] = { { -0.5f, -0.5f, 0.0f, 1.0f }, { 0.5f, -0.5f, 0.0f, 1.0f }, { 0.0f, 0.5f, 0.0f, 1.0f } };
            v[1][slot] = S[k];
            tri(GL_TRIANGLES, (const float (*)[4])v, 3);
            snprintf(tag, sizeof tag, "special%u_slot%d", k, slot);
            put_err(tag);
            glDrawArrays(GL_TRIANGLES, 0, 0);
        }
    /* the same through a vertex array */
    float va[3][4] = { { NAN, 0, 0, 1 }, { INFINITY, 1, 0, 0 }, { 1e30f, -1e30f, 1e-40f, 0 } };
    glVertexPointer(4, GL_FLOAT, 0, va);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    put_err("special_array");
    glFinish();
    put_err("special_finish");
}

static void case_w_zero(void)
{
    OSMesaContext c;
    unsigned char *buf = make_current(&c, 16, 16);
    const float v[4][4] = { { 0, 0, 0, 0 }, { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 0, 0 } };
    tri(GL_TRIANGLES, v, 3);
    tri(GL_QUADS, v, 4);
    const float all0[3][4] = { { 0, 0, 0, 0 }, { 0, 0, 0, 0 }, { 0, 0, 0, 0 } };
    tri(GL_TRIANGLES, all0, 3);
    put_err("w_zero");
    glFinish();
    printf("w_zero_image:x %016llx\n", (unsigned long long)digest(buf, 16 * 16 * 4));
}

static void case_degenerate_and_enormous(void)
{
    OSMesaContext c;
    unsigned char *buf = make_current(&c, 32, 32);
    const float point[3][4] = { { 0.1f, 0.1f, 0, 1 }, { 0.1f, 0.1f, 0, 1 }, { 0.1f, 0.1f, 0, 1 } };
    const float line[3][4] = { { -1, -1, 0, 1 }, { 0, 0, 0, 1 }, { 1, 1, 0, 1 } };
    const float huge[3][4] = { { -1e7f, -1e7f, 0, 1 }, { 1e7f, -1e7f, 0, 1 }, { 0, 1e7f, 0, 1 } };
    const float sliver[3][4] = { { -1, -1, 0, 1 }, { 1, -0.999f, 0, 1 }, { 1, -0.998f, 0, 1 } };
    const float deep[3][4] = { { -1, -1, -1e6f, 1 }, { 1, -1, 1e6f, 1 }, { 0, 1, 0, 1 } };
    tri(GL_TRIANGLES, point, 3);
    tri(GL_TRIANGLES, line, 3);
    put_err("degenerate");
    glFinish();
    printf("degenerate_image:x %016llx\n", (unsigned long long)digest(buf, 32 * 32 * 4));
    tri(GL_TRIANGLES, huge, 3);
    tri(GL_TRIANGLES, sliver, 3);
    tri(GL_TRIANGLES, deep, 3);
    put_err("enormous");
    glFinish();
    printf("enormous_image:x %016llx\n", (unsigned long long)digest(buf, 32 * 32 * 4));
}

static void case_viewports(void)
{
    OSMesaContext c;
    make_current(&c, 16, 16);
    static const GLint VP[][4] = {
        { 0, 0, 0, 0 }, { -1000000000, -1000000000, 2000000000, 2000000000 }, { 0, 0, -1, 5 }, { 0, 0, 5, -1 },
        { 2147483647, 2147483647, 2147483647, 2147483647 }, { -2147483647 - 1, -2147483647 - 1, 16384, 16384 },
        { 5, 5, 1, 1 }, { 0, 0, 16385, 16385 }, { 100, 100, 10, 10 },
    };
    const float v[3][4] = { { -1, -1, 0, 1 }, { 1, -1, 0, 1 }, { 0, 1, 0, 1 } };
    char tag[64];
    for (unsigned k = 0; k < sizeof VP / sizeof VP[0]; k++) {
        glViewport(VP[k][0], VP[k][1], VP[k][2], VP[k][3]);
        snprintf(tag, sizeof tag, "viewport%u", k);
        put_err(tag);
        GLint got[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
        glGetIntegerv(GL_VIEWPORT, got);
        put_ints(tag, got, 4);
        tri(GL_TRIANGLES, v, 3);
        put_err(tag);
    }
    glFinish();
    put_err("viewport_finish");
}

static void case_buffer_size(int w, int h)
{
    OSMesaContext c;
    unsigned char *buf = make_current(&c, w, h);
    char tag[64];
    snprintf(tag, sizeof tag, "buffer%dx%d", w, h);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    const float v[3][4] = { { -1, -1, 0.5f, 1 }, { 1, -1, -0.5f, 1 }, { 0, 1, 0, 1 } };
    tri(GL_TRIANGLES, v, 3);
    unsigned char px[16 * 4];
    memset(px, 0xCD, sizeof px);
    glReadPixels(w - 2, h - 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);   /* partly outside */
    put_err(tag);
    printf("%s_read:x %016llx\n", tag, (unsigned long long)digest(px, sizeof px));
    glFinish();
    put_err(tag);
    printf("%s_image:x %016llx\n", tag, (unsigned long long)digest(buf, (size_t)w * (size_t)h * 4));
    GLint size[2] = { -1, -1 };
    OSMesaGetIntegerv(OSMESA_WIDTH, &size[0]);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &size[1]);
    put_ints(tag, size, 2);
}
static void case_buffer_1x1(void) { case_buffer_size(1, 1); }
static void case_buffer_16384x1(void) { case_buffer_size(16384, 1); }
static void case_buffer_1x16384(void) { case_buffer_size(1, 16384); }

static void case_odd_values(void)
{
    OSMesaContext c;
    make_current(&c, 8, 8);
    glDepthRange(NAN, INFINITY);
    put_err("depth_range_nan_inf");
    glClearDepth(NAN);
    put_err("clear_depth_nan");
    glClearColor(INFINITY, -INFINITY, NAN, 1e30f);
    put_err("clear_color_inf");
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    put_err("clear_odd");
    glRotatef(NAN, 0, 0, 1);
    glScalef(INFINITY, 0, 1e-40f);
    glTranslatef(1e30f, -1e30f, NAN);
    put_err("matrix_odd");
    glFrustum(0, 0, 0, 0, 0, 0);
    put_err("frustum_zero");
    glOrtho(1, 1, 1, 1, 1, 1);
    put_err("ortho_zero");
    glFrustum(-1, 1, -1, 1, -1, 1);
    put_err("frustum_negative_near");
    gluPerspective(0, 0, 0, 0);
    put_err("perspective_zero");
    glReadPixels(-100, -100, 1000, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);   /* zero-sized: nothing is written */
    put_err("read_zero_size");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    put_err("read_negative_size");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    put_err("draw_negative_count");
    glDrawArrays(GL_TRIANGLES, 0, 0);
    put_err("draw_zero_count");
    glPushName(1);
    put_err("push_name_render_mode");
    glSelectBuffer(-1, NULL);
    put_err("select_buffer_negative");
    glFeedbackBuffer(-1, GL_3D, NULL);
    put_err("feedback_buffer_negative");
    glPixelStorei(GL_PACK_ALIGNMENT, 0);
    put_err("pack_alignment_0");
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    put_err("pack_row_length_negative");
    glGetIntegerv(0xDEAD, (GLint[16]){ 0 });
    put_err("get_bad_enum");
}

static void case_make_current_odd(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc(100000, 4);
    static const int SZ[][2] = { { 0, 0 }, { 0, 10 }, { 10, 0 }, { -1, -1 }, { -1, 10 }, { 16384, 1 },
#ifndef BAD_INPUT_COMPARABLE
                                 /* OSMesa 22.3 accepts these (returns GL_TRUE); mygl refuses sizes above its
                                  * OSMESA_MAX_WIDTH/HEIGHT of 16384 (docs/fuzzing.md, divergence B2) */
                                 { 16385, 1 }, { 1, 16385 }, { 1, 100000 }, { 100000, 1 },
#endif
                               };
    char tag[64];
    for (unsigned k = 0; k < sizeof SZ / sizeof SZ[0]; k++) {
        GLboolean ok = OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, SZ[k][0], SZ[k][1]);
        snprintf(tag, sizeof tag, "make_current_%dx%d", SZ[k][0], SZ[k][1]);
        put_bool(tag, ok);
    }
    put_bool("make_current_null_buffer", OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, 4, 4));
    put_bool("make_current_null_ctx", OSMesaMakeCurrent(NULL, buf, GL_UNSIGNED_BYTE, 4, 4));
    put_bool("make_current_bad_type", OSMesaMakeCurrent(c, buf, 0x1234, 4, 4));
    put_bool("create_bad_format", OSMesaCreateContextExt(0x1234, 24, 0, 0, NULL) != NULL);
    put_bool("create_color_index", OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 24, 0, 0, NULL) != NULL);
    const int bad_profile[] = { OSMESA_PROFILE, 0x1234, 0 };
    put_bool("create_bad_profile", OSMesaCreateContextAttribs(bad_profile, NULL) != NULL);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    free(buf);
}

static void case_no_context(void)
{
    /* No context was ever made current in this process: every call must be a harmless no-op. */
    GLint v[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
    GLfloat m[16];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glRotatef(30, 0, 0, 1);
    glViewport(0, 0, 4, 4);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glVertex3f(1, 0, 0);
    glVertex3f(0, 1, 0);
    glEnd();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFlush();
    glFinish();
    glGetIntegerv(GL_VIEWPORT, v);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    put_ints("no_context_viewport_untouched", v, 4);
    printf("no_context_error:e %x\n", (unsigned)glGetError());
    put_bool("no_context_current_null", OSMesaGetCurrentContext() == NULL);
}

/* ---------------------------------------------------------------------------------------------------------- */
/* mygl only: OSMesa crashes, or OSMesa supports what mygl does not have yet. */
#ifndef BAD_INPUT_COMPARABLE

/* NULL where the API forbids it: one child process per call, so each crash is reported by name. Mesa crashes
 * on several of these (a NULL client array is dereferenced at draw time); mygl must not. */
#define NULL_CASE(name, body) \
    static void null_##name(void) { OSMesaContext c; make_current(&c, 8, 8); (void)c; body; put_err(#name); }
static const float T3[3][4] = { { -1, -1, 0, 1 }, { 1, -1, 0, 1 }, { 0, 1, 0, 1 } };
static float V9[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
NULL_CASE(load_matrixf, glLoadMatrixf(NULL))
NULL_CASE(load_matrixd, glLoadMatrixd(NULL))
NULL_CASE(mult_matrixf, glMultMatrixf(NULL))
NULL_CASE(mult_matrixd, glMultMatrixd(NULL))
NULL_CASE(load_transpose_matrixf, glLoadTransposeMatrixf(NULL))
NULL_CASE(mult_transpose_matrixd, glMultTransposeMatrixd(NULL))
NULL_CASE(get_floatv, glGetFloatv(GL_MODELVIEW_MATRIX, NULL))
NULL_CASE(get_integerv, glGetIntegerv(GL_VIEWPORT, NULL))
NULL_CASE(get_booleanv, glGetBooleanv(GL_DEPTH_TEST, NULL))
NULL_CASE(get_doublev, glGetDoublev(GL_DEPTH_RANGE, NULL))
NULL_CASE(get_pointerv, glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL))
NULL_CASE(read_pixels, glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL))
NULL_CASE(color4fv, glColor4fv(NULL))
NULL_CASE(vertex3fv, glVertex3fv(NULL))
NULL_CASE(vertex3fv_in_begin, glBegin(GL_TRIANGLES); glVertex3fv(NULL); glColor3ubv(NULL); glEnd())
NULL_CASE(draw_arrays_null_vertex_pointer,
          glVertexPointer(3, GL_FLOAT, 0, NULL); glEnableClientState(GL_VERTEX_ARRAY); glDrawArrays(GL_TRIANGLES, 0, 3))
NULL_CASE(array_element_null_vertex_pointer,
          glVertexPointer(3, GL_FLOAT, 0, NULL); glEnableClientState(GL_VERTEX_ARRAY);
          glBegin(GL_TRIANGLES); glArrayElement(0); glArrayElement(1); glArrayElement(2); glEnd())
NULL_CASE(draw_arrays_null_color_pointer,
          glVertexPointer(3, GL_FLOAT, 0, V9); glColorPointer(4, GL_FLOAT, 0, NULL);
          glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY); glDrawArrays(GL_TRIANGLES, 0, 3))
NULL_CASE(draw_elements_null_indices,
          glVertexPointer(3, GL_FLOAT, 0, V9); glEnableClientState(GL_VERTEX_ARRAY);
          glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL))
NULL_CASE(draw_range_elements_null_indices,
          glVertexPointer(3, GL_FLOAT, 0, V9); glEnableClientState(GL_VERTEX_ARRAY);
          glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_SHORT, NULL))
NULL_CASE(multi_draw_arrays, glVertexPointer(3, GL_FLOAT, 0, V9); glEnableClientState(GL_VERTEX_ARRAY);
          glMultiDrawArrays(GL_TRIANGLES, NULL, NULL, 2))
NULL_CASE(multi_draw_elements, glVertexPointer(3, GL_FLOAT, 0, V9); glEnableClientState(GL_VERTEX_ARRAY);
          glMultiDrawElements(GL_TRIANGLES, NULL, GL_UNSIGNED_INT, NULL, 2))
NULL_CASE(interleaved_arrays, glInterleavedArrays(GL_C3F_V3F, 0, NULL); glDrawArrays(GL_TRIANGLES, 0, 3))
NULL_CASE(select_buffer, glSelectBuffer(16, NULL); glRenderMode(GL_SELECT); glPushName(1);
          tri(GL_TRIANGLES, T3, 3); printf("select_hits:i %08x\n", (unsigned)glRenderMode(GL_RENDER)))
NULL_CASE(feedback_buffer, glFeedbackBuffer(16, GL_3D, NULL); glRenderMode(GL_FEEDBACK);
          tri(GL_TRIANGLES, T3, 3); printf("feedback_values:i %08x\n", (unsigned)glRenderMode(GL_RENDER)))
NULL_CASE(osmesa_get_integerv, OSMesaGetIntegerv(OSMESA_WIDTH, NULL))
NULL_CASE(osmesa_get_depth_buffer, put_bool("get_depth_buffer", OSMesaGetDepthBuffer(c, NULL, NULL, NULL, NULL)))
NULL_CASE(osmesa_get_color_buffer, put_bool("get_color_buffer", OSMesaGetColorBuffer(c, NULL, NULL, NULL, NULL)))
NULL_CASE(osmesa_get_proc_address, put_bool("get_proc", OSMesaGetProcAddress(NULL) != NULL))
NULL_CASE(osmesa_destroy_null, OSMesaDestroyContext(NULL))
NULL_CASE(osmesa_create_attribs_null, put_bool("create_attribs", OSMesaCreateContextAttribs(NULL, NULL) != NULL))
NULL_CASE(get_string_bad_enum, put_bool("get_string_is_null", glGetString(0x1234) == NULL))

static void case_destroy_current(void)
{
    OSMesaContext c;
    make_current(&c, 8, 8);
    glClear(GL_COLOR_BUFFER_BIT);
    OSMesaDestroyContext(c);
    /* Mesa leaves a dangling current context here (its gl* calls then use freed memory); mygl unbinds it. */
    put_bool("destroyed_current_is_null", OSMesaGetCurrentContext() == NULL);
    if (OSMesaGetCurrentContext() != NULL) printf("FAIL destroy_current: the destroyed context is still current\n");
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glEnd();
    glFinish();
    GLint v[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
    glGetIntegerv(GL_VIEWPORT, v);
    put_ints("destroyed_viewport_untouched", v, 4);
    if (v[0] != 0x5EADBEEF) printf("FAIL destroy_current: glGetIntegerv wrote without a context\n");
    expect_err("destroyed_error", GL_NO_ERROR);
    /* A second context still works afterwards. */
    OSMesaContext d;
    make_current(&d, 4, 4);
    glClear(GL_COLOR_BUFFER_BIT);
    expect_err("after_destroy_new_context", GL_NO_ERROR);
}

static void case_destroy_in_begin(void)
{
    OSMesaContext c;
    make_current(&c, 8, 8);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    OSMesaDestroyContext(c);   /* inside glBegin/glEnd, with vertices pending */
    glVertex2f(0, 1);
    glEnd();
    put_bool("destroyed_in_begin_current_null", OSMesaGetCurrentContext() == NULL);
}

static void case_rebind_smaller_while_in_begin(void)
{
    OSMesaContext c;
    unsigned char *big = make_current(&c, 64, 64);
    unsigned char *small = calloc(4 * 4, 4);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    put_bool("rebind_small_in_begin", OSMesaMakeCurrent(c, small, GL_UNSIGNED_BYTE, 4, 4));
    glVertex2f(-1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glFinish();
    put_err("rebind_small_finish");
    (void)big;
}

static void case_unsupported_types(void)
{
    /* OSMesa renders GL_UNSIGNED_SHORT and GL_FLOAT RGBA buffers and 5-6-5; mygl refuses them (GL_FALSE). */
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    void *buf = calloc(16 * 16, 16);
    put_bool("make_current_float", OSMesaMakeCurrent(c, buf, GL_FLOAT, 16, 16));
    put_bool("make_current_ushort", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT, 16, 16));
    OSMesaContext d = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, NULL);
    put_bool("create_565", d != NULL);
    if (d) put_bool("make_current_565", OSMesaMakeCurrent(d, buf, GL_UNSIGNED_SHORT_5_6_5, 16, 16));
    /* Whatever was refused, a later valid bind works. */
    put_bool("make_current_ubyte_after", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16));
    glClear(GL_COLOR_BUFFER_BIT);
    expect_err("unsupported_then_valid", GL_NO_ERROR);
}

static void case_huge_array_index(void)
{
    OSMesaContext c;
    make_current(&c, 8, 8);
    float v[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    glVertexPointer(3, GL_FLOAT, 0, v);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 2147483647, 0);
    put_err("draw_first_intmax_count0");
    glDrawArrays(GL_TRIANGLES, -1, 3);
    put_err("draw_first_negative");
    glDrawRangeElements(GL_TRIANGLES, 5, 1, 3, GL_UNSIGNED_INT, (GLuint[3]){ 0, 1, 2 });
    put_err("draw_range_end_before_start");
    glVertexPointer(5, GL_FLOAT, 0, v);
    put_err("vertex_pointer_size5");
    glVertexPointer(3, GL_FLOAT, -4, v);
    put_err("vertex_pointer_negative_stride");
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void case_stack_abuse(void)
{
    OSMesaContext c;
    make_current(&c, 8, 8);
    for (int k = 0; k < 1000; k++) glPushMatrix();
    expect_err("push_1000", GL_STACK_OVERFLOW);
    for (int k = 0; k < 2000; k++) glPopMatrix();
    expect_err("pop_2000", GL_STACK_UNDERFLOW);
    for (int k = 0; k < 100; k++) glPushName((GLuint)k);
    expect_err("push_name_render_mode", GL_NO_ERROR);
    for (int k = 0; k < 100; k++) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    expect_err("push_client_attrib_100", GL_STACK_OVERFLOW);
    for (int k = 0; k < 200; k++) glPopClientAttrib();
    expect_err("pop_client_attrib_200", GL_STACK_UNDERFLOW);
    for (int k = 0; k < 100000; k++) glBegin(GL_TRIANGLES);   /* nested: one error, then inside begin */
    glEnd();
    expect_err("nested_begin", GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 300000; k++) glVertex2f((float)(k % 7) * 0.1f, (float)(k % 5) * 0.1f);   /* long batch */
    glEnd();
    expect_err("long_batch", GL_NO_ERROR);
}
#endif

/* ---------------------------------------------------------------------------------------------------------- */
/* known: 0, or the number of a known mygl bug (docs/fuzzing.md, "Bad input"): such a case is left out of the
 * default run (which must pass) and run by 'bad_input_mygl --known', which fails while the bug is there. */
struct bad_case { const char *name; void (*fn)(void); int known; };
static const struct bad_case CASES[] = {
    { "special_coords", case_special_coords, 0 },
    { "w_zero", case_w_zero, 0 },
    { "degenerate_and_enormous", case_degenerate_and_enormous, 0 },
    { "viewports", case_viewports, 0 },
    { "buffer_1x1", case_buffer_1x1, 0 },
    { "buffer_16384x1", case_buffer_16384x1, 0 },
    { "buffer_1x16384", case_buffer_1x16384, 0 },
    { "odd_values", case_odd_values, 0 },
    { "make_current_odd", case_make_current_odd, 0 },
    { "no_context", case_no_context, 0 },
#ifndef BAD_INPUT_COMPARABLE
    { "null_load_matrixf", null_load_matrixf, 0 },
    { "null_load_matrixd", null_load_matrixd, 0 },
    { "null_mult_matrixf", null_mult_matrixf, 0 },
    { "null_mult_matrixd", null_mult_matrixd, 0 },
    { "null_load_transpose_matrixf", null_load_transpose_matrixf, 0 },
    { "null_mult_transpose_matrixd", null_mult_transpose_matrixd, 0 },
    { "null_get_floatv", null_get_floatv, 0 },
    { "null_get_integerv", null_get_integerv, 0 },
    { "null_get_booleanv", null_get_booleanv, 0 },
    { "null_get_doublev", null_get_doublev, 0 },
    { "null_get_pointerv", null_get_pointerv, 0 },
    { "null_read_pixels", null_read_pixels, 0 },
    { "null_color4fv", null_color4fv, 0 },
    { "null_vertex3fv", null_vertex3fv, 0 },
    { "null_vertex3fv_in_begin", null_vertex3fv_in_begin, 0 },
    { "null_draw_arrays_null_vertex_pointer", null_draw_arrays_null_vertex_pointer, 1 },
    { "null_array_element_null_vertex_pointer", null_array_element_null_vertex_pointer, 1 },
    { "null_draw_arrays_null_color_pointer", null_draw_arrays_null_color_pointer, 1 },
    { "null_draw_elements_null_indices", null_draw_elements_null_indices, 0 },
    { "null_draw_range_elements_null_indices", null_draw_range_elements_null_indices, 0 },
    { "null_multi_draw_arrays", null_multi_draw_arrays, 0 },
    { "null_multi_draw_elements", null_multi_draw_elements, 0 },
    { "null_interleaved_arrays", null_interleaved_arrays, 1 },
    { "null_select_buffer", null_select_buffer, 0 },
    { "null_feedback_buffer", null_feedback_buffer, 0 },
    { "null_osmesa_get_integerv", null_osmesa_get_integerv, 0 },
    { "null_osmesa_get_depth_buffer", null_osmesa_get_depth_buffer, 0 },
    { "null_osmesa_get_color_buffer", null_osmesa_get_color_buffer, 0 },
    { "null_osmesa_get_proc_address", null_osmesa_get_proc_address, 0 },
    { "null_osmesa_destroy_null", null_osmesa_destroy_null, 0 },
    { "null_osmesa_create_attribs_null", null_osmesa_create_attribs_null, 0 },
    { "null_get_string_bad_enum", null_get_string_bad_enum, 0 },
    { "destroy_current", case_destroy_current, 0 },
    { "destroy_in_begin", case_destroy_in_begin, 0 },
    { "rebind_smaller_while_in_begin", case_rebind_smaller_while_in_begin, 0 },
    { "unsupported_types", case_unsupported_types, 0 },
    { "huge_array_index", case_huge_array_index, 0 },
    { "stack_abuse", case_stack_abuse, 0 },
#endif
};

int main(int argc, char **argv)
{
    /* no argument: every case but the known bugs; --known: only those; a case name: that case, in-process */
    const int known_only = argc > 1 && !strcmp(argv[1], "--known");
    const char *only = argc > 1 && !known_only ? argv[1] : NULL;
    for (unsigned k = 0; k < sizeof CASES / sizeof CASES[0]; k++) {
        if (only) {
            if (!strcmp(only, CASES[k].name)) CASES[k].fn();
            continue;
        }
        if (known_only != (CASES[k].known != 0)) {
            if (CASES[k].known) printf("# %s: left out, known bug %d (bad_input_mygl --known)\n", CASES[k].name, CASES[k].known);
            continue;
        }
        printf("# %s\n", CASES[k].name);
        fflush(stdout);
        pid_t pid = fork();
        if (pid == 0) {
            CASES[k].fn();
            fflush(stdout);
            _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        n_cases++;
        if (WIFSIGNALED(status)) {
            printf("%s:crash signal %d\n", CASES[k].name, WTERMSIG(status));
            n_failed++;
        } else if (WEXITSTATUS(status) != 0) {
            printf("%s:crash exit %d\n", CASES[k].name, WEXITSTATUS(status));
            n_failed++;
        }
        fflush(stdout);
    }
    if (only) return 0;
    printf("summary %d bad-input cases, %d crashed\n", n_cases, n_failed);
    printf("cases %d\n", n_cases);
    return n_failed ? 1 : 0;
}
