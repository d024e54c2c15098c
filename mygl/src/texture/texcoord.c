/*
 * texcoord.c — glTexCoord and glMultiTexCoord in every form, writing the current texture
 * coordinates of a unit (missing t, r default to 0 and q to 1).  Like Mesa's vbo module,
 * glMultiTexCoord takes the unit from the low three bits of `target` and raises no error.
 */
#include "context/context.h"

static void set_texcoord(struct gl_context *ctx, int unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    GLfloat *tc = ctx->current.texcoord[unit];
    tc[0] = s;
    tc[1] = t;
    tc[2] = r;
    tc[3] = q;
}

#define UNIT_OF(target) ((int)((target) & 7u))

#define TEXCOORD_FAMILY(suffix, type)                                                                       \
    GLAPI void GLAPIENTRY glTexCoord1##suffix(type s)                                                       \
    { GET_CONTEXT(ctx); set_texcoord(ctx, 0, (GLfloat)s, 0.0f, 0.0f, 1.0f); }                               \
    GLAPI void GLAPIENTRY glTexCoord2##suffix(type s, type t)                                               \
    { GET_CONTEXT(ctx); set_texcoord(ctx, 0, (GLfloat)s, (GLfloat)t, 0.0f, 1.0f); }                         \
    GLAPI void GLAPIENTRY glTexCoord3##suffix(type s, type t, type r)                                       \
    { GET_CONTEXT(ctx); set_texcoord(ctx, 0, (GLfloat)s, (GLfloat)t, (GLfloat)r, 1.0f); }                   \
    GLAPI void GLAPIENTRY glTexCoord4##suffix(type s, type t, type r, type q)                               \
    { GET_CONTEXT(ctx); set_texcoord(ctx, 0, (GLfloat)s, (GLfloat)t, (GLfloat)r, (GLfloat)q); }             \
    GLAPI void GLAPIENTRY glTexCoord1##suffix##v(const type *v)                                             \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, 0, (GLfloat)v[0], 0.0f, 0.0f, 1.0f); }                     \
    GLAPI void GLAPIENTRY glTexCoord2##suffix##v(const type *v)                                             \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, 0, (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); }            \
    GLAPI void GLAPIENTRY glTexCoord3##suffix##v(const type *v)                                             \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, 0, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); }   \
    GLAPI void GLAPIENTRY glTexCoord4##suffix##v(const type *v)                                             \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, 0, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); } \
    GLAPI void GLAPIENTRY glMultiTexCoord1##suffix(GLenum target, type s)                                   \
    { GET_CONTEXT(ctx); set_texcoord(ctx, UNIT_OF(target), (GLfloat)s, 0.0f, 0.0f, 1.0f); }                 \
    GLAPI void GLAPIENTRY glMultiTexCoord2##suffix(GLenum target, type s, type t)                           \
    { GET_CONTEXT(ctx); set_texcoord(ctx, UNIT_OF(target), (GLfloat)s, (GLfloat)t, 0.0f, 1.0f); }           \
    GLAPI void GLAPIENTRY glMultiTexCoord3##suffix(GLenum target, type s, type t, type r)                   \
    { GET_CONTEXT(ctx); set_texcoord(ctx, UNIT_OF(target), (GLfloat)s, (GLfloat)t, (GLfloat)r, 1.0f); }     \
    GLAPI void GLAPIENTRY glMultiTexCoord4##suffix(GLenum target, type s, type t, type r, type q)           \
    { GET_CONTEXT(ctx); set_texcoord(ctx, UNIT_OF(target), (GLfloat)s, (GLfloat)t, (GLfloat)r, (GLfloat)q); } \
    GLAPI void GLAPIENTRY glMultiTexCoord1##suffix##v(GLenum target, const type *v)                         \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, UNIT_OF(target), (GLfloat)v[0], 0.0f, 0.0f, 1.0f); }       \
    GLAPI void GLAPIENTRY glMultiTexCoord2##suffix##v(GLenum target, const type *v)                         \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, UNIT_OF(target), (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glMultiTexCoord3##suffix##v(GLenum target, const type *v)                         \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, UNIT_OF(target), (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); } \
    GLAPI void GLAPIENTRY glMultiTexCoord4##suffix##v(GLenum target, const type *v)                         \
    { GET_CONTEXT(ctx); if (v) set_texcoord(ctx, UNIT_OF(target), (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); }

TEXCOORD_FAMILY(s, GLshort)
TEXCOORD_FAMILY(i, GLint)
TEXCOORD_FAMILY(f, GLfloat)
TEXCOORD_FAMILY(d, GLdouble)
