/* frag_bitmap_text — glBitmap text with a small hand-made 8x8 font: raster positions from glRasterPos
 * (transformed, fractional) and glWindowPos, per-string colours latched at the raster position,
 * advances, origins, a string partly off the buffer, and an invalid raster position that draws nothing. */
#include "frag_common.h"
#include <stddef.h>

static const GLubyte glyphs[6][8] = {   /* rows bottom first: M, Y, G, L, 1, . */
    { 0xc3, 0xc3, 0xc3, 0xdb, 0xff, 0xe7, 0xc3, 0x00 },
    { 0x18, 0x18, 0x18, 0x18, 0x3c, 0x66, 0xc3, 0x00 },
    { 0x3c, 0x66, 0xc6, 0xce, 0xc0, 0x66, 0x3c, 0x00 },
    { 0xfe, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0x00 },
    { 0x7e, 0x18, 0x18, 0x18, 0x78, 0x38, 0x18, 0x00 },
    { 0x18, 0x18, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00 },
};

static void text(const char *s)
{
    for (; *s; s++) {
        const char *set = "MYGL1.";
        int g = 0;
        while (set[g] && set[g] != *s) g++;
        if (!set[g]) {
            glBitmap(0, 0, 0, 0, 9, 0, NULL);
            continue;
        }
        glBitmap(8, 8, 0, 0, 9, 0, glyphs[g]);
    }
}

static void draw(void)
{
    glClearColor(0.1f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 0);
    glRasterPos2f(-0.93f, 0.81f);
    glColor3f(0, 0, 1);          /* after the raster position: ignored */
    text("MYGL 1.1");
    glColor3f(0.3f, 1, 0.4f);
    glWindowPos2f(10.6f, 60.4f);
    text("GL MY GL");
    glColor3f(1, 0.4f, 0.4f);
    glWindowPos2i(140, 30);
    text("MMMM");             /* runs off the right edge */
    glRasterPos2f(1.5f, 0);     /* invalid */
    text("YYYY");
    glColor3f(0.8f, 0.8f, 1);
    glWindowPos2f(20, 10);
    for (int i = 0; i < 6; i++)
        glBitmap(8, 8, 1.5f, -0.5f, 11.25f, 2.5f, glyphs[i]);
}

const struct scene scene_frag_bitmap_text = {
    .name = "frag_bitmap_text", .summary = "glBitmap text: hand-made font, raster colour latching, invalid raster position",
    .width = 160, .height = 100, .depth_bits = 0, .draw = draw,
};
