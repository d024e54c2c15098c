/* frag_common.h — small helpers for the fragment-operation scenes (quads in window coordinates). */
#ifndef FRAG_COMMON_H
#define FRAG_COMMON_H
#include "scene.h"

static inline void frag_ortho(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* An axis-aligned quad with one colour per corner (GL_QUADS: glRectf belongs to another area). */
static inline void frag_quad(float x0, float y0, float x1, float y1, const float c0[4], const float c1[4])
{
    glBegin(GL_QUADS);
    glColor4fv(c0); glVertex2f(x0, y0);
    glColor4fv(c1); glVertex2f(x1, y0);
    glColor4fv(c0); glVertex2f(x1, y1);
    glColor4fv(c1); glVertex2f(x0, y1);
    glEnd();
}

static inline void frag_flat_quad(float x0, float y0, float x1, float y1, float r, float g, float b, float a)
{
    glColor4f(r, g, b, a);
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

static inline void frag_tri(float x0, float y0, float x1, float y1, float x2, float y2, float r, float g, float b, float a)
{
    glBegin(GL_TRIANGLES);
    glColor4f(r, g, b, a); glVertex2f(x0, y0);
    glColor4f(g, b, r, a); glVertex2f(x1, y1);
    glColor4f(b, r, g, a); glVertex2f(x2, y2);
    glEnd();
}
#endif
