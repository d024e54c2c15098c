/* occlusion_query.c — glGenQueries ... glGetQueryObjectuiv for GL_SAMPLES_PASSED (GL 1.5 §4.1.7). */
#include "fragment/occlusion_query.h"
#include "context/context.h"

#include <stdlib.h>
#include <string.h>

void queries_init(struct query_state *q)
{
    memset(q, 0, sizeof(*q));
    q->next_name = 1;
}

void queries_free(struct query_state *q)
{
    free(q->objects);
    memset(q, 0, sizeof(*q));
}

static size_t find_index(const struct query_state *q, GLuint name)
{
    size_t lo = 0, hi = q->count;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (q->objects[mid].name < name)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static struct query_object *lookup(struct query_state *q, GLuint name)
{
    if (name == 0)
        return NULL;
    const size_t i = find_index(q, name);
    return (i < q->count && q->objects[i].name == name) ? &q->objects[i] : NULL;
}

static struct query_object *insert(struct query_state *q, GLuint name)
{
    struct query_object *o = lookup(q, name);
    if (o)
        return o;
    if (q->count == q->capacity) {
        const size_t cap = q->capacity ? q->capacity * 2 : 16;
        struct query_object *n = realloc(q->objects, cap * sizeof(*n));
        if (!n)
            return NULL;
        q->objects = n;
        q->capacity = cap;
    }
    const size_t i = find_index(q, name);
    memmove(&q->objects[i + 1], &q->objects[i], (q->count - i) * sizeof(*q->objects));
    q->count++;
    memset(&q->objects[i], 0, sizeof(q->objects[i]));
    q->objects[i].name = name;
    return &q->objects[i];
}

GLAPI void GLAPIENTRY glGenQueries(GLsizei n, GLuint *ids)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!ids)
        return;
    struct query_state *q = &ctx->queries;
    for (GLsizei i = 0; i < n; i++) {
        while (lookup(q, q->next_name))
            q->next_name++;
        if (!insert(q, q->next_name)) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        ids[i] = q->next_name++;
    }
}

GLAPI void GLAPIENTRY glDeleteQueries(GLsizei n, const GLuint *ids)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!ids)
        return;
    struct query_state *q = &ctx->queries;
    for (GLsizei i = 0; i < n; i++) {
        struct query_object *o = lookup(q, ids[i]);
        if (!o)
            continue;
        if (q->active == ids[i]) {
            FLUSH_VERTICES(ctx);
            q->active = 0;
        }
        const size_t idx = (size_t)(o - q->objects);
        memmove(o, o + 1, (q->count - idx - 1) * sizeof(*o));
        q->count--;
    }
}

GLAPI GLboolean GLAPIENTRY glIsQuery(GLuint id)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    const struct query_object *o = lookup(&ctx->queries, id);
    return (o && o->created) ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glBeginQuery(GLenum target, GLuint id)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct query_state *q = &ctx->queries;
    if (target != GL_SAMPLES_PASSED) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (id == 0 || q->active) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    struct query_object *o = insert(q, id);
    if (!o) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    FLUSH_VERTICES(ctx);
    o->created = true;
    q->active = id;
    q->samples = 0;
}

GLAPI void GLAPIENTRY glEndQuery(GLenum target)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct query_state *q = &ctx->queries;
    if (target != GL_SAMPLES_PASSED) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!q->active) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);   /* the pending draws are counted too */
    struct query_object *o = lookup(q, q->active);
    if (o)
        o->result = q->samples;
    q->active = 0;
}

GLAPI void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_SAMPLES_PASSED) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!params)
        return;
    switch (pname) {
    case GL_CURRENT_QUERY:      *params = (GLint)ctx->queries.active; break;
    case GL_QUERY_COUNTER_BITS: *params = 64; break;
    default:                    gl_error(ctx, GL_INVALID_ENUM); break;
    }
}

static const struct query_object *result_object(struct gl_context *ctx, GLuint id, GLenum pname)
{
    const struct query_object *o = lookup(&ctx->queries, id);
    if (!o || !o->created || ctx->queries.active == id) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    if (pname != GL_QUERY_RESULT && pname != GL_QUERY_RESULT_AVAILABLE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    return o;
}

GLAPI void GLAPIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct query_object *o = result_object(ctx, id, pname);
    if (!o || !params)
        return;
    *params = pname == GL_QUERY_RESULT_AVAILABLE ? GL_TRUE
              : (GLint)(o->result > 0x7fffffffu ? 0x7fffffffu : o->result);
}

GLAPI void GLAPIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct query_object *o = result_object(ctx, id, pname);
    if (!o || !params)
        return;
    *params = pname == GL_QUERY_RESULT_AVAILABLE ? GL_TRUE
              : (GLuint)(o->result > 0xffffffffu ? 0xffffffffu : o->result);
}
