/* threads_concurrent.c — several contexts rendering at once, one current per thread.
 *
 * Four different scenes are first rendered one after the other on the main thread (the reference images); then
 * four threads each create their own context, wait on a barrier so they all run at the same time, and render
 * their scene ITERATIONS times (a new context every few iterations, glReadPixels and feedback mixed in). Every
 * image must be byte-identical to its single-threaded reference. Meant to be run under ThreadSanitizer too
 * (docs/fuzzing.md, "Threads").
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NTHREADS 4
#define ITERATIONS 200
#define W 96
#define H 72

struct result {
    unsigned char color[W * H * 4];
    unsigned char read[W * H * 4];
    GLfloat feedback[64];
    GLint feedback_n;
    GLfloat modelview[16];
};

static void scene_geometry(int scene, int frame)
{
    (void)frame;
    switch (scene) {
    case 0:   /* smooth fan under a perspective camera, depth tested */
        glMatrixMode(GL_PROJECTION);
        gluPerspective(50.0, (double)W / H, 0.5, 20.0);
        glMatrixMode(GL_MODELVIEW);
        gluLookAt(0.3, 0.4, 3.0, 0, 0, 0, 0, 1, 0);
        glEnable(GL_DEPTH_TEST);
        glBegin(GL_TRIANGLE_FAN);
        glColor3f(1, 1, 1);
        glVertex3f(0, 0, 0.5f);
        for (int k = 0; k <= 12; k++) {
            float a = (float)k * 0.5235988f;
            glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)k / 12.0f);
            glVertex3f(cosf(a), sinf(a), -0.3f);
        }
        glEnd();
        break;
    case 1: { /* flat-shaded strip through vertex arrays, culling on */
        static GLfloat v[24][3], c[24][4];
        for (int k = 0; k < 24; k++) {
            v[k][0] = -1.0f + (float)(k / 2) * 0.18f;
            v[k][1] = (k & 1) ? 0.6f : -0.6f + 0.05f * (float)k;
            v[k][2] = 0.1f * (float)(k % 5);
            c[k][0] = (float)k / 24.0f; c[k][1] = 1.0f - (float)k / 24.0f; c[k][2] = 0.3f; c[k][3] = 1.0f;
        }
        glShadeModel(GL_FLAT);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glOrtho(-1.2, 1.2, -1, 1, -2, 2);
        glVertexPointer(3, GL_FLOAT, 0, v);
        glColorPointer(4, GL_FLOAT, 0, c);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 24);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
        break;
    }
    case 2: { /* many small rotated quads, clipped at the borders, matrix stack in use */
        glMatrixMode(GL_PROJECTION);
        glFrustum(-1, 1, -0.75, 0.75, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(0, 0, -3);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        for (int k = 0; k < 40; k++) {
            glPushMatrix();
            glRotatef((float)k * 9.0f, 0.2f, 0.3f, 1.0f);
            glTranslatef(1.6f * sinf((float)k), 1.2f * cosf((float)k * 0.7f), 0.05f * (float)k - 1.0f);
            glBegin(GL_QUADS);
            glColor3f((float)(k % 3) * 0.5f, (float)(k % 5) * 0.25f, 0.8f);
            glVertex2f(-0.3f, -0.3f);
            glVertex2f(0.3f, -0.3f);
            glColor3f(0.1f, 0.9f, (float)(k % 7) / 7.0f);
            glVertex2f(0.3f, 0.3f);
            glVertex2f(-0.3f, 0.3f);
            glEnd();
            glPopMatrix();
        }
        break;
    }
    default: { /* indexed polygon mesh, w != 1, a viewport smaller than the buffer */
        static GLfloat v[9][4];
        static const GLubyte idx[] = { 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7 };
        for (int k = 0; k < 9; k++) {
            float w = 1.0f + 0.25f * (float)(k % 3);
            v[k][0] = (-0.9f + 0.9f * (float)(k % 3)) * w;
            v[k][1] = (-0.9f + 0.9f * (float)(k / 3) + 0.1f * (float)(k % 2)) * w;
            v[k][2] = 0.2f * (float)(k % 4) * w - 0.3f;
            v[k][3] = w;
        }
        glViewport(8, 4, W - 20, H - 10);
        glRotatef(17.0f, 0, 0, 1);
        glColor4f(0.9f, 0.4f, 0.1f, 1.0f);
        glVertexPointer(4, GL_FLOAT, 0, v);
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawElements(GL_TRIANGLES, (GLsizei)sizeof idx, GL_UNSIGNED_BYTE, idx);
        glDisableClientState(GL_VERTEX_ARRAY);
        break;
    }
    }
}

static void render(int scene, OSMesaContext ctx, unsigned char *buf, struct result *r, int frame)
{
    memset(buf, 0, (size_t)W * H * 4);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(2);
    }
    /* Reset what earlier frames of this context changed. */
    glViewport(0, 0, W, H);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f * (float)scene, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene_geometry(scene, frame);
    glGetFloatv(GL_MODELVIEW_MATRIX, r->modelview);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, r->read);
    /* A feedback pass of one triangle in the scene's transform. */
    glFeedbackBuffer(64, GL_3D_COLOR, r->feedback);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0);
    glVertex3f(0.5f, -0.5f, 0);
    glVertex3f(0, 0.5f, 0);
    glEnd();
    r->feedback_n = glRenderMode(GL_RENDER);
    glFinish();
    memcpy(r->color, buf, sizeof r->color);
}

static struct result reference[NTHREADS];
static pthread_barrier_t barrier;
static int failures[NTHREADS];

static int same(const struct result *a, const struct result *b)
{
    return !memcmp(a->color, b->color, sizeof a->color) && !memcmp(a->read, b->read, sizeof a->read) &&
           a->feedback_n == b->feedback_n &&
           !memcmp(a->feedback, b->feedback, sizeof(GLfloat) * (size_t)(a->feedback_n > 0 ? a->feedback_n : 0)) &&
           !memcmp(a->modelview, b->modelview, sizeof a->modelview);
}

static void *worker(void *arg)
{
    const int scene = (int)(size_t)arg;
    unsigned char *buf = malloc((size_t)W * H * 4);
    struct result *r = malloc(sizeof *r);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    pthread_barrier_wait(&barrier);
    for (int it = 0; it < ITERATIONS; it++) {
        if (it % 4 == 3) {   /* a fresh context now and then: creation and destruction race the others */
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(ctx);
            ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        }
        memset(r, 0, sizeof *r);
        render(scene, ctx, buf, r, it);
        if (OSMesaGetCurrentContext() != ctx) failures[scene]++;
        if (!same(r, &reference[scene])) failures[scene]++;
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(r);
    free(buf);
    return NULL;
}

int main(void)
{
    unsigned char *buf = malloc((size_t)W * H * 4);
    for (int s = 0; s < NTHREADS; s++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        render(s, ctx, buf, &reference[s], 0);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        int lit = 0;
        for (int k = 0; k < W * H; k++) lit += memcmp(reference[s].color + 4 * k, reference[s].color, 4) != 0;
        printf("scene %d: reference rendered, %d pixels differ from the corner, feedback %d values\n", s, lit,
               reference[s].feedback_n);
        if (lit == 0) {
            printf("FAIL scene %d draws nothing: the comparison would be meaningless\n", s);
            return 1;
        }
    }
    free(buf);
    /* The main thread has no current context from here on. */
    pthread_barrier_init(&barrier, NULL, NTHREADS);
    pthread_t t[NTHREADS];
    for (int s = 0; s < NTHREADS; s++) pthread_create(&t[s], NULL, worker, (void *)(size_t)s);
    for (int s = 0; s < NTHREADS; s++) pthread_join(t[s], NULL);
    pthread_barrier_destroy(&barrier);
    int bad = 0;
    for (int s = 0; s < NTHREADS; s++) {
        printf("thread %d (scene %d): %d of %d frames differ from the single-threaded image\n", s, s, failures[s],
               ITERATIONS);
        bad += failures[s];
    }
    printf(bad ? "FAIL\n" : "PASS: %d threads x %d frames byte-identical\n", NTHREADS, ITERATIONS);
    return bad ? 1 : 0;
}
