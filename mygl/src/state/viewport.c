/* viewport.c — glViewport and glDepthRange. */
#include "context/context.h"

GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    /* Sizes are clamped to GL_MAX_VIEWPORT_DIMS; the origin to llvmpipe's viewport bounds. */
    if (width > MYGL_MAX_VIEWPORT_DIM) width = MYGL_MAX_VIEWPORT_DIM;
    if (height > MYGL_MAX_VIEWPORT_DIM) height = MYGL_MAX_VIEWPORT_DIM;
    const GLint bound = 2 * MYGL_MAX_VIEWPORT_DIM;
    if (x < -bound) x = -bound;
    if (x > bound - 1) x = bound - 1;
    if (y < -bound) y = -bound;
    if (y > bound - 1) y = bound - 1;
    GLint *vp = ctx->transform.viewport;
    if (vp[0] == x && vp[1] == y && vp[2] == width && vp[3] == height)
        return;
    FLUSH_VERTICES(ctx);
    vp[0] = x;
    vp[1] = y;
    vp[2] = width;
    vp[3] = height;
}

static GLdouble clampd01(GLdouble v)
{
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

GLAPI void GLAPIENTRY glDepthRange(GLclampd nearval, GLclampd farval)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLdouble n = clampd01(nearval), f = clampd01(farval);
    if (ctx->transform.depth_range[0] == n && ctx->transform.depth_range[1] == f)
        return;
    FLUSH_VERTICES(ctx);
    ctx->transform.depth_range[0] = n;
    ctx->transform.depth_range[1] = f;
}
