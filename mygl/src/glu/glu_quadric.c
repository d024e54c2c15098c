/*
 * glu_quadric.c — quadric objects: gluSphere, gluCylinder, gluDisk and gluPartialDisk.
 *
 * They issue exactly the GL call sequence of Mesa's GLU 9.0.2 (glBegin modes, glNormal3f,
 * glTexCoord2f and glVertex3f in the same order, with bit-identical float arguments).  The facts that
 * make that possible (docs/glu.md):
 *   - angles are computed in double (PI * k / n) and stored in a float; sin/cos are the double libm
 *     functions of that float, the results stored in float tables of at most 240 entries (slices and
 *     stacks are clamped to 239);
 *   - the table entry [slices] repeats entry [0], so the seam closes exactly;
 *   - radii per ring are "double radius - float delta * ((float)j / n)", rounded to float; heights
 *     "j * height / stacks" in double; products of two table entries are float products.
 * Where GLU 9.0.2 reads uninitialised tables (GLU_FLAT normals with GLU_POINT or GLU_SILHOUETTE, and
 * a sphere's south apex normal when stacks > slices), this file uses the smooth-normal tables instead.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#define QUAD_PI 3.14159265358979323846
#define QUAD_CACHE 240 /* table size of GLU 9.0.2: slices/stacks are clamped to QUAD_CACHE - 1 */

struct GLUquadric {
    GLenum normals;
    GLboolean texture;
    GLenum orientation;
    GLenum draw_style;
    void (GLAPIENTRY *error_cb)(GLenum);
};

GLAPI GLUquadric *GLAPIENTRY gluNewQuadric(void)
{
    GLUquadric *q = malloc(sizeof(*q));
    if (!q)
        return NULL;
    q->normals = GLU_SMOOTH;
    q->texture = GL_FALSE;
    q->orientation = GLU_OUTSIDE;
    q->draw_style = GLU_FILL;
    q->error_cb = NULL;
    return q;
}

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric *q)
{
    free(q);
}

static void quad_error(GLUquadric *q, GLenum err)
{
    if (q->error_cb)
        q->error_cb(err);
}

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric *q, GLenum which, _GLUfuncptr fn)
{
    if (!q)
        return;
    if (which != GLU_ERROR) {
        quad_error(q, GLU_INVALID_ENUM);
        return;
    }
    q->error_cb = (void (GLAPIENTRY *)(GLenum))fn;
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric *q, GLenum normals)
{
    if (!q)
        return;
    if (normals != GLU_SMOOTH && normals != GLU_FLAT && normals != GLU_NONE) {
        quad_error(q, GLU_INVALID_ENUM);
        return;
    }
    q->normals = normals;
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric *q, GLboolean texture)
{
    if (q)
        q->texture = texture; /* GLU 9.0.2 stores any value */
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric *q, GLenum orientation)
{
    if (!q)
        return;
    if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) {
        quad_error(q, GLU_INVALID_ENUM);
        return;
    }
    q->orientation = orientation;
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric *q, GLenum style)
{
    if (!q)
        return;
    if (style != GLU_POINT && style != GLU_LINE && style != GLU_FILL && style != GLU_SILHOUETTE) {
        quad_error(q, GLU_INVALID_ENUM);
        return;
    }
    q->draw_style = style;
}

/* Texture coordinate helpers in GLU's precision. */
static inline GLfloat frac_f(int k, int n) { return (GLfloat)k / n; }
static inline GLfloat one_minus_frac(int k, int n) { return 1 - (GLfloat)k / n; }
/* "tex * table + 0.5": a float product, the sum in double, rounded to float. */
static inline GLfloat half_plus(GLfloat product) { return (GLfloat)((double)product + 0.5); }

/* ------------------------------------------------------------------------------------------------
 * Cylinder
 * ---------------------------------------------------------------------------------------------- */

/* Radius of ring j of n: double base - float delta * float(j / n), rounded to float. */
static inline GLfloat ring_radius(double base, GLfloat delta, int j, int n)
{
    const GLfloat prod = delta * frac_f(j, n);
    return (GLfloat)(base - (double)prod);
}

GLAPI void GLAPIENTRY gluCylinder(GLUquadric *q, GLdouble base, GLdouble top, GLdouble height,
                                  GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) {
        quad_error(q, GLU_INVALID_VALUE);
        return;
    }
    const GLfloat delta = (GLfloat)(base - top);
    const GLfloat length = (GLfloat)sqrt((double)(delta * delta) + height * height);
    if (length == 0.0f) {
        quad_error(q, GLU_INVALID_VALUE);
        return;
    }
    const GLfloat z_normal = delta / length;
    const GLfloat xy_ratio = (GLfloat)(height / length);
    const double sign = q->orientation == GLU_OUTSIDE ? 1.0 : -1.0;
    const GLfloat ratio = (GLfloat)(sign * xy_ratio);

    GLfloat vs[QUAD_CACHE], vc[QUAD_CACHE];   /* vertex directions */
    GLfloat ns[QUAD_CACHE], nc[QUAD_CACHE];   /* smooth normals (at the vertices) */
    GLfloat fs[QUAD_CACHE], fc[QUAD_CACHE];   /* flat normals (mid-face angles) */
    for (int i = 0; i < slices; i++) {
        const GLfloat a = (GLfloat)(2 * QUAD_PI * i / slices);
        vs[i] = (GLfloat)sin(a);
        vc[i] = (GLfloat)cos(a);
        ns[i] = (GLfloat)(ratio * sin(a));
        nc[i] = (GLfloat)(ratio * cos(a));
        const GLfloat b = (GLfloat)(2 * QUAD_PI * (i - 0.5) / slices);
        fs[i] = (GLfloat)(ratio * sin(b));
        fc[i] = (GLfloat)(ratio * cos(b));
    }
    vs[slices] = vs[0]; vc[slices] = vc[0];
    ns[slices] = ns[0]; nc[slices] = nc[0];
    fs[slices] = fs[0]; fc[slices] = fc[0];

    const bool outside = q->orientation == GLU_OUTSIDE;
    const bool tex = q->texture;

    switch (q->draw_style) {
    case GLU_FILL:
        for (int j = 0; j < stacks; j++) {
            const GLfloat z_lo = (GLfloat)(j * height / stacks);
            const GLfloat z_hi = (GLfloat)((j + 1) * height / stacks);
            const GLfloat r_lo = ring_radius(base, delta, j, stacks);
            const GLfloat r_hi = ring_radius(base, delta, j + 1, stacks);
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (q->normals == GLU_FLAT)
                    glNormal3f(fs[i], fc[i], z_normal);
                else if (q->normals == GLU_SMOOTH)
                    glNormal3f(ns[i], nc[i], z_normal);
                /* outside: the lower ring first; inside: the upper ring first */
                for (int k = 0; k < 2; k++) {
                    const bool low = outside ? k == 0 : k == 1;
                    if (tex)
                        glTexCoord2f(one_minus_frac(i, slices), frac_f(low ? j : j + 1, stacks));
                    const GLfloat r = low ? r_lo : r_hi;
                    glVertex3f(r * vs[i], r * vc[i], low ? z_lo : z_hi);
                }
            }
            glEnd();
        }
        break;
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < slices; i++) {
            if (q->normals != GLU_NONE)
                glNormal3f(ns[i], nc[i], z_normal);
            for (int j = 0; j <= stacks; j++) {
                const GLfloat z = (GLfloat)(j * height / stacks);
                const GLfloat r = ring_radius(base, delta, j, stacks);
                if (tex)
                    glTexCoord2f(one_minus_frac(i, slices), frac_f(j, stacks));
                glVertex3f(r * vs[i], r * vc[i], z);
            }
        }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE: {
        /* GLU_LINE draws every ring (inner ones first); GLU_SILHOUETTE only the two end rings. */
        const int first_inner = q->draw_style == GLU_LINE ? 1 : stacks;
        for (int pass = 0; pass < 2; pass++) {
            const int j0 = pass == 0 ? first_inner : 0;
            const int j1 = pass == 0 ? stacks - 1 : stacks;
            const int step = pass == 0 ? 1 : stacks;
            for (int j = j0; j <= j1; j += step) {
                const GLfloat z = (GLfloat)(j * height / stacks);
                const GLfloat r = ring_radius(base, delta, j, stacks);
                glBegin(GL_LINE_STRIP);
                for (int i = 0; i <= slices; i++) {
                    if (q->normals == GLU_FLAT)
                        glNormal3f(fs[i], fc[i], z_normal);
                    else if (q->normals == GLU_SMOOTH)
                        glNormal3f(ns[i], nc[i], z_normal);
                    if (tex)
                        glTexCoord2f(one_minus_frac(i, slices), frac_f(j, stacks));
                    glVertex3f(r * vs[i], r * vc[i], z);
                }
                glEnd();
            }
        }
        for (int i = 0; i < slices; i++) {
            if (q->normals != GLU_NONE)
                glNormal3f(ns[i], nc[i], 0.0f);
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                const GLfloat z = (GLfloat)(j * height / stacks);
                const GLfloat r = ring_radius(base, delta, j, stacks);
                if (tex)
                    glTexCoord2f(one_minus_frac(i, slices), frac_f(j, stacks));
                glVertex3f(r * vs[i], r * vc[i], z);
            }
            glEnd();
        }
        break;
    }
    default:
        break;
    }
}

/* ------------------------------------------------------------------------------------------------
 * Disks
 * ---------------------------------------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices, GLint loops)
{
    gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}

GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric *q, GLdouble inner, GLdouble outer, GLint slices,
                                     GLint loops, GLdouble start, GLdouble sweep)
{
    if (!q)
        return;
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) {
        quad_error(q, GLU_INVALID_VALUE);
        return;
    }
    /* GLU 9.0.2 maps a sweep below -360 to +360, clamps above 360, and turns a negative sweep into
     * a positive one starting at start + sweep. */
    if (sweep < -360.0)
        sweep = 360.0;
    if (sweep > 360.0)
        sweep = 360.0;
    if (sweep < 0) {
        start += sweep;
        sweep = -sweep;
    }
    const bool full = sweep == 360.0;
    const int spokes = full ? slices : slices + 1;
    const GLfloat delta = (GLfloat)(outer - inner);
    const GLfloat offset = (GLfloat)(start / 180.0 * QUAD_PI);

    GLfloat vs[QUAD_CACHE], vc[QUAD_CACHE];
    for (int i = 0; i <= slices; i++) {
        const GLfloat a = (GLfloat)(offset + ((QUAD_PI * sweep) / 180.0) * i / slices);
        vs[i] = (GLfloat)sin(a);
        vc[i] = (GLfloat)cos(a);
    }
    if (full) {
        vs[slices] = vs[0];
        vc[slices] = vc[0];
    }
    const bool outside = q->orientation == GLU_OUTSIDE;
    const bool tex = q->texture;

    if (q->normals != GLU_NONE)
        glNormal3f(0.0f, 0.0f, outside ? 1.0f : -1.0f);

    /* texture radius of ring radius r: r / outer / 2 in double, rounded to float */
#define TEXR(r) ((GLfloat)((r) / outer / 2))
    switch (q->draw_style) {
    case GLU_FILL: {
        int rings = loops;
        if (inner == 0.0) {
            rings = loops - 1;
            glBegin(GL_TRIANGLE_FAN);
            if (tex)
                glTexCoord2f(0.5f, 0.5f);
            glVertex3f(0.0f, 0.0f, 0.0f);
            const GLfloat r = ring_radius(outer, delta, loops - 1, loops);
            const GLfloat t = tex ? TEXR(r) : 0.0f;
            for (int k = 0; k <= slices; k++) {
                const int i = outside ? slices - k : k;
                if (tex)
                    glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                glVertex3f(r * vs[i], r * vc[i], 0.0f);
            }
            glEnd();
        }
        for (int j = 0; j < rings; j++) {
            const GLfloat r_lo = ring_radius(outer, delta, j, loops);
            const GLfloat r_hi = ring_radius(outer, delta, j + 1, loops);
            const GLfloat t_lo = tex ? TEXR(r_lo) : 0.0f;
            const GLfloat t_hi = tex ? TEXR(r_hi) : 0.0f;
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                for (int k = 0; k < 2; k++) {
                    const bool low = outside ? k == 0 : k == 1; /* "low" = the outer ring */
                    const GLfloat r = low ? r_lo : r_hi, t = low ? t_lo : t_hi;
                    if (tex)
                        glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                    glVertex3f(r * vs[i], r * vc[i], 0.0f);
                }
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int i = 0; i < spokes; i++) {
            for (int j = 0; j <= loops; j++) {
                const GLfloat r = ring_radius(outer, delta, j, loops);
                if (tex) {
                    const GLfloat t = TEXR(r);
                    glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                }
                glVertex3f(r * vs[i], r * vc[i], 0.0f);
            }
        }
        glEnd();
        break;
    case GLU_LINE:
        if (inner == outer) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (tex)
                    glTexCoord2f(half_plus(vs[i] / 2), half_plus(vc[i] / 2));
                /* double radius times float table entry, in double */
                glVertex3f((GLfloat)(inner * vs[i]), (GLfloat)(inner * vc[i]), 0.0f);
            }
            glEnd();
            break;
        }
        for (int j = 0; j <= loops; j++) {
            const GLfloat r = ring_radius(outer, delta, j, loops);
            const GLfloat t = tex ? TEXR(r) : 0.0f;
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (tex)
                    glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                glVertex3f(r * vs[i], r * vc[i], 0.0f);
            }
            glEnd();
        }
        for (int i = 0; i < spokes; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= loops; j++) {
                const GLfloat r = ring_radius(outer, delta, j, loops);
                if (tex) {
                    const GLfloat t = TEXR(r);
                    glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                }
                glVertex3f(r * vs[i], r * vc[i], 0.0f);
            }
            glEnd();
        }
        break;
    case GLU_SILHOUETTE:
        if (sweep < 360.0) {
            for (int i = 0; i <= slices; i += slices) {
                glBegin(GL_LINE_STRIP);
                for (int j = 0; j <= loops; j++) {
                    const GLfloat r = ring_radius(outer, delta, j, loops);
                    if (tex) {
                        const GLfloat t = TEXR(r);
                        glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                    }
                    glVertex3f(r * vs[i], r * vc[i], 0.0f);
                }
                glEnd();
            }
        }
        for (int j = 0; j <= loops; j += loops) {
            const GLfloat r = ring_radius(outer, delta, j, loops);
            const GLfloat t = tex ? TEXR(r) : 0.0f;
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (tex)
                    glTexCoord2f(half_plus(t * vs[i]), half_plus(t * vc[i]));
                glVertex3f(r * vs[i], r * vc[i], 0.0f);
            }
            glEnd();
            if (inner == outer)
                break;
        }
        break;
    default:
        break;
    }
#undef TEXR
}

/* ------------------------------------------------------------------------------------------------
 * Sphere
 * ---------------------------------------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluSphere(GLUquadric *q, GLdouble radius, GLint slices, GLint stacks)
{
    if (!q)
        return;
    if (slices >= QUAD_CACHE)
        slices = QUAD_CACHE - 1;
    if (stacks >= QUAD_CACHE)
        stacks = QUAD_CACHE - 1;
    if (slices < 2 || stacks < 1 || radius < 0.0) {
        quad_error(q, GLU_INVALID_VALUE);
        return;
    }
    const bool outside = q->orientation == GLU_OUTSIDE;
    const bool tex = q->texture;
    const GLenum normals = q->normals;

    /* a: around the axis (slices); b: from the north pole (stacks).
     * v*: vertex tables (vb scaled by the radius), n*: smooth normals, f*: flat (half-step) normals. */
    GLfloat vsa[QUAD_CACHE], vca[QUAD_CACHE], fsa[QUAD_CACHE], fca[QUAD_CACHE];
    GLfloat vsb[QUAD_CACHE], vcb[QUAD_CACHE], nsb[QUAD_CACHE], ncb[QUAD_CACHE];
    GLfloat fsb[QUAD_CACHE], fcb[QUAD_CACHE];
    for (int i = 0; i < slices; i++) {
        const GLfloat a = (GLfloat)(2 * QUAD_PI * i / slices);
        vsa[i] = (GLfloat)sin(a);
        vca[i] = (GLfloat)cos(a);
        const GLfloat b = (GLfloat)(2 * QUAD_PI * (i - 0.5) / slices);
        fsa[i] = (GLfloat)sin(b);
        fca[i] = (GLfloat)cos(b);
    }
    vsa[slices] = vsa[0]; vca[slices] = vca[0];
    fsa[slices] = fsa[0]; fca[slices] = fca[0];
    const GLfloat *nsa = vsa, *nca = vca; /* the smooth normal tables around the axis are copies */
    for (int j = 0; j <= stacks; j++) {
        const GLfloat a = (GLfloat)(QUAD_PI * j / stacks);
        nsb[j] = (GLfloat)(outside ? sin(a) : -sin(a));
        ncb[j] = (GLfloat)(outside ? cos(a) : -cos(a));
        vsb[j] = (GLfloat)(radius * sin(a));
        vcb[j] = (GLfloat)(radius * cos(a));
        const GLfloat b = (GLfloat)(QUAD_PI * (j - 0.5) / stacks);
        fsb[j] = (GLfloat)(outside ? sin(b) : -sin(b));
        fcb[j] = (GLfloat)(outside ? cos(b) : -cos(b));
    }
    vsb[0] = 0;       /* the poles come to a point */
    vsb[stacks] = 0;

    switch (q->draw_style) {
    case GLU_FILL: {
        int j_first = 0, j_end = stacks;
        if (!tex) {
            /* The caps are triangle fans (not when texturing: the apex needs a texcoord per face). */
            j_first = 1;
            j_end = stacks - 1;
            for (int cap = 0; cap < 2; cap++) {
                const int ring = cap == 0 ? 1 : stacks - 1;
                const GLfloat sr = vsb[ring], z = vcb[ring];
                GLfloat s3 = 0, c3 = 0;
                if (normals == GLU_FLAT) {
                    s3 = fsb[cap == 0 ? 1 : stacks];
                    c3 = fcb[cap == 0 ? 1 : stacks];
                } else if (normals == GLU_SMOOTH) {
                    s3 = nsb[ring];
                    c3 = ncb[ring];
                    const int pole = cap == 0 ? 0 : stacks;
                    /* GLU indexes the slice table with the pole's stack index here */
                    const GLfloat sa = pole <= slices ? nsa[pole] : 0.0f;
                    const GLfloat ca = pole <= slices ? nca[pole] : 0.0f;
                    glNormal3f(sa * nsb[pole], ca * nsb[pole], ncb[pole]);
                }
                glBegin(GL_TRIANGLE_FAN);
                glVertex3f(0.0f, 0.0f, (GLfloat)(cap == 0 ? radius : -radius));
                /* north cap outside and south cap inside run backwards */
                const bool backwards = (cap == 0) == outside;
                for (int k = 0; k <= slices; k++) {
                    const int i = backwards ? slices - k : k;
                    if (normals == GLU_SMOOTH) {
                        glNormal3f(nsa[i] * s3, nca[i] * s3, c3);
                    } else if (normals == GLU_FLAT) {
                        if (!backwards)
                            glNormal3f(fsa[i] * s3, fca[i] * s3, c3);
                        else if (i != slices)
                            glNormal3f(fsa[i + 1] * s3, fca[i + 1] * s3, c3);
                    }
                    glVertex3f(sr * vsa[i], sr * vca[i], z);
                }
                glEnd();
            }
        }
        for (int j = j_first; j < j_end; j++) {
            const GLfloat z_lo = vcb[j], z_hi = vcb[j + 1];
            const GLfloat s_lo = vsb[j], s_hi = vsb[j + 1];
            GLfloat s3 = 0, c3 = 0, s4 = 0, c4 = 0;
            if (normals == GLU_FLAT) {
                s4 = fsb[j + 1];
                c4 = fcb[j + 1];
            } else if (normals == GLU_SMOOTH) {
                const int first = outside ? j + 1 : j, second = outside ? j : j + 1;
                s3 = nsb[first]; c3 = ncb[first];
                s4 = nsb[second]; c4 = ncb[second];
            }
            glBegin(GL_QUAD_STRIP);
            for (int i = 0; i <= slices; i++) {
                /* outside: ring j+1 then ring j; inside: ring j then ring j+1 */
                if (normals == GLU_SMOOTH)
                    glNormal3f(nsa[i] * s3, nca[i] * s3, c3);
                {
                    const bool hi = outside;
                    if (tex)
                        glTexCoord2f(one_minus_frac(i, slices), one_minus_frac(hi ? j + 1 : j, stacks));
                    const GLfloat sr = hi ? s_hi : s_lo;
                    glVertex3f(sr * vsa[i], sr * vca[i], hi ? z_hi : z_lo);
                }
                if (normals == GLU_SMOOTH)
                    glNormal3f(nsa[i] * s4, nca[i] * s4, c4);
                else if (normals == GLU_FLAT)
                    glNormal3f(fsa[i] * s4, fca[i] * s4, c4);
                {
                    const bool hi = !outside;
                    if (tex)
                        glTexCoord2f(one_minus_frac(i, slices), one_minus_frac(hi ? j + 1 : j, stacks));
                    const GLfloat sr = hi ? s_hi : s_lo;
                    glVertex3f(sr * vsa[i], sr * vca[i], hi ? z_hi : z_lo);
                }
            }
            glEnd();
        }
        break;
    }
    case GLU_POINT:
        glBegin(GL_POINTS);
        for (int j = 0; j <= stacks; j++) {
            for (int i = 0; i < slices; i++) {
                if (normals != GLU_NONE)
                    glNormal3f(nsa[i] * nsb[j], nca[i] * nsb[j], ncb[j]);
                if (tex)
                    glTexCoord2f(one_minus_frac(i, slices), one_minus_frac(j, stacks));
                glVertex3f(vsb[j] * vsa[i], vsb[j] * vca[i], vcb[j]);
            }
        }
        glEnd();
        break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
        /* GLU 9.0.2 draws the full wire frame for GLU_SILHOUETTE too. */
        for (int j = 1; j < stacks; j++) {
            glBegin(GL_LINE_STRIP);
            for (int i = 0; i <= slices; i++) {
                if (normals == GLU_FLAT)
                    glNormal3f(fsa[i] * nsb[j], fca[i] * nsb[j], ncb[j]);
                else if (normals == GLU_SMOOTH)
                    glNormal3f(nsa[i] * nsb[j], nca[i] * nsb[j], ncb[j]);
                if (tex)
                    glTexCoord2f(one_minus_frac(i, slices), one_minus_frac(j, stacks));
                glVertex3f(vsb[j] * vsa[i], vsb[j] * vca[i], vcb[j]);
            }
            glEnd();
        }
        for (int i = 0; i < slices; i++) {
            glBegin(GL_LINE_STRIP);
            for (int j = 0; j <= stacks; j++) {
                if (normals == GLU_FLAT)
                    glNormal3f(nsa[i] * fsb[j], nca[i] * fsb[j], fcb[j]);
                else if (normals == GLU_SMOOTH)
                    glNormal3f(nsa[i] * nsb[j], nca[i] * nsb[j], ncb[j]);
                if (tex)
                    glTexCoord2f(one_minus_frac(i, slices), one_minus_frac(j, stacks));
                glVertex3f(vsa[i] * vsb[j], vca[i] * vsb[j], vcb[j]);
            }
            glEnd();
        }
        break;
    default:
        break;
    }
}
