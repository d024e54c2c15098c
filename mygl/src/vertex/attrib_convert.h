/*
 * attrib_convert.h — integer vertex attributes to float with Mesa's exact expressions (main/macros.h),
 * confirmed against OSMesa for every ubyte/byte value and samples of the others: unsigned byte
 * divides by 255 (Mesa's table), signed types use (2c + 1) / (2^b - 1), the 32-bit ones go through a
 * double constant.  Used by glColor*, glNormal*, and the vertex arrays.
 */
#ifndef MYGL_ATTRIB_CONVERT_H
#define MYGL_ATTRIB_CONVERT_H

#include <GL/gl.h>

static inline GLfloat ub_to_float(GLubyte c) { return (GLfloat)c / 255.0f; }
static inline GLfloat us_to_float(GLushort c) { return (GLfloat)c * (1.0f / 65535.0f); }
static inline GLfloat ui_to_float(GLuint c) { return (GLfloat)(c * (1.0f / 4294967295.0)); }
static inline GLfloat b_to_float(GLbyte c) { return (2.0f * c + 1.0f) * (1.0f / 255.0f); }
static inline GLfloat s_to_float(GLshort c) { return (2.0f * c + 1.0f) * (1.0f / 65535.0f); }
static inline GLfloat i_to_float(GLint c) { return (GLfloat)((2.0f * c + 1.0f) * (1.0f / 4294967294.0)); }
static inline GLfloat f_to_float(GLfloat c) { return c; }
static inline GLfloat d_to_float(GLdouble c) { return (GLfloat)c; }

#endif
