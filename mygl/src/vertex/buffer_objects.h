/*
 * buffer_objects.h — GL 1.5 buffer objects (ARB_vertex_buffer_object in core): vertex and index data
 * kept by the GL.  While a buffer is bound to GL_ARRAY_BUFFER, gl*Pointer's pointer argument is an
 * offset into it; GL_ELEMENT_ARRAY_BUFFER does the same for glDrawElements' indices.
 */
#ifndef MYGL_BUFFER_OBJECTS_H
#define MYGL_BUFFER_OBJECTS_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

struct buffer_object {
    GLuint name;
    bool created;              /* bound at least once (names from glGenBuffers exist only then) */
    unsigned char *data;
    GLsizeiptr size;
    GLenum usage;
    GLenum access;
    bool mapped;
};

struct buffer_state {
    struct buffer_object *objects;     /* sorted by name */
    size_t count, capacity;
    GLuint next_name;
    GLuint array_buffer;               /* GL_ARRAY_BUFFER binding */
    GLuint element_array_buffer;       /* GL_ELEMENT_ARRAY_BUFFER binding */
};

struct gl_context;

void buffers_init(struct buffer_state *b);
void buffers_free(struct buffer_state *b);

/* The object named `name`, or NULL (name 0 or unknown). */
struct buffer_object *buffers_lookup(struct buffer_state *b, GLuint name);

/* Resolve a pointer/offset argument against buffer `name` (0: a client pointer); NULL if the buffer
 * is mapped, missing or the offset lies outside it. */
const void *buffers_resolve(struct gl_context *ctx, GLuint name, const void *pointer);

/* glGet* values of this area; false when pname is not one. */
bool buffers_get(const struct gl_context *ctx, GLenum pname, GLint *value);

#endif
