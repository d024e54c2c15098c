/*
 * glu_misc_log.c — logs gluErrorString, gluGetString, gluCheckExtension, gluProject, gluUnProject,
 * gluUnProject4, gluPickMatrix, gluPerspective, gluLookAt and gluOrtho2D results (doubles in hex) for
 * hand-made and pseudo-random inputs.  Built against Mesa's libGLU and libmygl; the logs must match.
 */
#include "glu_call_log.h"
#include <GL/glu.h>
#include <stdint.h>

static uint32_t rng = 12345;
static double rnd(void) /* in [-4, 4) */
{
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / (1 << 24) * 8.0 - 4.0;
}

static void str(const char *what, const GLubyte *s) { printf("%s: %s\n", what, s ? (const char *)s : "(null)"); }

int main(void)
{
    for (GLenum e = 0; e < 0x510; e += (e == 0 ? 0x500 : 1)) str("err", gluErrorString(e));
    for (GLenum e = 0x8030; e < 0x8033; e++) str("err", gluErrorString(e));
    for (GLenum e = 100890; e < 100910; e++) str("err", gluErrorString(e));
    for (GLenum e = 100140; e < 100170; e++) str("err", gluErrorString(e));
    for (GLenum e = 100240; e < 100300; e++) str("err", gluErrorString(e));
    str("version", gluGetString(GLU_VERSION));
    str("extensions", gluGetString(GLU_EXTENSIONS));
    str("bad name", gluGetString(GL_VERSION));
    static const char *names[] = { "GLU_EXT_nurbs_tessellator", "GLU_EXT_object_space_tess", "GLU_EXT",
                                   "GL_A", "GL_B", "GL_AB", "", "GL_A GL_B" };
    static const char *lists[] = { "GL_A GL_B", "GL_AB", " GL_A  GL_B ", "", "GL_A", "GL_ABC GL_B" };
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
        printf("check %s in GLU: %d\n", names[i],
               gluCheckExtension((const GLubyte *)names[i], gluGetString(GLU_EXTENSIONS)));
        for (unsigned j = 0; j < sizeof lists / sizeof lists[0]; j++)
            printf("check [%s] in [%s]: %d\n", names[i], lists[j],
                   gluCheckExtension((const GLubyte *)names[i], (const GLubyte *)lists[j]));
    }
    printf("check in NULL: %d\n", gluCheckExtension((const GLubyte *)"GL_A", NULL));

    GLint view[4] = { 10, -20, 640, 480 };
    for (int n = 0; n < 2000; n++) {
        GLdouble model[16], proj[16];
        for (int i = 0; i < 16; i++) {
            model[i] = rnd();
            proj[i] = rnd();
        }
        if (n % 7 == 0) /* a singular matrix */
            for (int i = 0; i < 4; i++) model[i * 4 + 1] = model[i * 4] * 2;
        if (n % 5 == 0) { view[2] = 100 + n % 300; view[3] = 50 + n % 200; }
        const double x = rnd(), y = rnd(), z = rnd(), w = rnd();
        GLdouble a, b, c, d;
        GLint r = gluProject(x, y, z, model, proj, view, &a, &b, &c);
        printf("project %d %a %a %a\n", r, r ? a : 0, r ? b : 0, r ? c : 0);
        r = gluUnProject(x * 100, y * 100, z, model, proj, view, &a, &b, &c);
        printf("unproject %d %a %a %a\n", r, r ? a : 0, r ? b : 0, r ? c : 0);
        r = gluUnProject4(x * 100, y * 100, z, w, model, proj, view, 0.25, 0.75, &a, &b, &c, &d);
        printf("unproject4 %d %a %a %a %a\n", r, r ? a : 0, r ? b : 0, r ? c : 0, r ? d : 0);
        gluPickMatrix(x * 50, y * 50, (n % 11) - 1.5, (n % 13) - 0.5, view);
        gluPerspective(x * 40, y, z, w);
        gluLookAt(x, y, z, w, rnd(), rnd(), rnd(), rnd(), rnd());
        gluOrtho2D(x, y, z, w);
    }
    GLdouble zero[16] = { 0 };
    GLdouble id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLdouble a, b, c;
    printf("project w=0: %d\n", gluProject(1, 2, 3, id, zero, view, &a, &b, &c));
    printf("unproject singular: %d\n", gluUnProject(1, 2, 3, zero, id, view, &a, &b, &c));
    fflush(stdout);
    fprintf(stderr, "%ld GL calls recorded\n", glu_log_calls);
    return glu_log_calls > 0 ? 0 : 1;
}
