/*
 * feedback.h — glRenderMode's GL_FEEDBACK and GL_SELECT modes (GL 1.5 §5.2-§5.3) as Mesa's state
 * tracker implements them with the draw module (st_cb_feedback.c, main/feedback.c): primitives are
 * clipped (and culled) as for rendering, then reported instead of rasterised.
 */
#ifndef MYGL_FEEDBACK_H
#define MYGL_FEEDBACK_H

#include <GL/gl.h>
#include <stdbool.h>

#include "config.h"

struct feedback_state {
    GLenum render_mode;            /* GL_RENDER, GL_FEEDBACK or GL_SELECT */
    /* feedback */
    GLenum type;                   /* GL_2D ... GL_4D_COLOR_TEXTURE */
    GLfloat *buffer;
    GLsizei size;
    GLuint count;                  /* values produced (may exceed size: overflow) */
    bool line_reset;               /* the next line starts a new primitive */
    /* selection */
    GLuint *select_buffer;
    GLsizei select_size;
    GLuint select_count;
    GLuint hits;
    bool hit_flag;
    GLfloat hit_min_z, hit_max_z;
    GLuint name_stack[MYGL_MAX_NAME_STACK_DEPTH];
    GLuint name_depth;
};

struct gl_context;
struct vertex;

void feedback_init(struct feedback_state *fs);

/* One triangle (after clipping), in setup order. */
void feedback_triangle(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1,
                       const struct vertex *v2);
/* Called at the start of each new primitive (resets the line token). */
void feedback_new_primitive(struct gl_context *ctx);
/* One line or point (after clipping). */
void feedback_line(struct gl_context *ctx, const struct vertex *v0, const struct vertex *v1);
void feedback_point(struct gl_context *ctx, const struct vertex *v);

#endif
