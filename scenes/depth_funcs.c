/* depth_funcs — all eight glDepthFunc values, one 64x64 viewport each (NEVER LESS EQUAL LEQUAL on top,
 * GREATER NOTEQUAL GEQUAL ALWAYS below), against a depth ramp drawn with GL_LESS over a clear depth of
 * 0.75.  In each panel: one base triangle is redrawn with identical vertices (green; EQUAL passes only
 * if depth interpolation is invariant), then a triangle crossing the ramp (orange). */
#include "scene.h"

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void base_upper(void)
{
    glVertex3f(-0.9f, -0.9f, 0.7f);
    glVertex3f(0.9f, 0.9f, -0.7f);
    glVertex3f(-0.9f, 0.9f, 0.7f);
}

static void panel(GLenum func)
{
    glDepthFunc(GL_LESS);
    glBegin(GL_TRIANGLES);
    glColor3f(0.3f, 0.35f, 0.6f);
    glVertex3f(-0.9f, -0.9f, 0.7f);
    glVertex3f(0.9f, -0.9f, -0.7f);
    glColor3f(0.6f, 0.65f, 0.9f);
    glVertex3f(0.9f, 0.9f, -0.7f);
    base_upper();
    glEnd();
    glDepthFunc(func);
    glBegin(GL_TRIANGLES);
    glColor3f(0.1f, 0.9f, 0.2f);
    base_upper();
    glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(-0.97f, -0.97f, 0.95f);
    glColor3f(1.0f, 0.8f, 0.3f); glVertex3f(0.97f, -0.97f, 0.95f);
    glColor3f(0.8f, 0.2f, 0.0f); glVertex3f(0.1f, 0.97f, -0.95f);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; ++i) {
        glViewport(64 * (i % 4), 64 * (1 - i / 4), 64, 64);
        panel(funcs[i]);
    }
}

const struct scene scene_depth_funcs = {
    .name = "depth_funcs",
    .summary = "all eight glDepthFunc, one viewport each, invariant redraw and crossing triangle",
    .width = 256, .height = 128, .depth_bits = 24,
    .draw = draw,
};
