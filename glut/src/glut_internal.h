/* glut_internal.h — state shared by libmyglut's files. */
#ifndef MYGLUT_INTERNAL_H
#define MYGLUT_INTERNAL_H

#include <GL/glut.h>

/* Writes a w x h RGBA8 image (rows bottom first, as OSMesa's default buffer) to path as PNG.
 * Returns 0 on success. */
int myglut_write_png(const char *path, const unsigned char *rgba, int w, int h);

/* The 5x7 dot-matrix glyph design shared by both bitmap fonts and the stroke font, for characters 32..126:
 * 5 columns (left first), bit 0 of a column the top row, bit 6 the bottom (baseline) row. */
extern const unsigned char myglut_glyph_columns[95][5];

#endif
