/*
 * bitmap_unpack.h — GL_BITMAP images (1 bit per pixel) laid out by a pixel-store state: rows padded
 * to the alignment, GL_*_ROW_LENGTH, SKIP_PIXELS/ROWS and LSB_FIRST.  Used by glBitmap,
 * glPolygonStipple and glGetPolygonStipple.
 */
#ifndef MYGL_BITMAP_UNPACK_H
#define MYGL_BITMAP_UNPACK_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

struct pixel_store;

/* Bit (i, j) of a width-wide bitmap (j = row from the first, i = column). */
bool bitmap_bit(const struct pixel_store *ps, const GLubyte *data, int width, int i, int j);

/* Write bit (i, j) into a bitmap laid out by ps. */
void bitmap_set_bit(const struct pixel_store *ps, GLubyte *data, int width, int i, int j, bool on);

#endif
