/*
 * glu_quadrics_log.c — logs the GL calls of the quadric functions over many parameter combinations.
 * Built twice (against Mesa's libGLU and against libmygl); compare_logs checks the logs are identical.
 * Combinations where GLU 9.0.2 reads uninitialised tables are left out (docs/glu.md).
 */
#include "glu_call_log.h"
#include <GL/glu.h>

static void GLAPIENTRY on_error(GLenum e) { LOGF("QuadricError %u\n", e); }

static const GLenum styles[] = { GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT };
static const GLenum normals[] = { GLU_SMOOTH, GLU_FLAT, GLU_NONE };
static const GLenum orients[] = { GLU_OUTSIDE, GLU_INSIDE };

static int undefined_in_mesa(GLenum style, GLenum normal)
{
    return normal == GLU_FLAT && (style == GLU_POINT || style == GLU_SILHOUETTE);
}

int main(void)
{
    GLUquadric *q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    /* invalid enums reach the error callback */
    gluQuadricDrawStyle(q, GL_TRIANGLES);
    gluQuadricNormals(q, GLU_LINE);
    gluQuadricOrientation(q, GLU_FILL);
    gluQuadricCallback(q, GLU_TESS_BEGIN, (_GLUfuncptr)on_error);

    for (int s = 0; s < 4; s++)
        for (int n = 0; n < 3; n++)
            for (int o = 0; o < 2; o++)
                for (int t = 0; t < 2; t++) {
                    gluQuadricDrawStyle(q, styles[s]);
                    gluQuadricNormals(q, normals[n]);
                    gluQuadricOrientation(q, orients[o]);
                    gluQuadricTexture(q, (GLboolean)t);
                    printf("# style %u normals %u orient %u tex %d\n", styles[s], normals[n], orients[o], t);
                    const int ud = undefined_in_mesa(styles[s], normals[n]);
                    static const struct { double r; int sl, st; } sp[] = {
                        { 1.0, 8, 6 }, { 0.37, 3, 1 }, { 2.5, 2, 2 }, { 1.7, 17, 9 }, { 3.1, 250, 5 },
                        { 0.9, 12, 12 }, { 0.0, 4, 3 }, { 1.0, 1, 4 }, { -1.0, 5, 5 }, { 1.0, 5, 0 },
                    };
                    for (unsigned k = 0; k < sizeof sp / sizeof sp[0]; k++) {
                        if (ud)
                            break;
                        printf("# sphere %g %d %d\n", sp[k].r, sp[k].sl, sp[k].st);
                        gluSphere(q, sp[k].r, sp[k].sl, sp[k].st);
                    }
                    /* stacks > slices only where the apex normal is not read from beyond the table */
                    if (!ud && !(styles[s] == GLU_FILL && normals[n] == GLU_SMOOTH && !t)) {
                        printf("# sphere stacks > slices\n");
                        gluSphere(q, 1.25, 4, 11);
                    }
                    static const struct { double b, t, h; int sl, st; } cy[] = {
                        { 1.0, 1.0, 2.0, 8, 3 }, { 1.0, 0.0, 1.5, 7, 1 }, { 0.3, 0.9, 0.7, 13, 4 },
                        { 0.0, 0.0, 1.0, 4, 2 }, { 2.0, 1.0, 0.0, 5, 2 }, { 1.0, 1.0, 0.0, 5, 2 },
                        { 1.0, 0.5, 1.0, 300, 2 }, { -1.0, 1.0, 1.0, 4, 4 }, { 1.0, 1.0, 1.0, 1, 4 },
                        { 1.0, 1.0, 1.0, 4, 0 }, { 0.77, 0.11, 3.3, 9, 7 },
                    };
                    for (unsigned k = 0; k < sizeof cy / sizeof cy[0]; k++) {
                        if (ud)
                            break;
                        printf("# cylinder %g %g %g %d %d\n", cy[k].b, cy[k].t, cy[k].h, cy[k].sl, cy[k].st);
                        gluCylinder(q, cy[k].b, cy[k].t, cy[k].h, cy[k].sl, cy[k].st);
                    }
                    static const struct { double in, out; int sl, lo; double start, sweep; } dk[] = {
                        { 0.0, 1.0, 8, 3, 0, 360 }, { 0.5, 1.0, 7, 2, 0, 360 }, { 1.0, 1.0, 6, 2, 0, 360 },
                        { 0.0, 2.0, 9, 1, 30, 90 }, { 0.25, 1.5, 5, 4, 45, -120 }, { 0.2, 0.7, 11, 3, 10, 400 },
                        { 0.2, 0.7, 11, 3, 10, -400 }, { 0.3, 0.3, 6, 3, 15, 200 }, { 0.1, 1.0, 6, 2, 0, 0 },
                        { 0.3, 2.2, 241, 2, -33.3, 271.7 }, { 0.0, 0.0, 6, 2, 0, 360 }, { 1.0, 0.5, 6, 2, 0, 360 },
                        { 0.0, 1.0, 6, 0, 0, 360 }, { 0.0, 1.0, 1, 2, 0, 360 }, { 0.13, 3.7, 23, 5, 123.4, 56.7 },
                    };
                    for (unsigned k = 0; k < sizeof dk / sizeof dk[0]; k++) {
                        printf("# partial disk %g %g %d %d %g %g\n", dk[k].in, dk[k].out, dk[k].sl, dk[k].lo,
                               dk[k].start, dk[k].sweep);
                        gluPartialDisk(q, dk[k].in, dk[k].out, dk[k].sl, dk[k].lo, dk[k].start, dk[k].sweep);
                    }
                    printf("# disk\n");
                    gluDisk(q, 0.4, 1.9, 10, 3);
                    gluDisk(q, 0.0, 1.1, 3, 1);
                }
    gluDeleteQuadric(q);
    fflush(stdout);
    fprintf(stderr, "%ld GL calls recorded\n", glu_log_calls);
    return glu_log_calls > 0 ? 0 : 1;
}
