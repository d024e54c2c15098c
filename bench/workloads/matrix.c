/* matrix — matrix throughput: one "frame" is 1 000 000 glLoadIdentity + glRotatef pairs on the modelview
 * stack (angles and axes vary, none is zero), then one small triangle drawn with the final matrix so the
 * result reaches the pixels; the dump also carries the final modelview matrix.  bench/glm_rotate.cpp does
 * the same with glm::rotate. */
#include "bench_harness.h"

#define MATRIX_CALLS 1000000

static void matrix_setup(void)
{
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void matrix_frame(int index)
{
    float a = 1.0f + (float)(index % 7);
    for (int i = 0; i < MATRIX_CALLS; ++i) {
        glLoadIdentity();
        glRotatef(a, 1.0f, (float)(i & 7) * 0.25f, 0.5f);
        a += 0.001f;
        if (a > 359.0f)
            a -= 358.0f;
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.5f, 0.25f);
    glVertex2f(-0.8f, -0.7f);
    glVertex2f(0.9f, -0.5f);
    glVertex2f(0.1f, 0.8f);
    glEnd();
}

static const struct bench_workload workload = {
    .name = "matrix", .width = 64, .height = 64, .depth_bits = 0,
    .setup = matrix_setup, .frame = matrix_frame, .probe_x = 32, .probe_y = 32,
};
BENCH_MAIN(workload)
