/*
 * matrix_api.c — the matrix-stack entry points: glMatrixMode, glLoad/Mult/Push/Pop, glRotate,
 * glTranslate, glScale, glFrustum, glOrtho and the transpose variants.  Errors and no-op rules follow
 * Mesa 22.3 (main/matrix.c): a zero-angle rotation, a multiply by the identity and a load of the
 * matrix already there change nothing (and so do not end the pending batch of vertices).
 */
#include "context/context.h"
#include "generated/exec_ctx.h"

#include <string.h>

static struct matrix_stack *current_stack(struct gl_context *ctx)
{
    struct transform_state *t = &ctx->transform;
    switch (t->matrix_mode) {
    case GL_PROJECTION: return &t->projection;
    case GL_TEXTURE:    return &t->texture[t->active_texture];
    default:            return &t->modelview;
    }
}

/* Derived state that depends on the matrix just changed must be rebuilt before the next draw. */
static void matrix_changed(struct gl_context *ctx, struct matrix_stack *s)
{
    if (s == &ctx->transform.modelview || s == &ctx->transform.projection)
        ctx->transform.mvp_dirty = true;
}

/* The current stack, for a call that is about to change its top: the derived state is marked first
 * (nothing reads the mark before the change is done).  One test for the usual GL_MODELVIEW; glMatrixMode
 * only ever stores the three valid modes. */
static inline struct matrix_stack *changing_stack(struct gl_context *ctx)
{
    struct transform_state *t = &ctx->transform;
    if (__builtin_expect(t->matrix_mode == GL_MODELVIEW, 1)) {
        t->mvp_dirty = true;
        return &t->modelview;
    }
    if (t->matrix_mode == GL_PROJECTION) {
        t->mvp_dirty = true;
        return &t->projection;
    }
    return &t->texture[t->active_texture];
}

GLAPI void GLAPIENTRY glMatrixMode(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->transform.matrix_mode = mode;
}

/* glLoadIdentity and glRotatef after drawing what is pending: out of line, so that their usual path
 * (nothing pending) makes no call and needs no stack frame. */
static __attribute__((noinline)) void load_identity_flushing(struct gl_context *ctx)
{
    immediate_flush(ctx);
    matrix_set_identity(stack_top(changing_stack(ctx)));
}

static __attribute__((noinline)) void rotate_flushing(struct gl_context *ctx, float angle, float x, float y, float z)
{
    immediate_flush(ctx);
    matrix_rotate(stack_top(changing_stack(ctx)), angle, x, y, z);
}

/* glLoadIdentity with the context its exported wrapper fetched (api/gen_api.py, CTX_ENTRY). */
void exec_ctx_glLoadIdentity(struct gl_context *ctx)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (!immediate_flush_is_noop(ctx)) {   /* FLUSH_VERTICES */
        load_identity_flushing(ctx);
        return;
    }
    matrix_set_identity(stack_top(changing_stack(ctx)));
}

GLAPI void GLAPIENTRY glLoadIdentity(void)
{
    GET_CONTEXT(ctx);
    exec_ctx_glLoadIdentity(ctx);
}

static void load_matrix(struct gl_context *ctx, const GLfloat *m)
{
    struct matrix_stack *s = current_stack(ctx);
    if (memcmp(m, stack_top(s)->m, sizeof(GLfloat) * 16) == 0)
        return;
    FLUSH_VERTICES(ctx);
    matrix_load(stack_top(s), m);
    matrix_changed(ctx, s);
}

static void mult_matrix(struct gl_context *ctx, const GLfloat *m)
{
    float identity[16];
    mat4_identity(identity);
    if (memcmp(m, identity, sizeof(identity)) == 0)
        return;
    FLUSH_VERTICES(ctx);
    struct matrix_stack *s = current_stack(ctx);
    matrix_mul_floats(stack_top(s), m);
    matrix_changed(ctx, s);
}

static void double_to_float16(GLfloat out[16], const GLdouble *m, bool transpose)
{
    for (int i = 0; i < 16; i++)
        out[i] = (GLfloat)(transpose ? m[(i % 4) * 4 + i / 4] : m[i]);
}

static void transpose16(GLfloat out[16], const GLfloat *m)
{
    for (int i = 0; i < 16; i++)
        out[i] = m[(i % 4) * 4 + i / 4];
}

GLAPI void GLAPIENTRY glLoadMatrixf(const GLfloat *m)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (m)
        load_matrix(ctx, m);
}

GLAPI void GLAPIENTRY glLoadMatrixd(const GLdouble *m)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    double_to_float16(f, m, false);
    load_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat *m)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (m)
        mult_matrix(ctx, m);
}

GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble *m)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    double_to_float16(f, m, false);
    mult_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat m[16])
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    transpose16(f, m);
    load_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble m[16])
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    double_to_float16(f, m, true);
    load_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glMultTransposeMatrixf(const GLfloat m[16])
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    transpose16(f, m);
    mult_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glMultTransposeMatrixd(const GLdouble m[16])
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!m)
        return;
    GLfloat f[16];
    double_to_float16(f, m, true);
    mult_matrix(ctx, f);
}

GLAPI void GLAPIENTRY glPushMatrix(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct matrix_stack *s = current_stack(ctx);
    /* The stack depth starts at 1; a push that would reach the maximum fails (Mesa: Depth+1 >= Max). */
    if (s->depth + 1 >= s->max_depth) {
        gl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    FLUSH_VERTICES(ctx);
    /* The pushed matrix is made canonical first (flags and inverse analysed), as Mesa does. */
    struct gl_matrix *top = stack_top(s);
    if (top->flags & MAT_DIRTY)
        matrix_analyse(top);
    s->stack[s->depth + 1] = *top;
    s->depth++;
    s->top = &s->stack[s->depth];
}

GLAPI void GLAPIENTRY glPopMatrix(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct matrix_stack *s = current_stack(ctx);
    if (s->depth == 0) {
        gl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    FLUSH_VERTICES(ctx);
    s->depth--;
    s->top = &s->stack[s->depth];
    matrix_changed(ctx, s);
}

/* glRotatef with the context its exported wrapper fetched (api/gen_api.py, CTX_ENTRY). */
void exec_ctx_glRotatef(struct gl_context *ctx, GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    if (!context_outside_begin_end(ctx))
        return;
    if (angle == 0.0f)
        return;
    if (!immediate_flush_is_noop(ctx)) {   /* FLUSH_VERTICES */
        rotate_flushing(ctx, angle, x, y, z);
        return;
    }
    matrix_rotate(stack_top(changing_stack(ctx)), angle, x, y, z);
}

GLAPI void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    GET_CONTEXT(ctx);
    exec_ctx_glRotatef(ctx, angle, x, y, z);
}

GLAPI void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    glRotatef((GLfloat)angle, (GLfloat)x, (GLfloat)y, (GLfloat)z);
}

GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    FLUSH_VERTICES(ctx);
    matrix_translate(stack_top(changing_stack(ctx)), x, y, z);
}

GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    glTranslatef((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    FLUSH_VERTICES(ctx);
    matrix_scale(stack_top(changing_stack(ctx)), x, y, z);
}

GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    glScalef((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

GLAPI void GLAPIENTRY glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                                GLdouble nearval, GLdouble farval)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* The arguments are rounded to float before they are checked (Mesa casts first). */
    const GLfloat l = (GLfloat)left, r = (GLfloat)right, b = (GLfloat)bottom, t = (GLfloat)top;
    const GLfloat n = (GLfloat)nearval, f = (GLfloat)farval;
    if (n <= 0.0f || f <= 0.0f || n == f || l == r || t == b) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    matrix_frustum(stack_top(changing_stack(ctx)), l, r, b, t, n, f);
}

GLAPI void GLAPIENTRY glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                              GLdouble nearval, GLdouble farval)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat l = (GLfloat)left, r = (GLfloat)right, b = (GLfloat)bottom, t = (GLfloat)top;
    const GLfloat n = (GLfloat)nearval, f = (GLfloat)farval;
    if (l == r || b == t || n == f) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    matrix_ortho(stack_top(changing_stack(ctx)), l, r, b, t, n, f);
}
