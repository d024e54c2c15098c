/*
 * attrib_stack.c — glPushAttrib / glPopAttrib (GL 1.5 §6.1.14).  Which state each group holds is the
 * attribute column of GL 1.5 tables 6.5-6.30; what a pop does beyond copying values back follows
 * Mesa 22.3, measured against OSMesa (docs/llvmpipe-measured.md, "Attribute stack"):
 *   - groups are restored in the order accum, colour buffer, current, depth, enable, eval, fog, hint,
 *     lighting, line, list, pixel mode, point, polygon, stipple, scissor, stencil, transform, texture,
 *     viewport, multisample;
 *   - enables go through the same path as glEnable (GL_COLOR_MATERIAL copies the current colour);
 *   - light positions and spot directions, clip planes and texgen eye planes come back as they were
 *     stored, in eye space, not transformed again by the current modelview;
 *   - GL_TEXTURE_BIT rebinds each unit's textures by name and gives the bound objects back their
 *     sampler state; the active texture unit is restored last;
 *   - a pop restores only the groups changed since the last push or pop (Mesa's PopAttribState; see
 *     changed_groups below), so a change made inside an inner push/pop of other groups survives;
 *   - GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW at a full / empty stack; inside glBegin/glEnd both raise
 *     GL_INVALID_OPERATION.  Both are compiled into display lists (gen_api.py).
 * Derived state is rebuilt per draw from the values restored here (vertex_stage_prepare, the
 * stipple upload check, texture completeness), so a pop needs only to flush the pending vertices.
 */
#include "context/context.h"
#include "state/attrib_stack.h"
#include "state/enable.h"

#include <stdlib.h>
#include <string.h>

/* GL_MULTISAMPLE_BIT is GL 1.3; gl.h carries it, but keep the value at hand for older headers. */
#ifndef GL_MULTISAMPLE_BIT
#define GL_MULTISAMPLE_BIT 0x20000000
#endif

/* Every capability of GL_ENABLE_BIT that is not per texture unit (GL 1.5 table 6.x "enable" entries). */
static const GLenum enable_caps[] = {
    GL_ALPHA_TEST, GL_BLEND,
    GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
    GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7,
    GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_LIGHTING,
    GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
    GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_INDEX_LOGIC_OP, GL_COLOR_LOGIC_OP,
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
    GL_AUTO_NORMAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_POINT_SMOOTH, GL_POINT_SPRITE,
    GL_POLYGON_OFFSET_POINT, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
    /* not GL_SAMPLE_COVERAGE_INVERT: Mesa's enable group leaves it out (measured) */
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
};
#define ENABLE_CAP_COUNT (sizeof(enable_caps) / sizeof(enable_caps[0]))

/* Per texture unit enables, in the order they are restored. */
static const GLenum unit_caps[] = {
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q,
};
#define UNIT_CAP_COUNT (sizeof(unit_caps) / sizeof(unit_caps[0]))

struct saved_unit {
    struct texture_unit unit;          /* enables, environment, texgen (the bindings are kept by name) */
    GLuint name_1d, name_2d;
    struct sampler_state sampler_1d, sampler_2d;
};

struct attrib_entry {
    GLbitfield mask;
    GLbitfield old_changed;            /* the changed groups at the push (Mesa: OldPopAttribStateMask) */

    /* GL_ACCUM_BUFFER_BIT */
    GLfloat clear_accum[4];

    /* GL_COLOR_BUFFER_BIT */
    struct {
        GLuint clear_index;
        GLfloat clear_color[4];
        GLuint index_mask;
        GLboolean color_mask[4];
        GLenum draw_buffer;
        bool alpha_test;
        GLenum alpha_func;
        GLfloat alpha_ref;
        bool blend;
        GLenum blend_src_rgb, blend_dst_rgb, blend_src_a, blend_dst_a, blend_eq_rgb, blend_eq_a;
        GLfloat blend_color[4];
        bool index_logic_op, color_logic_op;
        GLenum logic_op;
        bool dither;
        GLenum clamp_fragment_color, clamp_read_color;
    } color;

    /* GL_CURRENT_BIT */
    struct current_attribs current;
    GLfloat current_index;
    struct raster_pos raster;

    /* GL_DEPTH_BUFFER_BIT */
    struct {
        bool test, mask;
        GLenum func;
        GLdouble clear;
    } depth;

    /* GL_ENABLE_BIT */
    bool enables[ENABLE_CAP_COUNT];
    bool unit_enables[MYGL_MAX_TEXTURE_UNITS][UNIT_CAP_COUNT];

    /* GL_EVAL_BIT: the map enables and the grids (the control points are not attribute state) */
    struct {
        bool map1_on[EVAL_TARGETS], map2_on[EVAL_TARGETS], auto_normal;
        GLint grid1_un, grid2_un, grid2_vn;
        GLfloat grid1_u1, grid1_u2, grid1_du;
        GLfloat grid2_u1, grid2_u2, grid2_du, grid2_v1, grid2_v2, grid2_dv;
    } eval;

    /* GL_FOG_BIT */
    struct fog_state fog;

    /* GL_HINT_BIT */
    struct {
        GLenum perspective, point_smooth, line_smooth, polygon_smooth, fog, generate_mipmap,
               texture_compression;
        GLenum lp_line_smooth, lp_point_smooth;
    } hint;

    /* GL_LIGHTING_BIT */
    struct {
        bool enabled;
        struct light light[MYGL_MAX_LIGHTS];
        GLfloat model_ambient[4];
        bool local_viewer, two_side;
        GLenum color_control;
        struct material material[2];
        bool color_material;
        GLenum cm_face, cm_mode;
        GLenum shade_model, provoking_vertex, clamp_vertex_color;
    } lighting;

    /* GL_LINE_BIT */
    struct {
        GLfloat width;
        bool smooth, stipple;
        GLint factor;
        GLushort pattern;
    } line;

    /* GL_LIST_BIT */
    GLuint list_base;

    /* GL_PIXEL_MODE_BIT (the pixel maps are not attribute state) */
    struct {
        GLenum read_buffer;
        GLfloat zoom_x, zoom_y;
        bool map_color, map_stencil;
        GLint index_shift, index_offset;
        GLfloat scale[4], bias[4];
        GLfloat depth_scale, depth_bias;
    } pixel;

    /* GL_POINT_BIT */
    struct {
        GLfloat size;
        bool smooth, sprite;
        GLfloat size_min, size_max, fade_threshold, attenuation[3];
        GLenum sprite_origin;
    } point;

    /* GL_POLYGON_BIT */
    struct {
        bool cull;
        GLenum cull_face, front_face;
        GLenum mode[2];
        bool smooth, stipple;
        bool offset_fill, offset_line, offset_point;
        GLfloat offset_factor, offset_units, offset_clamp;
    } polygon;

    /* GL_POLYGON_STIPPLE_BIT */
    GLubyte stipple[32 * 4];

    /* GL_SCISSOR_BIT */
    bool scissor_test;
    GLint scissor[4];

    /* GL_STENCIL_BUFFER_BIT */
    bool stencil_test;
    struct stencil_face stencil[2];
    GLint clear_stencil;

    /* GL_TEXTURE_BIT */
    int active_texture;
    struct saved_unit units[MYGL_MAX_TEXTURE_UNITS];

    /* GL_TRANSFORM_BIT */
    struct {
        GLenum matrix_mode;
        bool clip_on[MYGL_MAX_CLIP_PLANES];
        GLfloat clip_eye[MYGL_MAX_CLIP_PLANES][4];
        bool normalize, rescale_normal;
    } transform;

    /* GL_VIEWPORT_BIT */
    GLint viewport[4];
    GLdouble depth_range[2];

    /* GL_MULTISAMPLE_BIT */
    GLfloat sample_coverage_value;
    bool sample_coverage_invert;
    bool multisample[4];               /* GL_MULTISAMPLE, alpha to coverage, alpha to one, coverage */
};

void attrib_stack_init(struct gl_context *ctx)
{
    ctx->attrib.flushed_current = ctx->current;
    ctx->attrib.flushed_index = ctx->misc.current_index;
}

void attrib_stack_flush_current(struct gl_context *ctx)
{
    struct attrib_stack *st = &ctx->attrib;
    if (memcmp(&st->flushed_current, &ctx->current, sizeof(ctx->current)) != 0 ||
        st->flushed_index != ctx->misc.current_index)
        st->changed_base |= GL_CURRENT_BIT;
    st->flushed_current = ctx->current;
    st->flushed_index = ctx->misc.current_index;
}

void attrib_stack_free(struct attrib_stack *st)
{
    free(st->snapshot);
    free(st->scratch);
    st->snapshot = st->scratch = NULL;
    for (int i = 0; i < MYGL_MAX_ATTRIB_STACK_DEPTH; i++) {
        free(st->entries[i]);
        st->entries[i] = NULL;
    }
    st->depth = 0;
}

/* The flag glIsEnabled(cap) reads (the per-unit caps: on the active unit). */
static bool enabled_now(GLenum cap)
{
    return glIsEnabled(cap) == GL_TRUE;
}

/* The groups that are plain values: one function per group moves them between the context and the
 * entry, `save` giving the direction. */
#define XFER(live, saved) \
    do { if (save) memcpy(&(saved), &(live), sizeof(saved)); else memcpy(&(live), &(saved), sizeof(live)); } while (0)

static void xfer_color(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct fragops_state *o = &ctx->ops;
    XFER(ctx->misc.clear_index, e->color.clear_index);
    XFER(ctx->clear.color, e->color.clear_color);
    XFER(o->index_mask, e->color.index_mask);
    XFER(o->color_mask, e->color.color_mask);
    XFER(ctx->misc.draw_buffer, e->color.draw_buffer);
    XFER(o->alpha_test, e->color.alpha_test);
    XFER(o->alpha_func, e->color.alpha_func);
    XFER(o->alpha_ref, e->color.alpha_ref);
    XFER(o->blend, e->color.blend);
    XFER(o->blend_src_rgb, e->color.blend_src_rgb);
    XFER(o->blend_dst_rgb, e->color.blend_dst_rgb);
    XFER(o->blend_src_a, e->color.blend_src_a);
    XFER(o->blend_dst_a, e->color.blend_dst_a);
    XFER(o->blend_eq_rgb, e->color.blend_eq_rgb);
    XFER(o->blend_eq_a, e->color.blend_eq_a);
    XFER(o->blend_color, e->color.blend_color);
    XFER(o->index_logic_op, e->color.index_logic_op);
    XFER(o->color_logic_op, e->color.color_logic_op);
    XFER(o->logic_op, e->color.logic_op);
    XFER(ctx->fragment.dither, e->color.dither);
    XFER(ctx->fragment.clamp_fragment_color, e->color.clamp_fragment_color);
    XFER(ctx->fragment.clamp_read_color, e->color.clamp_read_color);
}

static void xfer_eval(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct eval_state *ev = &ctx->eval;
    XFER(ev->map1_on, e->eval.map1_on);
    XFER(ev->map2_on, e->eval.map2_on);
    XFER(ev->auto_normal, e->eval.auto_normal);
    XFER(ev->grid1_un, e->eval.grid1_un);
    XFER(ev->grid1_u1, e->eval.grid1_u1);
    XFER(ev->grid1_u2, e->eval.grid1_u2);
    XFER(ev->grid1_du, e->eval.grid1_du);
    XFER(ev->grid2_un, e->eval.grid2_un);
    XFER(ev->grid2_vn, e->eval.grid2_vn);
    XFER(ev->grid2_u1, e->eval.grid2_u1);
    XFER(ev->grid2_u2, e->eval.grid2_u2);
    XFER(ev->grid2_du, e->eval.grid2_du);
    XFER(ev->grid2_v1, e->eval.grid2_v1);
    XFER(ev->grid2_v2, e->eval.grid2_v2);
    XFER(ev->grid2_dv, e->eval.grid2_dv);
}

static void xfer_hints(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct misc_state *m = &ctx->misc;
    XFER(m->hint_perspective, e->hint.perspective);
    XFER(m->hint_point_smooth, e->hint.point_smooth);
    XFER(m->hint_line_smooth, e->hint.line_smooth);
    XFER(m->hint_polygon_smooth, e->hint.polygon_smooth);
    XFER(m->hint_fog, e->hint.fog);
    XFER(m->hint_generate_mipmap, e->hint.generate_mipmap);
    XFER(m->hint_texture_compression, e->hint.texture_compression);
    XFER(ctx->lines_points.line_smooth_hint, e->hint.lp_line_smooth);
    XFER(ctx->lines_points.point_smooth_hint, e->hint.lp_point_smooth);
}

static void xfer_pixel(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct fragops_state *o = &ctx->ops;
    XFER(ctx->misc.read_buffer, e->pixel.read_buffer);
    XFER(o->zoom_x, e->pixel.zoom_x);
    XFER(o->zoom_y, e->pixel.zoom_y);
    XFER(o->map_color, e->pixel.map_color);
    XFER(o->map_stencil, e->pixel.map_stencil);
    XFER(o->index_shift, e->pixel.index_shift);
    XFER(o->index_offset, e->pixel.index_offset);
    XFER(o->scale, e->pixel.scale);
    XFER(o->bias, e->pixel.bias);
    XFER(o->depth_scale, e->pixel.depth_scale);
    XFER(o->depth_bias, e->pixel.depth_bias);
}

static void xfer_lines(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct lines_points_state *lp = &ctx->lines_points;
    XFER(lp->line_width, e->line.width);
    XFER(lp->line_smooth, e->line.smooth);
    XFER(lp->line_stipple, e->line.stipple);
    XFER(lp->stipple_factor, e->line.factor);
    XFER(lp->stipple_pattern, e->line.pattern);
}

static void xfer_points(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct lines_points_state *lp = &ctx->lines_points;
    XFER(lp->point_size, e->point.size);
    XFER(lp->point_smooth, e->point.smooth);
    XFER(lp->point_sprite, e->point.sprite);
    XFER(lp->point_size_min, e->point.size_min);
    XFER(lp->point_size_max, e->point.size_max);
    XFER(lp->point_fade_threshold, e->point.fade_threshold);
    XFER(lp->point_attenuation, e->point.attenuation);
    XFER(lp->point_sprite_origin, e->point.sprite_origin);
}

static void xfer_polygon(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    struct fragops_state *o = &ctx->ops;
    XFER(ctx->polygon.cull_enabled, e->polygon.cull);
    XFER(ctx->polygon.cull_face, e->polygon.cull_face);
    XFER(ctx->polygon.front_face, e->polygon.front_face);
    XFER(ctx->lines_points.polygon_mode, e->polygon.mode);
    XFER(ctx->lines_points.polygon_smooth, e->polygon.smooth);
    XFER(o->poly_stipple, e->polygon.stipple);
    XFER(o->offset_fill, e->polygon.offset_fill);
    XFER(o->offset_line, e->polygon.offset_line);
    XFER(o->offset_point, e->polygon.offset_point);
    XFER(o->offset_factor, e->polygon.offset_factor);
    XFER(o->offset_units, e->polygon.offset_units);
    XFER(o->offset_clamp, e->polygon.offset_clamp);
}

/* Clip planes come back as stored, in eye space (not transformed again by the current modelview). */
static void xfer_transform(struct gl_context *ctx, struct attrib_entry *e, bool save)
{
    XFER(ctx->transform.matrix_mode, e->transform.matrix_mode);
    XFER(ctx->ops.clip_on, e->transform.clip_on);
    XFER(ctx->ops.clip_eye, e->transform.clip_eye);
    XFER(ctx->lighting.normalize, e->transform.normalize);
    XFER(ctx->lighting.rescale_normal, e->transform.rescale_normal);
}

/* Groups held in a single place: accum, current, depth, fog, list, stipple, scissor, stencil, viewport,
 * multisample. */
static void xfer_simple(struct gl_context *ctx, struct attrib_entry *e, GLbitfield mask, bool save)
{
    if (mask & GL_ACCUM_BUFFER_BIT)
        XFER(ctx->ops.clear_accum, e->clear_accum);
    if (mask & GL_CURRENT_BIT) {
        XFER(ctx->current, e->current);
        XFER(ctx->misc.current_index, e->current_index);
        XFER(ctx->ops.raster, e->raster);
    }
    if (mask & GL_DEPTH_BUFFER_BIT) {
        XFER(ctx->fragment.depth_test, e->depth.test);
        XFER(ctx->fragment.depth_mask, e->depth.mask);
        XFER(ctx->fragment.depth_func, e->depth.func);
        XFER(ctx->clear.depth, e->depth.clear);
    }
    if (mask & GL_FOG_BIT)
        XFER(ctx->fog, e->fog);   /* its per-draw constants are rebuilt by fog_prepare */
    if (mask & GL_LIST_BIT)
        XFER(ctx->dlist.base, e->list_base);
    if (mask & GL_POLYGON_STIPPLE_BIT)
        XFER(ctx->ops.stipple, e->stipple);
    if (mask & GL_SCISSOR_BIT) {
        XFER(ctx->ops.scissor_test, e->scissor_test);
        XFER(ctx->ops.scissor, e->scissor);
    }
    if (mask & GL_STENCIL_BUFFER_BIT) {
        XFER(ctx->ops.stencil_test, e->stencil_test);
        XFER(ctx->ops.stencil, e->stencil);
        XFER(ctx->ops.clear_stencil, e->clear_stencil);
    }
    if (mask & GL_VIEWPORT_BIT) {
        XFER(ctx->transform.viewport, e->viewport);
        XFER(ctx->transform.depth_range, e->depth_range);
    }
    if (mask & GL_MULTISAMPLE_BIT) {
        XFER(ctx->misc.sample_coverage_value, e->sample_coverage_value);
        XFER(ctx->misc.sample_coverage_invert, e->sample_coverage_invert);
        XFER(ctx->misc.multisample, e->multisample[0]);
        XFER(ctx->misc.sample_alpha_to_coverage, e->multisample[1]);
        XFER(ctx->misc.sample_alpha_to_one, e->multisample[2]);
        XFER(ctx->misc.sample_coverage, e->multisample[3]);
    }
}

/* ---- push ------------------------------------------------------------------------------- */

static void save_enables(struct gl_context *ctx, struct attrib_entry *e)
{
    for (size_t i = 0; i < ENABLE_CAP_COUNT; i++)
        e->enables[i] = enabled_now(enable_caps[i]);
    const int active = ctx->transform.active_texture;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        ctx->transform.active_texture = u;
        for (size_t i = 0; i < UNIT_CAP_COUNT; i++)
            e->unit_enables[u][i] = enabled_now(unit_caps[i]);
    }
    ctx->transform.active_texture = active;
}

static void save_lighting(struct gl_context *ctx, struct attrib_entry *e)
{
    struct lighting_state *ls = &ctx->lighting;
    lighting_sync_color_material(ctx);   /* the material as Mesa's FLUSH_CURRENT leaves it */
    e->lighting.enabled = ls->enabled;
    memcpy(e->lighting.light, ls->light, sizeof(e->lighting.light));
    memcpy(e->lighting.model_ambient, ls->model_ambient, sizeof(e->lighting.model_ambient));
    e->lighting.local_viewer = ls->local_viewer;
    e->lighting.two_side = ls->two_side;
    e->lighting.color_control = ls->color_control;
    memcpy(e->lighting.material, ls->material, sizeof(e->lighting.material));
    e->lighting.color_material = ls->color_material;
    e->lighting.cm_face = ls->cm_face;
    e->lighting.cm_mode = ls->cm_mode;
    e->lighting.shade_model = ctx->polygon.shade_model;
    e->lighting.provoking_vertex = ctx->polygon.provoking_vertex;
    e->lighting.clamp_vertex_color = ctx->fragment.clamp_vertex_color;
}

static void save_texture(const struct gl_context *ctx, struct attrib_entry *e)
{
    e->active_texture = ctx->transform.active_texture;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        const struct texture_unit *tu = &ctx->texture.unit[u];
        struct saved_unit *s = &e->units[u];
        s->unit = *tu;
        s->name_1d = tu->bound_1d->name;
        s->name_2d = tu->bound_2d->name;
        s->sampler_1d = tu->bound_1d->sampler;
        s->sampler_2d = tu->bound_2d->sampler;
    }
}

/* Every group's state into `e` (zeroed first, so that padding compares equal). */
static void save_groups(struct gl_context *ctx, struct attrib_entry *e, GLbitfield mask)
{
    memset(e, 0, sizeof(*e));
    e->mask = mask;
    xfer_simple(ctx, e, mask, true);
    if (mask & GL_COLOR_BUFFER_BIT)
        xfer_color(ctx, e, true);
    if (mask & GL_ENABLE_BIT)
        save_enables(ctx, e);
    if (mask & GL_EVAL_BIT)
        xfer_eval(ctx, e, true);
    if (mask & GL_HINT_BIT)
        xfer_hints(ctx, e, true);
    if (mask & GL_LIGHTING_BIT)
        save_lighting(ctx, e);
    if (mask & GL_LINE_BIT)
        xfer_lines(ctx, e, true);
    if (mask & GL_POINT_BIT)
        xfer_points(ctx, e, true);
    if (mask & GL_PIXEL_MODE_BIT)
        xfer_pixel(ctx, e, true);
    if (mask & GL_POLYGON_BIT)
        xfer_polygon(ctx, e, true);
    if (mask & GL_TEXTURE_BIT)
        save_texture(ctx, e);
    if (mask & GL_TRANSFORM_BIT)
        xfer_transform(ctx, e, true);
}

/* Mesa 22.3 restores at a pop only the groups changed since the last push or pop (ctx->PopAttribState:
 * cleared at a push, set back to the pushed level's value at its pop, so that changes made between an
 * inner push and pop of other groups are not undone by an outer pop; measured).  Mesa sets a group's
 * bit in its setters; mygl compares the state with a snapshot taken at the last push or pop instead:
 * changed = changed_base | (groups that differ from the snapshot). */
static bool group_differs(const struct attrib_entry *a, const struct attrib_entry *b, GLbitfield bit)
{
#define DIFF(field) (memcmp(&a->field, &b->field, sizeof(a->field)) != 0)
    switch (bit) {
    case GL_ACCUM_BUFFER_BIT:     return DIFF(clear_accum);
    case GL_COLOR_BUFFER_BIT:     return DIFF(color);
    case GL_CURRENT_BIT:          return DIFF(raster);   /* the attributes: attrib_stack_flush_current */
    case GL_DEPTH_BUFFER_BIT:     return DIFF(depth);
    case GL_ENABLE_BIT:           return DIFF(enables) || DIFF(unit_enables);
    case GL_EVAL_BIT:             return DIFF(eval);
    case GL_FOG_BIT:              return DIFF(fog.enabled) || DIFF(fog.mode) || DIFF(fog.density) ||
                                         DIFF(fog.start) || DIFF(fog.end) || DIFF(fog.index) ||
                                         DIFF(fog.color_unclamped) || DIFF(fog.coord_src);
    case GL_HINT_BIT:             return DIFF(hint);
    case GL_LIGHTING_BIT:         return DIFF(lighting);
    case GL_LINE_BIT:             return DIFF(line);
    case GL_LIST_BIT:             return DIFF(list_base);
    case GL_PIXEL_MODE_BIT:       return DIFF(pixel);
    case GL_POINT_BIT:            return DIFF(point);
    case GL_POLYGON_BIT:          return DIFF(polygon);
    case GL_POLYGON_STIPPLE_BIT:  return DIFF(stipple);
    case GL_SCISSOR_BIT:          return DIFF(scissor_test) || DIFF(scissor);
    case GL_STENCIL_BUFFER_BIT:   return DIFF(stencil_test) || DIFF(stencil) || DIFF(clear_stencil);
    case GL_TEXTURE_BIT:          return DIFF(active_texture) || DIFF(units);
    case GL_TRANSFORM_BIT:        return DIFF(transform);
    case GL_VIEWPORT_BIT:         return DIFF(viewport) || DIFF(depth_range);
    case GL_MULTISAMPLE_BIT:      return DIFF(sample_coverage_value) || DIFF(sample_coverage_invert) ||
                                         DIFF(multisample);
    default:                      return false;
    }
#undef DIFF
}

static GLbitfield changed_groups(struct gl_context *ctx)
{
    struct attrib_stack *st = &ctx->attrib;
    if (!st->snapshot || !st->scratch)
        return GL_ALL_ATTRIB_BITS;
    save_groups(ctx, st->scratch, GL_ALL_ATTRIB_BITS);
    GLbitfield changed = st->changed_base;
    for (int b = 0; b < 32; b++) {
        const GLbitfield bit = 1u << b;
        if (group_differs(st->scratch, st->snapshot, bit))
            changed |= bit;
    }
    return changed;
}

static void take_snapshot(struct gl_context *ctx, GLbitfield changed_base)
{
    struct attrib_stack *st = &ctx->attrib;
    if (!st->snapshot)
        st->snapshot = malloc(sizeof(*st->snapshot));
    if (!st->scratch)
        st->scratch = malloc(sizeof(*st->scratch));
    st->changed_base = changed_base;
    if (st->snapshot)
        save_groups(ctx, st->snapshot, GL_ALL_ATTRIB_BITS);
}

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct attrib_stack *st = &ctx->attrib;
    if (st->depth >= MYGL_MAX_ATTRIB_STACK_DEPTH) {
        gl_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    struct attrib_entry *e = st->entries[st->depth];
    if (!e) {
        e = malloc(sizeof(*e));
        if (!e) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        st->entries[st->depth] = e;
    }
    const GLbitfield changed = changed_groups(ctx);
    if (mask & (GL_CURRENT_BIT | GL_LIGHTING_BIT))
        attrib_stack_flush_current(ctx);   /* Mesa's FLUSH_CURRENT, after it noted the changed groups */
    save_groups(ctx, e, mask);
    e->old_changed = changed;
    st->depth++;
    take_snapshot(ctx, 0);
}

/* ---- pop -------------------------------------------------------------------------------- */

static void restore_enables(struct gl_context *ctx, const struct attrib_entry *e)
{
    for (size_t i = 0; i < ENABLE_CAP_COUNT; i++)
        enable_set(ctx, enable_caps[i], e->enables[i]);
    const int active = ctx->transform.active_texture;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        ctx->transform.active_texture = u;
        for (size_t i = 0; i < UNIT_CAP_COUNT; i++)
            enable_set(ctx, unit_caps[i], e->unit_enables[u][i]);
    }
    ctx->transform.active_texture = active;
}

static void restore_lighting(struct gl_context *ctx, const struct attrib_entry *e)
{
    struct lighting_state *ls = &ctx->lighting;
    ls->enabled = e->lighting.enabled;
    memcpy(ls->light, e->lighting.light, sizeof(ls->light));   /* eye-space positions, as stored */
    memcpy(ls->model_ambient, e->lighting.model_ambient, sizeof(ls->model_ambient));
    ls->local_viewer = e->lighting.local_viewer;
    ls->two_side = e->lighting.two_side;
    ls->color_control = e->lighting.color_control;
    ctx->polygon.shade_model = e->lighting.shade_model;
    ctx->polygon.provoking_vertex = e->lighting.provoking_vertex;
    /* Mesa re-applies glColorMaterial and the GL_COLOR_MATERIAL enable (which copy the current
     * colour), then copies the saved material over the result: the material comes back as saved. */
    lighting_sync_color_material(ctx);
    ls->cm_face = e->lighting.cm_face;
    ls->cm_mode = e->lighting.cm_mode;
    ls->color_material = e->lighting.color_material;
    memcpy(ls->material, e->lighting.material, sizeof(ls->material));
    ctx->fragment.clamp_vertex_color = e->lighting.clamp_vertex_color;
}

/* Rebind the saved name on the active unit (glBindTexture's rules: a deleted name comes back as a
 * new, empty object) and give the object now bound the saved sampler state. */
static void rebind(struct gl_context *ctx, GLenum target, GLuint name, const struct sampler_state *sampler)
{
    glBindTexture(target, name);
    struct texture_unit *tu = &ctx->texture.unit[ctx->transform.active_texture];
    struct texture_object *t = target == GL_TEXTURE_1D ? tu->bound_1d : tu->bound_2d;
    if (t->name == name)
        t->sampler = *sampler;
}

static void restore_texture(struct gl_context *ctx, const struct attrib_entry *e)
{
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        const struct saved_unit *s = &e->units[u];
        struct texture_unit *tu = &ctx->texture.unit[u];
        ctx->transform.active_texture = u;
        tu->enabled_1d = s->unit.enabled_1d;
        tu->enabled_2d = s->unit.enabled_2d;
        tu->env_mode = s->unit.env_mode;
        memcpy(tu->env_color, s->unit.env_color, sizeof(tu->env_color));
        tu->lod_bias = s->unit.lod_bias;
        memcpy(tu->gen_on, s->unit.gen_on, sizeof(tu->gen_on));
        memcpy(tu->gen, s->unit.gen, sizeof(tu->gen));   /* eye planes as stored, not re-transformed */
        rebind(ctx, GL_TEXTURE_1D, s->name_1d, &s->sampler_1d);
        rebind(ctx, GL_TEXTURE_2D, s->name_2d, &s->sampler_2d);
    }
    ctx->transform.active_texture = e->active_texture;
}

GLAPI void GLAPIENTRY glPopAttrib(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct attrib_stack *st = &ctx->attrib;
    if (st->depth == 0) {
        gl_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    FLUSH_VERTICES(ctx);
    if (st->entries[st->depth - 1]->mask & GL_CURRENT_BIT) {
        lighting_sync_color_material(ctx);   /* Mesa's FLUSH_CURRENT, before the changes are looked at */
        attrib_stack_flush_current(ctx);
    }
    const GLbitfield changed = changed_groups(ctx);
    struct attrib_entry *e = st->entries[--st->depth];
    const GLbitfield mask = e->mask & changed;
    /* Mesa's order: accum, colour buffer, current, depth, enable, eval, fog, hint, lighting, line, list,
     * pixel mode, point, polygon, stipple, scissor, stencil, transform, texture, viewport, multisample;
     * only the enables, lighting and texture interact, and they keep that order here. */
    if (mask & GL_COLOR_BUFFER_BIT)
        xfer_color(ctx, e, false);
    xfer_simple(ctx, e, mask, false);
    if (mask & GL_ENABLE_BIT)
        restore_enables(ctx, e);
    if (mask & GL_EVAL_BIT)
        xfer_eval(ctx, e, false);
    if (mask & GL_HINT_BIT)
        xfer_hints(ctx, e, false);
    if (mask & GL_LIGHTING_BIT)
        restore_lighting(ctx, e);
    if (mask & GL_LINE_BIT)
        xfer_lines(ctx, e, false);
    if (mask & GL_PIXEL_MODE_BIT)
        xfer_pixel(ctx, e, false);
    if (mask & GL_POINT_BIT)
        xfer_points(ctx, e, false);
    if (mask & GL_POLYGON_BIT)
        xfer_polygon(ctx, e, false);
    if (mask & GL_TRANSFORM_BIT)
        xfer_transform(ctx, e, false);
    if (mask & GL_TEXTURE_BIT)
        restore_texture(ctx, e);
    if (mask & GL_CURRENT_BIT) {
        ctx->attrib.flushed_current = ctx->current;
        ctx->attrib.flushed_index = ctx->misc.current_index;
    }
    take_snapshot(ctx, e->old_changed);
}
