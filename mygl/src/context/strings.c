/* strings.c — glGetString.  The version string tells the truth: mygl implements GL 1.5 fixed function. */
#include "context/context.h"

GLAPI const GLubyte *GLAPIENTRY glGetString(GLenum name)
{
    GET_CONTEXT_OR(ctx, NULL);
    if (!context_outside_begin_end(ctx))
        return NULL;
    switch (name) {
    case GL_VENDOR:     return (const GLubyte *)"mygl";
    case GL_RENDERER:   return (const GLubyte *)"mygl software rasterizer (llvmpipe-exact)";
    case GL_VERSION:    return (const GLubyte *)"1.5 mygl 0.1.0";
    case GL_EXTENSIONS: return (const GLubyte *)"";
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
}
