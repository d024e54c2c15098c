/* glut_teapot.c — the Utah teapot (Newell's Bezier patch data, in GLUT's layout: 10 patches with their
 * mirror images) tessellated here, without evaluators: each bicubic patch is evaluated on a (grid + 1)^2
 * lattice in double precision and drawn as GL_QUAD_STRIPs (solid) or GL_LINE_STRIPs (wire) in the order
 * glEvalMesh2 uses, with the normal dS/du x dS/dv (GL_AUTO_NORMAL's) and texture coordinates (u, v).
 * GLUT's placement (rotate 270 degrees about x, scale by size / 2, translate -1.5 along z) is applied to
 * the vertices here, so no GL state is touched; solid uses grid 14, wire grid 10, as GLUT does. */
#include "glut_internal.h"

#include <math.h>

static const int patches[10][16] = {
    {102, 103, 104, 105, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},          /* rim */
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},        /* body */
    {24, 25, 26, 27, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40},
    {96, 96, 96, 96, 97, 98, 99, 100, 101, 101, 101, 101, 0, 1, 2, 3},       /* lid */
    {0, 1, 2, 3, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117},
    {118, 118, 118, 118, 124, 122, 119, 121, 123, 126, 125, 120, 40, 39, 38, 37}, /* bottom */
    {41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56},        /* handle */
    {53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 28, 65, 66, 67},
    {68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83},        /* spout */
    {80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},
};

static const double points[127][3] = {
    {0.2, 0, 2.7}, {0.2, -0.112, 2.7}, {0.112, -0.2, 2.7}, {0, -0.2, 2.7},
    {1.3375, 0, 2.53125}, {1.3375, -0.749, 2.53125}, {0.749, -1.3375, 2.53125}, {0, -1.3375, 2.53125},
    {1.4375, 0, 2.53125}, {1.4375, -0.805, 2.53125}, {0.805, -1.4375, 2.53125}, {0, -1.4375, 2.53125},
    {1.5, 0, 2.4}, {1.5, -0.84, 2.4}, {0.84, -1.5, 2.4}, {0, -1.5, 2.4},
    {1.75, 0, 1.875}, {1.75, -0.98, 1.875}, {0.98, -1.75, 1.875}, {0, -1.75, 1.875},
    {2, 0, 1.35}, {2, -1.12, 1.35}, {1.12, -2, 1.35}, {0, -2, 1.35},
    {2, 0, 0.9}, {2, -1.12, 0.9}, {1.12, -2, 0.9}, {0, -2, 0.9},
    {-2, 0, 0.9}, {2, 0, 0.45}, {2, -1.12, 0.45}, {1.12, -2, 0.45}, {0, -2, 0.45},
    {1.5, 0, 0.225}, {1.5, -0.84, 0.225}, {0.84, -1.5, 0.225}, {0, -1.5, 0.225},
    {1.5, 0, 0.15}, {1.5, -0.84, 0.15}, {0.84, -1.5, 0.15}, {0, -1.5, 0.15},
    {-1.6, 0, 2.025}, {-1.6, -0.3, 2.025}, {-1.5, -0.3, 2.25}, {-1.5, 0, 2.25},
    {-2.3, 0, 2.025}, {-2.3, -0.3, 2.025}, {-2.5, -0.3, 2.25}, {-2.5, 0, 2.25},
    {-2.7, 0, 2.025}, {-2.7, -0.3, 2.025}, {-3, -0.3, 2.25}, {-3, 0, 2.25},
    {-2.7, 0, 1.8}, {-2.7, -0.3, 1.8}, {-3, -0.3, 1.8}, {-3, 0, 1.8},
    {-2.7, 0, 1.575}, {-2.7, -0.3, 1.575}, {-3, -0.3, 1.35}, {-3, 0, 1.35},
    {-2.5, 0, 1.125}, {-2.5, -0.3, 1.125}, {-2.65, -0.3, 0.9375}, {-2.65, 0, 0.9375},
    {-2, -0.3, 0.9}, {-1.9, -0.3, 0.6}, {-1.9, 0, 0.6},
    {1.7, 0, 1.425}, {1.7, -0.66, 1.425}, {1.7, -0.66, 0.6}, {1.7, 0, 0.6},
    {2.6, 0, 1.425}, {2.6, -0.66, 1.425}, {3.1, -0.66, 0.825}, {3.1, 0, 0.825},
    {2.3, 0, 2.1}, {2.3, -0.25, 2.1}, {2.4, -0.25, 2.025}, {2.4, 0, 2.025},
    {2.7, 0, 2.4}, {2.7, -0.25, 2.4}, {3.3, -0.25, 2.4}, {3.3, 0, 2.4},
    {2.8, 0, 2.475}, {2.8, -0.25, 2.475}, {3.525, -0.25, 2.49375}, {3.525, 0, 2.49375},
    {2.9, 0, 2.475}, {2.9, -0.15, 2.475}, {3.45, -0.15, 2.5125}, {3.45, 0, 2.5125},
    {2.8, 0, 2.4}, {2.8, -0.15, 2.4}, {3.2, -0.15, 2.4}, {3.2, 0, 2.4},
    {0, 0, 3.15}, {0.8, 0, 3.15}, {0.8, -0.45, 3.15}, {0.45, -0.8, 3.15}, {0, -0.8, 3.15},
    {0, 0, 2.85}, {1.4, 0, 2.4}, {1.4, -0.784, 2.4}, {0.784, -1.4, 2.4}, {0, -1.4, 2.4},
    {0.4, 0, 2.55}, {0.4, -0.224, 2.55}, {0.224, -0.4, 2.55}, {0, -0.4, 2.55},
    {1.3, 0, 2.55}, {1.3, -0.728, 2.55}, {0.728, -1.3, 2.55}, {0, -1.3, 2.55},
    {1.3, 0, 2.4}, {1.3, -0.728, 2.4}, {0.728, -1.3, 2.4}, {0, -1.3, 2.4},
    {0, 0, 0}, {1.425, -0.798, 0}, {1.5, 0, 0.075}, {1.425, 0, 0}, {0.798, -1.425, 0},
    {0, -1.5, 0.075}, {0, -1.425, 0}, {1.5, -0.84, 0.075}, {0.84, -1.5, 0.075},
};

#define MAX_GRID 64

/* Cubic Bernstein basis and its derivative at t. */
static void bernstein(double t, double b[4], double d[4])
{
    double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3.0 * s * s;
    d[1] = 3.0 * s * s - 6.0 * t * s;
    d[2] = 6.0 * t * s - 3.0 * t * t;
    d[3] = 3.0 * t * t;
}

/* S(u, v) = sum_j sum_k B_k(u) B_j(v) P[j][k] (GLUT's glMap2f layout: u runs along k) and its partials. */
static void eval_patch(const double p[4][4][3], double u, double v, double pos[3], double du[3], double dv[3])
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bernstein(u, bu, dbu);
    bernstein(v, bv, dbv);
    for (int c = 0; c < 3; c++) {
        double s = 0, su = 0, sv = 0;
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++) {
                s += bu[k] * bv[j] * p[j][k][c];
                su += dbu[k] * bv[j] * p[j][k][c];
                sv += bu[k] * dbv[j] * p[j][k][c];
            }
        pos[c] = s;
        du[c] = su;
        dv[c] = sv;
    }
}

struct lattice_point {
    double pos[3], normal[3], u, v;
};

static void patch_point(const double p[4][4][3], double u, double v, double half, struct lattice_point *out)
{
    double pos[3], du[3], dv[3], n[3];
    eval_patch(p, u, v, pos, du, dv);
    n[0] = du[1] * dv[2] - du[2] * dv[1];
    n[1] = du[2] * dv[0] - du[0] * dv[2];
    n[2] = du[0] * dv[1] - du[1] * dv[0];
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-12) {
        /* A collapsed edge (the lid's tip, the bottom's centre): take the normal a step inside. */
        double u2 = u < 0.5 ? u + 1e-3 : u - 1e-3, v2 = v < 0.5 ? v + 1e-3 : v - 1e-3;
        double pos2[3];
        eval_patch(p, u2, v2, pos2, du, dv);
        n[0] = du[1] * dv[2] - du[2] * dv[1];
        n[1] = du[2] * dv[0] - du[0] * dv[2];
        n[2] = du[0] * dv[1] - du[1] * dv[0];
        len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    if (len > 0) {
        n[0] /= len;
        n[1] /= len;
        n[2] /= len;
    }
    /* GLUT's placement: rotate 270 about x ((x, y, z) -> (x, z, -y)) after z -= 1.5, then scale. */
    out->pos[0] = half * pos[0];
    out->pos[1] = half * (pos[2] - 1.5);
    out->pos[2] = half * -pos[1];
    out->normal[0] = n[0];
    out->normal[1] = n[2];
    out->normal[2] = -n[1];
    out->u = u;
    out->v = v;
}

static void emit(const struct lattice_point *q)
{
    glTexCoord2d(q->u, q->v);
    glNormal3dv(q->normal);
    glVertex3dv(q->pos);
}

static void draw_patch(const double p[4][4][3], int grid, int wire, double half)
{
    static struct lattice_point lat[MAX_GRID + 1][MAX_GRID + 1]; /* [v index][u index] */
    for (int j = 0; j <= grid; j++)
        for (int i = 0; i <= grid; i++)
            patch_point(p, (double)i / grid, (double)j / grid, half, &lat[j][i]);
    if (!wire) {
        for (int j = 0; j < grid; j++) {
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= grid; i++) {
                emit(&lat[j][i]);
                emit(&lat[j + 1][i]);
            }
            glEnd();
        }
    } else {
        for (int j = 0; j <= grid; j++) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= grid; i++)
                emit(&lat[j][i]);
            glEnd();
        }
        for (int i = 0; i <= grid; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= grid; j++)
                emit(&lat[j][i]);
            glEnd();
        }
    }
}

static void teapot(int grid, double size, int wire)
{
    double half = 0.5 * size;
    for (int i = 0; i < 10; i++) {
        double p[4][4][3], q[4][4][3], r[4][4][3], s[4][4][3];
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++)
                for (int c = 0; c < 3; c++) {
                    double a = points[patches[i][j * 4 + k]][c];
                    double b = points[patches[i][j * 4 + (3 - k)]][c];
                    p[j][k][c] = a;
                    q[j][k][c] = c == 1 ? -b : b;  /* mirrored in y, columns reversed */
                    r[j][k][c] = c == 0 ? -b : b;  /* mirrored in x, columns reversed */
                    s[j][k][c] = c < 2 ? -a : a;   /* mirrored in x and y */
                }
        draw_patch((const double (*)[4][3])p, grid, wire, half);
        draw_patch((const double (*)[4][3])q, grid, wire, half);
        if (i < 6) { /* the rim, body, lid and bottom go all the way round; the handle and spout do not */
            draw_patch((const double (*)[4][3])r, grid, wire, half);
            draw_patch((const double (*)[4][3])s, grid, wire, half);
        }
    }
}

void glutSolidTeapot(GLdouble size) { teapot(14, size, 0); }
void glutWireTeapot(GLdouble size) { teapot(10, size, 1); }
