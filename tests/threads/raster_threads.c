/* raster_threads.c — multi-threaded rasterization (MYGL_NUM_THREADS) gives the single-threaded pixels.
 *
 * For each thread count the program creates a context (MYGL_NUM_THREADS is read at context creation),
 * draws large primitives through every per-fragment stage that a band split could disturb (depth and
 * stencil read-modify-write, blending, a mipmapped texture whose LOD reads the 2x2 quad across rows,
 * polygon stipple, smooth shading) and many small triangles (binned and drawn together), reads the
 * colour, depth and stencil buffers and an occlusion-query count, then presents a second frame of small
 * triangles alone (the threads that draw the bands also copy them to the user's buffer), and compares it
 * all byte for byte with the one-thread run.  It also checks that the worker threads really run (N - 1
 * more threads after the first large triangle) and that destroying the context stops them.  Run under
 * ThreadSanitizer too (scripts/run-tests.sh).
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 481   /* odd sizes: bands do not divide the rows evenly; large enough for triangles of
                 * TRI_PARALLEL_MIN_PIXELS (rasterize/triangle.c) */
#define H 321

struct frame {
    unsigned char color[W * H * 4];
    GLuint depth[W * H];
    GLubyte stencil[W * H];
    GLuint samples;
    unsigned char presented[W * H * 4];   /* the user's buffer after a frame of small triangles only */
};

static int thread_count(void)
{
    DIR *d = opendir("/proc/self/task");
    if (!d)
        return -1;
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (e->d_name[0] != '.')
            n++;
    closedir(d);
    return n;
}

static void make_texture(void)
{
    static unsigned char img[64 * 64 * 4];
    for (int level = 0, size = 64; size >= 1; level++, size /= 2) {
        for (int i = 0; i < size * size; i++) {
            const int x = i % size, y = i / size;
            img[4 * i + 0] = (unsigned char)((x * 37 + level * 50) & 255);
            img[4 * i + 1] = (unsigned char)((y * 53) & 255);
            img[4 * i + 2] = (unsigned char)(((x ^ y) * 29) & 255);
            img[4 * i + 3] = (unsigned char)(128 + level * 16);
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void small_triangles(void)
{
    /* 2400 small overlapping smooth triangles on the direct path (three layers of 800), no depth test:
     * the last one drawn over a pixel wins.  With several threads they are binned (more than
     * TRI_BIN_STREAM_MIN) and set up and drawn by all the threads, each band of rows by one thread across
     * all of them (rasterize/triangle_bin.c); a thread drawing rows of a band it did not take, or out of
     * order, changes pixels. */
    unsigned seed = 12345u;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 2400; i++) {
        const int c = i % 800;
        for (int k = 0; k < 3; k++) {
            seed = seed * 1103515245u + 12345u;
            const float jx = (float)((seed >> 8) % 1000u) / 1000.0f;
            seed = seed * 1103515245u + 12345u;
            const float jy = (float)((seed >> 8) % 1000u) / 1000.0f;
            const float cx = -2.2f + 4.4f * (float)(c % 40) / 40.0f, cy = -1.5f + 3.0f * (float)(c / 40) / 20.0f;
            glColor3f(jx, jy, (float)k * 0.4f);
            glVertex3f(cx + 0.5f * jx - 0.1f, cy + 0.5f * jy - 0.1f, -4.0f - jx - (float)(i % 7) * 0.1f);
        }
    }
    glEnd();
}

static GLuint draw(void)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.7, 0.7, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    small_triangles();

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);

    /* A receding textured floor (LOD varies row to row) and two interpenetrating smooth quads. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    make_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.9f, 0.8f);
    glTexCoord2f(0.0f, 0.0f);   glVertex3f(-6.0f, -1.0f, -1.5f);
    glTexCoord2f(8.0f, 0.0f);   glVertex3f(6.0f, -1.0f, -1.5f);
    glTexCoord2f(8.0f, 40.0f);  glVertex3f(6.0f, -1.0f, -29.0f);
    glTexCoord2f(0.0f, 40.0f);  glVertex3f(-6.0f, -1.0f, -29.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    GLuint query;
    glGenQueries(1, &query);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-2.0f, -1.5f, -3.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(2.5f, -1.2f, -5.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.2f, 2.0f, -2.5f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 0.0f, 0.6f); glVertex3f(-2.5f, 1.2f, -4.0f);
    glColor4f(0.0f, 1.0f, 1.0f, 0.3f); glVertex3f(2.5f, 1.5f, -2.2f);
    glColor4f(1.0f, 0.0f, 1.0f, 0.9f); glVertex3f(0.0f, -1.8f, -3.5f);
    glEnd();
    glDisable(GL_BLEND);

    static GLubyte stipple[128];
    for (int i = 0; i < 128; i++)
        stipple[i] = (GLubyte)(i * 11 + 0x5a);
    glPolygonStipple(stipple);
    glEnable(GL_POLYGON_STIPPLE);
    glDisable(GL_DEPTH_TEST);
    glRectf(-1.0f, -0.5f, 1.0f, 0.4f);
    glDisable(GL_POLYGON_STIPPLE);

    GLuint samples = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
    glDeleteQueries(1, &query);
    glDeleteTextures(1, &tex);
    return samples;
}

static int render(int threads, struct frame *f)
{
    char value[16];
    snprintf(value, sizeof(value), "%d", threads);
    setenv("MYGL_NUM_THREADS", value, 1);
    static unsigned char buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "raster_threads: cannot create a context\n");
        return 1;
    }
    const int before = thread_count();
    f->samples = draw();
    glFinish();
    const int during = thread_count();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, f->color);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, f->depth);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, f->stencil);
    /* A second frame of small triangles only, ended by glFinish: with several threads the workers that
     * drew each band of rows also copy it to the user's buffer (present.c). */
    glDisable(GL_STENCIL_TEST);   /* the direct path: what is binned */
    glDisable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    small_triangles();
    glFinish();
    memcpy(f->presented, buffer, sizeof(f->presented));
    const GLenum err = glGetError();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    const int after = thread_count();
    int failed = 0;
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "raster_threads: %d threads: GL error 0x%04x\n", threads, err);
        failed = 1;
    }
    /* Workers (threads - 1 besides the caller) start at the first large triangle and stop with the
     * context: destroying it removes exactly that many threads.  (Not compared with `before`: a
     * sanitizer runtime may start a thread of its own at the first pthread_create.) */
    if (during - after != threads - 1 || (threads == 1 && during != before)) {
        fprintf(stderr, "raster_threads: MYGL_NUM_THREADS=%d: process threads %d before drawing, %d after, "
                "%d once the context is destroyed (expected %d fewer)\n", threads, before, during, after,
                threads - 1);
        failed = 1;
    }
    printf("MYGL_NUM_THREADS=%d: %d worker threads while drawing, %u samples passed\n", threads, during - after,
           f->samples);
    return failed;
}

int main(void)
{
    static struct frame one, many;
    int failed = render(1, &one);
    if (one.samples == 0) {
        fprintf(stderr, "raster_threads: the occlusion query counted nothing\n");
        failed = 1;
    }
    static const int counts[] = {2, 3, 4, 7};
    for (size_t i = 0; i < sizeof(counts) / sizeof(counts[0]); i++) {
        failed |= render(counts[i], &many);
        const char *what = memcmp(one.color, many.color, sizeof(one.color)) ? "colour"
                         : memcmp(one.depth, many.depth, sizeof(one.depth)) ? "depth"
                         : memcmp(one.stencil, many.stencil, sizeof(one.stencil)) ? "stencil"
                         : one.samples != many.samples ? "occlusion count"
                         : memcmp(one.presented, many.presented, sizeof(one.presented)) ? "presented frame" : NULL;
        if (what) {
            fprintf(stderr, "raster_threads: %d threads: the %s differs from one thread's\n", counts[i], what);
            failed = 1;
        }
    }
    puts(failed ? "raster_threads: FAIL" : "raster_threads: PASS (2, 3, 4, 7 threads identical to 1)");
    return failed;
}
