/*
 * fragops_state.h — the state of the per-fragment operations and the pixel path, in one struct that
 * the context carries as `ctx->ops`: scissor, alpha test, stencil, blending, logic op, colour and
 * index masks, user clip planes, polygon offset, polygon stipple, the raster position, pixel zoom,
 * pixel transfer and maps, and the accumulation clear value.
 */
#ifndef MYGL_FRAGOPS_STATE_H
#define MYGL_FRAGOPS_STATE_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stdint.h>

#include "config.h"

struct gl_context;

/* GL 2.0 names of the separate stencil and blend-equation state (libOSMesa exports the entry points). */
#ifndef GL_STENCIL_BACK_FUNC
#define GL_STENCIL_BACK_FUNC              0x8800
#define GL_STENCIL_BACK_FAIL              0x8801
#define GL_STENCIL_BACK_PASS_DEPTH_FAIL   0x8802
#define GL_STENCIL_BACK_PASS_DEPTH_PASS   0x8803
#define GL_STENCIL_BACK_REF               0x8CA3
#define GL_STENCIL_BACK_VALUE_MASK        0x8CA4
#define GL_STENCIL_BACK_WRITEMASK         0x8CA5
#endif
#ifndef GL_BLEND_EQUATION_ALPHA
#define GL_BLEND_EQUATION_ALPHA           0x883D
#endif

struct stencil_face {
    GLenum func;
    GLint ref;              /* as given; clamped to [0, 255] when used (llvmpipe-fragment-facts §3) */
    GLuint value_mask;
    GLuint write_mask;
    GLenum fail, zfail, zpass;
};

#define PIXELMAP_MAX 256     /* GL_MAX_PIXEL_MAP_TABLE (Mesa: MAX_PIXEL_MAP_TABLE) */

struct pixel_map {
    GLint size;
    GLfloat v[PIXELMAP_MAX];
};

/* glPixelMap tables, in GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A order. */
enum { PM_I_TO_I, PM_S_TO_S, PM_I_TO_R, PM_I_TO_G, PM_I_TO_B, PM_I_TO_A,
       PM_R_TO_R, PM_G_TO_G, PM_B_TO_B, PM_A_TO_A, PM_COUNT };

struct raster_pos {
    bool valid;
    GLfloat win[4];         /* window x, y (GL, y up), z in [0,1], clip w */
    GLfloat distance;       /* length of the eye-space position (measured), for fog */
    GLfloat index;          /* GL_CURRENT_RASTER_INDEX: 1, never changed in RGBA mode (measured) */
    GLfloat color[4];       /* latched colour (GL_CURRENT_RASTER_COLOR) */
    GLfloat secondary_color[4];
    GLfloat texcoord[MYGL_MAX_TEXTURE_UNITS][4];
};

struct fragops_state {
    /* scissor */
    bool scissor_test;
    GLint scissor[4];

    /* alpha test */
    bool alpha_test;
    GLenum alpha_func;
    GLfloat alpha_ref;      /* clamped to [0,1] at glAlphaFunc time, like Mesa */

    /* stencil: [0] front, [1] back (glStencil*Separate) */
    bool stencil_test;
    struct stencil_face stencil[2];
    GLint clear_stencil;

    /* blending */
    bool blend;
    GLenum blend_src_rgb, blend_dst_rgb, blend_src_a, blend_dst_a;
    GLenum blend_eq_rgb, blend_eq_a;
    GLfloat blend_color[4];

    /* logic op */
    bool color_logic_op;
    bool index_logic_op;    /* GL_INDEX_LOGIC_OP: accepted, meaningless for RGBA */
    GLenum logic_op;

    /* masks */
    GLboolean color_mask[4];
    GLuint index_mask;      /* stored and returned; RGBA buffers have no index to mask */

    /* user clip planes */
    bool clip_on[MYGL_MAX_CLIP_PLANES];     /* GL_CLIP_PLANE0 + i */
    GLfloat clip_eye[MYGL_MAX_CLIP_PLANES][4];
    GLfloat clip_user[MYGL_MAX_CLIP_PLANES][4];     /* clip-space planes of this draw */
    unsigned clip_user_mask;                        /* their clip-mask bits (CLIP_USER_SHIFT + i) */

    /* polygon offset */
    bool offset_fill, offset_line, offset_point;
    GLfloat offset_factor, offset_units, offset_clamp;

    /* polygon stipple */
    bool poly_stipple;
    GLubyte stipple[32 * 4];        /* as given (GL row 0 = bottom), unpacked */
    GLubyte stipple_uploaded[32 * 4]; /* the pattern llvmpipe last received (zeros at start) */
    int stipple_height;             /* the window height it was flipped for */

    /* raster position, pixel zoom and transfer */
    struct raster_pos raster;
    GLfloat zoom_x, zoom_y;
    bool map_color, map_stencil;
    GLint index_shift, index_offset;
    GLfloat scale[4], bias[4];      /* RGBA scale and bias */
    GLfloat depth_scale, depth_bias;
    struct pixel_map maps[PM_COUNT];

    /* accumulation buffer */
    GLfloat clear_accum[4];

    /* hooks */
    bool raster_non_polygon;   /* set while raster_triangle draws a point or line's quads: no stipple, no offset */
};

void fragops_init(struct gl_context *ctx);

/* The capability flag behind a glEnable name of this area, or NULL (enable.c asks). */
bool *fragops_capability(struct gl_context *ctx, GLenum cap);

/* The first MakeCurrent sets the scissor box to the buffer, as it sets the viewport (Mesa
 * _mesa_make_current -> _mesa_set_scissor). */
void fragops_first_make_current(struct gl_context *ctx, int width, int height);

#endif
