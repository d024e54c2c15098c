/* depth_mask — glDepthMask and glClearDepth: a clear depth of 0.5 hides a far triangle; a quad drawn
 * with the depth mask off leaves no depth, so a later, farther triangle still covers it; a depth
 * clear with the mask off must do nothing; a depth clear with the mask on lets a far triangle through.
 * Orthographic, window z set directly (z_eye = 1 - 2 z_window). */
#include "scene.h"

#define ZW(w) (1.0f - 2.0f * (w))

static void tri(float x0, float y0, float x1, float y1, float x2, float y2, float z, const float c[3])
{
    glBegin(GL_TRIANGLES);
    glColor3fv(c);
    glVertex3f(x0, y0, ZW(z));
    glColor3f(c[0] * 0.6f, c[1] * 0.6f, c[2] * 0.6f);
    glVertex3f(x1, y1, ZW(z + 0.05f));
    glColor3f(c[0] * 0.3f + 0.5f, c[1] * 0.3f, c[2] * 0.3f);
    glVertex3f(x2, y2, ZW(z - 0.05f));
    glEnd();
}

static void draw(void)
{
    static const float red[3] = {1, 0.1f, 0.1f}, green[3] = {0.1f, 1, 0.2f}, blue[3] = {0.2f, 0.3f, 1},
                       yellow[3] = {1, 1, 0.1f}, magenta[3] = {1, 0.2f, 1};
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 200.0, 0.0, 150.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    tri(10, 10, 190, 20, 100, 140, 0.7f, red);  /* behind the 0.5 clear: invisible */
    tri(20, 20, 120, 30, 60, 120, 0.3f, green);

    glDepthMask(GL_FALSE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT); /* masked: must not clear */
    tri(70, 40, 170, 40, 120, 130, 0.2f, blue);
    tri(170, 40, 170, 130, 120, 130, 0.2f, blue);
    glDepthMask(GL_TRUE);
    tri(40, 60, 180, 70, 110, 100, 0.25f, yellow); /* covers blue: blue wrote no depth */

    glClear(GL_DEPTH_BUFFER_BIT);
    tri(150, 110, 195, 105, 190, 145, 0.9f, magenta); /* passes the fresh 1.0 clear */
    tri(5, 100, 45, 100, 25, 145, 0.6f, red);
}

const struct scene scene_depth_mask = {
    .name = "depth_mask",
    .summary = "glDepthMask off/on, glClearDepth 0.5, a depth clear the mask must block",
    .width = 200, .height = 150, .depth_bits = 24,
    .draw = draw,
};
