/*
 * fog_coord.c — the fog coordinate a vertex hands to the rasteriser (ffvertex_prog.c:build_fog,
 * llvmpipe-fragment-facts §1): |glFogCoord| for GL_FOG_COORD, else |z_eye|, where z_eye is the z of
 * the eye position when the lighting program already computed it (MUL+MAD, left to right) and
 * otherwise DP4(position, modelview row 2) summed in reverse order.
 */
#include "context/context.h"

#include <math.h>

void fog_vertex(const struct gl_context *ctx, struct vertex *v, bool have_eye_z, float eye_z)
{
    float fc;
    if (ctx->fog.coord_src == GL_FOG_COORD) {
        fc = v->fog_coord;
    } else if (have_eye_z) {
        fc = eye_z;
    } else {
        const float *m = ctx->transform.modelview.stack[ctx->transform.modelview.depth].m;
        fc = v->obj[3] * m[14] + v->obj[2] * m[10] + v->obj[1] * m[6] + v->obj[0] * m[2];
    }
    v->vary[VARY_FOG] = fabsf(fc);
}
