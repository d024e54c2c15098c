/*
 * api.h — support for the generated API layer (api_wrappers.c, made by gen_api.py from GL/gl.h).
 * The wrappers are the library's exported gl* symbols; the implementations they call are the hidden
 * exec_gl* functions (every implementation file is compiled with generated/exec_names.h included first).
 */
#ifndef MYGL_API_H
#define MYGL_API_H

#include "context/context.h"

/* An entry point declared in GL/gl.h that mygl does not implement yet: raise GL_INVALID_OPERATION and
 * say so once on stderr, so that a program never goes wrong silently. */
void api_not_implemented(struct gl_context *ctx, const char *name);

#endif
