/*
 * texture.h — texture objects, images, units, environment and coordinate generation: all of
 * texturing's state, held in `struct texture_state` (one member of the context).
 *
 * Storage.  Every image level keeps its texels as they would be *sampled*, after the base format's
 * swizzle (L -> (L,L,L,1), A -> (0,0,0,A), I -> (I,I,I,I), LA -> (L,L,L,A), RGB -> (R,G,B,1)):
 *   - `raw`: the values llvmpipe's storage format holds, quantised to its bit depth
 *     (llvmpipe-texture-facts §5: (v*(2^b-1) + 127)/255), with `max` the per-channel maximum; the
 *     float sampler path reads them as (float)raw * (float)(1/max);
 *   - `texels8`: for formats of at most 8 bits per channel, raw widened to 8 bits by bit
 *     replication, which is what the 8-bit AoS path fetches.
 * glGetTexImage reconstructs the GL base format's components from `raw`.
 * Borders are stripped at upload, as Mesa's state tracker does (StripTextureBorder).
 */
#ifndef MYGL_TEXTURE_H
#define MYGL_TEXTURE_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stdint.h>

#include "config.h"

#define TEXTURE_MAX_LEVELS 15          /* log2(16384) + 1 */

/* One mipmap level. */
struct texture_image {
    int width, height;                 /* without the border; 0 when the level is undefined */
    int border;                        /* as given (the texels of the border are not kept) */
    GLint internal_format;             /* as the application gave it */
    GLenum base_format;                /* GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY */
    int bits[6];                       /* stored bits: R, G, B, A, luminance, intensity (as reported) */
    bool wide;                         /* more than 8 bits in a channel: float sampler path only */
    uint16_t max[4];                   /* largest stored value per sampled channel (2^bits - 1; 1 for a constant 1) */
    uint16_t *raw;                     /* width*height RGBA, the stored (quantised) values, swizzled */
    uint8_t *texels8;                  /* width*height RGBA8: raw widened to 8 bits by replication (not wide) */
};

/* Sampler state of a texture object. */
struct sampler_state {
    GLenum min_filter, mag_filter;
    GLenum wrap_s, wrap_t, wrap_r;
    GLfloat border_color[4];
    GLfloat min_lod, max_lod;
    GLint base_level, max_level;
    GLfloat lod_bias;                  /* GL_TEXTURE_LOD_BIAS as set (quantised when used) */
    GLfloat priority;
};

struct texture_object {
    GLuint name;
    GLenum target;                     /* 0 until first bound, then GL_TEXTURE_1D or GL_TEXTURE_2D */
    struct sampler_state sampler;
    struct texture_image image[TEXTURE_MAX_LEVELS];
    int refcount;                      /* bindings + the name table */
    bool deleted;
};

/* Texture coordinate generation for one coordinate of one unit. */
struct texgen {
    GLenum mode;                       /* GL_EYE_LINEAR by default */
    GLfloat object_plane[4];
    GLfloat eye_plane[4];              /* already multiplied by the inverse modelview at glTexGen time */
};

struct texture_unit {
    bool enabled_1d, enabled_2d;
    struct texture_object *bound_1d, *bound_2d;
    GLenum env_mode;                   /* GL_MODULATE by default */
    GLfloat env_color[4];
    GLfloat lod_bias;                  /* GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS */
    bool gen_on[4];                    /* GL_TEXTURE_GEN_S, T, R, Q */
    struct texgen gen[4];
};

/* The name table: a growable array indexed by name (names are small integers). */
struct texture_names {
    struct texture_object **objects;   /* objects[name], NULL if the name is unused */
    bool *reserved;                    /* glGenTextures handed the name out */
    GLuint capacity;
    GLuint max_key;                    /* the largest name ever used: Mesa never hands out smaller ones */
};

struct texture_state {
    struct texture_unit unit[MYGL_MAX_TEXTURE_UNITS];
    struct texture_object default_1d, default_2d;   /* name 0 */
    struct texture_object proxy_1d, proxy_2d;
    struct texture_names names;
    bool copy_pixels;                  /* set by glCopyPixels while it draws: its fragments are not textured */
};

struct gl_context;

void texture_state_init(struct texture_state *ts);
void texture_state_free(struct texture_state *ts);

/* Free a level's texels and mark it undefined. */
void texture_image_clear(struct texture_image *img);

/* The texture a unit samples for fixed-function texturing: the 2D texture if 2D is enabled, else
 * the 1D one; NULL when the unit is disabled or its texture is incomplete (Mesa then treats the
 * unit as disabled). `*dims` receives 1 or 2. */
const struct texture_object *texture_unit_current(const struct texture_unit *u, int *dims);

/* The last level sampled: min(MAX_LEVEL, base + floor(log2(max(w, h) of the base level))). */
int texture_last_level(const struct texture_object *t);

/* The object bound to `target` on the active unit (proxies included); NULL for an unknown target. */
struct texture_object *texture_get_bound(struct gl_context *ctx, GLenum target);

/* Pixel-path fragments (glDrawPixels, glBitmap; not glCopyPixels, measured): give the span the raster
 * position's texture coordinates for every unit that textures (texture_apply.c). */
struct span;
void texture_span_raster_coords(struct gl_context *ctx, struct span *sp, const GLfloat texcoord[][4]);

/* Fragment stage: apply every enabled unit to the live fragments of a span (texture_apply.c). */
void fragment_texture(struct gl_context *ctx, struct span *sp);

/* Vertex stage hooks (texgen.c): per draw, which units produce texcoords; per vertex, compute them. */
unsigned texture_vertex_units(struct gl_context *ctx);
struct vertex;
void texture_vertex_run(struct gl_context *ctx, unsigned units, struct vertex *verts, int count);

#endif
