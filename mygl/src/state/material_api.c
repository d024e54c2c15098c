/*
 * material_api.c — glMaterial*, glGetMaterial*, glColorMaterial and the GL_COLOR_MATERIAL tracking,
 * with Mesa 22.3's rules (vbo_attrib_tmp.h Materialfv, main/light.c; llvmpipe-lighting-facts §5.3):
 *   - face FRONT, BACK or FRONT_AND_BACK, else GL_INVALID_ENUM; shininess outside [0, 128] is
 *     GL_INVALID_VALUE; GL_COLOR_INDEXES is stored;
 *   - while GL_COLOR_MATERIAL is on, glMaterial leaves the tracked attributes alone;
 *   - glMaterial is allowed between glBegin and glEnd: it changes the material for the vertices
 *     that follow (a snapshot per call, see lighting.h);
 *   - the tracked attributes follow the current colour: glEnable(GL_COLOR_MATERIAL) and
 *     glColorMaterial copy it at once, and after drawing the material holds the last colour
 *     (synchronised lazily, before anything reads or stops the tracking);
 *   - glGetMaterial accepts FRONT or BACK only; integer colours use FLOAT_TO_INT, shininess and
 *     indexes are rounded.
 */
#include "context/context.h"
#include "state/get_convert.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SHININESS 128.0f

static const unsigned front_bits = (1u << MAT_ATTRIB_COUNT) - 1;

unsigned lighting_color_material_bits(GLenum face, GLenum mode)
{
    unsigned attr;
    switch (mode) {
    case GL_EMISSION:            attr = 1u << MAT_EMISSION; break;
    case GL_AMBIENT:             attr = 1u << MAT_AMBIENT; break;
    case GL_DIFFUSE:             attr = 1u << MAT_DIFFUSE; break;
    case GL_SPECULAR:            attr = 1u << MAT_SPECULAR; break;
    case GL_AMBIENT_AND_DIFFUSE: attr = (1u << MAT_AMBIENT) | (1u << MAT_DIFFUSE); break;
    default:                     return 0;   /* includes GL_SHININESS and GL_COLOR_INDEXES */
    }
    switch (face) {
    case GL_FRONT:          return attr;
    case GL_BACK:           return attr << MAT_ATTRIB_COUNT;
    case GL_FRONT_AND_BACK: return attr | (attr << MAT_ATTRIB_COUNT);
    default:                return 0;
    }
}

static void copy_color_to(struct lighting_state *ls, unsigned bits, const GLfloat color[4])
{
    for (int face = 0; face < 2; face++)
        for (int a = 0; a < MAT_ATTRIB_COUNT; a++)
            if (bits & MAT_BIT(face, a))
                memcpy(ls->material[face].attr[a], color, 4 * sizeof(GLfloat));
}

void lighting_sync_color_material(struct gl_context *ctx)
{
    struct lighting_state *ls = &ctx->lighting;
    if (ls->color_material)
        copy_color_to(ls, lighting_color_material_bits(ls->cm_face, ls->cm_mode), ctx->current.color);
}

/* After glEnable/glDisable(cap) changed it.  Both directions copy the current colour: enabling
 * applies it at once, and disabling keeps the colour the material was tracking last. */
void lighting_enable_changed(struct gl_context *ctx, GLenum cap)
{
    struct lighting_state *ls = &ctx->lighting;
    if (cap == GL_COLOR_MATERIAL)
        copy_color_to(ls, lighting_color_material_bits(ls->cm_face, ls->cm_mode), ctx->current.color);
}

/* Called just before GL_COLOR_MATERIAL is switched off: the material keeps the last colour. */
static void sync_before_change(struct gl_context *ctx)
{
    lighting_sync_color_material(ctx);
}

GLAPI void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    struct lighting_state *ls = &ctx->lighting;
    if (lighting_color_material_bits(face, mode) == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (ls->cm_face == face && ls->cm_mode == mode)
        return;
    FLUSH_VERTICES(ctx);
    sync_before_change(ctx);
    ls->cm_face = face;
    ls->cm_mode = mode;
    lighting_sync_color_material(ctx);
}

/* ---- per-batch snapshots for glMaterial between glBegin and glEnd ------------------------------ */

static bool push_snapshot(struct gl_context *ctx)
{
    struct lighting_state *ls = &ctx->lighting;
    if (ls->snapshot_count == ls->snapshot_capacity) {
        const int cap = ls->snapshot_capacity ? ls->snapshot_capacity * 2 : 16;
        void *p = realloc(ls->snapshots, (size_t)cap * sizeof(*ls->snapshots));
        if (!p) {
            gl_error(ctx, GL_OUT_OF_MEMORY);
            return false;
        }
        ls->snapshots = p;
        ls->snapshot_capacity = cap;
    }
    memcpy(ls->snapshots[ls->snapshot_count], ls->material, sizeof(ls->material));
    ls->current_snapshot = ls->snapshot_count++;
    return true;
}

void lighting_batch_done(struct gl_context *ctx)
{
    struct lighting_state *ls = &ctx->lighting;
    ls->snapshot_count = 0;
    ls->current_snapshot = 0;
    ls->varying_mask = 0;
}

static void material_fv(struct gl_context *ctx, GLenum face, GLenum pname, const GLfloat *params)
{
    struct lighting_state *ls = &ctx->lighting;
    unsigned update;
    switch (face) {
    case GL_FRONT:          update = front_bits; break;
    case GL_BACK:           update = front_bits << MAT_ATTRIB_COUNT; break;
    case GL_FRONT_AND_BACK: update = front_bits | (front_bits << MAT_ATTRIB_COUNT); break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    unsigned attrs;
    int n = 4;
    switch (pname) {
    case GL_EMISSION:            attrs = 1u << MAT_EMISSION; break;
    case GL_AMBIENT:             attrs = 1u << MAT_AMBIENT; break;
    case GL_DIFFUSE:             attrs = 1u << MAT_DIFFUSE; break;
    case GL_SPECULAR:            attrs = 1u << MAT_SPECULAR; break;
    case GL_AMBIENT_AND_DIFFUSE: attrs = (1u << MAT_AMBIENT) | (1u << MAT_DIFFUSE); break;
    case GL_SHININESS:
        if (params[0] < 0.0f || params[0] > MAX_SHININESS) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        attrs = 1u << MAT_SHININESS;
        n = 1;
        break;
    case GL_COLOR_INDEXES:       attrs = 1u << MAT_INDEXES; n = 3; break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    update &= attrs | (attrs << MAT_ATTRIB_COUNT);
    if (ls->color_material)
        update &= ~lighting_color_material_bits(ls->cm_face, ls->cm_mode);

    const bool inside = ctx->immediate.inside;
    bool changed = false;
    for (int f = 0; f < 2; f++)
        for (int a = 0; a < MAT_ATTRIB_COUNT; a++)
            if (update & MAT_BIT(f, a))
                for (int i = 0; i < n; i++)
                    changed |= ls->material[f].attr[a][i] != params[i];
    if (inside) {
        /* A per-vertex attribute of the batch from now on. */
        if (update == 0)
            return;
        /* A material attribute new to the batch upgrades Mesa's vbo vertex format, which draws the
         * blocks completed so far on their own, with the material still uniform there (measured:
         * otherwise their shininess counts as per-vertex, 264 feedback values wrong in a probe). */
        if (update & ~ls->varying_mask)
            immediate_flush_completed(ctx);
        if (ls->snapshot_count == 0 && !push_snapshot(ctx))
            return;
        ls->varying_mask |= update;
    } else {
        if (!changed)
            return;
        FLUSH_VERTICES(ctx);
    }
    for (int f = 0; f < 2; f++)
        for (int a = 0; a < MAT_ATTRIB_COUNT; a++)
            if (update & MAT_BIT(f, a))
                memcpy(ls->material[f].attr[a], params, (size_t)n * sizeof(GLfloat));
    if (inside)
        push_snapshot(ctx);
}

GLAPI void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    GET_CONTEXT(ctx);
    if (params)
        material_fv(ctx, face, pname, params);
}

GLAPI void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    GET_CONTEXT(ctx);
    /* Mesa passes &param to glMaterialfv: the vector names are accepted (and read three floats of garbage
     * there, measured); here the rest is 0. */
    const GLfloat p[4] = { param, 0.0f, 0.0f, 0.0f };
    material_fv(ctx, face, pname, p);
}

GLAPI void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    GET_CONTEXT(ctx);
    if (!params)
        return;
    GLfloat f[4] = { 0, 0, 0, 0 };
    switch (pname) {
    case GL_SHININESS:
        f[0] = (GLfloat)params[0];
        break;
    case GL_COLOR_INDEXES:
        for (int i = 0; i < 3; i++)
            f[i] = (GLfloat)params[i];
        break;
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
        for (int i = 0; i < 4; i++)
            f[i] = (GLfloat)((2.0f * (GLfloat)params[i] + 1.0f) * (1.0f / 4294967294.0));
        break;
    default:
        break;
    }
    material_fv(ctx, face, pname, f);
}

GLAPI void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param)
{
    GET_CONTEXT(ctx);
    /* Mesa: glMaterialf(face, pname, (GLfloat)param), no INT_TO_FLOAT (measured: 77 reads back 77.0). */
    const GLfloat p[4] = { (GLfloat)param, 0.0f, 0.0f, 0.0f };
    material_fv(ctx, face, pname, p);
}

static int material_values(struct gl_context *ctx, GLenum face, GLenum pname, const GLfloat **out)
{
    int f;
    if (face == GL_FRONT)
        f = 0;
    else if (face == GL_BACK)
        f = 1;
    else
        return 0;
    const struct material *m = &ctx->lighting.material[f];
    switch (pname) {
    case GL_AMBIENT:       *out = m->attr[MAT_AMBIENT]; return 4;
    case GL_DIFFUSE:       *out = m->attr[MAT_DIFFUSE]; return 4;
    case GL_SPECULAR:      *out = m->attr[MAT_SPECULAR]; return 4;
    case GL_EMISSION:      *out = m->attr[MAT_EMISSION]; return 4;
    case GL_SHININESS:     *out = m->attr[MAT_SHININESS]; return 1;
    case GL_COLOR_INDEXES: *out = m->attr[MAT_INDEXES]; return 3;
    default:               return 0;
    }
}

GLAPI void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    FLUSH_VERTICES(ctx);
    lighting_sync_color_material(ctx);
    const GLfloat *v = NULL;
    const int n = material_values(ctx, face, pname, &v);
    if (n == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (params)
        memcpy(params, v, (size_t)n * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    FLUSH_VERTICES(ctx);
    lighting_sync_color_material(ctx);
    const GLfloat *v = NULL;
    const int n = material_values(ctx, face, pname, &v);
    if (n == 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!params)
        return;
    const bool rounded = pname == GL_SHININESS || pname == GL_COLOR_INDEXES;
    for (int i = 0; i < n; i++)
        params[i] = rounded ? mesa_iround(v[i]) : mesa_float_to_int(v[i]);
}
