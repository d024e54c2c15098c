/*
 * glu_missing_gl.c — TEMPORARY implementations of glNormal3f, glTexCoord2f and glTexCoord4f, which the
 * quadrics and NURBS need but which land on main with the lighting and texturing work.
 *
 * The exported glNormal3f etc. are the generated API wrappers (src/api/gen_api.py); they call the
 * hidden exec_glNormal3f etc. through weak references and raise GL_INVALID_OPERATION while no
 * implementation exists.  These weak definitions only latch the current attribute, as the real entry
 * points do; a real (strong) exec_ definition elsewhere in the library overrides them without a
 * conflict.  Delete this file once main implements all three.
 */
#include <GL/gl.h>
#include "context/context.h"

#define MISSING_GL(ret) __attribute__((weak, visibility("hidden"))) ret

MISSING_GL(void) exec_glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz);
MISSING_GL(void) exec_glTexCoord2f(GLfloat s, GLfloat t);
MISSING_GL(void) exec_glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q);

MISSING_GL(void) exec_glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz)
{
    GET_CONTEXT(ctx);
    ctx->current.normal[0] = nx;
    ctx->current.normal[1] = ny;
    ctx->current.normal[2] = nz;
}

MISSING_GL(void) exec_glTexCoord2f(GLfloat s, GLfloat t)
{
    GET_CONTEXT(ctx);
    ctx->current.texcoord[0][0] = s;
    ctx->current.texcoord[0][1] = t;
    ctx->current.texcoord[0][2] = 0.0f;
    ctx->current.texcoord[0][3] = 1.0f;
}

MISSING_GL(void) exec_glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    GET_CONTEXT(ctx);
    ctx->current.texcoord[0][0] = s;
    ctx->current.texcoord[0][1] = t;
    ctx->current.texcoord[0][2] = r;
    ctx->current.texcoord[0][3] = q;
}
