/*
 * raster_state.c — the simple state setters of the triangle pipeline: shading, culling, facing,
 * provoking vertex, depth function and mask, clear values and colour clamping.  Each ignores a call
 * that changes nothing (no flush), as Mesa does.
 */
#include "context/context.h"

/* Store `value` into `*field`, flushing pending vertices first if it really changes. */
#define SET_STATE(ctx, field, value)      \
    do {                                  \
        if ((field) == (value)) return;   \
        FLUSH_VERTICES(ctx);              \
        (field) = (value);                \
    } while (0)

GLAPI void GLAPIENTRY glShadeModel(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FLAT && mode != GL_SMOOTH) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->polygon.shade_model, mode);
}

GLAPI void GLAPIENTRY glProvokingVertex(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->polygon.provoking_vertex, mode);
}

GLAPI void GLAPIENTRY glCullFace(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->polygon.cull_face, mode);
}

GLAPI void GLAPIENTRY glFrontFace(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_CW && mode != GL_CCW) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->polygon.front_face, mode);
}

GLAPI void GLAPIENTRY glDepthFunc(GLenum func)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (func < GL_NEVER || func > GL_ALWAYS) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->fragment.depth_func, func);
}

GLAPI void GLAPIENTRY glDepthMask(GLboolean flag)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    SET_STATE(ctx, ctx->fragment.depth_mask, flag != GL_FALSE);
}

GLAPI void GLAPIENTRY glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Stored unclamped (GL 3.0 semantics, as Mesa keeps it); clamped when the clear is packed. */
    ctx->clear.color[0] = red;
    ctx->clear.color[1] = green;
    ctx->clear.color[2] = blue;
    ctx->clear.color[3] = alpha;
}

GLAPI void GLAPIENTRY glClearDepth(GLclampd depth)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->clear.depth = depth > 0.0 ? (depth < 1.0 ? depth : 1.0) : 0.0;
}

GLAPI void GLAPIENTRY glClampColor(GLenum target, GLenum clamp)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (clamp != GL_TRUE && clamp != GL_FALSE && clamp != GL_FIXED_ONLY) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    switch (target) {
    case GL_CLAMP_VERTEX_COLOR:   SET_STATE(ctx, ctx->fragment.clamp_vertex_color, clamp); break;
    case GL_CLAMP_FRAGMENT_COLOR: SET_STATE(ctx, ctx->fragment.clamp_fragment_color, clamp); break;
    case GL_CLAMP_READ_COLOR:     SET_STATE(ctx, ctx->fragment.clamp_read_color, clamp); break;
    default:                      gl_error(ctx, GL_INVALID_ENUM); break;
    }
}
