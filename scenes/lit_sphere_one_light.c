/* lit_sphere_one_light — a smooth-shaded sphere built in the scene (24 x 16 strips) under one
 * directional light with a white specular highlight (shininess 40), lit in object space (the modelview
 * is a rotation and a translation).  Presses on the DP3 order, the CPU half vector and gallivm's pow. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    static const float pos[4] = {-0.5f, 0.8f, 1.0f, 0.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {1.0f, 0.95f, 0.9f, 1.0f};
    static const float spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const float mamb[4] = {0.2f, 0.1f, 0.1f, 1.0f}, mdif[4] = {0.8f, 0.2f, 0.15f, 1.0f};
    static const float mspe[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.05f, 0.05f, 0.1f);
    lit_light(GL_LIGHT0, pos, amb, dif, spe);
    glEnable(GL_LIGHTING);
    lit_material(GL_FRONT, mamb, mdif, mspe, 40.0f);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(30.0f, 0.3f, 1.0f, 0.1f);
    lit_sphere(1.6f, 24, 16);
}

const struct scene scene_lit_sphere_one_light = {
    .name = "lit_sphere_one_light", .summary = "hand-built sphere, one directional light, specular",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
