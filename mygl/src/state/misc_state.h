/*
 * misc_state.h — small pieces of GL 1.x state without a stage of their own: hints, the colour index
 * (meaningless for RGBA buffers, kept and returned), the draw and read buffers of a single-buffered
 * OSMesa surface, and multisample coverage (accepted; OSMesa surfaces are single-sampled).
 */
#ifndef MYGL_MISC_STATE_H
#define MYGL_MISC_STATE_H

#include <GL/gl.h>
#include <stdbool.h>

struct misc_state {
    GLenum hint_perspective, hint_point_smooth, hint_line_smooth, hint_polygon_smooth, hint_fog;
    GLenum hint_generate_mipmap, hint_texture_compression;
    GLfloat current_index;
    GLuint clear_index;            /* Mesa keeps it as an integer (glClearIndex(2.25) reads back 2) */
    GLenum draw_buffer;            /* GL_FRONT by default; GL_NONE disables colour writes */
    GLenum read_buffer;
    GLfloat sample_coverage_value;
    bool sample_coverage_invert;   /* also a glEnable capability in Mesa (measured) */
    /* GL_MULTISAMPLE (on by default), GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
     * GL_SAMPLE_COVERAGE: stored; they change nothing on a single-sampled OSMesa buffer. */
    bool multisample, sample_alpha_to_coverage, sample_alpha_to_one, sample_coverage;
};

struct gl_context;

void misc_state_init(struct misc_state *m);

/* Queries of this area for glGet*; false when pname is not one of them. */
bool misc_state_get(const struct gl_context *ctx, GLenum pname, GLdouble *value, int *count);

/* The glEnable flag of a multisample capability, or NULL. */
bool *misc_state_capability(struct gl_context *ctx, GLenum cap);

#endif
