/* fill — 200 overlapping full-screen smooth quads at 1024x1024, depth tested (GL_LEQUAL): the even quads
 * come ever closer (every fragment passes and writes), the odd ones lie behind everything (every fragment
 * fails), so half the 210 million fragments a frame pass: fill bound. Colours are seeded random. */
#include "bench_harness.h"

#define QUAD_COUNT 200
static float quad_z[QUAD_COUNT];
static float quad_col[QUAD_COUNT][4][3];

static void fill_setup(void)
{
    uint32_t seed = 0xf111f111u;
    for (int q = 0; q < QUAD_COUNT; ++q) {
        quad_z[q] = (q & 1) ? 0.97f : 0.95f - 0.009f * (float)q;
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c)
                quad_col[q][k][c] = bench_rand_range(&seed, 0.0f, 1.0f);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void fill_frame(int index)
{
    static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    (void)index;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int q = 0; q < QUAD_COUNT; ++q)
        for (int k = 0; k < 4; ++k) {
            glColor3fv(quad_col[q][k]);
            glVertex3f(corner[k][0], corner[k][1], quad_z[q]);
        }
    glEnd();
}

static const struct bench_workload workload = {
    .name = "fill", .width = 1024, .height = 1024, .depth_bits = 24,
    .setup = fill_setup, .frame = fill_frame, .probe_x = 300, .probe_y = 700,
};
BENCH_MAIN(workload)
