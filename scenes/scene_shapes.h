/* scene_shapes.h — a few shapes shared by several scenes: plain GL 1.x, static inline, no state changes
 * besides the vertices and colours they emit. */
#ifndef MYGL_SCENE_SHAPES_H
#define MYGL_SCENE_SHAPES_H

#include "scene.h"
#include <math.h>

/* The cube [-1,1]^3, faces counter-clockwise seen from outside.  Each corner's colour is half the tint
 * and half its own position mapped to [0,1], so every face shows a gradient.  mode is GL_QUADS (one
 * glBegin, 6 quads) or GL_TRIANGLES (two triangles per face, v0 v1 v2 and v0 v2 v3). */
static inline void shape_cube(GLenum mode, float r, float g, float b)
{
    static const signed char faces[6][4][3] = {
        {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},
        {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
        {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},
        {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
        {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
        {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}},
    };
    static const int quad[4] = {0, 1, 2, 3}, tris[6] = {0, 1, 2, 0, 2, 3};
    const int *order = mode == GL_QUADS ? quad : tris;
    int n = mode == GL_QUADS ? 4 : 6;
    glBegin(mode);
    for (int f = 0; f < 6; ++f) {
        for (int i = 0; i < n; ++i) {
            const signed char *v = faces[f][order[i]];
            glColor3f(0.5f * r + 0.25f * (v[0] + 1), 0.5f * g + 0.25f * (v[1] + 1), 0.5f * b + 0.25f * (v[2] + 1));
            glVertex3f(v[0], v[1], v[2]);
        }
    }
    glEnd();
}

/* A disc of radius r in the z = 0 plane as one GL_TRIANGLE_FAN of n segments, counter-clockwise. */
static inline void shape_disc(float r, int n, const float centre[3], const float rim_a[3], const float rim_b[3])
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3fv(centre);
    glVertex2f(0.0f, 0.0f);
    for (int i = 0; i <= n; ++i) {
        float a = 6.2831853f * (float)(i % n) / (float)n;
        glColor3fv(i % 2 ? rim_b : rim_a);
        glVertex2f(r * cosf(a), r * sinf(a));
    }
    glEnd();
}

/* A ring in the z = 0 plane between radii r0 < r1 as one GL_QUAD_STRIP of n segments. */
static inline void shape_ring(float r0, float r1, int n, const float inner[3], const float outer[3])
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i) {
        float a = 6.2831853f * (float)(i % n) / (float)n;
        glColor3fv(inner);
        glVertex2f(r0 * cosf(a), r0 * sinf(a));
        glColor3fv(outer);
        glVertex2f(r1 * cosf(a), r1 * sinf(a));
    }
    glEnd();
}

/* A test card for the colour-format scenes, in glOrtho(0,1,0,1) units: primary bars, a grey ramp and
 * smooth triangles whose alpha varies, so a swapped or shifted channel shows at once. */
static inline void shape_format_card(void)
{
    static const float bars[6][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1},
                                     {1, 1, 0, 0.5f}, {0, 1, 1, 0.25f}, {1, 0, 1, 0}};
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        float x0 = i / 6.0f, x1 = (i + 1) / 6.0f;
        glColor4fv(bars[i]);
        glVertex2f(x0, 0.55f); glVertex2f(x1, 0.55f); glVertex2f(x1, 0.95f);
        glVertex2f(x0, 0.55f); glVertex2f(x1, 0.95f); glVertex2f(x0, 0.95f);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 8; ++i) {
        float t = i / 8.0f;
        glColor4f(t, t, t, 1.0f - t);
        glVertex2f(t, 0.30f);
        glVertex2f(t, 0.50f);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);    glVertex2f(0.05f, 0.03f);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(0.45f, 0.03f);
    glColor4f(0, 0, 1, 0);    glVertex2f(0.25f, 0.27f);
    glColor4f(1, 1, 1, 1);    glVertex2f(0.55f, 0.27f);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glVertex2f(0.75f, 0.03f);
    glColor4ub(7, 129, 250, 3); glVertex2f(0.95f, 0.27f);
    glEnd();
}

#endif
