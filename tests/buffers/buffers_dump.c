/*
 * buffers_dump.c — buffer objects (vertex and index data in GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER,
 * glBufferSubData, glMapBuffer) and GL_SAMPLES_PASSED occlusion queries: the errors, the queried state,
 * the query results and a hash of the rendered image, printed for the mygl and OSMesa builds.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1   /* Mesa's gl.h declares GL 1.5 entry points only with this */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>

static uint32_t seed = 12345u;
static float rnd(float lo, float hi)
{
    seed ^= seed << 13; seed ^= seed >> 17; seed ^= seed << 5;
    return lo + (hi - lo) * (float)(seed >> 8) / 16777216.0f;
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

struct vtx { GLfloat pos[3]; GLubyte color[4]; };

int main(void)
{
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    enum { W = 96, H = 72, N = 600 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc(W * H, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    int cases = 0;
    static struct vtx verts[N];
    static GLushort idx[N];
    for (int i = 0; i < N; i++) {
        for (int k = 0; k < 3; k++) verts[i].pos[k] = rnd(-1.1f, 1.1f);
        for (int k = 0; k < 4; k++) verts[i].color[k] = (GLubyte)(rnd(0, 255.99f));
        idx[i] = (GLushort)((i * 7) % N);
    }
    GLuint bufs[3];
    glGenBuffers(3, bufs);
    printf("gen %u %u %u err %x isbuffer-before-bind %d\n", bufs[0], bufs[1], bufs[2], glGetError(), glIsBuffer(bufs[0]));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof(verts), verts, GL_STATIC_DRAW);
    GLint v = -1;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    printf("size %d err %x isbuffer %d\n", v, glGetError(), glIsBuffer(bufs[0]));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(idx), idx, GL_DYNAMIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), (const void *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), (const void *)offsetof(struct vtx, color));
    GLint bindings[4];
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &bindings[0]);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &bindings[1]);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &bindings[2]);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &bindings[3]);
    printf("bindings %d %d %d %d err %x\n", bindings[0], bindings[1], bindings[2], bindings[3], glGetError());
    cases += 3;

    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint q[2];
    glGenQueries(2, q);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glDrawArrays(GL_TRIANGLES, 0, N / 2);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glDrawElements(GL_TRIANGLES, N / 2, GL_UNSIGNED_SHORT, (const void *)(sizeof(GLushort) * (N / 2)));
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint r0 = 0, r1 = 0, avail = 0;
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &r0);
    glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &r1);
    glGetQueryObjectuiv(q[1], GL_QUERY_RESULT_AVAILABLE, &avail);
    printf("samples %u %u available %u err %x isquery %d\n", r0, r1, avail, glGetError(), glIsQuery(q[0]));
    cases += 2;

    /* Update part of the vertex buffer through glBufferSubData and glMapBuffer, then draw quads. */
    for (int i = 0; i < 40; i++)
        verts[i].pos[2] = -0.9f;
    glBufferSubData(GL_ARRAY_BUFFER, 0, 40 * sizeof(struct vtx), verts);
    /* (Writing through the glMapBuffer pointer crashes Mesa 22.3's OSMesa, so the mapping is only
     * checked for its state, not written.) */
    struct vtx *m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    GLint mapped = -1;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
    printf("map %s mapped %d err %x\n", m ? "ok" : "null", mapped, glGetError());
    printf("unmap %d err %x\n", glUnmapBuffer(GL_ARRAY_BUFFER), glGetError());
    printf("unmap again %d err %x\n", glUnmapBuffer(GL_ARRAY_BUFFER), glGetError());
    glDrawArrays(GL_QUADS, 0, 80);
    cases += 3;

    /* Errors. */
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW); printf("negative size err %x\n", glGetError());
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, 0x1234); printf("bad usage err %x\n", glGetError());
    glBufferData(0x1234, 4, NULL, GL_STATIC_DRAW); printf("bad target err %x\n", glGetError());
    glBufferSubData(GL_ARRAY_BUFFER, sizeof(verts) - 4, 8, verts); printf("sub past end err %x\n", glGetError());
    glBeginQuery(GL_SAMPLES_PASSED, 0); printf("begin query 0 err %x\n", glGetError());
    glEndQuery(GL_SAMPLES_PASSED); printf("end without begin err %x\n", glGetError());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW); printf("no buffer bound err %x\n", glGetError());
    glDeleteBuffers(3, bufs);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    printf("after delete: vertex array binding %d isbuffer %d err %x\n", v, glIsBuffer(bufs[0]), glGetError());
    cases += 8;

    glFinish();
    printf("image %016llx\n", (unsigned long long)fnv1a(buf, W * H * 4));
    printf("cases %d\n", cases + 1);
    return 0;
}
