/* depth24_zfight — planes crossing at tiny angles with a 24-bit depth buffer and a near/far ratio of
 * 2000, plus a second pass of the same triangles under GL_EQUAL, which passes only where the depth
 * interpolation of the repeated triangles is bit-identical.  Presses on Z24 conversion (z*16777215,
 * round to even) and on the invariance of the depth plane. */
#include "scene.h"
#include <math.h>

static void fan(float tilt, float r, float g, float b)
{
    glPushMatrix();
    glRotatef(tilt, 0.3f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(r, g, b); glVertex3f(0.0f, 0.0f, 0.0f);
    for (int i = 0; i <= 6; ++i) {
        float a = 1.0471976f * (float)(i % 6);
        glColor3f(g, b, r);
        glVertex3f(12.0f * cosf(a), 12.0f * sinf(a), 0.0f);
    }
    glEnd();
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.05, 0.05, -0.05, 0.05, 0.1, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -20.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    fan(0.0f, 1.0f, 0.3f, 0.0f);
    fan(0.05f, 0.0f, 0.4f, 1.0f);
    fan(-0.03f, 0.1f, 1.0f, 0.3f);
    glDepthFunc(GL_EQUAL);
    fan(0.05f, 1.0f, 1.0f, 1.0f);
}

const struct scene scene_depth24_zfight = {
    .name = "depth24_zfight",
    .summary = "planes crossing at 0.03-0.05 deg, depth 24, then GL_EQUAL redraw of one of them",
    .width = 160, .height = 160, .depth_bits = 24,
    .draw = draw,
};
