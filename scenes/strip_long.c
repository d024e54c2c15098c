/* strip_long — one GL_TRIANGLE_STRIP of 6002 vertices spiralling in perspective, partly out of the
 * view, and one GL_TRIANGLE_FAN of 3001 vertices.  Presses on how a long draw is cut into chunks (the
 * strip's even/odd order must survive the cut) together with clipping inside the chunks. */
#include "scene.h"
#include <math.h>

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-60.0f, 1.0f, 0.1f, 0.0f);

    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 3001; ++i) {
        float t = (float)i / 3000.0f, a = 40.0f * t, r = 0.4f + 4.0f * t;
        float h = 0.06f + 0.1f * t;
        glColor3f(t, 0.5f + 0.5f * sinf(7.0f * a), 1.0f - t);
        glVertex3f(r * cosf(a), r * sinf(a), -h);
        glColor3f(1.0f - t, t, 0.5f + 0.5f * cosf(3.0f * a));
        glVertex3f((r + 0.08f) * cosf(a), (r + 0.08f) * sinf(a), h);
    }
    glEnd();

    glTranslatef(0.0f, 0.0f, 0.6f);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    for (int i = 0; i < 3000; ++i) {
        float a = 6.2831853f * 5.0f * (float)i / 2999.0f, r = 0.3f + 0.2f * sinf(9.0f * a);
        glColor3f(0.5f + 0.5f * cosf(a), (float)(i % 2), 0.5f + 0.5f * sinf(a));
        glVertex3f(r * cosf(a), r * sinf(a), 0.05f * (float)(i % 7));
    }
    glEnd();
}

const struct scene scene_strip_long = {
    .name = "strip_long",
    .summary = "6002-vertex spiral triangle strip partly off view, 3001-vertex fan; chunked draws",
    .width = 200, .height = 200, .depth_bits = 24,
    .draw = draw,
};
