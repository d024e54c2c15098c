/*
 * lighting.h — lighting state (lights, light model, materials, colour material, normal
 * normalisation) as GL 1.5 and Mesa 22.3 keep it, plus the per-draw values the vertex stage derives
 * from it (llvmpipe-facts §6, llvmpipe-lighting-facts).
 *
 *   light_api.c       glLight*, glLightModel*, glGetLight*
 *   material_api.c    glMaterial*, glGetMaterial*, glColorMaterial, the per-batch material snapshots
 *   normal_api.c      glNormal* (vertex/)
 *   lighting_setup.c  per-draw derivation: object or eye space, light positions, half vectors
 *   lighting_shade.c  per-vertex lighting in llvmpipe's arithmetic
 *   lighting_shade_fast.c  the same for the common case, with per-draw products (vertex/)
 */
#ifndef MYGL_LIGHTING_H
#define MYGL_LIGHTING_H

#include <GL/gl.h>
#include <stdbool.h>

#include "config.h"

struct gl_context;
struct vertex;

/* A lit colour channel's per-vertex clamp to [0, 1]: minps then maxps, so NaN gives 1 (lighting_shade.c). */
static inline float lighting_clamp01(float c)
{
    const float t = c < 1.0f ? c : 1.0f;
    return t > 0.0f ? t : 0.0f;
}

struct light {
    bool enabled;
    GLfloat ambient[4], diffuse[4], specular[4];
    GLfloat eye_position[4];      /* glLight(GL_POSITION) times the modelview of that moment */
    GLfloat spot_direction[3];    /* times the modelview's upper 3x3 of that moment */
    GLfloat spot_exponent;
    GLfloat spot_cutoff;
    GLfloat cos_cutoff;           /* cosf((float)(cutoff * pi / 180)), clamped to >= 0 */
    GLfloat attenuation[3];       /* constant, linear, quadratic */
};

/* Material attributes, Mesa's order; the face is the first index of material[]. */
enum {
    MAT_AMBIENT,
    MAT_DIFFUSE,
    MAT_SPECULAR,
    MAT_EMISSION,
    MAT_SHININESS,                /* [0] */
    MAT_INDEXES,                  /* [0..2]: ambient, diffuse, specular indexes */
    MAT_ATTRIB_COUNT
};
#define MAT_BIT(face, attr) (1u << ((face) * MAT_ATTRIB_COUNT + (attr)))

struct material {
    GLfloat attr[MAT_ATTRIB_COUNT][4];
};

/* Per-draw derivation, one enabled light. */
struct light_derived {
    const struct light *light;
    bool positional;              /* eye_position.w != 0 */
    bool spot;                    /* cutoff != 180 */
    bool attenuated;              /* constant != 1 or linear != 0 or quadratic != 0 */
    GLfloat position[3];          /* directional: normalised direction; positional: position / w */
    GLfloat half[3];              /* directional, infinite viewer: the CPU half vector */
    GLfloat spot_dir[3];          /* normalised twice */
};

/* Per-draw values of the common-case lighting (vertex/lighting_shade_fast.c): one side, infinite
 * viewer, no spot or attenuation, no colour material, no per-vertex material.  It shades four
 * vertices at a time, one SSE2 lane a vertex, so every value here is four equal lanes. */
struct lighting_fast_light {
    _Alignas(16) GLfloat pos[3][4];   /* ld->position */
    _Alignas(16) GLfloat half[3][4];  /* ld->half (directional lights) */
    _Alignas(16) GLfloat amb[3][4], dif[3][4], spe[3][4];   /* light colour x material colour */
    bool positional;
};

struct lighting_fast {
    bool on;
    _Alignas(16) GLfloat base[3][4];  /* model ambient x material ambient + emission */
    _Alignas(16) GLfloat alpha[4];    /* clamped material diffuse alpha */
    _Alignas(16) GLfloat exponent[4]; /* shininess clamped to [-128, 128] */
    _Alignas(16) GLfloat mv[16][4];   /* the modelview */
    _Alignas(16) GLfloat inv[12][4];  /* its inverse's upper 3x4 (the normal transform) */
    struct lighting_fast_light l[MYGL_MAX_LIGHTS];
};

struct lighting_derived {
    bool eye_space;               /* ctx->_NeedEyeCoords */
    bool shininess_zero;          /* material_shininess_is_zero of the program key */
    bool need_eye_position;       /* the program computes the full eye position */
    bool two_side, separate, local_viewer;
    bool normalize, rescale;
    GLfloat normal_scale;         /* STATE_NORMAL_SCALE in eye space */
    unsigned cm_mask;             /* MAT_BITs taken from the vertex colour */
    int count;
    struct light_derived l[MYGL_MAX_LIGHTS];
    struct lighting_fast fast;
};

struct lighting_state {
    bool enabled;                 /* GL_LIGHTING */
    struct light light[MYGL_MAX_LIGHTS];
    GLfloat model_ambient[4];
    bool local_viewer, two_side;
    GLenum color_control;         /* GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR */
    struct material material[2];  /* front, back */
    bool color_material;          /* GL_COLOR_MATERIAL */
    GLenum cm_face, cm_mode;
    bool normalize, rescale_normal;

    /* glMaterial between glBegin and glEnd: every call adds a snapshot of both faces; the vertices
     * of the waiting batch name the one they were given under (vertex.material_snapshot).  Snapshot 0
     * is the material before the first such call.  Cleared when the batch is drawn. */
    struct material (*snapshots)[2];
    int snapshot_count, snapshot_capacity;
    int current_snapshot;
    unsigned varying_mask;        /* MAT_BITs set per vertex in the batch */

    struct lighting_derived derived;
};

void lighting_init(struct lighting_state *ls);
void lighting_free(struct lighting_state *ls);

/* glEnable/glDisable side effects (GL_COLOR_MATERIAL copies the current colour). */
void lighting_enable_changed(struct gl_context *ctx, GLenum cap);
/* Copy the current colour into the tracked materials (while GL_COLOR_MATERIAL is on). */
void lighting_sync_color_material(struct gl_context *ctx);
/* The MAT_BITs glColorMaterial(face, mode) tracks, 0 if either is invalid. */
unsigned lighting_color_material_bits(GLenum face, GLenum mode);
/* The batch was drawn: forget the per-vertex material snapshots. */
void lighting_batch_done(struct gl_context *ctx);

/* Per draw (vertex_stage_prepare), with the modelview analysed. */
void lighting_prepare(struct gl_context *ctx);
/* Per vertex: write the colour varyings; *eye_z gets the eye-space z when the lighting program
 * computed the eye position (the fog coordinate then reuses it), and the return value says so. */
bool lighting_shade_vertex(const struct gl_context *ctx, struct vertex *v, float *eye_z);
/* After lighting_prepare: whether the draw takes the common-case path, and its per-draw values. */
void lighting_fast_prepare(struct gl_context *ctx);
/* lighting_shade_vertex's results for n (1-4) vertices, bit for bit, where derived.fast.on; eye_z[i]
 * as lighting_shade_vertex's *eye_z for v[i] when the return value is true. */
bool lighting_shade_vertices_fast(const struct gl_context *ctx, struct vertex *v, int n, float eye_z[4]);

#endif
