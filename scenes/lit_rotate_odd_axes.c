/* lit_rotate_odd_axes — a torus and a sphere whose modelview is built only from glRotatef about
 * unnormalised odd axes ((1,2,3), (-0.3,0.7,0.2), (5,-1,0.5)) and glTranslatef, lit by a directional
 * and a spot light: rotations keep the matrix length-preserving, but the spot light forces eye space,
 * so the normals go through the transposed 3x3 of the rotation inverse. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {0.4f, 0.9f, 0.6f, 0.0f};
    static const float amb[4] = {0.05f, 0.05f, 0.05f, 1.0f}, d0[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const float spe[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, d0, spe);
    static const float p1[4] = {0.0f, 0.0f, 2.0f, 1.0f}, dir[3] = {0.0f, 0.0f, -1.0f};
    static const float d1[4] = {0.9f, 0.6f, 0.2f, 1.0f};
    lit_light(GL_LIGHT1, p1, amb, d1, d1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4.0f);
    static const float mamb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, mdif[4] = {0.5f, 0.7f, 0.9f, 1.0f};
    static const float mspe[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 35.0f);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(37.0f, 1.0f, 2.0f, 3.0f);
    glRotatef(-71.0f, -0.3f, 0.7f, 0.2f);
    glPushMatrix();
    glRotatef(123.0f, 5.0f, -1.0f, 0.5f);
    lit_torus(1.6f, 0.45f, 36, 16);
    glPopMatrix();
    glRotatef(200.0f, 0.1f, 0.1f, -1.0f);
    lit_sphere(0.8f, 20, 12);
}

const struct scene scene_lit_rotate_odd_axes = {
    .name = "lit_rotate_odd_axes", .summary = "lit torus and sphere, modelview from glRotatef about odd axes",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
