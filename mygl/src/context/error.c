/* error.c — GL error recording with the sticky-error rule, and glGetError. */
#include "context/context.h"

void gl_error(struct gl_context *ctx, GLenum error)
{
    if (ctx->error == GL_NO_ERROR)
        ctx->error = error;
}

GLAPI GLenum GLAPIENTRY glGetError(void)
{
    GET_CONTEXT_OR(ctx, GL_NO_ERROR);
    if (ctx->immediate.inside) {
        /* glGetError is not allowed between glBegin and glEnd: it reports 0 and records the error. */
        gl_error(ctx, GL_INVALID_OPERATION);
        return 0;
    }
    GLenum e = ctx->error;
    ctx->error = GL_NO_ERROR;
    return e;
}
