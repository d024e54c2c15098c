/*
 * fragops_api.c — the state setters of the per-fragment operations: glScissor, glAlphaFunc,
 * glStencilFunc/Op/Mask (and the GL 2.0 *Separate forms, which Mesa 22.3's libOSMesa exports),
 * glClearStencil, glBlendFunc(Separate), glBlendEquation(Separate), glBlendColor, glLogicOp,
 * glColorMask and glIndexMask.  Each validates as Mesa does and flushes only on a real change.
 */
#include "fragment/fragops_state.h"
#include "context/context.h"
#include "pixel/pixel_path.h"

#include <string.h>

#define SET_STATE(ctx, field, value)      \
    do {                                  \
        if ((field) == (value)) return;   \
        FLUSH_VERTICES(ctx);              \
        (field) = (value);                \
    } while (0)

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

void fragops_init(struct gl_context *ctx)
{
    struct fragops_state *o = &ctx->ops;
    memset(o, 0, sizeof(*o));
    o->alpha_func = GL_ALWAYS;
    for (int f = 0; f < 2; f++) {
        o->stencil[f].func = GL_ALWAYS;
        /* Mesa initialises both masks to 0xff (measured: read back 0xff even with no stencil bits) */
        o->stencil[f].value_mask = 0xffu;
        o->stencil[f].write_mask = 0xffu;
        o->stencil[f].fail = o->stencil[f].zfail = o->stencil[f].zpass = GL_KEEP;
    }
    o->blend_src_rgb = o->blend_src_a = GL_ONE;
    o->blend_dst_rgb = o->blend_dst_a = GL_ZERO;
    o->blend_eq_rgb = o->blend_eq_a = GL_FUNC_ADD;
    o->logic_op = GL_COPY;
    for (int i = 0; i < 4; i++)
        o->color_mask[i] = GL_TRUE;
    o->index_mask = ~0u;
    for (int i = 0; i < 32 * 4; i++)
        o->stipple[i] = 0xff;
    o->zoom_x = o->zoom_y = 1.0f;
    for (int i = 0; i < 4; i++)
        o->scale[i] = 1.0f;
    o->depth_scale = 1.0f;
    for (int m = 0; m < PM_COUNT; m++)
        o->maps[m].size = 1;   /* one entry, 0.0 */
    o->raster.valid = true;
    o->raster.win[3] = 1.0f;
    o->raster.index = 1.0f;
    o->raster.color[0] = o->raster.color[1] = o->raster.color[2] = o->raster.color[3] = 1.0f;
    o->raster.secondary_color[3] = 1.0f;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++)
        o->raster.texcoord[u][3] = 1.0f;
}

void fragops_first_make_current(struct gl_context *ctx, int width, int height)
{
    ctx->ops.scissor[0] = 0;
    ctx->ops.scissor[1] = 0;
    ctx->ops.scissor[2] = width;
    ctx->ops.scissor[3] = height;
}

bool *fragops_capability(struct gl_context *ctx, GLenum cap)
{
    struct fragops_state *o = &ctx->ops;
    switch (cap) {
    case GL_SCISSOR_TEST:          return &o->scissor_test;
    case GL_ALPHA_TEST:            return &o->alpha_test;
    case GL_STENCIL_TEST:          return &o->stencil_test;
    case GL_BLEND:                 return &o->blend;
    case GL_COLOR_LOGIC_OP:        return &o->color_logic_op;
    case GL_INDEX_LOGIC_OP:        return &o->index_logic_op;
    case GL_POLYGON_OFFSET_FILL:   return &o->offset_fill;
    case GL_POLYGON_OFFSET_LINE:   return &o->offset_line;
    case GL_POLYGON_OFFSET_POINT:  return &o->offset_point;
    case GL_POLYGON_STIPPLE:       return &o->poly_stipple;
    default:
        if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + MYGL_MAX_CLIP_PLANES)
            return &o->clip_on[cap - GL_CLIP_PLANE0];
        return NULL;
    }
}

GLAPI void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (width < 0 || height < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    GLint *s = ctx->ops.scissor;
    if (s[0] == x && s[1] == y && s[2] == width && s[3] == height)
        return;
    FLUSH_VERTICES(ctx);
    if (ctx->ops.scissor_test)
        bitmap_cache_flush(ctx);   /* st draws its bitmap cache before an active scissor box changes (measured) */
    s[0] = x;
    s[1] = y;
    s[2] = width;
    s[3] = height;
}

static bool is_compare_func(GLenum f)
{
    return f >= GL_NEVER && f <= GL_ALWAYS;
}

GLAPI void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!is_compare_func(func)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const float r = clampf01(ref);
    if (ctx->ops.alpha_func == func && ctx->ops.alpha_ref == r)
        return;
    FLUSH_VERTICES(ctx);
    ctx->ops.alpha_func = func;
    ctx->ops.alpha_ref = r;
}

/* ---- stencil ---------------------------------------------------------------------------- */

static bool is_stencil_op(GLenum op)
{
    switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP:
        return true;
    default:
        return false;
    }
}

/* Which faces a GL 2.0 face argument names (bit 0 front, bit 1 back), 0 if invalid. */
static int face_bits(GLenum face)
{
    switch (face) {
    case GL_FRONT: return 1;
    case GL_BACK: return 2;
    case GL_FRONT_AND_BACK: return 3;
    default: return 0;
    }
}

static void stencil_func(struct gl_context *ctx, int faces, GLenum func, GLint ref, GLuint mask)
{
    bool same = true;
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f)) {
            const struct stencil_face *s = &ctx->ops.stencil[f];
            same = same && s->func == func && s->ref == ref && s->value_mask == mask;
        }
    if (same)
        return;
    FLUSH_VERTICES(ctx);
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f)) {
            ctx->ops.stencil[f].func = func;
            ctx->ops.stencil[f].ref = ref;
            ctx->ops.stencil[f].value_mask = mask;
        }
}

static void stencil_op(struct gl_context *ctx, int faces, GLenum fail, GLenum zfail, GLenum zpass)
{
    bool same = true;
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f)) {
            const struct stencil_face *s = &ctx->ops.stencil[f];
            same = same && s->fail == fail && s->zfail == zfail && s->zpass == zpass;
        }
    if (same)
        return;
    FLUSH_VERTICES(ctx);
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f)) {
            ctx->ops.stencil[f].fail = fail;
            ctx->ops.stencil[f].zfail = zfail;
            ctx->ops.stencil[f].zpass = zpass;
        }
}

static void stencil_mask(struct gl_context *ctx, int faces, GLuint mask)
{
    bool same = true;
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f))
            same = same && ctx->ops.stencil[f].write_mask == mask;
    if (same)
        return;
    FLUSH_VERTICES(ctx);
    for (int f = 0; f < 2; f++)
        if (faces & (1 << f))
            ctx->ops.stencil[f].write_mask = mask;
}

GLAPI void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!is_compare_func(func)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    stencil_func(ctx, 3, func, ref, mask);
}

GLAPI void GLAPIENTRY glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask);
GLAPI void GLAPIENTRY glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const int faces = face_bits(face);
    if (!faces || !is_compare_func(func)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    stencil_func(ctx, faces, func, ref, mask);
}

GLAPI void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    stencil_op(ctx, 3, fail, zfail, zpass);
}

GLAPI void GLAPIENTRY glStencilOpSeparate(GLenum face, GLenum fail, GLenum zfail, GLenum zpass);
GLAPI void GLAPIENTRY glStencilOpSeparate(GLenum face, GLenum fail, GLenum zfail, GLenum zpass)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const int faces = face_bits(face);
    if (!faces || !is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    stencil_op(ctx, faces, fail, zfail, zpass);
}

GLAPI void GLAPIENTRY glStencilMask(GLuint mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    stencil_mask(ctx, 3, mask);
}

GLAPI void GLAPIENTRY glStencilMaskSeparate(GLenum face, GLuint mask);
GLAPI void GLAPIENTRY glStencilMaskSeparate(GLenum face, GLuint mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const int faces = face_bits(face);
    if (!faces) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    stencil_mask(ctx, faces, mask);
}

GLAPI void GLAPIENTRY glClearStencil(GLint s)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->ops.clear_stencil = s;
}

/* ---- blending ---------------------------------------------------------------------------- */

static bool is_blend_factor(GLenum f, bool is_src)
{
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR: case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA:
        return true;
    case GL_SRC_ALPHA_SATURATE:
        /* Mesa (GL 1.4+ and ARB_blend_func_extended semantics) accepts it as a destination too. */
        (void)is_src;
        return true;
    default:
        return false;
    }
}

static void blend_func(struct gl_context *ctx, GLenum sr, GLenum dr, GLenum sa, GLenum da)
{
    if (!is_blend_factor(sr, true) || !is_blend_factor(dr, false) || !is_blend_factor(sa, true) ||
        !is_blend_factor(da, false)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct fragops_state *o = &ctx->ops;
    if (o->blend_src_rgb == sr && o->blend_dst_rgb == dr && o->blend_src_a == sa && o->blend_dst_a == da)
        return;
    FLUSH_VERTICES(ctx);
    o->blend_src_rgb = sr;
    o->blend_dst_rgb = dr;
    o->blend_src_a = sa;
    o->blend_dst_a = da;
}

GLAPI void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blend_func(ctx, sfactor, dfactor, sfactor, dfactor);
}

GLAPI void GLAPIENTRY glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                                          GLenum dfactorAlpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blend_func(ctx, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);
}

static bool is_blend_equation(GLenum e)
{
    switch (e) {
    case GL_FUNC_ADD: case GL_FUNC_SUBTRACT: case GL_FUNC_REVERSE_SUBTRACT: case GL_MIN: case GL_MAX:
        return true;
    default:
        return false;
    }
}

static void blend_equation(struct gl_context *ctx, GLenum rgb, GLenum a)
{
    if (!is_blend_equation(rgb) || !is_blend_equation(a)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (ctx->ops.blend_eq_rgb == rgb && ctx->ops.blend_eq_a == a)
        return;
    FLUSH_VERTICES(ctx);
    ctx->ops.blend_eq_rgb = rgb;
    ctx->ops.blend_eq_a = a;
}

GLAPI void GLAPIENTRY glBlendEquation(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blend_equation(ctx, mode, mode);
}

GLAPI void GLAPIENTRY glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha);
GLAPI void GLAPIENTRY glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    blend_equation(ctx, modeRGB, modeAlpha);
}

GLAPI void GLAPIENTRY glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Stored unclamped (Mesa keeps BlendColorUnclamped); clamped where an 8-bit buffer uses it. */
    const GLfloat c[4] = { red, green, blue, alpha };
    if (memcmp(c, ctx->ops.blend_color, sizeof(c)) == 0)
        return;
    FLUSH_VERTICES(ctx);
    memcpy(ctx->ops.blend_color, c, sizeof(c));
}

GLAPI void GLAPIENTRY glLogicOp(GLenum opcode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (opcode < GL_CLEAR || opcode > GL_SET) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    SET_STATE(ctx, ctx->ops.logic_op, opcode);
}

GLAPI void GLAPIENTRY glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLboolean m[4] = { red != 0, green != 0, blue != 0, alpha != 0 };
    if (memcmp(m, ctx->ops.color_mask, sizeof(m)) == 0)
        return;
    FLUSH_VERTICES(ctx);
    memcpy(ctx->ops.color_mask, m, sizeof(m));
}

GLAPI void GLAPIENTRY glIndexMask(GLuint mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    /* Kept for glGet; an RGBA framebuffer has no colour indices, so it masks nothing. */
    SET_STATE(ctx, ctx->ops.index_mask, mask);
}
