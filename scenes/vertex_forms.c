/* vertex_forms — every glVertex form (2/3/4 x f/d/i/s, scalar and v) and every glColor form (3/4 x
 * f/d/ub/i, scalar and v), one small triangle each on a 1:1 orthographic grid.  4-component vertices use
 * w = 2 or 0.5 with scaled x, y, z, so they land where the others do.  Presses on argument conversion:
 * doubles to float, ints to float, ubyte and int colours to [0,1]. */
#include "scene.h"

#define CELL(i) (float)(4 + 20 * ((i) % 12)), (float)(84 + 20 * ((i) / 12))

static void vertex_cell(int i)
{
    float x = (float)(4 + 20 * (i % 12)), y = (float)(84 + 20 * (i / 12));
    int xi = (int)x, yi = (int)y;
    short xs = (short)xi, ys = (short)yi;
    GLfloat f[3][4] = {{x, y, 0, 1}, {x + 15.3f, y + 2.7f, 0, 1}, {x + 6.6f, y + 15.1f, 0, 1}};
    GLdouble d[3][4] = {{x, y, 0, 1}, {x + 15.3, y + 2.7, 0, 1}, {x + 6.6, y + 15.1, 0, 1}};
    GLint n[3][4] = {{xi, yi, 0, 1}, {xi + 16, yi + 3, 0, 1}, {xi + 6, yi + 15, 0, 1}};
    GLshort s[3][4] = {{xs, ys, 0, 1}, {(short)(xs + 16), (short)(ys + 3), 0, 1}, {(short)(xs + 6), (short)(ys + 15), 0, 1}};
    static const float rgb[3][3] = {{1, 0.2f, 0.1f}, {0.1f, 1, 0.3f}, {0.2f, 0.3f, 1}};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; ++k) {
        glColor3fv(rgb[k]);
        switch (i) {
        case 0: glVertex2f(f[k][0], f[k][1]); break;
        case 1: glVertex2d(d[k][0], d[k][1]); break;
        case 2: glVertex2i(n[k][0], n[k][1]); break;
        case 3: glVertex2s(s[k][0], s[k][1]); break;
        case 4: glVertex2fv(f[k]); break;
        case 5: glVertex2dv(d[k]); break;
        case 6: glVertex2iv(n[k]); break;
        case 7: glVertex2sv(s[k]); break;
        case 8: glVertex3f(f[k][0], f[k][1], 0.25f); break;
        case 9: glVertex3d(d[k][0], d[k][1], -0.25); break;
        case 10: glVertex3i(n[k][0], n[k][1], 0); break;
        case 11: glVertex3s(s[k][0], s[k][1], 0); break;
        case 12: glVertex3fv(f[k]); break;
        case 13: glVertex3dv(d[k]); break;
        case 14: glVertex3iv(n[k]); break;
        case 15: glVertex3sv(s[k]); break;
        case 16: glVertex4f(2.0f * f[k][0], 2.0f * f[k][1], 0.0f, 2.0f); break;
        case 17: glVertex4d(0.5 * d[k][0], 0.5 * d[k][1], 0.0, 0.5); break;
        case 18: glVertex4i(2 * n[k][0], 2 * n[k][1], 0, 2); break;
        case 19: glVertex4s((short)(2 * s[k][0]), (short)(2 * s[k][1]), 0, 2); break;
        case 20: { GLfloat v[4] = {0.5f * f[k][0], 0.5f * f[k][1], 0.1f, 0.5f}; glVertex4fv(v); } break;
        case 21: { GLdouble v[4] = {3.0 * d[k][0], 3.0 * d[k][1], 0.0, 3.0}; glVertex4dv(v); } break;
        case 22: { GLint v[4] = {4 * n[k][0], 4 * n[k][1], 0, 4}; glVertex4iv(v); } break;
        default: { GLshort v[4] = {(short)(2 * s[k][0]), (short)(2 * s[k][1]), 0, 2}; glVertex4sv(v); } break;
        }
    }
    glEnd();
}

static void colour_cell(int i)
{
    float x = (float)(4 + 20 * (i % 8)), y = (float)(4 + 20 * (i / 8));
    static const GLfloat cf[3][4] = {{1, 0.5f, 0.25f, 1}, {0.1f, 0.9f, 0.333f, 0.5f}, {0.7f, 0.0f, 1.0f, 0.0f}};
    static const GLdouble cd[3][4] = {{0.999, 0.5, 0.0019607842, 1}, {0.25, 0.75, 0.5, 0.25}, {0.0, 1.0, 0.66, 1}};
    static const GLubyte cu[3][4] = {{255, 128, 1, 255}, {0, 77, 200, 128}, {254, 255, 13, 0}};
    static const GLint ci[3][4] = {{2147483647, 1073741823, 0, 2147483647},
                                   {-2147483647 - 1, 536870911, 2147483647, 1073741823},
                                   {1, 1717986918, 858993459, -5}};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; ++k) {
        switch (i) {
        case 0: glColor3f(cf[k][0], cf[k][1], cf[k][2]); break;
        case 1: glColor3d(cd[k][0], cd[k][1], cd[k][2]); break;
        case 2: glColor3ub(cu[k][0], cu[k][1], cu[k][2]); break;
        case 3: glColor3i(ci[k][0], ci[k][1], ci[k][2]); break;
        case 4: glColor3fv(cf[k]); break;
        case 5: glColor3dv(cd[k]); break;
        case 6: glColor3ubv(cu[k]); break;
        case 7: glColor3iv(ci[k]); break;
        case 8: glColor4f(cf[k][0], cf[k][1], cf[k][2], cf[k][3]); break;
        case 9: glColor4d(cd[k][0], cd[k][1], cd[k][2], cd[k][3]); break;
        case 10: glColor4ub(cu[k][0], cu[k][1], cu[k][2], cu[k][3]); break;
        case 11: glColor4i(ci[k][0], ci[k][1], ci[k][2], ci[k][3]); break;
        case 12: glColor4fv(cf[k]); break;
        case 13: glColor4dv(cd[k]); break;
        case 14: glColor4ubv(cu[k]); break;
        default: glColor4iv(ci[k]); break;
        }
        static const float off[3][2] = {{0, 0}, {15.3f, 2.7f}, {6.6f, 15.1f}};
        glVertex2f(x + off[k][0], y + off[k][1]);
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 240.0, 0.0, 124.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 24; ++i)
        vertex_cell(i);
    for (int i = 0; i < 16; ++i)
        colour_cell(i);
}

const struct scene scene_vertex_forms = {
    .name = "vertex_forms",
    .summary = "every glVertex2/3/4 f/d/i/s(v) and glColor3/4 f/d/ub/i(v) form, one triangle each",
    .width = 240, .height = 124,
    .draw = draw,
};
