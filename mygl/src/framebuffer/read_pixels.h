/* read_pixels.h — the non-colour parts of glReadPixels (read_depth_stencil.c). */
#ifndef MYGL_READ_PIXELS_H
#define MYGL_READ_PIXELS_H

#include <GL/gl.h>

struct gl_context;

void read_depth_stencil(struct gl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height,
                        GLenum format, GLenum type, GLvoid *pixels);
GLuint pixel_stencil_transfer(const struct gl_context *ctx, GLuint s);

#endif
