/* api_stubs.c — what an unimplemented entry point does (see api.h). */
#include "api/api.h"

#include <stdio.h>
#include <string.h>

#define MAX_REPORTED 64

void api_not_implemented(struct gl_context *ctx, const char *name)
{
    static _Thread_local const char *reported[MAX_REPORTED];
    static _Thread_local int count;
    bool seen = false;
    for (int i = 0; i < count; i++)
        if (strcmp(reported[i], name) == 0)
            seen = true;
    if (!seen) {
        fprintf(stderr, "mygl: %s is not implemented; it raises GL_INVALID_OPERATION\n", name);
        if (count < MAX_REPORTED)
            reported[count++] = name;
    }
    if (ctx)
        gl_error(ctx, GL_INVALID_OPERATION);
}
