/* polygon_mode_cube.c — a rotated perspective cube drawn with GL_LINE fronts and GL_POINT backs,
 * and a second one with GL_FILL fronts and GL_LINE backs, with depth; one face partly outside the
 * view volume so clipped edges and vertices show. */
#include "scene.h"
#include <stddef.h>

static void cube(void)
{
    static const float v[8][3] = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 },
                                   { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 } };
    static const int f[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 5 }, { 0, 4, 7, 3 } };
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++)
        for (int k = 0; k < 4; k++) {
            const float *p = v[f[i][k]];
            glColor3f(p[0] * 0.5f + 0.5f, p[1] * 0.5f + 0.5f, p[2] * 0.5f + 0.5f);
            glVertex3fv(p);
        }
    glEnd();
}

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1.5, 12);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-0.9f, 0.2f, -4.5f);
    glRotatef(33, 1, 1, 0);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(3);
    cube();
    glLoadIdentity();
    glTranslatef(1.6f, -1.1f, -4.0f);
    glRotatef(-21, 0.3f, 1, 0.2f);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    cube();
}

const struct scene scene_polygon_mode_cube = {
    "polygon_mode_cube", "wireframe and point polygon modes on rotated cubes, front and back different", 128, 128,
    OSMESA_RGBA, 24, 0, 0, draw, 0, NULL,
};
