/*
 * arrays.c — vertex arrays: the pointer calls, element fetch and the array draws.  glDrawArrays and
 * glDrawElements build pipeline vertices from the arrays (disabled arrays supply the current values)
 * and draw them as one draw, like Mesa's vbo draw path; glDrawElements is an indexed draw, for which
 * llvmpipe decomposes quads along v1-v3 (llvmpipe-facts §8 item 4).  glArrayElement inside
 * glBegin/glEnd behaves like the matching glColor/glNormal/.../glVertex calls.
 */
#include "vertex/arrays.h"
#include "context/context.h"
#include "vertex/attrib_convert.h"
#include "vertex/draw.h"
#include "dlist/dlist.h"
#include "vertex/buffer_objects.h"

#include <stdlib.h>
#include <string.h>

void arrays_init(struct client_arrays *arrays)
{
    memset(arrays, 0, sizeof(*arrays));
    static const GLint default_size[ARRAY_TEXCOORD0] = { 4, 3, 4, 3, 1, 1, 1 };
    for (int i = 0; i < ARRAY_COUNT; i++) {
        arrays->a[i].size = i < ARRAY_TEXCOORD0 ? default_size[i] : 4;
        arrays->a[i].type = GL_FLOAT;
    }
    arrays->a[ARRAY_EDGE_FLAG].type = GL_UNSIGNED_BYTE;
}

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

static void set_pointer_impl(struct gl_context *ctx, struct client_array *arr, GLint size, GLenum type,
                            GLsizei stride, const GLvoid *ptr)
{
    arr->buffer = ctx->buffers.array_buffer;
    arr->size = size;
    arr->type = type;
    arr->stride = stride;
    arr->pointer = ptr;
}

/* Common checks: Begin/End, stride, and whether `type` is in the allowed list. */
static struct gl_context *pointer_checks(GLsizei stride, GLenum type, const GLenum *allowed, int n)
{
    struct gl_context *ctx = context_current();
    if (!ctx || !context_outside_begin_end(ctx))
        return NULL;
    if (stride < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    for (int i = 0; i < n; i++)
        if (allowed[i] == type)
            return ctx;
    gl_error(ctx, GL_INVALID_ENUM);
    return NULL;
}

#define ALLOWED(...) (const GLenum[]){ __VA_ARGS__ }, (int)(sizeof((const GLenum[]){ __VA_ARGS__ }) / sizeof(GLenum))

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    if (size < 2 || size > 4) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_VERTEX], size, type, stride, ptr);
}

GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_NORMAL], 3, type, stride, ptr);
}

GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT,
        GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    if (size < 3 || size > 4) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_COLOR], size, type, stride, ptr);
}

GLAPI void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT,
        GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    if (size != 3) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_SECONDARY_COLOR], size, type, stride, ptr);
}

GLAPI void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_FOG_COORD], 1, type, stride, ptr);
}

GLAPI void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    FLUSH_VERTICES(ctx);
    /* Colour index values are kept as state; an RGBA context has no use for them when drawing. */
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_INDEX], 1, type, stride, ptr);
}

GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, GL_UNSIGNED_BYTE, ALLOWED(GL_UNSIGNED_BYTE));
    if (!ctx)
        return;
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_EDGE_FLAG], 1, GL_UNSIGNED_BYTE, stride, ptr);
}

GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *ptr)
{
    struct gl_context *ctx = pointer_checks(stride, type, ALLOWED(GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE));
    if (!ctx)
        return;
    if (size < 1 || size > 4) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    FLUSH_VERTICES(ctx);
    set_pointer_impl(ctx, &ctx->arrays.a[ARRAY_TEXCOORD0 + ctx->arrays.client_active_texture], size, type, stride, ptr);
}

GLAPI void GLAPIENTRY glClientActiveTexture(GLenum texture)
{
    GET_CONTEXT(ctx);
    if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + MYGL_MAX_TEXTURE_UNITS) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->arrays.client_active_texture = (GLint)(texture - GL_TEXTURE0);
}

/* ---- element fetch ----------------------------------------------------------------------- */

/* The inputs no enabled array supplies: they come from the current values, as uniforms. */
static unsigned arrays_uniform_attribs(const struct gl_context *ctx)
{
    const struct client_array *a = ctx->arrays.a;
    unsigned per_vertex = 0;
    if (a[ARRAY_COLOR].enabled) per_vertex |= ATTRIB_COLOR0;
    if (a[ARRAY_SECONDARY_COLOR].enabled) per_vertex |= ATTRIB_COLOR1;
    if (a[ARRAY_NORMAL].enabled) per_vertex |= ATTRIB_NORMAL;
    if (a[ARRAY_FOG_COORD].enabled) per_vertex |= ATTRIB_FOG;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++)
        if (a[ARRAY_TEXCOORD0 + u].enabled)
            per_vertex |= ATTRIB_TEX0 << u;
    return ATTRIB_ALL & ~per_vertex;
}

/* Every enabled array has data to read: a buffer object, or a non-NULL client pointer.  (Mesa reads
 * address 0 and crashes; mygl refuses the draw with GL_INVALID_OPERATION.) */
static bool arrays_pointers_valid(const struct gl_context *ctx)
{
    for (int i = 0; i < ARRAY_COUNT; i++) {
        const struct client_array *a = &ctx->arrays.a[i];
        if (a->enabled && i != ARRAY_INDEX && !a->buffer && !a->pointer)
            return false;
    }
    return true;
}

void arrays_resolve(struct gl_context *ctx)
{
    for (int i = 0; i < ARRAY_COUNT; i++) {
        struct client_array *a = &ctx->arrays.a[i];
        a->base = a->enabled ? buffers_resolve(ctx, a->buffer, a->pointer) : NULL;
    }
}

/* The element's bytes, or NULL when there are none to read: no pointer, or (for a buffer object)
 * an element outside the buffer — never a read out of bounds of memory the GL owns. */
static const GLubyte *element_address(const struct gl_context *ctx, const struct client_array *arr, GLint index)
{
    if (!arr->base || index < 0)
        return NULL;
    const int elem = arr->size * type_bytes(arr->type);
    const size_t stride = arr->stride ? (size_t)arr->stride : (size_t)elem;
    const size_t offset = (size_t)index * stride;
    if (arr->buffer) {
        const struct buffer_object *o = buffers_lookup((struct buffer_state *)&ctx->buffers, arr->buffer);
        if (!o)
            return NULL;
        const size_t start = (size_t)(arr->base - o->data);
        if (start + offset + (size_t)elem > (size_t)o->size)
            return NULL;
    }
    return arr->base + offset;
}

/* Read `n` components as float; `normalized` applies the integer colour/normal mapping. */
static void read_components(const struct gl_context *ctx, const struct client_array *arr, GLint index, int n,
                            bool normalized, GLfloat *out)
{
    const GLubyte *p = element_address(ctx, arr, index);
    if (!p)
        return;   /* nothing readable: the values stay as they were */
    for (int c = 0; c < n; c++) {
        GLfloat v = 0.0f;
        switch (arr->type) {
        case GL_BYTE: { GLbyte t; memcpy(&t, p + c, 1); v = normalized ? b_to_float(t) : (GLfloat)t; break; }
        case GL_UNSIGNED_BYTE: v = normalized ? ub_to_float(p[c]) : (GLfloat)p[c]; break;
        case GL_SHORT: { GLshort t; memcpy(&t, p + 2 * c, 2); v = normalized ? s_to_float(t) : (GLfloat)t; break; }
        case GL_UNSIGNED_SHORT: { GLushort t; memcpy(&t, p + 2 * c, 2); v = normalized ? us_to_float(t) : (GLfloat)t; break; }
        case GL_INT: { GLint t; memcpy(&t, p + 4 * c, 4); v = normalized ? i_to_float(t) : (GLfloat)t; break; }
        case GL_UNSIGNED_INT: { GLuint t; memcpy(&t, p + 4 * c, 4); v = normalized ? ui_to_float(t) : (GLfloat)t; break; }
        case GL_FLOAT: memcpy(&v, p + 4 * c, 4); break;
        case GL_DOUBLE: { GLdouble t; memcpy(&t, p + 8 * c, 8); v = (GLfloat)t; break; }
        default: break;
        }
        out[c] = v;
    }
}

/* The attribute values of element `index` (current values where an array is disabled). */
void arrays_fetch(const struct gl_context *ctx, GLint index, struct current_attribs *cur, GLfloat pos[4])
{
    const struct client_arrays *ar = &ctx->arrays;
    *cur = ctx->current;
    const struct client_array *a;
    a = &ar->a[ARRAY_COLOR];
    if (a->enabled) {
        GLfloat c[4] = { 0, 0, 0, 1 };
        read_components(ctx, a, index, a->size, true, c);
        memcpy(cur->color, c, sizeof(c));
    }
    a = &ar->a[ARRAY_SECONDARY_COLOR];
    if (a->enabled)
        read_components(ctx, a, index, 3, true, cur->secondary_color);
    a = &ar->a[ARRAY_NORMAL];
    if (a->enabled)
        read_components(ctx, a, index, 3, true, cur->normal);
    a = &ar->a[ARRAY_FOG_COORD];
    if (a->enabled)
        read_components(ctx, a, index, 1, false, &cur->fog_coord);
    a = &ar->a[ARRAY_EDGE_FLAG];
    if (a->enabled) {
        const GLubyte *e = element_address(ctx, a, index);
        if (e)
            cur->edge_flag = *e ? GL_TRUE : GL_FALSE;
    }
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        a = &ar->a[ARRAY_TEXCOORD0 + u];
        if (a->enabled) {
            GLfloat t[4] = { 0, 0, 0, 1 };
            read_components(ctx, a, index, a->size, false, t);
            memcpy(cur->texcoord[u], t, sizeof(t));
        }
    }
    a = &ar->a[ARRAY_VERTEX];
    pos[0] = pos[1] = pos[2] = 0.0f;
    pos[3] = 1.0f;
    read_components(ctx, a, index, a->size, false, pos);
}

GLAPI void GLAPIENTRY glArrayElement(GLint i)
{
    GET_CONTEXT(ctx);
    if (i < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->dlist.compiling) {
        /* Compiled as the vertex it produces (GL 1.5 §5.4). */
        dlist_compile_array_draw(ctx, (GLenum)-1, 1, NULL, i);
        if (ctx->dlist.mode == GL_COMPILE)
            return;
    }
    GLfloat pos[4];
    struct current_attribs cur;
    arrays_resolve(ctx);
    arrays_fetch(ctx, i, &cur, pos);
    ctx->current = cur;
    if (ctx->arrays.a[ARRAY_VERTEX].enabled)
        immediate_emit_vertex(ctx, pos[0], pos[1], pos[2], pos[3]);
}

/* ---- array draws --------------------------------------------------------------------------- */

static bool valid_mode(GLenum mode)
{
    return mode <= GL_POLYGON;
}

/* Build the vertices of elements first..first+count-1 (or indices[]) and draw them as one draw. */
static void draw_elements_common(struct gl_context *ctx, GLenum mode, GLsizei count, const GLuint *indices,
                                 GLint first)
{
    if (count == 0 || !ctx->arrays.a[ARRAY_VERTEX].enabled)
        return;
    if (!arrays_pointers_valid(ctx)) {
        gl_error(ctx, GL_INVALID_OPERATION);   /* an enabled client array has a NULL pointer */
        return;
    }
    if (ctx->dlist.compiling) {
        /* Array draws are compiled as the vertices they produce (GL 1.5 §5.4). */
        dlist_compile_array_draw(ctx, mode, count, indices, first);
        if (ctx->dlist.mode == GL_COMPILE)
            return;
    }
    FLUSH_VERTICES(ctx);
    arrays_resolve(ctx);
    struct vertex *verts = malloc((size_t)count * sizeof(*verts));
    if (!verts) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (GLsizei k = 0; k < count; k++) {
        const GLint index = indices ? (GLint)indices[k] : first + k;
        struct current_attribs cur;
        GLfloat pos[4];
        arrays_fetch(ctx, index, &cur, pos);
        immediate_fill_vertex(&verts[k], &cur, pos);
    }
    const struct immediate_prim prim = { mode, 0, count, false };
    ctx->draw.indexed = indices != NULL;
    ctx->draw.uniform_attribs = arrays_uniform_attribs(ctx);
    draw_prims(ctx, verts, count, &prim, 1);
    ctx->draw.indexed = false;
    free(verts);
}

GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Mesa checks the counts before the mode. */
    if (count < 0 || first < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!valid_mode(mode)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    draw_elements_common(ctx, mode, count, NULL, first);
}

/* Indices of any allowed type, widened to GLuint. */
static GLuint *widen_indices(struct gl_context *ctx, GLsizei count, GLenum type, const GLvoid *indices)
{
    GLuint *out = malloc((size_t)(count ? count : 1) * sizeof(GLuint));
    if (!out) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return NULL;
    }
    for (GLsizei i = 0; i < count; i++) {
        switch (type) {
        case GL_UNSIGNED_BYTE: out[i] = ((const GLubyte *)indices)[i]; break;
        case GL_UNSIGNED_SHORT: { GLushort t; memcpy(&t, (const GLubyte *)indices + 2 * i, 2); out[i] = t; break; }
        default: memcpy(&out[i], (const GLubyte *)indices + 4 * i, 4); break;
        }
    }
    return out;
}

static void draw_elements(struct gl_context *ctx, GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    /* Mesa checks the count before the mode and the index type. */
    if (count < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!valid_mode(mode) || (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (count == 0)
        return;
    /* With an element array buffer bound, `indices` is an offset into it. */
    const size_t index_bytes = (size_t)count * (type == GL_UNSIGNED_BYTE ? 1u : type == GL_UNSIGNED_SHORT ? 2u : 4u);
    const GLuint ebo = ctx->buffers.element_array_buffer;
    if (ebo) {
        const struct buffer_object *o = buffers_lookup(&ctx->buffers, ebo);
        if (!o || o->mapped || (uintptr_t)indices + index_bytes > (uintptr_t)o->size) {
            gl_error(ctx, GL_INVALID_OPERATION);
            return;
        }
    }
    indices = buffers_resolve(ctx, ebo, indices);
    if (!indices)
        return;
    GLuint *idx = widen_indices(ctx, count, type, indices);
    if (!idx)
        return;
    draw_elements_common(ctx, mode, count, idx, 0);
    free(idx);
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    draw_elements(ctx, mode, count, type, indices);
}

GLAPI void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                          const GLvoid *indices)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (end < start) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    draw_elements(ctx, mode, count, type, indices);
}

GLAPI void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei primcount)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (primcount < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!first || !count)
        return;
    for (GLsizei i = 0; i < primcount; i++)
        if (count[i] < 0) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
    if (!valid_mode(mode)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* One multi-draw in llvmpipe, which draws nothing of it when the first count is 0 (measured:
     * counts {0, 4} draw nothing, {4, 0} the four vertices). */
    if (primcount > 0 && count[0] == 0)
        return;
    for (GLsizei i = 0; i < primcount; i++)
        glDrawArrays(mode, first[i], count[i]);
}

GLAPI void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type,
                                          const GLvoid *const *indices, GLsizei primcount)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (primcount < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!count || !indices)
        return;
    for (GLsizei i = 0; i < primcount; i++)
        draw_elements(ctx, mode, count[i], type, indices[i]);
}

/* ---- enables and queries ------------------------------------------------------------------- */

static int array_of_cap(const struct gl_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return ARRAY_VERTEX;
    case GL_NORMAL_ARRAY: return ARRAY_NORMAL;
    case GL_COLOR_ARRAY: return ARRAY_COLOR;
    case GL_SECONDARY_COLOR_ARRAY: return ARRAY_SECONDARY_COLOR;
    case GL_FOG_COORD_ARRAY: return ARRAY_FOG_COORD;
    case GL_INDEX_ARRAY: return ARRAY_INDEX;
    case GL_EDGE_FLAG_ARRAY: return ARRAY_EDGE_FLAG;
    case GL_TEXTURE_COORD_ARRAY: return ARRAY_TEXCOORD0 + ctx->arrays.client_active_texture;
    default: return -1;
    }
}

bool arrays_capability(struct gl_context *ctx, GLenum cap, bool **enabled)
{
    const int i = array_of_cap(ctx, cap);
    if (i < 0)
        return false;
    *enabled = &ctx->arrays.a[i].enabled;
    return true;
}

static void client_state(GLenum cap, bool value)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bool *flag;
    if (!arrays_capability(ctx, cap, &flag)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (*flag == value)
        return;
    FLUSH_VERTICES(ctx);
    *flag = value;
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum cap)
{
    client_state(cap, true);
}

GLAPI void GLAPIENTRY glDisableClientState(GLenum cap)
{
    client_state(cap, false);
}

bool arrays_get(const struct gl_context *ctx, GLenum pname, GLint *value)
{
    const struct client_arrays *ar = &ctx->arrays;
    const struct client_array *tex = &ar->a[ARRAY_TEXCOORD0 + ar->client_active_texture];
    switch (pname) {
    case GL_VERTEX_ARRAY_SIZE: *value = ar->a[ARRAY_VERTEX].size; return true;
    case GL_VERTEX_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_VERTEX].type; return true;
    case GL_VERTEX_ARRAY_STRIDE: *value = ar->a[ARRAY_VERTEX].stride; return true;
    case GL_NORMAL_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_NORMAL].type; return true;
    case GL_NORMAL_ARRAY_STRIDE: *value = ar->a[ARRAY_NORMAL].stride; return true;
    case GL_COLOR_ARRAY_SIZE: *value = ar->a[ARRAY_COLOR].size; return true;
    case GL_COLOR_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_COLOR].type; return true;
    case GL_COLOR_ARRAY_STRIDE: *value = ar->a[ARRAY_COLOR].stride; return true;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: *value = ar->a[ARRAY_SECONDARY_COLOR].size; return true;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_SECONDARY_COLOR].type; return true;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: *value = ar->a[ARRAY_SECONDARY_COLOR].stride; return true;
    case GL_FOG_COORD_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_FOG_COORD].type; return true;
    case GL_FOG_COORD_ARRAY_STRIDE: *value = ar->a[ARRAY_FOG_COORD].stride; return true;
    case GL_INDEX_ARRAY_TYPE: *value = (GLint)ar->a[ARRAY_INDEX].type; return true;
    case GL_INDEX_ARRAY_STRIDE: *value = ar->a[ARRAY_INDEX].stride; return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: *value = ar->a[ARRAY_EDGE_FLAG].stride; return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: *value = tex->size; return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: *value = (GLint)tex->type; return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: *value = tex->stride; return true;
    case GL_CLIENT_ACTIVE_TEXTURE: *value = (GLint)GL_TEXTURE0 + ar->client_active_texture; return true;
    default: break;
    }
    bool *flag;
    if (arrays_capability((struct gl_context *)ctx, pname, &flag)) {
        *value = *flag;
        return true;
    }
    return false;
}

GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid **params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params)
        return;
    const struct client_arrays *ar = &ctx->arrays;
    int i;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: i = ARRAY_VERTEX; break;
    case GL_NORMAL_ARRAY_POINTER: i = ARRAY_NORMAL; break;
    case GL_COLOR_ARRAY_POINTER: i = ARRAY_COLOR; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: i = ARRAY_SECONDARY_COLOR; break;
    case GL_FOG_COORD_ARRAY_POINTER: i = ARRAY_FOG_COORD; break;
    case GL_INDEX_ARRAY_POINTER: i = ARRAY_INDEX; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: i = ARRAY_EDGE_FLAG; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: i = ARRAY_TEXCOORD0 + ar->client_active_texture; break;
    case GL_FEEDBACK_BUFFER_POINTER: *params = ctx->feedback.buffer; return;
    case GL_SELECTION_BUFFER_POINTER: *params = ctx->feedback.select_buffer; return;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    *params = (GLvoid *)ar->a[i].pointer;
}
