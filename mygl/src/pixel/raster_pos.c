/*
 * raster_pos.c — glRasterPos* and glWindowPos* (llvmpipe-texture-facts §9).
 *
 * glRasterPos runs the point through the same vertex stage as any vertex (st_RasterPos feeds it to
 * the draw module): clip = MVP x obj, the clip mask with the user planes, and — only if no bit is set —
 * the window position; a clipped point makes the raster position invalid (a point exactly on a plane
 * stays valid).  The window y is flipped back to GL: y = fbH - y_down.  The colour, secondary colour
 * and texture coordinates are latched from the vertex stage's outputs, so lit colours arrive through
 * vertex_stage_run when lighting is added there (hook for the lighting area); until then it is the
 * clamped current colour.
 * Measured against OSMesa: GL_CURRENT_RASTER_DISTANCE is the length of the eye-space position (x, y, z
 * of modelview x obj, whatever the fog state), and without lighting the raster colour is the current
 * colour unclamped (lit colours come from the vertex stage).
 * glWindowPos is always valid: (x, y) as given, z = clamp01(z) * (far - near) + near, and the current
 * (unlit) colour.
 */
#include "context/context.h"
#include "clip/clip.h"
#include "vertex/vertex_stage.h"

#include <math.h>
#include <string.h>

static void raster_pos(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    FLUSH_VERTICES(ctx);
    struct vertex v;
    memset(&v, 0, sizeof(v));
    const struct current_attribs *cur = &ctx->current;
    v.obj[0] = x;
    v.obj[1] = y;
    v.obj[2] = z;
    v.obj[3] = w;
    memcpy(v.color, cur->color, sizeof(v.color));
    memcpy(v.secondary_color, cur->secondary_color, sizeof(v.secondary_color));
    memcpy(v.normal, cur->normal, sizeof(v.normal));
    memcpy(v.texcoord, cur->texcoord, sizeof(v.texcoord));
    v.fog_coord = cur->fog_coord;
    v.edge_flag = cur->edge_flag;
    vertex_stage_prepare(ctx);
    vertex_stage_run(ctx, &v, 1);
    struct raster_pos *rp = &ctx->ops.raster;
    if (v.clipmask) {
        rp->valid = false;
        return;
    }
    rp->valid = true;
    /* The window position as Mesa's fixed-function glRasterPos computes it on the CPU: eye =
     * modelview x obj, clip = projection x eye (two products, not the MVP), ndc = clip * (1/w), then
     * the viewport mapping in GL's y-up window space (measured: 1 ulp from the MVP route). */
    const float *mv = stack_top(&ctx->transform.modelview)->m;
    const float *pr = stack_top(&ctx->transform.projection)->m;
    float eye[4], clip[4];
    for (int r = 0; r < 4; r++)
        eye[r] = mv[r] * v.obj[0] + mv[4 + r] * v.obj[1] + mv[8 + r] * v.obj[2] + mv[12 + r] * v.obj[3];
    for (int r = 0; r < 4; r++)
        clip[r] = pr[r] * eye[0] + pr[4 + r] * eye[1] + pr[8 + r] * eye[2] + pr[12 + r] * eye[3];
    const float d = clip[3] == 0.0f ? 1.0f : 1.0f / clip[3];
    const GLint *vp = ctx->transform.viewport;
    const double n = ctx->transform.depth_range[0], f = ctx->transform.depth_range[1];
    const float sx = (float)vp[2] * 0.5f, sy = (float)vp[3] * 0.5f;
    const float sz = (float)(0.5 * (f - n)), tz = (float)(0.5 * (f + n));
    rp->win[0] = clip[0] * d * sx + (sx + (float)vp[0]);
    rp->win[1] = clip[1] * d * sy + (sy + (float)vp[1]);
    rp->win[2] = clip[2] * d * sz + tz;
    rp->win[3] = clip[3];   /* GL_CURRENT_RASTER_POSITION w is the clip w (measured) */
    rp->distance = sqrtf(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
    const unsigned mask = ctx->draw.vary_mask;
    for (int k = 0; k < 4; k++) {
        rp->color[k] = ctx->lighting.enabled ? v.vary[VARY_COLOR0 + k] : cur->color[k];
        rp->secondary_color[k] = (mask & VARYMASK_COLOR1) ? v.vary[VARY_COLOR1 + k] : 0.0f;
    }
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++)
        for (int k = 0; k < 4; k++)
            rp->texcoord[u][k] = (mask & (VARYMASK_TEX0 << u)) ? v.vary[VARY_TEX0 + 4 * u + k] : cur->texcoord[u][k];
}

static void window_pos(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z)
{
    FLUSH_VERTICES(ctx);
    struct raster_pos *rp = &ctx->ops.raster;
    const double n = ctx->transform.depth_range[0], f = ctx->transform.depth_range[1];
    const float zc = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    rp->valid = true;
    rp->win[0] = x;
    rp->win[1] = y;
    rp->win[2] = (float)(zc * (f - n) + n);
    rp->win[3] = 1.0f;
    rp->distance = 0.0f;
    memcpy(rp->color, ctx->current.color, sizeof(rp->color));
    memcpy(rp->secondary_color, ctx->current.secondary_color, sizeof(rp->secondary_color));
    memcpy(rp->texcoord, ctx->current.texcoord, sizeof(rp->texcoord));
}

#define RASTER_FAMILY(suffix, type)                                                                     \
    GLAPI void GLAPIENTRY glRasterPos2##suffix(type x, type y)                                          \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); raster_pos(ctx, (GLfloat)x, (GLfloat)y, 0.0f, 1.0f); }        \
    GLAPI void GLAPIENTRY glRasterPos3##suffix(type x, type y, type z)                                  \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); raster_pos(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, 1.0f); }  \
    GLAPI void GLAPIENTRY glRasterPos4##suffix(type x, type y, type z, type w)                          \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); raster_pos(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z, (GLfloat)w); } \
    GLAPI void GLAPIENTRY glRasterPos2##suffix##v(const type *v)                                        \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); if (v) raster_pos(ctx, (GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); } \
    GLAPI void GLAPIENTRY glRasterPos3##suffix##v(const type *v)                                        \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); if (v) raster_pos(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f); } \
    GLAPI void GLAPIENTRY glRasterPos4##suffix##v(const type *v)                                        \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); if (v) raster_pos(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]); } \
    GLAPI void GLAPIENTRY glWindowPos2##suffix(type x, type y)                                          \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); window_pos(ctx, (GLfloat)x, (GLfloat)y, 0.0f); }              \
    GLAPI void GLAPIENTRY glWindowPos3##suffix(type x, type y, type z)                                  \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); window_pos(ctx, (GLfloat)x, (GLfloat)y, (GLfloat)z); }        \
    GLAPI void GLAPIENTRY glWindowPos2##suffix##v(const type *v)                                        \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); if (v) window_pos(ctx, (GLfloat)v[0], (GLfloat)v[1], 0.0f); } \
    GLAPI void GLAPIENTRY glWindowPos3##suffix##v(const type *v)                                        \
    { GET_CONTEXT_OUTSIDE_BEGIN_END(ctx); if (v) window_pos(ctx, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2]); }

RASTER_FAMILY(s, GLshort)
RASTER_FAMILY(i, GLint)
RASTER_FAMILY(f, GLfloat)
RASTER_FAMILY(d, GLdouble)
