/* prim_quad_strip — GL_QUAD_STRIP: a straight band with per-vertex colours, an arc whose quads are
 * trapezoids, and a band twisted in perspective so its quads turn edge-on and flip winding; smooth on
 * top, flat (colour of each quad's last vertex) below.  Presses on the strip's triangle order. */
#include "scene.h"
#include <math.h>

static void bands(void)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; ++i) {
        glColor3f((float)(i % 2), 0.5f, (float)(i % 3) * 0.5f);
        glVertex2f(6.0f + 9.0f * (float)i, 8.0f + 0.4f * (float)i);
        glColor3f(0.2f, (float)(i % 2 == 0), 1.0f);
        glVertex2f(6.0f + 9.0f * (float)i, 26.0f - 0.3f * (float)i);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 10; ++i) {
        float a = 0.314159f * (float)i;
        glColor3f(1.0f, 0.1f * (float)i, 0.0f);
        glVertex2f(120.0f + 12.0f * cosf(a), 4.0f + 12.0f * sinf(a));
        glColor3f(0.0f, 0.1f * (float)i, 1.0f);
        glVertex2f(120.0f + 36.0f * cosf(a), 4.0f + 36.0f * sinf(a));
    }
    glEnd();
}

static void twisted(void)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; ++i) {
        float t = (float)i / 16.0f, a = 3.3f * t;
        glColor3f(t, 1.0f - t, 0.5f);
        glVertex3f(-1.5f + 3.0f * t, 0.4f * cosf(a), 0.4f * sinf(a));
        glColor3f(1.0f, t, 1.0f - t);
        glVertex3f(-1.5f + 3.0f * t, -0.4f * cosf(a), -0.4f * sinf(a));
    }
    glEnd();
}

static void half(int y0)
{
    glViewport(0, y0, 160, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 160.0, 0.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    bands();
    glViewport(160, y0, 80, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 2.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 0.2f, 1.0f, 0.0f);
    twisted();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    half(40);
    glShadeModel(GL_FLAT);
    half(0);
}

const struct scene scene_prim_quad_strip = {
    .name = "prim_quad_strip",
    .summary = "GL_QUAD_STRIP: band, arc of trapezoids, twisted perspective band; smooth and flat",
    .width = 240, .height = 80,
    .draw = draw,
};
