/* prim_quads — fully visible GL_QUADS with a different colour at each corner, so the split diagonal
 * shows: a square, a rotated square, a trapezoid, a non-convex dart, a perspective quad.  Smooth quads
 * (split v0-v2 by llvmpipe) on top; after a glFlush the same quads GL_FLAT (split v1-v3, 4th vertex
 * colour) below. */
#include "scene.h"

static const float corner[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};

static void quad(const float v[4][2])
{
    for (int i = 0; i < 4; ++i) {
        glColor3fv(corner[i]);
        glVertex2fv(v[i]);
    }
}

static void quads(void)
{
    static const float square[4][2] = {{5, 5}, {45, 5}, {45, 45}, {5, 45}};
    static const float rotated[4][2] = {{75, 3}, {97, 25}, {75, 47}, {53, 25.5f}};
    static const float trapezoid[4][2] = {{105, 6}, {150, 6}, {138, 44}, {117.5f, 44}};
    static const float dart[4][2] = {{160, 5}, {195, 25}, {160, 45}, {172, 25}};
    glBegin(GL_QUADS);
    quad(square);
    quad(rotated);
    glEnd();
    glBegin(GL_QUADS);
    quad(trapezoid);
    quad(dart);
    glEnd();
}

static void perspective_quad(int y0)
{
    glViewport(200, y0, 40, 50);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
    glScalef(0.45f, 0.45f, 0.45f);
    static const float v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    glBegin(GL_QUADS);
    quad(v);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 240, 100);
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 240.0, 0.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 50.0f, 0.0f);
    quads();
    perspective_quad(50);
    glFlush();
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    quads();
    perspective_quad(0);
}

const struct scene scene_prim_quads = {
    .name = "prim_quads",
    .summary = "GL_QUADS: square, rotated, trapezoid, dart, perspective; smooth v0-v2 and flat v1-v3",
    .width = 240, .height = 100,
    .draw = draw,
};
