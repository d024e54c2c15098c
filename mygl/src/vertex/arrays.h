/*
 * arrays.h — client-side vertex arrays (GL 1.1 §2.8) and the client attribute stack.
 *
 *   arrays_fetch_vertex  — one array element into a pipeline vertex (inputs only)
 *   glVertexPointer ... glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements,
 *   glDrawRangeElements, glMultiDrawArrays/Elements, glEnable/DisableClientState,
 *   glPush/PopClientAttrib, glGetPointerv (arrays.c, client_attrib.c)
 */
#ifndef MYGL_ARRAYS_H
#define MYGL_ARRAYS_H

#include <GL/gl.h>
#include <stdbool.h>

#include "config.h"

struct client_array {
    bool enabled;
    GLint size;            /* components */
    GLenum type;
    GLsizei stride;        /* as given (0 = tightly packed) */
    const GLvoid *pointer;     /* a client pointer, or an offset into `buffer` */
    GLuint buffer;             /* GL_ARRAY_BUFFER bound when the pointer was set (0: none) */
    const GLubyte *base;       /* resolved for the draw being built (arrays_resolve) */
};

/* Which array is which. */
enum {
    ARRAY_VERTEX,
    ARRAY_NORMAL,
    ARRAY_COLOR,
    ARRAY_SECONDARY_COLOR,
    ARRAY_FOG_COORD,
    ARRAY_INDEX,
    ARRAY_EDGE_FLAG,
    ARRAY_TEXCOORD0,
    ARRAY_COUNT = ARRAY_TEXCOORD0 + MYGL_MAX_TEXTURE_UNITS
};

struct client_arrays {
    struct client_array a[ARRAY_COUNT];
    GLint client_active_texture;     /* glClientActiveTexture unit index */
};

struct gl_context;

/* glPushClientAttrib's stack; the pixel-store structs are the context's own type. */
#include "context/pixel_store.h"

struct client_attrib_entry {
    GLbitfield mask;
    struct pixel_store pack, unpack;
    struct client_arrays arrays;
};

struct client_attrib_stack {
    struct client_attrib_entry entries[MYGL_MAX_CLIENT_ATTRIB_STACK_DEPTH];
    int depth;
};

struct vertex;

void arrays_init(struct client_arrays *arrays);

/* Resolve every enabled array's data pointer (client memory or buffer object) before fetching. */
void arrays_resolve(struct gl_context *ctx);

/* The attribute values and position of array element `index` (current values where an array is off). */
struct current_attribs;
void arrays_fetch(const struct gl_context *ctx, GLint index, struct current_attribs *cur, GLfloat pos[4]);

/* True if `cap` names a client array; *enabled then points at its flag. */
bool arrays_capability(struct gl_context *ctx, GLenum cap, bool **enabled);

/* State queries for GL_*_ARRAY_SIZE/TYPE/STRIDE and friends; false if pname is not one. */
bool arrays_get(const struct gl_context *ctx, GLenum pname, GLint *value);

#endif
