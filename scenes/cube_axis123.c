/* cube_axis123 — a cube rotated 37 degrees about the unnormalised axis (1,2,3) under glFrustum, depth
 * tested.  Presses on the general-axis glRotatef (normalise, sinf/cosf of a double radian), the MVP
 * product, perspective-correct colour and the GL_QUADS v0-v2 split of fully visible quads. */
#include "scene.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(37.0f, 1.0f, 2.0f, 3.0f);
    shape_cube(GL_QUADS, 1.0f, 0.6f, 0.2f);
}

const struct scene scene_cube_axis123 = {
    .name = "cube_axis123",
    .summary = "cube rotated 37 deg about (1,2,3), glFrustum, smooth, depth 24",
    .width = 256, .height = 256, .depth_bits = 24,
    .draw = draw,
};
