/* rect_forms.c — glRect in all eight forms, filled with smooth shading neighbours (the vbo merge
 * with GL_QUADS), and in GL_LINE polygon mode (edge order and direction). */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    const GLfloat f1[2] = { 4.5f, 4.2f }, f2[2] = { 28.3f, 20.7f };
    const GLdouble d1[2] = { 34.25, 4.5 }, d2[2] = { 60.5, 22.75 };
    const GLint i1[2] = { 66, 4 }, i2[2] = { 90, 21 };
    const GLshort s1[2] = { 96, 4 }, s2[2] = { 124, 22 };
    glColor3f(1, 0, 0); glRectfv(f1, f2);
    glColor3f(0, 1, 0); glRectdv(d1, d2);
    glColor3f(0, 0, 1); glRectiv(i1, i2);
    glColor3f(1, 1, 0); glRectsv(s1, s2);
    glColor3f(1, 0, 1); glRectf(28.7f, 30.1f, 4.2f, 50.3f);
    glColor3f(0, 1, 1); glRectd(34.5, 30.5, 60.5, 50.5);
    glColor3f(1, 1, 1); glRecti(90, 50, 66, 30);
    glColor3f(0.5f, 0.5f, 0.5f); glRects(96, 30, 124, 50);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 0.5f, 0); glRectf(6.5f, 60.5f, 58.5f, 120.5f);
    glColor3f(0, 0.5f, 1); glRecti(120, 60, 70, 118);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(4);
    glColor3f(1, 1, 1); glRectf(20.2f, 70.3f, 40.7f, 100.1f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

const struct scene scene_rect_forms = {
    "rect_forms", "glRect in all forms, filled, in line mode and point mode", 128, 128, OSMESA_RGBA, 0, 0, 0, draw, 0, NULL,
};
