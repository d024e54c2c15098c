/*
 * client_attrib.c — glInterleavedArrays (GL 1.5 §2.8, table 2.5) and the client attribute stack
 * (glPushClientAttrib / glPopClientAttrib: pixel-store and vertex-array state).
 */
#include "context/context.h"

#include <string.h>

struct interleaved_layout {
    GLenum format;
    int tex_size, color_size, vertex_size;   /* 0: array unused */
    GLenum color_type;
    bool normal;
    int tex_off, color_off, normal_off, vertex_off, stride;   /* in bytes */
};

#define F ((int)sizeof(GLfloat))
#define C 4   /* four unsigned bytes */
static const struct interleaved_layout layouts[] = {
    { GL_V2F,             0, 0, 2, 0,                false, 0,     0,     0,     0,      2 * F },
    { GL_V3F,             0, 0, 3, 0,                false, 0,     0,     0,     0,      3 * F },
    { GL_C4UB_V2F,        0, 4, 2, GL_UNSIGNED_BYTE, false, 0,     0,     0,     C,      C + 2 * F },
    { GL_C4UB_V3F,        0, 4, 3, GL_UNSIGNED_BYTE, false, 0,     0,     0,     C,      C + 3 * F },
    { GL_C3F_V3F,         0, 3, 3, GL_FLOAT,         false, 0,     0,     0,     3 * F,  6 * F },
    { GL_N3F_V3F,         0, 0, 3, 0,                true,  0,     0,     0,     3 * F,  6 * F },
    { GL_C4F_N3F_V3F,     0, 4, 3, GL_FLOAT,         true,  0,     0,     4 * F, 7 * F,  10 * F },
    { GL_T2F_V3F,         2, 0, 3, 0,                false, 0,     0,     0,     2 * F,  5 * F },
    { GL_T4F_V4F,         4, 0, 4, 0,                false, 0,     0,     0,     4 * F,  8 * F },
    { GL_T2F_C4UB_V3F,    2, 4, 3, GL_UNSIGNED_BYTE, false, 0,     2 * F, 0,     C + 2 * F, C + 5 * F },
    { GL_T2F_C3F_V3F,     2, 3, 3, GL_FLOAT,         false, 0,     2 * F, 0,     5 * F,  8 * F },
    { GL_T2F_N3F_V3F,     2, 0, 3, 0,                true,  0,     0,     2 * F, 5 * F,  8 * F },
    { GL_T2F_C4F_N3F_V3F, 2, 4, 3, GL_FLOAT,         true,  0,     2 * F, 6 * F, 9 * F,  12 * F },
    { GL_T4F_C4F_N3F_V4F, 4, 4, 4, GL_FLOAT,         true,  0,     4 * F, 8 * F, 11 * F, 15 * F },
};
#undef F
#undef C

static void set_array(struct client_array *a, bool enabled, GLint size, GLenum type, GLsizei stride,
                      const GLubyte *base, int offset)
{
    a->enabled = enabled;
    if (!enabled)
        return;
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->pointer = base + offset;
}

GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid *pointer)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (stride < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const struct interleaved_layout *l = NULL;
    for (size_t i = 0; i < sizeof(layouts) / sizeof(layouts[0]); i++)
        if (layouts[i].format == format)
            l = &layouts[i];
    if (!l) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    FLUSH_VERTICES(ctx);
    const GLsizei s = stride ? stride : l->stride;
    const GLubyte *base = pointer;
    struct client_arrays *ar = &ctx->arrays;
    ar->a[ARRAY_EDGE_FLAG].enabled = false;
    ar->a[ARRAY_INDEX].enabled = false;
    ar->a[ARRAY_SECONDARY_COLOR].enabled = false;
    ar->a[ARRAY_FOG_COORD].enabled = false;
    set_array(&ar->a[ARRAY_TEXCOORD0 + ar->client_active_texture], l->tex_size != 0, l->tex_size, GL_FLOAT, s,
              base, l->tex_off);
    set_array(&ar->a[ARRAY_COLOR], l->color_size != 0, l->color_size, l->color_type, s, base, l->color_off);
    set_array(&ar->a[ARRAY_NORMAL], l->normal, 3, GL_FLOAT, s, base, l->normal_off);
    set_array(&ar->a[ARRAY_VERTEX], true, l->vertex_size, GL_FLOAT, s, base, l->vertex_off);
}

GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask)
{
    GET_CONTEXT(ctx);
    struct client_attrib_stack *st = &ctx->client_attrib;
    if (st->depth >= MYGL_MAX_CLIENT_ATTRIB_STACK_DEPTH) {
        gl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    struct client_attrib_entry *e = &st->entries[st->depth++];
    e->mask = mask;
    e->pack = ctx->pack;
    e->unpack = ctx->unpack;
    e->arrays = ctx->arrays;
}

GLAPI void GLAPIENTRY glPopClientAttrib(void)
{
    GET_CONTEXT(ctx);
    struct client_attrib_stack *st = &ctx->client_attrib;
    if (st->depth == 0) {
        gl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    FLUSH_VERTICES(ctx);
    const struct client_attrib_entry *e = &st->entries[--st->depth];
    if (e->mask & GL_CLIENT_PIXEL_STORE_BIT) {
        ctx->pack = e->pack;
        ctx->unpack = e->unpack;
    }
    if (e->mask & GL_CLIENT_VERTEX_ARRAY_BIT)
        ctx->arrays = e->arrays;
}
