/* current.c — the current context, one per thread (OSMesaMakeCurrent binds it). */
#include "context/context.h"

/* initial-exec: one TLS access per lookup, no __tls_get_addr call (context.h reads it inline). */
_Thread_local struct gl_context *context_current_tls __attribute__((tls_model("initial-exec")));

void context_set_current(struct gl_context *ctx)
{
    context_current_tls = ctx;
}
