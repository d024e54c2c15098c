/*
 * eval_maps.c — evaluator map storage: glMap1f/d, glMap2f/d, glGetMapfv/dv/iv, the initial maps and
 * the GL_MAPn_* / GL_AUTO_NORMAL enables.  Validation order and storage follow Mesa's main/eval.c:
 * u1 == u2 (then v1 == v2), order outside [1, 30], NULL points -> GL_INVALID_VALUE; a non-map target
 * -> GL_INVALID_ENUM; stride < components -> GL_INVALID_VALUE; active texture unit != 0 ->
 * GL_INVALID_OPERATION.  Control points are copied into contiguous floats (doubles cast to float,
 * u1/u2 too), and du = 1.0f / (u2 - u1) is kept for the evaluation.
 */
#include "context/context.h"
#include "eval/eval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const int components[EVAL_TARGETS] = { 4, 1, 3, 1, 2, 3, 4, 3, 4 };

int eval_components(GLenum target)
{
    if (target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4)
        return components[target - GL_MAP1_COLOR_4];
    if (target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4)
        return components[target - GL_MAP2_COLOR_4];
    return 0;
}

/* Initial control point of each target (Mesa's _mesa_init_eval). */
static const GLfloat *initial_point(int index)
{
    static const GLfloat vertex[4] = { 0, 0, 0, 1 }, normal[3] = { 0, 0, 1 }, index1[1] = { 1 },
                         color[4] = { 1, 1, 1, 1 }, texcoord[4] = { 0, 0, 0, 1 };
    switch (index) {
    case EVAL_COLOR4: return color;
    case EVAL_INDEX: return index1;
    case EVAL_NORMAL: return normal;
    case EVAL_VERTEX3: case EVAL_VERTEX4: return vertex;
    default: return texcoord;
    }
}

void eval_init(struct eval_state *e)
{
    memset(e, 0, sizeof(*e));
    for (int t = 0; t < EVAL_TARGETS; t++) {
        const int n = components[t];
        e->map1[t] = (struct eval_map1){ .order = 1, .u1 = 0.0f, .u2 = 1.0f, .du = 0.0f };
        e->map2[t] = (struct eval_map2){ .uorder = 1, .vorder = 1, .u1 = 0.0f, .u2 = 1.0f, .v1 = 0.0f, .v2 = 1.0f };
        e->map1[t].points = malloc((size_t)n * sizeof(GLfloat));
        e->map2[t].points = malloc((size_t)n * sizeof(GLfloat));
        if (e->map1[t].points)
            memcpy(e->map1[t].points, initial_point(t), (size_t)n * sizeof(GLfloat));
        if (e->map2[t].points)
            memcpy(e->map2[t].points, initial_point(t), (size_t)n * sizeof(GLfloat));
    }
    e->grid1_un = 1;
    e->grid1_u1 = 0.0f;
    e->grid1_u2 = 1.0f;
    e->grid2_un = e->grid2_vn = 1;
    e->grid2_u1 = e->grid2_v1 = 0.0f;
    e->grid2_u2 = e->grid2_v2 = 1.0f;
    /* grid1_du, grid2_du, grid2_dv stay 0 until glMapGrid: Mesa never initialises them (measured:
     * glEvalMesh before glMapGrid evaluates every vertex at u1). */
}

void eval_free(struct eval_state *e)
{
    for (int t = 0; t < EVAL_TARGETS; t++) {
        free(e->map1[t].points);
        free(e->map2[t].points);
        e->map1[t].points = e->map2[t].points = NULL;
    }
}

bool *eval_capability(struct gl_context *ctx, GLenum cap)
{
    struct eval_state *e = &ctx->eval;
    if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4)
        return &e->map1_on[cap - GL_MAP1_COLOR_4];
    if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4)
        return &e->map2_on[cap - GL_MAP2_COLOR_4];
    if (cap == GL_AUTO_NORMAL)
        return &e->auto_normal;
    return NULL;
}

/* ---- glMap1 / glMap2 -------------------------------------------------------------------------- */

static void map1(struct gl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                 const GLfloat *fpoints, const GLdouble *dpoints)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (u1 == u2 || order < 1 || order > EVAL_MAX_ORDER || (!fpoints && !dpoints)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const int k = (target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4) ? eval_components(target) : 0;
    if (k == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (stride < k) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->transform.active_texture != 0) {   /* GL 1.2.1 F.2.13, as Mesa */
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    GLfloat *p = malloc((size_t)order * (size_t)k * sizeof(GLfloat));
    if (!p) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (GLint i = 0; i < order; i++)
        for (int c = 0; c < k; c++) {
            const size_t src = (size_t)i * (size_t)stride + (size_t)c;
            p[i * k + c] = fpoints ? fpoints[src] : (GLfloat)dpoints[src];
        }
    FLUSH_VERTICES(ctx);
    struct eval_map1 *m = &ctx->eval.map1[target - GL_MAP1_COLOR_4];
    free(m->points);
    m->points = p;
    m->order = order;
    m->u1 = u1;
    m->u2 = u2;
    m->du = 1.0f / (u2 - u1);
}

static void map2(struct gl_context *ctx, GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                 GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *fpoints, const GLdouble *dpoints)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (u1 == u2 || v1 == v2 || uorder < 1 || uorder > EVAL_MAX_ORDER || vorder < 1 || vorder > EVAL_MAX_ORDER) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const int k = (target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4) ? eval_components(target) : 0;
    if (k == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (ustride < k || vstride < k) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->transform.active_texture != 0) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    /* Mesa does not check glMap2's points: NULL stores a map without control points (glGetMap
     * GL_COEFF then writes nothing; evaluating it would crash Mesa, mygl skips such a map). */
    const size_t n = (size_t)uorder * (size_t)vorder * (size_t)k;
    GLfloat *p = NULL;
    if (fpoints || dpoints) {
        p = malloc(n * sizeof(GLfloat));
        if (!p) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        for (GLint i = 0; i < uorder; i++)
            for (GLint j = 0; j < vorder; j++)
                for (int c = 0; c < k; c++) {
                    const size_t src = (size_t)i * (size_t)ustride + (size_t)j * (size_t)vstride + (size_t)c;
                    p[((size_t)i * (size_t)vorder + (size_t)j) * (size_t)k + (size_t)c] =
                        fpoints ? fpoints[src] : (GLfloat)dpoints[src];
                }
    }
    FLUSH_VERTICES(ctx);
    struct eval_map2 *m = &ctx->eval.map2[target - GL_MAP2_COLOR_4];
    free(m->points);
    m->points = p;
    m->uorder = uorder;
    m->u1 = u1;
    m->u2 = u2;
    m->du = 1.0f / (u2 - u1);
    m->vorder = vorder;
    m->v1 = v1;
    m->v2 = v2;
    m->dv = 1.0f / (v2 - v1);
}

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{
    GET_CONTEXT(ctx);
    map1(ctx, target, u1, u2, stride, order, points, NULL);
}

GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points)
{
    GET_CONTEXT(ctx);
    map1(ctx, target, (GLfloat)u1, (GLfloat)u2, stride, order, NULL, points);
}

GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
                              GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{
    GET_CONTEXT(ctx);
    map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, NULL);
}

GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                              GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{
    GET_CONTEXT(ctx);
    map2(ctx, target, (GLfloat)u1, (GLfloat)u2, ustride, uorder, (GLfloat)v1, (GLfloat)v2, vstride, vorder,
         NULL, points);
}

/* ---- glGetMap ---------------------------------------------------------------------------------- */

/* The values of one query as floats (Mesa keeps everything in float), or -1 on error. */
static int map_query(struct gl_context *ctx, GLenum target, GLenum query, GLfloat *out, const GLfloat **coeff)
{
    const int k = eval_components(target);
    if (!k) {
        gl_error(ctx, GL_INVALID_ENUM);
        return -1;
    }
    const bool one = target <= GL_MAP1_VERTEX_4;
    const struct eval_map1 *m1 = one ? &ctx->eval.map1[target - GL_MAP1_COLOR_4] : NULL;
    const struct eval_map2 *m2 = one ? NULL : &ctx->eval.map2[target - GL_MAP2_COLOR_4];
    *coeff = NULL;
    switch (query) {
    case GL_COEFF:
        *coeff = one ? m1->points : m2->points;
        if (!*coeff)
            return 0;
        return one ? m1->order * k : m2->uorder * m2->vorder * k;
    case GL_ORDER:
        if (one) {
            out[0] = (GLfloat)m1->order;
            return 1;
        }
        out[0] = (GLfloat)m2->uorder;
        out[1] = (GLfloat)m2->vorder;
        return 2;
    case GL_DOMAIN:
        if (one) {
            out[0] = m1->u1;
            out[1] = m1->u2;
            return 2;
        }
        out[0] = m2->u1;
        out[1] = m2->u2;
        out[2] = m2->v1;
        out[3] = m2->v2;
        return 4;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return -1;
    }
}

GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat *v)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLfloat small[4];
    const GLfloat *coeff;
    const int n = map_query(ctx, target, query, small, &coeff);
    for (int i = 0; v && i < n; i++)
        v[i] = coeff ? coeff[i] : small[i];
}

GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble *v)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLfloat small[4];
    const GLfloat *coeff;
    const int n = map_query(ctx, target, query, small, &coeff);
    for (int i = 0; v && i < n; i++)
        v[i] = (GLdouble)(coeff ? coeff[i] : small[i]);
}

/* Integers: orders exactly, coefficients and domains by lroundf (Mesa). */
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint *v)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLfloat small[4];
    const GLfloat *coeff;
    const int n = map_query(ctx, target, query, small, &coeff);
    for (int i = 0; v && i < n; i++)
        v[i] = query == GL_ORDER ? (GLint)small[i] : (GLint)lroundf(coeff ? coeff[i] : small[i]);
}
