/*
 * texture_param.c — glTexParameter/glGetTexParameter, glTexEnv/glGetTexEnv,
 * glGetTexLevelParameter and glGetTexImage.
 */
#include "texture/texture.h"
#include "texture/texture_format.h"
#include "context/context.h"
#include "framebuffer/pixel_unpack.h"

#include <math.h>
#include <string.h>

static GLfloat int_to_float(GLint i)
{
    return (GLfloat)((2.0f * (float)i + 1.0f) * (1.0f / 4294967294.0));   /* Mesa's INT_TO_FLOAT */
}

static struct texture_object *param_target(struct gl_context *ctx, GLenum target)
{
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) {
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    return texture_get_bound(ctx, target);
}

static bool valid_min_filter(GLenum f)
{
    switch (f) {
    case GL_NEAREST: case GL_LINEAR: case GL_NEAREST_MIPMAP_NEAREST: case GL_LINEAR_MIPMAP_NEAREST:
    case GL_NEAREST_MIPMAP_LINEAR: case GL_LINEAR_MIPMAP_LINEAR:
        return true;
    default:
        return false;
    }
}

static bool valid_wrap(GLenum w)
{
    return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_MIRRORED_REPEAT ||
           w == GL_CLAMP_TO_BORDER;
}

/* params: floats already converted; is_int says the caller gave integers (for the enums). */
static void tex_parameter(GLenum target, GLenum pname, const GLfloat *p)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct texture_object *t = param_target(ctx, target);
    if (!t)
        return;
    struct sampler_state *s = &t->sampler;
    const GLenum e = (GLenum)(GLint)p[0];
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        if (!valid_min_filter(e)) { gl_error(ctx, GL_INVALID_ENUM); return; }
        if (s->min_filter == e) return;
        FLUSH_VERTICES(ctx);
        s->min_filter = e;
        return;
    case GL_TEXTURE_MAG_FILTER:
        if (e != GL_NEAREST && e != GL_LINEAR) { gl_error(ctx, GL_INVALID_ENUM); return; }
        if (s->mag_filter == e) return;
        FLUSH_VERTICES(ctx);
        s->mag_filter = e;
        return;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
        if (!valid_wrap(e)) { gl_error(ctx, GL_INVALID_ENUM); return; }
        GLenum *w = pname == GL_TEXTURE_WRAP_S ? &s->wrap_s : pname == GL_TEXTURE_WRAP_T ? &s->wrap_t : &s->wrap_r;
        if (*w == e) return;
        FLUSH_VERTICES(ctx);
        *w = e;
        return;
    }
    case GL_TEXTURE_BORDER_COLOR:
        FLUSH_VERTICES(ctx);
        memcpy(s->border_color, p, 4 * sizeof(GLfloat));
        return;
    case GL_TEXTURE_PRIORITY:
        s->priority = p[0] < 0.0f ? 0.0f : (p[0] > 1.0f ? 1.0f : p[0]);
        return;
    case GL_TEXTURE_MIN_LOD:
        if (s->min_lod == p[0]) return;
        FLUSH_VERTICES(ctx);
        s->min_lod = p[0];
        return;
    case GL_TEXTURE_MAX_LOD:
        if (s->max_lod == p[0]) return;
        FLUSH_VERTICES(ctx);
        s->max_lod = p[0];
        return;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL: {
        const GLint v = (GLint)p[0];
        if (v < 0) { gl_error(ctx, GL_INVALID_VALUE); return; }
        GLint *dst = pname == GL_TEXTURE_BASE_LEVEL ? &s->base_level : &s->max_level;
        if (*dst == v) return;
        FLUSH_VERTICES(ctx);
        *dst = v;
        return;
    }
    case GL_TEXTURE_LOD_BIAS:
        if (s->lod_bias == p[0]) return;
        FLUSH_VERTICES(ctx);
        s->lod_bias = p[0];
        return;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

static int tex_param_count(GLenum pname)
{
    return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
}

GLAPI void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{
    const GLfloat p[4] = { param, 0, 0, 0 };
    if (pname == GL_TEXTURE_BORDER_COLOR) {   /* needs a vector */
        GET_CONTEXT(ctx);
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    tex_parameter(target, pname, p);
}

GLAPI void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    const GLfloat p[4] = { (GLfloat)param, 0, 0, 0 };
    if (pname == GL_TEXTURE_BORDER_COLOR) {
        GET_CONTEXT(ctx);
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    tex_parameter(target, pname, p);
}

GLAPI void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params)
        return;
    GLfloat p[4] = { 0, 0, 0, 0 };
    memcpy(p, params, (size_t)tex_param_count(pname) * sizeof(GLfloat));
    tex_parameter(target, pname, p);
}

GLAPI void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat p[4] = { 0, 0, 0, 0 };
    if (pname == GL_TEXTURE_BORDER_COLOR)
        for (int i = 0; i < 4; i++)
            p[i] = int_to_float(params[i]);
    else
        p[0] = (GLfloat)params[0];
    tex_parameter(target, pname, p);
}

/* Fetch a texture parameter as floats; false after raising an error. */
static bool get_tex_parameter(GLenum target, GLenum pname, GLfloat *out, int *count)
{
    GET_CONTEXT_OR(ctx, false);
    if (!context_outside_begin_end(ctx))
        return false;
    struct texture_object *t = param_target(ctx, target);
    if (!t)
        return false;
    const struct sampler_state *s = &t->sampler;
    *count = 1;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:   out[0] = (GLfloat)s->min_filter; return true;
    case GL_TEXTURE_MAG_FILTER:   out[0] = (GLfloat)s->mag_filter; return true;
    case GL_TEXTURE_WRAP_S:       out[0] = (GLfloat)s->wrap_s; return true;
    case GL_TEXTURE_WRAP_T:       out[0] = (GLfloat)s->wrap_t; return true;
    case GL_TEXTURE_WRAP_R:       out[0] = (GLfloat)s->wrap_r; return true;
    case GL_TEXTURE_BORDER_COLOR: memcpy(out, s->border_color, 4 * sizeof(GLfloat)); *count = 4; return true;
    case GL_TEXTURE_PRIORITY:     out[0] = s->priority; return true;
    case GL_TEXTURE_RESIDENT:     out[0] = 1.0f; return true;
    case GL_TEXTURE_MIN_LOD:      out[0] = s->min_lod; return true;
    case GL_TEXTURE_MAX_LOD:      out[0] = s->max_lod; return true;
    case GL_TEXTURE_BASE_LEVEL:   out[0] = (GLfloat)s->base_level; return true;
    case GL_TEXTURE_MAX_LEVEL:    out[0] = (GLfloat)s->max_level; return true;
    case GL_TEXTURE_LOD_BIAS:     out[0] = s->lod_bias; return true;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
}

GLAPI void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params)
{
    GLfloat v[4];
    int n;
    if (!get_tex_parameter(target, pname, v, &n) || !params)
        return;
    memcpy(params, v, (size_t)n * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint *params)
{
    GLfloat v[4];
    int n;
    if (!get_tex_parameter(target, pname, v, &n) || !params)
        return;
    for (int i = 0; i < n; i++) {
        if (pname == GL_TEXTURE_BORDER_COLOR) {   /* FLOAT_TO_INT */
            const double c = v[i] > 1.0f ? 1.0 : (v[i] < -1.0f ? -1.0 : v[i]);
            params[i] = (GLint)(2147483647.0 * c);
        } else if (pname == GL_TEXTURE_PRIORITY) {   /* a normalised value, like a colour (measured) */
            const double c = v[i] > 1.0f ? 1.0 : (v[i] < -1.0f ? -1.0 : v[i]);
            params[i] = (GLint)(2147483647.0 * c);
        } else if (pname == GL_TEXTURE_MIN_LOD || pname == GL_TEXTURE_MAX_LOD || pname == GL_TEXTURE_LOD_BIAS) {
            params[i] = (GLint)lroundf(v[i]);
        } else {
            params[i] = (GLint)v[i];
        }
    }
}

/* ---- texture environment ------------------------------------------------------------------- */

static bool valid_env_mode(GLenum m)
{
    return m == GL_MODULATE || m == GL_DECAL || m == GL_REPLACE || m == GL_BLEND || m == GL_ADD;
}

static void tex_env(GLenum target, GLenum pname, const GLfloat *p)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct texture_unit *u = &ctx->texture.unit[ctx->transform.active_texture];
    if (target == GL_TEXTURE_FILTER_CONTROL) {
        if (pname != GL_TEXTURE_LOD_BIAS) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (u->lod_bias == p[0])
            return;
        FLUSH_VERTICES(ctx);
        u->lod_bias = p[0];
        return;
    }
    if (target != GL_TEXTURE_ENV) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
        const GLenum m = (GLenum)(GLint)p[0];
        if (!valid_env_mode(m)) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (u->env_mode == m)
            return;
        FLUSH_VERTICES(ctx);
        u->env_mode = m;
        return;
    }
    case GL_TEXTURE_ENV_COLOR:
        if (memcmp(u->env_color, p, 4 * sizeof(GLfloat)) == 0)
            return;
        FLUSH_VERTICES(ctx);
        memcpy(u->env_color, p, 4 * sizeof(GLfloat));
        return;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

GLAPI void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param)
{
    const GLfloat p[4] = { param, 0, 0, 0 };
    if (pname == GL_TEXTURE_ENV_COLOR) {
        GET_CONTEXT(ctx);
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    tex_env(target, pname, p);
}

GLAPI void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param)
{
    glTexEnvf(target, pname, (GLfloat)param);
}

GLAPI void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params)
        return;
    GLfloat p[4] = { params[0], 0, 0, 0 };
    if (pname == GL_TEXTURE_ENV_COLOR)
        memcpy(p, params, sizeof(p));
    tex_env(target, pname, p);
}

GLAPI void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat p[4] = { (GLfloat)params[0], 0, 0, 0 };
    if (pname == GL_TEXTURE_ENV_COLOR)
        for (int i = 0; i < 4; i++)
            p[i] = int_to_float(params[i]);
    tex_env(target, pname, p);
}

static bool get_tex_env(GLenum target, GLenum pname, GLfloat *out, int *count)
{
    GET_CONTEXT_OR(ctx, false);
    if (!context_outside_begin_end(ctx))
        return false;
    const struct texture_unit *u = &ctx->texture.unit[ctx->transform.active_texture];
    *count = 1;
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
        out[0] = u->lod_bias;
        return true;
    }
    if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_MODE) {
        out[0] = (GLfloat)u->env_mode;
        return true;
    }
    if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR) {
        memcpy(out, u->env_color, 4 * sizeof(GLfloat));
        *count = 4;
        return true;
    }
    gl_error(ctx, GL_INVALID_ENUM);
    return false;
}

GLAPI void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params)
{
    GLfloat v[4];
    int n;
    if (!get_tex_env(target, pname, v, &n) || !params)
        return;
    memcpy(params, v, (size_t)n * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint *params)
{
    GLfloat v[4];
    int n;
    if (!get_tex_env(target, pname, v, &n) || !params)
        return;
    for (int i = 0; i < n; i++) {
        if (pname == GL_TEXTURE_ENV_COLOR) {
            const double c = v[i] > 1.0f ? 1.0 : (v[i] < -1.0f ? -1.0 : v[i]);
            params[i] = (GLint)(2147483647.0 * c);
        } else {
            params[i] = (GLint)v[i];
        }
    }
}

/* ---- level parameters ---------------------------------------------------------------------- */

static bool level_target(struct gl_context *ctx, GLenum target, GLint level, const struct texture_image **img)
{
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && target != GL_PROXY_TEXTURE_1D &&
        target != GL_PROXY_TEXTURE_2D) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    if (level < 0 || level >= TEXTURE_MAX_LEVELS) {
        gl_error(ctx, GL_INVALID_VALUE);
        return false;
    }
    *img = &texture_get_bound(ctx, target)->image[level];
    return true;
}

static bool get_level_parameter(GLenum target, GLint level, GLenum pname, GLint *out)
{
    GET_CONTEXT_OR(ctx, false);
    if (!context_outside_begin_end(ctx))
        return false;
    const struct texture_image *img;
    if (!level_target(ctx, target, level, &img))
        return false;
    const bool defined = img->width > 0 || img->internal_format != 0;
    const GLenum base = img->base_format;
    const bool has_rgb = base == GL_RGB || base == GL_RGBA;
    const bool has_a = base == GL_RGBA || base == GL_ALPHA || base == GL_LUMINANCE_ALPHA;
    switch (pname) {
    case GL_TEXTURE_WIDTH:  *out = defined ? img->width + 2 * img->border : 0; return true;
    case GL_TEXTURE_HEIGHT:
        *out = !defined ? 0 : (target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D) ? 1 : img->height + 2 * img->border;
        return true;
    case GL_TEXTURE_DEPTH:  *out = defined ? 1 : 0; return true;
    case GL_TEXTURE_BORDER: *out = img->border; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: *out = defined ? img->internal_format : GL_RGBA; return true;
    case GL_TEXTURE_RED_SIZE:   *out = defined && has_rgb ? img->bits[0] : 0; return true;
    case GL_TEXTURE_GREEN_SIZE: *out = defined && has_rgb ? img->bits[1] : 0; return true;
    case GL_TEXTURE_BLUE_SIZE:  *out = defined && has_rgb ? img->bits[2] : 0; return true;
    case GL_TEXTURE_ALPHA_SIZE: *out = defined && has_a ? img->bits[3] : 0; return true;
    case GL_TEXTURE_LUMINANCE_SIZE: *out = defined ? img->bits[4] : 0; return true;
    case GL_TEXTURE_INTENSITY_SIZE: *out = defined ? img->bits[5] : 0; return true;
    case GL_TEXTURE_COMPRESSED: *out = 0; return true;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
}

GLAPI void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params)
{
    GLint v;
    if (get_level_parameter(target, level, pname, &v) && params)
        *params = v;
}

GLAPI void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat *params)
{
    GLint v;
    if (get_level_parameter(target, level, pname, &v) && params)
        *params = (GLfloat)v;
}

/* ---- glGetTexImage ------------------------------------------------------------------------- */

static int bits_of(uint32_t max)
{
    int b = 0;
    while (max) {
        b++;
        max >>= 1;
    }
    return b;
}

/* Store one component of `type` at p (index i); from a unorm value v of `bits`, or float f. */
static void put_component(GLubyte *p, GLenum type, int i, uint32_t v, int bits, float f)
{
    switch (type) {
    case GL_UNSIGNED_BYTE:  p[i] = (GLubyte)texture_unorm_to_unorm(v, bits, 8); break;
    case GL_BYTE:           ((GLbyte *)p)[i] = (GLbyte)texture_unorm_to_unorm(v, bits, 7); break;
    case GL_UNSIGNED_SHORT: ((GLushort *)p)[i] = (GLushort)texture_unorm_to_unorm(v, bits, 16); break;
    case GL_SHORT:          ((GLshort *)p)[i] = (GLshort)texture_unorm_to_unorm(v, bits, 15); break;
    case GL_UNSIGNED_INT:   ((GLuint *)p)[i] = texture_unorm_to_unorm(v, bits, 32); break;
    case GL_INT:            ((GLint *)p)[i] = (GLint)texture_unorm_to_unorm(v, bits, 31); break;
    default:                ((GLfloat *)p)[i] = f; break;
    }
}

static int plain_type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

GLAPI void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid *pixels)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (level < 0 || level >= TEXTURE_MAX_LEVELS) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const GLenum err = pixel_unpack_check(format, type);
    if (err != GL_NO_ERROR) {
        gl_error(ctx, err);
        return;
    }
    if (!pixel_format_is_color(format)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    const int size = plain_type_size(type);
    if (size == 0) {
        gl_error(ctx, GL_INVALID_OPERATION);   /* packed types are not supported for readback in mygl */
        return;
    }
    const struct texture_image *img = &texture_get_bound(ctx, target)->image[level];
    if (!img->raw || !pixels)
        return;
    FLUSH_VERTICES(ctx);
    const int n = pixel_format_components(format);
    const struct pixel_store *ps = &ctx->pack;
    const size_t l = (size_t)(ps->row_length > 0 ? ps->row_length : img->width);
    const size_t a = (size_t)ps->alignment;
    const size_t px = (size_t)n * (size_t)size;
    const size_t stride = (px * l + a - 1) / a * a;
    GLubyte *base = (GLubyte *)pixels + (size_t)ps->skip_rows * stride + (size_t)ps->skip_pixels * px;
    /* The GL components of the level: L, LA and I read back as (L,0,0,1), (L,0,0,A), (I,0,0,1). */
    const GLenum b = img->base_format;
    const bool rgb_zero_gb = b == GL_LUMINANCE || b == GL_LUMINANCE_ALPHA || b == GL_INTENSITY;
    const bool one_alpha = b == GL_LUMINANCE || b == GL_INTENSITY || b == GL_RGB;
    for (int y = 0; y < img->height; y++) {
        GLubyte *row = base + (size_t)y * stride;
        for (int x = 0; x < img->width; x++) {
            const uint16_t *t = img->raw + ((size_t)y * (size_t)img->width + (size_t)x) * 4;
            uint32_t v[4];
            int bits[4];
            float f[4];
            for (int c = 0; c < 4; c++) {
                v[c] = t[c];
                bits[c] = bits_of(img->max[c]);
                f[c] = (float)t[c] * (1.0f / (float)img->max[c]);
            }
            if (rgb_zero_gb) {
                v[1] = v[2] = 0;
                f[1] = f[2] = 0.0f;
            }
            if (one_alpha) {
                v[3] = 1;
                bits[3] = 1;
                f[3] = 1.0f;
            }
            GLubyte *p = row + (size_t)x * px;
            int ch[4] = { 0, 1, 2, 3 };
            switch (format) {
            case GL_RED: ch[0] = 0; break;
            case GL_GREEN: ch[0] = 1; break;
            case GL_BLUE: ch[0] = 2; break;
            case GL_ALPHA: ch[0] = 3; break;
            case GL_BGR: case GL_BGRA: ch[0] = 2; ch[2] = 0; break;
            case GL_LUMINANCE_ALPHA: ch[1] = 3; break;
            default: break;
            }
            for (int k = 0; k < n; k++)
                put_component(p, type, k, v[ch[k]], bits[ch[k]], f[ch[k]]);
        }
    }
}
