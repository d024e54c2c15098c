/* enable.h — setting a capability from inside the library (enable.c), with glEnable's side effects. */
#ifndef MYGL_ENABLE_H
#define MYGL_ENABLE_H

#include <GL/gl.h>
#include <stdbool.h>

struct gl_context;

/* glEnable/glDisable of `cap` on the active texture unit without the Begin/End check: flushes the
 * pending vertices and runs the side effects when the value changes.  False for an unknown cap. */
bool enable_set(struct gl_context *ctx, GLenum cap, bool value);

#endif
