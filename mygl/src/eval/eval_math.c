/*
 * eval_math.c — Bezier evaluation with Mesa's float arithmetic (math/m_eval.c): curves and surfaces
 * by the Horner scheme with iteratively built binomial coefficients (bincoeff *= (order - i), then
 * *= 1/i from a table of 1.0f / i), surfaces with AUTO_NORMAL by de Casteljau steps that give the
 * point and both (unscaled) partial derivatives.  Evaluation order of every sum and product follows
 * Mesa's expressions, since the results are compared bit for bit.
 */
#include "eval/eval.h"

#include <string.h>

static GLfloat inv_tab(int i)
{
    return 1.0f / (GLfloat)i;   /* m_eval.c's inv_tab[i], computed once there; same value */
}

/* One Bezier curve of `order` points `stride` floats apart, dim components each:
 *   out = s*b0 + (n-1)*t*b1, then out = s*out + C(n-1,i)*t^i*b_i for i >= 2, with s = 1 - t. */
void eval_horner_curve(const GLfloat *cp, int stride, GLfloat *out, GLfloat t, int dim, int order)
{
    if (order < 2) {
        for (int k = 0; k < dim; k++)
            out[k] = cp[k];
        return;
    }
    GLfloat bincoeff = (GLfloat)(order - 1);
    const GLfloat s = 1.0f - t;
    for (int k = 0; k < dim; k++)
        out[k] = s * cp[k] + bincoeff * t * cp[stride + k];
    GLfloat powert = t * t;
    for (int i = 2; i < order; i++, powert *= t) {
        const GLfloat *b = cp + i * stride;
        bincoeff *= (GLfloat)(order - i);
        bincoeff *= inv_tab(i);
        for (int k = 0; k < dim; k++)
            out[k] = s * out[k] + bincoeff * powert * b[k];
    }
}

/* Tensor-product surface: the direction with the larger order is reduced last (Mesa: when
 * vorder > uorder the u curves are evaluated first, else the v curves).  An order-1 direction is a
 * plain copy, so Mesa's shortcuts for it give the same bits as this general form. */
void eval_horner_surface(const GLfloat *cn, GLfloat *out, GLfloat u, GLfloat v, int dim, int uorder, int vorder)
{
    GLfloat tmp[EVAL_MAX_ORDER * 4];
    const int uinc = vorder * dim;
    if (vorder > uorder) {
        for (int j = 0; j < vorder; j++)
            eval_horner_curve(cn + j * dim, uinc, tmp + j * dim, u, dim, uorder);
        eval_horner_curve(tmp, dim, out, v, dim, vorder);
    } else {
        for (int i = 0; i < uorder; i++)
            eval_horner_curve(cn + i * uinc, dim, tmp + i * dim, v, dim, vorder);
        eval_horner_curve(tmp, dim, out, u, dim, uorder);
    }
}

/* de Casteljau on the control net, one component at a time, with a scratch net D(i, j) of
 * uorder x vorder floats (row length vorder), in Mesa's case split and step order:
 * min(uorder, vorder) < 3 (bilinear start, then linear steps in the longer direction) or >= 3
 * (bilinear steps down to 2 x 2, or down to 2 x m / m x 2 and then linear steps).  Orders of 1 read
 * outside the net in Mesa (undefined results there); here the scratch is zeroed instead. */
void eval_de_casteljau_surface(const GLfloat *cn, GLfloat *out, GLfloat *du, GLfloat *dv, GLfloat u, GLfloat v,
                               int dim, int uorder, int vorder)
{
    GLfloat d[EVAL_MAX_ORDER * EVAL_MAX_ORDER + 3 * EVAL_MAX_ORDER];
    memset(d, 0, sizeof(d));
    const GLfloat us = 1.0f - u, vs = 1.0f - v;
    const int minorder = uorder < vorder ? uorder : vorder;
    const int uinc = vorder * dim;
    /* Control points beyond the net (orders of 1) read as zero. */
    const int net = uorder * vorder * dim;
#define C(I, J, K) (((I) * uinc + (J) * dim + (K)) < net ? cn[(I) * uinc + (J) * dim + (K)] : 0.0f)
#define D(I, J) d[(I) * vorder + (J)]
    for (int k = 0; k < dim; k++) {
        if (minorder < 3 && uorder == vorder) {
            du[k] = vs * (C(1, 0, k) - C(0, 0, k)) + v * (C(1, 1, k) - C(0, 1, k));
            dv[k] = us * (C(0, 1, k) - C(0, 0, k)) + u * (C(1, 1, k) - C(1, 0, k));
            out[k] = us * (vs * C(0, 0, k) + v * C(0, 1, k)) + u * (vs * C(1, 0, k) + v * C(1, 1, k));
        } else if (minorder < 3 && minorder == uorder) {
            /* u is the short direction: row 0 carries the point, row 1 the u difference. */
            D(1, 0) = C(1, 0, k) - C(0, 0, k);
            D(0, 0) = us * C(0, 0, k) + u * C(1, 0, k);
            for (int j = 0; j < vorder - 1; j++) {
                D(1, j + 1) = C(1, j + 1, k) - C(0, j + 1, k);
                D(1, j) = vs * D(1, j) + v * D(1, j + 1);
                D(0, j + 1) = us * C(0, j + 1, k) + u * C(1, j + 1, k);
                D(0, j) = vs * D(0, j) + v * D(0, j + 1);
            }
            for (int h = minorder; h < vorder - 1; h++)
                for (int j = 0; j < vorder - h; j++) {
                    D(1, j) = vs * D(1, j) + v * D(1, j + 1);
                    D(0, j) = vs * D(0, j) + v * D(0, j + 1);
                }
            dv[k] = D(0, 1) - D(0, 0);
            du[k] = vs * D(1, 0) + v * D(1, 1);
            out[k] = vs * D(0, 0) + v * D(0, 1);
        } else if (minorder < 3) {
            /* v is the short direction: column 0 the point, column 1 the v difference. */
            D(0, 1) = C(0, 1, k) - C(0, 0, k);
            D(0, 0) = vs * C(0, 0, k) + v * C(0, 1, k);
            for (int i = 0; i < uorder - 1; i++) {
                D(i + 1, 1) = C(i + 1, 1, k) - C(i + 1, 0, k);
                D(i, 1) = us * D(i, 1) + u * D(i + 1, 1);
                D(i + 1, 0) = vs * C(i + 1, 0, k) + v * C(i + 1, 1, k);
                D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
            }
            for (int h = minorder; h < uorder - 1; h++)
                for (int i = 0; i < uorder - h; i++) {
                    D(i, 1) = us * D(i, 1) + u * D(i + 1, 1);
                    D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
                }
            du[k] = D(1, 0) - D(0, 0);
            dv[k] = us * D(0, 1) + u * D(1, 1);
            out[k] = us * D(0, 0) + u * D(1, 0);
        } else {
            /* Both orders >= 3: bilinear steps first. */
            for (int i = 0; i < uorder - 1; i++) {
                D(i, 0) = us * C(i, 0, k) + u * C(i + 1, 0, k);
                for (int j = 0; j < vorder - 1; j++) {
                    D(i, j + 1) = us * C(i, j + 1, k) + u * C(i + 1, j + 1, k);
                    D(i, j) = vs * D(i, j) + v * D(i, j + 1);
                }
            }
            for (int h = 2; h < minorder - 1; h++)
                for (int i = 0; i < uorder - h; i++) {
                    D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
                    for (int j = 0; j < vorder - h; j++) {
                        D(i, j + 1) = us * D(i, j + 1) + u * D(i + 1, j + 1);
                        D(i, j) = vs * D(i, j) + v * D(i, j + 1);
                    }
                }
            if (uorder == vorder) {
                du[k] = vs * (D(1, 0) - D(0, 0)) + v * (D(1, 1) - D(0, 1));
                dv[k] = us * (D(0, 1) - D(0, 0)) + u * (D(1, 1) - D(1, 0));
                out[k] = us * (vs * D(0, 0) + v * D(0, 1)) + u * (vs * D(1, 0) + v * D(1, 1));
            } else if (minorder == uorder) {
                /* last bilinear step: row 2 takes the u difference, row 0 the point */
                D(2, 0) = D(1, 0) - D(0, 0);
                D(0, 0) = us * D(0, 0) + u * D(1, 0);
                for (int j = 0; j < vorder - 1; j++) {
                    D(2, j + 1) = D(1, j + 1) - D(0, j + 1);
                    D(2, j) = vs * D(2, j) + v * D(2, j + 1);
                    D(0, j + 1) = us * D(0, j + 1) + u * D(1, j + 1);
                    D(0, j) = vs * D(0, j) + v * D(0, j + 1);
                }
                for (int h = minorder; h < vorder - 1; h++)
                    for (int j = 0; j < vorder - h; j++) {
                        D(2, j) = vs * D(2, j) + v * D(2, j + 1);
                        D(0, j) = vs * D(0, j) + v * D(0, j + 1);
                    }
                dv[k] = D(0, 1) - D(0, 0);
                du[k] = vs * D(2, 0) + v * D(2, 1);
                out[k] = vs * D(0, 0) + v * D(0, 1);
            } else {
                /* last bilinear step: column 2 takes the v difference, column 0 the point */
                D(0, 2) = D(0, 1) - D(0, 0);
                D(0, 0) = vs * D(0, 0) + v * D(0, 1);
                for (int i = 0; i < uorder - 1; i++) {
                    D(i + 1, 2) = D(i + 1, 1) - D(i + 1, 0);
                    D(i, 2) = us * D(i, 2) + u * D(i + 1, 2);
                    D(i + 1, 0) = vs * D(i + 1, 0) + v * D(i + 1, 1);
                    D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
                }
                for (int h = minorder; h < uorder - 1; h++)
                    for (int i = 0; i < uorder - h; i++) {
                        D(i, 2) = us * D(i, 2) + u * D(i + 1, 2);
                        D(i, 0) = us * D(i, 0) + u * D(i + 1, 0);
                    }
                du[k] = D(1, 0) - D(0, 0);
                dv[k] = us * D(0, 2) + u * D(1, 2);
                out[k] = us * D(0, 0) + u * D(1, 0);
            }
        }
    }
#undef C
#undef D
}
