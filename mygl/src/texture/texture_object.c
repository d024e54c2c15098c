/*
 * texture_object.c — texture objects and units: glGenTextures, glBindTexture, glDeleteTextures,
 * glIsTexture, glPrioritizeTextures, glAreTexturesResident, glActiveTexture (glClientActiveTexture
 * lives with the vertex arrays), and the completeness rule that decides whether an enabled unit textures at all.
 *
 * Names behave like Mesa's hash table: glGenTextures hands out names above the largest one ever
 * used (deleted names are not reused), an unused name becomes an object when first bound, and an object remembers the target of
 * its first binding (binding it to the other target is GL_INVALID_OPERATION).
 */
#include "texture/texture.h"
#include "context/context.h"

#include <stdlib.h>
#include <string.h>

static void sampler_defaults(struct sampler_state *s)
{
    s->min_filter = GL_NEAREST_MIPMAP_LINEAR;
    s->mag_filter = GL_LINEAR;
    s->wrap_s = s->wrap_t = s->wrap_r = GL_REPEAT;
    memset(s->border_color, 0, sizeof(s->border_color));
    s->min_lod = -1000.0f;
    s->max_lod = 1000.0f;
    s->base_level = 0;
    s->max_level = 1000;
    s->lod_bias = 0.0f;
    s->priority = 1.0f;
}

static void object_init(struct texture_object *t, GLuint name, GLenum target)
{
    memset(t, 0, sizeof(*t));
    t->name = name;
    t->target = target;
    sampler_defaults(&t->sampler);
}

void texture_image_clear(struct texture_image *img)
{
    free(img->raw);
    free(img->texels8);
    memset(img, 0, sizeof(*img));
}

static void object_free_images(struct texture_object *t)
{
    for (int l = 0; l < TEXTURE_MAX_LEVELS; l++)
        texture_image_clear(&t->image[l]);
}

void texture_state_init(struct texture_state *ts)
{
    memset(ts, 0, sizeof(*ts));
    object_init(&ts->default_1d, 0, GL_TEXTURE_1D);
    object_init(&ts->default_2d, 0, GL_TEXTURE_2D);
    object_init(&ts->proxy_1d, 0, GL_PROXY_TEXTURE_1D);
    object_init(&ts->proxy_2d, 0, GL_PROXY_TEXTURE_2D);
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        struct texture_unit *unit = &ts->unit[u];
        unit->bound_1d = &ts->default_1d;
        unit->bound_2d = &ts->default_2d;
        unit->env_mode = GL_MODULATE;
        for (int c = 0; c < 4; c++) {
            unit->gen[c].mode = GL_EYE_LINEAR;
        }
        /* GL 1.5 table 6.17: S and T planes default to (1,0,0,0) and (0,1,0,0), R and Q to zero. */
        unit->gen[0].object_plane[0] = unit->gen[0].eye_plane[0] = 1.0f;
        unit->gen[1].object_plane[1] = unit->gen[1].eye_plane[1] = 1.0f;
    }
}

void texture_state_free(struct texture_state *ts)
{
    for (GLuint n = 0; n < ts->names.capacity; n++) {
        struct texture_object *t = ts->names.objects[n];
        if (t) {
            object_free_images(t);
            free(t);
        }
    }
    free(ts->names.objects);
    free(ts->names.reserved);
    object_free_images(&ts->default_1d);
    object_free_images(&ts->default_2d);
    object_free_images(&ts->proxy_1d);
    object_free_images(&ts->proxy_2d);
    memset(ts, 0, sizeof(*ts));
}

static struct texture_object *lookup(struct texture_state *ts, GLuint name)
{
    return name < ts->names.capacity ? ts->names.objects[name] : NULL;
}

static bool grow_names(struct texture_state *ts, GLuint needed)
{
    if (needed <= ts->names.capacity)
        return true;
    GLuint cap = ts->names.capacity ? ts->names.capacity : 64;
    while (cap < needed)
        cap *= 2;
    struct texture_object **objs = realloc(ts->names.objects, cap * sizeof(*objs));
    if (!objs)
        return false;
    ts->names.objects = objs;
    bool *res = realloc(ts->names.reserved, cap * sizeof(*res));
    if (!res)
        return false;
    ts->names.reserved = res;
    for (GLuint i = ts->names.capacity; i < cap; i++) {
        objs[i] = NULL;
        res[i] = false;
    }
    ts->names.capacity = cap;
    return true;
}

/* ---- units and bindings ------------------------------------------------------------------ */

int texture_last_level(const struct texture_object *t)
{
    const struct texture_image *b = &t->image[t->sampler.base_level];
    int size = b->width > b->height ? b->width : b->height;
    int log2 = 0;
    while (size > 1) {
        size >>= 1;
        log2++;
    }
    int last = t->sampler.base_level + log2;
    if (last > t->sampler.max_level)
        last = t->sampler.max_level;
    if (last > TEXTURE_MAX_LEVELS - 1)
        last = TEXTURE_MAX_LEVELS - 1;
    return last;
}

static bool filter_uses_mipmaps(GLenum f)
{
    return f != GL_NEAREST && f != GL_LINEAR;
}

/* Mesa's _mesa_test_texobj_completeness for 1D and 2D textures. */
static bool is_complete(const struct texture_object *t, int dims)
{
    const struct sampler_state *s = &t->sampler;
    if (s->base_level < 0 || s->base_level >= TEXTURE_MAX_LEVELS || s->base_level > s->max_level)
        return false;
    const struct texture_image *b = &t->image[s->base_level];
    if (b->width <= 0 || b->height <= 0)
        return false;
    if (!filter_uses_mipmaps(s->min_filter))
        return true;
    const int last = texture_last_level(t);
    int w = b->width, h = b->height;
    for (int l = s->base_level + 1; l <= last; l++) {
        w = w > 1 ? w / 2 : 1;
        if (dims == 2)
            h = h > 1 ? h / 2 : 1;
        const struct texture_image *img = &t->image[l];
        if (img->width != w || img->height != h || img->internal_format != b->internal_format ||
            img->border != b->border)
            return false;
    }
    return true;
}

const struct texture_object *texture_unit_current(const struct texture_unit *u, int *dims)
{
    if (u->enabled_2d) {
        *dims = 2;
        return is_complete(u->bound_2d, 2) ? u->bound_2d : NULL;
    }
    if (u->enabled_1d) {
        *dims = 1;
        return is_complete(u->bound_1d, 1) ? u->bound_1d : NULL;
    }
    return NULL;
}

struct texture_object *texture_get_bound(struct gl_context *ctx, GLenum target)
{
    struct texture_unit *u = &ctx->texture.unit[ctx->transform.active_texture];
    switch (target) {
    case GL_TEXTURE_1D:       return u->bound_1d;
    case GL_TEXTURE_2D:       return u->bound_2d;
    case GL_PROXY_TEXTURE_1D: return &ctx->texture.proxy_1d;
    case GL_PROXY_TEXTURE_2D: return &ctx->texture.proxy_2d;
    default:                  return NULL;
    }
}

/* ---- entry points ------------------------------------------------------------------------ */

GLAPI void GLAPIENTRY glGenTextures(GLsizei n, GLuint *textures)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (n == 0 || !textures)
        return;
    struct texture_state *ts = &ctx->texture;
    /* Above the largest name ever used (Mesa's _mesa_HashFindFreeKeyBlock: MaxKey + 1; names are
     * not reused after glDeleteTextures, measured). */
    const GLuint first = ts->names.max_key + 1;
    if (!grow_names(ts, first + (GLuint)n)) {
        gl_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (GLsizei i = 0; i < n; i++) {
        ts->names.reserved[first + (GLuint)i] = true;
        textures[i] = first + (GLuint)i;
    }
    ts->names.max_key = first + (GLuint)n - 1;
}

GLAPI void GLAPIENTRY glBindTexture(GLenum target, GLuint texture)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct texture_state *ts = &ctx->texture;
    struct texture_unit *u = &ts->unit[ctx->transform.active_texture];
    struct texture_object **slot = target == GL_TEXTURE_1D ? &u->bound_1d : &u->bound_2d;
    struct texture_object *t;
    if (texture == 0) {
        t = target == GL_TEXTURE_1D ? &ts->default_1d : &ts->default_2d;
    } else {
        t = lookup(ts, texture);
        if (t && t->target != 0 && t->target != target) {
            gl_error(ctx, GL_INVALID_OPERATION);
            return;
        }
        if (!t) {
            if (!grow_names(ts, texture + 1) || !(t = malloc(sizeof(*t)))) {
                gl_error(ctx, GL_OUT_OF_MEMORY);
                return;
            }
            object_init(t, texture, target);
            ts->names.objects[texture] = t;
            ts->names.reserved[texture] = true;
            if (texture > ts->names.max_key)
                ts->names.max_key = texture;
        }
        t->target = target;
    }
    if (*slot == t)
        return;
    FLUSH_VERTICES(ctx);
    *slot = t;
}

GLAPI void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint *textures)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!textures)
        return;
    struct texture_state *ts = &ctx->texture;
    FLUSH_VERTICES(ctx);
    for (GLsizei i = 0; i < n; i++) {
        const GLuint name = textures[i];
        struct texture_object *t = name ? lookup(ts, name) : NULL;
        if (!t) {
            if (name && name < ts->names.capacity)
                ts->names.reserved[name] = false;
            continue;
        }
        /* Bindings to a deleted texture revert to the default texture (GL 1.5 §3.8.12). */
        for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
            if (ts->unit[u].bound_1d == t)
                ts->unit[u].bound_1d = &ts->default_1d;
            if (ts->unit[u].bound_2d == t)
                ts->unit[u].bound_2d = &ts->default_2d;
        }
        object_free_images(t);
        free(t);
        ts->names.objects[name] = NULL;
        ts->names.reserved[name] = false;
    }
}

GLAPI GLboolean GLAPIENTRY glIsTexture(GLuint texture)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    const struct texture_object *t = texture ? lookup(&ctx->texture, texture) : NULL;
    return t && t->target != 0 ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint *textures, const GLclampf *priorities)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!textures || !priorities)
        return;
    for (GLsizei i = 0; i < n; i++) {
        struct texture_object *t = textures[i] ? lookup(&ctx->texture, textures[i]) : NULL;
        if (t) {
            const float p = priorities[i];
            t->sampler.priority = p < 0.0f ? 0.0f : (p > 1.0f ? 1.0f : p);
        }
    }
}

GLAPI GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint *textures, GLboolean *residences)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    if (n < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return GL_FALSE;
    }
    if (!textures || !residences)
        return GL_FALSE;
    /* Every texture is resident; Mesa then returns GL_TRUE and leaves `residences` alone. */
    for (GLsizei i = 0; i < n; i++) {
        if (textures[i] == 0 || !lookup(&ctx->texture, textures[i])) {
            gl_error(ctx, GL_INVALID_VALUE);
            return GL_FALSE;
        }
    }
    return GL_TRUE;
}

GLAPI void GLAPIENTRY glActiveTexture(GLenum texture)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLuint k = texture - GL_TEXTURE0;
    if (k >= MYGL_MAX_TEXTURE_UNITS) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (ctx->transform.active_texture == (int)k)
        return;
    FLUSH_VERTICES(ctx);
    ctx->transform.active_texture = (int)k;
}
