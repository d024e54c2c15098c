/* triangles — 10 000 small seeded random smooth triangles at 512x512 (2 to 12 pixels across), no depth
 * test: triangle setup bound. */
#include "bench_harness.h"

#define TRI_COUNT 10000
static float tri_pos[TRI_COUNT * 3][2];
static float tri_col[TRI_COUNT * 3][3];

static void triangles_setup(void)
{
    uint32_t seed = 0x5eed1234u;
    for (int i = 0; i < TRI_COUNT; ++i) {
        float cx = bench_rand_range(&seed, 4.0f, 508.0f), cy = bench_rand_range(&seed, 4.0f, 508.0f);
        float r = bench_rand_range(&seed, 1.0f, 6.0f);
        for (int k = 0; k < 3; ++k) {
            tri_pos[i * 3 + k][0] = cx + bench_rand_range(&seed, -r, r);
            tri_pos[i * 3 + k][1] = cy + bench_rand_range(&seed, -r, r);
            for (int c = 0; c < 3; ++c)
                tri_col[i * 3 + k][c] = bench_rand_range(&seed, 0.0f, 1.0f);
        }
    }
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 512.0, 0.0, 512.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void triangles_frame(int index)
{
    (void)index;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < TRI_COUNT * 3; ++i) {
        glColor3fv(tri_col[i]);
        glVertex2fv(tri_pos[i]);
    }
    glEnd();
}

static const struct bench_workload workload = {
    .name = "triangles", .width = 512, .height = 512, .depth_bits = 0,
    .setup = triangles_setup, .frame = triangles_frame, .probe_x = 256, .probe_y = 256,
};
BENCH_MAIN(workload)
