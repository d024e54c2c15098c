/* glut_fonts.c — bitmap fonts drawn with glBitmap and stroke fonts drawn with GL_LINES, both built from
 * the 5x7 design in glut_font_data.c.
 *
 * GLUT_BITMAP_8_BY_13: 8x13 cells, baseline 2 rows up, the glyph's rows 1 and 4 doubled (9 rows tall),
 *   columns 1..5.  GLUT_BITMAP_9_BY_15: 9x15 cells, baseline 3 rows up, rows 1, 3 and 5 doubled (10 rows)
 *   and column 2 doubled (6 columns), columns 1..6.  The Times/Helvetica handles use these designs: sizes
 *   10 and 12 the 8x13 one, 18 and 24 the 9x15 one.
 * GLUT_STROKE_MONO_ROMAN: every dot of the design is a point of a 20-unit grid, neighbouring dots are
 *   joined by lines; cap height 120 units, advance 120.  GLUT_STROKE_ROMAN: the same strokes, advance
 *   (glyph width + 1) grid units (60 for a space), the glyph's empty left columns removed. */
#include "glut_internal.h"

#include <string.h>

enum { FONT_8X13, FONT_9X15 };

struct bitmap_font {
    int width, height, yorig;
    int row_repeat[7]; /* how many bitmap rows each design row becomes */
    int col_repeat[5];
    unsigned char bits[95][15][2]; /* rows bottom first, 2 bytes a row (MSB first) */
    int ready;
};

static struct bitmap_font fonts[2] = {
    {8, 13, 2, {1, 2, 1, 1, 2, 1, 1}, {1, 1, 1, 1, 1}, {{{0}}}, 0},
    {9, 15, 3, {1, 2, 1, 2, 1, 2, 1}, {1, 1, 2, 1, 1}, {{{0}}}, 0},
};

static int bitmap_font_id(void *font)
{
    if (font == GLUT_BITMAP_8_BY_13 || font == GLUT_BITMAP_TIMES_ROMAN_10 || font == GLUT_BITMAP_HELVETICA_10 ||
        font == GLUT_BITMAP_HELVETICA_12)
        return FONT_8X13;
    if (font == GLUT_BITMAP_9_BY_15 || font == GLUT_BITMAP_TIMES_ROMAN_24 || font == GLUT_BITMAP_HELVETICA_18)
        return FONT_9X15;
    return -1;
}

static void build_bitmap_font(struct bitmap_font *f)
{
    memset(f->bits, 0, sizeof f->bits);
    for (int g = 0; g < 95; g++) {
        int y = f->yorig; /* bitmap row of the design's bottom row */
        for (int r = 6; r >= 0; r--) {
            for (int rep = 0; rep < f->row_repeat[r]; rep++, y++) {
                int x = 1;
                for (int c = 0; c < 5; c++)
                    for (int cr = 0; cr < f->col_repeat[c]; cr++, x++)
                        if (myglut_glyph_columns[g][c] & (1 << r))
                            f->bits[g][y][x >> 3] |= (unsigned char)(0x80 >> (x & 7));
            }
        }
    }
    f->ready = 1;
}

void glutBitmapCharacter(void *font, int character)
{
    int id = bitmap_font_id(font);
    if (id < 0 || character < 1 || character > 255)
        return;
    struct bitmap_font *f = &fonts[id];
    if (!f->ready)
        build_bitmap_font(f);
    static const unsigned char blank[15][2];
    const unsigned char *bits = character >= 32 && character <= 126 ? &f->bits[character - 32][0][0]
                                                                    : &blank[0][0];
    /* Unpack state as GLUT sets it around glBitmap, restored afterwards. */
    GLint swap, lsb, row_length, skip_rows, skip_pixels, alignment;
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glBitmap(f->width, f->height, 0.0f, (GLfloat)f->yorig, (GLfloat)f->width, 0.0f, bits);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    glPixelStorei(GL_UNPACK_LSB_FIRST, lsb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
}

int glutBitmapWidth(void *font, int character)
{
    int id = bitmap_font_id(font);
    if (id < 0 || character < 1 || character > 255)
        return 0;
    return fonts[id].width;
}

int glutBitmapLength(void *font, const unsigned char *string)
{
    int n = 0, line = 0;
    for (; string && *string; string++) {
        if (*string == '\n') {
            line = 0;
            continue;
        }
        line += glutBitmapWidth(font, *string);
        if (line > n)
            n = line;
    }
    return n;
}

int glutBitmapHeight(void *font)
{
    int id = bitmap_font_id(font);
    return id < 0 ? 0 : fonts[id].height;
}

void glutBitmapString(void *font, const unsigned char *string)
{
    for (; string && *string; string++)
        glutBitmapCharacter(font, *string);
}

/* ---------------------------------------------------------------------------------------------------
 * Stroke fonts. */
#define STROKE_UNIT 20.0f

static int is_stroke_font(void *font) { return font == GLUT_STROKE_ROMAN || font == GLUT_STROKE_MONO_ROMAN; }

static int dot(int g, int c, int r)
{
    if (c < 0 || c > 4 || r < 0 || r > 6)
        return 0;
    return (myglut_glyph_columns[g][c] >> r) & 1;
}

static void glyph_columns_used(int g, int *first, int *last)
{
    *first = 5;
    *last = -1;
    for (int c = 0; c < 5; c++)
        if (myglut_glyph_columns[g][c]) {
            if (c < *first) *first = c;
            *last = c;
        }
}

static float stroke_advance(void *font, int g, int *shift)
{
    int first, last;
    glyph_columns_used(g, &first, &last);
    *shift = 0;
    if (font == GLUT_STROKE_MONO_ROMAN)
        return 6 * STROKE_UNIT;
    if (last < 0)
        return 3 * STROKE_UNIT;
    *shift = first;
    return (float)(last - first + 2) * STROKE_UNIT;
}

static void stroke_vertex(int c, int r, int shift)
{
    glVertex2f((float)(c - shift) * STROKE_UNIT + STROKE_UNIT / 2, (float)(6 - r) * STROKE_UNIT);
}

void glutStrokeCharacter(void *font, int character)
{
    if (!is_stroke_font(font) || character < 32 || character > 126)
        return;
    int g = character - 32, shift;
    float advance = stroke_advance(font, g, &shift);
    glBegin(GL_LINES);
    for (int c = 0; c < 5; c++)
        for (int r = 0; r < 7; r++) {
            if (!dot(g, c, r))
                continue;
            int right = dot(g, c + 1, r), down = dot(g, c, r + 1), left = dot(g, c - 1, r);
            int any = right || down || left || dot(g, c, r - 1) || dot(g, c + 1, r + 1) ||
                      dot(g, c - 1, r + 1) || dot(g, c + 1, r - 1) || dot(g, c - 1, r - 1);
            if (right) { stroke_vertex(c, r, shift); stroke_vertex(c + 1, r, shift); }
            if (down) { stroke_vertex(c, r, shift); stroke_vertex(c, r + 1, shift); }
            if (dot(g, c + 1, r + 1) && !right && !down) {
                stroke_vertex(c, r, shift);
                stroke_vertex(c + 1, r + 1, shift);
            }
            if (dot(g, c - 1, r + 1) && !left && !down) {
                stroke_vertex(c, r, shift);
                stroke_vertex(c - 1, r + 1, shift);
            }
            if (!any) { /* a lone dot: a short vertical dash */
                glVertex2f((float)(c - shift) * STROKE_UNIT + STROKE_UNIT / 2, (float)(6 - r) * STROKE_UNIT);
                glVertex2f((float)(c - shift) * STROKE_UNIT + STROKE_UNIT / 2,
                           (float)(6 - r) * STROKE_UNIT + STROKE_UNIT / 2);
            }
        }
    glEnd();
    glTranslatef(advance, 0.0f, 0.0f);
}

int glutStrokeWidth(void *font, int character)
{
    if (!is_stroke_font(font) || character < 32 || character > 126)
        return 0;
    int shift;
    return (int)stroke_advance(font, character - 32, &shift);
}

int glutStrokeLength(void *font, const unsigned char *string)
{
    int n = 0, line = 0;
    for (; string && *string; string++) {
        if (*string == '\n') {
            line = 0;
            continue;
        }
        line += glutStrokeWidth(font, *string);
        if (line > n)
            n = line;
    }
    return n;
}

GLfloat glutStrokeHeight(void *font)
{
    return is_stroke_font(font) ? 7 * STROKE_UNIT : 0.0f;
}

void glutStrokeString(void *font, const unsigned char *string)
{
    for (; string && *string; string++)
        glutStrokeCharacter(font, *string);
}
