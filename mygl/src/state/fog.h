/*
 * fog.h — fog state (glFog*, GL_FOG) and the per-draw constants llvmpipe's fragment program gets
 * (llvmpipe-fragment-facts §1).  fog_api.c holds the entry points, vertex/fog_coord.c the fog
 * coordinate of a vertex, fragment/color_sum_fog.c the colour sum and the per-fragment blend.
 */
#ifndef MYGL_FOG_H
#define MYGL_FOG_H

#include <GL/gl.h>
#include <stdbool.h>

struct gl_context;
struct vertex;

struct fog_state {
    bool enabled;                 /* GL_FOG */
    GLenum mode;                  /* GL_LINEAR, GL_EXP, GL_EXP2 */
    GLfloat density, start, end, index;
    GLfloat color[4];             /* clamped to [0, 1] */
    GLfloat color_unclamped[4];
    GLenum coord_src;             /* GL_FRAGMENT_DEPTH or GL_FOG_COORD */

    /* STATE_FOG_PARAMS_OPTIMIZED, derived per draw. */
    GLfloat linear_scale, linear_bias, exp_scale, exp2_scale;
};

void fog_init(struct fog_state *fs);
/* Per draw: the constants above. */
void fog_prepare(struct gl_context *ctx);
/* Per vertex: VARY_FOG.  eye_z is the eye position's z when the lighting program computed it. */
void fog_vertex(const struct gl_context *ctx, struct vertex *v, bool have_eye_z, float eye_z);

#endif
