/*
 * attrib_stack.h — the server attribute stack (glPushAttrib / glPopAttrib, GL 1.5 §6.1.14 and the
 * attribute column of tables 6.5-6.30).  Each level is allocated at its first push and holds a copy of
 * every group's state; its mask, and which groups changed since, say what glPopAttrib restores.
 * attrib_stack.c.
 */
#ifndef MYGL_ATTRIB_STACK_H
#define MYGL_ATTRIB_STACK_H

#include <GL/gl.h>

#include "config.h"
#include "vertex/vertex.h"

struct attrib_entry;          /* one pushed level (attrib_stack.c) */

struct attrib_stack {
    struct attrib_entry *entries[MYGL_MAX_ATTRIB_STACK_DEPTH];
    int depth;                /* GL_ATTRIB_STACK_DEPTH */
    /* Which groups changed since the last push or pop (Mesa's PopAttribState): changed_base plus the
     * groups whose state differs from `snapshot`; `scratch` is working space. */
    struct attrib_entry *snapshot, *scratch;
    GLbitfield changed_base;
    /* The current attributes as Mesa's context holds them: its vbo keeps glColor, glNormal, ... to
     * itself and copies them over only at a flush (attrib_stack_flush_current), and only then does
     * a change count as one of the current group. */
    struct current_attribs flushed_current;
    GLfloat flushed_index;
};

struct gl_context;

/* After the context's defaults are set. */
void attrib_stack_init(struct gl_context *ctx);
void attrib_stack_free(struct attrib_stack *st);
/* Mesa's vbo copy of the current attributes into the context (drawn vertices, glPushAttrib of
 * GL_CURRENT_BIT or GL_LIGHTING_BIT, glPopAttrib of GL_CURRENT_BIT, glGet of a current value). */
void attrib_stack_flush_current(struct gl_context *ctx);

#endif
