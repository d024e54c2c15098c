/* enable.c — glEnable, glDisable and glIsEnabled for the capabilities mygl implements. */
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "state/enable.h"

/* The boolean behind a capability, or NULL if mygl does not know it. */
static bool *capability(struct gl_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_DEPTH_TEST: return &ctx->fragment.depth_test;
    case GL_CULL_FACE:  return &ctx->polygon.cull_enabled;
    case GL_DITHER:     return &ctx->fragment.dither;
    /* Points, lines and polygon rasterisation (state/lines_points.h) */
    case GL_LINE_SMOOTH:    return &ctx->lines_points.line_smooth;
    case GL_LINE_STIPPLE:   return &ctx->lines_points.line_stipple;
    case GL_POINT_SMOOTH:   return &ctx->lines_points.point_smooth;
    case GL_POINT_SPRITE:   return &ctx->lines_points.point_sprite;
    case GL_POLYGON_SMOOTH: return &ctx->lines_points.polygon_smooth;
    /* Texturing: per active unit (texture/texture.h) */
    case GL_TEXTURE_1D:    return &ctx->texture.unit[ctx->transform.active_texture].enabled_1d;
    case GL_TEXTURE_2D:    return &ctx->texture.unit[ctx->transform.active_texture].enabled_2d;
    case GL_TEXTURE_GEN_S: return &ctx->texture.unit[ctx->transform.active_texture].gen_on[0];
    case GL_TEXTURE_GEN_T: return &ctx->texture.unit[ctx->transform.active_texture].gen_on[1];
    case GL_TEXTURE_GEN_R: return &ctx->texture.unit[ctx->transform.active_texture].gen_on[2];
    case GL_TEXTURE_GEN_Q: return &ctx->texture.unit[ctx->transform.active_texture].gen_on[3];
    default:            break;
    }
    /* per-fragment operations, clip planes, polygon offset and stipple, pixel maps */
    {
        bool *f = fragops_capability(ctx, cap);
        if (f)
            return f;
    }
    /* Evaluators: GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL (eval/eval.h) */
    {
        bool *e = eval_capability(ctx, cap);
        if (e)
            return e;
    }
    {
        bool *m = misc_state_capability(ctx, cap);   /* multisample (misc_state.c) */
        if (m)
            return m;
    }
    switch (cap) {
    /* Lighting and fog (state/lighting.h, state/fog.h) */
    case GL_LIGHTING:       return &ctx->lighting.enabled;
    case GL_LIGHT0: case GL_LIGHT1: case GL_LIGHT2: case GL_LIGHT3:
    case GL_LIGHT4: case GL_LIGHT5: case GL_LIGHT6: case GL_LIGHT7:
        return &ctx->lighting.light[cap - GL_LIGHT0].enabled;
    case GL_COLOR_MATERIAL: return &ctx->lighting.color_material;
    case GL_NORMALIZE:      return &ctx->lighting.normalize;
    case GL_RESCALE_NORMAL: return &ctx->lighting.rescale_normal;
    case GL_FOG:            return &ctx->fog.enabled;
    default:            return NULL;
    }
}

bool enable_set(struct gl_context *ctx, GLenum cap, bool value)
{
    bool *flag = capability(ctx, cap);
    if (!flag)
        return false;
    if (*flag == value)
        return true;
    FLUSH_VERTICES(ctx);
    if (cap == GL_SCISSOR_TEST)
        bitmap_cache_flush(ctx);   /* st draws its bitmap cache before the scissor enable changes (measured) */
    *flag = value;
    lighting_enable_changed(ctx, cap);
    return true;
}

static void set_enabled(GLenum cap, bool value)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!enable_set(ctx, cap, value))
        gl_error(ctx, GL_INVALID_ENUM);
}

GLAPI void GLAPIENTRY glEnable(GLenum cap)
{
    set_enabled(cap, true);
}

GLAPI void GLAPIENTRY glDisable(GLenum cap)
{
    set_enabled(cap, false);
}

GLAPI GLboolean GLAPIENTRY glIsEnabled(GLenum cap)
{
    GET_CONTEXT_OR(ctx, GL_FALSE);
    if (!context_outside_begin_end(ctx))
        return GL_FALSE;
    bool *flag = capability(ctx, cap);
    if (!flag && !arrays_capability(ctx, cap, &flag)) {   /* client arrays answer glIsEnabled too */
        gl_error(ctx, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return *flag ? GL_TRUE : GL_FALSE;
}
