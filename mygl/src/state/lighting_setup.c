/*
 * lighting_setup.c — OSMesa's default lighting state, and what Mesa derives on the CPU before a lit
 * draw (light.c:_mesa_update_tnl_spaces, compute_light_positions, update_modelview_scale;
 * prog_statevars.c; ffvertex_prog.c:make_state_key).  References: llvmpipe-lighting-facts §1, §3, §6.
 */
#include "context/context.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void set4f(GLfloat *d, GLfloat a, GLfloat b, GLfloat c, GLfloat e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

void lighting_init(struct lighting_state *ls)
{
    memset(ls, 0, sizeof(*ls));
    for (int i = 0; i < MYGL_MAX_LIGHTS; i++) {
        struct light *l = &ls->light[i];
        set4f(l->ambient, 0, 0, 0, 1);
        if (i == 0) {
            set4f(l->diffuse, 1, 1, 1, 1);
            set4f(l->specular, 1, 1, 1, 1);
        } else {
            set4f(l->diffuse, 0, 0, 0, 1);
            set4f(l->specular, 0, 0, 0, 1);
        }
        set4f(l->eye_position, 0, 0, 1, 0);
        l->spot_direction[2] = -1.0f;
        l->spot_cutoff = 180.0f;
        l->cos_cutoff = 0.0f;
        l->attenuation[0] = 1.0f;
    }
    set4f(ls->model_ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    ls->color_control = GL_SINGLE_COLOR;
    for (int f = 0; f < 2; f++) {
        struct material *m = &ls->material[f];
        set4f(m->attr[MAT_AMBIENT], 0.2f, 0.2f, 0.2f, 1.0f);
        set4f(m->attr[MAT_DIFFUSE], 0.8f, 0.8f, 0.8f, 1.0f);
        set4f(m->attr[MAT_SPECULAR], 0, 0, 0, 1);
        set4f(m->attr[MAT_EMISSION], 0, 0, 0, 1);
        set4f(m->attr[MAT_SHININESS], 0, 0, 0, 0);
        set4f(m->attr[MAT_INDEXES], 0, 1, 1, 0);
    }
    ls->cm_face = GL_FRONT_AND_BACK;
    ls->cm_mode = GL_AMBIENT_AND_DIFFUSE;
}

void lighting_free(struct lighting_state *ls)
{
    free(ls->snapshots);
    ls->snapshots = NULL;
    ls->snapshot_count = ls->snapshot_capacity = 0;
}

/* NORMALIZE_3FV: len = (x*x + y*y) + z*z; if (len) v *= 1/sqrtf(len). */
static void normalize3(GLfloat v[3])
{
    float len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (len != 0.0f) {
        len = 1.0f / sqrtf(len);
        v[0] *= len;
        v[1] *= len;
        v[2] *= len;
    }
}

/* TRANSFORM_NORMAL(to, n, m): to_i = n0*m[4i] + n1*m[4i+1] + n2*m[4i+2]. */
static void transform_normal(GLfloat to[3], const GLfloat n[3], const GLfloat *m)
{
    for (int i = 0; i < 3; i++)
        to[i] = n[0] * m[4 * i] + n[1] * m[4 * i + 1] + n[2] * m[4 * i + 2];
}

/* TRANSFORM_POINT(q, m, p): q_i = m[i]*p0 + m[4+i]*p1 + m[8+i]*p2 + m[12+i]*p3. */
static void transform_point(GLfloat q[4], const GLfloat *m, const GLfloat p[4])
{
    for (int i = 0; i < 4; i++)
        q[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * p[3];
}

static bool shininess_active(const struct lighting_state *ls, int face)
{
    if (ls->snapshot_count > 0 && (ls->varying_mask & MAT_BIT(face, MAT_SHININESS)))
        return true;
    return ls->material[face].attr[MAT_SHININESS][0] != 0.0f;
}

void lighting_prepare(struct gl_context *ctx)
{
    struct lighting_state *ls = &ctx->lighting;
    struct lighting_derived *d = &ls->derived;
    const struct gl_matrix *mv = stack_top(&ctx->transform.modelview);
    const bool length_preserving = matrix_is_length_preserving(mv);

    d->two_side = ls->two_side;
    d->separate = ls->color_control == GL_SEPARATE_SPECULAR_COLOR;
    d->local_viewer = ls->local_viewer;
    d->normalize = ls->normalize;
    d->rescale = ls->rescale_normal;
    d->cm_mask = ls->color_material ? lighting_color_material_bits(ls->cm_face, ls->cm_mode) : 0;

    /* _NeedEyeCoords (facts §1.1), including point-size attenuation (ctx->Point._Attenuated).  Not yet
     * here: eye-linear or sphere-map texgen also forces eye space (light.c:_mesa_update_tnl_spaces). */
    const GLfloat *pa = ctx->lines_points.point_attenuation;
    bool eye = !length_preserving || d->local_viewer || d->separate ||
               pa[0] != 1.0f || pa[1] != 0.0f || pa[2] != 0.0f;
    bool any_positional = false;
    for (int i = 0; i < MYGL_MAX_LIGHTS; i++) {
        const struct light *l = &ls->light[i];
        if (!l->enabled)
            continue;
        if (l->eye_position[3] != 0.0f) {
            eye = true;
            any_positional = true;
        }
        if (l->spot_cutoff != 180.0f)
            eye = true;
    }
    d->eye_space = eye;

    /* material_shininess_is_zero (make_state_key, check_active_shininess). */
    d->shininess_zero = !shininess_active(ls, 0) && !(d->two_side && shininess_active(ls, 1));
    d->need_eye_position = any_positional || (d->local_viewer && !d->shininess_zero);

    /* STATE_NORMAL_SCALE in eye space (update_modelview_scale). */
    d->normal_scale = 1.0f;
    if (!length_preserving) {
        const float *inv = mv->inv;
        float f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
        if (f < 1e-12f)
            f = 1.0f;
        d->normal_scale = 1.0f / sqrtf(f);
    }

    /* compute_light_positions. */
    GLfloat eye_z_dir[3] = { 0.0f, 0.0f, 1.0f };
    if (!eye) {
        const GLfloat z[3] = { 0.0f, 0.0f, 1.0f };
        transform_normal(eye_z_dir, z, mv->m);
    }
    d->count = 0;
    for (int i = 0; i < MYGL_MAX_LIGHTS; i++) {
        const struct light *l = &ls->light[i];
        if (!l->enabled)
            continue;
        struct light_derived *ld = &d->l[d->count++];
        ld->light = l;
        ld->positional = l->eye_position[3] != 0.0f;
        ld->spot = l->spot_cutoff != 180.0f;
        ld->attenuated = l->attenuation[0] != 1.0f || l->attenuation[1] != 0.0f || l->attenuation[2] != 0.0f;
        GLfloat p[4];
        if (eye)
            memcpy(p, l->eye_position, sizeof(p));
        else
            transform_point(p, mv->inv, l->eye_position);
        if (!ld->positional) {
            memcpy(ld->position, p, 3 * sizeof(GLfloat));
            normalize3(ld->position);
            for (int k = 0; k < 3; k++)
                ld->half[k] = ld->position[k] + eye_z_dir[k];
            normalize3(ld->half);
        } else {
            const float w_inv = 1.0f / p[3];
            for (int k = 0; k < 3; k++)
                ld->position[k] = p[k] * w_inv;
        }
        if (ld->spot) {
            if (eye) {
                memcpy(ld->spot_dir, l->spot_direction, 3 * sizeof(GLfloat));
                normalize3(ld->spot_dir);
            } else {
                GLfloat s[3];
                memcpy(s, l->spot_direction, sizeof(s));
                normalize3(s);
                transform_normal(ld->spot_dir, s, mv->m);
            }
            normalize3(ld->spot_dir);
        }
    }
}
