/* cube_scene.h — the 256x256 rotated smooth cube, shared by the `cube` workload (per-frame overhead) and the
 * `startup` executable (process start to first finished frame). */
#ifndef MYGL_BENCH_CUBE_SCENE_H
#define MYGL_BENCH_CUBE_SCENE_H
#include "bench_harness.h"

static void cube_setup(void)
{
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

static void cube_frame(int index)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int face[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                   {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(17.0f + 3.0f * (float)(index % 120), 1.0f, 2.0f, 3.0f);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) {
            const float *p = v[face[f][k]];
            glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
            glVertex3fv(p);
        }
    glEnd();
}

static const struct bench_workload cube_workload = {
    .name = "cube", .width = 256, .height = 256, .depth_bits = 24,
    .setup = cube_setup, .frame = cube_frame, .probe_x = 128, .probe_y = 128,
};
#endif
