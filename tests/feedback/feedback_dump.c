/* feedback_dump.c — GL_FEEDBACK of every triangle primitive (all five feedback types, culling on and off,
 * clipped geometry, glPassThrough) and GL_SELECT hit records with a name stack, printed as float bits for the
 * mygl and OSMesa builds to be compared line by line. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
static uint32_t st = 4242;
static float rnd(float lo, float hi) { st ^= st << 13; st ^= st >> 17; st ^= st << 5; return lo + (hi - lo) * (st >> 8) / 16777216.0f; }
static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }
int main(void)
{
    int W = 64, H = 48;
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc(W * H, 4);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
    static GLfloat fbuf[200000];
    GLenum types[] = { GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE };
    GLenum modes[] = { GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_TRIANGLE_FAN };
    glMatrixMode(GL_PROJECTION); gluPerspective(60, 1.3, 0.5, 10);
    glMatrixMode(GL_MODELVIEW); glTranslatef(0, 0, -3); glRotatef(20, 1, 1, 0);
    int cases = 0;
    for (int t = 0; t < 5; t++)
        for (int m = 0; m < 6; m++)
            for (int cull = 0; cull < 2; cull++) {
                glFeedbackBuffer(200000, types[t], fbuf);
                glRenderMode(GL_FEEDBACK);
                if (cull) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
                glBegin(modes[m]);
                for (int i = 0; i < 24; i++) {
                    glColor4f(rnd(0, 1), rnd(0, 1), rnd(0, 1), rnd(0, 1));
                    glVertex3f(rnd(-2, 2), rnd(-2, 2), rnd(-2, 2));
                }
                glEnd();
                glPassThrough(7);
                int n = glRenderMode(GL_RENDER);
                printf("t%d m%d c%d n=%d:", t, m, cull, n);
                for (int i = 0; i < n; i++) printf(" %08x", fbits(fbuf[i]));
                printf("\n");
                cases++;
            }
    static GLuint sel[1000];
    glSelectBuffer(1000, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    for (int k = 0; k < 10; k++) {
        glLoadName(k);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 6; i++) glVertex3f(rnd(-2, 2), rnd(-2, 2), rnd(-2, 2));
        glEnd();
        if (k == 5) glPushName(99);
    }
    int hits = glRenderMode(GL_RENDER);
    printf("hits %d:", hits);
    for (int i = 0; i < 60; i++) printf(" %u", sel[i]);
    printf("\nerr %x\n", glGetError());
    printf("cases %d\n", cases + 1);
    return 0;
}
