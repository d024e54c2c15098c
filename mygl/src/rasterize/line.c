/*
 * line.c — aliased lines, bit-exact with llvmpipe's line setup (lp_setup_line.c try_setup_line;
 * llvmpipe-facts §5, llvmpipe-lighting-facts §7).
 *
 * A GL line becomes a parallelogram: along the major axis it runs between the two endpoints, each
 * moved by up to half a pixel so that the start and end pixels follow the diamond-exit rule; across
 * it is the integer width wide.  Corners snap to 1/256 pixel rounding half away from zero, and the
 * four edges are tested at pixel centres with the triangle rasteriser's bottom-left bias.
 *
 * Attributes vary only along the major axis: with dx = x1 - x2, dy = y1 - y2 (v1 the first vertex)
 * and ooa = 1/(dx^2 + dy^2), an x-major line has dadx = ((a1 - a2) * dx(1 + (dy/dx)^2)) * ooa and
 * dady = 0, a0 = a1 - (dadx (x1 - 0.5) + dady (y1 - 0.5)); y-major is the mirror image.
 */
#include "rasterize/line.h"
#include "context/context.h"
#include "fragment/fragment.h"
#include "rasterize/triangle.h"

#include <math.h>
#include <stdint.h>

static inline bool sign_nonneg(float x)
{
    return x >= 0.0f;
}

static inline float fracf(float f)
{
    return f - floorf(f);
}

struct line_edge {
    int64_t c, dcdx, dcdy;   /* dcdx, dcdy scaled by 256 */
};

static int64_t floor_div(int64_t a, int64_t b)   /* b > 0 */
{
    int64_t q = a / b;
    if ((a % b != 0) && (a < 0))
        q--;
    return q;
}

static void edge_span(const struct line_edge *e, int64_t y, int64_t *lo, int64_t *hi)
{
    const int64_t k = e->c + e->dcdy * y;     /* E(X) = k - dcdx*X > 0 */
    if (e->dcdx > 0) {
        const int64_t xmax = floor_div(k - 1, e->dcdx);
        if (xmax < *hi) *hi = xmax;
    } else if (e->dcdx < 0) {
        const int64_t xmin = floor_div(-k, -e->dcdx) + 1;
        if (xmin > *lo) *lo = xmin;
    } else if (k <= 0) {
        *lo = 1;
        *hi = 0;
    }
}

/* Linear coefficients along a line (linear_coef), from the original first vertex. */
struct line_coef {
    float dx, dy, ooa, x1, y1;
};

/* span->eval (rasterize/span.h): a varying anywhere in the line's planes, the same arithmetic as the
 * spans below, so that the texture stage can take its per-quad derivatives. */
struct line_eval {
    const struct plane *pw, *p;
    const signed char *index;          /* slot -> plane, -1 if inactive */
    const bool *constant;
    const float *value;
};

static float line_eval_at(const void *data, int slot, int x, int y)
{
    const struct line_eval *le = data;
    const int k = le->index[slot];
    if (k < 0)
        return 0.0f;
    if (le->constant[k])
        return le->value[k];
    const float rw = 1.0f / plane_eval(le->pw, (float)x, (float)y);
    return plane_eval(&le->p[k], (float)x, (float)y) * rw;
}

static void coef(struct plane *p, const struct line_coef *lc, float a1, float a2)
{
    const float da21 = a1 - a2;
    p->dadx = da21 * lc->dx * lc->ooa;
    p->dady = da21 * lc->dy * lc->ooa;
    p->a0 = a1 - (p->dadx * (lc->x1 - 0.5f) + p->dady * (lc->y1 - 0.5f));
}

void raster_line(struct gl_context *ctx, const struct vertex *v1, const struct vertex *v2,
                 int width, const struct vertex *provoking)
{
    /* A non-finite or out-of-range window position cannot be snapped: nothing is drawn. */
    if (!lp_snappable(v1->win[0]) || !lp_snappable(v1->win[1]) || !lp_snappable(v2->win[0]) ||
        !lp_snappable(v2->win[1]))
        return;
    float dx = v1->win[0] - v2->win[0];
    float dy = v1->win[1] - v2->win[1];
    const float area = dx * dx + dy * dy;
    if (area == 0.0f)
        return;

    struct line_coef lc = { dx, dy, 1.0f / area, v1->win[0], v1->win[1] };
    const struct vertex *orig_v1 = v1, *orig_v2 = v2;

    float x_offset = 0, y_offset = 0, x_offset_end = 0, y_offset_end = 0;
    const float x1diff = v1->win[0] - floorf(v1->win[0]) - 0.5f;
    const float y1diff = v1->win[1] - floorf(v1->win[1]) - 0.5f;
    float x2diff = v2->win[0] - floorf(v2->win[0]) - 0.5f;
    float y2diff = v2->win[1] - floorf(v2->win[1]) - 0.5f;
    const int fixed_width = width * 256;
    bool draw_start, draw_end, will_draw_start, will_draw_end;
    int x[4], y[4];

    if (fabsf(dx) >= fabsf(dy)) {
        const float dydx = dy / dx;
        /* x-major */
        if (y2diff == -0.5f && dy < 0.0f)
            y2diff = 0.5f;
        /* diamond-exit test for the start point */
        if (fabsf(x1diff) + fabsf(y1diff) < 0.5f)
            draw_start = true;
        else if (sign_nonneg(x1diff) == sign_nonneg(-dx))
            draw_start = false;
        else if (sign_nonneg(-y1diff) != sign_nonneg(dy))
            draw_start = true;
        else {
            const float yintersect = fracf(v1->win[1]) + x1diff * dydx;
            draw_start = yintersect < 1.0f && yintersect > 0.0f;
        }
        /* ... and for the end point */
        if (fabsf(x2diff) + fabsf(y2diff) < 0.5f)
            draw_end = false;
        else if (sign_nonneg(x2diff) != sign_nonneg(-dx))
            draw_end = false;
        else if (sign_nonneg(-y2diff) == sign_nonneg(dy))
            draw_end = true;
        else {
            const float yintersect = fracf(v2->win[1]) + x2diff * dydx;
            draw_end = yintersect < 1.0f && yintersect > 0.0f;
        }

        lc.dx *= 1.0f + dydx * dydx;
        lc.dy = 0.0f;

        if (dx < 0.0f) {
            const struct vertex *t = v1; v1 = v2; v2 = t;
            will_draw_start = x1diff <= 0.0f;
            if (will_draw_start != draw_start) {
                x_offset_end = -x1diff - 0.5f;
                y_offset_end = x_offset_end * dydx;
            }
            will_draw_end = x2diff > 0.0f;
            if (will_draw_end != draw_end) {
                x_offset = -x2diff - 0.5f;
                y_offset = x_offset * dydx;
            }
        } else {
            will_draw_start = x1diff > 0.0f;
            if (will_draw_start != draw_start) {
                x_offset = -x1diff + 0.5f;
                y_offset = x_offset * dydx;
            }
            will_draw_end = x2diff <= 0.0f;
            if (will_draw_end != draw_end) {
                x_offset_end = -x2diff + 0.5f;
                y_offset_end = x_offset_end * dydx;
            }
        }
        x[0] = lp_iround(256.0f * (v1->win[0] + x_offset - 0.5f));
        x[1] = lp_iround(256.0f * (v2->win[0] + x_offset_end - 0.5f));
        x[2] = x[1];
        x[3] = x[0];
        y[0] = lp_iround(256.0f * (v1->win[1] + y_offset - 0.5f)) - fixed_width / 2;
        y[1] = lp_iround(256.0f * (v2->win[1] + y_offset_end - 0.5f)) - fixed_width / 2;
        y[2] = lp_iround(256.0f * (v2->win[1] + y_offset_end - 0.5f)) + fixed_width / 2;
        y[3] = lp_iround(256.0f * (v1->win[1] + y_offset - 0.5f)) + fixed_width / 2;
    } else {
        const float dxdy = dx / dy;
        /* y-major */
        if (x2diff == -0.5f && dx < 0.0f)
            x2diff = 0.5f;
        if (fabsf(x1diff) + fabsf(y1diff) < 0.5f)
            draw_start = true;
        else if (sign_nonneg(-y1diff) == sign_nonneg(dy))
            draw_start = false;
        else if (sign_nonneg(x1diff) != sign_nonneg(-dx))
            draw_start = true;
        else {
            const float xintersect = fracf(v1->win[0]) + y1diff * dxdy;
            draw_start = xintersect < 1.0f && xintersect > 0.0f;
        }
        if (fabsf(x2diff) + fabsf(y2diff) < 0.5f)
            draw_end = false;
        else if (sign_nonneg(-y2diff) != sign_nonneg(dy))
            draw_end = false;
        else if (sign_nonneg(x2diff) == sign_nonneg(-dx))
            draw_end = true;
        else {
            const float xintersect = fracf(v2->win[0]) + y2diff * dxdy;
            draw_end = xintersect < 1.0f && xintersect >= 0.0f;
        }

        lc.dx = 0.0f;
        lc.dy *= 1.0f + dxdy * dxdy;

        if (dy > 0.0f) {
            const struct vertex *t = v1; v1 = v2; v2 = t;
            /* bottom_edge_rule = 1 */
            will_draw_start = y1diff >= 0.0f;
            will_draw_end = y2diff < 0.0f;
            if (will_draw_start != draw_start) {
                y_offset_end = -y1diff + 0.5f;
                x_offset_end = y_offset_end * dxdy;
            }
            if (will_draw_end != draw_end) {
                y_offset = -y2diff + 0.5f;
                x_offset = y_offset * dxdy;
            }
        } else {
            will_draw_start = y1diff < 0.0f;
            will_draw_end = y2diff >= 0.0f;
            if (will_draw_start != draw_start) {
                y_offset = -y1diff - 0.5f;
                x_offset = y_offset * dxdy;
            }
            if (will_draw_end != draw_end) {
                y_offset_end = -y2diff - 0.5f;
                x_offset_end = y_offset_end * dxdy;
            }
        }
        x[0] = lp_iround(256.0f * (v1->win[0] + x_offset - 0.5f)) - fixed_width / 2;
        x[1] = lp_iround(256.0f * (v2->win[0] + x_offset_end - 0.5f)) - fixed_width / 2;
        x[2] = lp_iround(256.0f * (v2->win[0] + x_offset_end - 0.5f)) + fixed_width / 2;
        x[3] = lp_iround(256.0f * (v1->win[0] + x_offset - 0.5f)) + fixed_width / 2;
        y[0] = lp_iround(256.0f * (v1->win[1] + y_offset - 0.5f));
        y[1] = lp_iround(256.0f * (v2->win[1] + y_offset_end - 0.5f));
        y[2] = y[1];
        y[3] = y[0];
    }

    /* Bounding box (bottom-left convention: the y bounds round with one extra unit). */
    int minx = x[0], maxx = x[0], miny = y[0], maxy = y[0];
    for (int i = 1; i < 4; i++) {
        if (x[i] < minx) minx = x[i];
        if (x[i] > maxx) maxx = x[i];
        if (y[i] < miny) miny = y[i];
        if (y[i] > maxy) maxy = y[i];
    }
    int64_t bx0 = (minx + 255) >> 8, bx1 = ((maxx + 255) >> 8) - 1;
    int64_t by0 = (miny + 255 + 1) >> 8, by1 = ((maxy + 255 + 1) >> 8) - 1;
    if (bx0 < 0) bx0 = 0;
    if (by0 < 0) by0 = 0;
    if (bx1 > ctx->fb.width - 1) bx1 = ctx->fb.width - 1;
    if (by1 > ctx->fb.height - 1) by1 = ctx->fb.height - 1;
    if (bx0 > bx1 || by0 > by1)
        return;

    struct line_edge e[4];
    for (int i = 0; i < 4; i++) {
        const int j = (i + 1) & 3;
        const int64_t dcdy = (int64_t)x[i] - x[j];
        const int64_t dcdx = (int64_t)y[i] - y[j];
        int64_t c = dcdx * x[i] - dcdy * y[i];
        if (dcdx < 0 || (dcdx == 0 && dcdy < 0))
            c++;
        e[i].c = c;
        e[i].dcdx = dcdx * 256;
        e[i].dcdy = dcdy * 256;
    }

    /* Attribute planes, from the original vertex order. */
    struct plane pz, pw;
    coef(&pz, &lc, orig_v1->win[2], orig_v2->win[2]);
    coef(&pw, &lc, orig_v1->win[3], orig_v2->win[3]);
    const bool flat = ctx->polygon.shade_model == GL_FLAT;
    int count = 0;
    unsigned char dst[VARY_COUNT];
    bool constant[VARY_COUNT];
    float value[VARY_COUNT];
    struct plane p[VARY_COUNT];
    signed char index[VARY_COUNT];
    for (int slot = 0; slot < VARY_COUNT; slot++)
        index[slot] = -1;
    for (unsigned mask = ctx->draw.vary_mask & ~(VARYMASK_BCOLOR0 | VARYMASK_BCOLOR1); mask; mask &= mask - 1) {
        const int group = __builtin_ctz(mask);
        const bool is_color = group == 0 || group == 1;
        const int n = group == 4 ? 1 : 4;
        for (int c = 0; c < n; c++) {
            const int slot = group * 4 + c;
            const int k = count++;
            dst[k] = (unsigned char)slot;
            index[slot] = (signed char)k;
            constant[k] = (flat && is_color) || (ctx->draw.uniform_vary_mask & (1u << group));
            if (constant[k])
                value[k] = provoking->vary[slot];
            else
                coef(&p[k], &lc, orig_v1->vary[slot] * orig_v1->win[3], orig_v2->vary[slot] * orig_v2->win[3]);
        }
    }

    struct span *sp = ctx->span;
    const struct line_eval le = { &pw, p, index, constant, value };
    for (int64_t yy = by0; yy <= by1; yy++) {
        int64_t lo = bx0, hi = bx1;
        for (int i = 0; i < 4 && lo <= hi; i++)
            edge_span(&e[i], yy, &lo, &hi);
        if (lo > hi)
            continue;
        const float fy = (float)yy;
        for (int64_t start = lo; start <= hi; start += SPAN_MAX) {
            const int n = (hi - start + 1) < SPAN_MAX ? (int)(hi - start + 1) : SPAN_MAX;
            sp->stipple = false;   /* polygon stipple is for polygons */
            sp->x = (int)start;
            sp->y = (int)yy;
            sp->count = n;
            sp->front_facing = true;
            sp->vary_mask = ctx->draw.vary_mask;
            float rw[SPAN_MAX];
            for (int i = 0; i < n; i++) {
                const float fx = (float)(start + i);
                const float z = plane_eval(&pz, fx, fy);
                sp->z[i] = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
                rw[i] = 1.0f / plane_eval(&pw, fx, fy);
                sp->live[i] = 1;
            }
            for (int k = 0; k < count; k++) {
                float *d = sp->attr[dst[k]];
                if (constant[k]) {
                    for (int i = 0; i < n; i++)
                        d[i] = value[k];
                } else {
                    for (int i = 0; i < n; i++)
                        d[i] = plane_eval(&p[k], (float)(start + i), fy) * rw[i];
                }
            }
            sp->eval = line_eval_at;
            sp->eval_data = &le;
            fragment_process_span(ctx, sp);
            sp->eval = NULL;
            sp->eval_data = NULL;
        }
    }
}
