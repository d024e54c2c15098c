/*
 * lines_points.c — glLineWidth, glLineStipple, glPointSize, glPointParameter, glPolygonMode,
 * glEdgeFlag, and the derived questions the draw path asks about this state.
 *
 * Errors and stored values were measured against Mesa 22.3 (docs/llvmpipe-measured.md, "Lines,
 * points and polygon modes"): widths and sizes <= 0 are GL_INVALID_VALUE and are stored unclamped;
 * the stipple factor is clamped to [1, 256]; glPointParameterf on GL_POINT_DISTANCE_ATTENUATION
 * sets (param, 0, 0).
 */
#include "state/lines_points.h"
#include "context/context.h"

void lines_points_init(struct lines_points_state *s)
{
    s->line_width = 1.0f;
    s->line_smooth = false;
    s->line_stipple = false;
    s->stipple_factor = 1;
    s->stipple_pattern = 0xFFFF;
    s->line_smooth_hint = GL_DONT_CARE;
    s->point_smooth_hint = GL_DONT_CARE;
    s->point_size = 1.0f;
    s->point_smooth = false;
    s->point_sprite = false;
    s->point_size_min = 0.0f;
    s->point_size_max = 255.0f;
    s->point_fade_threshold = 1.0f;
    s->point_attenuation[0] = 1.0f;
    s->point_attenuation[1] = 0.0f;
    s->point_attenuation[2] = 0.0f;
    s->point_sprite_origin = GL_UPPER_LEFT;
    s->polygon_mode[0] = GL_FILL;
    s->polygon_mode[1] = GL_FILL;
    s->polygon_smooth = false;
}

bool lines_points_stipple_active(const struct gl_context *ctx)
{
    return ctx->lines_points.line_stipple && ctx->lines_points.stipple_pattern != 0xFFFF;
}

bool lines_points_need_pipeline(const struct gl_context *ctx)
{
    const struct lines_points_state *s = &ctx->lines_points;
    return s->polygon_mode[0] != GL_FILL || s->polygon_mode[1] != GL_FILL || s->point_smooth ||
           s->line_smooth || lines_points_stipple_active(ctx);
}

int lines_points_aliased_width(const struct gl_context *ctx)
{
    float w = ctx->lines_points.line_width;
    if (!(w >= 1.0f))
        w = 1.0f;
    if (w > 255.0f)
        w = 255.0f;
    return (int)(w + 0.5f);
}

GLAPI void GLAPIENTRY glLineWidth(GLfloat width)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!(width > 0.0f)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->lines_points.line_width == width)
        return;
    FLUSH_VERTICES(ctx);
    ctx->lines_points.line_width = width;
}

GLAPI void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (factor < 1)
        factor = 1;
    if (factor > 256)
        factor = 256;
    struct lines_points_state *s = &ctx->lines_points;
    if (s->stipple_factor == factor && s->stipple_pattern == pattern)
        return;
    FLUSH_VERTICES(ctx);
    s->stipple_factor = factor;
    s->stipple_pattern = pattern;
}

GLAPI void GLAPIENTRY glPointSize(GLfloat size)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!(size > 0.0f)) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->lines_points.point_size == size)
        return;
    FLUSH_VERTICES(ctx);
    ctx->lines_points.point_size = size;
}

static void point_parameter(struct gl_context *ctx, GLenum pname, const GLfloat *p)
{
    struct lines_points_state *s = &ctx->lines_points;
    GLfloat *field;
    switch (pname) {
    case GL_POINT_DISTANCE_ATTENUATION:
        if (s->point_attenuation[0] == p[0] && s->point_attenuation[1] == p[1] &&
            s->point_attenuation[2] == p[2])
            return;
        FLUSH_VERTICES(ctx);
        s->point_attenuation[0] = p[0];
        s->point_attenuation[1] = p[1];
        s->point_attenuation[2] = p[2];
        return;
    case GL_POINT_SIZE_MIN:            field = &s->point_size_min; break;
    case GL_POINT_SIZE_MAX:            field = &s->point_size_max; break;
    case GL_POINT_FADE_THRESHOLD_SIZE: field = &s->point_fade_threshold; break;
    case GL_POINT_SPRITE_COORD_ORIGIN: {
        const GLenum origin = (GLenum)(GLint)p[0];
        if (origin != GL_LOWER_LEFT && origin != GL_UPPER_LEFT) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        if (s->point_sprite_origin == origin)
            return;
        FLUSH_VERTICES(ctx);
        s->point_sprite_origin = origin;
        return;
    }
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (p[0] < 0.0f) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (*field == p[0])
        return;
    FLUSH_VERTICES(ctx);
    *field = p[0];
}

GLAPI void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat p[3] = { param, 0.0f, 0.0f };
    point_parameter(ctx, pname, p);
}

GLAPI void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params)
        return;
    GLfloat p[3] = { params[0], 0.0f, 0.0f };
    if (pname == GL_POINT_DISTANCE_ATTENUATION) {
        p[1] = params[1];
        p[2] = params[2];
    }
    point_parameter(ctx, pname, p);
}

GLAPI void GLAPIENTRY glPointParameteri(GLenum pname, GLint param)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const GLfloat p[3] = { (GLfloat)param, 0.0f, 0.0f };
    point_parameter(ctx, pname, p);
}

GLAPI void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!params)
        return;
    GLfloat p[3] = { (GLfloat)params[0], 0.0f, 0.0f };
    if (pname == GL_POINT_DISTANCE_ATTENUATION) {
        p[1] = (GLfloat)params[1];
        p[2] = (GLfloat)params[2];
    }
    point_parameter(ctx, pname, p);
}

GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLenum *m = ctx->lines_points.polygon_mode;
    GLenum front = m[0], back = m[1];
    switch (face) {
    case GL_FRONT:          front = mode; break;
    case GL_BACK:           back = mode; break;
    case GL_FRONT_AND_BACK: front = back = mode; break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (front == m[0] && back == m[1])
        return;
    FLUSH_VERTICES(ctx);
    m[0] = front;
    m[1] = back;
}

/* The edge flag is a vertex attribute: allowed inside glBegin/glEnd, latched by glVertex. */
GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag)
{
    GET_CONTEXT(ctx);
    ctx->current.edge_flag = flag;
}

GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean *flag)
{
    GET_CONTEXT(ctx);
    if (flag)
        ctx->current.edge_flag = *flag;
}
