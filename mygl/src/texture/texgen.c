/*
 * texgen.c — glTexGen/glGetTexGen and the texture part of the vertex stage: coordinate generation,
 * then the texture matrix, in the arithmetic of Mesa's fixed-function vertex program
 * (llvmpipe-texture-facts §7):
 *   OBJECT_LINEAR  DP4(obj, plane) summed in reverse order ((w*p3 + z*p2) + y*p1) + x*p0;
 *   EYE_LINEAR     the plane is multiplied by the inverse modelview at glTexGen time (left to right),
 *                  then DP4(eye, plane') the same way, eye = MV x obj by MUL + 3 MAD;
 *   SPHERE_MAP     u = normalize(eye), n = normal by the inverse-transpose rows, r = u - 2(n.u)n,
 *                  m = rsq(r + (0,0,1))^2, tc = r*(m*0.5) + 0.5 (1-ulp residue, facts §7);
 *   texture matrix MUL + 3 MAD, only when the matrix is not the identity.
 */
#include "texture/texture.h"
#include "context/context.h"

#include <math.h>
#include <string.h>

static inline float dp4_rev(const float a[4], const float p[4])
{
    return a[3] * p[3] + a[2] * p[2] + a[1] * p[1] + a[0] * p[0];
}

static inline float dp3_rev(const float a[3], const float b[3])
{
    return a[2] * b[2] + a[1] * b[1] + a[0] * b[0];
}

unsigned texture_vertex_units(struct gl_context *ctx)
{
    unsigned units = 0;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        /* Only units that texture: with an incomplete texture Mesa disables the unit, and its
         * fixed-function vertex program does not output the coordinate (measured through feedback). */
        int dims;
        if (texture_unit_current(&ctx->texture.unit[u], &dims))
            units |= 1u << u;
    }
    return units;
}

void texture_vertex_run(struct gl_context *ctx, unsigned units, struct vertex *verts, int count)
{
    struct gl_matrix *mv = stack_top(&ctx->transform.modelview);
    if (mv->flags & MAT_DIRTY)
        matrix_analyse(mv);
    const float *m = mv->m, *inv = mv->inv;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        if (!(units & (1u << u)))
            continue;
        const struct texture_unit *unit = &ctx->texture.unit[u];
        struct gl_matrix *tm = stack_top(&ctx->transform.texture[u]);
        if (tm->flags & MAT_DIRTY)
            matrix_analyse(tm);
        const bool use_matrix = tm->type != MATRIX_IDENTITY;
        unsigned gen = 0;
        for (int c = 0; c < 4; c++)
            if (unit->gen_on[c])
                gen |= 1u << c;
        bool need_eye = false, need_sphere = false;
        for (int c = 0; c < 4; c++)
            if (gen & (1u << c)) {
                if (unit->gen[c].mode != GL_OBJECT_LINEAR)
                    need_eye = true;
                if (unit->gen[c].mode == GL_SPHERE_MAP)
                    need_sphere = true;
            }
        for (int i = 0; i < count; i++) {
            struct vertex *v = &verts[i];
            float tc[4];
            memcpy(tc, v->texcoord[u], sizeof(tc));
            if (gen) {
                float eye[4] = { 0, 0, 0, 1 };
                const float x = v->obj[0], y = v->obj[1], z = v->obj[2], w = v->obj[3];
                if (need_eye)
                    for (int k = 0; k < 4; k++)
                        eye[k] = x * m[k] + y * m[4 + k] + z * m[8 + k] + w * m[12 + k];
                float sphere[2] = { 0, 0 };
                if (need_sphere) {
                    const float len = dp3_rev(eye, eye);
                    const float rl = 1.0f / sqrtf(len);
                    const float uu[3] = { eye[0] * rl, eye[1] * rl, eye[2] * rl };
                    float n[3];
                    for (int k = 0; k < 3; k++) {
                        const float row[3] = { inv[4 * k], inv[4 * k + 1], inv[4 * k + 2] };
                        n[k] = dp3_rev(v->normal, row);
                    }
                    float t = dp3_rev(n, uu);
                    t = t + t;
                    float r[3];
                    for (int k = 0; k < 3; k++)
                        r[k] = (-t) * n[k] + uu[k];
                    const float rz[3] = { r[0], r[1], r[2] + 1.0f };
                    const float mm = 1.0f / sqrtf(dp3_rev(rz, rz));
                    const float half = mm * 0.5f;
                    sphere[0] = r[0] * half + 0.5f;
                    sphere[1] = r[1] * half + 0.5f;
                }
                for (int c = 0; c < 4; c++) {
                    if (!(gen & (1u << c)))
                        continue;
                    const struct texgen *g = &unit->gen[c];
                    switch (g->mode) {
                    case GL_OBJECT_LINEAR: tc[c] = dp4_rev(v->obj, g->object_plane); break;
                    case GL_EYE_LINEAR:    tc[c] = dp4_rev(eye, g->eye_plane); break;
                    default:               tc[c] = sphere[c]; break;   /* SPHERE_MAP: S and T only */
                    }
                }
            }
            float *out = &v->vary[VARY_TEX0 + 4 * u];
            if (use_matrix) {
                const float *T = tm->m;
                for (int k = 0; k < 4; k++)
                    out[k] = tc[0] * T[k] + tc[1] * T[4 + k] + tc[2] * T[8 + k] + tc[3] * T[12 + k];
            } else {
                memcpy(out, tc, sizeof(tc));
            }
        }
    }
}

/* ---- glTexGen ------------------------------------------------------------------------------ */

static int coord_index(GLenum coord)
{
    switch (coord) {
    case GL_S: return 0;
    case GL_T: return 1;
    case GL_R: return 2;
    case GL_Q: return 3;
    default:   return -1;
    }
}

static void tex_gen(GLenum coord, GLenum pname, const GLfloat *p)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const int c = coord_index(coord);
    if (c < 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct texgen *g = &ctx->texture.unit[ctx->transform.active_texture].gen[c];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
        const GLenum mode = (GLenum)(GLint)p[0];
        const bool ok = mode == GL_OBJECT_LINEAR || mode == GL_EYE_LINEAR || (mode == GL_SPHERE_MAP && c < 2);
        if (!ok) {
            gl_error(ctx, GL_INVALID_ENUM);
            return;
        }
        if (g->mode == mode)
            return;
        FLUSH_VERTICES(ctx);
        g->mode = mode;
        return;
    }
    case GL_OBJECT_PLANE:
        if (memcmp(g->object_plane, p, 4 * sizeof(GLfloat)) == 0)
            return;
        FLUSH_VERTICES(ctx);
        memcpy(g->object_plane, p, 4 * sizeof(GLfloat));
        return;
    case GL_EYE_PLANE: {
        struct gl_matrix *mv = stack_top(&ctx->transform.modelview);
        if (mv->flags & MAT_DIRTY)
            matrix_analyse(mv);
        float plane[4];
        mat4_transform_row_vector(plane, p, mv->inv);
        if (memcmp(g->eye_plane, plane, sizeof(plane)) == 0)
            return;
        FLUSH_VERTICES(ctx);
        memcpy(g->eye_plane, plane, sizeof(plane));
        return;
    }
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

GLAPI void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param)
{
    if (pname != GL_TEXTURE_GEN_MODE) {
        GET_CONTEXT(ctx);
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const GLfloat p[4] = { param, 0, 0, 0 };
    tex_gen(coord, pname, p);
}

GLAPI void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param)
{
    glTexGenf(coord, pname, (GLfloat)param);
}

GLAPI void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param)
{
    glTexGenf(coord, pname, (GLfloat)param);
}

GLAPI void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat *params)
{
    if (!params)
        return;
    GLfloat p[4] = { params[0], 0, 0, 0 };
    if (pname != GL_TEXTURE_GEN_MODE)
        memcpy(p, params, sizeof(p));
    tex_gen(coord, pname, p);
}

GLAPI void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat p[4] = { (GLfloat)params[0], 0, 0, 0 };
    if (pname != GL_TEXTURE_GEN_MODE)
        for (int i = 0; i < 4; i++)
            p[i] = (GLfloat)params[i];
    tex_gen(coord, pname, p);
}

GLAPI void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble *params)
{
    if (!params)
        return;
    GLfloat p[4] = { (GLfloat)params[0], 0, 0, 0 };
    if (pname != GL_TEXTURE_GEN_MODE)
        for (int i = 0; i < 4; i++)
            p[i] = (GLfloat)params[i];
    tex_gen(coord, pname, p);
}

static bool get_tex_gen(GLenum coord, GLenum pname, GLfloat *out, int *n)
{
    GET_CONTEXT_OR(ctx, false);
    if (!context_outside_begin_end(ctx))
        return false;
    const int c = coord_index(coord);
    if (c < 0) {
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
    const struct texgen *g = &ctx->texture.unit[ctx->transform.active_texture].gen[c];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: out[0] = (GLfloat)g->mode; *n = 1; return true;
    case GL_OBJECT_PLANE:     memcpy(out, g->object_plane, 4 * sizeof(GLfloat)); *n = 4; return true;
    case GL_EYE_PLANE:        memcpy(out, g->eye_plane, 4 * sizeof(GLfloat)); *n = 4; return true;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return false;
    }
}

GLAPI void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params)
{
    GLfloat v[4];
    int n;
    if (get_tex_gen(coord, pname, v, &n) && params)
        memcpy(params, v, (size_t)n * sizeof(GLfloat));
}

GLAPI void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint *params)
{
    GLfloat v[4];
    int n;
    if (get_tex_gen(coord, pname, v, &n) && params)
        for (int i = 0; i < n; i++)
            params[i] = (GLint)v[i];
}

GLAPI void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params)
{
    GLfloat v[4];
    int n;
    if (get_tex_gen(coord, pname, v, &n) && params)
        for (int i = 0; i < n; i++)
            params[i] = v[i];
}
