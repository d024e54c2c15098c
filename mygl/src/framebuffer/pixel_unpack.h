/*
 * pixel_unpack.h — reading client pixel images (glTexImage, glTexSubImage, glDrawPixels, ...) as the
 * GL_UNPACK_* pixel-store state lays them out (GL 1.5 §3.6.4).
 *
 * Usage:
 *     struct pixel_unpack u;
 *     GLenum err = pixel_unpack_init(&u, &ctx->unpack, width, height, format, type, pixels);
 *     if (err != GL_NO_ERROR) { gl_error(ctx, err); return; }
 *     for (int row = 0; row < height; row++) {          // row 0 is the first row in memory
 *         pixel_unpack_row_rgba(&u, row, rgba);           // width * 4 floats, or
 *         pixel_unpack_row_rgba8(&u, row, bytes);         // width * 4 bytes with Mesa's integer rules, or
 *         const GLubyte *raw = pixel_unpack_row_bytes(&u, row);  // the caller's bytes (UNSIGNED_BYTE)
 *     }
 *
 * Formats: GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA (colour formats), GL_DEPTH_COMPONENT and GL_STENCIL_INDEX (one value per pixel).
 * GL_COLOR_INDEX is not supported (mygl has no colour-index pixel transfer): it is rejected with
 * GL_INVALID_ENUM like an unknown format.
 *
 * Types: GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
 * GL_HALF_FLOAT_ARB (ARB_half_float_pixel, always exposed by Mesa), every GL 1.2 packed type
 * (3_3_2, 2_3_3_REV, 5_6_5, 5_6_5_REV, 4_4_4_4, 4_4_4_4_REV, 5_5_5_1, 1_5_5_5_REV, 8_8_8_8,
 * 8_8_8_8_REV, 10_10_10_2, 2_10_10_10_REV), and GL_BITMAP (GL_STENCIL_INDEX only).
 *
 * Errors (what Mesa's _mesa_error_check_format_and_type gives):
 *   GL_INVALID_ENUM       unknown format or type; GL_BITMAP with a format other than STENCIL_INDEX;
 *   GL_INVALID_OPERATION  a packed type with the wrong format (3_3_2 and 5_6_5 need GL_RGB; the
 *                         4-component packed types need GL_RGBA or GL_BGRA);
 *   GL_INVALID_VALUE      negative width or height.
 *
 * Component conversion to float is GL 1.5 table 3.8 (ub c/255, b (2c+1)/255, us c/65535,
 * s (2c+1)/65535, ui c/(2^32-1), i (2c+1)/(2^32-1), packed fields c/(2^bits-1), float as is).
 * Colour formats expand to RGBA as §3.6.4 says: missing R, G, B are 0, missing A is 1; luminance L
 * gives (L, L, L, 1) and luminance-alpha (L, L, L, A).
 */
#ifndef MYGL_PIXEL_UNPACK_H
#define MYGL_PIXEL_UNPACK_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct pixel_store;

struct pixel_unpack {
    int width, height;
    GLenum format, type;
    int components;          /* values per pixel in the client format (1..4) */
    int element_size;        /* bytes of one component, or of one packed pixel; 0 for GL_BITMAP */
    bool packed;             /* a GL 1.2 packed type: one element per pixel */
    bool swap_bytes;         /* GL_UNPACK_SWAP_BYTES, applied to 2- and 4-byte elements */
    bool lsb_first;          /* GL_UNPACK_LSB_FIRST (GL_BITMAP only) */
    int bit_offset;          /* GL_BITMAP: GL_UNPACK_SKIP_PIXELS, in bits */
    const GLubyte *first;    /* the first pixel of row 0 (skip rows and pixels applied) */
    size_t row_stride;       /* bytes from one row to the next */
};

/* Check a format/type combination; GL_NO_ERROR or the error GL raises. */
GLenum pixel_unpack_check(GLenum format, GLenum type);

/* Number of values per pixel of a format (0 if unknown). */
int pixel_format_components(GLenum format);

/* True for the colour formats listed above. */
bool pixel_format_is_color(GLenum format);

/* Prepare to read a width x height image at `pixels` laid out by `store`.  Returns GL_NO_ERROR or the
 * error to raise (the struct is then unusable).  `pixels` may be NULL only if width or height is 0 or
 * the caller never reads rows. */
GLenum pixel_unpack_init(struct pixel_unpack *u, const struct pixel_store *store, int width, int height,
                         GLenum format, GLenum type, const void *pixels);

/* Row `row` (0 = first in memory, the bottom row of a GL image) as width RGBA float quadruplets.
 * Colour formats only. */
void pixel_unpack_row_rgba(const struct pixel_unpack *u, int row, float *rgba);

/* Row `row` as width RGBA byte quadruplets, converted the way Mesa stores client data in an 8-bit
 * texture (util/format_utils.h): unsigned byte as is; other unsigned integers rescaled with rounding
 * (x*255 + half) / max; signed integers clamp negatives to 0 and rescale the magnitude; floats clamp
 * to [0,1] and round to nearest even; packed fields are replicated or rounded to 8 bits.  Missing
 * colour channels are 0 (alpha 255); luminance is replicated into R, G, B.  Colour formats only. */
void pixel_unpack_row_rgba8(const struct pixel_unpack *u, int row, GLubyte *rgba);

/* Row `row` as width RGBA ushort quadruplets (16-bit unorm, the same rules for 16 bits: ubyte x*257,
 * ushort as is).  Colour formats only. */
void pixel_unpack_row_rgba16(const struct pixel_unpack *u, int row, GLushort *rgba);

/* The caller's bytes of row `row` for GL_UNSIGNED_BYTE images (components in client format order,
 * `components` bytes per pixel), or NULL for every other type. */
const GLubyte *pixel_unpack_row_bytes(const struct pixel_unpack *u, int row);

/* GL_DEPTH_COMPONENT: row `row` as width depth values in [0,1] (table 3.8, then clamped). */
void pixel_unpack_row_depth(const struct pixel_unpack *u, int row, float *depth);

/* GL_STENCIL_INDEX: row `row` as width integer indices (GL_BITMAP gives 0 or 1; floats are
 * truncated toward zero, as GL converts float indices to integers). */
void pixel_unpack_row_index(const struct pixel_unpack *u, int row, GLuint *index);

/* Size in bytes an image of this shape occupies from `pixels` (through its last used byte), e.g. to
 * copy it.  Requires a successful pixel_unpack_init. */
size_t pixel_unpack_extent(const struct pixel_unpack *u);

#endif
