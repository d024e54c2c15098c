/* lit_torus_eight_lights — a torus and a sphere lit by all eight lights at once: coloured directional
 * and positional lights (one with w = 2), each with its own ambient, diffuse and specular.  The
 * positional lights force eye-space lighting; the accumulation runs over the lights in index order. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(40.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    static const float col[8][3] = {
        {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.2f, 0.3f, 1.0f}, {1.0f, 1.0f, 0.3f},
        {1.0f, 0.3f, 1.0f}, {0.3f, 1.0f, 1.0f}, {0.7f, 0.5f, 0.3f}, {0.4f, 0.4f, 0.4f},
    };
    for (int i = 0; i < 8; ++i) {
        const float a = 2.0f * LIT_PI * (float)i / 8.0f;
        const float pos[4] = {3.0f * cosf(a), 2.0f * sinf(a), (i & 1) ? 2.0f : 0.5f, (i % 3 == 0) ? 0.0f : (i == 4 ? 2.0f : 1.0f)};
        const float amb[4] = {0.03f * col[i][0], 0.03f * col[i][1], 0.03f * col[i][2], 1.0f};
        const float dif[4] = {0.45f * col[i][0], 0.45f * col[i][1], 0.45f * col[i][2], 1.0f};
        const float spe[4] = {col[i][0], col[i][1], col[i][2], 1.0f};
        lit_light(GL_LIGHT0 + i, pos, amb, dif, spe);
    }
    static const float mamb[4] = {0.3f, 0.3f, 0.3f, 1.0f}, mdif[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const float mspe[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 24.0f);
    glTranslatef(0.0f, 0.0f, -7.0f);
    glPushMatrix();
    glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    lit_torus(1.8f, 0.6f, 40, 20);
    glPopMatrix();
    lit_sphere(0.8f, 20, 12);
}

const struct scene scene_lit_torus_eight_lights = {
    .name = "lit_torus_eight_lights", .summary = "hand-built torus and sphere under all eight lights",
    .width = 200, .height = 150, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
