/* context.c — creating a context with OSMesa's default state, and destroying it. */
#include "context/context.h"
#include "rasterize/span_kernels.h"
#include "rasterize/raster_threads.h"
#include "rasterize/triangle_bin.h"

#include <stdlib.h>
#include <string.h>

static void init_stack(struct matrix_stack *s, int max_depth)
{
    s->depth = 0;
    s->top = &s->stack[0];
    s->max_depth = max_depth;
    matrix_init(&s->stack[0]);
}

static void init_transform(struct transform_state *t)
{
    t->matrix_mode = GL_MODELVIEW;
    init_stack(&t->modelview, MYGL_MAX_MODELVIEW_STACK_DEPTH);
    init_stack(&t->projection, MYGL_MAX_PROJECTION_STACK_DEPTH);
    for (int i = 0; i < MYGL_MAX_TEXTURE_UNITS; i++)
        init_stack(&t->texture[i], MYGL_MAX_TEXTURE_STACK_DEPTH);
    matrix_init(&t->mvp);
    t->mvp_dirty = true;
    t->depth_range[0] = 0.0;
    t->depth_range[1] = 1.0;
}

static void init_pixel_store(struct pixel_store *p)
{
    memset(p, 0, sizeof(*p));
    p->alignment = 4;
}

struct gl_context *context_create(struct gl_context *share)
{
    struct gl_context *ctx = calloc(1, sizeof(*ctx));
    if (!ctx)
        return NULL;
    ctx->span = calloc(1, sizeof(*ctx->span));   /* eval starts NULL (rasterize/span.h) */
    span_kernels_init();
    ctx->raster_threads = raster_threads_configured();
    if (!ctx->span || !dlist_init(&ctx->dlist, share ? &share->dlist : NULL)) {
        free(ctx->span);
        free(ctx);
        return NULL;
    }
    ctx->error = GL_NO_ERROR;
    init_transform(&ctx->transform);

    ctx->polygon.shade_model = GL_SMOOTH;
    ctx->polygon.provoking_vertex = GL_LAST_VERTEX_CONVENTION;
    ctx->polygon.cull_face = GL_BACK;
    ctx->polygon.front_face = GL_CCW;

    ctx->fragment.depth_func = GL_LESS;
    ctx->fragment.depth_mask = true;
    ctx->fragment.dither = true;
    ctx->fragment.clamp_fragment_color = GL_FIXED_ONLY;
    ctx->fragment.clamp_vertex_color = GL_TRUE;
    ctx->fragment.clamp_read_color = GL_FIXED_ONLY;

    ctx->clear.depth = 1.0;

    init_pixel_store(&ctx->pack);
    init_pixel_store(&ctx->unpack);

    const GLfloat white[4] = { 1, 1, 1, 1 };
    memcpy(ctx->current.color, white, sizeof(white));
    ctx->current.normal[2] = 1.0f;
    for (int u = 0; u < MYGL_MAX_TEXTURE_UNITS; u++)
        ctx->current.texcoord[u][3] = 1.0f;
    ctx->current.secondary_color[3] = 1.0f;
    ctx->current.edge_flag = GL_TRUE;

    fragops_init(ctx);
    immediate_init(&ctx->immediate);
    lighting_init(&ctx->lighting);
    fog_init(&ctx->fog);
    texture_state_init(&ctx->texture);
    arrays_init(&ctx->arrays);
    feedback_init(&ctx->feedback);
    misc_state_init(&ctx->misc);
    buffers_init(&ctx->buffers);
    queries_init(&ctx->queries);
    lines_points_init(&ctx->lines_points);
    eval_init(&ctx->eval);
    ctx->osmesa.y_up = true;
    attrib_stack_init(ctx);
    return ctx;
}

void context_destroy(struct gl_context *ctx)
{
    if (!ctx)
        return;
    immediate_free(&ctx->immediate);
    attrib_stack_free(&ctx->attrib);
    eval_free(&ctx->eval);
    lighting_free(&ctx->lighting);
    texture_state_free(&ctx->texture);
    dlist_free(&ctx->dlist);
    buffers_free(&ctx->buffers);
    queries_free(&ctx->queries);
    framebuffer_free(&ctx->fb);
    free(ctx->osmesa.depth_copy);
    raster_pool_destroy(ctx->raster_pool);
    raster_triangle_bin_free(ctx);
    free(ctx->span);
    free(ctx);
}
