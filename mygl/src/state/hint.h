/* hint.h — glHint state.  llvmpipe ignores every hint (llvmpipe-fragment-facts §1: GL_FOG_HINT has no
 * effect), so the values are only stored and returned by glGet. */
#ifndef MYGL_HINT_H
#define MYGL_HINT_H

#include <GL/gl.h>

struct hint_state {
    GLenum perspective_correction, point_smooth, line_smooth, polygon_smooth, fog;
    GLenum generate_mipmap, texture_compression;
};

void hint_init(struct hint_state *h);

#endif
