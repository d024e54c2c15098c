/*
 * dlist.c — display list names, compilation and execution (GL 1.5 §5.4).
 * Recording happens in the generated wrappers (api_wrappers.c) through dlist_append(); execution walks a
 * list's records and calls each command's implementation directly, so commands executed from a list
 * are never recorded again.
 */
#include "dlist/dlist.h"
#include "context/context.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

const unsigned char dl_zeros[64];

/* Record header, followed by the arguments (8-byte aligned). */
struct dl_record {
    unsigned opcode;
    unsigned size;            /* header + arguments + data */
    unsigned char pad[8];
};
#define DL_HEADER sizeof(struct dl_record)

/* ---- the name table ------------------------------------------------------------------------ */

struct dl_entry {
    GLuint name;
    struct dl_list list;
};

struct dl_table {
    pthread_mutex_t lock;
    int refcount;
    struct dl_entry *entries;  /* sorted by name */
    size_t count, capacity;
};

static struct dl_entry *table_find(struct dl_table *t, GLuint name)
{
    size_t lo = 0, hi = t->count;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (t->entries[mid].name < name)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (lo < t->count && t->entries[lo].name == name) ? &t->entries[lo] : NULL;
}

static struct dl_entry *table_insert(struct dl_table *t, GLuint name)
{
    struct dl_entry *e = table_find(t, name);
    if (e)
        return e;
    if (t->count == t->capacity) {
        const size_t cap = t->capacity ? t->capacity * 2 : 64;
        struct dl_entry *n = realloc(t->entries, cap * sizeof(*n));
        if (!n)
            return NULL;
        t->entries = n;
        t->capacity = cap;
    }
    size_t pos = 0;
    while (pos < t->count && t->entries[pos].name < name)
        pos++;
    memmove(&t->entries[pos + 1], &t->entries[pos], (t->count - pos) * sizeof(*t->entries));
    t->count++;
    t->entries[pos].name = name;
    memset(&t->entries[pos].list, 0, sizeof(t->entries[pos].list));
    return &t->entries[pos];
}

static void table_remove(struct dl_table *t, GLuint name)
{
    struct dl_entry *e = table_find(t, name);
    if (!e)
        return;
    free(e->list.data);
    const size_t pos = (size_t)(e - t->entries);
    memmove(e, e + 1, (t->count - pos - 1) * sizeof(*e));
    t->count--;
}

bool dlist_init(struct dlist_state *dl, struct dlist_state *share)
{
    memset(dl, 0, sizeof(*dl));
    if (share && share->table) {
        dl->table = share->table;
        pthread_mutex_lock(&dl->table->lock);
        dl->table->refcount++;
        pthread_mutex_unlock(&dl->table->lock);
        return true;
    }
    dl->table = calloc(1, sizeof(*dl->table));
    if (!dl->table)
        return false;
    pthread_mutex_init(&dl->table->lock, NULL);
    dl->table->refcount = 1;
    return true;
}

void dlist_free(struct dlist_state *dl)
{
    free(dl->building.data);
    struct dl_table *t = dl->table;
    if (!t)
        return;
    pthread_mutex_lock(&t->lock);
    const int left = --t->refcount;
    pthread_mutex_unlock(&t->lock);
    if (left == 0) {
        for (size_t i = 0; i < t->count; i++)
            free(t->entries[i].list.data);
        free(t->entries);
        pthread_mutex_destroy(&t->lock);
        free(t);
    }
}

/* ---- recording ----------------------------------------------------------------------------- */

unsigned char *dlist_append(struct gl_context *ctx, int opcode, size_t args_size, size_t extra)
{
    struct dl_list *l = &ctx->dlist.building;
    const size_t need = DL_HEADER + dl_align(args_size) + dl_align(extra);
    if (need > 0xffffffffu) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return NULL;
    }
    if (l->size + need > l->capacity) {
        size_t cap = l->capacity ? l->capacity : 4096;
        while (cap < l->size + need)
            cap *= 2;
        unsigned char *d = realloc(l->data, cap);
        if (!d) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return NULL;
        }
        l->data = d;
        l->capacity = cap;
    }
    struct dl_record *r = (struct dl_record *)(void *)(l->data + l->size);
    memset(r, 0, need);
    r->opcode = (unsigned)opcode;
    r->size = (unsigned)need;
    l->size += need;
    return (unsigned char *)r + DL_HEADER;
}

/* ---- execution ----------------------------------------------------------------------------- */

static void execute_list(struct gl_context *ctx, GLuint name)
{
    struct dl_table *t = ctx->dlist.table;
    if (ctx->dlist.depth >= MYGL_MAX_LIST_NESTING)
        return;   /* GL: nesting beyond GL_MAX_LIST_NESTING is silently ignored */
    pthread_mutex_lock(&t->lock);
    struct dl_entry *e = table_find(t, name);
    /* Copy the list out so that a command it contains may delete or redefine lists safely. */
    unsigned char *copy = NULL;
    size_t size = 0;
    if (e && e->list.size) {
        size = e->list.size;
        copy = malloc(size);
        if (copy)
            memcpy(copy, e->list.data, size);
    }
    pthread_mutex_unlock(&t->lock);
    if (!copy)
        return;
    ctx->dlist.depth++;
    for (size_t off = 0; off < size;) {
        const struct dl_record *r = (const struct dl_record *)(const void *)(copy + off);
        const unsigned char *args = (const unsigned char *)r + DL_HEADER;
        if (r->opcode >= 256)
            dlist_replay_generated(ctx, (int)r->opcode, args);
        else
            dlist_replay_custom(ctx, (int)r->opcode, args);
        off += r->size;
    }
    ctx->dlist.depth--;
    free(copy);
}

/* ---- entry points -------------------------------------------------------------------------- */

GLAPI void GLAPIENTRY glNewList(GLuint list, GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (list == 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (ctx->dlist.compiling) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    ctx->dlist.compiling = true;
    ctx->dlist.mode = mode;
    ctx->dlist.name = list;
    ctx->dlist.building.size = 0;
}

GLAPI void GLAPIENTRY glEndList(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!ctx->dlist.compiling) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    struct dl_table *t = ctx->dlist.table;
    pthread_mutex_lock(&t->lock);
    struct dl_entry *e = table_insert(t, ctx->dlist.name);
    if (e) {
        free(e->list.data);
        e->list = ctx->dlist.building;
        memset(&ctx->dlist.building, 0, sizeof(ctx->dlist.building));
    }
    pthread_mutex_unlock(&t->lock);
    if (!e)
        gl_error(ctx, GL_OUT_OF_MEMORY);
    ctx->dlist.compiling = false;
}

static void call_list(struct gl_context *ctx, GLuint list)
{
    /* Vertices of a list are drawn as their own draws, apart from immediate-mode ones (Mesa's vbo
     * save/playback), so pending vertices are drawn first and the list's last ones at its end.
     * Mesa plays a compiled vertex list back as an indexed draw, so its quads decompose along v1-v3
     * like glDrawElements' (measured: smooth unclipped GL_QUADS in a list split v1-v3). */
    if (ctx->dlist.depth == 0)
        FLUSH_VERTICES(ctx);
    const bool was_list = ctx->immediate.from_list;
    ctx->immediate.from_list = true;
    execute_list(ctx, list);
    if (ctx->dlist.depth == 0 && !ctx->immediate.inside) {
        FLUSH_VERTICES(ctx);
    }
    ctx->immediate.from_list = was_list;
}

GLAPI void GLAPIENTRY glCallList(GLuint list)
{
    GET_CONTEXT(ctx);
    if (list == 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    call_list(ctx, list);
}

GLAPI void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid *lists)
{
    GET_CONTEXT(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const int bytes = dl_call_lists_bytes(n, type);
    if (n > 0 && bytes == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!lists)
        return;
    const unsigned char *p = lists;
    for (GLsizei i = 0; i < n; i++) {
        GLuint offset;
        switch (type) {
        case GL_BYTE: offset = (GLuint)(GLint)(signed char)p[i]; break;
        case GL_UNSIGNED_BYTE: offset = p[i]; break;
        case GL_SHORT: { GLshort s; memcpy(&s, p + 2 * i, 2); offset = (GLuint)(GLint)s; break; }
        case GL_UNSIGNED_SHORT: { GLushort s; memcpy(&s, p + 2 * i, 2); offset = s; break; }
        case GL_INT: { GLint v; memcpy(&v, p + 4 * i, 4); offset = (GLuint)v; break; }
        case GL_UNSIGNED_INT: { GLuint v; memcpy(&v, p + 4 * i, 4); offset = v; break; }
        case GL_FLOAT: { GLfloat f; memcpy(&f, p + 4 * i, 4); offset = (GLuint)(GLint)f; break; }
        case GL_2_BYTES: offset = (GLuint)p[2 * i] * 256u + p[2 * i + 1]; break;
        case GL_3_BYTES: offset = ((GLuint)p[3 * i] * 256u + p[3 * i + 1]) * 256u + p[3 * i + 2]; break;
        default: offset = (((GLuint)p[4 * i] * 256u + p[4 * i + 1]) * 256u + p[4 * i + 2]) * 256u + p[4 * i + 3]; break;
        }
        call_list(ctx, ctx->dlist.base + offset);
    }
}

GLAPI GLuint GLAPIENTRY glGenLists(GLsizei range)
{
    GET_CONTEXT_OR(ctx, 0);
    if (!context_outside_begin_end(ctx))
        return 0;
    if (range < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0)
        return 0;
    struct dl_table *t = ctx->dlist.table;
    pthread_mutex_lock(&t->lock);
    /* The first block of `range` unused names, starting at 1. */
    GLuint first = 1;
    for (size_t i = 0; i < t->count; i++) {
        if (t->entries[i].name >= first + (GLuint)range)
            break;
        if (t->entries[i].name >= first)
            first = t->entries[i].name + 1;
    }
    GLuint result = first;
    for (GLsizei i = 0; i < range; i++) {
        if (!table_insert(t, first + (GLuint)i)) {
            result = 0;
            break;
        }
    }
    pthread_mutex_unlock(&t->lock);
    if (!result)
        gl_error(ctx, GL_OUT_OF_MEMORY);
    return result;
}

GLAPI void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (range < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct dl_table *t = ctx->dlist.table;
    pthread_mutex_lock(&t->lock);
    for (GLsizei i = 0; i < range; i++)
        table_remove(t, list + (GLuint)i);
    pthread_mutex_unlock(&t->lock);
}

GLAPI GLboolean GLAPIENTRY glIsList(GLuint list)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    struct dl_table *t = ctx->dlist.table;
    pthread_mutex_lock(&t->lock);
    const bool found = list != 0 && table_find(t, list) != NULL;
    pthread_mutex_unlock(&t->lock);
    return found ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glListBase(GLuint base)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->dlist.base = base;
}
