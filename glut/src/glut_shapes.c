/* glut_shapes.c — GLUT's geometric objects, generated here: sphere, cone, cylinder, torus, cube and the
 * Platonic solids (sizes and orientations as GLUT documents them).  Immediate mode with per-vertex (curved
 * surfaces) or per-face (flat solids) normals; the wire forms draw line loops and strips.  All arithmetic
 * is double precision and deterministic, so the mygl and OSMesa builds send identical vertices. */
#include "glut_internal.h"

#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---------------------------------------------------------------------------------------------------
 * Sphere: slices around the z axis, stacks from the +z pole to the -z pole. */
static void sphere_point(double r, double theta, double phi, int emit_normal)
{
    double nx = cos(theta) * sin(phi), ny = sin(theta) * sin(phi), nz = cos(phi);
    if (emit_normal)
        glNormal3d(nx, ny, nz);
    glVertex3d(nx * r, ny * r, nz * r);
}

void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    for (int i = 0; i < stacks; i++) {
        double phi0 = M_PI * i / stacks, phi1 = M_PI * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double theta = 2.0 * M_PI * (j == slices ? 0 : j) / slices;
            sphere_point(radius, theta, phi0, 1);
            sphere_point(radius, theta, phi1, 1);
        }
        glEnd();
    }
}

void glutWireSphere(GLdouble radius, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    for (int i = 1; i < stacks; i++) { /* latitude circles */
        double phi = M_PI * i / stacks;
        glBegin(GL_LINE_LOOP);
        for (int j = 0; j < slices; j++)
            sphere_point(radius, 2.0 * M_PI * j / slices, phi, 1);
        glEnd();
    }
    for (int j = 0; j < slices; j++) { /* meridians */
        double theta = 2.0 * M_PI * j / slices;
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= stacks; i++)
            sphere_point(radius, theta, M_PI * i / stacks, 1);
        glEnd();
    }
}

/* ---------------------------------------------------------------------------------------------------
 * Cone: base circle (radius base) at z = 0, apex at z = height. */
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    double len = sqrt(height * height + base * base);
    double nz = len > 0 ? base / len : 0, nr = len > 0 ? height / len : 1;
    glBegin(GL_TRIANGLE_FAN); /* the base faces -z */
    glNormal3d(0.0, 0.0, -1.0);
    glVertex3d(0.0, 0.0, 0.0);
    for (int j = slices; j >= 0; j--) {
        double t = 2.0 * M_PI * (j == slices ? 0 : j) / slices;
        glVertex3d(cos(t) * base, sin(t) * base, 0.0);
    }
    glEnd();
    for (int i = 0; i < stacks; i++) {
        double z0 = height * i / stacks, z1 = height * (i + 1) / stacks;
        double r0 = base * (stacks - i) / stacks, r1 = base * (stacks - i - 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double t = 2.0 * M_PI * (j == slices ? 0 : j) / slices, c = cos(t), s = sin(t);
            glNormal3d(c * nr, s * nr, nz);
            glVertex3d(c * r0, s * r0, z0);
            glVertex3d(c * r1, s * r1, z1);
        }
        glEnd();
    }
}

void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    double len = sqrt(height * height + base * base);
    double nz = len > 0 ? base / len : 0, nr = len > 0 ? height / len : 1;
    for (int i = 0; i < stacks; i++) {
        double z = height * i / stacks, r = base * (stacks - i) / stacks;
        glBegin(GL_LINE_LOOP);
        for (int j = 0; j < slices; j++) {
            double t = 2.0 * M_PI * j / slices;
            glNormal3d(cos(t) * nr, sin(t) * nr, nz);
            glVertex3d(cos(t) * r, sin(t) * r, z);
        }
        glEnd();
    }
    glBegin(GL_LINES);
    for (int j = 0; j < slices; j++) {
        double t = 2.0 * M_PI * j / slices;
        glNormal3d(cos(t) * nr, sin(t) * nr, nz);
        glVertex3d(cos(t) * base, sin(t) * base, 0.0);
        glVertex3d(0.0, 0.0, height);
    }
    glEnd();
}

/* ---------------------------------------------------------------------------------------------------
 * Cylinder (freeglut): radius, z from 0 to height, closed by two caps. */
void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0.0, 0.0, -1.0);
    glVertex3d(0.0, 0.0, 0.0);
    for (int j = slices; j >= 0; j--) {
        double t = 2.0 * M_PI * (j == slices ? 0 : j) / slices;
        glVertex3d(cos(t) * radius, sin(t) * radius, 0.0);
    }
    glEnd();
    for (int i = 0; i < stacks; i++) {
        double z0 = height * i / stacks, z1 = height * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double t = 2.0 * M_PI * (j == slices ? 0 : j) / slices, c = cos(t), s = sin(t);
            glNormal3d(c, s, 0.0);
            glVertex3d(c * radius, s * radius, z0);
            glVertex3d(c * radius, s * radius, z1);
        }
        glEnd();
    }
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0.0, 0.0, 1.0);
    glVertex3d(0.0, 0.0, height);
    for (int j = 0; j <= slices; j++) {
        double t = 2.0 * M_PI * (j == slices ? 0 : j) / slices;
        glVertex3d(cos(t) * radius, sin(t) * radius, height);
    }
    glEnd();
}

void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
    if (slices < 2 || stacks < 1)
        return;
    for (int i = 0; i <= stacks; i++) {
        double z = height * i / stacks;
        glBegin(GL_LINE_LOOP);
        for (int j = 0; j < slices; j++) {
            double t = 2.0 * M_PI * j / slices;
            glNormal3d(cos(t), sin(t), 0.0);
            glVertex3d(cos(t) * radius, sin(t) * radius, z);
        }
        glEnd();
    }
    glBegin(GL_LINES);
    for (int j = 0; j < slices; j++) {
        double t = 2.0 * M_PI * j / slices;
        glNormal3d(cos(t), sin(t), 0.0);
        glVertex3d(cos(t) * radius, sin(t) * radius, 0.0);
        glVertex3d(cos(t) * radius, sin(t) * radius, height);
    }
    glEnd();
}

/* ---------------------------------------------------------------------------------------------------
 * Torus around the z axis: a tube of radius inner swept along a circle of radius outer. */
static void torus_point(double r, double R, double theta, double phi)
{
    double ct = cos(theta), st = sin(theta), cp = cos(phi), sp = sin(phi);
    glNormal3d(ct * cp, st * cp, sp);
    glVertex3d(ct * (R + r * cp), st * (R + r * cp), r * sp);
}

void glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings)
{
    if (sides < 3 || rings < 3)
        return;
    for (int i = 0; i < rings; i++) {
        double t0 = 2.0 * M_PI * i / rings, t1 = 2.0 * M_PI * ((i + 1) % rings) / rings;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= sides; j++) {
            double p = 2.0 * M_PI * (j % sides) / sides;
            torus_point(innerRadius, outerRadius, t1, p);
            torus_point(innerRadius, outerRadius, t0, p);
        }
        glEnd();
    }
}

void glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings)
{
    if (sides < 3 || rings < 3)
        return;
    for (int i = 0; i < rings; i++) {
        glBegin(GL_LINE_LOOP);
        for (int j = 0; j < sides; j++)
            torus_point(innerRadius, outerRadius, 2.0 * M_PI * i / rings, 2.0 * M_PI * j / sides);
        glEnd();
    }
    for (int j = 0; j < sides; j++) {
        glBegin(GL_LINE_LOOP);
        for (int i = 0; i < rings; i++)
            torus_point(innerRadius, outerRadius, 2.0 * M_PI * i / rings, 2.0 * M_PI * j / sides);
        glEnd();
    }
}

/* ---------------------------------------------------------------------------------------------------
 * Cube: centred on the origin, edge size. */
void glutSolidCube(GLdouble size)
{
    static const int faces[6][4] = {
        {0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3},
    }; /* vertex v = (x bit 2, y bit 1, z bit 0); faces -x +x -y +y -z +z, counter-clockwise outside */
    static const double normals[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    double h = size / 2.0;
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glNormal3dv(normals[f]);
        for (int k = 0; k < 4; k++) {
            int v = faces[f][k];
            glVertex3d((v & 4) ? h : -h, (v & 2) ? h : -h, (v & 1) ? h : -h);
        }
    }
    glEnd();
}

void glutWireCube(GLdouble size)
{
    static const int faces[6][4] = {
        {0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3},
    };
    static const double normals[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    double h = size / 2.0;
    for (int f = 0; f < 6; f++) {
        glBegin(GL_LINE_LOOP);
        glNormal3dv(normals[f]);
        for (int k = 0; k < 4; k++) {
            int v = faces[f][k];
            glVertex3d((v & 4) ? h : -h, (v & 2) ? h : -h, (v & 1) ? h : -h);
        }
        glEnd();
    }
}

/* ---------------------------------------------------------------------------------------------------
 * Platonic solids.  Each is given by its vertices and its face normals; a face is the set of vertices
 * furthest along its normal, ordered counter-clockwise seen from outside.  Computed once. */
#define MAX_SOLID_VERTS 20
#define MAX_SOLID_FACES 20
#define MAX_FACE_VERTS 5

struct solid {
    int ready;
    int nverts, nfaces, per_face;
    double v[MAX_SOLID_VERTS][3];
    double n[MAX_SOLID_FACES][3];
    int face[MAX_SOLID_FACES][MAX_FACE_VERTS];
};

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void normalise(double *a)
{
    double l = sqrt(dot3(a, a));
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
}

static void build_faces(struct solid *s)
{
    for (int f = 0; f < s->nfaces; f++) {
        const double *n = s->n[f];
        double best = -1e300;
        for (int i = 0; i < s->nverts; i++)
            if (dot3(n, s->v[i]) > best)
                best = dot3(n, s->v[i]);
        int ids[MAX_SOLID_VERTS], count = 0;
        for (int i = 0; i < s->nverts; i++)
            if (dot3(n, s->v[i]) > best - 1e-9)
                ids[count++] = i;
        /* tangent basis (a, b) with a x b = n */
        double a[3] = {0, 0, 0};
        if (fabs(n[0]) < 0.9) { a[0] = 0; a[1] = -n[2]; a[2] = n[1]; }       /* x_axis x n */
        else { a[0] = n[2]; a[1] = 0; a[2] = -n[0]; }                       /* y_axis x n */
        normalise(a);
        double b[3] = {n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]};
        double angle[MAX_SOLID_VERTS];
        for (int k = 0; k < count; k++)
            angle[k] = atan2(dot3(s->v[ids[k]], b), dot3(s->v[ids[k]], a));
        for (int k = 1; k < count; k++) /* insertion sort by angle: counter-clockwise around n */
            for (int m = k; m > 0 && angle[m] < angle[m - 1]; m--) {
                double t = angle[m]; angle[m] = angle[m - 1]; angle[m - 1] = t;
                int u = ids[m]; ids[m] = ids[m - 1]; ids[m - 1] = u;
            }
        for (int k = 0; k < count && k < MAX_FACE_VERTS; k++)
            s->face[f][k] = ids[k];
        s->per_face = count;
    }
    s->ready = 1;
}

static void set3(double *d, double x, double y, double z) { d[0] = x; d[1] = y; d[2] = z; }

static const struct solid *tetrahedron(void)
{
    static struct solid s;
    if (!s.ready) { /* radius 1 */
        static const int sg[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
        s.nverts = s.nfaces = 4;
        for (int i = 0; i < 4; i++) {
            set3(s.v[i], sg[i][0], sg[i][1], sg[i][2]);
            normalise(s.v[i]);
            set3(s.n[i], -s.v[i][0], -s.v[i][1], -s.v[i][2]);
        }
        build_faces(&s);
    }
    return &s;
}

static const struct solid *octahedron(void)
{
    static struct solid s;
    if (!s.ready) { /* radius 1 */
        s.nverts = 6;
        s.nfaces = 8;
        for (int i = 0; i < 6; i++) {
            set3(s.v[i], 0, 0, 0);
            s.v[i][i / 2] = (i & 1) ? -1.0 : 1.0;
        }
        for (int f = 0; f < 8; f++) {
            set3(s.n[f], (f & 4) ? -1 : 1, (f & 2) ? -1 : 1, (f & 1) ? -1 : 1);
            normalise(s.n[f]);
        }
        build_faces(&s);
    }
    return &s;
}

/* The 12 points (0, +-1, +-phi) and their cyclic permutations: icosahedron vertices. */
static void icosa_points(double out[12][3])
{
    const double phi = (1.0 + sqrt(5.0)) / 2.0;
    int k = 0;
    for (int c = 0; c < 3; c++)
        for (int s1 = 0; s1 < 2; s1++)
            for (int s2 = 0; s2 < 2; s2++) {
                double p[3];
                p[c] = 0.0;
                p[(c + 1) % 3] = s1 ? -1.0 : 1.0;
                p[(c + 2) % 3] = s2 ? -phi : phi;
                set3(out[k++], p[0], p[1], p[2]);
            }
}

/* The 20 points (+-1, +-1, +-1), (0, +-phi, +-1/phi) and cyclic permutations: dodecahedron vertices (its
 * face centres point at the icosahedron's vertices, and the other way round). */
static void dodeca_points(double out[20][3])
{
    const double phi = (1.0 + sqrt(5.0)) / 2.0;
    int k = 0;
    for (int i = 0; i < 8; i++)
        set3(out[k++], (i & 4) ? -1 : 1, (i & 2) ? -1 : 1, (i & 1) ? -1 : 1);
    for (int c = 0; c < 3; c++)
        for (int s1 = 0; s1 < 2; s1++)
            for (int s2 = 0; s2 < 2; s2++) {
                double p[3];
                p[c] = 0.0;
                p[(c + 1) % 3] = s1 ? -phi : phi;
                p[(c + 2) % 3] = s2 ? -1.0 / phi : 1.0 / phi;
                set3(out[k++], p[0], p[1], p[2]);
            }
}

static const struct solid *icosahedron(void)
{
    static struct solid s;
    if (!s.ready) { /* radius 1 */
        double pts[20][3];
        icosa_points(pts);
        s.nverts = 12;
        for (int i = 0; i < 12; i++) {
            set3(s.v[i], pts[i][0], pts[i][1], pts[i][2]);
            normalise(s.v[i]);
        }
        dodeca_points(pts);
        s.nfaces = 20;
        for (int f = 0; f < 20; f++) {
            set3(s.n[f], pts[f][0], pts[f][1], pts[f][2]);
            normalise(s.n[f]);
        }
        build_faces(&s);
    }
    return &s;
}

static const struct solid *dodecahedron(void)
{
    static struct solid s;
    if (!s.ready) { /* GLUT's size: vertices at distance sqrt(3) (the cube corners (+-1, +-1, +-1)) */
        double pts[20][3];
        dodeca_points(pts);
        s.nverts = 20;
        for (int i = 0; i < 20; i++)
            set3(s.v[i], pts[i][0], pts[i][1], pts[i][2]);
        icosa_points(pts);
        s.nfaces = 12;
        for (int f = 0; f < 12; f++) {
            set3(s.n[f], pts[f][0], pts[f][1], pts[f][2]);
            normalise(s.n[f]);
        }
        build_faces(&s);
    }
    return &s;
}

static void draw_solid(const struct solid *s, int wire)
{
    for (int f = 0; f < s->nfaces; f++) {
        glBegin(wire ? GL_LINE_LOOP : GL_TRIANGLE_FAN);
        glNormal3dv(s->n[f]);
        for (int k = 0; k < s->per_face; k++)
            glVertex3dv(s->v[s->face[f][k]]);
        glEnd();
    }
}

void glutSolidTetrahedron(void) { draw_solid(tetrahedron(), 0); }
void glutWireTetrahedron(void) { draw_solid(tetrahedron(), 1); }
void glutSolidOctahedron(void) { draw_solid(octahedron(), 0); }
void glutWireOctahedron(void) { draw_solid(octahedron(), 1); }
void glutSolidIcosahedron(void) { draw_solid(icosahedron(), 0); }
void glutWireIcosahedron(void) { draw_solid(icosahedron(), 1); }
void glutSolidDodecahedron(void) { draw_solid(dodecahedron(), 0); }
void glutWireDodecahedron(void) { draw_solid(dodecahedron(), 1); }
