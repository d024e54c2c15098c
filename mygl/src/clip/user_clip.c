/*
 * user_clip.c — user clip planes (glClipPlane, glGetClipPlane) as Mesa and llvmpipe run them
 * (llvmpipe-fragment-facts §6):
 *   at glClipPlane the double equation is cast to float and taken to eye space as the row vector
 *   eq * inverse(modelview) (left-to-right sums, the inverse by matrix type); glGetClipPlane returns it;
 *   at draw time each enabled plane goes to clip space as eye * inverse(projection), and a vertex gets
 *   clip-mask bit 6+i when 0 > ((px*x + py*y) + pz*z) + pw*w.  The clipper then clips against the user
 *   planes after the six frustum planes, by index, with the same Sutherland-Hodgman (clip_triangle.c).
 */
#include "clip/clip.h"
#include "context/context.h"

GLAPI void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble *equation)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + MYGL_MAX_CLIP_PLANES) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!equation)
        return;
    const int i = (int)(plane - GL_CLIP_PLANE0);
    const float eq[4] = { (float)equation[0], (float)equation[1], (float)equation[2], (float)equation[3] };
    struct gl_matrix *mv = stack_top(&ctx->transform.modelview);
    if (mv->flags & MAT_DIRTY)
        matrix_analyse(mv);
    float eye[4];
    mat4_transform_row_vector(eye, eq, mv->inv);
    float *dst = ctx->ops.clip_eye[i];
    if (dst[0] == eye[0] && dst[1] == eye[1] && dst[2] == eye[2] && dst[3] == eye[3])
        return;
    FLUSH_VERTICES(ctx);
    for (int k = 0; k < 4; k++)
        dst[k] = eye[k];
}

GLAPI void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble *equation)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + MYGL_MAX_CLIP_PLANES) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!equation)
        return;
    for (int k = 0; k < 4; k++)
        equation[k] = (GLdouble)ctx->ops.clip_eye[plane - GL_CLIP_PLANE0][k];
}

void user_clip_prepare(struct gl_context *ctx)
{
    struct fragops_state *o = &ctx->ops;
    o->clip_user_mask = 0;
    struct gl_matrix *p = stack_top(&ctx->transform.projection);
    for (int i = 0; i < MYGL_MAX_CLIP_PLANES; i++) {
        if (!o->clip_on[i])
            continue;
        if (p->flags & MAT_DIRTY)
            matrix_analyse(p);
        mat4_transform_row_vector(o->clip_user[i], o->clip_eye[i], p->inv);
        o->clip_user_mask |= 1u << (CLIP_USER_SHIFT + i);
    }
}

unsigned user_clip_mask(const struct gl_context *ctx, const float c[4])
{
    unsigned m = 0;
    for (unsigned bits = ctx->ops.clip_user_mask; bits; bits &= bits - 1) {
        const int b = __builtin_ctz(bits);
        const float *p = ctx->ops.clip_user[b - CLIP_USER_SHIFT];
        if (0.0f > c[0] * p[0] + c[1] * p[1] + c[2] * p[2] + c[3] * p[3])
            m |= 1u << b;
    }
    return m;
}
