/*
 * immediate.c — glBegin/glEnd and the immediate buffer.  glVertex latches the current attributes
 * into a new vertex; glEnd closes the block and merges it with the previous one when Mesa's vbo
 * would (same independent primitive type, back to back).  Nothing is drawn until a state change,
 * glFlush/glFinish or a read needs the pixels (FLUSH_VERTICES).
 */
#include "context/context.h"
#include "vertex/draw.h"
#include "vertex/attrib_convert.h"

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
        if (!im->inside) {
            im->count = 0;
            im->per_vertex_attribs = 0;
            lighting_batch_done(ctx);
        }
        return;
    }
    ctx->draw.indexed = im->from_list;   /* display lists play back as indexed draws */
    ctx->draw.uniform_attribs = ATTRIB_ALL & ~im->per_vertex_attribs;
    draw_prims(ctx, im->verts, im->count, im->prims, im->prim_count);
    ctx->draw.indexed = false;
    attrib_stack_flush_current(ctx);   /* Mesa's vbo flush copies the current values too */
    im->per_vertex_attribs = 0;
    im->prim_count = 0;
    im->count = 0;
    lighting_batch_done(ctx);
}

void immediate_attrib_set(struct gl_context *ctx, unsigned attrib)
{
    struct immediate *im = &ctx->immediate;
    if (im->per_vertex_attribs & attrib)
        return;
    if (im->inside) {
        immediate_flush_completed(ctx);
        im->per_vertex_attribs |= attrib;
    } else if (im->count > 0) {
        immediate_flush(ctx);
        im->per_vertex_attribs |= attrib;
    }
}

void immediate_flush_completed(struct gl_context *ctx)
{
    struct immediate *im = &ctx->immediate;
    if (!im->inside)
        return;
    /* Mesa's vbo_exec_wrap_buffers: the open block's complete primitives go into the draw too and only
     * the unfinished tail is carried over.  Done here for the independent primitive types; a strip,
     * fan, loop or polygon is carried over whole (Mesa would split it: not modelled). */
    struct immediate_prim open = im->prims[im->prim_count];
    const int n_open = im->count - open.start;
    int keep;
    switch (open.mode) {
    case GL_POINTS:    keep = 0; break;
    case GL_LINES:     keep = n_open % 2; break;
    case GL_TRIANGLES: keep = n_open % 3; break;
    case GL_QUADS:     keep = n_open % 4; break;
    default:           keep = n_open; break;
    }
    const int done = n_open - keep;
    int prims = im->prim_count;
    if (done > 0) {
        im->prims[prims].count = done;
        prims++;
    }
    if (prims == 0)
        return;
    ctx->draw.uniform_attribs = ATTRIB_ALL & ~im->per_vertex_attribs;
    draw_prims(ctx, im->verts, open.start + done, im->prims, prims);
    memmove(im->verts, im->verts + open.start + done, (size_t)keep * sizeof(*im->verts));
    im->count = keep;
    open.start = 0;
    open.count = 0;
    im->prims[0] = open;
    im->prim_count = 0;
}

void immediate_fill_vertex(struct vertex *v, const struct current_attribs *cur, const GLfloat pos[4])
{
    memcpy(v->obj, pos, sizeof(v->obj));
    memcpy(v->color, cur->color, sizeof(v->color));
    memcpy(v->secondary_color, cur->secondary_color, sizeof(v->secondary_color));
    memcpy(v->normal, cur->normal, sizeof(v->normal));
    memcpy(v->texcoord, cur->texcoord, sizeof(v->texcoord));
    v->fog_coord = cur->fog_coord;
    v->edge_flag = cur->edge_flag;
}

void immediate_emit_vertex(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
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
    const GLfloat pos[4] = { x, y, z, w };
    immediate_fill_vertex(&im->verts[im->count], &ctx->current, pos);
    im->verts[im->count++].material_snapshot = ctx->lighting.current_snapshot;
}

/* ---- glVertex ---------------------------------------------------------------------------- */

#define VERTEX_FAMILY(suffix, type)                                                                   \
    GLAPI void GLAPIENTRY glVertex2##suffix(type x, type y)                                           \
    { GET_CONTEXT(ctx); immediate_emit_vertex(ctx, (GLfloat)x, (GLfloat)y, 0.0f, 1.0f); }                       \
    GLAPI void GLAPIENTRY glVertex3##suffix(type x, type y, type z)                                   \
    { GET_CONTEXT(ctx); immediate_emit_vertex(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, 1.0f); }                 \
    GLAPI void GLAPIENTRY glVertex4##suffix(type x, type y, type z, type w)                           \
    { GET_CONTEXT(ctx); immediate_emit_vertex(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, (GLfloat)w); }           \
    GLAPI void GLAPIENTRY glVertex2##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); }          \
    GLAPI void GLAPIENTRY glVertex3##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); } \
    GLAPI void GLAPIENTRY glVertex4##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); }

VERTEX_FAMILY(s, GLshort)
VERTEX_FAMILY(i, GLint)
VERTEX_FAMILY(f, GLfloat)
VERTEX_FAMILY(d, GLdouble)

/* ---- glColor ----------------------------------------------------------------------------- */

static void set_color(struct gl_context *ctx, GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    immediate_attrib_set(ctx, ATTRIB_COLOR0);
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
