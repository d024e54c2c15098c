/* current.c — the current context, one per thread (OSMesaMakeCurrent binds it). */
#include "context/context.h"

static _Thread_local struct gl_context *current_context;

struct gl_context *context_current(void)
{
    return current_context;
}

void context_set_current(struct gl_context *ctx)
{
    current_context = ctx;
}
