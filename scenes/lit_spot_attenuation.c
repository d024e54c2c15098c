/* lit_spot_attenuation — a finely tessellated floor and a sphere under three spot lights with
 * different cutoffs (90, 30, 12 degrees), exponents (0, 8, 64) and constant/linear/quadratic
 * attenuation, plus a dim directional spot light.  Presses on the spot test (cosCutoff < dot, strict),
 * pow(|dot|, exponent) and s = (k2 d2 + k1 d) + k0 (r d). */
#include "scene.h"
#include "scene_lit_shapes.h"

static void spot(GLenum l, const float pos[4], const float dir[3], float cutoff, float exponent, float k0,
                 float k1, float k2, const float dif[4])
{
    static const float amb[4] = {0.02f, 0.02f, 0.02f, 1.0f};
    lit_light(l, pos, amb, dif, dif);
    glLightfv(l, GL_SPOT_DIRECTION, dir);
    glLightf(l, GL_SPOT_CUTOFF, cutoff);
    glLightf(l, GL_SPOT_EXPONENT, exponent);
    glLightf(l, GL_CONSTANT_ATTENUATION, k0);
    glLightf(l, GL_LINEAR_ATTENUATION, k1);
    glLightf(l, GL_QUADRATIC_ATTENUATION, k2);
}

static void draw(void)
{
    lit_begin_frame(50.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    gluLookAt(0.0, 4.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    static const float p0[4] = {-2.0f, 3.0f, 1.0f, 1.0f}, d0[3] = {0.3f, -1.0f, -0.2f};
    static const float p1[4] = {2.0f, 2.5f, 0.0f, 1.0f}, d1[3] = {-0.4f, -1.0f, 0.1f};
    static const float p2[4] = {0.0f, 4.0f, -1.0f, 1.0f}, d2[3] = {0.0f, -1.0f, 0.3f};
    static const float p3[4] = {0.0f, 1.0f, 1.0f, 0.0f}, d3[3] = {0.0f, -1.0f, -1.0f};
    static const float c0[4] = {1.0f, 0.4f, 0.2f, 1.0f}, c1[4] = {0.2f, 1.0f, 0.4f, 1.0f};
    static const float c2[4] = {0.5f, 0.5f, 1.0f, 1.0f}, c3[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    spot(GL_LIGHT0, p0, d0, 90.0f, 0.0f, 1.0f, 0.2f, 0.0f, c0);
    spot(GL_LIGHT1, p1, d1, 30.0f, 8.0f, 0.5f, 0.0f, 0.1f, c1);
    spot(GL_LIGHT2, p2, d2, 12.0f, 64.0f, 0.2f, 0.1f, 0.05f, c2);
    spot(GL_LIGHT3, p3, d3, 45.0f, 2.0f, 1.0f, 0.0f, 0.0f, c3);
    static const float mamb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, mdif[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const float mspe[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 16.0f);
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    lit_plane(4.0f, 48);
    glPopMatrix();
    glTranslatef(0.5f, 0.7f, 0.0f);
    lit_sphere(0.7f, 20, 12);
}

const struct scene scene_lit_spot_attenuation = {
    .name = "lit_spot_attenuation", .summary = "floor and sphere under attenuated spot lights",
    .width = 200, .height = 150, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
