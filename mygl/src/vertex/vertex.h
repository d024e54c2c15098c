/*
 * vertex.h — vertices as the pipeline carries them, the current attributes, and the immediate-mode
 * buffer that collects glBegin/glEnd vertices until they are drawn.
 *
 * Drawing is deferred like Mesa's vbo module: consecutive glBegin/glEnd blocks are kept until a state
 * change, glFlush/glFinish or a full buffer, and adjacent blocks of the same independent primitive
 * type are merged into one draw.  This matters for bit-exactness: llvmpipe chooses the GL_QUADS
 * diagonal per draw (llvmpipe-facts §8, item 4).
 */
#ifndef MYGL_VERTEX_H
#define MYGL_VERTEX_H

#include <GL/gl.h>
#include <stdbool.h>

/* The attributes a glVertex call latches. */
struct current_attribs {
    GLfloat color[4];
    GLfloat normal[3];
    GLfloat texcoord[4];
};

/* A vertex through the pipeline. */
struct vertex {
    GLfloat obj[4];        /* object coordinates, as given */
    GLfloat color[4];      /* colour (clamped to [0,1] before interpolation) */
    GLfloat clip[4];       /* clip coordinates (MVP x obj) */
    GLfloat win[4];        /* window x, y (y-down, llvmpipe's space), z, and 1/w */
    unsigned clipmask;     /* bit per failed clip plane (llvmpipe's order) */
};

/* One glBegin/glEnd block (or several merged) inside the immediate buffer. */
struct immediate_prim {
    GLenum mode;
    int start, count;
};

#define IMMEDIATE_MAX_PRIMS 64

struct immediate {
    bool inside;                   /* between glBegin and glEnd */
    GLenum mode;                   /* the open block's mode */
    struct vertex *verts;
    int count, capacity;
    struct immediate_prim prims[IMMEDIATE_MAX_PRIMS];
    int prim_count;
};

struct gl_context;

/* Draw everything the immediate buffer holds (no-op if empty). */
void immediate_flush(struct gl_context *ctx);
void immediate_init(struct immediate *im);
void immediate_free(struct immediate *im);

#endif
