/*
 * glu_tess.c — the GLU polygon tessellator's entry points: objects, state machine, properties,
 * callbacks, and the output of what glu_tess_region.c computes.
 *
 * API behaviour follows GLU 9.0.2 (docs/glu.md): misplaced calls report GLU_TESS_MISSING_* and move
 * the state one level at a time; gluTessProperty's quirks (an integer that is no winding rule sets
 * GLU_TESS_BOUNDARY_ONLY instead); a _DATA callback takes precedence over the plain one; vertices with
 * a coordinate beyond GLU_TESS_MAX_COORD are clamped with GLU_TESS_COORD_TOO_LARGE; an intersection
 * without combine data reports GLU_TESS_NEED_COMBINE_CALLBACK and the polygon produces no output;
 * the normal is computed (and the orientation chosen so the contours' total area is non-negative)
 * when none is given, and the projection drops the normal's longest axis.
 * Output: GL_TRIANGLES (with edge flags when an edge flag callback is set) or, in boundary-only mode,
 * one GL_LINE_LOOP per boundary contour.  The triangulation itself is ours, not GLU's.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glu/glu_tess.h"

enum tess_state { T_DORMANT, T_IN_POLYGON, T_IN_CONTOUR };

struct GLUtesselator {
    enum tess_state state;
    double normal[3];
    double tolerance;
    GLenum winding_rule;
    bool boundary_only;
    bool flag_edges;
    void *polygon_data;

    void (GLAPIENTRY *begin)(GLenum);
    void (GLAPIENTRY *begin_data)(GLenum, void *);
    void (GLAPIENTRY *vertex)(void *);
    void (GLAPIENTRY *vertex_data)(void *, void *);
    void (GLAPIENTRY *end)(void);
    void (GLAPIENTRY *end_data)(void *);
    void (GLAPIENTRY *error)(GLenum);
    void (GLAPIENTRY *error_data)(GLenum, void *);
    void (GLAPIENTRY *edge_flag)(GLboolean);
    void (GLAPIENTRY *edge_flag_data)(GLboolean, void *);
    void (GLAPIENTRY *combine)(GLdouble[3], void *[4], GLfloat[4], void **);
    void (GLAPIENTRY *combine_data)(GLdouble[3], void *[4], GLfloat[4], void **, void *);

    struct tess_vertex *verts;
    int nverts, cap;
    int *contour_start; /* contour_count + 1 entries while in a polygon */
    int contour_count, contour_cap;
    bool fatal;         /* an intersection got no combine data */
    bool oom;
};

static void call_error(GLUtesselator *t, GLenum err)
{
    if (t->error_data)
        t->error_data(err, t->polygon_data);
    else if (t->error)
        t->error(err);
}

static void call_begin(GLUtesselator *t, GLenum mode)
{
    if (t->begin_data)
        t->begin_data(mode, t->polygon_data);
    else if (t->begin)
        t->begin(mode);
}

static void call_vertex(GLUtesselator *t, void *data)
{
    if (t->vertex_data)
        t->vertex_data(data, t->polygon_data);
    else if (t->vertex)
        t->vertex(data);
}

static void call_end(GLUtesselator *t)
{
    if (t->end_data)
        t->end_data(t->polygon_data);
    else if (t->end)
        t->end();
}

static void call_edge_flag(GLUtesselator *t, GLboolean flag)
{
    if (t->edge_flag_data)
        t->edge_flag_data(flag, t->polygon_data);
    else if (t->edge_flag)
        t->edge_flag(flag);
}

GLAPI GLUtesselator *GLAPIENTRY gluNewTess(void)
{
    GLUtesselator *t = calloc(1, sizeof(*t));
    if (!t)
        return NULL;
    t->state = T_DORMANT;
    t->tolerance = 0.0;
    t->winding_rule = GLU_TESS_WINDING_ODD;
    return t;
}

static void make_dormant(GLUtesselator *t)
{
    t->state = T_DORMANT;
    t->nverts = 0;
    t->contour_count = 0;
}

/* Moves one level at a time to the wanted state, reporting each missing call (as GLU does). */
static void require_state(GLUtesselator *t, enum tess_state want)
{
    while (t->state != want) {
        if (t->state < want) {
            if (t->state == T_DORMANT) {
                call_error(t, GLU_TESS_MISSING_BEGIN_POLYGON);
                gluTessBeginPolygon(t, NULL);
            } else {
                call_error(t, GLU_TESS_MISSING_BEGIN_CONTOUR);
                gluTessBeginContour(t);
            }
        } else {
            if (t->state == T_IN_CONTOUR) {
                call_error(t, GLU_TESS_MISSING_END_CONTOUR);
                gluTessEndContour(t);
            } else {
                call_error(t, GLU_TESS_MISSING_END_POLYGON);
                make_dormant(t);
            }
        }
    }
}

GLAPI void GLAPIENTRY gluDeleteTess(GLUtesselator *t)
{
    if (!t)
        return;
    require_state(t, T_DORMANT);
    free(t->verts);
    free(t->contour_start);
    free(t);
}

GLAPI void GLAPIENTRY gluTessProperty(GLUtesselator *t, GLenum which, GLdouble value)
{
    if (!t)
        return;
    switch (which) {
    case GLU_TESS_TOLERANCE:
        if (value < 0.0 || value > 1.0)
            break;
        t->tolerance = value;
        return;
    case GLU_TESS_WINDING_RULE: {
        const GLenum rule = (GLenum)value;
        if (rule != value)
            break; /* not an integer */
        switch (rule) {
        case GLU_TESS_WINDING_ODD:
        case GLU_TESS_WINDING_NONZERO:
        case GLU_TESS_WINDING_POSITIVE:
        case GLU_TESS_WINDING_NEGATIVE:
        case GLU_TESS_WINDING_ABS_GEQ_TWO:
            t->winding_rule = rule;
            return;
        default:
            break;
        }
        /* GLU 9.0.2 falls through here: an integer that is no rule sets boundary-only mode */
        t->boundary_only = value != 0;
        return;
    }
    case GLU_TESS_BOUNDARY_ONLY:
        t->boundary_only = value != 0;
        return;
    default:
        call_error(t, GLU_INVALID_ENUM);
        return;
    }
    call_error(t, GLU_INVALID_VALUE);
}

GLAPI void GLAPIENTRY gluGetTessProperty(GLUtesselator *t, GLenum which, GLdouble *value)
{
    if (!t || !value)
        return;
    switch (which) {
    case GLU_TESS_TOLERANCE:
        *value = t->tolerance;
        break;
    case GLU_TESS_WINDING_RULE:
        *value = t->winding_rule;
        break;
    case GLU_TESS_BOUNDARY_ONLY:
        *value = t->boundary_only;
        break;
    default:
        *value = 0.0;
        call_error(t, GLU_INVALID_ENUM);
        break;
    }
}

GLAPI void GLAPIENTRY gluTessNormal(GLUtesselator *t, GLdouble x, GLdouble y, GLdouble z)
{
    if (!t)
        return;
    t->normal[0] = x;
    t->normal[1] = y;
    t->normal[2] = z;
}

GLAPI void GLAPIENTRY gluTessCallback(GLUtesselator *t, GLenum which, _GLUfuncptr fn)
{
    if (!t)
        return;
    switch (which) {
    case GLU_TESS_BEGIN: t->begin = (void (GLAPIENTRY *)(GLenum))fn; return;
    case GLU_TESS_BEGIN_DATA: t->begin_data = (void (GLAPIENTRY *)(GLenum, void *))fn; return;
    case GLU_TESS_VERTEX: t->vertex = (void (GLAPIENTRY *)(void *))fn; return;
    case GLU_TESS_VERTEX_DATA: t->vertex_data = (void (GLAPIENTRY *)(void *, void *))fn; return;
    case GLU_TESS_END: t->end = (void (GLAPIENTRY *)(void))fn; return;
    case GLU_TESS_END_DATA: t->end_data = (void (GLAPIENTRY *)(void *))fn; return;
    case GLU_TESS_ERROR: t->error = (void (GLAPIENTRY *)(GLenum))fn; return;
    case GLU_TESS_ERROR_DATA: t->error_data = (void (GLAPIENTRY *)(GLenum, void *))fn; return;
    case GLU_TESS_EDGE_FLAG:
        t->edge_flag = (void (GLAPIENTRY *)(GLboolean))fn;
        t->flag_edges = fn != NULL; /* as GLU: the last edge flag callback set decides */
        return;
    case GLU_TESS_EDGE_FLAG_DATA:
        t->edge_flag_data = (void (GLAPIENTRY *)(GLboolean, void *))fn;
        t->flag_edges = fn != NULL;
        return;
    case GLU_TESS_COMBINE:
        t->combine = (void (GLAPIENTRY *)(GLdouble[3], void *[4], GLfloat[4], void **))fn;
        return;
    case GLU_TESS_COMBINE_DATA:
        t->combine_data = (void (GLAPIENTRY *)(GLdouble[3], void *[4], GLfloat[4], void **, void *))fn;
        return;
    default:
        call_error(t, GLU_INVALID_ENUM);
        return;
    }
}

GLAPI void GLAPIENTRY gluTessBeginPolygon(GLUtesselator *t, GLvoid *data)
{
    if (!t)
        return;
    require_state(t, T_DORMANT);
    t->state = T_IN_POLYGON;
    t->nverts = 0;
    t->contour_count = 0;
    t->polygon_data = data;
}

static bool push_contour_start(GLUtesselator *t)
{
    if (t->contour_count + 2 > t->contour_cap) {
        int cap = t->contour_cap ? t->contour_cap * 2 : 16;
        int *p = realloc(t->contour_start, (size_t)cap * sizeof(int));
        if (!p)
            return false;
        t->contour_start = p;
        t->contour_cap = cap;
    }
    t->contour_start[t->contour_count] = t->nverts;
    return true;
}

GLAPI void GLAPIENTRY gluTessBeginContour(GLUtesselator *t)
{
    if (!t)
        return;
    require_state(t, T_IN_POLYGON);
    t->state = T_IN_CONTOUR;
    if (!push_contour_start(t)) {
        call_error(t, GLU_OUT_OF_MEMORY);
        t->state = T_IN_POLYGON;
    }
}

GLAPI void GLAPIENTRY gluTessVertex(GLUtesselator *t, GLdouble *location, GLvoid *data)
{
    if (!t || !location)
        return;
    require_state(t, T_IN_CONTOUR);
    bool too_large = false;
    struct tess_vertex v;
    memset(&v, 0, sizeof(v));
    for (int i = 0; i < 3; i++) {
        double x = location[i];
        if (x < -GLU_TESS_MAX_COORD) {
            x = -GLU_TESS_MAX_COORD;
            too_large = true;
        }
        if (x > GLU_TESS_MAX_COORD) {
            x = GLU_TESS_MAX_COORD;
            too_large = true;
        }
        v.coords[i] = x;
    }
    if (too_large)
        call_error(t, GLU_TESS_COORD_TOO_LARGE);
    v.data = data;
    v.has_data = true;
    if (t->nverts == t->cap) {
        int cap = t->cap ? t->cap * 2 : 64;
        struct tess_vertex *p = realloc(t->verts, (size_t)cap * sizeof(*p));
        if (!p) {
            call_error(t, GLU_OUT_OF_MEMORY);
            return;
        }
        t->verts = p;
        t->cap = cap;
    }
    t->verts[t->nverts++] = v;
}

GLAPI void GLAPIENTRY gluTessEndContour(GLUtesselator *t)
{
    if (!t)
        return;
    require_state(t, T_IN_CONTOUR);
    t->state = T_IN_POLYGON;
    t->contour_count++;
    t->contour_start[t->contour_count] = t->nverts;
}

/* ---- projection (GLU's normal.c facts) ------------------------------------------------------- */

static int long_axis(const double v[3])
{
    int i = 0;
    if (fabs(v[1]) > fabs(v[0]))
        i = 1;
    if (fabs(v[2]) > fabs(v[i]))
        i = 2;
    return i;
}

static void compute_normal(const struct tess_vertex *v, int n, double norm[3])
{
    double maxv[3], minv[3];
    int maxi[3] = { 0, 0, 0 }, mini[3] = { 0, 0, 0 };
    for (int i = 0; i < 3; i++) {
        maxv[i] = -2 * GLU_TESS_MAX_COORD;
        minv[i] = 2 * GLU_TESS_MAX_COORD;
    }
    for (int k = 0; k < n; k++)
        for (int i = 0; i < 3; i++) {
            const double c = v[k].coords[i];
            if (c < minv[i]) { minv[i] = c; mini[i] = k; }
            if (c > maxv[i]) { maxv[i] = c; maxi[i] = k; }
        }
    int i = 0;
    if (maxv[1] - minv[1] > maxv[0] - minv[0])
        i = 1;
    if (maxv[2] - minv[2] > maxv[i] - minv[i])
        i = 2;
    if (minv[i] >= maxv[i]) {
        norm[0] = 0; norm[1] = 0; norm[2] = 1;
        return;
    }
    const double *p1 = v[mini[i]].coords, *p2 = v[maxi[i]].coords;
    const double d1[3] = { p1[0] - p2[0], p1[1] - p2[1], p1[2] - p2[2] };
    double max_len2 = 0;
    for (int k = 0; k < n; k++) {
        const double d2[3] = { v[k].coords[0] - p2[0], v[k].coords[1] - p2[1], v[k].coords[2] - p2[2] };
        const double c[3] = { d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                              d1[0] * d2[1] - d1[1] * d2[0] };
        const double l2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (l2 > max_len2) {
            max_len2 = l2;
            memcpy(norm, c, sizeof(c));
        }
    }
    if (max_len2 <= 0) {
        norm[0] = norm[1] = norm[2] = 0;
        norm[long_axis(d1)] = 1;
    }
}

static void project(GLUtesselator *t)
{
    double norm[3] = { t->normal[0], t->normal[1], t->normal[2] };
    const bool computed = norm[0] == 0 && norm[1] == 0 && norm[2] == 0;
    if (computed)
        compute_normal(t->verts, t->nverts, norm);
    const int i = long_axis(norm);
    const int si = (i + 1) % 3, ti = (i + 2) % 3;
    const double tsign = norm[i] > 0 ? 1.0 : -1.0;
    for (int k = 0; k < t->nverts; k++) {
        t->verts[k].s = t->verts[k].coords[si];
        t->verts[k].t = tsign * t->verts[k].coords[ti];
    }
    if (!computed)
        return;
    /* orientation: the contours' total signed area must not be negative */
    double area = 0;
    for (int c = 0; c < t->contour_count; c++) {
        const int a = t->contour_start[c], b = t->contour_start[c + 1];
        for (int k = a; k < b; k++) {
            const struct tess_vertex *p = &t->verts[k], *q = &t->verts[k + 1 < b ? k + 1 : a];
            area += (p->s - q->s) * (p->t + q->t);
        }
    }
    if (area < 0)
        for (int k = 0; k < t->nverts; k++)
            t->verts[k].t = -t->verts[k].t;
}

/* ---- region computation and output ----------------------------------------------------------- */

static bool inside_rule(int w, GLenum rule)
{
    switch (rule) {
    case GLU_TESS_WINDING_ODD: return (w & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return w != 0;
    case GLU_TESS_WINDING_POSITIVE: return w > 0;
    case GLU_TESS_WINDING_NEGATIVE: return w < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return w >= 2 || w <= -2;
    default: return false;
    }
}

static bool combine_cb(void *ctx, struct tess_vertex *out, void *const data[4], const float weights[4], bool needed)
{
    GLUtesselator *t = ctx;
    void *result = NULL;
    if (t->combine_data || t->combine) {
        GLdouble coords[3] = { out->coords[0], out->coords[1], out->coords[2] };
        void *d[4] = { data[0], data[1], data[2], data[3] };
        GLfloat w[4] = { weights[0], weights[1], weights[2], weights[3] };
        if (t->combine_data)
            t->combine_data(coords, d, w, &result, t->polygon_data);
        else
            t->combine(coords, d, w, &result);
    }
    if (result) {
        out->data = result;
        out->has_data = true;
        return true;
    }
    if (needed) {
        if (!t->fatal)
            call_error(t, GLU_TESS_NEED_COMBINE_CALLBACK);
        t->fatal = true;
        out->has_data = false;
        return true;
    }
    return false;
}

/* ---- GLU's quick path for a single contour --------------------------------------------------
 * GLU 9.0.2 first tries to draw a lone contour of at most 100 vertices (no edge flag callback) as one
 * fan from its first vertex: when every fan triangle has the same orientation about the normal, it
 * outputs GL_TRIANGLE_FAN (GL_TRIANGLES for 3 vertices; GL_LINE_LOOP in boundary-only mode) in the
 * given order, or reversed when they are clockwise, without merging or intersecting anything; it
 * outputs nothing for POSITIVE with a clockwise fan, NEGATIVE with a counter-clockwise one, and
 * ABS_GEQ_TWO.  We reproduce that decision and call sequence exactly. */
#define TESS_MAX_CACHE 100

/* The fan normal: sum of (v_{k-1} - v0) x (v_k - v0), each triangle's contribution reversed when it
 * faces away from the sum so far ('check' false); or the fan's consistent sign ('check' true). */
static int fan_normal(const struct tess_vertex *v, int n, double norm[3], bool check)
{
    int sign = 0;
    if (!check)
        norm[0] = norm[1] = norm[2] = 0.0;
    double xc = v[1].coords[0] - v[0].coords[0];
    double yc = v[1].coords[1] - v[0].coords[1];
    double zc = v[1].coords[2] - v[0].coords[2];
    for (int k = 2; k < n; k++) {
        const double xp = xc, yp = yc, zp = zc;
        xc = v[k].coords[0] - v[0].coords[0];
        yc = v[k].coords[1] - v[0].coords[1];
        zc = v[k].coords[2] - v[0].coords[2];
        const double c[3] = { yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc };
        const double dot = c[0] * norm[0] + c[1] * norm[1] + c[2] * norm[2];
        if (!check) {
            const double f = dot >= 0 ? 1.0 : -1.0;
            for (int i = 0; i < 3; i++)
                norm[i] = f > 0 ? norm[i] + c[i] : norm[i] - c[i];
        } else if (dot != 0) {
            if (dot > 0) {
                if (sign < 0)
                    return 2;
                sign = 1;
            } else {
                if (sign > 0)
                    return 2;
                sign = -1;
            }
        }
    }
    return sign;
}

/* Returns true when the quick path handled the polygon. */
static bool quick_path(GLUtesselator *t)
{
    if (t->flag_edges || t->nverts > TESS_MAX_CACHE)
        return false;
    int nonempty = 0;
    for (int c = 0; c < t->contour_count; c++)
        nonempty += t->contour_start[c + 1] > t->contour_start[c];
    if (nonempty > 1)
        return false;
    const int n = t->nverts;
    const struct tess_vertex *v = t->verts;
    if (n < 3)
        return true; /* degenerate: no output */
    double norm[3] = { t->normal[0], t->normal[1], t->normal[2] };
    if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0)
        fan_normal(v, n, norm, false);
    const int sign = fan_normal(v, n, norm, true);
    if (sign == 2)
        return false;
    if (sign == 0)
        return true;
    switch (t->winding_rule) {
    case GLU_TESS_WINDING_POSITIVE:
        if (sign < 0)
            return true;
        break;
    case GLU_TESS_WINDING_NEGATIVE:
        if (sign > 0)
            return true;
        break;
    case GLU_TESS_WINDING_ABS_GEQ_TWO:
        return true;
    default:
        break;
    }
    call_begin(t, t->boundary_only ? GL_LINE_LOOP : n > 3 ? GL_TRIANGLE_FAN : GL_TRIANGLES);
    call_vertex(t, v[0].data);
    if (sign > 0)
        for (int k = 1; k < n; k++)
            call_vertex(t, v[k].data);
    else
        for (int k = n - 1; k > 0; k--)
            call_vertex(t, v[k].data);
    call_end(t);
    return true;
}

GLAPI void GLAPIENTRY gluTessEndPolygon(GLUtesselator *t)
{
    if (!t)
        return;
    require_state(t, T_IN_POLYGON);
    t->state = T_DORMANT;
    t->fatal = false;
    if (quick_path(t)) {
        make_dormant(t);
        t->polygon_data = NULL;
        return;
    }
    project(t);

    const bool render = t->begin || t->begin_data || t->vertex || t->vertex_data || t->end || t->end_data ||
                        t->edge_flag || t->edge_flag_data;
    struct tess_result r;
    if (!tess_compute_region(&t->verts, &t->nverts, &t->cap, t->contour_start, t->contour_count, inside_rule,
                             t->winding_rule, !t->boundary_only, combine_cb, t, &r)) {
        call_error(t, GLU_OUT_OF_MEMORY);
        make_dormant(t);
        t->polygon_data = NULL;
        return;
    }
    if (!t->fatal && render) {
        const struct tess_vertex *v = t->verts;
        if (t->boundary_only) {
            for (int l = 0; l < r.loop_count; l++) {
                call_begin(t, GL_LINE_LOOP);
                for (int k = r.loop_start[l]; k < r.loop_start[l + 1]; k++)
                    call_vertex(t, v[r.loop_vertices[k]].data);
                call_end(t);
            }
        } else if (r.triangle_count > 0) {
            call_begin(t, GL_TRIANGLES);
            int edge_state = -1;
            for (int i = 0; i < r.triangle_count; i++)
                for (int k = 0; k < 3; k++) {
                    if (t->flag_edges) {
                        const int flag = r.edge_boundary[3 * i + k];
                        if (flag != edge_state) {
                            edge_state = flag;
                            call_edge_flag(t, (GLboolean)flag);
                        }
                    }
                    call_vertex(t, v[r.triangles[3 * i + k]].data);
                }
            call_end(t);
        }
    }
    tess_result_free(&r);
    make_dormant(t);
    t->polygon_data = NULL;
}

/* ---- GLU 1.0 interface ----------------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluBeginPolygon(GLUtesselator *t)
{
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
}

GLAPI void GLAPIENTRY gluNextContour(GLUtesselator *t, GLenum type)
{
    (void)type; /* GLU 9.0.2 ignores the contour type */
    gluTessEndContour(t);
    gluTessBeginContour(t);
}

GLAPI void GLAPIENTRY gluEndPolygon(GLUtesselator *t)
{
    gluTessEndContour(t);
    gluTessEndPolygon(t);
}
