/* rotate_gl.h — glRotatef's matrix from whichever GL the file is linked with (mygl or Mesa's OSMesa). */
#ifndef MYGL_ROTATE_GL_H
#define MYGL_ROTATE_GL_H

#ifdef __cplusplus
extern "C" {
#endif

/* glLoadIdentity + glRotatef(angle, x, y, z) in a fresh 1x1 OSMesa context, read back with
 * glGetFloatv(GL_MODELVIEW_MATRIX) into m (column-major).  Returns 0, or -1 if no context could be made. */
int rotate_gl_matrix(float angle, float x, float y, float z, float m[16]);

#ifdef __cplusplus
}
#endif

#endif
