/* prim_triangle_fan — GL_TRIANGLE_FAN: a disc, a star (alternating radii), a fan whose hub sits on its
 * rim and one that wraps past 360 degrees over itself; smooth in the top row, flat below.  Presses on
 * the (v0, v[i-1], v[i]) order and on fans whose triangles change winding. */
#include "scene.h"
#include "scene_shapes.h"

static void fans(void)
{
    static const float white[3] = {1, 1, 1}, red[3] = {1, 0.1f, 0.1f}, blue[3] = {0.1f, 0.2f, 1};
    glPushMatrix();
    glTranslatef(30.3f, 30.6f, 0.0f);
    shape_disc(24.0f, 17, white, red, blue);
    glPopMatrix();

    glBegin(GL_TRIANGLE_FAN); /* star */
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2f(90.0f, 30.0f);
    for (int i = 0; i <= 10; ++i) {
        float a = 0.62831853f * (float)(i % 10), r = i % 2 ? 10.0f : 26.0f;
        glColor3f(0.1f * (float)i, 0.8f, 1.0f - 0.1f * (float)i);
        glVertex2f(90.0f + r * sinf(a), 30.0f + r * cosf(a));
    }
    glEnd();

    glBegin(GL_TRIANGLE_FAN); /* hub on the rim: a half disc seen from its edge */
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(125.0f, 6.0f);
    for (int i = 0; i <= 8; ++i) {
        float a = 0.39269908f * (float)i;
        glColor3f(1.0f - 0.12f * (float)i, 0.2f, 0.12f * (float)i);
        glVertex2f(150.0f + 24.0f * cosf(a), 6.0f + 48.0f * sinf(a));
    }
    glEnd();

    glBegin(GL_TRIANGLE_FAN); /* wraps 1.4 turns: later triangles cover earlier ones */
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(205.0f, 30.0f);
    for (int i = 0; i <= 14; ++i) {
        float a = 0.62831853f * (float)i, r = 8.0f + 1.2f * (float)i;
        glColor3f((float)(i % 2), (float)(i % 3 == 0), (float)(i % 4 < 2));
        glVertex2f(205.0f + r * cosf(a), 30.0f + r * sinf(a));
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 240.0, 0.0, 120.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 60.0f, 0.0f);
    fans();
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    fans();
}

const struct scene scene_prim_triangle_fan = {
    .name = "prim_triangle_fan",
    .summary = "GL_TRIANGLE_FAN: disc, star, hub on the rim, self-overlapping wrap; smooth and flat",
    .width = 240, .height = 120,
    .draw = draw,
};
