/*
 * dlist_sizes.h — how many values a vector parameter holds, for recording commands into display lists
 * (used by the generated wrappers).  A pname the command does not know records no values; the command
 * then raises its error when the list is executed, as Mesa's does.
 */
#ifndef MYGL_DLIST_SIZES_H
#define MYGL_DLIST_SIZES_H

#include <GL/gl.h>
#include <stddef.h>

static inline size_t dl_align(size_t n) { return (n + 7u) & ~(size_t)7u; }
static inline int dl_nonneg(int n) { return n > 0 ? n : 0; }

static inline int dl_light_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
    }
}

static inline int dl_light_model_count(GLenum pname)
{
    return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1;
}

static inline int dl_material_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SHININESS: return 1;
    case GL_COLOR_INDEXES: return 3;
    default: return 0;
    }
}

static inline int dl_fog_count(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }
static inline int dl_texenv_count(GLenum pname) { return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1; }
static inline int dl_texparam_count(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }
static inline int dl_texgen_count(GLenum pname)
{
    return (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) ? 4 : 1;
}
static inline int dl_point_param_count(GLenum pname)
{
    return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
}
static inline int dl_convolution_count(GLenum pname)
{
    return (pname == GL_CONVOLUTION_BORDER_COLOR || pname == GL_CONVOLUTION_FILTER_SCALE ||
            pname == GL_CONVOLUTION_FILTER_BIAS) ? 4 : 1;
}

/* Bytes of the name array of glCallLists(n, type, lists); 0 for an invalid type (the call errors). */
static inline int dl_call_lists_bytes(GLsizei n, GLenum type)
{
    if (n <= 0)
        return 0;
    int size;
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: size = 1; break;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: size = 2; break;
    case GL_3_BYTES: size = 3; break;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: size = 4; break;
    default: return 0;
    }
    return n * size;
}

#endif
