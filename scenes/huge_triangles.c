/* huge_triangles — six 100x100 viewports, each with a triangle far larger than the view: vertices at
 * +-1e5, +-1e6, +-1e7 and +-3e7 under glOrtho, a perspective triangle reaching 1e4 units away, and a
 * triangle with one vertex near the view and two at 3e6 px.  There is no guard band, so every one is
 * clipped; at 1e7 the float intersection math has an ulp of 1 NDC unit and at 3e7 of 4, so what survives
 * the clipper is decided by rounding (at 3e7 only the lower half of the view gets covered).
 * Presses on clip-distance precision and the colour of far-off vertices. */
#include "scene.h"

static void tri(float s, float z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-s, -0.7f * s, z);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1.3f * s, -0.4f * s, z);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(-0.2f * s, 1.1f * s, z);
    glEnd();
}

static void ortho_view(int x, int y)
{
    glViewport(x, y, 100, 100);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    ortho_view(0, 100);
    tri(1.0e5f, 0.0f);
    ortho_view(100, 100);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    tri(1.0e6f, 0.0f);
    ortho_view(200, 100);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    tri(1.0e7f, 0.0f);
    ortho_view(200, 0); /* at 3e7 the clipped polygon covers only half the view */
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    tri(3.0e7f, 0.0f);

    glViewport(0, 0, 100, 100);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.5, 20000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-0.3f, -0.4f, -1.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(9000.0f, -2000.0f, -10000.0f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(-3000.0f, 8000.0f, -9000.0f);
    glEnd();

    ortho_view(100, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.6f, -0.5f);
    glColor3f(1.0f, 0.3f, 0.0f); glVertex2f(6.0e4f, 1.0e4f);
    glColor3f(0.0f, 0.3f, 1.0f); glVertex2f(5.0e4f, 1.2e4f);
    glEnd();
}

const struct scene scene_huge_triangles = {
    .name = "huge_triangles",
    .summary = "triangles with vertices at 1e5..3e7 (ortho), 1e4 (perspective), 3e6 px, all clipped",
    .width = 300, .height = 200, .depth_bits = 24,
    .draw = draw,
};
