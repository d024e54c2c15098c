/* scene_lit_shapes.h — meshes with normals for the lighting scenes, generated in the scene code:
 * sphere, torus, tessellated plane, open wavy sheet.  Plain GL 1.x, static inline, triangle strips
 * (never GL_QUADS, so no draw-wide diagonal choice is involved), glNormal3f before each glVertex3f. */
#ifndef MYGL_SCENE_LIT_SHAPES_H
#define MYGL_SCENE_LIT_SHAPES_H

#include "scene.h"
#include <math.h>

#define LIT_PI 3.14159265358979f

/* Sphere of radius r about the origin: `stacks` strips from pole to pole, `slices` around. */
static inline void lit_sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; ++i) {
        const float t0 = LIT_PI * (float)i / (float)stacks, t1 = LIT_PI * (float)(i + 1) / (float)stacks;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; ++j) {
            const float p = 2.0f * LIT_PI * (float)j / (float)slices;
            const float cp = cosf(p), sp = sinf(p);
            const float x0 = sinf(t0) * cp, y0 = cosf(t0), z0 = sinf(t0) * sp;
            const float x1 = sinf(t1) * cp, y1 = cosf(t1), z1 = sinf(t1) * sp;
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

/* Torus about the y axis: ring radius R, tube radius r. */
static inline void lit_torus(float R, float r, int nu, int nv)
{
    for (int i = 0; i < nu; ++i) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= nv; ++j) {
            for (int k = 1; k >= 0; --k) {
                const float u = 2.0f * LIT_PI * (float)(i + k) / (float)nu;
                const float v = 2.0f * LIT_PI * (float)j / (float)nv;
                const float cu = cosf(u), su = sinf(u), cv = cosf(v), sv = sinf(v);
                glNormal3f(cv * cu, sv, cv * su);
                glVertex3f((R + r * cv) * cu, r * sv, (R + r * cv) * su);
            }
        }
        glEnd();
    }
}

/* The square [-s, s]^2 in the z = 0 plane, n x n cells, normal +z, counter-clockwise from +z. */
static inline void lit_plane(float s, int n)
{
    for (int i = 0; i < n; ++i) {
        const float y0 = -s + 2.0f * s * (float)i / (float)n, y1 = -s + 2.0f * s * (float)(i + 1) / (float)n;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= n; ++j) {
            const float x = -s + 2.0f * s * (float)j / (float)n;
            glNormal3f(0.0f, 0.0f, 1.0f);
            glVertex3f(x, y0, 0.0f);
            glVertex3f(x, y1, 0.0f);
        }
        glEnd();
    }
}

/* An open sheet z = a sin(k x) cos(k y) over [-s, s]^2, normals from the derivatives (not unit
 * length unless `unit`). */
static inline void lit_wave(float s, int n, float a, float k, int unit)
{
    for (int i = 0; i < n; ++i) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= n; ++j) {
            for (int h = 0; h < 2; ++h) {
                const float x = -s + 2.0f * s * (float)j / (float)n;
                const float y = -s + 2.0f * s * (float)(i + h) / (float)n;
                const float z = a * sinf(k * x) * cosf(k * y);
                float nx = -a * k * cosf(k * x) * cosf(k * y), ny = a * k * sinf(k * x) * sinf(k * y), nz = 1.0f;
                if (unit) {
                    const float l = 1.0f / sqrtf(nx * nx + ny * ny + nz * nz);
                    nx *= l;
                    ny *= l;
                    nz *= l;
                }
                glNormal3f(nx, ny, nz);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

static inline void lit_light(GLenum light, const float pos[4], const float amb[4], const float dif[4],
                             const float spe[4])
{
    glLightfv(light, GL_POSITION, pos);
    glLightfv(light, GL_AMBIENT, amb);
    glLightfv(light, GL_DIFFUSE, dif);
    glLightfv(light, GL_SPECULAR, spe);
    glEnable(light);
}

static inline void lit_material(GLenum face, const float amb[4], const float dif[4], const float spe[4],
                                float shininess)
{
    glMaterialfv(face, GL_AMBIENT, amb);
    glMaterialfv(face, GL_DIFFUSE, dif);
    glMaterialfv(face, GL_SPECULAR, spe);
    glMaterialf(face, GL_SHININESS, shininess);
}

/* Clear, depth test on, gluPerspective(fovy, aspect, 1, 50), modelview identity. */
static inline void lit_begin_frame(float fovy, float aspect, float r, float g, float b)
{
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

#endif
