/*
 * rect.c — glRect in every form.  Mesa issues a rectangle as one GL_QUADS primitive
 * (x1,y1) (x2,y1) (x2,y2) (x1,y2) through its immediate-mode path, so it merges with neighbouring
 * GL_QUADS blocks and takes the quad diagonal rules of llvmpipe-facts §8 item 4 (measured:
 * docs/llvmpipe-measured.md).  Inside glBegin/glEnd it is GL_INVALID_OPERATION.
 */
#include "context/context.h"

static void rect(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    (void)ctx;
    glBegin(GL_QUADS);
    glVertex2f(x1, y1);
    glVertex2f(x2, y1);
    glVertex2f(x2, y2);
    glVertex2f(x1, y2);
    glEnd();
}

GLAPI void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { rect(x1, y1, x2, y2); }
GLAPI void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2)
{
    rect((GLfloat)x1, (GLfloat)y1, (GLfloat)x2, (GLfloat)y2);
}
GLAPI void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2)
{
    rect((GLfloat)x1, (GLfloat)y1, (GLfloat)x2, (GLfloat)y2);
}
GLAPI void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2)
{
    rect((GLfloat)x1, (GLfloat)y1, (GLfloat)x2, (GLfloat)y2);
}
GLAPI void GLAPIENTRY glRectfv(const GLfloat *v1, const GLfloat *v2)
{
    if (v1 && v2) rect(v1[0], v1[1], v2[0], v2[1]);
}
GLAPI void GLAPIENTRY glRectdv(const GLdouble *v1, const GLdouble *v2)
{
    if (v1 && v2) rect((GLfloat)v1[0], (GLfloat)v1[1], (GLfloat)v2[0], (GLfloat)v2[1]);
}
GLAPI void GLAPIENTRY glRectiv(const GLint *v1, const GLint *v2)
{
    if (v1 && v2) rect((GLfloat)v1[0], (GLfloat)v1[1], (GLfloat)v2[0], (GLfloat)v2[1]);
}
GLAPI void GLAPIENTRY glRectsv(const GLshort *v1, const GLshort *v2)
{
    if (v1 && v2) rect((GLfloat)v1[0], (GLfloat)v1[1], (GLfloat)v2[0], (GLfloat)v2[1]);
}
