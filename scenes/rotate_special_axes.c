/* rotate_special_axes — a grid of squares, each under a different glRotatef special case: axis-aligned
 * axes of any length and sign (exact c, s shortcut), near-aligned axes (general path), an axis shorter
 * than 1e-4 (identity), angle 0 (no-op), and 90/180/270 degrees where cos is about -4.37e-8, not 0.
 * The squares have edges on pixel centres, so a 1-ulp change in the matrix moves coverage. */
#include "scene.h"

static const float cases[16][4] = {
    {90, 0, 0, 1},      {90, 0, 0, 5},       {180, 0, 0, -2},    {270, 0, 0, 1},
    {90, 1e-7f, 0, 1},  {90, 0, 1e-3f, 1},   {45, 0, 0, 1},      {-45, 0, 0, 3},
    {30, 1e-5f, 0, 1e-5f}, {0, 1, 2, 3},     {180, 1, 0, 0},     {180, 0, 1, 0},
    {360, 0, 0, 1},     {33.3f, 0, 0, -1},   {60, 1, 1, 0},      {100, 1, 1, 1},
};

static void square(float h)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(0.0f, 0.0f);
    glColor3f(1.0f, 0.2f, 0.1f); glVertex2f(-h, -h);
    glColor3f(0.1f, 1.0f, 0.2f); glVertex2f(h, -h);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex2f(h, h);
    glColor3f(1.0f, 1.0f, 0.1f); glVertex2f(-h, h);
    glColor3f(1.0f, 0.2f, 0.1f); glVertex2f(-h, -h);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 160.0, 0.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 16; ++i) {
        glLoadIdentity();
        glTranslatef(20.5f + 40.0f * (float)(i % 4), 20.5f + 40.0f * (float)(i / 4), 0.0f);
        glRotatef(cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        square(12.0f);
    }
}

const struct scene scene_rotate_special_axes = {
    .name = "rotate_special_axes",
    .summary = "glRotatef shortcuts: axis-aligned, near-aligned, tiny axis, angle 0, 90/180/270 deg",
    .width = 160, .height = 160,
    .draw = draw,
};
