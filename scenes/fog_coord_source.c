/* fog_coord_source — GL_FOG_COORD_SRC = GL_FOG_COORD: the fog coordinate comes from glFogCoordf per
 * vertex (its absolute value), not from the depth; quads of triangles with fog coordinates from -9 to 9
 * across them in EXP2 and LINEAR fog, beside a strip using the depth again, with directional lighting
 * (object space: the depth fog uses the reverse-order DP4). */
#define GL_GLEXT_PROTOTYPES 1
#include "scene.h"
#include "scene_lit_shapes.h"

static void panel(float x0, float y0, float fc_lo, float fc_hi)
{
    for (int i = 0; i < 6; ++i) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 6; ++j) {
            for (int h = 1; h >= 0; --h) {
                const float u = (float)j / 6.0f, v = (float)(i + h) / 6.0f;
                glColor3f(u, v, 1.0f - u);
                glFogCoordf(fc_lo + (fc_hi - fc_lo) * (u * 0.7f + v * 0.3f));
                glVertex3f(x0 + 2.0f * u, y0 + 2.0f * v, 0.0f);
            }
        }
        glEnd();
    }
}

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.0f, 0.0f, 0.0f);
    static const float fog_color[4] = {0.9f, 0.8f, 0.5f, 1.0f};
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.25f);
    glTranslatef(0.0f, 0.0f, -7.0f);
    panel(-3.2f, 0.2f, -9.0f, 9.0f);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 8.0f);
    panel(1.2f, 0.2f, 0.0f, 9.0f);
    /* Lit, depth as the source again. */
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.12f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const float mdif[4] = {0.9f, 0.9f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    glPushMatrix();
    glTranslatef(0.0f, -1.3f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    lit_wave(3.0f, 24, 0.3f, 1.3f, 1);
    glPopMatrix();
}

const struct scene scene_fog_coord_source = {
    .name = "fog_coord_source", .summary = "GL_FOG_COORD_SRC = GL_FOG_COORD with glFogCoordf, then depth again",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
