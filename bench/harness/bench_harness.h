/*
 * bench_harness.h — the frame loop shared by every benchmark workload.
 *
 * A workload is one C file (bench/workloads/<name>.c) in plain GL 1.x + the OSMesa API.  It includes this
 * header, defines a `static const struct bench_workload workload = {...}` and ends with BENCH_MAIN(workload).
 * The same file is compiled twice: against mygl (mygl's include dir first, linked to libmygl only) and
 * against the system OSMesa + GLU.  The two executables run in separate processes; bench/run_bench.py
 * interleaves them and compares.
 *
 * Command line of a workload executable:
 *   --min-time S   time frames until at least S seconds have passed (default 1.0)
 *   --frames N     exactly N timed frames (overrides --min-time)
 *   --max-frames N upper bound on timed frames with --min-time (default 1000000)
 *   --dump PATH    after the last frame, write the user's colour buffer (width*height*4 bytes, as
 *                  OSMesaMakeCurrent's buffer holds it) followed by the 16 floats of GL_MODELVIEW_MATRIX
 * Every frame really finishes: frame(i) is followed by glFinish() and a one-pixel glReadPixels.
 * The first frame (index 0) is timed on its own and not counted in the steady-state figure.
 *
 * Output: one line of JSON on stdout:
 *   {"workload":..., "frames":N, "ns_per_frame":..., "first_frame_ns":..., "setup_ns":...,
 *    "context_ns":..., "t_main_ns":..., "t_first_frame_done_ns":..., "gl_error":"0x0000", "pixel":[r,g,b,a],
 *    "vmhwm_kib":peak RSS}
 * t_* are CLOCK_MONOTONIC (the clock Python's time.monotonic_ns() reads), so the driver can subtract the
 * moment it spawned the process.  Exit status 0 on success, 2 on a GL error, 1 on any other failure.
 */
#ifndef MYGL_BENCH_HARNESS_H
#define MYGL_BENCH_HARNESS_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* clock_gettime under -std=c11 */
#endif

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct bench_workload {
    const char *name;
    int width, height;
    int depth_bits;                 /* passed to OSMesaCreateContextExt */
    void (*setup)(void);            /* once, after the context is current (may be NULL) */
    void (*frame)(int index);       /* draws frame `index`; the harness adds glFinish + readback */
    int probe_x, probe_y;           /* the pixel read back each frame */
};

static inline uint64_t bench_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ull + (uint64_t)ts.tv_nsec;
}

/* Deterministic pseudo-random numbers (xorshift32), identical in both builds. */
static inline uint32_t bench_rand_u32(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}

static inline float bench_rand_range(uint32_t *state, float lo, float hi)
{
    return lo + (hi - lo) * (float)(bench_rand_u32(state) >> 8) * (1.0f / 16777216.0f);
}

static unsigned char bench_probe[4];

static inline void bench_finish_frame(const struct bench_workload *w)
{
    glFinish();
    glReadPixels(w->probe_x, w->probe_y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bench_probe);
}

static inline int bench_dump(const char *path, const void *buf, size_t bytes)
{
    GLfloat mv[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        return 0;
    }
    int ok = fwrite(buf, 1, bytes, f) == bytes && fwrite(mv, sizeof mv, 1, f) == 1;
    ok = (fclose(f) == 0) && ok;
    return ok;
}

/* Peak resident set of this process image (VmHWM, KiB).  Measured in the child itself: the ru_maxrss the
 * parent gets from wait4() also counts the parent's own pages at fork/vfork time. */
static inline long bench_vmhwm_kib(void)
{
    char line[256];
    long kib = -1;
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return -1;
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "VmHWM:", 6)) {
            kib = atol(line + 6);
            break;
        }
    fclose(f);
    return kib;
}

static inline int bench_main(const struct bench_workload *w, int argc, char **argv)
{
    uint64_t t_main = bench_now_ns();
    double min_time = 1.0;
    long frames = -1, max_frames = 1000000;
    const char *dump = NULL;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--min-time") && i + 1 < argc)
            min_time = atof(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atol(argv[++i]);
        else if (!strcmp(argv[i], "--max-frames") && i + 1 < argc)
            max_frames = atol(argv[++i]);
        else if (!strcmp(argv[i], "--dump") && i + 1 < argc)
            dump = argv[++i];
        else {
            fprintf(stderr, "usage: %s [--min-time S | --frames N] [--max-frames N] [--dump PATH]\n", argv[0]);
            return 1;
        }
    }

    size_t bytes = (size_t)w->width * (size_t)w->height * 4;
    void *buf = calloc(1, bytes);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, w->depth_bits, 0, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w->width, w->height)) {
        fprintf(stderr, "%s: context creation failed\n", w->name);
        return 1;
    }
    uint64_t t_ctx = bench_now_ns();
    if (w->setup)
        w->setup();
    glFinish();
    uint64_t t_setup = bench_now_ns();

    w->frame(0);
    bench_finish_frame(w);
    uint64_t t_first = bench_now_ns();

    long n = 0;
    uint64_t start = bench_now_ns(), end = start;
    uint64_t budget = (uint64_t)(min_time * 1e9);
    for (;;) {
        if (frames >= 0 ? n >= frames : (n > 0 && (end - start >= budget || n >= max_frames)))
            break;
        w->frame((int)(n + 1));
        bench_finish_frame(w);
        ++n;
        end = bench_now_ns();
    }

    GLenum err = glGetError();
    if (dump && !bench_dump(dump, buf, bytes))
        return 1;
    printf("{\"workload\":\"%s\",\"frames\":%ld,\"ns_per_frame\":%.1f,\"first_frame_ns\":%llu,"
           "\"setup_ns\":%llu,\"context_ns\":%llu,\"t_main_ns\":%llu,\"t_first_frame_done_ns\":%llu,"
           "\"gl_error\":\"0x%04x\",\"pixel\":[%u,%u,%u,%u],\"vmhwm_kib\":%ld}\n",
           w->name, n, n ? (double)(end - start) / (double)n : 0.0,
           (unsigned long long)(t_first - t_setup), (unsigned long long)(t_setup - t_ctx),
           (unsigned long long)(t_ctx - t_main), (unsigned long long)t_main, (unsigned long long)t_first,
           (unsigned)err, bench_probe[0], bench_probe[1], bench_probe[2], bench_probe[3],
           bench_vmhwm_kib());
    fflush(stdout);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buf);
    return err == GL_NO_ERROR ? 0 : 2;
}

#define BENCH_MAIN(w) \
    int main(int argc, char **argv) { return bench_main(&(w), argc, argv); }

#endif
