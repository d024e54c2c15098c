/*
 * light_api.c — glLight*, glLightModel*, glGetLight* with Mesa 22.3's validation and conversions
 * (main/light.c):
 *   - GL_POSITION is transformed by the modelview of the moment (TRANSFORM_POINT, left to right);
 *   - GL_SPOT_DIRECTION by its upper 3x3 (TRANSFORM_DIRECTION), after analysing the matrix if it is
 *     dirty (llvmpipe-lighting-facts §1.2: this analysis changes which flags later calls see);
 *   - exponent in [0, 128], cutoff in [0, 90] or 180, attenuations >= 0, else GL_INVALID_VALUE;
 *   - glLightf/glLighti pass (p, 0, 0, 0) to the vector form, so they accept the vector names too;
 *   - integer colours map with INT_TO_FLOAT, other integers are cast.
 */
#include "context/context.h"
#include "state/get_convert.h"
#include "vertex/attrib_convert.h"

#include <math.h>
#include <string.h>

#define MAX_SPOT_EXPONENT 128.0f

static struct light *light_of(struct gl_context *ctx, GLenum light)
{
    const GLint i = (GLint)(light - GL_LIGHT0);
    if (light < GL_LIGHT0 || i >= MYGL_MAX_LIGHTS)
        return NULL;
    return &ctx->lighting.light[i];
}

static bool set4(struct gl_context *ctx, GLfloat dst[4], const GLfloat *v)
{
    /* TEST_EQ_4V: an equal value (by ==) changes nothing. */
    if (dst[0] == v[0] && dst[1] == v[1] && dst[2] == v[2] && dst[3] == v[3])
        return false;
    FLUSH_VERTICES(ctx);
    memcpy(dst, v, 4 * sizeof(GLfloat));
    return true;
}

static void set1(struct gl_context *ctx, GLfloat *dst, GLfloat v)
{
    if (*dst == v)
        return;
    FLUSH_VERTICES(ctx);
    *dst = v;
}

static void light_fv(struct gl_context *ctx, GLenum light, GLenum pname, const GLfloat *params)
{
    struct light *l = light_of(ctx, light);
    if (!l) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct gl_matrix *mv = stack_top(&ctx->transform.modelview);
    const float *m = mv->m;
    GLfloat t[4];
    switch (pname) {
    case GL_AMBIENT:  set4(ctx, l->ambient, params); return;
    case GL_DIFFUSE:  set4(ctx, l->diffuse, params); return;
    case GL_SPECULAR: set4(ctx, l->specular, params); return;
    case GL_POSITION:
        for (int i = 0; i < 4; i++)
            t[i] = m[i] * params[0] + m[4 + i] * params[1] + m[8 + i] * params[2] + m[12 + i] * params[3];
        set4(ctx, l->eye_position, t);
        return;
    case GL_SPOT_DIRECTION:
        if (mv->flags & MAT_DIRTY)
            matrix_analyse(mv);
        for (int i = 0; i < 3; i++)
            t[i] = m[i] * params[0] + m[4 + i] * params[1] + m[8 + i] * params[2];
        if (l->spot_direction[0] == t[0] && l->spot_direction[1] == t[1] && l->spot_direction[2] == t[2])
            return;
        FLUSH_VERTICES(ctx);
        memcpy(l->spot_direction, t, 3 * sizeof(GLfloat));
        return;
    case GL_SPOT_EXPONENT:
        if (params[0] < 0.0f || params[0] > MAX_SPOT_EXPONENT) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        set1(ctx, &l->spot_exponent, params[0]);
        return;
    case GL_SPOT_CUTOFF:
        if ((params[0] < 0.0f || params[0] > 90.0f) && params[0] != 180.0f) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        if (l->spot_cutoff == params[0])
            return;
        FLUSH_VERTICES(ctx);
        l->spot_cutoff = params[0];
        /* light.c: cosf of the double expression rounded to float; negative results become 0. */
        l->cos_cutoff = cosf((float)(l->spot_cutoff * M_PI / 180.0));
        if (l->cos_cutoff < 0.0f)
            l->cos_cutoff = 0.0f;
        return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
        if (params[0] < 0.0f) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        set1(ctx, &l->attenuation[pname - GL_CONSTANT_ATTENUATION], params[0]);
        return;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

GLAPI void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        light_fv(ctx, light, pname, params);
}

GLAPI void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat p[4] = { param, 0.0f, 0.0f, 0.0f };
    light_fv(ctx, light, pname, p);
}

static void light_iv(struct gl_context *ctx, GLenum light, GLenum pname, const GLint *params)
{
    GLfloat f[4] = { 0, 0, 0, 0 };
    switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
        for (int i = 0; i < 4; i++)
            f[i] = i_to_float(params[i]);
        break;
    case GL_POSITION:
        for (int i = 0; i < 4; i++)
            f[i] = (GLfloat)params[i];
        break;
    case GL_SPOT_DIRECTION:
        for (int i = 0; i < 3; i++)
            f[i] = (GLfloat)params[i];
        break;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
        f[0] = (GLfloat)params[0];
        break;
    default:
        break;   /* light_fv raises the error */
    }
    light_fv(ctx, light, pname, f);
}

GLAPI void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        light_iv(ctx, light, pname, params);
}

GLAPI void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLint p[4] = { param, 0, 0, 0 };
    light_iv(ctx, light, pname, p);
}

/* The values of a light parameter and how many there are; 0 if pname is unknown. */
static int light_values(const struct light *l, GLenum pname, const GLfloat **out)
{
    switch (pname) {
    case GL_AMBIENT:               *out = l->ambient; return 4;
    case GL_DIFFUSE:               *out = l->diffuse; return 4;
    case GL_SPECULAR:              *out = l->specular; return 4;
    case GL_POSITION:              *out = l->eye_position; return 4;
    case GL_SPOT_DIRECTION:        *out = l->spot_direction; return 3;
    case GL_SPOT_EXPONENT:         *out = &l->spot_exponent; return 1;
    case GL_SPOT_CUTOFF:           *out = &l->spot_cutoff; return 1;
    case GL_CONSTANT_ATTENUATION:  *out = &l->attenuation[0]; return 1;
    case GL_LINEAR_ATTENUATION:    *out = &l->attenuation[1]; return 1;
    case GL_QUADRATIC_ATTENUATION: *out = &l->attenuation[2]; return 1;
    default:                       return 0;
    }
}

GLAPI void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct light *l = light_of(ctx, light);
    const GLfloat *v = NULL;
    const int n = l ? light_values(l, pname, &v) : 0;
    if (n == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (params)
        memcpy(params, v, (size_t)n * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct light *l = light_of(ctx, light);
    const GLfloat *v = NULL;
    const int n = l ? light_values(l, pname, &v) : 0;
    if (n == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!params)
        return;
    /* Colours: FLOAT_TO_INT (2147483647.0 * x, truncated, unclamped); the rest: (GLint) cast. */
    const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
    for (int i = 0; i < n; i++)
        params[i] = color ? mesa_float_to_int(v[i]) : mesa_trunc_to_int(v[i]);
}

/* ---- light model ---------------------------------------------------------------------------- */

static void light_model_fv(struct gl_context *ctx, GLenum pname, const GLfloat *params)
{
    struct lighting_state *ls = &ctx->lighting;
    bool b;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        set4(ctx, ls->model_ambient, params);
        return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
        b = params[0] != 0.0f;
        if (ls->local_viewer == b)
            return;
        FLUSH_VERTICES(ctx);
        ls->local_viewer = b;
        return;
    case GL_LIGHT_MODEL_TWO_SIDE:
        b = params[0] != 0.0f;
        if (ls->two_side == b)
            return;
        FLUSH_VERTICES(ctx);
        ls->two_side = b;
        return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
        GLenum e;
        if (params[0] == (GLfloat)GL_SINGLE_COLOR)
            e = GL_SINGLE_COLOR;
        else if (params[0] == (GLfloat)GL_SEPARATE_SPECULAR_COLOR)
            e = GL_SEPARATE_SPECULAR_COLOR;
        else {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (ls->color_control == e)
            return;
        FLUSH_VERTICES(ctx);
        ls->color_control = e;
        return;
    }
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

static void light_model_iv(struct gl_context *ctx, GLenum pname, const GLint *params)
{
    GLfloat f[4] = { 0, 0, 0, 0 };
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        for (int i = 0; i < 4; i++)
            f[i] = i_to_float(params[i]);
        break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
        f[0] = (GLfloat)params[0];
        break;
    default:
        break;
    }
    light_model_fv(ctx, pname, f);
}

GLAPI void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        light_model_fv(ctx, pname, params);
}

GLAPI void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat p[4] = { param, 0.0f, 0.0f, 0.0f };
    light_model_fv(ctx, pname, p);
}

GLAPI void GLAPIENTRY glLightModeliv(GLenum pname, const GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (params)
        light_model_iv(ctx, pname, params);
}

GLAPI void GLAPIENTRY glLightModeli(GLenum pname, GLint param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLint p[4] = { param, 0, 0, 0 };
    light_model_iv(ctx, pname, p);
}
