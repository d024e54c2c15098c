/*
 * fog_api.c — glFog* and the per-draw fog constants (glHint lives in misc_state.c; GL_FOG_HINT has no effect), with Mesa 22.3's
 * validation (main/fog.c): mode LINEAR/EXP/EXP2 and the coordinate source FOG_COORD/FRAGMENT_DEPTH
 * else GL_INVALID_ENUM, a negative density GL_INVALID_VALUE, the colour clamped to [0, 1] (the
 * unclamped one kept too); glFogf/glFogi pass (p, 0, 0, 0) to the vector form.
 * Constants: prog_statevars.c STATE_FOG_PARAMS_OPTIMIZED (llvmpipe-fragment-facts §1).
 */
#include "context/context.h"
#include "vertex/attrib_convert.h"

#include <math.h>
#include <string.h>

void fog_init(struct fog_state *fs)
{
    memset(fs, 0, sizeof(*fs));
    fs->mode = GL_EXP;
    fs->density = 1.0f;
    fs->start = 0.0f;
    fs->end = 1.0f;
    fs->coord_src = GL_FRAGMENT_DEPTH;
}

static void set1(struct gl_context *ctx, GLfloat *dst, GLfloat v)
{
    if (*dst == v)
        return;
    FLUSH_VERTICES(ctx);
    *dst = v;
}

static void fog_fv(struct gl_context *ctx, GLenum pname, const GLfloat *params)
{
    struct fog_state *fs = &ctx->fog;
    switch (pname) {
    case GL_FOG_MODE: {
        const GLenum m = (GLenum)(GLint)params[0];
        if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (fs->mode == m)
            return;
        FLUSH_VERTICES(ctx);
        fs->mode = m;
        return;
    }
    case GL_FOG_DENSITY:
        if (params[0] < 0.0f) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        set1(ctx, &fs->density, params[0]);
        return;
    case GL_FOG_START: set1(ctx, &fs->start, params[0]); return;
    case GL_FOG_END:   set1(ctx, &fs->end, params[0]); return;
    case GL_FOG_INDEX: set1(ctx, &fs->index, params[0]); return;
    case GL_FOG_COLOR:
        /* TEST_EQ_4V against the clamped colour. */
        if (fs->color[0] == params[0] && fs->color[1] == params[1] && fs->color[2] == params[2] &&
            fs->color[3] == params[3])
            return;
        FLUSH_VERTICES(ctx);
        for (int i = 0; i < 4; i++) {
            fs->color_unclamped[i] = params[i];
            fs->color[i] = params[i] < 0.0f ? 0.0f : (params[i] > 1.0f ? 1.0f : params[i]);
        }
        return;
    case GL_FOG_COORD_SRC: {
        const GLenum s = (GLenum)(GLint)params[0];
        if (s != GL_FOG_COORD && s != GL_FRAGMENT_DEPTH) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (fs->coord_src == s)
            return;
        FLUSH_VERTICES(ctx);
        fs->coord_src = s;
        return;
    }
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

static void fog_iv(struct gl_context *ctx, GLenum pname, const GLint *params)
{
    GLfloat p[4] = { 0, 0, 0, 0 };
    switch (pname) {
    case GL_FOG_MODE:
    case GL_FOG_DENSITY:
    case GL_FOG_START:
    case GL_FOG_END:
    case GL_FOG_INDEX:
    case GL_FOG_COORD_SRC:
        p[0] = (GLfloat)params[0];
        break;
    case GL_FOG_COLOR:
        for (int i = 0; i < 4; i++)
            p[i] = i_to_float(params[i]);
        break;
    default:
        break;   /* fog_fv raises the error */
    }
    fog_fv(ctx, pname, p);
}

GLAPI void GLAPIENTRY glFogfv(GLenum pname, const GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        fog_fv(ctx, pname, params);
}

GLAPI void GLAPIENTRY glFogf(GLenum pname, GLfloat param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat p[4] = { param, 0.0f, 0.0f, 0.0f };
    fog_fv(ctx, pname, p);
}

GLAPI void GLAPIENTRY glFogiv(GLenum pname, const GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        fog_iv(ctx, pname, params);
}

GLAPI void GLAPIENTRY glFogi(GLenum pname, GLint param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLint p[4] = { param, 0, 0, 0 };
    fog_iv(ctx, pname, p);
}

void fog_prepare(struct gl_context *ctx)
{
    struct fog_state *fs = &ctx->fog;
    fs->linear_scale = (fs->end == fs->start) ? 1.0f : (GLfloat)(-1.0f / (fs->end - fs->start));
    fs->linear_bias = fs->end * -fs->linear_scale;
    fs->exp_scale = (GLfloat)((double)fs->density * M_LOG2E);
    fs->exp2_scale = (GLfloat)((double)fs->density * 1.201122408786449815);
}
