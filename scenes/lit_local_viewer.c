/* lit_local_viewer — a row of five spheres with sharp highlights (shininess 90) under a positional and
 * a directional light with GL_LIGHT_MODEL_LOCAL_VIEWER: the half vector uses the normalised eye
 * position per vertex, so each sphere's highlight sits differently. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(40.0f, 2.0f, 0.1f, 0.1f, 0.1f);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    static const float p0[4] = {0.0f, 2.0f, 2.0f, 1.0f}, p1[4] = {-1.0f, 0.5f, 1.0f, 0.0f};
    static const float amb[4] = {0.05f, 0.05f, 0.05f, 1.0f}, d0[4] = {0.8f, 0.8f, 0.7f, 1.0f};
    static const float d1[4] = {0.2f, 0.2f, 0.4f, 1.0f}, spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, d0, spe);
    lit_light(GL_LIGHT1, p1, amb, d1, spe);
    static const float mamb[4] = {0.1f, 0.2f, 0.3f, 1.0f}, mdif[4] = {0.2f, 0.4f, 0.8f, 1.0f};
    static const float mspe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 90.0f);
    glTranslatef(0.0f, 0.0f, -6.0f);
    for (int i = 0; i < 5; ++i) {
        glPushMatrix();
        glTranslatef(-3.2f + 1.6f * (float)i, 0.0f, 0.0f);
        lit_sphere(0.7f, 24, 14);
        glPopMatrix();
    }
}

const struct scene scene_lit_local_viewer = {
    .name = "lit_local_viewer", .summary = "row of spheres, local viewer, positional light",
    .width = 240, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
