/*
 * glu_nurbs.c — NURBS curves and surfaces: a straightforward uniform tessellation, NOT Mesa's.
 *
 * Every GLU 1.3 NURBS entry point exists.  Properties, their defaults and the error codes of the
 * cases listed in docs/glu.md follow GLU 9.0.2 (errors go to the GLU_NURBS_ERROR callback).
 * Rendering differs from GLU 9.0.2 (which uses its own adaptive subdivision and GL evaluators):
 *   - curves are evaluated (de Boor, rational when GL_MAP1_VERTEX_4) at uniformly spaced parameters:
 *     GLU_U_STEP per parameter unit with GLU_DOMAIN_DISTANCE, otherwise 8 segments per non-empty knot
 *     span (1 for linear splines); output one GL_LINE_STRIP;
 *   - surfaces on the same kind of grid in u and v: GL_QUAD_STRIPs (GLU_FILL), grid lines
 *     (GLU_OUTLINE_POLYGON) or the four boundary curves (GLU_OUTLINE_PATCH); normals come from the
 *     GL_MAP2_NORMAL map if given, else from the parametric derivatives;
 *   - trimming: the trim loops (gluPwlCurve / trim gluNurbsCurve, counter-clockwise keeps the inside)
 *     cut the grid; cells crossed by a trim curve are intersected with the trimmed region through
 *     gluTess* and drawn as GL_TRIANGLES;
 *   - GLU_NURBS_TESSELLATOR mode sends the same primitives to the NURBS callbacks instead of GL;
 *   - culling, sampling/parametric tolerances and the sampling matrices are stored but not used.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define NURBS_MAX_ORDER 24 /* GLU 9.0.2's MAXORDER */
#define NURBS_MAX_SEGMENTS 1000
#define NURBS_ERR(n) (GLU_NURBS_ERROR1 + (n) - 1)

/* one B-spline map (curve, or surface when t_* are used) */
struct nurbs_map {
    bool present;
    GLenum type;
    int dim;             /* floats per control point */
    int s_knot_count, s_order, t_knot_count, t_order;
    float *s_knots, *t_knots;
    float *ctrl;         /* packed: [s][t][dim] (curves: t count 1) */
    int s_ncp, t_ncp;
};

struct trim_loop {
    float *uv;  /* 2 floats per point */
    int n, cap;
};

enum { MAP_POS, MAP_NORMAL, MAP_COLOR, MAP_TEX, MAP_COUNT };

struct GLUnurbs {
    /* properties */
    float auto_load, culling, param_tol, sampling_tol, display, method, u_step, v_step, mode;
    GLfloat model[16], proj[16];
    GLint view[4];
    /* callbacks */
    void (GLAPIENTRY *error)(GLenum);
    void (GLAPIENTRY *begin)(GLenum);
    void (GLAPIENTRY *vertex)(GLfloat *);
    void (GLAPIENTRY *normal)(GLfloat *);
    void (GLAPIENTRY *color)(GLfloat *);
    void (GLAPIENTRY *texcoord)(GLfloat *);
    void (GLAPIENTRY *end)(void);
    void (GLAPIENTRY *begin_data)(GLenum, void *);
    void (GLAPIENTRY *vertex_data)(GLfloat *, void *);
    void (GLAPIENTRY *normal_data)(GLfloat *, void *);
    void (GLAPIENTRY *color_data)(GLfloat *, void *);
    void (GLAPIENTRY *texcoord_data)(GLfloat *, void *);
    void (GLAPIENTRY *end_data)(void *);
    void *user_data;
    /* state */
    int in_curve;        /* 0, 1 (explicit) or 2 (implicit, around one gluNurbsCurve) */
    int in_surface;
    bool in_trim;
    bool curve_error;    /* an error already reported for the current curve */
    struct nurbs_map maps[MAP_COUNT];
    struct trim_loop *loops;
    int loop_count, loop_cap;
    bool trim_has_curve;
};

static void nurbs_error(GLUnurbs *n, GLenum e)
{
    if (n->error)
        n->error(e);
}

GLAPI GLUnurbs *GLAPIENTRY gluNewNurbsRenderer(void)
{
    GLUnurbs *n = calloc(1, sizeof(*n));
    if (!n)
        return NULL;
    n->auto_load = 1.0f;
    n->culling = 0.0f;
    n->param_tol = 0.5f;
    n->sampling_tol = 50.0f;
    n->display = GLU_FILL;
    n->method = GLU_PATH_LENGTH;
    n->u_step = 100.0f;
    n->v_step = 100.0f;
    n->mode = GLU_NURBS_RENDERER;
    return n;
}

static void clear_maps(GLUnurbs *n)
{
    for (int i = 0; i < MAP_COUNT; i++) {
        free(n->maps[i].s_knots);
        free(n->maps[i].t_knots);
        free(n->maps[i].ctrl);
        memset(&n->maps[i], 0, sizeof(n->maps[i]));
    }
}

static void clear_loops(GLUnurbs *n)
{
    for (int i = 0; i < n->loop_count; i++)
        free(n->loops[i].uv);
    n->loop_count = 0;
}

GLAPI void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs *n)
{
    if (!n)
        return;
    clear_maps(n);
    clear_loops(n);
    free(n->loops);
    free(n);
}

/* ---- properties and callbacks ---------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluNurbsProperty(GLUnurbs *n, GLenum property, GLfloat value)
{
    if (!n)
        return;
    switch (property) {
    case GLU_AUTO_LOAD_MATRIX: n->auto_load = value != 0 ? 1.0f : 0.0f; return;
    case GLU_CULLING: n->culling = value != 0 ? 1.0f : 0.0f; return;
    case GLU_PARAMETRIC_TOLERANCE: n->param_tol = value; return;
    case GLU_SAMPLING_TOLERANCE: n->sampling_tol = value; return;
    case GLU_U_STEP: n->u_step = value; return;
    case GLU_V_STEP: n->v_step = value; return;
    case GLU_DISPLAY_MODE:
        if (value != GLU_FILL && value != GLU_OUTLINE_POLYGON && value != GLU_OUTLINE_PATCH) {
            nurbs_error(n, GLU_INVALID_VALUE);
            return;
        }
        n->display = value;
        return;
    case GLU_SAMPLING_METHOD:
        if (value != GLU_PATH_LENGTH && value != GLU_PARAMETRIC_ERROR && value != GLU_DOMAIN_DISTANCE &&
            value != GLU_OBJECT_PATH_LENGTH && value != GLU_OBJECT_PARAMETRIC_ERROR) {
            nurbs_error(n, GLU_INVALID_VALUE);
            return;
        }
        n->method = value;
        return;
    case GLU_NURBS_MODE:
        if (value != GLU_NURBS_RENDERER && value != GLU_NURBS_TESSELLATOR) {
            nurbs_error(n, GLU_INVALID_ENUM);
            return;
        }
        n->mode = value;
        return;
    default:
        nurbs_error(n, GLU_INVALID_ENUM);
        return;
    }
}

GLAPI void GLAPIENTRY gluGetNurbsProperty(GLUnurbs *n, GLenum property, GLfloat *data)
{
    if (!n || !data)
        return;
    switch (property) {
    case GLU_AUTO_LOAD_MATRIX: *data = n->auto_load; return;
    case GLU_CULLING: *data = n->culling; return;
    case GLU_PARAMETRIC_TOLERANCE: *data = n->param_tol; return;
    case GLU_SAMPLING_TOLERANCE: *data = n->sampling_tol; return;
    case GLU_DISPLAY_MODE: *data = n->display; return;
    case GLU_SAMPLING_METHOD: *data = n->method; return;
    case GLU_U_STEP: *data = n->u_step; return;
    case GLU_V_STEP: *data = n->v_step; return;
    case GLU_NURBS_MODE: *data = n->mode; return;
    default: nurbs_error(n, GLU_INVALID_ENUM); return;
    }
}

GLAPI void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs *n, const GLfloat *model, const GLfloat *perspective,
                                              const GLint *view)
{
    if (!n || !model || !perspective || !view)
        return;
    memcpy(n->model, model, sizeof(n->model));
    memcpy(n->proj, perspective, sizeof(n->proj));
    memcpy(n->view, view, sizeof(n->view));
}

GLAPI void GLAPIENTRY gluNurbsCallback(GLUnurbs *n, GLenum which, _GLUfuncptr fn)
{
    if (!n)
        return;
    switch (which) {
    case GLU_NURBS_ERROR: n->error = (void (GLAPIENTRY *)(GLenum))fn; return;
    case GLU_NURBS_BEGIN: n->begin = (void (GLAPIENTRY *)(GLenum))fn; return;
    case GLU_NURBS_VERTEX: n->vertex = (void (GLAPIENTRY *)(GLfloat *))fn; return;
    case GLU_NURBS_NORMAL: n->normal = (void (GLAPIENTRY *)(GLfloat *))fn; return;
    case GLU_NURBS_COLOR: n->color = (void (GLAPIENTRY *)(GLfloat *))fn; return;
    case GLU_NURBS_TEXTURE_COORD: n->texcoord = (void (GLAPIENTRY *)(GLfloat *))fn; return;
    case GLU_NURBS_END: n->end = (void (GLAPIENTRY *)(void))fn; return;
    case GLU_NURBS_BEGIN_DATA: n->begin_data = (void (GLAPIENTRY *)(GLenum, void *))fn; return;
    case GLU_NURBS_VERTEX_DATA: n->vertex_data = (void (GLAPIENTRY *)(GLfloat *, void *))fn; return;
    case GLU_NURBS_NORMAL_DATA: n->normal_data = (void (GLAPIENTRY *)(GLfloat *, void *))fn; return;
    case GLU_NURBS_COLOR_DATA: n->color_data = (void (GLAPIENTRY *)(GLfloat *, void *))fn; return;
    case GLU_NURBS_TEXTURE_COORD_DATA: n->texcoord_data = (void (GLAPIENTRY *)(GLfloat *, void *))fn; return;
    case GLU_NURBS_END_DATA: n->end_data = (void (GLAPIENTRY *)(void *))fn; return;
    default: nurbs_error(n, GLU_INVALID_ENUM); return;
    }
}

GLAPI void GLAPIENTRY gluNurbsCallbackData(GLUnurbs *n, GLvoid *userData)
{
    if (n)
        n->user_data = userData;
}

GLAPI void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs *n, GLvoid *userData)
{
    gluNurbsCallbackData(n, userData);
}

/* ---- output: GL calls (renderer mode) or callbacks (tessellator mode) ------------------------- */

struct sample {
    float pos[4];      /* homogeneous */
    int pos_dim;       /* 3 or 4 */
    float normal[3];
    bool has_normal;
    float color[4];
    bool has_color;
    float tex[4];
    int tex_dim;       /* 0 = none */
};

static bool tess_mode(const GLUnurbs *n) { return n->mode == GLU_NURBS_TESSELLATOR; }

static void out_begin(GLUnurbs *n, GLenum mode)
{
    if (!tess_mode(n))
        glBegin(mode);
    else if (n->begin_data)
        n->begin_data(mode, n->user_data);
    else if (n->begin)
        n->begin(mode);
}

static void out_end(GLUnurbs *n)
{
    if (!tess_mode(n))
        glEnd();
    else if (n->end_data)
        n->end_data(n->user_data);
    else if (n->end)
        n->end();
}

static void out_vertex(GLUnurbs *n, struct sample *s)
{
    if (!tess_mode(n)) {
        if (s->has_color)
            glColor4f(s->color[0], s->color[1], s->color[2], s->color[3]);
        if (s->has_normal)
            glNormal3f(s->normal[0], s->normal[1], s->normal[2]);
        if (s->tex_dim == 2)
            glTexCoord2f(s->tex[0], s->tex[1]);
        else if (s->tex_dim)
            glTexCoord4f(s->tex[0], s->tex_dim > 1 ? s->tex[1] : 0.0f, s->tex_dim > 2 ? s->tex[2] : 0.0f,
                         s->tex_dim > 3 ? s->tex[3] : 1.0f);
        if (s->pos_dim == 4)
            glVertex4f(s->pos[0], s->pos[1], s->pos[2], s->pos[3]);
        else
            glVertex3f(s->pos[0], s->pos[1], s->pos[2]);
        return;
    }
    if (s->has_color) {
        if (n->color_data) n->color_data(s->color, n->user_data);
        else if (n->color) n->color(s->color);
    }
    if (s->has_normal) {
        if (n->normal_data) n->normal_data(s->normal, n->user_data);
        else if (n->normal) n->normal(s->normal);
    }
    if (s->tex_dim) {
        if (n->texcoord_data) n->texcoord_data(s->tex, n->user_data);
        else if (n->texcoord) n->texcoord(s->tex);
    }
    float xyz[3] = { s->pos[0], s->pos[1], s->pos[2] };
    if (s->pos_dim == 4 && s->pos[3] != 0)
        for (int i = 0; i < 3; i++)
            xyz[i] /= s->pos[3];
    if (n->vertex_data) n->vertex_data(xyz, n->user_data);
    else if (n->vertex) n->vertex(xyz);
}

/* ---- validation and storage of maps ---------------------------------------------------------- */

static int map_dim(GLenum type, int *slot)
{
    switch (type) {
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: *slot = MAP_POS; return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: *slot = MAP_POS; return 4;
    case GL_MAP1_NORMAL: case GL_MAP2_NORMAL: *slot = MAP_NORMAL; return 3;
    case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4: *slot = MAP_COLOR; return 4;
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: *slot = MAP_COLOR; return 1;
    case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: *slot = MAP_TEX; return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: *slot = MAP_TEX; return 2;
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: *slot = MAP_TEX; return 3;
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: *slot = MAP_TEX; return 4;
    case GLU_MAP1_TRIM_2: *slot = -1; return 2;
    case GLU_MAP1_TRIM_3: *slot = -1; return 3;
    default: return 0;
    }
}

static bool is_map2(GLenum type) { return type >= GL_MAP2_COLOR_4 && type <= GL_MAP2_VERTEX_4; }

/* GLU's knot vector checks: 0 or the NURBS error number. */
static int check_knots(int count, const float *k, int order)
{
    if (order < 1 || order > NURBS_MAX_ORDER)
        return 1;
    if (count < 2 * order)
        return 2;
    if (k[count - order] == k[order - 1])
        return 3;
    for (int i = 1; i < count; i++)
        if (k[i] < k[i - 1])
            return 4;
    for (int i = 0; i < count;) {
        int j = i + 1;
        while (j < count && k[j] == k[i])
            j++;
        if (j - i > order)
            return 5;
        i = j;
    }
    return 0;
}

/* ---- evaluation ------------------------------------------------------------------------------ */

/* de Boor: evaluates the curve of 'ncp' control points 'cp' (stride 'stride' floats, 'dim' used). */
static void deboor(const float *knots, int order, int ncp, const float *cp, int stride, int dim, double u,
                   double *out)
{
    const int p = order - 1;
    int span = p;
    while (span < ncp - 1 && u >= knots[span + 1])
        span++;
    double d[NURBS_MAX_ORDER][4];
    for (int j = 0; j <= p; j++)
        for (int c = 0; c < dim; c++)
            d[j][c] = cp[(size_t)(span - p + j) * stride + c];
    for (int r = 1; r <= p; r++)
        for (int j = p; j >= r; j--) {
            const int i = span - p + j;
            const double den = knots[i + order - r] - knots[i];
            const double a = den != 0 ? (u - knots[i]) / den : 0;
            for (int c = 0; c < dim; c++)
                d[j][c] = (1 - a) * d[j - 1][c] + a * d[j][c];
        }
    for (int c = 0; c < dim; c++)
        out[c] = d[p][c];
}

static void eval_map(const struct nurbs_map *m, double u, double v, double *out)
{
    if (m->t_order == 0) {
        deboor(m->s_knots, m->s_order, m->s_ncp, m->ctrl, m->dim, m->dim, u, out);
        return;
    }
    /* along t for every s row, then along s */
    double *row = malloc((size_t)m->s_ncp * 4 * sizeof(double));
    float *rowf = malloc((size_t)m->s_ncp * 4 * sizeof(float));
    if (!row || !rowf) {
        free(row); free(rowf);
        memset(out, 0, (size_t)m->dim * sizeof(double));
        return;
    }
    for (int i = 0; i < m->s_ncp; i++) {
        deboor(m->t_knots, m->t_order, m->t_ncp, m->ctrl + (size_t)i * m->t_ncp * m->dim, m->dim, m->dim, v,
               row + i * 4);
        for (int c = 0; c < m->dim; c++)
            rowf[i * 4 + c] = (float)row[i * 4 + c];
    }
    deboor(m->s_knots, m->s_order, m->s_ncp, rowf, 4, m->dim, u, out);
    free(row);
    free(rowf);
}

static void position(const struct nurbs_map *m, double u, double v, double xyz[3])
{
    double p[4] = { 0, 0, 0, 1 };
    eval_map(m, u, v, p);
    const double w = m->dim == 4 && p[3] != 0 ? p[3] : 1;
    for (int i = 0; i < 3; i++)
        xyz[i] = p[i] / w;
}

static void make_sample(const GLUnurbs *n, double u, double v, bool surface, const double range[4],
                        struct sample *s)
{
    double p[4] = { 0, 0, 0, 1 };
    const struct nurbs_map *m = &n->maps[MAP_POS];
    eval_map(m, u, v, p);
    s->pos_dim = m->dim;
    for (int i = 0; i < 4; i++)
        s->pos[i] = (float)p[i];
    s->has_normal = false;
    if (n->maps[MAP_NORMAL].present) {
        double q[4];
        eval_map(&n->maps[MAP_NORMAL], u, v, q);
        for (int i = 0; i < 3; i++)
            s->normal[i] = (float)q[i];
        s->has_normal = true;
    } else if (surface) {
        /* normal from the parametric derivatives (one-sided differences at the borders) */
        const double hu = 1e-4 * (range[1] - range[0]), hv = 1e-4 * (range[3] - range[2]);
        const double u0 = fmax(range[0], u - hu), u1 = fmin(range[1], u + hu);
        const double v0 = fmax(range[2], v - hv), v1 = fmin(range[3], v + hv);
        double a[3], b[3], c[3], d[3];
        position(m, u1, v, a);
        position(m, u0, v, b);
        position(m, u, v1, c);
        position(m, u, v0, d);
        const double du[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
        const double dv[3] = { c[0] - d[0], c[1] - d[1], c[2] - d[2] };
        const double nn[3] = { du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                               du[0] * dv[1] - du[1] * dv[0] };
        const double len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        if (len > 0) {
            for (int i = 0; i < 3; i++)
                s->normal[i] = (float)(nn[i] / len);
            s->has_normal = true;
        }
    }
    s->has_color = false;
    if (n->maps[MAP_COLOR].present && n->maps[MAP_COLOR].dim == 4) {
        double q[4];
        eval_map(&n->maps[MAP_COLOR], u, v, q);
        for (int i = 0; i < 4; i++)
            s->color[i] = (float)q[i];
        s->has_color = true;
    }
    s->tex_dim = 0;
    if (n->maps[MAP_TEX].present) {
        double q[4];
        eval_map(&n->maps[MAP_TEX], u, v, q);
        s->tex_dim = n->maps[MAP_TEX].dim;
        for (int i = 0; i < s->tex_dim; i++)
            s->tex[i] = (float)q[i];
    }
}

/* Number of segments over a knot vector's valid range. */
static int segments(const GLUnurbs *n, const float *k, int count, int order, float step)
{
    const double lo = k[order - 1], hi = k[count - order];
    double segs;
    if (n->method == GLU_DOMAIN_DISTANCE) {
        segs = ceil(step * (hi - lo));
    } else {
        int spans = 0;
        for (int i = order - 1; i < count - order; i++)
            spans += k[i + 1] > k[i];
        segs = spans * (order <= 2 ? 1 : 8);
    }
    if (!(segs >= 1))
        segs = 1;
    if (segs > NURBS_MAX_SEGMENTS)
        segs = NURBS_MAX_SEGMENTS;
    return (int)segs;
}

/* ---- curves ---------------------------------------------------------------------------------- */

static void render_curve(GLUnurbs *n)
{
    const struct nurbs_map *m = &n->maps[MAP_POS];
    if (!m->present)
        return;
    const int segs = segments(n, m->s_knots, m->s_knot_count, m->s_order, n->u_step);
    const double lo = m->s_knots[m->s_order - 1], hi = m->s_knots[m->s_knot_count - m->s_order];
    const double range[4] = { lo, hi, 0, 0 };
    out_begin(n, GL_LINE_STRIP);
    for (int i = 0; i <= segs; i++) {
        struct sample s;
        make_sample(n, lo + (hi - lo) * i / segs, 0, false, range, &s);
        out_vertex(n, &s);
    }
    out_end(n);
}

GLAPI void GLAPIENTRY gluBeginCurve(GLUnurbs *n)
{
    if (!n)
        return;
    if (n->in_curve) {
        /* GLU 9.0.2 reports it, ends the open curve and starts a new one */
        nurbs_error(n, NURBS_ERR(6));
        gluEndCurve(n);
    }
    clear_maps(n);
    n->in_curve = 1;
    n->curve_error = false;
}

GLAPI void GLAPIENTRY gluEndCurve(GLUnurbs *n)
{
    if (!n)
        return;
    if (!n->in_curve) {
        nurbs_error(n, NURBS_ERR(7));
        return;
    }
    n->in_curve = 0;
    bool any = false;
    for (int i = 0; i < MAP_COUNT; i++)
        any |= n->maps[i].present;
    if (!any && !n->curve_error)
        nurbs_error(n, NURBS_ERR(9));
    render_curve(n);
    clear_maps(n);
}

static void add_trim_point(GLUnurbs *n, float u, float v)
{
    if (n->loop_count == 0)
        return;
    struct trim_loop *l = &n->loops[n->loop_count - 1];
    if (l->n == l->cap) {
        int cap = l->cap ? l->cap * 2 : 64;
        float *p = realloc(l->uv, (size_t)cap * 2 * sizeof(float));
        if (!p)
            return;
        l->uv = p;
        l->cap = cap;
    }
    l->uv[2 * l->n] = u;
    l->uv[2 * l->n + 1] = v;
    l->n++;
}

/* Stores a validated map; returns false (after reporting) when invalid. */
static bool store_map(GLUnurbs *n, int slot, GLenum type, int dim, int sk, const float *sknots, int so, int tk,
                      const float *tknots, int to, int sstride, int tstride, const float *ctrl)
{
    struct nurbs_map *m = &n->maps[slot];
    free(m->s_knots);
    free(m->t_knots);
    free(m->ctrl);
    memset(m, 0, sizeof(*m));
    m->type = type;
    m->dim = dim;
    m->s_knot_count = sk;
    m->s_order = so;
    m->s_ncp = sk - so;
    m->t_knot_count = tk;
    m->t_order = to;
    m->t_ncp = to ? tk - to : 1;
    m->s_knots = malloc((size_t)sk * sizeof(float));
    m->t_knots = to ? malloc((size_t)tk * sizeof(float)) : NULL;
    m->ctrl = malloc((size_t)m->s_ncp * m->t_ncp * dim * sizeof(float));
    if (!m->s_knots || (to && !m->t_knots) || !m->ctrl) {
        nurbs_error(n, GLU_OUT_OF_MEMORY);
        return false;
    }
    memcpy(m->s_knots, sknots, (size_t)sk * sizeof(float));
    if (to)
        memcpy(m->t_knots, tknots, (size_t)tk * sizeof(float));
    for (int i = 0; i < m->s_ncp; i++)
        for (int j = 0; j < m->t_ncp; j++)
            for (int c = 0; c < dim; c++)
                m->ctrl[((size_t)i * m->t_ncp + j) * dim + c] = ctrl[(size_t)i * sstride + (size_t)j * tstride + c];
    m->present = true;
    return true;
}

GLAPI void GLAPIENTRY gluNurbsCurve(GLUnurbs *n, GLint knotCount, GLfloat *knots, GLint stride, GLfloat *control,
                                    GLint order, GLenum type)
{
    if (!n)
        return;
    int slot;
    const int dim = map_dim(type, &slot);
    if (dim == 0 || is_map2(type)) {
        nurbs_error(n, NURBS_ERR(35));
        n->curve_error = true;
        return;
    }
    if (stride < 0) {
        nurbs_error(n, NURBS_ERR(34));
        n->curve_error = true;
        return;
    }
    if (!knots || !control) {
        nurbs_error(n, NURBS_ERR(36));
        n->curve_error = true;
        return;
    }
    if (slot < 0) {
        /* a trimming curve */
        if (!n->in_trim)
            return; /* GLU 9.0.2 ignores a trim curve outside gluBeginTrim */
        const int err = check_knots(knotCount, knots, order);
        if (err) {
            nurbs_error(n, NURBS_ERR(err));
            return;
        }
        struct nurbs_map m = { true, type, dim, knotCount, order, 0, 0, knots, NULL, control, knotCount - order, 1 };
        const int segs = 32 * (knotCount - 2 * order + 1);
        const double lo = knots[order - 1], hi = knots[knotCount - order];
        for (int i = 0; i <= segs; i++) {
            double p[4] = { 0, 0, 1, 1 };
            deboor(knots, order, m.s_ncp, control, stride, dim, lo + (hi - lo) * i / segs, p);
            const double w = dim == 3 && p[2] != 0 ? p[2] : 1;
            add_trim_point(n, (float)(p[0] / w), (float)(p[1] / w));
        }
        n->trim_has_curve = true;
        return;
    }
    if (n->in_trim) {
        n->trim_has_curve = true; /* GLU 9.0.2 ignores a non-trim curve inside a trim, without error */
        return;
    }
    const int err = check_knots(knotCount, knots, order);
    if (err) {
        nurbs_error(n, NURBS_ERR(err));
        return;
    }
    const bool implicit = !n->in_curve;
    if (implicit)
        gluBeginCurve(n);
    store_map(n, slot, type, dim, knotCount, knots, order, 0, NULL, 0, stride, 0, control);
    if (implicit)
        gluEndCurve(n);
}

/* ---- surfaces -------------------------------------------------------------------------------- */

GLAPI void GLAPIENTRY gluBeginSurface(GLUnurbs *n)
{
    if (!n)
        return;
    if (n->in_surface) {
        nurbs_error(n, NURBS_ERR(27));
        return;
    }
    clear_maps(n);
    clear_loops(n);
    n->in_surface = 1;
}

GLAPI void GLAPIENTRY gluNurbsSurface(GLUnurbs *n, GLint sKnotCount, GLfloat *sKnots, GLint tKnotCount,
                                      GLfloat *tKnots, GLint sStride, GLint tStride, GLfloat *control,
                                      GLint sOrder, GLint tOrder, GLenum type)
{
    if (!n)
        return;
    int slot;
    const int dim = map_dim(type, &slot);
    if (dim == 0 || !is_map2(type)) {
        nurbs_error(n, NURBS_ERR(35));
        return;
    }
    if (sStride < 0 || tStride < 0) {
        nurbs_error(n, NURBS_ERR(34));
        return;
    }
    if (!sKnots || !tKnots || !control) {
        nurbs_error(n, NURBS_ERR(36));
        return;
    }
    int err = check_knots(sKnotCount, sKnots, sOrder);
    if (!err)
        err = check_knots(tKnotCount, tKnots, tOrder);
    if (err) {
        nurbs_error(n, NURBS_ERR(err));
        return;
    }
    const bool implicit = !n->in_surface;
    if (implicit)
        gluBeginSurface(n);
    store_map(n, slot, type, dim, sKnotCount, sKnots, sOrder, tKnotCount, tKnots, tOrder, sStride, tStride,
              control);
    if (implicit)
        gluEndSurface(n);
}

GLAPI void GLAPIENTRY gluBeginTrim(GLUnurbs *n)
{
    if (!n)
        return;
    if (n->in_trim) {
        nurbs_error(n, NURBS_ERR(16));
        return;
    }
    if (!n->in_surface)
        nurbs_error(n, NURBS_ERR(15)); /* GLU 9.0.2 reports it and still starts the trim */
    if (n->loop_count == n->loop_cap) {
        int cap = n->loop_cap ? n->loop_cap * 2 : 8;
        struct trim_loop *p = realloc(n->loops, (size_t)cap * sizeof(*p));
        if (!p) {
            nurbs_error(n, GLU_OUT_OF_MEMORY);
            return;
        }
        n->loops = p;
        n->loop_cap = cap;
    }
    memset(&n->loops[n->loop_count++], 0, sizeof(struct trim_loop));
    n->in_trim = true;
    n->trim_has_curve = false;
}

GLAPI void GLAPIENTRY gluPwlCurve(GLUnurbs *n, GLint count, GLfloat *data, GLint stride, GLenum type)
{
    if (!n)
        return;
    if (!n->in_trim) {
        nurbs_error(n, NURBS_ERR(19));
        return;
    }
    if (count < 0) {
        nurbs_error(n, NURBS_ERR(33));
        return;
    }
    if (stride < 0) {
        nurbs_error(n, NURBS_ERR(34));
        return;
    }
    if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) {
        nurbs_error(n, NURBS_ERR(22));
        return;
    }
    if (!data) {
        nurbs_error(n, NURBS_ERR(36));
        return;
    }
    for (int i = 0; i < count; i++) {
        const float *p = data + (size_t)i * stride;
        const float w = type == GLU_MAP1_TRIM_3 && p[2] != 0 ? p[2] : 1.0f;
        add_trim_point(n, p[0] / w, p[1] / w);
    }
    n->trim_has_curve = true;
}

GLAPI void GLAPIENTRY gluEndTrim(GLUnurbs *n)
{
    if (!n)
        return;
    if (!n->in_trim) {
        nurbs_error(n, NURBS_ERR(17));
        return;
    }
    n->in_trim = false;
    if (!n->trim_has_curve) {
        nurbs_error(n, NURBS_ERR(18));
        n->loop_count--;
        free(n->loops[n->loop_count].uv);
    }
}

/* winding number of the trim loops around (u, v) */
static int trim_winding(const GLUnurbs *n, double u, double v)
{
    int w = 0;
    for (int l = 0; l < n->loop_count; l++) {
        const struct trim_loop *L = &n->loops[l];
        for (int i = 0; i < L->n; i++) {
            const float *a = L->uv + 2 * i, *b = L->uv + 2 * ((i + 1) % L->n);
            if ((a[1] > v) != (b[1] > v)) {
                const double x = a[0] + (v - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                if (x > u)
                    w += b[1] > a[1] ? 1 : -1;
            }
        }
    }
    return w;
}

static bool trim_crosses_cell(const GLUnurbs *n, double u0, double u1, double v0, double v1)
{
    for (int l = 0; l < n->loop_count; l++) {
        const struct trim_loop *L = &n->loops[l];
        for (int i = 0; i < L->n; i++) {
            const float *a = L->uv + 2 * i, *b = L->uv + 2 * ((i + 1) % L->n);
            if (fmax(a[0], b[0]) >= u0 && fmin(a[0], b[0]) <= u1 && fmax(a[1], b[1]) >= v0 && fmin(a[1], b[1]) <= v1)
                return true;
        }
    }
    return false;
}

/* cell ∩ trimmed region through the tessellator: triangles in (u, v) */
struct cell_tess {
    GLUnurbs *n;
    double range[4];
    double (*pool)[3];
    int pool_n, pool_cap;
    double *tri[3];
    int tri_k;
    GLenum mode;
    double *strip[2];
    int count;
    bool outline;
};

static double *cell_vertex(struct cell_tess *c, double u, double v)
{
    if (c->pool_n == c->pool_cap)
        return NULL;
    double *p = c->pool[c->pool_n++];
    p[0] = u;
    p[1] = v;
    p[2] = 0;
    return p;
}

static void emit_uv_triangle(struct cell_tess *c, double *const t[3])
{
    GLUnurbs *n = c->n;
    if (c->outline)
        out_begin(n, GL_LINE_LOOP);
    for (int k = 0; k < 3; k++) {
        struct sample s;
        make_sample(n, t[k][0], t[k][1], true, c->range, &s);
        out_vertex(n, &s);
    }
    if (c->outline)
        out_end(n);
}

static void GLAPIENTRY cell_begin(GLenum mode, void *data)
{
    struct cell_tess *c = data;
    c->mode = mode;
    c->count = 0;
}

static void GLAPIENTRY cell_vertex_cb(void *vert, void *data)
{
    struct cell_tess *c = data;
    double *p = vert;
    /* the output is always GL_TRIANGLES (edge flag callback set) */
    c->tri[c->count % 3] = p;
    c->count++;
    if (c->count % 3 == 0)
        emit_uv_triangle(c, c->tri);
}

static void GLAPIENTRY cell_edge(GLboolean flag, void *data) { (void)flag; (void)data; }

static void GLAPIENTRY cell_combine(GLdouble coords[3], void *d[4], GLfloat w[4], void **out, void *data)
{
    (void)d; (void)w;
    *out = cell_vertex(data, coords[0], coords[1]);
}

static void render_trimmed_cell(struct cell_tess *c, GLUtesselator *tess, double u0, double u1, double v0, double v1)
{
    c->pool_n = 0;
    gluTessBeginPolygon(tess, c);
    const double corner[4][2] = { { u0, v0 }, { u1, v0 }, { u1, v1 }, { u0, v1 } };
    gluTessBeginContour(tess);
    for (int k = 0; k < 4; k++) {
        double *p = cell_vertex(c, corner[k][0], corner[k][1]);
        gluTessVertex(tess, p, p);
    }
    gluTessEndContour(tess);
    for (int l = 0; l < c->n->loop_count; l++) {
        const struct trim_loop *L = &c->n->loops[l];
        gluTessBeginContour(tess);
        for (int i = 0; i < L->n; i++) {
            double *p = cell_vertex(c, L->uv[2 * i], L->uv[2 * i + 1]);
            if (p)
                gluTessVertex(tess, p, p);
        }
        gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
}

static void render_surface(GLUnurbs *n)
{
    const struct nurbs_map *m = &n->maps[MAP_POS];
    if (!m->present)
        return;
    const int nu = segments(n, m->s_knots, m->s_knot_count, m->s_order, n->u_step);
    const int nv = segments(n, m->t_knots, m->t_knot_count, m->t_order, n->v_step);
    const double range[4] = { m->s_knots[m->s_order - 1], m->s_knots[m->s_knot_count - m->s_order],
                              m->t_knots[m->t_order - 1], m->t_knots[m->t_knot_count - m->t_order] };
#define U(i) (range[0] + (range[1] - range[0]) * (i) / nu)
#define V(j) (range[2] + (range[3] - range[2]) * (j) / nv)
    struct sample s;
    if (n->display == GLU_OUTLINE_PATCH) {
        /* the patch boundary, or the trim curves when trimmed */
        if (n->loop_count == 0) {
            for (int side = 0; side < 4; side++) {
                out_begin(n, GL_LINE_STRIP);
                const int count = side < 2 ? nu : nv;
                for (int i = 0; i <= count; i++) {
                    const double u = side == 0 ? U(i) : side == 1 ? U(nu - i) : side == 2 ? range[1] : range[0];
                    const double v = side == 0 ? range[2] : side == 1 ? range[3] : side == 2 ? V(i) : V(nv - i);
                    make_sample(n, u, v, true, range, &s);
                    out_vertex(n, &s);
                }
                out_end(n);
            }
        } else {
            for (int l = 0; l < n->loop_count; l++) {
                out_begin(n, GL_LINE_STRIP);
                for (int i = 0; i < n->loops[l].n; i++) {
                    make_sample(n, n->loops[l].uv[2 * i], n->loops[l].uv[2 * i + 1], true, range, &s);
                    out_vertex(n, &s);
                }
                out_end(n);
            }
        }
        return;
    }
    const bool outline = n->display == GLU_OUTLINE_POLYGON;
    if (n->loop_count == 0) {
        if (outline) {
            for (int j = 0; j <= nv; j++) {
                out_begin(n, GL_LINE_STRIP);
                for (int i = 0; i <= nu; i++) {
                    make_sample(n, U(i), V(j), true, range, &s);
                    out_vertex(n, &s);
                }
                out_end(n);
            }
            for (int i = 0; i <= nu; i++) {
                out_begin(n, GL_LINE_STRIP);
                for (int j = 0; j <= nv; j++) {
                    make_sample(n, U(i), V(j), true, range, &s);
                    out_vertex(n, &s);
                }
                out_end(n);
            }
            return;
        }
        for (int j = 0; j < nv; j++) {
            out_begin(n, GL_QUAD_STRIP); /* counter-clockwise in (u, v) */
            for (int i = 0; i <= nu; i++) {
                make_sample(n, U(i), V(j + 1), true, range, &s);
                out_vertex(n, &s);
                make_sample(n, U(i), V(j), true, range, &s);
                out_vertex(n, &s);
            }
            out_end(n);
        }
        return;
    }
    /* trimmed: whole cells inside the trim region, cut cells through the tessellator */
    int total = 4;
    for (int l = 0; l < n->loop_count; l++)
        total += n->loops[l].n;
    struct cell_tess c = { n, { range[0], range[1], range[2], range[3] }, NULL, 0, 8 * total + 256, { 0 }, 0, 0,
                           { 0 }, 0, outline };
    c.pool = malloc((size_t)c.pool_cap * sizeof(*c.pool));
    GLUtesselator *tess = gluNewTess();
    if (!c.pool || !tess) {
        free(c.pool);
        gluDeleteTess(tess);
        nurbs_error(n, GLU_OUT_OF_MEMORY);
        return;
    }
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)cell_begin);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)cell_vertex_cb);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)cell_edge);
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)cell_combine);
    gluTessNormal(tess, 0, 0, 1);
    if (!outline)
        out_begin(n, GL_TRIANGLES);
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            const double u0 = U(i), u1 = U(i + 1), v0 = V(j), v1 = V(j + 1);
            if (trim_crosses_cell(n, u0, u1, v0, v1)) {
                render_trimmed_cell(&c, tess, u0, u1, v0, v1);
                continue;
            }
            if (trim_winding(n, 0.5 * (u0 + u1), 0.5 * (v0 + v1)) <= 0)
                continue;
            double p[4][3] = { { u0, v0, 0 }, { u1, v0, 0 }, { u1, v1, 0 }, { u0, v1, 0 } };
            double *t1[3] = { p[0], p[1], p[2] }, *t2[3] = { p[0], p[2], p[3] };
            emit_uv_triangle(&c, t1);
            emit_uv_triangle(&c, t2);
        }
    if (!outline)
        out_end(n);
    gluDeleteTess(tess);
    free(c.pool);
#undef U
#undef V
}

GLAPI void GLAPIENTRY gluEndSurface(GLUnurbs *n)
{
    if (!n)
        return;
    if (n->in_trim) {
        /* GLU 9.0.2 abandons the whole surface */
        nurbs_error(n, NURBS_ERR(12));
        n->in_trim = false;
        n->in_surface = 0;
        clear_maps(n);
        clear_loops(n);
        return;
    }
    if (!n->in_surface) {
        nurbs_error(n, NURBS_ERR(13));
        return;
    }
    n->in_surface = 0;
    render_surface(n);
    clear_maps(n);
    clear_loops(n);
}
