/*
 * eval.h — evaluators (glMap1/glMap2, glEvalCoord, glEvalPoint, glMapGrid, glEvalMesh), computed as
 * Mesa 22.3 computes them (main/eval.c, math/m_eval.c, vbo/vbo_exec_eval.c, main/draw.c EvalMesh):
 * control points are stored as floats (doubles cast), each map keeps u1, u2 and du = 1/(u2-u1), and
 * a parameter u is mapped to (u - u1) * du before the Horner / de Casteljau evaluation.
 * docs/llvmpipe-measured.md, section "Evaluators", records what was measured against OSMesa.
 */
#ifndef MYGL_EVAL_H
#define MYGL_EVAL_H

#include <GL/gl.h>
#include <stdbool.h>

#define EVAL_MAX_ORDER 30      /* GL_MAX_EVAL_ORDER, as Mesa's MAX_EVAL_ORDER */
#define EVAL_TARGETS 9         /* GL_MAPn_COLOR_4 .. GL_MAPn_VERTEX_4, in enum order */

/* Index of a target inside its group (GL_MAP1_COLOR_4 = 0 ... GL_MAP1_VERTEX_4 = 8). */
enum {
    EVAL_COLOR4 = 0, EVAL_INDEX = 1, EVAL_NORMAL = 2, EVAL_TEX1 = 3, EVAL_TEX2 = 4, EVAL_TEX3 = 5,
    EVAL_TEX4 = 6, EVAL_VERTEX3 = 7, EVAL_VERTEX4 = 8,
};

struct eval_map1 {
    GLint order;
    GLfloat u1, u2, du;        /* du = 1 / (u2 - u1); 0 for the initial map, as in Mesa */
    GLfloat *points;           /* order x components, contiguous */
};

struct eval_map2 {
    GLint uorder, vorder;
    GLfloat u1, u2, du, v1, v2, dv;
    GLfloat *points;           /* uorder x vorder x components, v fastest */
};

struct eval_state {
    bool map1_on[EVAL_TARGETS];
    bool map2_on[EVAL_TARGETS];
    bool auto_normal;
    struct eval_map1 map1[EVAL_TARGETS];
    struct eval_map2 map2[EVAL_TARGETS];
    GLint grid1_un;
    GLfloat grid1_u1, grid1_u2, grid1_du;   /* grid du = (u2 - u1) / un, 0 until glMapGrid1 (Mesa) */
    GLint grid2_un, grid2_vn;
    GLfloat grid2_u1, grid2_u2, grid2_du, grid2_v1, grid2_v2, grid2_dv;
};

struct gl_context;

void eval_init(struct eval_state *e);
void eval_free(struct eval_state *e);
/* Components per control point of a target (Mesa's _mesa_evaluator_components), 0 if not a target. */
int eval_components(GLenum target);
/* glEnable/glIsEnabled flag of GL_MAPn_* and GL_AUTO_NORMAL, or NULL. */
bool *eval_capability(struct gl_context *ctx, GLenum cap);

/* math (eval_math.c): m_eval.c's arithmetic. */
void eval_horner_curve(const GLfloat *cp, int stride, GLfloat *out, GLfloat t, int dim, int order);
void eval_horner_surface(const GLfloat *cn, GLfloat *out, GLfloat u, GLfloat v, int dim, int uorder, int vorder);
void eval_de_casteljau_surface(const GLfloat *cn, GLfloat *out, GLfloat *du, GLfloat *dv, GLfloat u, GLfloat v,
                               int dim, int uorder, int vorder);

/* Evaluate at (u) / (u, v) and emit the vertex (eval_coord.c); used by glEvalPoint and glEvalMesh. */
void eval_coord1(struct gl_context *ctx, GLfloat u);
void eval_coord2(struct gl_context *ctx, GLfloat u, GLfloat v);

#endif
