/*
 * get.c — glGetBooleanv/Integerv/Floatv/Doublev.  Each state value is fetched once into a small
 * typed list and converted to the caller's type with GL's rules (GL 1.5 §6.1.2): integers and enums
 * convert exactly; floats round to the nearest integer; colours map [-1,1] linearly onto the integer
 * range; anything non-zero is GL_TRUE.
 */
#include "context/context.h"

#include <math.h>
#include <string.h>

/* KIND_SCALED: converted to integers like a colour, (GLint)(2147483647.0 * x), which Mesa also
 * applies to matrices (an identity reads back 0x7fffffff). */
enum value_kind { KIND_INT, KIND_FLOAT, KIND_SCALED, KIND_DOUBLE };

struct state_values {
    enum value_kind kind;
    int count;
    double v[16];
};

static void put_ints(struct state_values *s, int n, const GLint *v)
{
    s->kind = KIND_INT;
    s->count = n;
    for (int i = 0; i < n; i++)
        s->v[i] = v[i];
}

static void put_int(struct state_values *s, GLint v)
{
    put_ints(s, 1, &v);
}

/* An unsigned value (Mesa's TYPE_UINT): integers clamp to INT_MAX, floats and doubles convert. */
static void put_uint(struct state_values *s, GLuint v)
{
    s->kind = KIND_FLOAT;
    s->count = 1;
    s->v[0] = (double)v;
}

/* Mesa reports the stencil reference clamped to [0, 2^stencil bits - 1] (measured: 257 reads 255). */
static GLint stencil_ref(const struct gl_context *ctx, GLint ref)
{
    const int bits = ctx->fb.color ? ctx->fb.stencil_bits : ctx->osmesa.stencil_bits;
    const GLint max = bits > 0 ? (GLint)((1u << bits) - 1u) : 0;
    return ref < 0 ? 0 : ref > max ? max : ref;
}

static void put_floats(struct state_values *s, enum value_kind kind, int n, const GLfloat *v)
{
    s->kind = kind;
    s->count = n;
    for (int i = 0; i < n; i++)
        s->v[i] = v[i];
}

/* GL_CLAMP_FRAGMENT_COLOR: TRUE, or FIXED_ONLY with a fixed-point colour buffer (all of mygl's so far). */
static bool fragment_colors_clamped(const struct gl_context *ctx)
{
    return ctx->fragment.clamp_fragment_color != GL_FALSE;
}

/* The clear and blend colours are stored unclamped and read back clamped while fragment colours are
 * clamped (Mesa's get.c; measured for both). */
static void put_color(const struct gl_context *ctx, struct state_values *s, const GLfloat *color)
{
    GLfloat c[4];
    for (int i = 0; i < 4; i++) {
        c[i] = color[i];
        if (fragment_colors_clamped(ctx))
            c[i] = c[i] > 0.0f ? (c[i] < 1.0f ? c[i] : 1.0f) : 0.0f;
    }
    put_floats(s, KIND_SCALED, 4, c);
}

/* GL_RED_BITS .. GL_ALPHA_BITS of the bound buffer (measured): 8, 16 or 32 per channel by type, 5/6/5/0
 * for RGB_565, and no alpha bits for OSMESA_RGB. */
static int color_bits(const struct gl_context *ctx, GLenum pname)
{
    const bool alpha = pname == GL_ALPHA_BITS;
    switch (ctx->fb.color_type) {
    case FB_COLOR_B5G6R5: return pname == GL_GREEN_BITS ? 6 : alpha ? 0 : 5;
    case FB_COLOR_UNORM16: return alpha && ctx->osmesa.format == OSMESA_RGB ? 0 : 16;
    case FB_COLOR_FLOAT32: return alpha && ctx->osmesa.format == OSMESA_RGB ? 0 : 32;
    default: return alpha && ctx->osmesa.format == OSMESA_RGB && ctx->fb.color ? 0 : 8;
    }
}

static const struct gl_matrix *stack_top_const(const struct matrix_stack *st)
{
    return &st->stack[st->depth];
}

static void put_matrix(struct state_values *s, const GLfloat *m, bool transpose)
{
    s->kind = KIND_SCALED;
    s->count = 16;
    for (int i = 0; i < 16; i++)
        s->v[i] = transpose ? m[(i % 4) * 4 + i / 4] : m[i];
}

static const struct matrix_stack *texture_stack(const struct gl_context *ctx)
{
    return &ctx->transform.texture[ctx->transform.active_texture];
}

/* Fetch the value(s) of pname; false if mygl does not know the name. */
static bool fetch_state(const struct gl_context *ctx, GLenum pname, struct state_values *s)
{
    const struct transform_state *t = &ctx->transform;
    const struct framebuffer *fb = &ctx->fb;
    switch (pname) {
    /* Transform */
    case GL_MATRIX_MODE:                 put_int(s, (GLint)t->matrix_mode); return true;
    case GL_MODELVIEW_MATRIX:            put_matrix(s, stack_top_const(&t->modelview)->m, false); return true;
    case GL_PROJECTION_MATRIX:           put_matrix(s, stack_top_const(&t->projection)->m, false); return true;
    case GL_TEXTURE_MATRIX:              put_matrix(s, stack_top_const(texture_stack(ctx))->m, false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX:  put_matrix(s, stack_top_const(&t->modelview)->m, true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: put_matrix(s, stack_top_const(&t->projection)->m, true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX:    put_matrix(s, stack_top_const(texture_stack(ctx))->m, true); return true;
    case GL_MODELVIEW_STACK_DEPTH:       put_int(s, t->modelview.depth + 1); return true;
    case GL_PROJECTION_STACK_DEPTH:      put_int(s, t->projection.depth + 1); return true;
    case GL_TEXTURE_STACK_DEPTH:         put_int(s, texture_stack(ctx)->depth + 1); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH:   put_int(s, MYGL_MAX_MODELVIEW_STACK_DEPTH); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH:  put_int(s, MYGL_MAX_PROJECTION_STACK_DEPTH); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH:     put_int(s, MYGL_MAX_TEXTURE_STACK_DEPTH); return true;
    case GL_VIEWPORT:                    put_ints(s, 4, t->viewport); return true;
    case GL_DEPTH_RANGE:
        /* Depth values read back as integers are scaled like colours (Mesa: FLOAT_TO_INT). */
        s->kind = KIND_SCALED;
        s->count = 2;
        s->v[0] = t->depth_range[0];
        s->v[1] = t->depth_range[1];
        return true;

    /* Polygons and fragments */
    case GL_SHADE_MODEL:         put_int(s, (GLint)ctx->polygon.shade_model); return true;
    case GL_PROVOKING_VERTEX:    put_int(s, (GLint)ctx->polygon.provoking_vertex); return true;
    case GL_CULL_FACE:           put_int(s, ctx->polygon.cull_enabled); return true;
    case GL_CULL_FACE_MODE:      put_int(s, (GLint)ctx->polygon.cull_face); return true;
    case GL_FRONT_FACE:          put_int(s, (GLint)ctx->polygon.front_face); return true;
    case GL_DEPTH_TEST:          put_int(s, ctx->fragment.depth_test); return true;
    case GL_DEPTH_FUNC:          put_int(s, (GLint)ctx->fragment.depth_func); return true;
    case GL_DEPTH_WRITEMASK:     put_int(s, ctx->fragment.depth_mask); return true;
    case GL_DITHER:              put_int(s, ctx->fragment.dither); return true;
    case GL_CLAMP_VERTEX_COLOR:  put_int(s, (GLint)ctx->fragment.clamp_vertex_color); return true;
    case GL_CLAMP_FRAGMENT_COLOR: put_int(s, (GLint)ctx->fragment.clamp_fragment_color); return true;
    case GL_CLAMP_READ_COLOR:    put_int(s, (GLint)ctx->fragment.clamp_read_color); return true;
    case GL_COLOR_CLEAR_VALUE:   put_color(ctx, s, ctx->clear.color); return true;
    case GL_DEPTH_CLEAR_VALUE:
        s->kind = KIND_SCALED;
        s->count = 1;
        s->v[0] = ctx->clear.depth;
        return true;

    /* Points, lines and polygon modes (state/lines_points.h); ranges as Mesa 22.3 llvmpipe reports */
    case GL_LINE_WIDTH:                  put_floats(s, KIND_FLOAT, 1, &ctx->lines_points.line_width); return true;
    case GL_LINE_WIDTH_RANGE:            /* = GL_SMOOTH_LINE_WIDTH_RANGE */
    case GL_ALIASED_LINE_WIDTH_RANGE:
    case GL_POINT_SIZE_RANGE:            /* = GL_SMOOTH_POINT_SIZE_RANGE */
    case GL_ALIASED_POINT_SIZE_RANGE: {
        const GLfloat range[2] = { 1.0f, 255.0f };
        put_floats(s, KIND_FLOAT, 2, range);
        return true;
    }
    case GL_LINE_WIDTH_GRANULARITY:      /* = GL_SMOOTH_LINE_WIDTH_GRANULARITY */
    case GL_POINT_SIZE_GRANULARITY: {    /* = GL_SMOOTH_POINT_SIZE_GRANULARITY */
        const GLfloat g = 0.1f;
        put_floats(s, KIND_FLOAT, 1, &g);
        return true;
    }
    case GL_LINE_SMOOTH:                 put_int(s, ctx->lines_points.line_smooth); return true;
    case GL_LINE_STIPPLE:                put_int(s, ctx->lines_points.line_stipple); return true;
    case GL_LINE_STIPPLE_PATTERN:        put_int(s, ctx->lines_points.stipple_pattern); return true;
    case GL_LINE_STIPPLE_REPEAT:         put_int(s, ctx->lines_points.stipple_factor); return true;
    case GL_POINT_SIZE:                  put_floats(s, KIND_FLOAT, 1, &ctx->lines_points.point_size); return true;
    case GL_POINT_SMOOTH:                put_int(s, ctx->lines_points.point_smooth); return true;
    case GL_POINT_SPRITE:                put_int(s, ctx->lines_points.point_sprite); return true;
    case GL_POINT_SIZE_MIN:              put_floats(s, KIND_FLOAT, 1, &ctx->lines_points.point_size_min); return true;
    case GL_POINT_SIZE_MAX:              put_floats(s, KIND_FLOAT, 1, &ctx->lines_points.point_size_max); return true;
    case GL_POINT_FADE_THRESHOLD_SIZE:   put_floats(s, KIND_FLOAT, 1, &ctx->lines_points.point_fade_threshold); return true;
    case GL_POINT_DISTANCE_ATTENUATION:  put_floats(s, KIND_FLOAT, 3, ctx->lines_points.point_attenuation); return true;
    case GL_POINT_SPRITE_COORD_ORIGIN:   put_int(s, (GLint)ctx->lines_points.point_sprite_origin); return true;
    case GL_POLYGON_MODE: {
        const GLint modes[2] = { (GLint)ctx->lines_points.polygon_mode[0], (GLint)ctx->lines_points.polygon_mode[1] };
        put_ints(s, 2, modes);
        return true;
    }
    case GL_POLYGON_SMOOTH:              put_int(s, ctx->lines_points.polygon_smooth); return true;
    /* Mesa keeps the edge flag as a float attribute and reports it as (value == 1.0). */
    case GL_EDGE_FLAG:                   put_int(s, ctx->current.edge_flag == 1); return true;

    /* Current attributes */
    case GL_CURRENT_COLOR:          put_floats(s, KIND_SCALED, 4, ctx->current.color); return true;
    case GL_CURRENT_NORMAL:         put_floats(s, KIND_SCALED, 3, ctx->current.normal); return true;   /* FLOAT_TO_INT, measured */

    /* Lighting and fog (state/lighting.h, state/fog.h) */
    case GL_LIGHTING:                 put_int(s, ctx->lighting.enabled); return true;
    case GL_LIGHT0: case GL_LIGHT1: case GL_LIGHT2: case GL_LIGHT3:
    case GL_LIGHT4: case GL_LIGHT5: case GL_LIGHT6: case GL_LIGHT7:
        put_int(s, ctx->lighting.light[pname - GL_LIGHT0].enabled); return true;
    case GL_LIGHT_MODEL_AMBIENT:      put_floats(s, KIND_SCALED, 4, ctx->lighting.model_ambient); return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: put_int(s, ctx->lighting.local_viewer); return true;
    case GL_LIGHT_MODEL_TWO_SIDE:     put_int(s, ctx->lighting.two_side); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: put_int(s, (GLint)ctx->lighting.color_control); return true;
    case GL_COLOR_MATERIAL:           put_int(s, ctx->lighting.color_material); return true;
    case GL_COLOR_MATERIAL_FACE:      put_int(s, (GLint)ctx->lighting.cm_face); return true;
    case GL_COLOR_MATERIAL_PARAMETER: put_int(s, (GLint)ctx->lighting.cm_mode); return true;
    case GL_NORMALIZE:                put_int(s, ctx->lighting.normalize); return true;
    case GL_RESCALE_NORMAL:           put_int(s, ctx->lighting.rescale_normal); return true;
    case GL_FOG:                      put_int(s, ctx->fog.enabled); return true;
    case GL_FOG_MODE:                 put_int(s, (GLint)ctx->fog.mode); return true;
    case GL_FOG_DENSITY:              put_floats(s, KIND_FLOAT, 1, &ctx->fog.density); return true;
    case GL_FOG_START:                put_floats(s, KIND_FLOAT, 1, &ctx->fog.start); return true;
    case GL_FOG_END:                  put_floats(s, KIND_FLOAT, 1, &ctx->fog.end); return true;
    case GL_FOG_INDEX:                put_floats(s, KIND_FLOAT, 1, &ctx->fog.index); return true;
    case GL_FOG_COLOR:                put_floats(s, KIND_SCALED, 4, ctx->fog.color); return true;
    case GL_FOG_COORD_SRC:            put_int(s, (GLint)ctx->fog.coord_src); return true;
    case GL_CURRENT_FOG_COORD:        put_floats(s, KIND_FLOAT, 1, &ctx->current.fog_coord); return true;
    case GL_CURRENT_TEXTURE_COORDS: put_floats(s, KIND_FLOAT, 4, ctx->current.texcoord[ctx->transform.active_texture]); return true;

    /* Framebuffer */
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS:
        put_int(s, color_bits(ctx, pname)); return true;
    case GL_DEPTH_BITS:     put_int(s, fb->color ? fb->depth_bits : ctx->osmesa.depth_bits); return true;
    case GL_STENCIL_BITS:   put_int(s, fb->color ? fb->stencil_bits : ctx->osmesa.stencil_bits); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
        put_int(s, ctx->osmesa.accum_bits); return true;
    case GL_INDEX_BITS:     put_int(s, 0); return true;
    case GL_AUX_BUFFERS:    put_int(s, 0); return true;
    case GL_RGBA_MODE:      put_int(s, 1); return true;
    case GL_INDEX_MODE:     put_int(s, 0); return true;
    case GL_DOUBLEBUFFER:   put_int(s, 0); return true;
    case GL_STEREO:         put_int(s, 0); return true;
    case GL_SUBPIXEL_BITS:  put_int(s, MYGL_SUBPIXEL_BITS); return true;

    /* Limits */
    case GL_MAX_VIEWPORT_DIMS: {
        const GLint dims[2] = { MYGL_MAX_VIEWPORT_DIM, MYGL_MAX_VIEWPORT_DIM };
        put_ints(s, 2, dims);
        return true;
    }
    case GL_MAX_TEXTURE_SIZE:        put_int(s, MYGL_MAX_TEXTURE_SIZE); return true;
    case GL_MAX_LIGHTS:              put_int(s, MYGL_MAX_LIGHTS); return true;
    case GL_MAX_CLIP_PLANES:         put_int(s, MYGL_MAX_CLIP_PLANES); return true;
    case GL_MAX_TEXTURE_UNITS:       put_int(s, MYGL_MAX_TEXTURE_UNITS); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH:  put_int(s, MYGL_MAX_ATTRIB_STACK_DEPTH); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: put_int(s, MYGL_MAX_CLIENT_ATTRIB_STACK_DEPTH); return true;
    case GL_MAX_NAME_STACK_DEPTH:    put_int(s, MYGL_MAX_NAME_STACK_DEPTH); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: put_int(s, ctx->client_attrib.depth); return true;
    case GL_ATTRIB_STACK_DEPTH:      put_int(s, ctx->attrib.depth); return true;

    /* Display lists */
    case GL_LIST_INDEX:      put_int(s, ctx->dlist.compiling ? (GLint)ctx->dlist.name : 0); return true;
    case GL_LIST_MODE:       put_int(s, ctx->dlist.compiling ? (GLint)ctx->dlist.mode : 0); return true;
    case GL_LIST_BASE:       put_int(s, (GLint)ctx->dlist.base); return true;
    case GL_MAX_LIST_NESTING: put_int(s, MYGL_MAX_LIST_NESTING); return true;

    /* Feedback and selection */
    case GL_RENDER_MODE:            put_int(s, (GLint)ctx->feedback.render_mode); return true;
    case GL_FEEDBACK_BUFFER_SIZE:   put_int(s, ctx->feedback.size); return true;
    case GL_FEEDBACK_BUFFER_TYPE:   put_int(s, (GLint)ctx->feedback.type); return true;
    case GL_SELECTION_BUFFER_SIZE:  put_int(s, ctx->feedback.select_size); return true;
    case GL_NAME_STACK_DEPTH:       put_int(s, (GLint)ctx->feedback.name_depth); return true;

    /* Texturing (texture/texture.h) */
    case GL_ACTIVE_TEXTURE:        put_int(s, GL_TEXTURE0 + t->active_texture); return true;
    case GL_TEXTURE_BINDING_1D:    put_int(s, (GLint)ctx->texture.unit[t->active_texture].bound_1d->name); return true;
    case GL_TEXTURE_BINDING_2D:    put_int(s, (GLint)ctx->texture.unit[t->active_texture].bound_2d->name); return true;
    case GL_TEXTURE_1D:            put_int(s, ctx->texture.unit[t->active_texture].enabled_1d); return true;
    case GL_TEXTURE_2D:            put_int(s, ctx->texture.unit[t->active_texture].enabled_2d); return true;
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
        put_int(s, ctx->texture.unit[t->active_texture].gen_on[pname - GL_TEXTURE_GEN_S]); return true;
    case GL_MAX_TEXTURE_LOD_BIAS:  { const GLfloat b = 16.0f; put_floats(s, KIND_FLOAT, 1, &b); return true; }

    /* Pixel store */
    case GL_PACK_ALIGNMENT:     put_int(s, ctx->pack.alignment); return true;
    case GL_PACK_ROW_LENGTH:    put_int(s, ctx->pack.row_length); return true;
    case GL_PACK_SKIP_PIXELS:   put_int(s, ctx->pack.skip_pixels); return true;
    case GL_PACK_SKIP_ROWS:     put_int(s, ctx->pack.skip_rows); return true;
    case GL_PACK_SWAP_BYTES:    put_int(s, ctx->pack.swap_bytes); return true;
    case GL_PACK_LSB_FIRST:     put_int(s, ctx->pack.lsb_first); return true;
    case GL_PACK_IMAGE_HEIGHT:  put_int(s, ctx->pack.image_height); return true;
    case GL_PACK_SKIP_IMAGES:   put_int(s, ctx->pack.skip_images); return true;
    case GL_UNPACK_ALIGNMENT:   put_int(s, ctx->unpack.alignment); return true;
    case GL_UNPACK_ROW_LENGTH:  put_int(s, ctx->unpack.row_length); return true;
    case GL_UNPACK_SKIP_PIXELS: put_int(s, ctx->unpack.skip_pixels); return true;
    case GL_UNPACK_SKIP_ROWS:   put_int(s, ctx->unpack.skip_rows); return true;
    case GL_UNPACK_SWAP_BYTES:  put_int(s, ctx->unpack.swap_bytes); return true;
    case GL_UNPACK_LSB_FIRST:   put_int(s, ctx->unpack.lsb_first); return true;
    case GL_UNPACK_IMAGE_HEIGHT: put_int(s, ctx->unpack.image_height); return true;
    case GL_UNPACK_SKIP_IMAGES: put_int(s, ctx->unpack.skip_images); return true;
    /* Per-fragment operations, clip planes, polygon offset/stipple, raster position, pixel transfer
     * (fragment-operations area; state in fragment/fragops_state.h) */
    case GL_SCISSOR_TEST:        put_int(s, ctx->ops.scissor_test); return true;
    case GL_SCISSOR_BOX:         put_ints(s, 4, ctx->ops.scissor); return true;
    case GL_ALPHA_TEST:          put_int(s, ctx->ops.alpha_test); return true;
    case GL_ALPHA_TEST_FUNC:     put_int(s, (GLint)ctx->ops.alpha_func); return true;
    case GL_ALPHA_TEST_REF:      put_floats(s, KIND_SCALED, 1, &ctx->ops.alpha_ref); return true;
    case GL_STENCIL_TEST:        put_int(s, ctx->ops.stencil_test); return true;
    case GL_STENCIL_FUNC:        put_int(s, (GLint)ctx->ops.stencil[0].func); return true;
    case GL_STENCIL_REF:         put_int(s, stencil_ref(ctx, ctx->ops.stencil[0].ref)); return true;
    case GL_STENCIL_VALUE_MASK:  put_uint(s, ctx->ops.stencil[0].value_mask); return true;
    case GL_STENCIL_WRITEMASK:   put_uint(s, ctx->ops.stencil[0].write_mask); return true;
    case GL_STENCIL_FAIL:        put_int(s, (GLint)ctx->ops.stencil[0].fail); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: put_int(s, (GLint)ctx->ops.stencil[0].zfail); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: put_int(s, (GLint)ctx->ops.stencil[0].zpass); return true;
    case GL_STENCIL_BACK_FUNC:   put_int(s, (GLint)ctx->ops.stencil[1].func); return true;
    case GL_STENCIL_BACK_REF:    put_int(s, stencil_ref(ctx, ctx->ops.stencil[1].ref)); return true;
    case GL_STENCIL_BACK_VALUE_MASK: put_uint(s, ctx->ops.stencil[1].value_mask); return true;
    case GL_STENCIL_BACK_WRITEMASK:  put_uint(s, ctx->ops.stencil[1].write_mask); return true;
    case GL_STENCIL_BACK_FAIL:   put_int(s, (GLint)ctx->ops.stencil[1].fail); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_FAIL: put_int(s, (GLint)ctx->ops.stencil[1].zfail); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_PASS: put_int(s, (GLint)ctx->ops.stencil[1].zpass); return true;
    case GL_STENCIL_CLEAR_VALUE: put_int(s, ctx->ops.clear_stencil); return true;
    case GL_BLEND:               put_int(s, ctx->ops.blend); return true;
    case GL_BLEND_SRC:           /* GL 1.1's name: the RGB factor */
    case GL_BLEND_SRC_RGB:       put_int(s, (GLint)ctx->ops.blend_src_rgb); return true;
    case GL_BLEND_DST:
    case GL_BLEND_DST_RGB:       put_int(s, (GLint)ctx->ops.blend_dst_rgb); return true;
    case GL_BLEND_SRC_ALPHA:     put_int(s, (GLint)ctx->ops.blend_src_a); return true;
    case GL_BLEND_DST_ALPHA:     put_int(s, (GLint)ctx->ops.blend_dst_a); return true;
    case GL_BLEND_EQUATION:      put_int(s, (GLint)ctx->ops.blend_eq_rgb); return true;
    case GL_BLEND_EQUATION_ALPHA: put_int(s, (GLint)ctx->ops.blend_eq_a); return true;
    case GL_BLEND_COLOR:         put_color(ctx, s, ctx->ops.blend_color); return true;   /* measured */
    case GL_COLOR_LOGIC_OP:      put_int(s, ctx->ops.color_logic_op); return true;
    case GL_INDEX_LOGIC_OP:      put_int(s, ctx->ops.index_logic_op); return true;
    case GL_LOGIC_OP_MODE:       put_int(s, (GLint)ctx->ops.logic_op); return true;
    case GL_COLOR_WRITEMASK: {
        const GLint m[4] = { ctx->ops.color_mask[0], ctx->ops.color_mask[1], ctx->ops.color_mask[2], ctx->ops.color_mask[3] };
        put_ints(s, 4, m);
        return true;
    }
    case GL_INDEX_WRITEMASK:     put_int(s, (GLint)ctx->ops.index_mask); return true;
    case GL_POLYGON_OFFSET_FILL: put_int(s, ctx->ops.offset_fill); return true;
    case GL_POLYGON_OFFSET_LINE: put_int(s, ctx->ops.offset_line); return true;
    case GL_POLYGON_OFFSET_POINT: put_int(s, ctx->ops.offset_point); return true;
    case GL_POLYGON_OFFSET_FACTOR: put_floats(s, KIND_FLOAT, 1, &ctx->ops.offset_factor); return true;
    case GL_POLYGON_OFFSET_UNITS: put_floats(s, KIND_FLOAT, 1, &ctx->ops.offset_units); return true;
    case GL_POLYGON_STIPPLE:     put_int(s, ctx->ops.poly_stipple); return true;
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2: case GL_CLIP_PLANE3:
    case GL_CLIP_PLANE4: case GL_CLIP_PLANE5: case GL_CLIP_PLANE0 + 6: case GL_CLIP_PLANE0 + 7:
        put_int(s, ctx->ops.clip_on[pname - GL_CLIP_PLANE0]); return true;
    case GL_CURRENT_RASTER_POSITION: put_floats(s, KIND_FLOAT, 4, ctx->ops.raster.win); return true;
    case GL_CURRENT_RASTER_POSITION_VALID: put_int(s, ctx->ops.raster.valid); return true;
    case GL_CURRENT_RASTER_COLOR: put_floats(s, KIND_SCALED, 4, ctx->ops.raster.color); return true;
    case GL_CURRENT_RASTER_INDEX: put_floats(s, KIND_FLOAT, 1, &ctx->ops.raster.index); return true;
    case GL_CURRENT_RASTER_DISTANCE: put_floats(s, KIND_FLOAT, 1, &ctx->ops.raster.distance); return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
        put_floats(s, KIND_FLOAT, 4, ctx->ops.raster.texcoord[ctx->transform.active_texture]); return true;
    case GL_ZOOM_X:              put_floats(s, KIND_FLOAT, 1, &ctx->ops.zoom_x); return true;
    case GL_ZOOM_Y:              put_floats(s, KIND_FLOAT, 1, &ctx->ops.zoom_y); return true;
    case GL_MAP_COLOR:           put_int(s, ctx->ops.map_color); return true;
    case GL_MAP_STENCIL:         put_int(s, ctx->ops.map_stencil); return true;
    case GL_INDEX_SHIFT:         put_int(s, ctx->ops.index_shift); return true;
    case GL_INDEX_OFFSET:        put_int(s, ctx->ops.index_offset); return true;
    case GL_RED_SCALE:           put_floats(s, KIND_FLOAT, 1, &ctx->ops.scale[0]); return true;
    case GL_GREEN_SCALE:         put_floats(s, KIND_FLOAT, 1, &ctx->ops.scale[1]); return true;
    case GL_BLUE_SCALE:          put_floats(s, KIND_FLOAT, 1, &ctx->ops.scale[2]); return true;
    case GL_ALPHA_SCALE:         put_floats(s, KIND_FLOAT, 1, &ctx->ops.scale[3]); return true;
    case GL_RED_BIAS:            put_floats(s, KIND_FLOAT, 1, &ctx->ops.bias[0]); return true;
    case GL_GREEN_BIAS:          put_floats(s, KIND_FLOAT, 1, &ctx->ops.bias[1]); return true;
    case GL_BLUE_BIAS:           put_floats(s, KIND_FLOAT, 1, &ctx->ops.bias[2]); return true;
    case GL_ALPHA_BIAS:          put_floats(s, KIND_FLOAT, 1, &ctx->ops.bias[3]); return true;
    case GL_DEPTH_SCALE:         put_floats(s, KIND_FLOAT, 1, &ctx->ops.depth_scale); return true;
    case GL_DEPTH_BIAS:          put_floats(s, KIND_FLOAT, 1, &ctx->ops.depth_bias); return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
        put_int(s, ctx->ops.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size); return true;
    case GL_MAX_PIXEL_MAP_TABLE: put_int(s, PIXELMAP_MAX); return true;
    case GL_ACCUM_CLEAR_VALUE:   put_floats(s, KIND_SCALED, 4, ctx->ops.clear_accum); return true;
    /* Evaluators (eval/eval.h) */
    case GL_MAX_EVAL_ORDER:      put_int(s, EVAL_MAX_ORDER); return true;
    case GL_AUTO_NORMAL:         put_int(s, ctx->eval.auto_normal); return true;
    case GL_MAP1_COLOR_4: case GL_MAP1_INDEX: case GL_MAP1_NORMAL: case GL_MAP1_TEXTURE_COORD_1:
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP1_TEXTURE_COORD_3: case GL_MAP1_TEXTURE_COORD_4:
    case GL_MAP1_VERTEX_3: case GL_MAP1_VERTEX_4:
        put_int(s, ctx->eval.map1_on[pname - GL_MAP1_COLOR_4]); return true;
    case GL_MAP2_COLOR_4: case GL_MAP2_INDEX: case GL_MAP2_NORMAL: case GL_MAP2_TEXTURE_COORD_1:
    case GL_MAP2_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_4:
    case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4:
        put_int(s, ctx->eval.map2_on[pname - GL_MAP2_COLOR_4]); return true;
    case GL_MAP1_GRID_DOMAIN: {
        const GLfloat d[2] = { ctx->eval.grid1_u1, ctx->eval.grid1_u2 };
        put_floats(s, KIND_FLOAT, 2, d);
        return true;
    }
    case GL_MAP1_GRID_SEGMENTS:  put_int(s, ctx->eval.grid1_un); return true;
    case GL_MAP2_GRID_DOMAIN: {
        const GLfloat d[4] = { ctx->eval.grid2_u1, ctx->eval.grid2_u2, ctx->eval.grid2_v1, ctx->eval.grid2_v2 };
        put_floats(s, KIND_FLOAT, 4, d);
        return true;
    }
    case GL_MAP2_GRID_SEGMENTS: {
        const GLint n[2] = { ctx->eval.grid2_un, ctx->eval.grid2_vn };
        put_ints(s, 2, n);
        return true;
    }
    default:
        break;
    }
    /* Hints, colour index, draw/read buffers, sample coverage (misc_state.c). */
    {
        GLdouble v;
        int n;
        if (misc_state_get(ctx, pname, &v, &n)) {
            const bool is_float = pname == GL_CURRENT_INDEX || pname == GL_INDEX_CLEAR_VALUE ||
                                  pname == GL_SAMPLE_COVERAGE_VALUE;
            s->kind = is_float ? KIND_FLOAT : KIND_INT;
            s->count = n;
            s->v[0] = v;
            return true;
        }
    }
    /* Vertex-array client state. */
    GLint array_value;
    if (arrays_get(ctx, pname, &array_value) || buffers_get(ctx, pname, &array_value)) {
        put_int(s, array_value);
        return true;
    }
    return false;
}

/* Shared prologue: NULL destination and Begin/End checks, then the lookup. */
static bool get_values(GLenum pname, const void *params, struct state_values *s)
{
    GET_CONTEXT_OR(ctx, false);
    if (!context_outside_begin_end(ctx))
        return false;
    switch (pname) {
    case GL_CURRENT_COLOR: case GL_CURRENT_SECONDARY_COLOR: case GL_CURRENT_INDEX: case GL_CURRENT_NORMAL:
    case GL_CURRENT_TEXTURE_COORDS: case GL_CURRENT_FOG_COORD: case GL_EDGE_FLAG:
        attrib_stack_flush_current(ctx);   /* Mesa flushes its vbo's current values for these */
        break;
    default:
        break;
    }
    if (!fetch_state(ctx, pname, s)) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    return params != NULL;
}

static GLint to_int(enum value_kind kind, double v)
{
    switch (kind) {
    case KIND_INT:
        return (GLint)v;
    case KIND_SCALED: {
        /* Mesa's FLOAT_TO_INT: (GLint)(2147483647.0 * x), unclamped; out of range the x86
         * conversion yields INT_MIN, reproduced here without undefined behaviour. */
        const double t = 2147483647.0 * (double)(float)v;
        if (!(t > -2147483649.0 && t < 2147483648.0))
            return (GLint)-2147483647 - 1;
        return (GLint)t;
    }
    default:
        if (!(v == v)) return 0;
        if (v >= 2147483647.0) return 2147483647;
        if (v <= -2147483648.0) return (GLint)-2147483647 - 1;
        return (GLint)(v >= 0.0 ? v + 0.5 : v - 0.5);   /* round to nearest */
    }
}

GLAPI void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean *params)
{
    struct state_values s;
    if (!get_values(pname, params, &s))
        return;
    for (int i = 0; i < s.count; i++)
        params[i] = s.v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glGetIntegerv(GLenum pname, GLint *params)
{
    struct state_values s;
    if (!get_values(pname, params, &s))
        return;
    for (int i = 0; i < s.count; i++)
        params[i] = to_int(s.kind, s.v[i]);
}

GLAPI void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat *params)
{
    struct state_values s;
    if (!get_values(pname, params, &s))
        return;
    for (int i = 0; i < s.count; i++)
        params[i] = (GLfloat)s.v[i];
}

GLAPI void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble *params)
{
    struct state_values s;
    if (!get_values(pname, params, &s))
        return;
    for (int i = 0; i < s.count; i++)
        params[i] = s.v[i];
}
