/*
 * logic_op.h — glLogicOp on integer channels of `max` = 2^n - 1 (255 for RGBA8, 65535 for 16 bits,
 * 31/63 for 565): llvmpipe applies it to the stored integers (llvmpipe-fragment-facts).
 */
#ifndef MYGL_LOGIC_OP_H
#define MYGL_LOGIC_OP_H

#include <GL/gl.h>
#include <stdint.h>

static inline uint32_t logic_op_bits(GLenum op, uint32_t s, uint32_t d, uint32_t max)
{
    uint32_t r;
    switch (op) {
    case GL_CLEAR:         r = 0; break;
    case GL_SET:           r = max; break;
    case GL_COPY:          r = s; break;
    case GL_COPY_INVERTED: r = ~s; break;
    case GL_NOOP:          r = d; break;
    case GL_INVERT:        r = ~d; break;
    case GL_AND:           r = s & d; break;
    case GL_NAND:          r = ~(s & d); break;
    case GL_OR:            r = s | d; break;
    case GL_NOR:           r = ~(s | d); break;
    case GL_XOR:           r = s ^ d; break;
    case GL_EQUIV:         r = ~(s ^ d); break;
    case GL_AND_REVERSE:   r = s & ~d; break;
    case GL_AND_INVERTED:  r = ~s & d; break;
    case GL_OR_REVERSE:    r = s | ~d; break;
    default:               r = ~s | d; break;   /* GL_OR_INVERTED */
    }
    return r & max;
}

#endif
