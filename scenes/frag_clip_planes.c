/* frag_clip_planes — user clip planes: six planes set under different modelviews cut a perspective
 * sphere-like fan mesh and a spinning cube; planes 6 and 7 (OSMesa allows 8) as well. */
#include "frag_common.h"

static void mesh(void)
{
    for (int j = 0; j < 8; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 16; i++) {
            const float a = (float)i * 0.3926991f;
            for (int k = 0; k < 2; k++) {
                const float b = (float)(j + k) * 0.3926991f - 1.5707963f;
                const float x = __builtin_cosf(b) * __builtin_cosf(a), y = __builtin_sinf(b), z = __builtin_cosf(b) * __builtin_sinf(a);
                glColor3f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    const double p0[4] = { 1, 0.2, 0, 0.3 }, p1[4] = { -0.3, 1, 0.1, 0.5 }, p2[4] = { 0, 0, -1, -4.2 };
    glClipPlane(GL_CLIP_PLANE0, p2);    /* set with the identity modelview: eye space */
    glEnable(GL_CLIP_PLANE0);
    glTranslatef(-1.2f, 0, -5);
    glRotatef(25, 0, 1, 0);
    glClipPlane(GL_CLIP_PLANE1, p0);
    glClipPlane(GL_CLIP_PLANE2, p1);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);
    glScalef(1.3f, 1.3f, 1.3f);
    mesh();
    glLoadIdentity();
    glTranslatef(1.3f, 0.2f, -5);
    glRotatef(40, 1, 1, 0);
    const double p6[4] = { 0.5, -1, 0.3, 0.2 }, p7[4] = { -1, -0.5, 0.2, 0.6 };
    glClipPlane(GL_CLIP_PLANE0 + 6, p6);
    glClipPlane(GL_CLIP_PLANE0 + 7, p7);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE0 + 6);
    glEnable(GL_CLIP_PLANE0 + 7);
    mesh();
}

const struct scene scene_frag_clip_planes = {
    .name = "frag_clip_planes", .summary = "user clip planes 0-2 and 6-7 under different modelviews, perspective",
    .width = 200, .height = 150, .depth_bits = 24, .draw = draw,
};
