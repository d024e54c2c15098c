/* lit_wire_two_sided — lit spheres drawn with polygon modes under two-sided lighting and fog: front faces
 * as lines and back faces as points on the left; front faces culled and back faces as lines on the right,
 * so the back colours travel through the unfilled stage.  The degenerate triangles at the poles
 * (determinant 0) take the back face's polygon mode but the front colours, as llvmpipe's twoside stage
 * decides (det * sign < 0). */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    static const float p0[4] = {0.5f, 0.8f, 1.0f, 0.0f}, p1[4] = {-2.0f, 1.0f, 1.0f, 1.0f};
    static const float amb[4] = {0.05f, 0.05f, 0.05f, 1.0f}, d0[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const float d1[4] = {0.3f, 0.9f, 0.2f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, d0, d0);
    lit_light(GL_LIGHT1, p1, amb, d1, d1);
    static const float famb[4] = {0.2f, 0.1f, 0.1f, 1.0f}, fdif[4] = {0.9f, 0.4f, 0.3f, 1.0f};
    static const float bamb[4] = {0.1f, 0.1f, 0.2f, 1.0f}, bdif[4] = {0.1f, 0.3f, 0.9f, 1.0f};
    static const float spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_material(GL_FRONT, famb, fdif, spe, 20.0f);
    lit_material(GL_BACK, bamb, bdif, spe, 5.0f);
    glEnable(GL_FOG);
    glFogf(GL_FOG_DENSITY, 0.1f);
    glTranslatef(-1.2f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    lit_sphere(1.1f, 18, 10);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glTranslatef(2.4f, 0.0f, 0.0f);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    lit_sphere(1.1f, 18, 10);
}

const struct scene scene_lit_wire_two_sided = {
    .name = "lit_wire_two_sided", .summary = "lit spheres in line/point polygon modes, two-sided, fog",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
