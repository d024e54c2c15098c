/* lit_normalize_rescale — the same sphere drawn six times under scales: uniform 0.5 and non-uniform
 * (1.4, 0.6, 1), each with normals left alone, GL_NORMALIZE, and GL_RESCALE_NORMAL.  The scale forces
 * eye-space lighting; RESCALE multiplies by 1/sqrt of the inverse's third row, NORMALIZE wins over it. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(40.0f, 1.5f, 0.0f, 0.0f, 0.1f);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const float spe[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    static const float mamb[4] = {0.2f, 0.2f, 0.1f, 1.0f}, mdif[4] = {0.7f, 0.6f, 0.2f, 1.0f};
    static const float mspe[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 25.0f);
    glTranslatef(0.0f, 0.0f, -8.0f);
    for (int row = 0; row < 2; ++row) {
        for (int col = 0; col < 3; ++col) {
            glDisable(GL_NORMALIZE);
            glDisable(GL_RESCALE_NORMAL);
            if (col == 1) glEnable(GL_NORMALIZE);
            if (col == 2) glEnable(GL_RESCALE_NORMAL);
            glPushMatrix();
            glTranslatef(-3.0f + 3.0f * (float)col, row ? -1.4f : 1.4f, 0.0f);
            if (row == 0)
                glScalef(0.5f, 0.5f, 0.5f);
            else
                glScalef(1.4f, 0.6f, 1.0f);
            lit_sphere(2.0f, 20, 12);
            glPopMatrix();
        }
    }
}

const struct scene scene_lit_normalize_rescale = {
    .name = "lit_normalize_rescale", .summary = "scaled spheres: no fix, GL_NORMALIZE, GL_RESCALE_NORMAL",
    .width = 180, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
