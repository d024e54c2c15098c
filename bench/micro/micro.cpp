// micro.cpp — Google Benchmark micro-benchmarks of single GL calls: glRotatef, glMultMatrixf, one small
// triangle (glBegin..glEnd + glFinish), one full-screen quad at 512x512 (+ glFinish).  Built as
// bench_micro_mygl (mygl only) and bench_micro_osmesa (the same source against OSMesa) for context.
// Timings only: nothing here decides pass/fail.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <vector>

namespace {

struct Context {
    std::vector<unsigned char> buf;
    OSMesaContext ctx = nullptr;
    Context(int w, int h, int depth) : buf((size_t)w * h * 4)
    {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 0, 0, nullptr);
        if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h))
            std::abort();
    }
    ~Context()
    {
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx);
    }
};

void BM_glRotatef(benchmark::State &state)
{
    Context c(16, 16, 0);
    glMatrixMode(GL_MODELVIEW);
    float a = 1.0f;
    for (auto _ : state) {
        glLoadIdentity();
        glRotatef(a, 1.0f, 0.5f, 0.25f);
        a = a > 300.0f ? 1.0f : a + 0.37f;
    }
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    benchmark::DoNotOptimize(m[0]);
}
BENCHMARK(BM_glRotatef);

void BM_glMultMatrixf(benchmark::State &state)
{
    Context c(16, 16, 0);
    static const GLfloat r[16] = {0.36f, 0.48f, -0.8f, 0, -0.8f, 0.6f, 0, 0, 0.48f, 0.64f, 0.6f, 0, 0.1f, 0.2f, 0.3f, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    long n = 0;
    for (auto _ : state) {
        glMultMatrixf(r);
        if ((++n & 1023) == 0)
            glLoadIdentity();
    }
}
BENCHMARK(BM_glMultMatrixf);

void BM_SmallTriangle(benchmark::State &state)
{
    Context c(256, 256, 0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    float x = 10.0f;
    for (auto _ : state) {
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.0f, 0.0f);
        glVertex2f(x, 10.0f);
        glColor3f(0.0f, 1.0f, 0.0f);
        glVertex2f(x + 6.0f, 11.0f);
        glColor3f(0.0f, 0.0f, 1.0f);
        glVertex2f(x + 2.0f, 16.0f);
        glEnd();
        glFinish();
        x = x > 200.0f ? 10.0f : x + 1.25f;
    }
}
BENCHMARK(BM_SmallTriangle);

void BM_FullScreenQuad(benchmark::State &state)
{
    Context c(512, 512, 24);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (auto _ : state) {
        glBegin(GL_QUADS);
        glColor3f(1.0f, 0.0f, 0.0f);
        glVertex2f(-1.0f, -1.0f);
        glColor3f(0.0f, 1.0f, 0.0f);
        glVertex2f(1.0f, -1.0f);
        glColor3f(0.0f, 0.0f, 1.0f);
        glVertex2f(1.0f, 1.0f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(-1.0f, 1.0f);
        glEnd();
        glFinish();
    }
    state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_FullScreenQuad)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
