/* egl_osmesa_shim.h — force-included (-include) into scene_runner.cpp to build scene-runner-egl.
 *
 * The runner speaks the OSMesa context API; these macros route its four calls to an implementation on
 * EGL + llvmpipe (egl_osmesa_shim.cpp), so the very same runner source renders the very same scene
 * objects through Mesa's EGL instead of libOSMesa (which Mesa 25.1 removed).  glFinish is routed too: that
 * is where the picture is read back into the user buffer, as OSMesa's buffer holds it after glFinish.
 * The scene objects themselves are not affected (they are compiled without this header).
 */
#ifndef MYGL_EGL_OSMESA_SHIM_H
#define MYGL_EGL_OSMESA_SHIM_H

#include <GL/gl.h>
#include <GL/osmesa.h>

#ifdef __cplusplus
extern "C" {
#endif
OSMesaContext egl_shim_CreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                        OSMesaContext sharelist);
GLboolean egl_shim_MakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height);
void egl_shim_DestroyContext(OSMesaContext ctx);
void egl_shim_Finish(void);
#ifdef __cplusplus
}
#endif

#ifndef MYGL_EGL_SHIM_IMPLEMENTATION
#define OSMesaCreateContextExt egl_shim_CreateContextExt
#define OSMesaMakeCurrent egl_shim_MakeCurrent
#define OSMesaDestroyContext egl_shim_DestroyContext
#define glFinish egl_shim_Finish
#endif

#endif
