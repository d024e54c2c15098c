/* flush.c — glFlush and glFinish: draw what is pending and copy the image to the user's buffer. */
#include "context/context.h"
#include "pixel/pixel_path.h"
#include "framebuffer/present.h"

GLAPI void GLAPIENTRY glFlush(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bitmap_cache_flush(ctx);
    present_flush(ctx);
}

GLAPI void GLAPIENTRY glFinish(void)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    bitmap_cache_flush(ctx);
    present_flush(ctx);
}
