/*
 * vertex_stage.c — per-vertex processing in the arithmetic of llvmpipe's fixed-function vertex
 * program (llvmpipe-facts §2):
 *   clip = MVP x obj, summed left to right as MUL + 3 MAD with no fusion, MVP = P x MV built on the CPU;
 *   clip mask with strict comparisons; colours clamped to [0,1];
 *   window position (1/w, then (c * 1/w) * scale + translate) for vertices inside the volume.
 */
#include "vertex/vertex_stage.h"
#include "clip/clip.h"
#include "rasterize/polygon_stipple.h"
#include "context/context.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

static void update_mvp(struct gl_context *ctx)
{
    struct transform_state *t = &ctx->transform;
    struct gl_matrix *mv = stack_top(&t->modelview);
    struct gl_matrix *p = stack_top(&t->projection);
    if (mv->flags & MAT_DIRTY)
        matrix_analyse(mv);
    if (p->flags & MAT_DIRTY)
        matrix_analyse(p);
    if (t->mvp_dirty) {
        matrix_mul_matrix(&t->mvp, p, mv);
        t->mvp_dirty = false;
    }
}

/* Viewport constants as Mesa derives them and st flips them for the y-down framebuffer. */
static void update_viewport(struct gl_context *ctx, struct viewport_xform *vp)
{
    const struct transform_state *t = &ctx->transform;
    const float x = (float)t->viewport[0], y = (float)t->viewport[1];
    const float half_w = 0.5f * (float)t->viewport[2];
    const float half_h = 0.5f * (float)t->viewport[3];
    const double n = t->depth_range[0], f = t->depth_range[1];
    vp->scale[0] = half_w;
    vp->translate[0] = half_w + x;
    vp->scale[1] = -half_h;
    vp->translate[1] = (float)ctx->fb.height - (half_h + y);
    vp->scale[2] = (float)(0.5 * (f - n));
    vp->translate[2] = (float)(0.5 * (n + f));
    vp->scale[3] = 0.0f;
    vp->translate[3] = 0.0f;
}

void vertex_stage_prepare(struct gl_context *ctx)
{
    update_mvp(ctx);
    update_viewport(ctx, &ctx->draw.vp);
    user_clip_prepare(ctx);                       /* user clip planes (fragment-ops area) */
    polygon_stipple_validate(ctx);                /* llvmpipe's stipple upload (fragment-ops area) */
    ctx->draw.vary_mask = VARYMASK_COLOR0;
    ctx->draw.tex_units = texture_vertex_units(ctx);                  /* texturing units' coordinates */
    ctx->draw.vary_mask |= ctx->draw.tex_units * VARYMASK_TEX0;
    /* In GL_FEEDBACK mode Mesa's fixed-function vertex program outputs texture coordinate 0 even with
     * texturing off (untransformed, llvmpipe-texture-facts §7), so clipping interpolates it (measured
     * with evaluated texture coordinates: docs/llvmpipe-measured.md, "Evaluators"). */
    ctx->draw.feedback_tex0 = ctx->feedback.render_mode == GL_FEEDBACK && !(ctx->draw.tex_units & 1u);
    if (ctx->draw.feedback_tex0)
        ctx->draw.vary_mask |= VARYMASK_TEX0;
    ctx->draw.two_sided = false;
    /* Lighting and fog (state/lighting.h, state/fog.h). */
    if (ctx->lighting.enabled) {
        lighting_prepare(ctx);
        lighting_fast_prepare(ctx);
        if (ctx->lighting.derived.separate)
            ctx->draw.vary_mask |= VARYMASK_COLOR1;
        if (ctx->lighting.derived.two_side) {
            ctx->draw.two_sided = true;
            ctx->draw.vary_mask |= VARYMASK_BCOLOR0;
            if (ctx->lighting.derived.separate)
                ctx->draw.vary_mask |= VARYMASK_BCOLOR1;
        }
    }
    if (ctx->fog.enabled) {
        fog_prepare(ctx);
        ctx->draw.vary_mask |= VARYMASK_FOG;
    }
    /* Unlit, the primary colour output is a plain copy of the colour input (a uniform when no vertex
     * of the draw set it); a lit colour is computed, so it is always interpolated. */
    ctx->draw.uniform_vary_mask =
        (!ctx->lighting.enabled && (ctx->draw.uniform_attribs & ATTRIB_COLOR0)) ? VARYMASK_COLOR0 : 0;
}

void draw_window_position(const struct viewport_xform *vp, struct vertex *v)
{
    const float oow = 1.0f / v->clip[3];
#if defined(__SSE2__)
    /* lanes 0-2: (clip * oow) * scale + translate, as below; lane 3 is then oow itself */
    const __m128 t = _mm_add_ps(_mm_mul_ps(_mm_mul_ps(_mm_loadu_ps(v->clip), _mm_set1_ps(oow)), _mm_loadu_ps(vp->scale)),
                                _mm_loadu_ps(vp->translate));
    _mm_storeu_ps(v->win, t);
#else
    for (int i = 0; i < 3; i++)
        v->win[i] = v->clip[i] * oow * vp->scale[i] + vp->translate[i];
#endif
    v->win[3] = oow;
}

/* clip = mvp * obj, each component ((x*m_k + y*m_4+k) + z*m_8+k) + w*m_12+k, and its clip mask
 * (clip_mask's tests: x > w, 0 > x + w, ... false for NaN). */
static inline void vertex_clip(const float *m, struct vertex *v)
{
    const float x = v->obj[0], y = v->obj[1], z = v->obj[2], w = v->obj[3];
#if defined(__SSE2__)
    const __m128 c = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(x), _mm_loadu_ps(m)),
                                                      _mm_mul_ps(_mm_set1_ps(y), _mm_loadu_ps(m + 4))),
                                           _mm_mul_ps(_mm_set1_ps(z), _mm_loadu_ps(m + 8))),
                                _mm_mul_ps(_mm_set1_ps(w), _mm_loadu_ps(m + 12)));
    _mm_storeu_ps(v->clip, c);
    const __m128 cw = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 3, 3));
    /* bit k of each: lane k (x, y, z) beyond +w, and below -w */
    const unsigned above = (unsigned)_mm_movemask_ps(_mm_cmpgt_ps(c, cw)) & 7u;
    const unsigned below = (unsigned)_mm_movemask_ps(_mm_cmplt_ps(_mm_add_ps(c, cw), _mm_setzero_ps())) & 7u;
    static const unsigned char above_bits[8] = {
        0, CLIP_RIGHT, CLIP_TOP, CLIP_RIGHT | CLIP_TOP, CLIP_FAR, CLIP_RIGHT | CLIP_FAR, CLIP_TOP | CLIP_FAR,
        CLIP_RIGHT | CLIP_TOP | CLIP_FAR,
    };
    static const unsigned char below_bits[8] = {
        0, CLIP_LEFT, CLIP_BOTTOM, CLIP_LEFT | CLIP_BOTTOM, CLIP_NEAR, CLIP_LEFT | CLIP_NEAR, CLIP_BOTTOM | CLIP_NEAR,
        CLIP_LEFT | CLIP_BOTTOM | CLIP_NEAR,
    };
    v->clipmask = above_bits[above] | below_bits[below];
#else
    for (int k = 0; k < 4; k++)
        v->clip[k] = x * m[k] + y * m[4 + k] + z * m[8 + k] + w * m[12 + k];
    v->clipmask = clip_mask(v->clip);
#endif
}

/* Vertex colour clamp (GL_CLAMP_VERTEX_COLOR) of an unlit colour: a NaN component comes out 0, as
 * llvmpipe writes it for a NaN glColor (differential fuzzer, known case k8); lit colours clamp NaN
 * to 1 (llvmpipe-lighting-facts §6). */
static inline float clamp01(float c)
{
    return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
}

void vertex_stage_run(struct gl_context *ctx, struct vertex *verts, int count)
{
    const float *m = ctx->transform.mvp.m;
    const struct viewport_xform *vp = &ctx->draw.vp;
    const bool lit = ctx->lighting.enabled, lit_fast = lit && ctx->lighting.derived.fast.on;
    /* Four vertices at a time: the common-case lighting shades them together. */
    for (int base = 0; base < count; base += 4) {
        const int n = count - base < 4 ? count - base : 4;
        float eye_z[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
        bool have_eye_z = false;
        if (lit_fast)
            have_eye_z = lighting_shade_vertices_fast(ctx, &verts[base], n, eye_z);
        for (int i = 0; i < n; i++) {
            struct vertex *v = &verts[base + i];
            vertex_clip(m, v);
            if (ctx->ops.clip_user_mask)
                v->clipmask |= user_clip_mask(ctx, v->clip);
            /* Colours: lit (vertex/lighting_shade.c; the common case above) or the vertex colour;
             * then the fog coordinate. */
            if (!lit)
                for (int k = 0; k < 4; k++)
                    v->vary[VARY_COLOR0 + k] = clamp01(v->color[k]);
            else if (!lit_fast)
                have_eye_z = lighting_shade_vertex(ctx, v, &eye_z[i]);
            if (ctx->fog.enabled)
                fog_vertex(ctx, v, have_eye_z, eye_z[i]);
            if (ctx->draw.feedback_tex0)   /* feedback: the untransformed coordinate (see above) */
                for (int k = 0; k < 4; k++)
                    v->vary[VARY_TEX0 + k] = v->texcoord[0][k];
            if (v->clipmask == 0)
                draw_window_position(vp, v);
        }
    }
    /* Texture coordinates: texgen and the texture matrix (texture/texgen.c). */
    if (ctx->draw.tex_units)
        texture_vertex_run(ctx, ctx->draw.tex_units, verts, count);
}
