/* hint.c — glHint as Mesa 22.3 validates it (main/hint.c): the mode first, then the target, both
 * GL_INVALID_ENUM; no effect on rendering. */
#include "context/context.h"

void hint_init(struct hint_state *h)
{
    h->perspective_correction = h->point_smooth = h->line_smooth = h->polygon_smooth = GL_DONT_CARE;
    h->fog = h->generate_mipmap = h->texture_compression = GL_DONT_CARE;
}

static GLenum *hint_of(struct hint_state *h, GLenum target)
{
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return &h->perspective_correction;
    case GL_POINT_SMOOTH_HINT:           return &h->point_smooth;
    case GL_LINE_SMOOTH_HINT:            return &h->line_smooth;
    case GL_POLYGON_SMOOTH_HINT:         return &h->polygon_smooth;
    case GL_FOG_HINT:                    return &h->fog;
    case GL_GENERATE_MIPMAP_HINT:        return &h->generate_mipmap;
    case GL_TEXTURE_COMPRESSION_HINT:    return &h->texture_compression;
    default:                             return NULL;
    }
}

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_NICEST && mode != GL_FASTEST && mode != GL_DONT_CARE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLenum *h = hint_of(&ctx->hints, target);
    if (!h) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (*h == mode)
        return;
    FLUSH_VERTICES(ctx);
    *h = mode;
}
