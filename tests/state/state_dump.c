/*
 * state_dump.c — state queries and glReadPixels layouts, printed so that the mygl and OSMesa builds of
 * this one source can be compared line by line (tests/matrix/compare_outputs.py).
 *
 * Part 1 sets seeded random values of the triangle pipeline's state and prints every query of it in
 * glGetBooleanv/Integerv/Floatv/Doublev and glIsEnabled, with the error after each.
 * Part 2 draws a seeded image and reads random rectangles (partly outside the buffer) back in every
 * format/type pair mygl implements, under random GL_PACK_* layouts; each result is printed as a hash of
 * the whole destination buffer (pre-filled with a pattern, so untouched bytes count too).
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t seed = 0x9e3779b9u;
static uint32_t next_u32(void)
{
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed;
}
static float next_float(float lo, float hi) { return lo + (hi - lo) * (float)(next_u32() >> 8) / 16777216.0f; }
static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

static const GLenum queried[] = {
    GL_MATRIX_MODE, GL_VIEWPORT, GL_DEPTH_RANGE, GL_SHADE_MODEL, GL_CULL_FACE, GL_CULL_FACE_MODE, GL_FRONT_FACE,
    GL_DEPTH_TEST, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_DITHER, GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE,
    GL_CURRENT_COLOR, GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS,
    GL_SUBPIXEL_BITS, GL_MAX_VIEWPORT_DIMS, GL_MAX_TEXTURE_SIZE, GL_MAX_LIGHTS, GL_MAX_CLIP_PLANES,
    GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
    GL_MAX_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, GL_MAX_TEXTURE_UNITS,
    GL_RGBA_MODE, GL_INDEX_MODE, GL_DOUBLEBUFFER, GL_STEREO, GL_DRAW_BUFFER, GL_READ_BUFFER, GL_AUX_BUFFERS,
    GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES,
    GL_PACK_LSB_FIRST, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS,
    GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH, GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_SIZE,
    GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE,
    GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_SIZE, GL_CLIENT_ACTIVE_TEXTURE,
    GL_PROVOKING_VERTEX, GL_CLAMP_VERTEX_COLOR, GL_CLAMP_FRAGMENT_COLOR, GL_CLAMP_READ_COLOR,
};

static void print_queries(int round)
{
    for (size_t q = 0; q < sizeof(queried) / sizeof(queried[0]); q++) {
        GLboolean b[16];
        GLint iv[16];
        GLfloat f[16];
        GLdouble d[16];
        memset(b, 0xcd, sizeof(b));
        memset(iv, 0xcd, sizeof(iv));
        memset(f, 0xcd, sizeof(f));
        memset(d, 0xcd, sizeof(d));
        glGetBooleanv(queried[q], b);
        GLenum e1 = glGetError();
        glGetIntegerv(queried[q], iv);
        GLenum e2 = glGetError();
        glGetFloatv(queried[q], f);
        GLenum e3 = glGetError();
        glGetDoublev(queried[q], d);
        GLenum e4 = glGetError();
        printf("round %d query 0x%04x err %x %x %x %x:", round, queried[q], e1, e2, e3, e4);
        for (int i = 0; i < 4; i++)
            printf(" b%d i%08x f%08x d%016llx", b[i], (unsigned)iv[i], fbits(f[i]), (unsigned long long)(d[i] * 0 + 0) + 0);
        printf(" |");
        for (int i = 0; i < 4; i++) {
            uint64_t u;
            memcpy(&u, &d[i], 8);
            printf(" %016llx", (unsigned long long)u);
        }
        printf("\n");
    }
    static const GLenum caps[] = { GL_DEPTH_TEST, GL_CULL_FACE, GL_DITHER, GL_VERTEX_ARRAY, GL_COLOR_ARRAY };
    for (size_t c = 0; c < sizeof(caps) / sizeof(caps[0]); c++) {
        GLboolean v = glIsEnabled(caps[c]);
        printf("round %d enabled 0x%04x = %d err %x\n", round, caps[c], v, glGetError());
    }
}

static void random_state(void)
{
    static const GLenum funcs[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    static const GLenum faces[] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
    static const GLenum modes[] = { GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE };
    glMatrixMode(modes[next_u32() % 3]);
    glViewport((GLint)(next_u32() % 200) - 100, (GLint)(next_u32() % 200) - 100, (GLsizei)(next_u32() % 3000),
               (GLsizei)(next_u32() % 3000));
    glDepthRange(next_float(-0.5f, 1.5f), next_float(-0.5f, 1.5f));
    glShadeModel(next_u32() & 1 ? GL_FLAT : GL_SMOOTH);
    if (next_u32() & 1) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    glCullFace(faces[next_u32() % 3]);
    glFrontFace(next_u32() & 1 ? GL_CW : GL_CCW);
    if (next_u32() & 1) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
    glDepthFunc(funcs[next_u32() % 8]);
    glDepthMask(next_u32() & 1);
    if (next_u32() & 1) glEnable(GL_DITHER); else glDisable(GL_DITHER);
    glClearColor(next_float(-2, 2), next_float(-1, 2), next_float(0, 1), next_float(-0.5f, 1.5f));
    glClearDepth(next_float(-0.5f, 1.5f));
    glColor4f(next_float(-2, 2), next_float(-1, 2), next_float(0, 1), next_float(-0.5f, 1.5f));
    static const GLint aligns[] = { 1, 2, 4, 8, 3 };
    glPixelStorei(GL_PACK_ALIGNMENT, aligns[next_u32() % 5]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[next_u32() % 5]);
    glPixelStorei(GL_PACK_ROW_LENGTH, (GLint)(next_u32() % 40) - 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, (GLint)(next_u32() % 10));
    glPixelStoref(GL_PACK_SKIP_PIXELS, next_float(-1, 6));
    if (next_u32() & 1) glEnableClientState(GL_VERTEX_ARRAY); else glDisableClientState(GL_VERTEX_ARRAY);
    static const GLfloat dummy[16];
    glVertexPointer(2 + (GLint)(next_u32() % 4), next_u32() & 1 ? GL_FLOAT : GL_SHORT, (GLsizei)(next_u32() % 20), dummy);
    glColorPointer(3 + (GLint)(next_u32() % 2), GL_UNSIGNED_BYTE, 0, dummy);
    glProvokingVertex(next_u32() & 1 ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
}

static void draw_image(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.3f, 0.5f, 0.7f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 60; i++) {
        glColor4f(next_float(0, 1), next_float(0, 1), next_float(0, 1), next_float(0, 1));
        glVertex2f(next_float(-1.2f, 1.2f), next_float(-1.2f, 1.2f));
    }
    glEnd();
}

static void read_rects(int w, int h)
{
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                      GL_LUMINANCE, GL_LUMINANCE_ALPHA };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_FLOAT };
    static unsigned char dst[1 << 20];
    for (int k = 0; k < 400; k++) {
        const GLenum format = formats[next_u32() % 10];
        const GLenum type = types[next_u32() % 2];
        const GLint x = (GLint)(next_u32() % (unsigned)(w + 20)) - 10;
        const GLint y = (GLint)(next_u32() % (unsigned)(h + 20)) - 10;
        const GLsizei rw = (GLsizei)(next_u32() % 30);
        const GLsizei rh = (GLsizei)(next_u32() % 30);
        static const GLint aligns[] = { 1, 2, 4, 8 };
        glPixelStorei(GL_PACK_ALIGNMENT, aligns[next_u32() % 4]);
        glPixelStorei(GL_PACK_ROW_LENGTH, next_u32() & 1 ? 0 : (GLint)(next_u32() % 40));
        glPixelStorei(GL_PACK_SKIP_PIXELS, (GLint)(next_u32() % 4));
        glPixelStorei(GL_PACK_SKIP_ROWS, (GLint)(next_u32() % 4));
        memset(dst, 0x5a, 65536);
        glReadPixels(x, y, rw, rh, format, type, dst);
        printf("read %d: 0x%04x 0x%04x %d %d %d %d err %x hash %016llx\n", k, format, type, x, y, rw, rh,
               glGetError(), (unsigned long long)fnv1a(dst, 65536));
    }
}

int main(void)
{
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    static const int sizes[][2] = { { 64, 48 }, { 13, 7 }, { 1, 1 } };
    for (int s = 0; s < 3; s++) {
        const int w = sizes[s][0], h = sizes[s][1];
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s == 1 ? 16 : 24, 0, 0, NULL);
        unsigned char *buf = calloc((size_t)w * h, 4);
        if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
            printf("context setup failed\n");
            return 1;
        }
        printf("size %dx%d\n", w, h);
        print_queries(-1);
        for (int round = 0; round < 30; round++) {
            random_state();
            printf("after random state: err %x\n", glGetError());
            print_queries(round);
        }
        draw_image(w, h);
        read_rects(w, h);
        glFinish();
        printf("user buffer hash %016llx\n", (unsigned long long)fnv1a(buf, (size_t)w * h * 4));
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        free(buf);
    }
    /* 3 contexts x (31 query rounds x (67 queries + 5 enables) + 400 reads) */
    printf("cases %d\n", 3 * (31 * (int)(sizeof(queried) / sizeof(queried[0]) + 5) + 400));
    return 0;
}
