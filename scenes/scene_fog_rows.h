/*
 * scene_fog_rows.h — the scene the three fog-mode scenes share: rows of lit spheres and unlit coloured
 * floor strips receding from the eye under gluPerspective, so the fog factor runs from nearly 1 to
 * nearly 0.  The fog coordinate is |z_eye| from the vertex stage, interpolated with perspective
 * correction, the factor computed per fragment (gallivm exp2 for EXP/EXP2) and applied to RGB only.
 */
#ifndef MYGL_SCENE_FOG_ROWS_H
#define MYGL_SCENE_FOG_ROWS_H

#include "scene.h"
#include "scene_lit_shapes.h"

/* Rows of lit spheres and unlit floor strips receding into fog of the given mode. */
static inline void fog_rows_scene(GLenum mode)
{
    lit_begin_frame(50.0f, 4.0f / 3.0f, 0.6f, 0.65f, 0.7f);
    static const float fog_color[4] = {0.6f, 0.65f, 0.7f, 1.0f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 22.0f);
    glFogf(GL_FOG_DENSITY, 0.11f);
    glHint(GL_FOG_HINT, GL_NICEST);
    gluLookAt(0.0, 1.5, 2.0, 0.0, 0.5, -10.0, 0.0, 1.0, 0.0);

    /* Unlit floor strips with vertex colours. */
    for (int i = 0; i < 12; ++i) {
        const float z0 = -2.0f * (float)i, z1 = -2.0f * (float)(i + 1);
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 8; ++j) {
            const float x = -6.0f + 1.5f * (float)j;
            glColor3f((i + j) & 1 ? 0.8f : 0.2f, 0.3f + 0.05f * (float)j, (i & 1) ? 0.2f : 0.7f);
            glVertex3f(x, 0.0f, z0);
            glVertex3f(x, 0.0f, z1);
        }
        glEnd();
    }
    /* Lit spheres (positional light: the fog coordinate reuses the eye position). */
    glEnable(GL_LIGHTING);
    static const float p0[4] = {2.0f, 4.0f, 0.0f, 1.0f};
    static const float amb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, dif[4] = {0.9f, 0.9f, 0.8f, 1.0f};
    static const float spe[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    lit_light(GL_LIGHT0, p0, amb, dif, spe);
    static const float mamb[4] = {0.3f, 0.1f, 0.1f, 1.0f}, mdif[4] = {0.9f, 0.2f, 0.1f, 1.0f};
    static const float mspe[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    lit_material(GL_FRONT, mamb, mdif, mspe, 30.0f);
    for (int i = 0; i < 6; ++i) {
        glPushMatrix();
        glTranslatef((i & 1) ? 1.5f : -1.5f, 0.7f, -1.0f - 3.5f * (float)i);
        lit_sphere(0.7f, 16, 10);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
}

#endif
