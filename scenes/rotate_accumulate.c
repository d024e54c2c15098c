/* rotate_accumulate — one modelview matrix carried through 360 small rotations about a skew axis, a
 * triangle drawn after each, then glRotated with angles far outside [0,360) and negative.  Presses on
 * rounding that builds up in the float matrix product, and on the degree-to-radian conversion. */
#include "scene.h"

static void blade(float t)
{
    glBegin(GL_TRIANGLES);
    glColor3f(t, 0.3f, 1.0f - t);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glColor3f(1.0f, t, 0.2f);
    glVertex3f(0.95f, 0.02f, 0.0f);
    glColor3f(0.2f, 1.0f - t, t);
    glVertex3f(0.9f, 0.09f, 0.05f);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-0.6f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    for (int i = 0; i < 360; ++i) {
        glRotatef(1.0f + 0.001f * (float)i, 0.1f, -0.2f, 1.0f);
        blade((float)i / 360.0f);
    }
    glLoadIdentity();
    glTranslatef(1.1f, -0.9f, -4.0f);
    static const double angles[] = {1000.0, -7200.5, 359.999, 720.0001, -90.0, 1.0e6};
    for (int i = 0; i < 6; ++i) {
        glPushMatrix();
        glRotated(angles[i], 0.3, 0.5, -0.8);
        glScalef(0.6f, 0.6f, 0.6f);
        blade((float)i / 6.0f);
        glPopMatrix();
    }
}

const struct scene scene_rotate_accumulate = {
    .name = "rotate_accumulate",
    .summary = "360 accumulated glRotatef about a skew axis, glRotated with huge and negative angles",
    .width = 200, .height = 200, .depth_bits = 24,
    .draw = draw,
};
