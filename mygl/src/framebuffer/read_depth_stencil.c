/*
 * read_depth_stencil.c — glReadPixels of GL_DEPTH_COMPONENT and GL_STENCIL_INDEX, with the
 * conversions Mesa's readpix.c / format_unpack.c / pack.c use for llvmpipe's Z24 and Z16 buffers:
 *   GL_UNSIGNED_INT: the unorm widened by bit replication (Z24: z << 8 | z >> 16; Z16: z << 16 | z);
 *   GL_FLOAT: Z24 (float)(z * (1.0 / 16777215)) in double, Z16 z * (1.0f / 65535) in float; the other types from that float (after
 *   GL_DEPTH_SCALE/BIAS) with Mesa's macros: USHORT lrintf(z*65535), UBYTE (int)(z*255), SHORT
 *   ((int)(65535z) - 1)/2, BYTE ((int)(255z) - 1)/2, INT (int)(2147483647.0*z) — all measured.
 *   Stencil: the byte, through index shift/offset and GL_MAP_STENCIL, converted to the type.
 * Rows come bottom first and obey the GL_PACK_* layout; pixels outside the buffer are untouched.
 */
#include "context/context.h"
#include "framebuffer/read_pixels.h"

#include <math.h>
#include <string.h>

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

static void store_depth(GLenum type, void *dst, uint32_t raw, int bits, float scale, float bias)
{
    const bool plain = scale == 1.0f && bias == 0.0f;
    if (type == GL_UNSIGNED_INT && plain) {
        const uint32_t v = bits == 16 ? (raw << 16) | raw : (raw << 8) | (raw >> 16);
        memcpy(dst, &v, 4);
        return;
    }
    /* Z16 in float (raw * (1.0f/65535.0f)), Z24 in double (format_unpack.c; measured) */
    float z = bits == 16 ? (float)raw * (1.0f / 65535.0f) : (float)((double)raw * (1.0 / 16777215.0));
    if (!plain) {
        z = z * scale + bias;
        z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    }
    switch (type) {
    case GL_FLOAT: memcpy(dst, &z, 4); break;
    case GL_UNSIGNED_SHORT: { const GLushort v = (GLushort)lrintf(z * 65535.0f); memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_BYTE: *(GLubyte *)dst = (GLubyte)(GLint)(z * 255.0f); break;
    /* Mesa's FLOAT_TO_SHORT / FLOAT_TO_BYTE / FLOAT_TO_INT (measured) */
    case GL_SHORT: { const GLshort v = (GLshort)((((GLint)(65535.0f * z)) - 1) / 2); memcpy(dst, &v, 2); break; }
    case GL_BYTE: *(GLbyte *)dst = (GLbyte)((((GLint)(255.0f * z)) - 1) / 2); break;
    case GL_INT: { const GLint v = (GLint)(2147483647.0 * (double)z); memcpy(dst, &v, 4); break; }
    default: { /* GL_UNSIGNED_INT with scale/bias */
        const double d = (double)z * 4294967295.0;
        const GLuint v = d >= 4294967295.0 ? 0xffffffffu : (GLuint)d;
        memcpy(dst, &v, 4);
        break;
    }
    }
}

static void store_index(GLenum type, void *dst, GLuint s)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: *(GLubyte *)dst = (GLubyte)s; break;
    case GL_BYTE: *(GLbyte *)dst = (GLbyte)s; break;
    case GL_UNSIGNED_SHORT: { const GLushort v = (GLushort)s; memcpy(dst, &v, 2); break; }
    case GL_SHORT: { const GLshort v = (GLshort)s; memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: memcpy(dst, &s, 4); break;
    case GL_INT: { const GLint v = (GLint)s; memcpy(dst, &v, 4); break; }
    default: { const GLfloat v = (GLfloat)s; memcpy(dst, &v, 4); break; }
    }
}

/* GL_INDEX_SHIFT / GL_INDEX_OFFSET and GL_MAP_STENCIL on a stencil value (Mesa's
 * _mesa_apply_stencil_transfer_ops). */
GLuint pixel_stencil_transfer(const struct gl_context *ctx, GLuint s)
{
    const struct fragops_state *o = &ctx->ops;
    GLint v = (GLint)s;
    if (o->index_shift > 0)
        v <<= o->index_shift;
    else if (o->index_shift < 0)
        v >>= -o->index_shift;
    v += o->index_offset;
    if (o->map_stencil) {
        const struct pixel_map *m = &o->maps[PM_S_TO_S];
        v = (GLint)m->v[v & (m->size - 1)];
    }
    return (GLuint)v;
}

void read_depth_stencil(struct gl_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height,
                        GLenum format, GLenum type, GLvoid *pixels)
{
    const struct framebuffer *fb = &ctx->fb;
    const int size = type_bytes(type);
    const struct pixel_store *pk = &ctx->pack;
    const size_t row_pixels = (size_t)(pk->row_length > 0 ? pk->row_length : width);
    size_t stride = row_pixels * (size_t)size;
    if ((size_t)size < (size_t)pk->alignment)
        stride = (stride + (size_t)pk->alignment - 1) / (size_t)pk->alignment * (size_t)pk->alignment;
    unsigned char *base = (unsigned char *)pixels + (size_t)pk->skip_rows * stride +
                          (size_t)pk->skip_pixels * (size_t)size;
    for (int j = 0; j < height; j++) {
        const int gy = y + j;
        if (gy < 0 || gy >= fb->height)
            continue;
        const size_t row = (size_t)(fb->height - 1 - gy) * (size_t)fb->width;
        unsigned char *dst = base + (size_t)j * stride;
        for (int i = 0; i < width; i++) {
            const int gx = x + i;
            if (gx < 0 || gx >= fb->width)
                continue;
            if (format == GL_DEPTH_COMPONENT)
                store_depth(type, dst + (size_t)i * size, fb->depth[row + gx], fb->depth_bits,
                            ctx->ops.depth_scale, ctx->ops.depth_bias);
            else
                store_index(type, dst + (size_t)i * size, pixel_stencil_transfer(ctx, fb->stencil[row + gx]));
        }
    }
}
