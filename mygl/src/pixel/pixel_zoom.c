/*
 * pixel_zoom.c — which image pixel lands where when glDrawPixels or glCopyPixels draws under a
 * glPixelZoom other than (1, 1).  llvmpipe draws the image as a textured quad (st_cb_drawpixels.c,
 * draw_textured_quad) and mygl follows it step by step (measured: docs/llvmpipe-measured.md, "Pixel
 * zoom"):
 *   - corners x0 = x, x1 = x + w*zx, y0 = y, y1 = y + h*zy in GL window coordinates (float), taken
 *     to clip space as v / size * 2 - 1 and back through a viewport of scale (W/2, -H/2) and
 *     translate (W/2, H/2);
 *   - the quad is the fan (x0,y1) (x1,y1) (x1,y0) (x0,y0) with texture coordinates (0,1) (1,1)
 *     (1,0) (0,0), drawn as the triangles (v0,v1,v2) (v0,v2,v3), each clipped against the view volume
 *     like geometry; glCopyPixels' texture holds the rows top first (st copies from the y-down
 *     buffer), so its t runs 0 at the top to 1 at the bottom and counts rows from the top;
 *   - triangle coverage and attribute planes as for any triangle; the image is sampled NEAREST:
 *     texel floor(s * w), floor(t * h), clamped to the image.
 */
#include "pixel/pixel_zoom.h"
#include "clip/clip.h"
#include "context/context.h"
#include "rasterize/triangle.h"

#include <math.h>
#include <string.h>

struct zoom_rows {
    const struct gl_context *ctx;
    int width, height;                 /* the image */
    bool top_down;                     /* texture row 0 is the image's top row (glCopyPixels) */
    struct plane planes[2];            /* s and t of the triangle being covered */
    pixel_zoom_run_fn emit;
    void *data;
};

static int texel_index(float coord, int size)
{
    const float f = floorf(coord * (float)size);
    if (!(f >= 0.0f))
        return 0;
    return f > (float)(size - 1) ? size - 1 : (int)f;
}

static void zoom_row(void *data, int y, int x0, int x1)
{
    struct zoom_rows *r = data;
    int src_i[SPAN_MAX], src_j[SPAN_MAX];
    const float fy = (float)y;
    for (int start = x0; start <= x1; start += SPAN_MAX) {
        const int n = (x1 - start + 1) < SPAN_MAX ? (x1 - start + 1) : SPAN_MAX;
        for (int k = 0; k < n; k++) {
            const float fx = (float)(start + k);
            src_i[k] = texel_index(plane_eval(&r->planes[0], fx, fy), r->width);
            const int row = texel_index(plane_eval(&r->planes[1], fx, fy), r->height);
            src_j[k] = r->top_down ? r->height - 1 - row : row;
        }
        r->emit(r->data, r->ctx->fb.height - 1 - y, start, n, src_i, src_j);
    }
}

static void cover(struct zoom_rows *r, const struct vertex *a, const struct vertex *b, const struct vertex *c)
{
    static const int slots[2] = { VARY_TEX0, VARY_TEX0 + 1 };
    raster_triangle_cover(r->ctx->fb.width, r->ctx->fb.height, a, b, c, 2, slots, r->planes, zoom_row, r);
}

/* One triangle of the fan: whole, rejected, or clipped into a fan (p[i-1], p[i], p[0]) as geometry. */
static void zoom_triangle(struct gl_context *ctx, struct zoom_rows *r, const struct vertex *a,
                          const struct vertex *b, const struct vertex *c)
{
    const unsigned or_mask = a->clipmask | b->clipmask | c->clipmask;
    if (or_mask == 0) {
        cover(r, a, b, c);
        return;
    }
    if (a->clipmask & b->clipmask & c->clipmask)
        return;
    struct vertex storage[CLIP_MAX_POLYGON];
    const struct vertex *poly[CLIP_MAX_POLYGON];
    const int n = clip_triangle(ctx, a, b, c, or_mask, storage, poly, NULL);
    for (int i = 2; i < n; i++)
        cover(r, poly[i - 1], poly[i], poly[0]);
}

void pixel_zoom_runs(struct gl_context *ctx, int x, int y, int width, int height, bool top_down,
                     pixel_zoom_run_fn emit, void *data)
{
    const float zx = ctx->ops.zoom_x, zy = ctx->ops.zoom_y;
    const float fw = (float)ctx->fb.width, fh = (float)ctx->fb.height;
    const float gx[2] = { (float)x, (float)x + (float)width * zx };
    const float gy[2] = { (float)y, (float)y + (float)height * zy };
    /* The quad's own viewport (cso_set_viewport_dims, inverted for the y-down buffer); the clipper
     * reads it, and the texture coordinates, from the draw state, restored afterwards. */
    const struct viewport_xform saved_vp = ctx->draw.vp;
    const unsigned saved_mask = ctx->draw.vary_mask;
    struct viewport_xform *vp = &ctx->draw.vp;
    vp->scale[0] = 0.5f * fw;
    vp->translate[0] = 0.5f * fw;
    vp->scale[1] = -(0.5f * fh);
    vp->translate[1] = 0.5f * fh;
    vp->scale[2] = 0.5f;
    vp->translate[2] = 0.5f;
    vp->scale[3] = 0.0f;
    vp->translate[3] = 0.0f;
    ctx->draw.vary_mask = VARYMASK_TEX0;

    /* v0 = (x0, y1), v1 = (x1, y1), v2 = (x1, y0), v3 = (x0, y0) */
    static const int corner_x[4] = { 0, 1, 1, 0 }, corner_y[4] = { 1, 1, 0, 0 };
    struct vertex v[4];
    for (int k = 0; k < 4; k++) {
        struct vertex *p = &v[k];
        memset(p, 0, sizeof(*p));
        p->clip[0] = gx[corner_x[k]] / fw * 2.0f - 1.0f;
        p->clip[1] = gy[corner_y[k]] / fh * 2.0f - 1.0f;
        p->clip[2] = 0.0f;
        p->clip[3] = 1.0f;
        p->clipmask = clip_mask(p->clip);
        p->vary[VARY_TEX0] = (float)corner_x[k];
        p->vary[VARY_TEX0 + 1] = (float)(top_down ? 1 - corner_y[k] : corner_y[k]);
        p->edge_flag = GL_TRUE;
        draw_window_position(vp, p);
    }
    struct zoom_rows r = { ctx, width, height, top_down, { { 0, 0, 0 }, { 0, 0, 0 } }, emit, data };
    zoom_triangle(ctx, &r, &v[0], &v[1], &v[2]);
    zoom_triangle(ctx, &r, &v[0], &v[2], &v[3]);

    ctx->draw.vp = saved_vp;
    ctx->draw.vary_mask = saved_mask;
}
