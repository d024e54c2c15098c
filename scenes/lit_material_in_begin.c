/* lit_material_in_begin — glMaterial between glBegin and glEnd: a band of triangles whose diffuse and
 * emission change every few vertices (per-vertex material), smooth and flat shaded, and a sphere drawn
 * afterwards that keeps the last material set inside the block. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void band(float y)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= 16; ++j) {
        const float x = -3.0f + 0.375f * (float)j;
        if (j % 3 == 0) {
            const float dif[4] = {0.2f + 0.05f * (float)j, 0.8f - 0.04f * (float)j, 0.5f, 1.0f};
            glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        }
        if (j % 5 == 2) {
            const float emi[4] = {0.0f, 0.02f * (float)j, 0.1f, 1.0f};
            glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emi);
        }
        glNormal3f(0.3f * sinf((float)j), 0.2f, 1.0f);
        glVertex3f(x, y + 0.8f, 0.0f);
        glNormal3f(-0.2f, 0.3f * cosf((float)j), 1.0f);
        glVertex3f(x, y, 0.0f);
    }
    glEnd();
}

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    static const float p0[4] = {0.0f, 1.0f, 3.0f, 1.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, dif);
    static const float mspe[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspe);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    glTranslatef(0.0f, 0.0f, -6.0f);
    band(1.2f);
    glShadeModel(GL_FLAT);
    band(0.2f);
    glShadeModel(GL_SMOOTH);
    glTranslatef(0.0f, -1.3f, 0.0f);
    lit_sphere(0.8f, 20, 12);
}

const struct scene scene_lit_material_in_begin = {
    .name = "lit_material_in_begin", .summary = "glMaterial inside glBegin/glEnd, smooth and flat",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
