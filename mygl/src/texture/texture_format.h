/*
 * texture_format.h — the storage llvmpipe picks for an internal format (st_format.c's format_map and
 * st_choose_format; llvmpipe-texture-facts §5), and the conversions into and out of it.
 */
#ifndef MYGL_TEXTURE_FORMAT_H
#define MYGL_TEXTURE_FORMAT_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stdint.h>

struct texture_image;

/* Stored channel depths: R, G, B, A, luminance, intensity (0 = channel absent). */
struct texture_format {
    GLenum base;
    int bits[6];
};

/* Pick the storage for `internal` given the client data format and type (unsized formats follow
 * unsigned-short data of their own format to 16 bits, §5).  False for an unknown internal format. */
bool texture_choose_format(GLint internal, GLenum format, GLenum type, struct texture_format *f);

/* The base format a client pixel format provides for glCopyTexImage/glTexImage checks. */
GLenum texture_base_of_internal(GLint internal);

/* Fill level `img` (already sized, storage allocated) at texel (x, y) from an RGBA row of `count`
 * texels given either as unorm values of `src_bits` (8 or 16; rgba_float NULL) or as floats
 * (rgba NULL).  `direct`: the client data was GL_RGBA (Mesa then converts without an intermediate). */
void texture_store_row(struct texture_image *img, int x, int y, int count, const uint32_t *rgba, int src_bits,
                       const float *rgba_float, bool direct);

/* Allocate the storage of a width x height level of format f (texels zero). */
bool texture_image_alloc(struct texture_image *img, const struct texture_format *f, int width, int height);

/* _mesa_unorm_to_unorm. */
uint32_t texture_unorm_to_unorm(uint32_t x, int src_bits, int dst_bits);

#endif
