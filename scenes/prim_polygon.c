/* prim_polygon — GL_POLYGON: regular 3-, 5-, 8- and 31-gons, a long thin polygon, and one crossing the
 * left clip plane; smooth on top, flat below (a polygon takes the colour of its FIRST vertex).  Presses
 * on the (v[i-1], v[i], v0) decomposition and on clipping a polygon. */
#include "scene.h"
#include <math.h>

static void ngon(float cx, float cy, float r, int n, float phase)
{
    glBegin(GL_POLYGON);
    for (int i = 0; i < n; ++i) {
        float a = phase + 6.2831853f * (float)i / (float)n;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i == 0));
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

static void polygons(void)
{
    ngon(20.0f, 22.0f, 16.0f, 3, 0.3f);
    ngon(58.0f, 22.0f, 17.0f, 5, 0.1f);
    ngon(98.0f, 22.0f, 18.5f, 8, 0.2f);
    ngon(140.0f, 22.0f, 19.0f, 31, 0.0f);
    glBegin(GL_POLYGON); /* thin */
    glColor3f(1, 1, 0); glVertex2f(165.0f, 3.0f);
    glColor3f(0, 1, 1); glVertex2f(198.0f, 38.0f);
    glColor3f(1, 0, 1); glVertex2f(196.5f, 39.2f);
    glColor3f(1, 1, 1); glVertex2f(163.8f, 4.1f);
    glEnd();
    ngon(-4.0f, 40.0f, 9.0f, 6, 0.0f); /* crosses the left plane */
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 50.0f, 0.0f);
    polygons();
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    polygons();
}

const struct scene scene_prim_polygon = {
    .name = "prim_polygon",
    .summary = "GL_POLYGON: 3/5/8/31-gons, thin, clipped; smooth and flat (first-vertex colour)",
    .width = 200, .height = 100,
    .draw = draw,
};
