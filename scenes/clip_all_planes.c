/* clip_all_planes — a 4x3 grid of 64x64 viewports; in each, a triangle of radius 2.6 under glOrtho
 * (-1..1 in all axes) is rotated about a different axis, so it crosses several or all six planes at
 * once and the clipper emits polygons of up to nine vertices.  Presses on repeated clipping of already
 * clipped vertices and on the fan order (in[i-1], in[i], in[0]) of the result. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    uint32_t seed = 0x1234567u;
    for (int i = 0; i < 12; ++i) {
        glViewport(64 * (i % 4), 64 * (i / 4), 64, 64);
        glLoadIdentity();
        float angle = scene_rand_range(&seed, 0.0f, 360.0f), axis[3];
        for (int k = 0; k < 3; ++k) /* one call per statement: argument order is unspecified in C */
            axis[k] = scene_rand_range(&seed, -1.0f, 1.0f);
        glRotatef(angle, axis[0], axis[1], axis[2]);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(-2.6f, -1.5f, 0.3f);
        glColor3f(0.1f, 1.0f, 0.1f); glVertex3f(2.6f, -1.5f, -0.2f);
        glColor3f(0.1f, 0.2f, 1.0f); glVertex3f(0.0f, 3.0f, 0.1f);
        glColor3f(1.0f, 1.0f, 0.3f); glVertex3f(-0.3f, -2.5f, -2.0f);
        glColor3f(0.3f, 1.0f, 1.0f); glVertex3f(0.4f, 2.0f, -2.2f);
        glColor3f(1.0f, 0.3f, 1.0f); glVertex3f(0.1f, 0.2f, 2.4f);
        glEnd();
    }
}

const struct scene scene_clip_all_planes = {
    .name = "clip_all_planes",
    .summary = "triangles crossing all six planes at once, 12 random rotations, one viewport each",
    .width = 256, .height = 192, .depth_bits = 24,
    .draw = draw,
};
