/* current.c — the current context, one per thread (OSMesaMakeCurrent binds it). */
#include "context/context.h"

/* initial-exec: one TLS access per lookup, no __tls_get_addr call (as Mesa does for its dispatch). */
static _Thread_local struct gl_context *current_context __attribute__((tls_model("initial-exec")));

struct gl_context *context_current(void)
{
    return current_context;
}

void context_set_current(struct gl_context *ctx)
{
    current_context = ctx;
}
