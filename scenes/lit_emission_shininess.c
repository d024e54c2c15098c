/* lit_emission_shininess — spheres with emission, shininess 0 (the degenerate LIT: the full specular
 * wherever N.L > 0), shininess 128, shininess 0.5, and shininess 0 under an attenuated positional
 * light (Mesa's ndl^ndl quirk). */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(40.0f, 2.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {0.3f, 0.6f, 1.0f, 0.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    static const float spe[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    static const float mamb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, mdif[4] = {0.3f, 0.5f, 0.7f, 1.0f};
    static const float mspe[4] = {0.8f, 0.6f, 0.4f, 1.0f};
    static const float emi[4] = {0.3f, 0.05f, 0.1f, 1.0f}, none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glTranslatef(0.0f, 0.0f, -7.0f);
    static const float shin[5] = {0.0f, 128.0f, 0.5f, 10.0f, 0.0f};
    for (int i = 0; i < 5; ++i) {
        lit_material(GL_FRONT, mamb, mdif, mspe, shin[i]);
        glMaterialfv(GL_FRONT, GL_EMISSION, i == 3 ? emi : none);
        if (i == 4) {
            static const float p1[4] = {3.0f, 1.0f, 1.5f, 1.0f};
            glDisable(GL_LIGHT0);
            lit_light(GL_LIGHT1, p1, amb, dif, spe);
            glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
        }
        glPushMatrix();
        glTranslatef(-3.2f + 1.6f * (float)i, 0.0f, 0.0f);
        lit_sphere(0.7f, 24, 14);
        glPopMatrix();
    }
}

const struct scene scene_lit_emission_shininess = {
    .name = "lit_emission_shininess", .summary = "emission, shininess 0 / 128 / 0.5, shininess 0 with attenuation",
    .width = 240, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
