/* edge_flags.c — glEdgeFlag/glEdgeFlagv suppressing edges of polygons, triangles and quads in
 * GL_LINE mode, flat shading, and a polygon crossing the viewport edge (the clipper's edges). */
#include "scene.h"
#include <stddef.h>

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    const GLboolean off = GL_FALSE, on = GL_TRUE;
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0); glEdgeFlag(GL_TRUE); glVertex2f(10.3f, 10.2f);
    glColor3f(0, 1, 0); glEdgeFlagv(&off); glVertex2f(50.7f, 12.1f);
    glColor3f(0, 0, 1); glEdgeFlagv(&on); glVertex2f(60.2f, 40.6f);
    glColor3f(1, 1, 0); glEdgeFlag(GL_FALSE); glVertex2f(30.5f, 58.4f);
    glColor3f(1, 0, 1); glEdgeFlag(GL_TRUE); glVertex2f(8.1f, 35.3f);
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(70.2f, 10.4f);
    glColor3f(0, 1, 1); glEdgeFlag(GL_FALSE); glVertex2f(120.6f, 20.3f);
    glColor3f(1, 0.5f, 0); glEdgeFlag(GL_TRUE); glVertex2f(90.1f, 60.2f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(0.5f, 1, 0.5f); glVertex2f(20.2f, 70.3f);
    glColor3f(1, 0.5f, 0.5f); glEdgeFlag(GL_FALSE); glVertex2f(60.4f, 72.2f);
    glColor3f(0.5f, 0.5f, 1); glEdgeFlag(GL_TRUE); glVertex2f(58.3f, 110.1f);
    glColor3f(1, 1, 1); glVertex2f(18.7f, 108.6f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0.2f, 0.2f); glVertex2f(90.5f, 70.5f);
    glColor3f(0.2f, 1, 0.2f); glVertex2f(140.5f, 80.5f);
    glColor3f(0.2f, 0.2f, 1); glVertex2f(120.5f, 140.5f);
    glColor3f(1, 1, 0.2f); glEdgeFlag(GL_FALSE); glVertex2f(80.5f, 120.5f);
    glEdgeFlag(GL_TRUE);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

const struct scene scene_edge_flags = {
    "edge_flags", "edge flags suppressing edges in GL_LINE polygon mode, incl. a clipped polygon", 128, 128, OSMESA_RGBA,
    0, 0, 0, draw, 0, NULL,
};
