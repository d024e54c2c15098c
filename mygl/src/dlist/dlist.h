/*
 * dlist.h — display lists (GL 1.5 §5.4).  A list is a byte stream of records; each record is a 16-byte
 * header (opcode, total size) followed by the command's arguments, 8-byte aligned.  Generated opcodes
 * (>= 256) come from gen_api.py and are replayed by dlist_replay_generated(); the few commands whose
 * data needs special handling (images, evaluator maps, dereferenced vertex arrays) use the opcodes
 * below, saved in dlist_save.c.
 *
 * The list name table may be shared between contexts (OSMesaCreateContextExt's sharelist).
 */
#ifndef MYGL_DLIST_H
#define MYGL_DLIST_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

#include "dlist/dlist_sizes.h"

#define MYGL_MAX_LIST_NESTING 64

enum dl_custom_opcode {
    DLOP_END_OF_LIST = 0,
    DLOP_ARRAY_BEGIN,         /* glBegin of a dereferenced array draw */
    DLOP_ARRAY_VERTEX,        /* one dereferenced array element: attributes + position */
    DLOP_ARRAY_END,
    DLOP_IMAGE_COMMAND,       /* an image command with its client data and unpack state */
    DLOP_MAP,                 /* glMap1/glMap2 with compacted control points */
};

struct dl_list {
    unsigned char *data;
    size_t size, capacity;
};

struct dl_table;              /* name -> list, shared between contexts */

struct dlist_state {
    bool compiling;           /* between glNewList and glEndList */
    GLenum mode;              /* GL_COMPILE or GL_COMPILE_AND_EXECUTE */
    GLuint name;              /* the list being compiled */
    struct dl_list building;
    GLuint base;              /* glListBase */
    int depth;                /* glCallList nesting while executing */
    struct dl_table *table;
};

struct gl_context;

bool dlist_init(struct dlist_state *dl, struct dlist_state *share);
void dlist_free(struct dlist_state *dl);

/* Append a record of `args_size` bytes of arguments plus `extra` bytes of data to the list being
 * compiled; returns the zeroed argument area, or NULL (GL_OUT_OF_MEMORY recorded). */
unsigned char *dlist_append(struct gl_context *ctx, int opcode, size_t args_size, size_t extra);

/* Replay one generated record (api_wrappers.c). */
void dlist_replay_generated(struct gl_context *ctx, int op, const unsigned char *rec);
/* Replay one custom record (dlist_save.c). */
void dlist_replay_custom(struct gl_context *ctx, int op, const unsigned char *rec);

/* Zeros to hand a replayed command in place of a vector whose size was unknown at compile time. */
extern const unsigned char dl_zeros[64];

/* Compile-time handling of commands with special data (dlist_save.c). */
void dlist_compile_array_draw(struct gl_context *ctx, GLenum mode, GLsizei count, const GLuint *indices, GLint first);

#endif
