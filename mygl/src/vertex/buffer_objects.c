/* buffer_objects.c — glGenBuffers ... glGetBufferPointerv (GL 1.5 §2.9) and pointer resolution. */
#include "vertex/buffer_objects.h"
#include "context/context.h"

#include <stdlib.h>
#include <string.h>

void buffers_init(struct buffer_state *b)
{
    memset(b, 0, sizeof(*b));
    b->next_name = 1;
}

void buffers_free(struct buffer_state *b)
{
    for (size_t i = 0; i < b->count; i++)
        free(b->objects[i].data);
    free(b->objects);
    memset(b, 0, sizeof(*b));
}

static size_t find_index(const struct buffer_state *b, GLuint name)
{
    size_t lo = 0, hi = b->count;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (b->objects[mid].name < name)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

struct buffer_object *buffers_lookup(struct buffer_state *b, GLuint name)
{
    if (name == 0)
        return NULL;
    const size_t i = find_index(b, name);
    return (i < b->count && b->objects[i].name == name) ? &b->objects[i] : NULL;
}

static struct buffer_object *insert(struct buffer_state *b, GLuint name)
{
    struct buffer_object *o = buffers_lookup(b, name);
    if (o)
        return o;
    if (b->count == b->capacity) {
        const size_t cap = b->capacity ? b->capacity * 2 : 16;
        struct buffer_object *n = realloc(b->objects, cap * sizeof(*n));
        if (!n)
            return NULL;
        b->objects = n;
        b->capacity = cap;
    }
    const size_t i = find_index(b, name);
    memmove(&b->objects[i + 1], &b->objects[i], (b->count - i) * sizeof(*b->objects));
    b->count++;
    memset(&b->objects[i], 0, sizeof(b->objects[i]));
    b->objects[i].name = name;
    b->objects[i].usage = GL_STATIC_DRAW;
    b->objects[i].access = GL_READ_WRITE;
    return &b->objects[i];
}

const void *buffers_resolve(struct gl_context *ctx, GLuint name, const void *pointer)
{
    if (name == 0)
        return pointer;
    struct buffer_object *o = buffers_lookup(&ctx->buffers, name);
    const uintptr_t offset = (uintptr_t)pointer;
    if (!o || o->mapped || !o->data || offset > (uintptr_t)o->size)
        return NULL;
    return o->data + offset;
}

static GLuint *binding_for(struct gl_context *ctx, GLenum target)
{
    switch (target) {
    case GL_ARRAY_BUFFER:         return &ctx->buffers.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx->buffers.element_array_buffer;
    default:                      return NULL;
    }
}

/* The buffer bound to `target`, raising the GL error when the target is bad or nothing is bound. */
static struct buffer_object *bound_buffer(struct gl_context *ctx, GLenum target)
{
    GLuint *binding = binding_for(ctx, target);
    if (!binding) {
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    struct buffer_object *o = buffers_lookup(&ctx->buffers, *binding);
    if (!o)
        gl_error(ctx, GL_INVALID_OPERATION);
    return o;
}

GLAPI void GLAPIENTRY glGenBuffers(GLsizei n, GLuint *buffers)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!buffers)
        return;
    struct buffer_state *b = &ctx->buffers;
    for (GLsizei i = 0; i < n; i++) {
        while (buffers_lookup(b, b->next_name))
            b->next_name++;
        struct buffer_object *o = insert(b, b->next_name);
        if (!o) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        buffers[i] = b->next_name++;
    }
}

GLAPI void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    GLuint *binding = binding_for(ctx, target);
    if (!binding) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (buffer) {
        struct buffer_object *o = insert(&ctx->buffers, buffer);
        if (!o) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        o->created = true;
    }
    FLUSH_VERTICES(ctx);
    *binding = buffer;
}

GLAPI void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint *buffers)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!buffers)
        return;
    FLUSH_VERTICES(ctx);
    struct buffer_state *b = &ctx->buffers;
    for (GLsizei i = 0; i < n; i++) {
        const GLuint name = buffers[i];
        struct buffer_object *o = buffers_lookup(b, name);
        if (!o)
            continue;
        /* Deleting a bound buffer unbinds it everywhere, vertex arrays included. */
        if (b->array_buffer == name) b->array_buffer = 0;
        if (b->element_array_buffer == name) b->element_array_buffer = 0;
        for (int a = 0; a < ARRAY_COUNT; a++)
            if (ctx->arrays.a[a].buffer == name)
                ctx->arrays.a[a].buffer = 0;
        free(o->data);
        const size_t idx = (size_t)(o - b->objects);
        memmove(o, o + 1, (b->count - idx - 1) * sizeof(*o));
        b->count--;
    }
}

GLAPI GLboolean GLAPIENTRY glIsBuffer(GLuint buffer)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    const struct buffer_object *o = buffers_lookup(&ctx->buffers, buffer);
    return (o && o->created) ? GL_TRUE : GL_FALSE;
}

static bool valid_usage(GLenum usage)
{
    switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY:
        return true;
    default:
        return false;
    }
}

GLAPI void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const GLvoid *data, GLenum usage)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (size < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!valid_usage(usage)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o)
        return;
    FLUSH_VERTICES(ctx);
    unsigned char *store = size ? malloc((size_t)size) : NULL;
    if (size && !store) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    if (store) {
        if (data)
            memcpy(store, data, (size_t)size);
        else
            memset(store, 0, (size_t)size);
    }
    free(o->data);
    o->data = store;
    o->size = size;
    o->usage = usage;
    o->mapped = false;
}

static bool range_ok(struct gl_context *ctx, const struct buffer_object *o, GLintptr offset, GLsizeiptr size)
{
    if (offset < 0 || size < 0 || offset + size > o->size) {
        gl_error(ctx, GL_INVALID_VALUE);
        return false;
    }
    if (o->mapped) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return false;
    }
    return true;
}

GLAPI void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid *data)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o || !range_ok(ctx, o, offset, size))
        return;
    FLUSH_VERTICES(ctx);
    if (data && size)
        memcpy(o->data + offset, data, (size_t)size);
}

GLAPI void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid *data)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o || !range_ok(ctx, o, offset, size))
        return;
    if (data && size)
        memcpy(data, o->data + offset, (size_t)size);
}

GLAPI GLvoid *GLAPIENTRY glMapBuffer(GLenum target, GLenum access)
{
    GET_CONTEXT_OR(ctx, NULL);
    if (!context_outside_begin_end(ctx))
        return NULL;
    if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o)
        return NULL;
    if (o->mapped) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    FLUSH_VERTICES(ctx);
    o->mapped = true;
    o->access = access;
    return o->data;
}

GLAPI GLboolean GLAPIENTRY glUnmapBuffer(GLenum target)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o)
        return GL_FALSE;
    if (!o->mapped) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    o->mapped = false;
    return GL_TRUE;
}

GLAPI void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct buffer_object *o = bound_buffer(ctx, target);
    if (!o || !params)
        return;
    switch (pname) {
    case GL_BUFFER_SIZE:   *params = (GLint)o->size; break;
    case GL_BUFFER_USAGE:  *params = (GLint)o->usage; break;
    case GL_BUFFER_ACCESS: *params = (GLint)o->access; break;
    case GL_BUFFER_MAPPED: *params = o->mapped; break;
    default:               gl_error(ctx, GL_INVALID_ENUM); break;
    }
}

GLAPI void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, GLvoid **params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (pname != GL_BUFFER_MAP_POINTER) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct buffer_object *o = bound_buffer(ctx, target);
    if (o && params)
        *params = o->mapped ? o->data : NULL;
}

bool buffers_get(const struct gl_context *ctx, GLenum pname, GLint *value)
{
    const struct client_arrays *ar = &ctx->arrays;
    switch (pname) {
    case GL_ARRAY_BUFFER_BINDING:           *value = (GLint)ctx->buffers.array_buffer; return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:   *value = (GLint)ctx->buffers.element_array_buffer; return true;
    case GL_VERTEX_ARRAY_BUFFER_BINDING:    *value = (GLint)ar->a[ARRAY_VERTEX].buffer; return true;
    case GL_NORMAL_ARRAY_BUFFER_BINDING:    *value = (GLint)ar->a[ARRAY_NORMAL].buffer; return true;
    case GL_COLOR_ARRAY_BUFFER_BINDING:     *value = (GLint)ar->a[ARRAY_COLOR].buffer; return true;
    case GL_INDEX_ARRAY_BUFFER_BINDING:     *value = (GLint)ar->a[ARRAY_INDEX].buffer; return true;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: *value = (GLint)ar->a[ARRAY_EDGE_FLAG].buffer; return true;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: *value = (GLint)ar->a[ARRAY_SECONDARY_COLOR].buffer; return true;
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: *value = (GLint)ar->a[ARRAY_FOG_COORD].buffer; return true;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
        *value = (GLint)ar->a[ARRAY_TEXCOORD0 + ar->client_active_texture].buffer;
        return true;
    default:
        return false;
    }
}
