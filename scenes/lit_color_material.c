/* lit_color_material — GL_COLOR_MATERIAL: a sphere whose per-vertex glColor drives ambient and
 * diffuse, a torus whose colour drives the specular only, and a plane drawn after glDisable that keeps
 * the last colour the material tracked (the enable copies the current colour, glColor inside
 * glBegin/glEnd updates it, the last one stays). */
#include "scene.h"
#include "scene_lit_shapes.h"

static void draw(void)
{
    lit_begin_frame(45.0f, 4.0f / 3.0f, 0.05f, 0.05f, 0.05f);
    glEnable(GL_LIGHTING);
    static const float p0[4] = {0.5f, 1.0f, 1.0f, 0.0f};
    static const float amb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, dif[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const float spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    static const float mspe[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspe);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glTranslatef(0.0f, 0.0f, -7.0f);

    glColor3f(0.2f, 0.8f, 0.3f);
    glEnable(GL_COLOR_MATERIAL);   /* AMBIENT_AND_DIFFUSE, FRONT_AND_BACK by default */
    glPushMatrix();
    glTranslatef(-1.6f, 0.8f, 0.0f);
    const int slices = 24, stacks = 14;
    const float r = 1.1f;
    for (int i = 0; i < stacks; ++i) {
        const float t0 = LIT_PI * (float)i / (float)stacks, t1 = LIT_PI * (float)(i + 1) / (float)stacks;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; ++j) {
            const float p = 2.0f * LIT_PI * (float)j / (float)slices;
            const float t[2] = {t1, t0};
            for (int k = 0; k < 2; ++k) {
                const float x = sinf(t[k]) * cosf(p), y = cosf(t[k]), z = sinf(t[k]) * sinf(p);
                glColor4f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z, 1.0f);
                glNormal3f(x, y, z);
                glVertex3f(r * x, r * y, r * z);
            }
        }
        glEnd();
    }
    glPopMatrix();

    glColorMaterial(GL_FRONT, GL_SPECULAR);
    glColor3f(1.0f, 0.2f, 0.1f);
    glPushMatrix();
    glTranslatef(1.5f, 0.6f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    lit_torus(0.9f, 0.35f, 30, 14);
    glPopMatrix();

    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.9f, 0.1f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(10.0f, 10.0f, 10.0f);
    glColor3f(0.3f, 0.4f, 0.9f);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);   /* the diffuse keeps (0.3, 0.4, 0.9) */
    glPushMatrix();
    glTranslatef(0.0f, -1.6f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    lit_plane(2.5f, 16);
    glPopMatrix();
}

const struct scene scene_lit_color_material = {
    .name = "lit_color_material", .summary = "glColorMaterial modes, per-vertex colours, last colour kept",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
