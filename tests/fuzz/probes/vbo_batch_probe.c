/* vbo_batch_probe.c — how Mesa 22.3's vbo batches immediate-mode blocks and what llvmpipe draws of them
 * (docs/llvmpipe-measured.md, "Immediate-mode batches"; not built by CMake):
 *   cc vbo_batch_probe.c $(pkg-config --cflags --libs osmesa) -o ref
 *   cc vbo_batch_probe.c -I<tree>/mygl/include -L<build>/mygl -lmygl -Wl,-rpath,<build>/mygl -o my
 *   GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 ./ref > a; ./my > b; diff a b
 * Each line: a call sequence on a cleared 16x16 buffer and how many pixels have green (or the centre
 * pixel and GL_CURRENT_COLOR for the colour cases). */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>

static unsigned char buf[16 * 16 * 4];

static int green(void)
{
    glFinish();
    int n = 0;
    for (int i = 0; i < 16 * 16; i++)
        n += buf[i * 4 + 1] != 0;
    return n;
}

static void centre(const char *name)
{
    glFinish();
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    const unsigned char *p = &buf[(8 * 16 + 8) * 4];
    printf("%-58s pixel %02x%02x%02x current %.0f%.0f%.0f error %x\n", name, p[0], p[1], p[2], c[0], c[1], c[2],
           glGetError());
}

static void prim(GLenum m, int n)
{
    static const float P[6][2] = { { -0.9f, -0.9f }, { 0.9f, -0.9f }, { 0.9f, 0.9f }, { -0.9f, 0.9f },
                                   { -0.5f, 0.95f }, { -0.95f, 0.0f } };
    glBegin(m);
    for (int i = 0; i < n; i++)
        glVertex2f(P[i][0], P[i][1]);
    glEnd();
}
static void empty(GLenum m) { glBegin(m); glEnd(); }
/* a small triangle of glVertex4f in a corner: the batch's position format has 4 components */
static void tri4(void)
{
    glBegin(GL_TRIANGLES);
    glVertex4f(0.9f, 0.9f, 0, 1); glVertex4f(0.95f, 0.9f, 0, 1); glVertex4f(0.9f, 0.95f, 0, 1);
    glEnd();
}
static void stray(void) { glVertex4f(0.1f, 0.2f, 0.3f, 1.0f); }

static GLfloat pos[] = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0 };
static GLfloat col[] = { 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 1, 1 };
static void arrays(GLenum mode, int n, int with_colour)
{
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    if (with_colour) {
        glColorPointer(4, GL_FLOAT, 0, col);
        glEnableClientState(GL_COLOR_ARRAY);
    }
    glDrawArrays(mode, 0, n);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}
static void quad_imm(void) { prim(GL_POLYGON, 4); }

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
#define T(name, body) do { glColor4f(0, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT); body; printf("%-58s %d\n", name, green()); } while (0)
    /* empty blocks */
    T("fan4", prim(GL_TRIANGLE_FAN, 4));
    T("tri4f e-fan fan4", (tri4(), empty(GL_TRIANGLE_FAN), prim(GL_TRIANGLE_FAN, 4)));
    T("tri4f e-fan fan3", (tri4(), empty(GL_TRIANGLE_FAN), prim(GL_TRIANGLE_FAN, 3)));
    T("tri4f e-strip strip4", (tri4(), empty(GL_TRIANGLE_STRIP), prim(GL_TRIANGLE_STRIP, 4)));
    T("tri4f e-strip strip3", (tri4(), empty(GL_TRIANGLE_STRIP), prim(GL_TRIANGLE_STRIP, 3)));
    T("tri4f e-poly poly4", (tri4(), empty(GL_POLYGON), prim(GL_POLYGON, 4)));
    T("tri4f e-poly poly3", (tri4(), empty(GL_POLYGON), prim(GL_POLYGON, 3)));
    T("tri4f e-qs qs4", (tri4(), empty(GL_QUAD_STRIP), prim(GL_QUAD_STRIP, 4)));
    T("tri4f e-quads quads4", (tri4(), empty(GL_QUADS), prim(GL_QUADS, 4)));
    T("tri4f e-tri tri3", (tri4(), empty(GL_TRIANGLES), prim(GL_TRIANGLES, 3)));
    T("tri4f e-lstrip lstrip2", (tri4(), empty(GL_LINE_STRIP), prim(GL_LINE_STRIP, 2)));
    T("tri4f e-lstrip lstrip3", (tri4(), empty(GL_LINE_STRIP), prim(GL_LINE_STRIP, 3)));
    T("tri4f e-lloop lloop2", (tri4(), empty(GL_LINE_LOOP), prim(GL_LINE_LOOP, 2)));
    T("tri4f e-lines lines2", (tri4(), empty(GL_LINES), prim(GL_LINES, 2)));
    T("tri4f e-points points4", (tri4(), empty(GL_POINTS), prim(GL_POINTS, 4)));
    T("tri4f e-poly poly4 poly3", (tri4(), empty(GL_POLYGON), prim(GL_POLYGON, 4), prim(GL_POLYGON, 3)));
    T("tri4f e-poly poly4 fan4", (tri4(), empty(GL_POLYGON), prim(GL_POLYGON, 4), prim(GL_TRIANGLE_FAN, 4)));
    T("poly4 e-poly poly4", (prim(GL_POLYGON, 4), empty(GL_POLYGON), prim(GL_POLYGON, 4)));
    T("tri4f e-poly e-fan fan4", (tri4(), empty(GL_POLYGON), empty(GL_TRIANGLE_FAN), prim(GL_TRIANGLE_FAN, 4)));
    T("e-poly (first in batch) poly of glVertex4f", (empty(GL_POLYGON), glBegin(GL_POLYGON), glVertex4f(-1, -1, 0, 1),
                                                    glVertex4f(1, -1, 0, 1), glVertex4f(1, 1, 0, 1), glEnd()));
    T("stray-vertex4f e-poly poly4", (stray(), empty(GL_POLYGON), prim(GL_POLYGON, 4)));
    T("stray-vertex4f poly4", (stray(), prim(GL_POLYGON, 4)));
    T("stray-vertex4f e-poly glFlush poly4 (not modelled)", (stray(), empty(GL_POLYGON), glFlush(), prim(GL_POLYGON, 4)));
    {
        GLfloat v[] = { -1, -1, 1, -1, 1, 1, -1, 1 };
        GLint first[2] = { 0, 0 };
        GLsizei cnt[2] = { 0, 4 };
        glVertexPointer(2, GL_FLOAT, 0, v);
        glEnableClientState(GL_VERTEX_ARRAY);
        T("glMultiDrawArrays fan counts {0,4}", glMultiDrawArrays(GL_TRIANGLE_FAN, first, cnt, 2));
        cnt[0] = 4;
        cnt[1] = 0;
        T("glMultiDrawArrays fan counts {4,0}", glMultiDrawArrays(GL_TRIANGLE_FAN, first, cnt, 2));
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    /* the current colour after an array draw call that draws nothing */
#define C(name, body) do { glClear(GL_COLOR_BUFFER_BIT); glColor3f(0, 0, 1); quad_imm(); glColor3f(1, 0, 0); body; quad_imm(); centre(name); } while (0)
    C("blue; red; nothing", (void)0);
    C("blue; red; bad-mode glDrawArrays with colour array", arrays(32, 3, 1));
    C("blue; red; bad-mode glDrawArrays without colour array", arrays(32, 3, 0));
    C("blue; red; count -1 glDrawArrays with colour array", arrays(GL_TRIANGLES, -1, 1));
    C("blue; red; count 0 glDrawArrays with colour array", arrays(GL_TRIANGLES, 0, 1));
    C("blue; red; count 1 glDrawArrays with colour array", arrays(GL_TRIANGLES, 1, 1));
    C("blue; red; bad-mode draw with colour array; green", (arrays(32, 3, 1), glColor3f(0, 1, 0)));
    return 0;
}
