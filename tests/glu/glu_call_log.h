/*
 * glu_call_log.h — GL entry points that record instead of draw.  A test program that includes this
 * (once) defines glBegin, glEnd, glVertex*, glNormal3f, glTexCoord2f... itself; GLU libraries
 * (Mesa's libGLU and libmygl, whose gl* symbols are default-visibility) resolve their GL calls to these
 * definitions by ELF interposition.  Each call prints one line with its float arguments in hex.
 */
#ifndef GLU_CALL_LOG_H
#define GLU_CALL_LOG_H
#include <GL/gl.h>
#include <stdio.h>

static long glu_log_calls;
#define LOGF(...) (glu_log_calls++, printf(__VA_ARGS__))

void glBegin(GLenum mode) { LOGF("Begin %#x\n", mode); }
void glEnd(void) { LOGF("End\n"); }
void glVertex2f(GLfloat x, GLfloat y) { LOGF("V2f %a %a\n", x, y); }
void glVertex2d(GLdouble x, GLdouble y) { LOGF("V2d %a %a\n", x, y); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { LOGF("V3f %a %a %a\n", x, y, z); }
void glVertex3fv(const GLfloat *v) { LOGF("V3fv %a %a %a\n", v[0], v[1], v[2]); }
void glVertex3d(GLdouble x, GLdouble y, GLdouble z) { LOGF("V3d %a %a %a\n", x, y, z); }
void glVertex3dv(const GLdouble *v) { LOGF("V3dv %a %a %a\n", v[0], v[1], v[2]); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { LOGF("N3f %a %a %a\n", x, y, z); }
void glNormal3fv(const GLfloat *v) { LOGF("N3fv %a %a %a\n", v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { LOGF("T2f %a %a\n", s, t); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { LOGF("Translatef %a %a %a\n", x, y, z); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { LOGF("Scalef %a %a %a\n", x, y, z); }
void glMultMatrixd(const GLdouble *m)
{
    LOGF("MultMatrixd");
    for (int i = 0; i < 16; i++)
        printf(" %a", m[i]);
    printf("\n");
}
void glMultMatrixf(const GLfloat *m)
{
    LOGF("MultMatrixf");
    for (int i = 0; i < 16; i++)
        printf(" %a", m[i]);
    printf("\n");
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { LOGF("Translated %a %a %a\n", x, y, z); }
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    LOGF("Ortho %a %a %a %a %a %a\n", l, r, b, t, n, f);
}
#endif
