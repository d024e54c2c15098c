/*
 * glu_missing_gl.c — TEMPORARY stand-ins for glNormal3f and glTexCoord2f, which the quadrics need
 * but which land on main with the lighting and texturing work.  They only latch the current
 * attribute (as the real entry points do) and are declared weak, so the real definitions win at
 * link time without a conflict.  Delete this file once main provides both functions.
 */
#include <GL/gl.h>
#include "context/context.h"

__attribute__((weak)) GLAPI void GLAPIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz)
{
    GET_CONTEXT(ctx);
    ctx->current.normal[0] = nx;
    ctx->current.normal[1] = ny;
    ctx->current.normal[2] = nz;
}

__attribute__((weak)) GLAPI void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t)
{
    GET_CONTEXT(ctx);
    ctx->current.texcoord[0][0] = s;
    ctx->current.texcoord[0][1] = t;
    ctx->current.texcoord[0][2] = 0.0f;
    ctx->current.texcoord[0][3] = 1.0f;
}

__attribute__((weak)) GLAPI void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    GET_CONTEXT(ctx);
    ctx->current.texcoord[0][0] = s;
    ctx->current.texcoord[0][1] = t;
    ctx->current.texcoord[0][2] = r;
    ctx->current.texcoord[0][3] = q;
}
