/*
 * eval_coord.c — glEvalCoord1/2 and glEvalPoint1/2, as vbo_exec_EvalCoord*f / vbo_exec_do_EvalCoord*f.
 * Nothing happens unless a vertex map of the dimension is enabled (VERTEX_4 wins over VERTEX_3).
 * The enabled attribute maps are evaluated first — colour (GL_MAPn_COLOR_4), texture coordinate 0
 * (the highest enabled of TEXTURE_COORD_4..1), normal; GL_MAPn_INDEX is never evaluated (Mesa's vbo
 * ignores it in RGBA mode) — each into a vector preset to (0, 0, 0, 1), then the vertex map, and the
 * vertex is emitted with those values.  The current attributes are put back afterwards: an evaluated
 * colour, normal or texture coordinate is not left current (Mesa saves and restores the vertex).
 * Parameters map to (u - u1) * du with the map's du = 1 / (u2 - u1).
 * For 2D vertex maps with GL_AUTO_NORMAL the point comes from de Casteljau together with the partial
 * derivatives, whose cross product (for VERTEX_4: each derivative first made du*w - dw*p) is
 * normalised by 1/sqrtf(|n|^2) (when |n|^2 != 0) and replaces the normal.
 */
#include "context/context.h"
#include "eval/eval.h"

#include <math.h>
#include <string.h>

static int first_texture_map(const bool *on)
{
    if (on[EVAL_TEX4]) return EVAL_TEX4;
    if (on[EVAL_TEX3]) return EVAL_TEX3;
    if (on[EVAL_TEX2]) return EVAL_TEX2;
    if (on[EVAL_TEX1]) return EVAL_TEX1;
    return -1;
}

static int vertex_map(const bool *on)
{
    if (on[EVAL_VERTEX4]) return EVAL_VERTEX4;
    if (on[EVAL_VERTEX3]) return EVAL_VERTEX3;
    return -1;
}

static const int dims[EVAL_TARGETS] = { 4, 1, 3, 1, 2, 3, 4, 3, 4 };

static void emit(struct gl_context *ctx, const GLfloat *p, int dim)
{
    immediate_emit_vertex(ctx, p[0], p[1], p[2], dim == 4 ? p[3] : 1.0f);
}

/* An evaluated attribute is a per-vertex input of the draw (Mesa's evaluator emits it like glColor). */
static void set_evaluated(struct gl_context *ctx, unsigned attrib, GLfloat *dst, const GLfloat *value, int n)
{
    immediate_attrib_set(ctx, attrib);
    memcpy(dst, value, (size_t)n * sizeof(GLfloat));
}

void eval_coord1(struct gl_context *ctx, GLfloat u)
{
    struct eval_state *e = &ctx->eval;
    const int vmap = vertex_map(e->map1_on);
    if (vmap < 0 || !e->map1[vmap].points)
        return;
    const struct current_attribs saved = ctx->current;
    int attr[3] = { e->map1_on[EVAL_NORMAL] ? EVAL_NORMAL : -1, e->map1_on[EVAL_COLOR4] ? EVAL_COLOR4 : -1,
                    first_texture_map(e->map1_on) };
    for (int a = 0; a < 3; a++) {
        if (attr[a] < 0)
            continue;
        const struct eval_map1 *m = &e->map1[attr[a]];
        if (!m->points)
            continue;
        GLfloat data[4] = { 0, 0, 0, 1 };
        eval_horner_curve(m->points, dims[attr[a]], data, (u - m->u1) * m->du, dims[attr[a]], m->order);
        if (attr[a] == EVAL_NORMAL)
            set_evaluated(ctx, ATTRIB_NORMAL, ctx->current.normal, data, 3);
        else if (attr[a] == EVAL_COLOR4)
            set_evaluated(ctx, ATTRIB_COLOR0, ctx->current.color, data, 4);
        else
            set_evaluated(ctx, ATTRIB_TEX0, ctx->current.texcoord[0], data, 4);
    }
    const struct eval_map1 *m = &e->map1[vmap];
    GLfloat vertex[4] = { 0, 0, 0, 1 };
    eval_horner_curve(m->points, dims[vmap], vertex, (u - m->u1) * m->du, dims[vmap], m->order);
    emit(ctx, vertex, dims[vmap]);
    ctx->current = saved;
}

void eval_coord2(struct gl_context *ctx, GLfloat u, GLfloat v)
{
    struct eval_state *e = &ctx->eval;
    const int vmap = vertex_map(e->map2_on);
    if (vmap < 0 || !e->map2[vmap].points)
        return;
    const struct current_attribs saved = ctx->current;
    int attr[3] = { e->map2_on[EVAL_NORMAL] ? EVAL_NORMAL : -1, e->map2_on[EVAL_COLOR4] ? EVAL_COLOR4 : -1,
                    first_texture_map(e->map2_on) };
    for (int a = 0; a < 3; a++) {
        if (attr[a] < 0)
            continue;
        const struct eval_map2 *m = &e->map2[attr[a]];
        if (!m->points)
            continue;
        GLfloat data[4] = { 0, 0, 0, 1 };
        eval_horner_surface(m->points, data, (u - m->u1) * m->du, (v - m->v1) * m->dv, dims[attr[a]],
                            m->uorder, m->vorder);
        if (attr[a] == EVAL_NORMAL)
            set_evaluated(ctx, ATTRIB_NORMAL, ctx->current.normal, data, 3);
        else if (attr[a] == EVAL_COLOR4)
            set_evaluated(ctx, ATTRIB_COLOR0, ctx->current.color, data, 4);
        else
            set_evaluated(ctx, ATTRIB_TEX0, ctx->current.texcoord[0], data, 4);
    }
    const struct eval_map2 *m = &e->map2[vmap];
    const int dim = dims[vmap];
    const GLfloat uu = (u - m->u1) * m->du, vv = (v - m->v1) * m->dv;
    GLfloat vertex[4] = { 0, 0, 0, 1 };
    if (e->auto_normal) {
        GLfloat du[4] = { 0, 0, 0, 0 }, dv[4] = { 0, 0, 0, 0 };
        eval_de_casteljau_surface(m->points, vertex, du, dv, uu, vv, dim, m->uorder, m->vorder);
        if (dim == 4) {
            for (int c = 0; c < 3; c++) {
                du[c] = du[c] * vertex[3] - du[3] * vertex[c];
                dv[c] = dv[c] * vertex[3] - dv[3] * vertex[c];
            }
        }
        GLfloat n[3] = { du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0] };
        GLfloat len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if (len != 0.0f) {
            len = 1.0f / sqrtf(len);
            n[0] *= len;
            n[1] *= len;
            n[2] *= len;
        }
        set_evaluated(ctx, ATTRIB_NORMAL, ctx->current.normal, n, 3);
    } else {
        eval_horner_surface(m->points, vertex, uu, vv, dim, m->uorder, m->vorder);
    }
    emit(ctx, vertex, dim);
    ctx->current = saved;
}

GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) { GET_CONTEXT(ctx); eval_coord1(ctx, u); }
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) { GET_CONTEXT(ctx); eval_coord1(ctx, (GLfloat)u); }
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat *u) { GET_CONTEXT(ctx); if (u) eval_coord1(ctx, u[0]); }
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble *u) { GET_CONTEXT(ctx); if (u) eval_coord1(ctx, (GLfloat)u[0]); }
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { GET_CONTEXT(ctx); eval_coord2(ctx, u, v); }
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { GET_CONTEXT(ctx); eval_coord2(ctx, (GLfloat)u, (GLfloat)v); }
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat *u) { GET_CONTEXT(ctx); if (u) eval_coord2(ctx, u[0], u[1]); }
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble *u)
{
    GET_CONTEXT(ctx);
    if (u)
        eval_coord2(ctx, (GLfloat)u[0], (GLfloat)u[1]);
}

/* glEvalPoint: u = i * du + u1 with du = (u2 - u1) / un computed afresh (vbo_exec_EvalPoint*). */
GLAPI void GLAPIENTRY glEvalPoint1(GLint i)
{
    GET_CONTEXT(ctx);
    const struct eval_state *e = &ctx->eval;
    const GLfloat du = (e->grid1_u2 - e->grid1_u1) / (GLfloat)e->grid1_un;
    eval_coord1(ctx, (GLfloat)i * du + e->grid1_u1);
}

GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j)
{
    GET_CONTEXT(ctx);
    const struct eval_state *e = &ctx->eval;
    const GLfloat du = (e->grid2_u2 - e->grid2_u1) / (GLfloat)e->grid2_un;
    const GLfloat dv = (e->grid2_v2 - e->grid2_v1) / (GLfloat)e->grid2_vn;
    eval_coord2(ctx, (GLfloat)i * du + e->grid2_u1, (GLfloat)j * dv + e->grid2_v1);
}
