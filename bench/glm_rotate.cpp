// glm_rotate — the matrix workload's 1 000 000 "load identity, rotate" pairs done with glm::rotate on a
// glm::mat4 (float), the same angle and axis sequence as workloads/matrix.c, to put mygl's and OSMesa's
// glRotatef next to a plain header-only maths library.  Prints one JSON line like the harness does.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

static unsigned long long now_ns()
{
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (unsigned long long)ts.tv_sec * 1000000000ull + (unsigned long long)ts.tv_nsec;
}

static glm::mat4 frame(int index)
{
    float a = 1.0f + (float)(index % 7);
    glm::mat4 m(1.0f);
    for (int i = 0; i < 1000000; ++i) {
        m = glm::rotate(glm::mat4(1.0f), glm::radians(a), glm::vec3(1.0f, (float)(i & 7) * 0.25f, 0.5f));
        a += 0.001f;
        if (a > 359.0f)
            a -= 358.0f;
    }
    return m;
}

int main(int argc, char **argv)
{
    double min_time = 1.0;
    long frames = -1;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--min-time") && i + 1 < argc)
            min_time = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = std::atol(argv[++i]);
    }
    volatile float sink = frame(0)[1][2];
    long n = 0;
    unsigned long long start = now_ns(), end = start;
    while (frames >= 0 ? n < frames : (n == 0 || end - start < (unsigned long long)(min_time * 1e9))) {
        glm::mat4 m = frame((int)n + 1);
        sink = sink + m[0][1];
        ++n;
        end = now_ns();
    }
    std::printf("{\"workload\":\"matrix_glm\",\"frames\":%ld,\"ns_per_frame\":%.1f,\"sink\":%g}\n", n,
                n ? (double)(end - start) / (double)n : 0.0, (double)sink);
    return 0;
}
