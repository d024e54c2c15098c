/*
 * context.h — the GL context: every piece of state, grouped by pipeline stage.  Internal functions
 * take the context as their first parameter; only the public gl* wrappers look up the current one
 * (context_current(), per thread).
 */
#ifndef MYGL_CONTEXT_H
#define MYGL_CONTEXT_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "context/pixel_store.h"
#include "state/matrix.h"
#include "framebuffer/framebuffer.h"
#include "vertex/vertex.h"
#include "vertex/draw.h"
#include "vertex/arrays.h"
#include "feedback/feedback.h"
#include "dlist/dlist.h"
#include "state/misc_state.h"
#include "vertex/buffer_objects.h"
#include "fragment/occlusion_query.h"
#include "rasterize/span.h"
#include "texture/texture.h"
#include "state/lines_points.h"
#include "fragment/fragops_state.h"
#include "eval/eval.h"
#include "state/lighting.h"
#include "state/fog.h"
#include "state/attrib_stack.h"

/* One matrix stack (modelview, projection, or one texture unit's). */
struct matrix_stack {
    struct gl_matrix stack[MYGL_MAX_MODELVIEW_STACK_DEPTH];
    int depth;       /* index of the top; GL's *_STACK_DEPTH is depth + 1 */
    int max_depth;   /* GL_MAX_*_STACK_DEPTH */
    GLenum dirty_state; /* which derived state a change invalidates */
    struct gl_matrix *top;   /* &stack[depth], kept with depth (context.c, glPushMatrix, glPopMatrix) */
};

static inline struct gl_matrix *stack_top(struct matrix_stack *s) { return s->top; }

/* Transform and viewport state. */
struct transform_state {
    GLenum matrix_mode;
    int active_texture;            /* glActiveTexture unit index: selects the texture stack */
    struct matrix_stack modelview;
    struct matrix_stack projection;
    struct matrix_stack texture[MYGL_MAX_TEXTURE_UNITS];
    struct gl_matrix mvp;          /* projection x modelview, rebuilt when either changes */
    bool mvp_dirty;
    GLint viewport[4];             /* x, y, width, height */
    GLdouble depth_range[2];       /* near, far */
};

/* Rasterisation state for polygons. */
struct polygon_state {
    GLenum shade_model;            /* GL_SMOOTH or GL_FLAT */
    GLenum provoking_vertex;       /* GL_LAST_VERTEX_CONVENTION by default */
    bool cull_enabled;
    GLenum cull_face;              /* GL_BACK by default */
    GLenum front_face;             /* GL_CCW by default */
};

/* Per-fragment state. */
struct fragment_state {
    bool depth_test;
    GLenum depth_func;
    bool depth_mask;
    bool dither;                   /* accepted and ignored, as llvmpipe ignores it */
    GLenum clamp_fragment_color;   /* glClampColor: GL_FIXED_ONLY by default */
    GLenum clamp_vertex_color;     /* GL_TRUE by default */
    GLenum clamp_read_color;       /* GL_FIXED_ONLY by default */
};

/* Values used by glClear. */
struct clear_state {
    GLfloat color[4];
    GLdouble depth;
};

/* What the OSMesa API bound the context to. */
struct osmesa_binding {
    GLenum format;                 /* OSMESA_RGBA, ... as created */
    GLint depth_bits, stencil_bits, accum_bits;  /* as allocated (after OSMesa's mapping) */
    void *buffer;                  /* the user's colour buffer, or NULL before MakeCurrent */
    GLenum type;
    GLint width, height;
    GLint row_length;              /* OSMESA_ROW_LENGTH, 0 means width */
    bool y_up;                     /* OSMESA_Y_UP */
    bool made_current_once;        /* the viewport is set only at the first MakeCurrent */
    void *depth_copy;              /* OSMesaGetDepthBuffer's private copy, bottom row first */
    struct osmesa_context *handle; /* the OSMesaContext that owns this GL context */
};

struct gl_context {
    GLenum error;                  /* the first unread error (sticky) */
    struct osmesa_binding osmesa;
    struct framebuffer fb;
    bool fb_needs_flush;           /* drawn or cleared since the last copy to the user buffer */

    struct transform_state transform;
    struct polygon_state polygon;
    struct fragment_state fragment;
    struct clear_state clear;
    struct pixel_store pack, unpack;
    struct current_attribs current;   /* glColor, glNormal, glTexCoord... */
    struct immediate immediate;       /* glBegin/glEnd vertices waiting to be drawn */
    struct client_arrays arrays;      /* vertex arrays (client state) */
    struct client_attrib_stack client_attrib;
    struct feedback_state feedback;   /* glRenderMode, feedback and selection */
    struct dlist_state dlist;         /* display lists */
    struct misc_state misc;           /* hints, index, draw/read buffer, sample coverage */
    struct buffer_state buffers;      /* buffer objects and their bindings */
    struct query_state queries;       /* occlusion queries */
    struct draw_state draw;           /* derived per draw */
    struct lines_points_state lines_points; /* points, lines, polygon modes (state/lines_points.h) */
    struct lighting_state lighting;   /* lights, materials, normals (state/lighting.h) */
    struct fog_state fog;             /* glFog (state/fog.h) */
    struct span *span;                /* scratch: the fragments being shaded */
    int raster_threads;               /* MYGL_NUM_THREADS at creation (rasterize/raster_threads.h) */
    bool raster_pool_tried;           /* the pool is started at the first primitive that can use it */
    struct raster_pool *raster_pool;  /* NULL: rasterize on the calling thread only */
    struct tri_bin *tri_bin;          /* binned direct-path triangles (rasterize/triangle_bin.c), NULL until needed */
    struct texture_state texture;     /* texture objects, units, environments, texgen (texture/) */
    struct fragops_state ops;         /* per-fragment operations and the pixel path */
    struct eval_state eval;           /* evaluators (eval/eval.h) */
    struct attrib_stack attrib;       /* glPushAttrib / glPopAttrib (state/attrib_stack.h) */
};

/* The thread's current context (NULL if none).  Inline: every entry point reads it, so it is one
 * thread-pointer load (initial-exec TLS, as Mesa does for its dispatch), not a call. */
extern _Thread_local struct gl_context *context_current_tls
    __attribute__((tls_model("initial-exec"), visibility("hidden")));
static inline struct gl_context *context_current(void) { return context_current_tls; }
void context_set_current(struct gl_context *ctx);

/* A new context with OSMesa's defaults; display lists are shared with `share` if given. */
struct gl_context *context_create(struct gl_context *share);
void context_destroy(struct gl_context *ctx);

/* Record an error; only the first one is kept until glGetError reads it. */
void gl_error(struct gl_context *ctx, GLenum error);

/* Called by every command that is not allowed between glBegin and glEnd: raises
 * GL_INVALID_OPERATION and returns false inside Begin/End. */
static inline bool context_outside_begin_end(struct gl_context *ctx)
{
    if (__builtin_expect(ctx->immediate.inside, 0)) {
        gl_error(ctx, GL_INVALID_OPERATION);
        return false;
    }
    return true;
}

/* True when immediate_flush(ctx) would change nothing, so that FLUSH_VERTICES returns at once without a
 * call: inside glBegin/glEnd it returns at once; outside, with no primitive pending, it only resets the
 * fields below (and lighting_batch_done's), which are then already at their reset values.  Keep this
 * list in step with immediate_flush's no-work branch (vertex/immediate.c). */
static inline bool immediate_flush_is_noop(const struct gl_context *ctx)
{
    const struct immediate *im = &ctx->immediate;
    if (im->inside)
        return true;
    const struct lighting_state *ls = &ctx->lighting;
    return (im->prim_count | im->count | im->pos_size | im->stray | ls->snapshot_count |
            ls->current_snapshot | (int)(im->per_vertex_attribs | im->format_pending | ls->varying_mask)) == 0;
}

/* Draw the vertices still waiting in the immediate buffer, so that they see the state they were
 * given under.  Every command that changes state calls it just before the change (and, like Mesa,
 * not when the call turns out to change nothing: that keeps glBegin/glEnd blocks merged). */
#define FLUSH_VERTICES(ctx) \
    do { \
        if (!immediate_flush_is_noop(ctx)) \
            immediate_flush(ctx); \
    } while (0)

/* Public entry point prologue: fetch the current context or return. */
#define GET_CONTEXT(ctx) \
    struct gl_context *ctx = context_current(); \
    if (!ctx) return
#define GET_CONTEXT_OR(ctx, value) \
    struct gl_context *ctx = context_current(); \
    if (!ctx) return (value)
/* ...and additionally refuse inside glBegin/glEnd. */
#define GET_CONTEXT_OUTSIDE_BEGIN_END(ctx) \
    GET_CONTEXT(ctx); \
    if (!context_outside_begin_end(ctx)) return

#endif
