/* lit_lookat — a small set of lit objects (spheres, a torus, a floor) seen through gluLookAt from an
 * oblique eye, with two directional lights.  gluLookAt's matrix is rebuilt from its values and found
 * orthonormal, so lighting stays in object space (lights moved by the inverse modelview, the eye z
 * direction from the matrix). */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(50.0f, 4.0f / 3.0f, 0.2f, 0.2f, 0.25f);
    gluLookAt(5.0, 3.5, 6.0, 0.0, 0.3, 0.0, 0.1, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {1.0f, 2.0f, 1.5f, 0.0f}, p1[4] = {-2.0f, 0.5f, -1.0f, 0.0f};
    static const float amb[4] = {0.05f, 0.05f, 0.05f, 1.0f}, d0[4] = {0.8f, 0.75f, 0.7f, 1.0f};
    static const float d1[4] = {0.2f, 0.25f, 0.4f, 1.0f}, spe[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, d0, spe);
    lit_light(GL_LIGHT1, p1, amb, d1, spe);
    static const float gamb[4] = {0.2f, 0.25f, 0.2f, 1.0f}, gdif[4] = {0.3f, 0.6f, 0.3f, 1.0f};
    static const float gspe[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    lit_material(GL_FRONT, gamb, gdif, gspe, 0.0f);
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    lit_plane(3.0f, 24);
    glPopMatrix();
    static const float mamb[4] = {0.2f, 0.1f, 0.2f, 1.0f}, mdif[4] = {0.7f, 0.3f, 0.7f, 1.0f};
    static const float mspe[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 50.0f);
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-1.8f + 1.8f * (float)i, 0.6f, (float)(i - 1) * 0.8f);
        lit_sphere(0.55f, 20, 12);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(0.0f, 0.4f, -2.0f);
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    lit_torus(0.8f, 0.3f, 30, 12);
    glPopMatrix();
}

const struct scene scene_lit_lookat = {
    .name = "lit_lookat", .summary = "lit objects under gluLookAt (object-space lighting)",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
