/*
 * glu_project.c — gluProject, gluUnProject, gluUnProject4 and gluPickMatrix with the double
 * arithmetic of Mesa's GLU 9.0.2 (docs/glu.md):
 *   - matrix times vector: out[i] = in0*m[i] + in1*m[4+i] + in2*m[8+i] + in3*m[12+i], left to right;
 *   - the unprojection matrix is model x proj in GLU's row-major reading (i.e. proj * model), each
 *     entry a[i*4+0]*b[j] + a[i*4+1]*b[4+j] + ... left to right;
 *   - the inverse is the cofactor expansion below: each cofactor a fixed sum of six triple products
 *     ((m[a]*m[b])*m[c], summed left to right with the signs given), det = m0*c0 + m1*c4 + m2*c8 +
 *     m3*c12, then every cofactor is multiplied by 1/det (not divided by det);
 *   - window mapping: x = (x' * 0.5 + 0.5) * width + x0, and the reverse (x - x0) / width * 2 - 1.
 */
#include <GL/gl.h>
#include <GL/glu.h>

static void mat_vec(const GLdouble m[16], const double in[4], double out[4])
{
    for (int i = 0; i < 4; i++)
        out[i] = in[0] * m[i] + in[1] * m[4 + i] + in[2] * m[8 + i] + in[3] * m[12 + i];
}

static void mat_mul(const GLdouble a[16], const GLdouble b[16], double r[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i * 4 + j] = a[i * 4 + 0] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j] +
                           a[i * 4 + 3] * b[12 + j];
}

/* Cofactor k of the inverse: six signed triple products {sign, a, b, c}, in GLU's summation order. */
static const signed char cofactor_terms[16][6][4] = {
    {{+1, 5, 10, 15}, {-1, 5, 11, 14}, {-1, 9, 6, 15}, {+1, 9, 7, 14}, {+1, 13, 6, 11}, {-1, 13, 7, 10}}, /* 0 */
    {{-1, 1, 10, 15}, {+1, 1, 11, 14}, {+1, 9, 2, 15}, {-1, 9, 3, 14}, {-1, 13, 2, 11}, {+1, 13, 3, 10}}, /* 1 */
    {{+1, 1, 6, 15}, {-1, 1, 7, 14}, {-1, 5, 2, 15}, {+1, 5, 3, 14}, {+1, 13, 2, 7}, {-1, 13, 3, 6}}, /* 2 */
    {{-1, 1, 6, 11}, {+1, 1, 7, 10}, {+1, 5, 2, 11}, {-1, 5, 3, 10}, {-1, 9, 2, 7}, {+1, 9, 3, 6}}, /* 3 */
    {{-1, 4, 10, 15}, {+1, 4, 11, 14}, {+1, 8, 6, 15}, {-1, 8, 7, 14}, {-1, 12, 6, 11}, {+1, 12, 7, 10}}, /* 4 */
    {{+1, 0, 10, 15}, {-1, 0, 11, 14}, {-1, 8, 2, 15}, {+1, 8, 3, 14}, {+1, 12, 2, 11}, {-1, 12, 3, 10}}, /* 5 */
    {{-1, 0, 6, 15}, {+1, 0, 7, 14}, {+1, 4, 2, 15}, {-1, 4, 3, 14}, {-1, 12, 2, 7}, {+1, 12, 3, 6}}, /* 6 */
    {{+1, 0, 6, 11}, {-1, 0, 7, 10}, {-1, 4, 2, 11}, {+1, 4, 3, 10}, {+1, 8, 2, 7}, {-1, 8, 3, 6}}, /* 7 */
    {{+1, 4, 9, 15}, {-1, 4, 11, 13}, {-1, 8, 5, 15}, {+1, 8, 7, 13}, {+1, 12, 5, 11}, {-1, 12, 7, 9}}, /* 8 */
    {{-1, 0, 9, 15}, {+1, 0, 11, 13}, {+1, 8, 1, 15}, {-1, 8, 3, 13}, {-1, 12, 1, 11}, {+1, 12, 3, 9}}, /* 9 */
    {{+1, 0, 5, 15}, {-1, 0, 7, 13}, {-1, 4, 1, 15}, {+1, 4, 3, 13}, {+1, 12, 1, 7}, {-1, 12, 3, 5}}, /* 10 */
    {{-1, 0, 5, 11}, {+1, 0, 7, 9}, {+1, 4, 1, 11}, {-1, 4, 3, 9}, {-1, 8, 1, 7}, {+1, 8, 3, 5}}, /* 11 */
    {{-1, 4, 9, 14}, {+1, 4, 10, 13}, {+1, 8, 5, 14}, {-1, 8, 6, 13}, {-1, 12, 5, 10}, {+1, 12, 6, 9}}, /* 12 */
    {{+1, 0, 9, 14}, {-1, 0, 10, 13}, {-1, 8, 1, 14}, {+1, 8, 2, 13}, {+1, 12, 1, 10}, {-1, 12, 2, 9}}, /* 13 */
    {{-1, 0, 5, 14}, {+1, 0, 6, 13}, {+1, 4, 1, 14}, {-1, 4, 2, 13}, {-1, 12, 1, 6}, {+1, 12, 2, 5}}, /* 14 */
    {{+1, 0, 5, 10}, {-1, 0, 6, 9}, {-1, 4, 1, 10}, {+1, 4, 2, 9}, {+1, 8, 1, 6}, {-1, 8, 2, 5}}, /* 15 */
};

static int invert(const double m[16], double out[16])
{
    double inv[16];
    for (int k = 0; k < 16; k++) {
        const signed char (*t)[4] = cofactor_terms[k];
        double sum = t[0][0] * (m[t[0][1]] * m[t[0][2]] * m[t[0][3]]);
        for (int n = 1; n < 6; n++) {
            const double p = m[t[n][1]] * m[t[n][2]] * m[t[n][3]];
            sum = t[n][0] > 0 ? sum + p : sum - p;
        }
        inv[k] = sum;
    }
    double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (det == 0)
        return 0;
    det = 1.0 / det;
    for (int k = 0; k < 16; k++)
        out[k] = inv[k] * det;
    return 1;
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble objx, GLdouble objy, GLdouble objz, const GLdouble *model,
                                  const GLdouble *proj, const GLint *view, GLdouble *winx, GLdouble *winy,
                                  GLdouble *winz)
{
    if (!model || !proj || !view || !winx || !winy || !winz)
        return GL_FALSE;
    double obj[4] = { objx, objy, objz, 1.0 }, eye[4], clip[4];
    mat_vec(model, obj, eye);
    mat_vec(proj, eye, clip);
    if (clip[3] == 0.0)
        return GL_FALSE;
    for (int i = 0; i < 3; i++)
        clip[i] = (clip[i] / clip[3]) * 0.5 + 0.5;
    *winx = clip[0] * view[2] + view[0];
    *winy = clip[1] * view[3] + view[1];
    *winz = clip[2];
    return GL_TRUE;
}

/* Shared by gluUnProject and gluUnProject4: window (x, y, z already in [0,1], w) to object space. */
static int unproject(const GLdouble *model, const GLdouble *proj, const GLint *view, double x, double y,
                     double z01, double w, double out[4])
{
    double m[16];
    mat_mul(model, proj, m);
    if (!invert(m, m))
        return 0;
    double in[4];
    in[0] = (x - view[0]) / view[2] * 2 - 1;
    in[1] = (y - view[1]) / view[3] * 2 - 1;
    in[2] = z01 * 2 - 1;
    in[3] = w;
    mat_vec(m, in, out);
    return out[3] != 0.0;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winx, GLdouble winy, GLdouble winz, const GLdouble *model,
                                    const GLdouble *proj, const GLint *view, GLdouble *objx, GLdouble *objy,
                                    GLdouble *objz)
{
    if (!model || !proj || !view || !objx || !objy || !objz)
        return GL_FALSE;
    double out[4];
    if (!unproject(model, proj, view, winx, winy, winz, 1.0, out))
        return GL_FALSE;
    *objx = out[0] / out[3];
    *objy = out[1] / out[3];
    *objz = out[2] / out[3];
    return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winx, GLdouble winy, GLdouble winz, GLdouble clipw,
                                     const GLdouble *model, const GLdouble *proj, const GLint *view,
                                     GLdouble nearVal, GLdouble farVal, GLdouble *objx, GLdouble *objy,
                                     GLdouble *objz, GLdouble *objw)
{
    if (!model || !proj || !view || !objx || !objy || !objz || !objw)
        return GL_FALSE;
    double out[4];
    if (!unproject(model, proj, view, winx, winy, (winz - nearVal) / (farVal - nearVal), clipw, out))
        return GL_FALSE;
    *objx = out[0];
    *objy = out[1];
    *objz = out[2];
    *objw = out[3];
    return GL_TRUE;
}

/* GLU 9.0.2 computes the translation and scale in double and passes them to the float entry points. */
GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint *view)
{
    if (delX <= 0 || delY <= 0 || !view)
        return;
    glTranslatef((GLfloat)((view[2] - 2 * (x - view[0])) / delX), (GLfloat)((view[3] - 2 * (y - view[1])) / delY),
                 0.0f);
    glScalef((GLfloat)(view[2] / delX), (GLfloat)(view[3] / delY), 1.0f);
}
