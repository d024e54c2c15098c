/*
 * buffer_types_dump.c — every OSMesa colour-buffer format x type pair: whether OSMesaCreateContextExt and
 * OSMesaMakeCurrent accept it, what OSMesaGetColorBuffer and OSMesaGetIntegerv report, the colour bits,
 * and, where it renders, the user buffer's bytes after a clear and a smooth triangle (printed as a hash
 * and a few raw pixels), plus glReadPixels as GL_FLOAT, GL_UNSIGNED_SHORT and GL_UNSIGNED_BYTE.
 * Built for mygl and OSMesa; the outputs must be identical.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_UNSIGNED_SHORT_5_6_5
#define GL_UNSIGNED_SHORT_5_6_5 0x8363
#endif
#ifndef GL_HALF_FLOAT
#define GL_HALF_FLOAT 0x140B
#endif

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

static void hexdump(const char *what, const unsigned char *p, size_t n)
{
    printf("  %s", what);
    for (size_t i = 0; i < n; i++)
        printf("%s%02x", i % 4 ? "" : " ", p[i]);
    printf("\n");
}

static uint32_t seed;
static float rndf(void)
{
    seed ^= seed << 13; seed ^= seed >> 17; seed ^= seed << 5;
    return (float)(seed >> 8) / 16777216.0f;
}

/* Mode 0: a clear and one smooth triangle.  Modes 1..9: 40 random smooth triangles over a clear, with
 * 1 alpha blending, 2 additive blending, 3 GL_XOR logic op, 4 perspective + alpha blending, 5 a clear
 * colour outside [0, 1], 6 DST_COLOR/SRC_COLOR, 7 SRC_ALPHA_SATURATE with GL_FUNC_SUBTRACT, 8 a
 * constant colour outside [0, 1], 9 colour mask (1, 0, 1, 0) and OSMesaColorClamp(GL_TRUE), 10 equal
 * factors (SRC_ALPHA, SRC_ALPHA) with GL_FUNC_REVERSE_SUBTRACT, 11 the alpha test (GL_GREATER 0.5). */
static void draw_scene(int mode)
{
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    if (mode == 5)
        glClearColor(-0.5f, 1.5f, 0.3f, 2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (mode == 0) {
        glBegin(GL_TRIANGLES);
        glColor4f(1, 0, 0, 1);    glVertex2f(-0.9f, -0.9f);
        glColor4f(0, 1, 0, 0.5f); glVertex2f(0.9f, -0.7f);
        glColor4f(0, 0, 1, 0.2f); glVertex2f(-0.1f, 0.9f);
        glEnd();
        glFinish();
        return;
    }
    seed = 12345u + (uint32_t)mode;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (mode == 4)
        glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    if (mode == 1 || mode == 4 || mode == 5) { glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }
    if (mode == 2) { glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); }
    if (mode == 3) { glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR); }
    if (mode == 6) { glEnable(GL_BLEND); glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR); }
    if (mode == 7) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_DST_ALPHA);
        glBlendEquation(GL_FUNC_SUBTRACT);
    }
    if (mode == 8) {
        glEnable(GL_BLEND);
        glBlendColor(0.3f, 0.7f, 1.5f, -0.2f);
        glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
    }
    if (mode == 10) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_SRC_ALPHA);
        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    }
    if (mode == 11) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.5f);
    }
    if (mode == 9) {
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        OSMesaColorClamp(GL_TRUE);
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 40; i++)
        for (int k = 0; k < 3; k++) {
            glColor4f(rndf() * 1.4f - 0.2f, rndf(), rndf(), rndf());
            if (mode == 4)
                glVertex3f(rndf() * 6 - 3, rndf() * 6 - 3, -1.5f - rndf() * 5);
            else
                glVertex2f(rndf() * 2.2f - 1.1f, rndf() * 2.2f - 1.1f);
        }
    glEnd();
    glFinish();
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_ALPHA_TEST);
    glBlendEquation(GL_FUNC_ADD);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    OSMesaColorClamp(GL_FALSE);
}

int main(void)
{
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    const struct { GLenum e; const char *n; } formats[] = {
        { OSMESA_COLOR_INDEX, "COLOR_INDEX" }, { OSMESA_RGBA, "RGBA" }, { OSMESA_BGRA, "BGRA" },
        { OSMESA_ARGB, "ARGB" }, { OSMESA_RGB, "RGB" }, { OSMESA_BGR, "BGR" }, { OSMESA_RGB_565, "RGB_565" },
        { 0x1234, "bogus" },
    };
    const struct { GLenum e; const char *n; } types[] = {
        { GL_UNSIGNED_BYTE, "UNSIGNED_BYTE" }, { GL_BYTE, "BYTE" }, { GL_UNSIGNED_SHORT, "UNSIGNED_SHORT" },
        { GL_SHORT, "SHORT" }, { GL_UNSIGNED_INT, "UNSIGNED_INT" }, { GL_INT, "INT" }, { GL_FLOAT, "FLOAT" },
        { GL_HALF_FLOAT, "HALF_FLOAT" }, { GL_UNSIGNED_SHORT_5_6_5, "UNSIGNED_SHORT_5_6_5" },
    };
    enum { W = 40, H = 30 };
    /* big enough for 16 bytes per pixel */
    static unsigned char buf[W * H * 16];
    int cases = 0;
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
            printf("%s x %s:", formats[f].n, types[t].n);
            cases++;
            OSMesaContext ctx = OSMesaCreateContextExt(formats[f].e, 0, 0, 0, NULL);
            if (!ctx) {
                printf(" create refused\n");
                continue;
            }
            memset(buf, 0x55, sizeof buf);
            GLboolean ok = OSMesaMakeCurrent(ctx, buf, types[t].e, W, H);
            printf(" create ok, make current %s\n", ok ? "ok" : "refused");
            GLint cw = -1, ch = -1, cf = -1;
            void *cp = (void *)1;
            GLboolean gr = OSMesaGetColorBuffer(ctx, &cw, &ch, &cf, &cp);
            printf("  get color buffer %d: %d x %d format 0x%x pointer %s\n", gr, cw, ch, (unsigned)cf,
                   cp == buf ? "buffer" : cp == NULL ? "null" : "other");
            if (ok) {
                GLint v[4] = { -1, -1, -1, -1 };
                OSMesaGetIntegerv(OSMESA_WIDTH, &v[0]);
                OSMesaGetIntegerv(OSMESA_HEIGHT, &v[1]);
                OSMesaGetIntegerv(OSMESA_FORMAT, &v[2]);
                OSMesaGetIntegerv(OSMESA_TYPE, &v[3]);
                printf("  integerv width %d height %d format 0x%x type 0x%x\n", v[0], v[1], (unsigned)v[2],
                       (unsigned)v[3]);
                GLint bits[4];
                glGetIntegerv(GL_RED_BITS, &bits[0]);
                glGetIntegerv(GL_GREEN_BITS, &bits[1]);
                glGetIntegerv(GL_BLUE_BITS, &bits[2]);
                glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
                printf("  bits %d %d %d %d\n", bits[0], bits[1], bits[2], bits[3]);
                GLboolean rgba_mode = 0;
                glGetBooleanv(GL_RGBA_MODE, &rgba_mode);
                printf("  rgba mode %d err 0x%x\n", rgba_mode, glGetError());
                /* llvmpipe's stores into 24- and 48-bit RGB buffers are broken in Mesa 22.3 (fragments are
                 * written as 4-channel pixels into 3-channel slots, and a 48-bit clear writes nothing;
                 * docs/llvmpipe-measured.md "Buffer types"): mygl stores those pixels correctly, so
                 * their contents are not compared here. */
                const bool broken_rgb = formats[f].e == OSMESA_RGB &&
                                        (types[t].e == GL_UNSIGNED_BYTE || types[t].e == GL_UNSIGNED_SHORT);
                for (int mode = 0; mode < 12 && !broken_rgb; mode++) {
                    memset(buf, 0x55, sizeof buf);
                    draw_scene(mode);
                    static float fl[W * H * 4];
                    static unsigned short us[W * H * 4];
                    static unsigned char ub[W * H * 4];
                    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, fl);
                    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_SHORT, us);
                    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, ub);
                    cases++;
                    printf("  mode %d: user buffer %016llx read float %016llx ushort %016llx ubyte %016llx err 0x%x\n",
                           mode, (unsigned long long)fnv1a(buf, sizeof buf),
                           (unsigned long long)fnv1a((unsigned char *)fl, sizeof fl),
                           (unsigned long long)fnv1a((unsigned char *)us, sizeof us),
                           (unsigned long long)fnv1a(ub, sizeof ub), glGetError());
                    if (mode == 0) {
                        hexdump("first pixels", buf, 32);
                        const int px = (3 * W + 3) * 4;
                        printf("  pixel (3,3) float %a %a %a %a ushort %u %u %u %u ubyte %u %u %u %u\n",
                               fl[px], fl[px + 1], fl[px + 2], fl[px + 3], us[px], us[px + 1], us[px + 2],
                               us[px + 3], ub[px], ub[px + 1], ub[px + 2], ub[px + 3]);
                    }
                }
                if (broken_rgb)
                    printf("  contents not compared (llvmpipe's broken RGB store)\n");
                OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            }
            OSMesaDestroyContext(ctx);
        }
    }
    printf("cases %d\n", cases);
    return 0;
}
