/*
 * pixel_transfer.c — glPixelTransfer, glPixelMap, glGetPixelMap and glPixelZoom, and the transfer
 * operations the pixel path applies to colours (GL 1.5 §3.6.5): c = c*scale + bias per channel, then
 * clamp to [0,1], then with GL_MAP_COLOR c = map[IROUND(c * (size - 1))]; depth z*scale + bias.
 * (The colour transfer order is Mesa's _mesa_apply_rgba_transfer_ops; with transfer ops on, llvmpipe
 * runs them as shader arithmetic: not probed bit for bit.)
 */
#include "pixel/pixel_path.h"
#include "context/context.h"

#include <string.h>

static float clampf01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

bool pixel_transfer_active(const struct gl_context *ctx)
{
    const struct fragops_state *o = &ctx->ops;
    for (int c = 0; c < 4; c++)
        if (o->scale[c] != 1.0f || o->bias[c] != 0.0f)
            return true;
    return o->map_color;
}

void pixel_transfer_rgba(const struct gl_context *ctx, float *rgba, int n)
{
    const struct fragops_state *o = &ctx->ops;
    for (int i = 0; i < n; i++) {
        float *p = rgba + (size_t)i * 4;
        for (int c = 0; c < 4; c++) {
            if (o->scale[c] != 1.0f || o->bias[c] != 0.0f)
                p[c] = p[c] * o->scale[c] + o->bias[c];
            if (o->map_color) {
                const struct pixel_map *m = &o->maps[PM_R_TO_R + c];
                const float f = clampf01(p[c]) * (float)(m->size - 1);
                p[c] = m->v[(int)(f + 0.5f)];
            }
        }
    }
}

float pixel_transfer_depth(const struct gl_context *ctx, float z)
{
    const struct fragops_state *o = &ctx->ops;
    if (o->depth_scale == 1.0f && o->depth_bias == 0.0f)
        return z;
    return clampf01(z * o->depth_scale + o->depth_bias);
}

static void pixel_transfer(struct gl_context *ctx, GLenum pname, GLfloat param)
{
    struct fragops_state *o = &ctx->ops;
    GLfloat *f = NULL;
    switch (pname) {
    case GL_MAP_COLOR:    if (o->map_color == (param != 0.0f)) return; FLUSH_VERTICES(ctx); o->map_color = param != 0.0f; return;
    case GL_MAP_STENCIL:  if (o->map_stencil == (param != 0.0f)) return; FLUSH_VERTICES(ctx); o->map_stencil = param != 0.0f; return;
    case GL_INDEX_SHIFT:  FLUSH_VERTICES(ctx); o->index_shift = (GLint)param; return;
    case GL_INDEX_OFFSET: FLUSH_VERTICES(ctx); o->index_offset = (GLint)param; return;
    case GL_RED_SCALE:    f = &o->scale[0]; break;
    case GL_GREEN_SCALE:  f = &o->scale[1]; break;
    case GL_BLUE_SCALE:   f = &o->scale[2]; break;
    case GL_ALPHA_SCALE:  f = &o->scale[3]; break;
    case GL_RED_BIAS:     f = &o->bias[0]; break;
    case GL_GREEN_BIAS:   f = &o->bias[1]; break;
    case GL_BLUE_BIAS:    f = &o->bias[2]; break;
    case GL_ALPHA_BIAS:   f = &o->bias[3]; break;
    case GL_DEPTH_SCALE:  f = &o->depth_scale; break;
    case GL_DEPTH_BIAS:   f = &o->depth_bias; break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (*f == param)
        return;
    FLUSH_VERTICES(ctx);
    *f = param;
}

GLAPI void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    pixel_transfer(ctx, pname, param);
}

GLAPI void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    pixel_transfer(ctx, pname, (GLfloat)param);
}

GLAPI void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (ctx->ops.zoom_x == xfactor && ctx->ops.zoom_y == yfactor)
        return;
    FLUSH_VERTICES(ctx);
    ctx->ops.zoom_x = xfactor;
    ctx->ops.zoom_y = yfactor;
}

/* The map a GL_PIXEL_MAP_* name selects, or NULL. */
static struct pixel_map *pixel_map_of(struct gl_context *ctx, GLenum map)
{
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A)
        return NULL;
    return &ctx->ops.maps[map - GL_PIXEL_MAP_I_TO_I];
}

static bool store_map(struct gl_context *ctx, GLenum map, GLsizei size, struct pixel_map **out)
{
    struct pixel_map *m = pixel_map_of(ctx, map);
    if (!m) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    if (size < 1 || size > PIXELMAP_MAX) {
        gl_error(ctx, GL_INVALID_VALUE);
        return false;
    }
    /* The index maps need a power-of-two size. */
    if ((map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S || (map >= GL_PIXEL_MAP_I_TO_R && map <= GL_PIXEL_MAP_I_TO_A)) &&
        (size & (size - 1)) != 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return false;
    }
    FLUSH_VERTICES(ctx);
    *out = m;
    return true;
}

static bool is_index_map(GLenum map)
{
    return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
}

GLAPI void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct pixel_map *m;
    if (!store_map(ctx, map, mapsize, &m) || !values)
        return;
    m->size = mapsize;
    for (int i = 0; i < mapsize; i++)
        m->v[i] = is_index_map(map) ? values[i] : clampf01(values[i]);
}

GLAPI void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct pixel_map *m;
    if (!store_map(ctx, map, mapsize, &m) || !values)
        return;
    m->size = mapsize;
    for (int i = 0; i < mapsize; i++)
        m->v[i] = is_index_map(map) ? (GLfloat)values[i] : (GLfloat)((double)values[i] / 4294967295.0);
}

GLAPI void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct pixel_map *m;
    if (!store_map(ctx, map, mapsize, &m) || !values)
        return;
    m->size = mapsize;
    for (int i = 0; i < mapsize; i++)
        m->v[i] = is_index_map(map) ? (GLfloat)values[i] : (GLfloat)values[i] * (1.0f / 65535.0f);
}

static bool get_map(struct gl_context *ctx, GLenum map, const struct pixel_map **out)
{
    const struct pixel_map *m = pixel_map_of(ctx, map);
    if (!m) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    *out = m;
    return true;
}

GLAPI void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct pixel_map *m;
    if (!get_map(ctx, map, &m) || !values)
        return;
    memcpy(values, m->v, (size_t)m->size * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct pixel_map *m;
    if (!get_map(ctx, map, &m) || !values)
        return;
    for (int i = 0; i < m->size; i++)
        values[i] = is_index_map(map) ? (GLuint)m->v[i] : (GLuint)((double)m->v[i] * 4294967295.0);
}

GLAPI void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort *values)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const struct pixel_map *m;
    if (!get_map(ctx, map, &m) || !values)
        return;
    for (int i = 0; i < m->size; i++)
        values[i] = is_index_map(map) ? (GLushort)m->v[i] : (GLushort)(m->v[i] * 65535.0f + 0.5f);
}
