/*
 * normal_fogcoord.c — glNormal3* and glFogCoord*: the current normal and fog coordinate, latched by
 * glVertex.  Integer normals map to [-1, 1] with Mesa's BYTE/SHORT/INT_TO_FLOAT (attrib_convert.h),
 * the same expressions as signed colours.  Both are allowed between glBegin and glEnd.
 */
#include "context/context.h"
#include "vertex/attrib_convert.h"

static void set_normal(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    immediate_attrib_set(ctx, ATTRIB_NORMAL);
    ctx->current.normal[0] = x;
    ctx->current.normal[1] = y;
    ctx->current.normal[2] = z;
}

#define NORMAL_FAMILY(suffix, type, conv)                                                              \
    GLAPI void GLAPIENTRY glNormal3##suffix(type x, type y, type z)                                    \
    { GET_CONTEXT(ctx); set_normal(ctx, conv(x), conv(y), conv(z)); }                                  \
    GLAPI void GLAPIENTRY glNormal3##suffix##v(const type *v)                                          \
    { GET_CONTEXT(ctx); if (v) set_normal(ctx, conv(v[0]), conv(v[1]), conv(v[2])); }

NORMAL_FAMILY(b, GLbyte, b_to_float)
NORMAL_FAMILY(s, GLshort, s_to_float)
NORMAL_FAMILY(i, GLint, i_to_float)
NORMAL_FAMILY(f, GLfloat, f_to_float)
NORMAL_FAMILY(d, GLdouble, d_to_float)

GLAPI void GLAPIENTRY glFogCoordf(GLfloat c) { GET_CONTEXT(ctx); ctx->current.fog_coord = c; }
GLAPI void GLAPIENTRY glFogCoordd(GLdouble c) { GET_CONTEXT(ctx); ctx->current.fog_coord = (GLfloat)c; }
GLAPI void GLAPIENTRY glFogCoordfv(const GLfloat *c) { GET_CONTEXT(ctx); if (c) ctx->current.fog_coord = c[0]; }
GLAPI void GLAPIENTRY glFogCoorddv(const GLdouble *c) { GET_CONTEXT(ctx); if (c) ctx->current.fog_coord = (GLfloat)c[0]; }
