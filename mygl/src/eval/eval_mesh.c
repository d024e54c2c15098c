/*
 * eval_mesh.c — glMapGrid1/2 and glEvalMesh1/2 as Mesa runs them: the grid step du = (u2 - u1) / un
 * is stored in float (the double forms cast their arguments to float first); a mesh starts at
 * u1 + i1 * du and accumulates u += du per step (no i * du).  glEvalMesh1 draws one GL_POINTS or
 * GL_LINE_STRIP; glEvalMesh2 draws GL_POINT as one GL_POINTS (v outer, u inner), GL_LINE as one
 * GL_LINE_STRIP per row (v fixed) and then one per column (u fixed), GL_FILL as one GL_TRIANGLE_STRIP
 * per row j in [j1, j2) with the vertices (u, v), (u, v + dv) per u.  Without an enabled vertex map
 * of the dimension a mesh draws nothing.
 */
#include "context/context.h"
#include "eval/eval.h"

static void map_grid1(struct gl_context *ctx, GLint un, GLfloat u1, GLfloat u2)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (un < 1) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    struct eval_state *e = &ctx->eval;
    e->grid1_un = un;
    e->grid1_u1 = u1;
    e->grid1_u2 = u2;
    e->grid1_du = (u2 - u1) / (GLfloat)un;
}

static void map_grid2(struct gl_context *ctx, GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (un < 1 || vn < 1) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    struct eval_state *e = &ctx->eval;
    e->grid2_un = un;
    e->grid2_u1 = u1;
    e->grid2_u2 = u2;
    e->grid2_du = (u2 - u1) / (GLfloat)un;
    e->grid2_vn = vn;
    e->grid2_v1 = v1;
    e->grid2_v2 = v2;
    e->grid2_dv = (v2 - v1) / (GLfloat)vn;
}

GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2)
{
    GET_CONTEXT(ctx);
    map_grid1(ctx, un, u1, u2);
}

GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2)
{
    GET_CONTEXT(ctx);
    map_grid1(ctx, un, (GLfloat)u1, (GLfloat)u2);
}

GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    GET_CONTEXT(ctx);
    map_grid2(ctx, un, u1, u2, vn, v1, v2);
}

GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2)
{
    GET_CONTEXT(ctx);
    map_grid2(ctx, un, (GLfloat)u1, (GLfloat)u2, vn, (GLfloat)v1, (GLfloat)v2);
}

GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLenum prim;
    switch (mode) {
    case GL_POINT: prim = GL_POINTS; break;
    case GL_LINE:  prim = GL_LINE_STRIP; break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct eval_state *e = &ctx->eval;
    if (!e->map1_on[EVAL_VERTEX4] && !e->map1_on[EVAL_VERTEX3])
        return;
    const GLfloat du = e->grid1_du;
    GLfloat u = e->grid1_u1 + (GLfloat)i1 * du;
    glBegin(prim);
    for (GLint i = i1; i <= i2; i++, u += du)
        eval_coord1(ctx, u);
    glEnd();
}

GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct eval_state *e = &ctx->eval;
    if (!e->map2_on[EVAL_VERTEX4] && !e->map2_on[EVAL_VERTEX3])
        return;
    const GLfloat du = e->grid2_du, dv = e->grid2_dv;
    const GLfloat v1 = e->grid2_v1 + (GLfloat)j1 * dv;
    const GLfloat u1 = e->grid2_u1 + (GLfloat)i1 * du;
    GLfloat u, v;
    GLint i, j;
    switch (mode) {
    case GL_POINT:
        glBegin(GL_POINTS);
        for (v = v1, j = j1; j <= j2; j++, v += dv)
            for (u = u1, i = i1; i <= i2; i++, u += du)
                eval_coord2(ctx, u, v);
        glEnd();
        break;
    case GL_LINE:
        for (v = v1, j = j1; j <= j2; j++, v += dv) {
            glBegin(GL_LINE_STRIP);
            for (u = u1, i = i1; i <= i2; i++, u += du)
                eval_coord2(ctx, u, v);
            glEnd();
        }
        for (u = u1, i = i1; i <= i2; i++, u += du) {
            glBegin(GL_LINE_STRIP);
            for (v = v1, j = j1; j <= j2; j++, v += dv)
                eval_coord2(ctx, u, v);
            glEnd();
        }
        break;
    default: /* GL_FILL */
        for (v = v1, j = j1; j < j2; j++, v += dv) {
            glBegin(GL_TRIANGLE_STRIP);
            for (u = u1, i = i1; i <= i2; i++, u += du) {
                eval_coord2(ctx, u, v);
                eval_coord2(ctx, u, v + dv);
            }
            glEnd();
        }
        break;
    }
}
