/*
 * immediate.c — glBegin/glEnd and the immediate buffer.  glVertex latches the current attributes
 * into a new vertex; glEnd closes the block and merges it with the previous one when Mesa's vbo
 * would (same independent primitive type, back to back).  Nothing is drawn until a state change,
 * glFlush/glFinish or a read needs the pixels (FLUSH_VERTICES).
 */
#include "context/context.h"
#include "vertex/draw.h"
#include "vertex/attrib_convert.h"
#include "rasterize/polygon_offset.h"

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

/* Room for `n` vertices in the immediate buffer (GL_OUT_OF_MEMORY and false if there is none). */
static bool ensure_capacity(struct gl_context *ctx, int n)
{
    struct immediate *im = &ctx->immediate;
    if (n <= im->capacity)
        return true;
    int cap = im->capacity ? im->capacity : 1024;
    while (cap < n)
        cap *= 2;
    struct vertex *v = realloc(im->verts, (size_t)cap * sizeof(*v));
    if (!v) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return false;
    }
    im->verts = v;
    im->capacity = cap;
    return true;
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
    if (im->pos_size > 0)
        im->per_vertex_attribs |= im->format_pending;
    im->format_pending = 0;
    im->inside = true;
    im->mode = mode;
    im->prims[im->prim_count].mode = mode;
    im->prims[im->prim_count].start = im->count;
    im->prims[im->prim_count].count = 0;
    im->prims[im->prim_count].continued = false;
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
    if (p->mode == GL_LINE_LOOP && p->continued) {
        /* The last section of a wrapped loop (Mesa's glEnd): its first vertex, the loop's first,
         * goes to the end too and the section is drawn as a strip from its second vertex. */
        if (ensure_capacity(ctx, im->count + 1)) {
            im->verts[im->count++] = im->verts[p->start];
            p->start++;
            p->mode = GL_LINE_STRIP;
        }
    }
    /* An empty block stays in Mesa's primitive list while vertices are pending (it only disappears
     * when the buffer wraps with none pending), and the draw it is part of skips it, or more: see
     * draw_prims. */
    if (p->count == 0 && ((im->count == 0 && im->stray == 0) || im->from_list))
        return;
    /* Mesa's vbo_try_prim_conversion (measured: a 3-vertex strip or fan after an empty block of
     * its mode is drawn, a 4-vertex one is not; a 2-vertex line strip likewise, a line loop never). */
    if ((p->mode == GL_TRIANGLE_STRIP || p->mode == GL_TRIANGLE_FAN) && p->count == 3)
        p->mode = GL_TRIANGLES;
    else if (p->mode == GL_LINE_STRIP && p->count == 2)
        p->mode = GL_LINES;
    if (im->prim_count > 0 && can_merge(&im->prims[im->prim_count - 1], p))
        im->prims[im->prim_count - 1].count += p->count;
    else
        im->prim_count++;
}

void immediate_flush(struct gl_context *ctx)
{
    struct immediate *im = &ctx->immediate;
    if (im->prim_count == 0 || im->inside) {
        /* FLUSH_VERTICES skips the call when these are already reset (context.h, immediate_flush_is_noop). */
        if (!im->inside) {
            im->count = 0;
            im->per_vertex_attribs = 0;
            im->pos_size = 0;
            im->stray = 0;
            im->format_pending = 0;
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
    im->pos_size = 0;
    im->stray = 0;
    im->format_pending = 0;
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
    } else if (im->count == 0) {
        im->format_pending |= attrib;
    } else {
        const int pos_size = im->pos_size;   /* Mesa's format only grows here */
        immediate_flush(ctx);
        im->pos_size = pos_size;
        im->per_vertex_attribs |= attrib;
    }
}

/* Which vertices of an open block of `n` Mesa's vbo_copy_vertices carries into the next buffer when
 * the buffer wraps (their indices into `carry`, returned count), and how many of the `n` the wrapped
 * draw gets (`*draw_n`).  -1: not modelled. */
static int wrap_carry(GLenum mode, int n, int *draw_n, int carry[3])
{
    int copy;
    *draw_n = n;
    switch (mode) {
    case GL_POINTS:    return 0;
    case GL_LINES:     copy = n % 2; *draw_n = n - copy; break;
    case GL_TRIANGLES: copy = n % 3; *draw_n = n - copy; break;
    case GL_QUADS:     copy = n % 4; *draw_n = n - copy; break;
    case GL_LINE_STRIP:
        copy = n == 0 ? 0 : 1;
        break;
    case GL_LINE_LOOP:   /* (the section drawn is a strip: wrap_open_block) */
    case GL_TRIANGLE_FAN:
    case GL_POLYGON:
        /* the first vertex and the last one */
        if (n == 0)
            return 0;
        carry[0] = 0;
        if (n == 1)
            return 1;
        carry[1] = n - 1;
        return 2;
    case GL_TRIANGLE_STRIP:
        /* an even number of triangles is drawn, so the facing of the rest does not change */
        *draw_n = n - n % 2;
        /* fall through */
    case GL_QUAD_STRIP:
        copy = n <= 1 ? n : 2 + n % 2;
        break;
    default:
        return -1;
    }
    for (int k = 0; k < copy; k++)
        carry[k] = n - copy + k;
    return copy;
}

/* Mesa's vbo_exec_wrap_buffers: everything pending is drawn, the open block's vertices so far included,
 * and the open block starts again with the vertices vbo_copy_vertices carries over.  With
 * `split_strips` false a strip, fan, loop or polygon is carried over whole instead (not drawn yet). */
static void wrap_open_block(struct gl_context *ctx, bool split_strips)
{
    struct immediate *im = &ctx->immediate;
    if (!im->inside)
        return;
    struct immediate_prim open = im->prims[im->prim_count];
    const int n_open = im->count - open.start;
    int carry[3], draw_n;
    int n_carry = wrap_carry(open.mode, n_open, &draw_n, carry);
    const bool independent = open.mode == GL_POINTS || open.mode == GL_LINES || open.mode == GL_TRIANGLES ||
                             open.mode == GL_QUADS;
    const bool whole = n_carry < 0 || (!split_strips && !independent);
    if (open.mode == GL_LINE_LOOP && open.continued && n_open > 0) {
        /* A later section of a wrapped loop: Mesa counts it without its first vertex, then carries the
         * first vertex and the one at (count - 1) from the first: the second-to-last, not the last
         * (measured: a loop wrapped twice loses the segment into its second wrap's vertex). */
        const int m = n_open - 1;
        n_carry = m == 0 ? 0 : m == 1 ? 1 : 2;
        carry[0] = 0;
        carry[1] = m - 1;
    }
    if (whole)
        draw_n = 0;
    int prims = im->prim_count;
    if (draw_n > 0) {
        im->prims[prims].count = draw_n;
        if (open.mode == GL_LINE_LOOP && !whole) {
            /* Mesa draws a wrapped loop's sections as strips; a later section leaves out its first
             * vertex (the loop's first, kept for the closing segment). */
            im->prims[prims].mode = GL_LINE_STRIP;
            if (open.continued) {
                im->prims[prims].start++;
                im->prims[prims].count--;
            }
        }
        prims++;
    }
    if (prims == 0)
        return;   /* nothing to draw: the buffer keeps what it has */
    ctx->draw.uniform_attribs = ATTRIB_ALL & ~im->per_vertex_attribs;
    draw_prims(ctx, im->verts, im->count, im->prims, prims);
    im->stray = 0;
    if (whole) {
        n_carry = n_open;
        if (n_open > 0)   /* (an empty block can be all the buffer holds: no array yet) */
            memmove(im->verts, im->verts + open.start, (size_t)n_open * sizeof(*im->verts));
    } else if (n_carry > 0) {
        struct vertex kept[3];
        for (int k = 0; k < n_carry; k++)
            kept[k] = im->verts[open.start + carry[k]];
        memcpy(im->verts, kept, (size_t)n_carry * sizeof(*im->verts));
    }
    im->count = n_carry;
    open.start = 0;
    open.count = 0;
    /* Mesa unsets the begin marker unless every vertex of the section was carried over. */
    if (open.mode == GL_LINE_LOOP && !whole && n_carry != n_open)
        open.continued = true;
    im->prims[0] = open;
    im->prim_count = 0;
}

void immediate_flush_completed(struct gl_context *ctx)
{
    wrap_open_block(ctx, true);
}

void immediate_wrap(struct gl_context *ctx)
{
    wrap_open_block(ctx, true);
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

/* A long block of independent triangles or quads is drawn in chunks of IMMEDIATE_CHUNK vertices (the
 * buffer then stays in the caches: one glBegin of 30 000 vertices would be 10 MB written and read back).
 * Split at a primitive boundary, the draws give the same pixels as one draw: each such primitive is set up
 * on its own, in order, from the same state, and the vertex format (per_vertex_attribs) is the block's so
 * far, as it would be at a wrap for a new attribute.  Only on the plain path: not while recording
 * feedback or selection, replaying a display list, drawing through the polygon pipeline (polygon modes,
 * stipple, smooth or offset variants) or with stray glVertex calls pending. */
enum { IMMEDIATE_CHUNK = 768 };   /* a multiple of 3 and of 4 */

static void immediate_chunk(struct gl_context *ctx)
{
    struct immediate *im = &ctx->immediate;
    const int size = im->mode == GL_TRIANGLES ? 3 : 4;
    const int n_open = im->count - im->prims[im->prim_count].start;
    if (n_open % size != 0 || im->from_list || im->stray != 0 || ctx->feedback.render_mode != GL_RENDER ||
        fragops_needs_pipeline(ctx))
        return;
    wrap_open_block(ctx, true);
}

void immediate_emit_vertex(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    struct immediate *im = &ctx->immediate;
    if (!im->inside)
        return; /* outside Begin/End a glVertex has no effect (GL 1.5, §2.6.3) */
    if (!ensure_capacity(ctx, im->count + 1))
        return;
    const GLfloat pos[4] = { x, y, z, w };
    immediate_fill_vertex(&im->verts[im->count], &ctx->current, pos);
    im->verts[im->count++].material_snapshot = ctx->lighting.current_snapshot;
    if (im->count >= IMMEDIATE_CHUNK && (im->mode == GL_TRIANGLES || im->mode == GL_QUADS))
        immediate_chunk(ctx);
}

void immediate_emit_vertex_sized(struct gl_context *ctx, int size, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    struct immediate *im = &ctx->immediate;
    if (!im->inside) {
        /* Outside glBegin/glEnd the vertex reaches no primitive, but Mesa's vbo still takes it into
         * its buffer and vertex format (measured: then glBegin(GL_POLYGON); glEnd(); and a polygon
         * of fewer components: the polygon is not drawn, see draw_prims). */
        if (!im->from_list) {
            im->pos_size = size > im->pos_size ? size : im->pos_size;
            im->stray++;
        }
        return;
    }
    /* Mesa's vbo grows its vertex format when a glVertex has more components than the batch's
     * position so far, and wraps the buffer to do it: what is pending is drawn, and the open block
     * starts again with the carried-over vertices (measured: a GL_QUAD_STRIP of glVertex3f with one
     * glVertex4f is drawn as two draws).  Display lists replay through their own path. */
    if (!im->from_list && size > im->pos_size) {
        if (im->pos_size > 0)
            immediate_wrap(ctx);
        im->pos_size = size;
    }
    immediate_emit_vertex(ctx, x, y, z, w);
}

/* ---- glVertex ---------------------------------------------------------------------------- */

#define VERTEX_FAMILY(suffix, type)                                                                   \
    GLAPI void GLAPIENTRY glVertex2##suffix(type x, type y)                                           \
    { GET_CONTEXT(ctx); immediate_emit_vertex_sized(ctx, 2, (GLfloat)x, (GLfloat)y, 0.0f, 1.0f); }              \
    GLAPI void GLAPIENTRY glVertex3##suffix(type x, type y, type z)                                   \
    { GET_CONTEXT(ctx); immediate_emit_vertex_sized(ctx, 3, (GLfloat)x, (GLfloat)y, (GLfloat)z, 1.0f); }        \
    GLAPI void GLAPIENTRY glVertex4##suffix(type x, type y, type z, type w)                           \
    { GET_CONTEXT(ctx); immediate_emit_vertex_sized(ctx, 4, (GLfloat)x, (GLfloat)y, (GLfloat)z, (GLfloat)w); }  \
    GLAPI void GLAPIENTRY glVertex2##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex_sized(ctx, 2, (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glVertex3##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex_sized(ctx, 3, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); } \
    GLAPI void GLAPIENTRY glVertex4##suffix##v(const type *v)                                         \
    { GET_CONTEXT(ctx); if (v) immediate_emit_vertex_sized(ctx, 4, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); }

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
