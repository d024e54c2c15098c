/* rotate_gl.c — built twice: into mygl-rotate (against mygl) and into mygl-rotate-osmesa (against Mesa). */
#include "rotate_gl.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <stddef.h>

int rotate_gl_matrix(float angle, float x, float y, float z, float m[16])
{
    unsigned char pixel[4] = {0, 0, 0, 0};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx)
        return -1;
    if (!OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        OSMesaDestroyContext(ctx);
        return -1;
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(angle, x, y, z);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
