/* clip_six_planes — under glFrustum, one smooth triangle through each clip plane in turn (left, right,
 * bottom, top, near, far), one through a corner (two planes), and one with a vertex exactly on the
 * right plane.  Presses on Sutherland-Hodgman order, the intersection formula, and new vertices' window
 * positions computed without FMA. */
#include "scene.h"

static void tri(const float v[3][3])
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex3fv(v[0]);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex3fv(v[1]);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex3fv(v[2]);
    glEnd();
}

static void draw(void)
{
    /* The view at z = -3 spans x in [-3,3], y in [-2.25,2.25]; near z = -1, far z = -6. */
    static const float tris[8][3][3] = {
        {{-4.5f, 0.3f, -3}, {-2.0f, 1.2f, -3}, {-2.2f, -0.4f, -3}},           /* left */
        {{4.8f, -0.6f, -3}, {2.0f, -1.3f, -3}, {2.3f, 0.2f, -3}},             /* right */
        {{-0.8f, -3.6f, -3}, {0.3f, -1.0f, -3}, {-1.5f, -1.2f, -3}},          /* bottom */
        {{0.7f, 3.9f, -3}, {-0.1f, 1.1f, -3}, {1.4f, 1.3f, -3}},              /* top */
        {{-0.6f, -0.3f, -0.4f}, {0.4f, -0.6f, -2.5f}, {-0.2f, 0.5f, -2.2f}},  /* near */
        {{0.9f, 0.7f, -4.0f}, {2.8f, 0.1f, -9.0f}, {1.2f, 1.6f, -5.5f}},      /* far */
        {{-4.0f, -3.2f, -3}, {-1.8f, -1.6f, -3}, {-2.4f, -0.9f, -3}},         /* corner */
        {{3.0f, 1.5f, -3}, {2.0f, 2.0f, -3}, {2.2f, 1.0f, -3}},               /* vertex on x = w */
    };
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; ++i)
        tri(tris[i]);
}

const struct scene scene_clip_six_planes = {
    .name = "clip_six_planes",
    .summary = "one triangle through each of the six clip planes, one through a corner, depth 24",
    .width = 240, .height = 180, .depth_bits = 24,
    .draw = draw,
};
