/* select_cull_probe.c — culling of zero-area triangles in feedback mode, and hit records around a name-stack
 * error in selection mode (docs/llvmpipe-measured.md, "Immediate-mode batches"; not built by CMake):
 *   cc select_cull_probe.c $(pkg-config --cflags --libs osmesa) -o ref
 *   cc select_cull_probe.c -I<tree>/mygl/include -L<build>/mygl -lmygl -Wl,-rpath,<build>/mygl -o my
 *   GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 ./ref > a; ./my > b; diff a b */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

static unsigned char buf[16 * 16 * 4];

static void tri(float z)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, z); glVertex3f(1, -1, z); glVertex3f(0, 1, z);
    glEnd();
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
    GLfloat fb[256];
    static const GLenum faces[4] = { 0, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK };
    for (int cull = 0; cull < 4; cull++)
        for (int cw = 0; cw < 2; cw++) {
            if (cull) {
                glEnable(GL_CULL_FACE);
                glCullFace(faces[cull]);
            } else {
                glDisable(GL_CULL_FACE);
            }
            glFrontFace(cw ? GL_CW : GL_CCW);
            glFeedbackBuffer(256, GL_2D, fb);
            glRenderMode(GL_FEEDBACK);
            glBegin(GL_TRIANGLES);   /* collinear: zero area */
            glVertex2f(0, 0); glVertex2f(0.5f, 0.5f); glVertex2f(-0.5f, -0.5f);
            glEnd();
            printf("cull face %x, front %s: zero-area triangle, %d feedback values\n", faces[cull],
                   cw ? "CW" : "CCW", glRenderMode(GL_RENDER));
        }
    glDisable(GL_CULL_FACE);
    GLuint sb[512];
    glSelectBuffer(512, sb);
    glRenderMode(GL_SELECT);
    tri(0.1f);
    glPopName();
    printf("glPopName on an empty stack: error %x\n", glGetError());
    tri(0.5f);
    printf("  hits %d\n", glRenderMode(GL_RENDER));
    glSelectBuffer(512, sb);
    glRenderMode(GL_SELECT);
    glInitNames();
    for (int i = 0; i < 64; i++)
        glPushName(i);
    tri(0.1f);
    glPushName(99);
    printf("glPushName on a full stack: error %x\n", glGetError());
    tri(0.5f);
    printf("  hits %d\n", glRenderMode(GL_RENDER));
    return 0;
}
