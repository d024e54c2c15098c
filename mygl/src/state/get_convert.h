/*
 * get_convert.h — float-to-integer conversions of Mesa's glGet*iv paths as they behave on x86-64:
 * a C cast truncates, and a value outside the int range (or NaN) gives INT_MIN (cvttss2si/cvttsd2si).
 */
#ifndef MYGL_GET_CONVERT_H
#define MYGL_GET_CONVERT_H

#include <GL/gl.h>

static inline GLint mesa_trunc_to_int_d(double v)
{
    if (!(v > -2147483649.0 && v < 2147483648.0))
        return (GLint)0x80000000u;
    return (GLint)v;
}

/* (GLint) f */
static inline GLint mesa_trunc_to_int(GLfloat f) { return mesa_trunc_to_int_d((double)f); }

/* FLOAT_TO_INT(x) = (GLint)(2147483647.0 * x), no clamp. */
static inline GLint mesa_float_to_int(GLfloat f) { return mesa_trunc_to_int_d(2147483647.0 * (double)f); }

/* IROUND(x) = (GLint)lroundf-like: Mesa's _mesa_lroundevenf? (used for shininess): round half away. */
static inline GLint mesa_iround(GLfloat f)
{
    return mesa_trunc_to_int_d(f >= 0.0f ? (double)f + 0.5 : (double)f - 0.5);
}

#endif
