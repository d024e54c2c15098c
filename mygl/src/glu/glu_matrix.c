/*
 * glu_matrix.c — gluPerspective, gluLookAt and gluOrtho2D, bit-identical to Mesa's GLU 9.0.2
 * (llvmpipe-facts §1): gluPerspective works in double and hands the result to glMultMatrixd;
 * gluLookAt works mostly in float and ends with glMultMatrixf and glTranslated.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

#define GLU_PI 3.14159265358979323846

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar)
{
    const double radians = fovy / 2 * GLU_PI / 180;
    const double delta_z = zFar - zNear;
    const double sine = sin(radians);
    if (delta_z == 0 || sine == 0 || aspect == 0)
        return;
    const double cotangent = cos(radians) / sine;
    GLdouble m[16] = { 0 };
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(zFar + zNear) / delta_z;
    m[11] = -1;
    m[14] = -2 * zNear * zFar / delta_z;
    glMultMatrixd(m);
}

/* Float normalisation as GLU does it: the squared length summed in float, its root taken in double. */
static void normalize3(float v[3])
{
    const float r = (float)sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (r == 0.0f)
        return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

static void cross3(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eyex, GLdouble eyey, GLdouble eyez, GLdouble centerx,
                                GLdouble centery, GLdouble centerz, GLdouble upx, GLdouble upy, GLdouble upz)
{
    float forward[3] = { (float)(centerx - eyex), (float)(centery - eyey), (float)(centerz - eyez) };
    float up[3] = { (float)upx, (float)upy, (float)upz };
    float side[3];

    normalize3(forward);
    cross3(forward, up, side);       /* side = forward x up */
    normalize3(side);
    cross3(side, forward, up);       /* up = side x forward, not re-normalised */

    /* Rows side, up, -forward (column-major storage). */
    GLfloat m[16] = { 0 };
    for (int i = 0; i < 3; i++) {
        m[i * 4 + 0] = side[i];
        m[i * 4 + 1] = up[i];
        m[i * 4 + 2] = -forward[i];
    }
    m[15] = 1.0f;
    glMultMatrixf(m);
    glTranslated(-eyex, -eyey, -eyez);
}

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top)
{
    glOrtho(left, right, bottom, top, -1, 1);
}
