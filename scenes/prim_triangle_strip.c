/* prim_triangle_strip — GL_TRIANGLE_STRIP: a zig-zag band, a band that folds over itself (winding flips
 * mid-strip), a strip with a repeated vertex (zero-area triangles), and a twisted ribbon in perspective;
 * smooth on the left, flat on the right.  Presses on the even/odd vertex order handed to setup. */
#include "scene.h"
#include <math.h>

static void strips(void)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 12; ++i) {
        glColor3f((float)(i % 3 == 0), (float)(i % 3 == 1), (float)(i % 3 == 2));
        glVertex2f(6.0f + 7.3f * (float)i, i % 2 ? 88.0f : 70.5f + 0.7f * (float)i);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP); /* folds: x runs right, then back left over itself */
    for (int i = 0; i < 10; ++i) {
        float x = i < 6 ? 8.0f + 12.0f * (float)i : 68.0f - 9.5f * (float)(i - 5);
        glColor3f(0.1f * (float)i, 1.0f - 0.1f * (float)i, 0.5f);
        glVertex2f(x, (i % 2 ? 62.0f : 44.0f) + 0.37f * (float)i);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP); /* vertex 3 repeated: two zero-area triangles */
    static const float v[7][2] = {{8, 10}, {20, 36}, {32, 8}, {32, 8}, {47, 35}, {60, 6}, {76, 33}};
    for (int i = 0; i < 7; ++i) {
        glColor3f(1.0f, 0.15f * (float)i, 0.9f - 0.12f * (float)i);
        glVertex2fv(v[i]);
    }
    glEnd();
}

static void ribbon(void)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 24; ++i) {
        float t = (float)i / 24.0f, a = 3.0f * t;
        glColor3f(t, 0.5f + 0.5f * cosf(5.0f * t), 1.0f - t);
        glVertex3f(-2.0f + 4.0f * t, 0.5f * cosf(a), 0.5f * sinf(a));
        glColor3f(1.0f - t, 0.3f, t);
        glVertex3f(-2.0f + 4.0f * t, -0.5f * cosf(a), -0.5f * sinf(a));
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int half = 0; half < 2; ++half) {
        glShadeModel(half ? GL_FLAT : GL_SMOOTH);
        glViewport(100 * half, 60, 100, 100);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluOrtho2D(0.0, 100.0, 0.0, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        strips();
        glViewport(100 * half, 0, 100, 60);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45.0, 100.0 / 60.0, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -3.5f);
        glRotatef(-30.0f, 0.0f, 1.0f, 0.2f);
        ribbon();
    }
}

const struct scene scene_prim_triangle_strip = {
    .name = "prim_triangle_strip",
    .summary = "GL_TRIANGLE_STRIP: zig-zag, fold, repeated vertex, perspective ribbon; smooth and flat",
    .width = 200, .height = 160,
    .draw = draw,
};
