/*
 * feedback.c — feedback and selection.
 *
 * Feedback vertices are reported as Mesa's st feedback stage reports them: window x, y flipped back
 * to GL's y-up as (float)height - y, z, and 1/(1/w); the colour is the primary colour varying; the
 * texture coordinate is the unit-0 varying, or the vertex's own (untransformed) texture coordinate
 * when the vertex stage did not produce one (texturing off) — llvmpipe-texture-facts §7; that it is
 * the per-vertex input rather than the current value was measured with evaluated texture coordinates
 * (docs/llvmpipe-measured.md, "Evaluators").
 * Selection hit records store z as (GLuint)((GLfloat)0xffffffff * z) (main/feedback.c); the float
 * product of 1.0 is 2^32, whose conversion wraps to 0 on x86-64, as Mesa's does.
 */
#include "feedback/feedback.h"
#include "context/context.h"

#include <string.h>

void feedback_init(struct feedback_state *fs)
{
    memset(fs, 0, sizeof(*fs));
    fs->render_mode = GL_RENDER;
    fs->type = GL_2D;              /* GL_FEEDBACK_BUFFER_TYPE before any glFeedbackBuffer (measured) */
    fs->hit_min_z = 1.0f;
    fs->hit_max_z = -1.0f;
}

static void token(struct feedback_state *fs, GLfloat value)
{
    if (fs->count < (GLuint)fs->size)
        fs->buffer[fs->count] = value;
    fs->count++;
}

static void feedback_vertex_color(struct gl_context *ctx, const struct vertex *v, int color_slot);

static void feedback_vertex(struct gl_context *ctx, const struct vertex *v)
{
    feedback_vertex_color(ctx, v, VARY_COLOR0);
}

/* color_slot: VARY_BCOLOR0 for a back-facing triangle under two-sided lighting (the draw module's
 * twoside stage runs before feedback: llvmpipe-lighting-facts §0.1). */
static void feedback_vertex_color(struct gl_context *ctx, const struct vertex *v, int color_slot)
{
    struct feedback_state *fs = &ctx->feedback;
    token(fs, v->win[0]);
    token(fs, (GLfloat)ctx->fb.height - v->win[1]);
    if (fs->type != GL_2D)
        token(fs, v->win[2]);
    if (fs->type == GL_4D_COLOR_TEXTURE)
        token(fs, 1.0f / v->win[3]);
    if (fs->type == GL_3D_COLOR || fs->type == GL_3D_COLOR_TEXTURE || fs->type == GL_4D_COLOR_TEXTURE)
        for (int i = 0; i < 4; i++)
            token(fs, v->vary[color_slot + i]);
    if (fs->type == GL_3D_COLOR_TEXTURE || fs->type == GL_4D_COLOR_TEXTURE) {
        const bool has_tex = ctx->draw.vary_mask & VARYMASK_TEX0;
        for (int i = 0; i < 4; i++)
            token(fs, has_tex ? v->vary[VARY_TEX0 + i] : v->texcoord[0][i]);
    }
}

static void update_hit(struct feedback_state *fs, GLfloat z)
{
    fs->hit_flag = true;
    if (z < fs->hit_min_z)
        fs->hit_min_z = z;
    if (z > fs->hit_max_z)
        fs->hit_max_z = z;
}

static void select_record(struct feedback_state *fs, GLuint value)
{
    if (fs->select_count < (GLuint)fs->select_size)
        fs->select_buffer[fs->select_count] = value;
    fs->select_count++;
}

static GLuint hit_z(GLfloat z)
{
    const float scaled = (GLfloat)0xffffffffu * z;
    /* Mesa's float-to-GLuint conversion is x86's 64-bit truncation: a NaN or a value outside the
     * 64-bit range (an infinite or huge window z) gives 0x8000000000000000, whose low 32 bits are 0.
     * The same here without C's undefined conversion. */
    if (!(scaled >= -9223372036854775808.0f && scaled < 9223372036854775808.0f))
        return 0;
    return (GLuint)(long long)scaled;
}

static void write_hit_record(struct feedback_state *fs)
{
    select_record(fs, fs->name_depth);
    select_record(fs, hit_z(fs->hit_min_z));
    select_record(fs, hit_z(fs->hit_max_z));
    for (GLuint i = 0; i < fs->name_depth; i++)
        select_record(fs, fs->name_stack[i]);
    fs->hits++;
    fs->hit_flag = false;
    fs->hit_min_z = 1.0f;
    fs->hit_max_z = -1.0f;
}

void feedback_triangle(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                       const struct vertex *v2)
{
    /* Culling happened in the pipeline (draw_pipe.c), as in the draw module's cull stage. */
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode == GL_SELECT) {
        update_hit(fs, v0->win[2]);
        update_hit(fs, v1->win[2]);
        update_hit(fs, v2->win[2]);
        return;
    }
    token(fs, (GLfloat)GL_POLYGON_TOKEN);
    token(fs, 3.0f);
    int color_slot = VARY_COLOR0;
    if (ctx->draw.two_sided) {
        /* The twoside stage's test on the cull stage's float determinant: back when det * sign < 0
         * with sign -1 for CCW fronts, so a zero determinant keeps the front colours. */
        const float ex = v0->win[0] - v2->win[0], ey = v0->win[1] - v2->win[1];
        const float fx = v1->win[0] - v2->win[0], fy = v1->win[1] - v2->win[1];
        const float det = ex * fy - ey * fx;
        if (ctx->polygon.front_face == GL_CCW ? det > 0.0f : det < 0.0f)
            color_slot = VARY_BCOLOR0;
    }
    feedback_vertex_color(ctx, v0, color_slot);
    feedback_vertex_color(ctx, v1, color_slot);
    feedback_vertex_color(ctx, v2, color_slot);
}

void feedback_new_primitive(struct gl_context *ctx)
{
    ctx->feedback.line_reset = true;
}

void feedback_line(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1)
{
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode == GL_SELECT) {
        update_hit(fs, v0->win[2]);
        update_hit(fs, v1->win[2]);
        return;
    }
    token(fs, (GLfloat)(fs->line_reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    fs->line_reset = false;
    feedback_vertex(ctx, v0);
    feedback_vertex(ctx, v1);
}

void feedback_point(struct gl_context *ctx, const struct vertex *v)
{
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode == GL_SELECT) {
        update_hit(fs, v->win[2]);
        return;
    }
    token(fs, (GLfloat)GL_POINT_TOKEN);
    feedback_vertex(ctx, v);
}

/* ---- entry points ---------------------------------------------------------------------------- */

GLAPI GLint GLAPIENTRY glRenderMode(GLenum mode)
{
    GET_CONTEXT_OR(ctx, 0);
    if (!context_outside_begin_end(ctx))
        return 0;
    FLUSH_VERTICES(ctx);
    struct feedback_state *fs = &ctx->feedback;
    GLint result = 0;
    switch (fs->render_mode) {
    case GL_SELECT:
        if (fs->hit_flag)
            write_hit_record(fs);
        result = fs->select_count > (GLuint)fs->select_size ? -1 : (GLint)fs->hits;
        fs->select_count = 0;
        fs->hits = 0;
        fs->name_depth = 0;
        break;
    case GL_FEEDBACK:
        result = fs->count > (GLuint)fs->size ? -1 : (GLint)fs->count;
        fs->count = 0;
        break;
    default:
        break;
    }
    switch (mode) {
    case GL_RENDER:
        break;
    case GL_SELECT:
        if (fs->select_size == 0)
            gl_error(ctx, GL_INVALID_OPERATION);   /* no glSelectBuffer yet */
        break;
    case GL_FEEDBACK:
        if (fs->size == 0)
            gl_error(ctx, GL_INVALID_OPERATION);   /* no glFeedbackBuffer yet */
        break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    fs->render_mode = mode;
    return result;
}

GLAPI void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode == GL_FEEDBACK) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (size < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!buffer && size > 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        size = 0;
    }
    switch (type) {
    case GL_2D: case GL_3D: case GL_3D_COLOR: case GL_3D_COLOR_TEXTURE: case GL_4D_COLOR_TEXTURE:
        break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    FLUSH_VERTICES(ctx);
    fs->type = type;
    fs->buffer = buffer;
    fs->size = size;
    fs->count = 0;
}

GLAPI void GLAPIENTRY glPassThrough(GLfloat value)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode == GL_FEEDBACK) {
        FLUSH_VERTICES(ctx);
        token(fs, (GLfloat)GL_PASS_THROUGH_TOKEN);
        token(fs, value);
    }
}

GLAPI void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint *buffer)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (size < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (fs->render_mode == GL_SELECT) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    fs->select_buffer = buffer;
    fs->select_size = buffer ? size : 0;
    fs->select_count = 0;
}

GLAPI void GLAPIENTRY glInitNames(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode != GL_SELECT)
        return;
    FLUSH_VERTICES(ctx);
    if (fs->hit_flag)
        write_hit_record(fs);
    fs->name_depth = 0;
    fs->hit_flag = false;
    fs->hit_min_z = 1.0f;
    fs->hit_max_z = 0.0f;
}

GLAPI void GLAPIENTRY glLoadName(GLuint name)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode != GL_SELECT)
        return;
    if (fs->name_depth == 0) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    FLUSH_VERTICES(ctx);
    if (fs->hit_flag)
        write_hit_record(fs);
    fs->name_stack[fs->name_depth - 1] = name;
}

GLAPI void GLAPIENTRY glPushName(GLuint name)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode != GL_SELECT)
        return;
    FLUSH_VERTICES(ctx);
    /* A push onto a full stack or a pop from an empty one writes no hit record (measured: the hits
     * before and after it make one record). */
    if (fs->name_depth >= MYGL_MAX_NAME_STACK_DEPTH) {
        gl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    if (fs->hit_flag)
        write_hit_record(fs);
    fs->name_stack[fs->name_depth++] = name;
}

GLAPI void GLAPIENTRY glPopName(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct feedback_state *fs = &ctx->feedback;
    if (fs->render_mode != GL_SELECT)
        return;
    FLUSH_VERTICES(ctx);
    if (fs->name_depth == 0) {
        gl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    if (fs->hit_flag)
        write_hit_record(fs);
    fs->name_depth--;
}
