/*
 * immediate.c — glBegin/glEnd and the immediate buffer.  glVertex latches the current attributes
 * into a new vertex; glEnd closes the block and merges it with the previous one when Mesa's vbo
 * would (same independent primitive type, back to back).  Nothing is drawn until a state change,
 * glFlush/glFinish or a read needs the pixels (FLUSH_VERTICES).
 */
#include "context/context.h"
#include "vertex/draw.h"

#include <stdlib.h>
#include <string.h>

void immediate_init(struct immediate *im)
{
    memset(im, 0, sizeof(*im));
}

void immediate_free(struct immediate *im)
{
    free(im->verts);
    im->verts = NULL;
    im->count = im->capacity = 0;
}

static bool valid_mode(GLenum mode)
{
    return mode <= GL_POLYGON;   /* GL_POINTS (0) .. GL_POLYGON (9) */
}

GLAPI void GLAPIENTRY glBegin(GLenum mode)
{
    GET_CONTEXT(ctx);
    struct immediate *im = &ctx->immediate;
    if (im->inside) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!valid_mode(mode)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (im->prim_count == IMMEDIATE_MAX_PRIMS)
        immediate_flush(ctx);
    im->inside = true;
    im->mode = mode;
    im->prims[im->prim_count].mode = mode;
    im->prims[im->prim_count].start = im->count;
    im->prims[im->prim_count].count = 0;
}

/* Mesa's vbo merges adjacent draws of the same mode for the primitive types whose vertices stand
 * alone (points, lines, triangles, quads), when both blocks are complete. */
static bool can_merge(const struct immediate_prim *a, const struct immediate_prim *b)
{
    if (a->mode != b->mode || a->start + a->count != b->start)
        return false;
    switch (a->mode) {
    case GL_POINTS:    return true;
    case GL_LINES:     return a->count % 2 == 0 && b->count % 2 == 0;
    case GL_TRIANGLES: return a->count % 3 == 0 && b->count % 3 == 0;
    case GL_QUADS:     return a->count % 4 == 0 && b->count % 4 == 0;
    default:           return false;
    }
}

GLAPI void GLAPIENTRY glEnd(void)
{
    GET_CONTEXT(ctx);
    struct immediate *im = &ctx->immediate;
    if (!im->inside) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    im->inside = false;
    struct immediate_prim *p = &im->prims[im->prim_count];
    p->count = im->count - p->start;
    if (p->count == 0)
        return;
    if (im->prim_count > 0 && can_merge(&im->prims[im->prim_count - 1], p))
        im->prims[im->prim_count - 1].count += p->count;
    else
        im->prim_count++;
}

void immediate_flush(struct gl_context *ctx)
{
    struct immediate *im = &ctx->immediate;
    if (im->prim_count == 0 || im->inside) {
        if (!im->inside)
            im->count = 0;
        return;
    }
    draw_prims(ctx, im->verts, im->count, im->prims, im->prim_count);
    im->prim_count = 0;
    im->count = 0;
}

/* Append a vertex with the current attributes (only meaningful inside glBegin/glEnd). */
static void emit_vertex(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    struct immediate *im = &ctx->immediate;
    if (!im->inside)
        return; /* outside Begin/End a glVertex has no effect (GL 1.5, §2.6.3) */
    if (im->count == im->capacity) {
        const int cap = im->capacity ? im->capacity * 2 : 1024;
        struct vertex *v = realloc(im->verts, (size_t)cap * sizeof(*v));
        if (!v) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        im->verts = v;
        im->capacity = cap;
    }
    struct vertex *v = &im->verts[im->count++];
    const struct current_attribs *cur = &ctx->current;
    v->obj[0] = x;
    v->obj[1] = y;
    v->obj[2] = z;
    v->obj[3] = w;
    memcpy(v->color, cur->color, sizeof(v->color));
    memcpy(v->secondary_color, cur->secondary_color, sizeof(v->secondary_color));
    memcpy(v->normal, cur->normal, sizeof(v->normal));
    memcpy(v->texcoord, cur->texcoord, sizeof(v->texcoord));
    v->fog_coord = cur->fog_coord;
    v->edge_flag = cur->edge_flag;
}

/* ---- glVertex ---------------------------------------------------------------------------- */

#define VERTEX_FAMILY(suffix, type)                                                                   \
    GLAPI void GLAPIENTRY glVertex2##suffix(type x, type y)                                           \
    { GET_CONTEXT(ctx); emit_vertex(ctx, (GLfloat)x, (GLfloat)y, 0.0f, 1.0f); }                       \
    GLAPI void GLAPIENTRY glVertex3##suffix(type x, type y, type z)                                   \
    { GET_CONTEXT(ctx); emit_vertex(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, 1.0f); }                 \
    GLAPI void GLAPIENTRY glVertex4##suffix(type x, type y, type z, type w)                           \
    { GET_CONTEXT(ctx); emit_vertex(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, (GLfloat)w); }           \
    GLAPI void GLAPIENTRY glVertex2##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); }          \
    GLAPI void GLAPIENTRY glVertex3##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); } \
    GLAPI void GLAPIENTRY glVertex4##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); }

VERTEX_FAMILY(s, GLshort)
VERTEX_FAMILY(i, GLint)
VERTEX_FAMILY(f, GLfloat)
VERTEX_FAMILY(d, GLdouble)

/* ---- glColor ----------------------------------------------------------------------------- */

/* Integer colour components map to [0,1] (unsigned) or [-1,1] (signed) with Mesa's exact
 * expressions (main/macros.h), confirmed against OSMesa for every ubyte/byte value and samples of the
 * others: unsigned byte divides by 255 (Mesa's table), signed types use (2c + 1) / (2^b - 1), and the
 * 32-bit ones go through a double constant. */
static inline GLfloat ub_to_float(GLubyte c) { return (GLfloat)c / 255.0f; }
static inline GLfloat us_to_float(GLushort c) { return (GLfloat)c * (1.0f / 65535.0f); }
static inline GLfloat ui_to_float(GLuint c) { return (GLfloat)(c * (1.0f / 4294967295.0)); }
static inline GLfloat b_to_float(GLbyte c) { return (2.0f * c + 1.0f) * (1.0f / 255.0f); }
static inline GLfloat s_to_float(GLshort c) { return (2.0f * c + 1.0f) * (1.0f / 65535.0f); }
static inline GLfloat i_to_float(GLint c) { return (GLfloat)((2.0f * c + 1.0f) * (1.0f / 4294967294.0)); }
static inline GLfloat f_to_float(GLfloat c) { return c; }
static inline GLfloat d_to_float(GLdouble c) { return (GLfloat)c; }

static void set_color(struct gl_context *ctx, GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    ctx->current.color[0] = r;
    ctx->current.color[1] = g;
    ctx->current.color[2] = b;
    ctx->current.color[3] = a;
}

#define COLOR_FAMILY(suffix, type, conv, one)                                                          \
    GLAPI void GLAPIENTRY glColor3##suffix(type r, type g, type b)                                     \
    { GET_CONTEXT(ctx); set_color(ctx, conv(r), conv(g), conv(b), 1.0f); }                            \
    GLAPI void GLAPIENTRY glColor4##suffix(type r, type g, type b, type a)                             \
    { GET_CONTEXT(ctx); set_color(ctx, conv(r), conv(g), conv(b), conv(a)); }                          \
    GLAPI void GLAPIENTRY glColor3##suffix##v(const type *v)                                           \
    { GET_CONTEXT(ctx); if (v) set_color(ctx, conv(v[0]), conv(v[1]), conv(v[2]), 1.0f); }            \
    GLAPI void GLAPIENTRY glColor4##suffix##v(const type *v)                                           \
    { GET_CONTEXT(ctx); if (v) set_color(ctx, conv(v[0]), conv(v[1]), conv(v[2]), conv(v[3])); }

COLOR_FAMILY(b, GLbyte, b_to_float, 1)
COLOR_FAMILY(ub, GLubyte, ub_to_float, 1)
COLOR_FAMILY(s, GLshort, s_to_float, 1)
COLOR_FAMILY(us, GLushort, us_to_float, 1)
COLOR_FAMILY(i, GLint, i_to_float, 1)
COLOR_FAMILY(ui, GLuint, ui_to_float, 1)
COLOR_FAMILY(f, GLfloat, f_to_float, 1)
COLOR_FAMILY(d, GLdouble, d_to_float, 1)
