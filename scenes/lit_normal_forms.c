/* lit_normal_forms — the same tessellated hemisphere-like patch drawn five times with its normals
 * given through glNormal3b, glNormal3s, glNormal3i, glNormal3d and glNormal3fv (integer forms mapped to
 * [-1, 1] with Mesa's (2c + 1) / (2^n - 1)), lit by a directional light with a highlight. */
#include "scene.h"
#include "scene_lit_shapes.h"

static void normal_form(int form, float x, float y, float z)
{
    switch (form) {
    case 0: glNormal3b((GLbyte)(x * 127.0f), (GLbyte)(y * 127.0f), (GLbyte)(z * 127.0f)); break;
    case 1: glNormal3s((GLshort)(x * 32767.0f), (GLshort)(y * 32767.0f), (GLshort)(z * 32767.0f)); break;
    case 2: glNormal3i((GLint)(x * 2147483000.0f), (GLint)(y * 2147483000.0f), (GLint)(z * 2147483000.0f)); break;
    case 3: glNormal3d(x, y, z); break;
    default: { const GLfloat n[3] = {x, y, z}; glNormal3fv(n); break; }
    }
}

static void draw(void)
{
    lit_begin_frame(40.0f, 2.5f, 0.1f, 0.1f, 0.1f);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {-0.3f, 0.5f, 1.0f, 0.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const float spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    static const float mamb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, mdif[4] = {0.4f, 0.8f, 0.5f, 1.0f};
    static const float mspe[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 60.0f);
    glTranslatef(0.0f, 0.0f, -7.0f);
    for (int f = 0; f < 5; ++f) {
        glPushMatrix();
        glTranslatef(-4.4f + 2.2f * (float)f, 0.0f, 0.0f);
        for (int i = 0; i < 10; ++i) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= 10; ++j) {
                for (int h = 1; h >= 0; --h) {
                    const float u = -0.95f + 0.19f * (float)j, v = -0.95f + 0.19f * (float)(i + h);
                    const float w2 = 1.0f - u * u * 0.5f - v * v * 0.5f;
                    const float z = sqrtf(w2);
                    const float l = 1.0f / sqrtf(u * u + v * v + z * z);
                    normal_form(f, u * l, v * l, z * l);
                    glVertex3f(u, v, 0.5f * z);
                }
            }
            glEnd();
        }
        glPopMatrix();
    }
}

const struct scene scene_lit_normal_forms = {
    .name = "lit_normal_forms", .summary = "normals through glNormal3b/s/i/d/fv",
    .width = 250, .height = 100, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
