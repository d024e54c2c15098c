/* misc_state.c — glHint, glIndex*, glClearIndex, glDrawBuffer, glReadBuffer, glSampleCoverage. */
#include "state/misc_state.h"
#include "context/context.h"

#include <stdbool.h>

void misc_state_init(struct misc_state *m)
{
    m->hint_perspective = m->hint_point_smooth = m->hint_line_smooth = m->hint_polygon_smooth = GL_DONT_CARE;
    m->hint_fog = m->hint_generate_mipmap = m->hint_texture_compression = GL_DONT_CARE;
    m->current_index = 1.0f;
    m->clear_index = 0;
    m->draw_buffer = GL_FRONT;
    m->read_buffer = GL_FRONT;
    m->sample_coverage_value = 1.0f;
    m->sample_coverage_invert = false;
    m->multisample = true;
    m->sample_alpha_to_coverage = m->sample_alpha_to_one = m->sample_coverage = false;
}

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct misc_state *m = &ctx->misc;
    GLenum *slot;
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: slot = &m->hint_perspective; break;
    case GL_POINT_SMOOTH_HINT:           slot = &m->hint_point_smooth; break;
    case GL_LINE_SMOOTH_HINT:            slot = &m->hint_line_smooth; break;
    case GL_POLYGON_SMOOTH_HINT:         slot = &m->hint_polygon_smooth; break;
    case GL_FOG_HINT:                    slot = &m->hint_fog; break;   /* no effect on llvmpipe (fragment facts §1) */
    case GL_GENERATE_MIPMAP_HINT:        slot = &m->hint_generate_mipmap; break;
    case GL_TEXTURE_COMPRESSION_HINT:    slot = &m->hint_texture_compression; break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* Hints never change llvmpipe's pixels; they are stored and returned. */
    *slot = mode;
}

static void set_index(GLfloat c)
{
    GET_CONTEXT(ctx);
    ctx->misc.current_index = c;
}

GLAPI void GLAPIENTRY glIndexd(GLdouble c) { set_index((GLfloat)c); }
GLAPI void GLAPIENTRY glIndexf(GLfloat c) { set_index(c); }
GLAPI void GLAPIENTRY glIndexi(GLint c) { set_index((GLfloat)c); }
GLAPI void GLAPIENTRY glIndexs(GLshort c) { set_index((GLfloat)c); }
GLAPI void GLAPIENTRY glIndexub(GLubyte c) { set_index((GLfloat)c); }
GLAPI void GLAPIENTRY glIndexdv(const GLdouble *c) { if (c) set_index((GLfloat)*c); }
GLAPI void GLAPIENTRY glIndexfv(const GLfloat *c) { if (c) set_index(*c); }
GLAPI void GLAPIENTRY glIndexiv(const GLint *c) { if (c) set_index((GLfloat)*c); }
GLAPI void GLAPIENTRY glIndexsv(const GLshort *c) { if (c) set_index((GLfloat)*c); }
GLAPI void GLAPIENTRY glIndexubv(const GLubyte *c) { if (c) set_index((GLfloat)*c); }

GLAPI void GLAPIENTRY glClearIndex(GLfloat c)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->misc.clear_index = (GLuint)(c > 0.0f ? c : 0.0f);
}

/* The buffer names OSMesa's surface accepts (measured): none, front, back, left, front-and-back,
 * front-left, back-left; right and aux buffers raise GL_INVALID_OPERATION.  mygl has one colour
 * buffer, which every accepted name except GL_NONE designates. */
static bool known_buffer_name(GLenum mode)
{
    switch (mode) {
    case GL_NONE: case GL_FRONT_LEFT: case GL_FRONT_RIGHT: case GL_BACK_LEFT: case GL_BACK_RIGHT:
    case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_RIGHT: case GL_FRONT_AND_BACK:
        return true;
    default:
        return mode >= GL_AUX0 && mode < GL_AUX0 + 4;
    }
}

static bool surface_has_buffer(GLenum mode)
{
    switch (mode) {
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_FRONT_AND_BACK:
    case GL_FRONT_LEFT: case GL_BACK_LEFT:
        return true;
    default:
        return false;
    }
}

static bool buffer_checks(struct gl_context *ctx, GLenum mode)
{
    if (!known_buffer_name(mode)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    if (!surface_has_buffer(mode)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return false;
    }
    return true;
}

GLAPI void GLAPIENTRY glDrawBuffer(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (!buffer_checks(ctx, mode) || ctx->misc.draw_buffer == mode)
        return;
    FLUSH_VERTICES(ctx);
    ctx->misc.draw_buffer = mode;
}

GLAPI void GLAPIENTRY glReadBuffer(GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    if (buffer_checks(ctx, mode))
        ctx->misc.read_buffer = mode;
}

GLAPI void GLAPIENTRY glSampleCoverage(GLclampf value, GLboolean invert)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    ctx->misc.sample_coverage_value = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f;
    ctx->misc.sample_coverage_invert = invert != GL_FALSE;
}

bool *misc_state_capability(struct gl_context *ctx, GLenum cap)
{
    struct misc_state *m = &ctx->misc;
    switch (cap) {
    case GL_MULTISAMPLE:              return &m->multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &m->sample_alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE:      return &m->sample_alpha_to_one;
    case GL_SAMPLE_COVERAGE:          return &m->sample_coverage;
    case GL_SAMPLE_COVERAGE_INVERT:   return &m->sample_coverage_invert;
    default:                          return NULL;
    }
}

bool misc_state_get(const struct gl_context *ctx, GLenum pname, GLdouble *value, int *count)
{
    const struct misc_state *m = &ctx->misc;
    *count = 1;
    switch (pname) {
    case GL_PERSPECTIVE_CORRECTION_HINT: *value = m->hint_perspective; return true;
    case GL_POINT_SMOOTH_HINT:           *value = m->hint_point_smooth; return true;
    case GL_LINE_SMOOTH_HINT:            *value = m->hint_line_smooth; return true;
    case GL_POLYGON_SMOOTH_HINT:         *value = m->hint_polygon_smooth; return true;
    case GL_FOG_HINT:                    *value = m->hint_fog; return true;
    case GL_GENERATE_MIPMAP_HINT:        *value = m->hint_generate_mipmap; return true;
    case GL_TEXTURE_COMPRESSION_HINT:    *value = m->hint_texture_compression; return true;
    case GL_CURRENT_INDEX:               *value = m->current_index; return true;
    case GL_INDEX_CLEAR_VALUE:           *value = m->clear_index; return true;
    case GL_DRAW_BUFFER:                 *value = m->draw_buffer; return true;
    case GL_READ_BUFFER:                 *value = m->read_buffer; return true;
    case GL_SAMPLE_COVERAGE_VALUE:       *value = m->sample_coverage_value; return true;
    case GL_SAMPLE_COVERAGE_INVERT:      *value = m->sample_coverage_invert; return true;
    case GL_MULTISAMPLE:                 *value = m->multisample; return true;
    case GL_SAMPLE_ALPHA_TO_COVERAGE:    *value = m->sample_alpha_to_coverage; return true;
    case GL_SAMPLE_ALPHA_TO_ONE:         *value = m->sample_alpha_to_one; return true;
    case GL_SAMPLE_COVERAGE:             *value = m->sample_coverage; return true;
    case GL_SAMPLE_BUFFERS:              *value = 0; return true;
    case GL_SAMPLES:                     *value = 0; return true;
    default:                             return false;
    }
}
