/* The smallest useful mygl program: an off-screen OSMesa context, one clear, one pixel check.
 * Built against an installed mygl by tests/install/run_install_consumer.sh; prints OK on success. */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>

enum { WIDTH = 8, HEIGHT = 4 };

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "consumer: OSMesaCreateContextExt failed\n");
        return 1;
    }
    unsigned char *buffer = calloc((size_t)WIDTH * HEIGHT, 4);
    if (!buffer) {
        fprintf(stderr, "consumer: out of memory\n");
        OSMesaDestroyContext(ctx);
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "consumer: OSMesaMakeCurrent failed\n");
        free(buffer);
        OSMesaDestroyContext(ctx);
        return 1;
    }

    /* 0.2, 0.4 and 0.6 times 255 are 51, 102 and 153 to within far less than half a step,
     * whatever the rounding of the float-to-unorm conversion. */
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();

    int ok = 1;
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "consumer: glGetError() = 0x%04x\n", (unsigned)err);
        ok = 0;
    }
    static const unsigned char expected[4] = {51, 102, 153, 255};
    static const int probes[][2] = {{0, 0}, {WIDTH - 1, HEIGHT - 1}, {WIDTH / 2, HEIGHT / 2}};
    for (size_t i = 0; i < sizeof probes / sizeof probes[0]; i++) {
        const unsigned char *p = buffer + ((size_t)probes[i][1] * WIDTH + (size_t)probes[i][0]) * 4;
        for (int c = 0; c < 4; c++) {
            if (p[c] != expected[c]) {
                fprintf(stderr, "consumer: pixel (%d,%d) = %u,%u,%u,%u, expected %u,%u,%u,%u\n",
                        probes[i][0], probes[i][1], p[0], p[1], p[2], p[3],
                        expected[0], expected[1], expected[2], expected[3]);
                ok = 0;
                break;
            }
        }
    }

    OSMesaDestroyContext(ctx);
    free(buffer);
    if (!ok)
        return 1;
    puts("OK");
    return 0;
}
