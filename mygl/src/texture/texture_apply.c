/*
 * texture_apply.c — the texturing stage of the fragment pipeline: for each enabled unit in order,
 * look the texture up at the fragment's projected coordinate and combine it with the incoming
 * colour by the unit's environment.
 *
 * Coordinates (llvmpipe-texture-facts §2): s = s_interp * (1.0f / q_interp), always.
 * LOD (§3.1): one per 2x2 quad aligned to even (x, y), from the projected coordinates at the quad's
 * top-left, top-right and bottom-left pixels, evaluated through span->eval even where the primitive
 * does not cover them.
 * Environment (§6): float arithmetic per fragment in the forms of Mesa's fixed-function fragment
 * program (INTERPOLATE as a*c + b*(1-c)), the env colour clamped to [0,1]; the result is rounded to
 * 8 bits only at the colour write.
 */
#include "texture/texture.h"
#include "texture/texture_sample.h"
#include "context/context.h"
#include "rasterize/span.h"

static inline float sat(float x)
{
    return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

static inline float interp(float a, float b, float c)
{
    return a * c + b * (1.0f - c);
}

/* The projected (s, t) of `unit` at pixel (x, y) through the rasteriser's evaluator. */
static void projected_at(const struct span *sp, int slot, int x, int y, float st[2])
{
    const float s = sp->eval(sp->eval_data, slot + 0, x, y);
    const float t = sp->eval(sp->eval_data, slot + 1, x, y);
    const float q = sp->eval(sp->eval_data, slot + 3, x, y);
    const float rq = 1.0f / q;
    st[0] = s * rq;
    st[1] = t * rq;
}

static void combine(GLenum mode, GLenum base, const float cc[4], const float ct[4], float cf[4])
{
    float r[4];
    const float at = ct[3], af = cf[3];
    switch (mode) {
    case GL_REPLACE:
        switch (base) {
        case GL_ALPHA:           r[0] = cf[0]; r[1] = cf[1]; r[2] = cf[2]; r[3] = at; break;
        case GL_LUMINANCE:
        case GL_RGB:             r[0] = ct[0]; r[1] = ct[1]; r[2] = ct[2]; r[3] = af; break;
        default:                 r[0] = ct[0]; r[1] = ct[1]; r[2] = ct[2]; r[3] = at; break;   /* RGBA, LA, I */
        }
        break;
    case GL_MODULATE:
        for (int c = 0; c < 3; c++)
            r[c] = base == GL_ALPHA ? cf[c] : ct[c] * cf[c];
        r[3] = (base == GL_RGB || base == GL_LUMINANCE) ? af : at * af;
        break;
    case GL_DECAL:
        if (base == GL_RGBA) {
            for (int c = 0; c < 3; c++)
                r[c] = interp(ct[c], cf[c], at);
        } else if (base == GL_RGB) {
            for (int c = 0; c < 3; c++)
                r[c] = ct[c];
        } else {
            for (int c = 0; c < 3; c++)
                r[c] = cf[c];
        }
        r[3] = af;
        break;
    case GL_BLEND:
        for (int c = 0; c < 3; c++)
            r[c] = base == GL_ALPHA ? cf[c] : interp(cc[c], cf[c], ct[c]);
        switch (base) {
        case GL_RGB: case GL_LUMINANCE: r[3] = af; break;
        case GL_INTENSITY:              r[3] = interp(cc[3], af, at); break;
        default:                        r[3] = at * af; break;
        }
        break;
    default: /* GL_ADD */
        for (int c = 0; c < 3; c++)
            r[c] = base == GL_ALPHA ? cf[c] : sat(ct[c] + cf[c]);
        switch (base) {
        case GL_RGB: case GL_LUMINANCE: r[3] = af; break;
        case GL_INTENSITY:              r[3] = sat(at + af); break;
        default:                        r[3] = at * af; break;
        }
        break;
    }
    for (int c = 0; c < 4; c++)
        cf[c] = r[c];
}

void fragment_texture(struct gl_context *ctx, struct span *sp)
{
    if (!(sp->vary_mask & VARYMASK_TEX_ALL))   /* no texture coordinates: texturing is off for this draw */
        return;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        if (!(sp->vary_mask & (VARYMASK_TEX0 << u)))
            continue;
        const struct texture_unit *unit = &ctx->texture.unit[u];
        int dims;
        const struct texture_object *t = texture_unit_current(unit, &dims);
        if (!t)
            continue;
        struct sampler smp;
        sampler_init(&smp, t, dims, unit->lod_bias);
        const GLenum base = t->image[smp.first].base_format;
        float cc[4];
        for (int c = 0; c < 4; c++)
            cc[c] = sat(unit->env_color[c]);
        const int slot = VARY_TEX0 + 4 * u;
        const float *as = sp->attr[slot], *at = sp->attr[slot + 1], *aq = sp->attr[slot + 3];
        struct lod_choice lod = { false, smp.first, smp.first, 0.0f, 0 };
        int lod_quad = -1;   /* x of the quad whose LOD `lod` holds */
        const int qy = sp->y & ~1;
        for (int i = 0; i < sp->count; i++) {
            if (!sp->live[i])
                continue;
            const int x = sp->x + i;
            const int qx = x & ~1;
            if (smp.need_lod && qx != lod_quad) {
                float tl[2], tr[2], bl[2];
                if (sp->eval) {
                    projected_at(sp, slot, qx, qy, tl);
                    projected_at(sp, slot, qx + 1, qy, tr);
                    projected_at(sp, slot, qx, qy + 1, bl);
                } else {
                    const float rq = 1.0f / aq[i];
                    tl[0] = tr[0] = bl[0] = as[i] * rq;
                    tl[1] = tr[1] = bl[1] = at[i] * rq;
                }
                sampler_quad_lod(&smp, tl, tr, bl, &lod);
                lod_quad = qx;
            }
            const float rq = 1.0f / aq[i];
            float ct[4];
            sampler_fetch(&smp, &lod, as[i] * rq, at[i] * rq, ct);
            float cf[4];
            for (int c = 0; c < 4; c++)
                cf[c] = sp->attr[VARY_COLOR0 + c][i];
            combine(unit->env_mode, base, cc, ct, cf);
            for (int c = 0; c < 4; c++)
                sp->attr[VARY_COLOR0 + c][i] = cf[c];
        }
    }
}

void texture_span_raster_coords(struct gl_context *ctx, struct span *sp, const GLfloat texcoord[][4])
{
    if (ctx->texture.copy_pixels)
        return;
    const unsigned units = texture_vertex_units(ctx);
    sp->vary_mask |= units * VARYMASK_TEX0;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++) {
        if (!(units & (1u << u)))
            continue;
        for (int c = 0; c < 4; c++) {
            float *dst = sp->attr[VARY_TEX0 + 4 * u + c];
            for (int i = 0; i < sp->count; i++)
                dst[i] = texcoord[u][c];
        }
    }
}
