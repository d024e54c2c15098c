/* dropin.c: an ordinary OSMesa program, as a user would write it.
 *
 * It creates a context on a malloc'd RGBA buffer, clears, reads the picture back from its own buffer and with
 * glReadPixels, sets up a camera with glMatrixMode/glLoadIdentity/gluPerspective/glTranslatef/glRotatef and
 * prints the matrices and the OSMesa queries. Built once against the system OSMesa + GLU and once against mygl,
 * from this same source; CTest dropin_same_output requires identical output. (Vendor and renderer strings
 * legitimately differ, so they are not printed.)
 *
 * Output follows tests/matrix/compare_outputs.py: "# description", then "tag:kind values", last "cases N".
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 37
#define HEIGHT 23

static int checks;

static uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static void print_matrix(const char *tag, GLenum which)
{
    GLfloat m[16];
    memset(m, 0, sizeof m);
    glGetFloatv(which, m);
    printf("%s:f", tag);
    for (int i = 0; i < 16; i++) printf(" %08lx", (unsigned long)float_bits(m[i]));
    printf("\n");
    checks++;
}

static void print_ints(const char *tag, const GLint *v, int n)
{
    printf("%s:i", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)(uint32_t)v[i]);
    printf("\n");
    checks++;
}

/* FNV-1a over a block of bytes. */
static uint32_t checksum(const GLubyte *p, size_t n)
{
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 16777619u;
    return h;
}

static void print_pixel(const char *tag, const GLubyte *image, int x, int y)
{
    const GLubyte *p = image + ((size_t)y * WIDTH + (size_t)x) * 4;
    printf("%s(%d,%d):raw %02x %02x %02x %02x\n", tag, x, y, p[0], p[1], p[2], p[3]);
    checks++;
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    GLubyte *buffer = malloc(WIDTH * HEIGHT * 4);
    GLubyte *readback = malloc(WIDTH * HEIGHT * 4);
    if (!buffer || !readback) return 1;
    memset(buffer, 0x55, WIDTH * HEIGHT * 4);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    printf("# the context is current\n");
    printf("current:raw %d\n", OSMesaGetCurrentContext() == ctx);
    checks++;

    printf("# OSMesaGetIntegerv: WIDTH HEIGHT FORMAT TYPE ROW_LENGTH Y_UP\n");
    GLint q[6];
    OSMesaGetIntegerv(OSMESA_WIDTH, &q[0]);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &q[1]);
    OSMesaGetIntegerv(OSMESA_FORMAT, &q[2]);
    OSMesaGetIntegerv(OSMESA_TYPE, &q[3]);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &q[4]);
    OSMesaGetIntegerv(OSMESA_Y_UP, &q[5]);
    print_ints("osmesa", q, 6);

    printf("# GL_VIEWPORT and framebuffer bits (red, green, blue, alpha, depth, stencil)\n");
    GLint vp[4] = { -1, -1, -1, -1 };
    glGetIntegerv(GL_VIEWPORT, vp);
    print_ints("viewport", vp, 4);
    GLint bits[6];
    glGetIntegerv(GL_RED_BITS, &bits[0]);
    glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_BLUE_BITS, &bits[2]);
    glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
    glGetIntegerv(GL_DEPTH_BITS, &bits[4]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[5]);
    print_ints("bits", bits, 6);

    printf("# glClearColor(0.25, 0.5, 0.75, 1); glClear(colour | depth); the user buffer before any flush\n");
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    printf("unflushed-checksum:raw %08lx\n", (unsigned long)checksum(buffer, WIDTH * HEIGHT * 4));
    checks++;
    printf("# glFinish; the user buffer\n");
    glFinish();
    print_pixel("buffer", buffer, 0, 0);
    print_pixel("buffer", buffer, WIDTH - 1, 0);
    print_pixel("buffer", buffer, 0, HEIGHT - 1);
    print_pixel("buffer", buffer, WIDTH - 1, HEIGHT - 1);
    print_pixel("buffer", buffer, WIDTH / 2, HEIGHT / 2);
    printf("buffer-checksum:raw %08lx\n", (unsigned long)checksum(buffer, WIDTH * HEIGHT * 4));
    checks++;

    printf("# glReadPixels of the whole window, RGBA, unsigned bytes\n");
    memset(readback, 0xAA, WIDTH * HEIGHT * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    print_pixel("readpixels", readback, 0, 0);
    print_pixel("readpixels", readback, WIDTH - 1, HEIGHT - 1);
    printf("readpixels-checksum:raw %08lx\n", (unsigned long)checksum(readback, WIDTH * HEIGHT * 4));
    printf("readpixels-equals-buffer:raw %d\n", memcmp(readback, buffer, WIDTH * HEIGHT * 4) == 0);
    checks += 2;

    printf("# a second clear colour, a second glFinish\n");
    glClearColor(1.0f, 0.0f, 0.2f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    print_pixel("buffer", buffer, 3, 4);
    printf("buffer-checksum:raw %08lx\n", (unsigned long)checksum(buffer, WIDTH * HEIGHT * 4));
    checks++;

    printf("# camera: gluPerspective(60, w/h, 0.5, 100); glTranslatef(0, 0, -5); glRotatef(30, 1, 1, 0)\n");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)WIDTH / HEIGHT, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    print_matrix("projection", GL_PROJECTION_MATRIX);
    print_matrix("modelview", GL_MODELVIEW_MATRIX);
    glPushMatrix();
    glScalef(2.0f, 2.0f, 2.0f);
    glRotatef(-45.0f, 0.0f, 0.0f, 1.0f);
    print_matrix("modelview-pushed", GL_MODELVIEW_MATRIX);
    glPopMatrix();
    print_matrix("modelview-popped", GL_MODELVIEW_MATRIX);
    printf("error:e %x\n", (unsigned)glGetError());
    checks++;

    printf("# OSMesaGetColorBuffer: width, height, format, is it my buffer\n");
    GLint w = 0, h = 0, format = 0, bpv = 0;
    void *color = NULL, *depth = NULL;
    GLboolean ok = OSMesaGetColorBuffer(ctx, &w, &h, &format, &color);
    printf("colorbuffer:raw %d %d %d 0x%x %d\n", ok, w, h, (unsigned)format, color == (void *)buffer);
    checks++;

    printf("# OSMesaGetDepthBuffer: width, height, bytes per value, has data, value at (0,0) after the clear\n");
    ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth);
    unsigned long z = 0;
    if (ok && depth) {
        if (bpv == 2) z = ((const GLushort *)depth)[0];
        else if (bpv == 4) z = ((const GLuint *)depth)[0];
    }
    printf("depthbuffer:raw %d %d %d %d %d %08lx\n", ok, w, h, bpv, depth != NULL, z);
    checks++;

    printf("# OSMesaMakeCurrent again with a smaller buffer: OSMESA_WIDTH, OSMESA_HEIGHT, then GL_VIEWPORT\n");
    GLubyte *small = malloc(20 * 10 * 4);
    if (!small) return 1;
    if (!OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 20, 10)) {
        fprintf(stderr, "second OSMesaMakeCurrent failed\n");
        return 1;
    }
    GLint size[2];
    OSMesaGetIntegerv(OSMESA_WIDTH, &size[0]);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &size[1]);
    print_ints("osmesa-size", size, 2);
    glGetIntegerv(GL_VIEWPORT, vp);
    print_ints("viewport", vp, 4);
    glViewport(0, 0, 20, 10);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("small-buffer:raw %02x %02x %02x %02x\n", small[0], small[1], small[2], small[3]);
    checks++;
    print_matrix("modelview-after-rebind", GL_MODELVIEW_MATRIX);

    printf("# OSMesaPixelStore(OSMESA_Y_UP, 0), then OSMESA_Y_UP\n");
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint yup = -1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &yup);
    print_ints("y-up", &yup, 1);

    OSMesaDestroyContext(ctx);
    free(small);
    free(readback);
    free(buffer);
    printf("summary an ordinary OSMesa program's %d outputs\n", checks);
    printf("cases %d\n", checks);
    return 0;
}
