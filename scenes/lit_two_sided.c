/* lit_two_sided — an open wavy sheet, tilted so that both of its sides show, with
 * GL_LIGHT_MODEL_TWO_SIDE and different front (orange) and back (blue) materials, plus separate
 * specular.  Back-facing triangles take the back colours (BCOLOR0/1) computed with negated N.L, N.H. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    static const float p0[4] = {1.0f, 1.0f, 2.0f, 0.0f}, p1[4] = {-2.0f, -1.0f, -3.0f, 1.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const float spe[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    lit_light(GL_LIGHT1, p1, amb, dif, spe);
    static const float famb[4] = {0.3f, 0.15f, 0.0f, 1.0f}, fdif[4] = {1.0f, 0.5f, 0.1f, 1.0f};
    static const float fspe[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const float bamb[4] = {0.0f, 0.1f, 0.3f, 1.0f}, bdif[4] = {0.1f, 0.3f, 1.0f, 1.0f};
    static const float bspe[4] = {0.9f, 0.9f, 0.2f, 1.0f};
    lit_material(GL_FRONT, famb, fdif, fspe, 20.0f);
    lit_material(GL_BACK, bamb, bdif, bspe, 60.0f);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-78.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    lit_wave(2.2f, 36, 0.9f, 1.5f, 1);
}

const struct scene scene_lit_two_sided = {
    .name = "lit_two_sided", .summary = "open wavy sheet, two-sided lighting, separate specular",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
