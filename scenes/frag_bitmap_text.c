/* frag_bitmap_text — glBitmap text in an 8x13 font of our own: strings in several colours (glColor, then
 * glRasterPos latches it), fractional raster positions (transformed by a rotated modelview, and through
 * glWindowPos), fractional xorig/yorig/xmove/ymove, overlapping glyphs under additive blending (llvmpipe's
 * bitmap cache blends each pixel once), a glyph too big for the cache drawn before the pending ones,
 * depth-tested, fogged, scissored (box changes while text is pending) and stencil-writing text, text
 * running off the buffer, and an invalid raster position that draws nothing. */
#define GL_GLEXT_PROTOTYPES 1   /* glWindowPos (GL 1.4) */
#include "frag_common.h"
#include <stddef.h>

struct glyph {
    char ch;
    GLubyte rows[13];      /* bottom row first, bit 7 = leftmost pixel */
};

static const struct glyph font[] = {
    { 'A', { 0x00, 0x00, 0xc3, 0xc3, 0xc3, 0xff, 0xc3, 0xc3, 0xc3, 0x66, 0x3c, 0x00, 0x00 } },
    { 'B', { 0x00, 0x00, 0xfc, 0xc6, 0xc3, 0xc6, 0xfc, 0xc6, 0xc3, 0xc6, 0xfc, 0x00, 0x00 } },
    { 'C', { 0x00, 0x00, 0x3e, 0x63, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0x63, 0x3e, 0x00, 0x00 } },
    { 'D', { 0x00, 0x00, 0xf8, 0xcc, 0xc6, 0xc3, 0xc3, 0xc3, 0xc6, 0xcc, 0xf8, 0x00, 0x00 } },
    { 'E', { 0x00, 0x00, 0xfe, 0xc0, 0xc0, 0xc0, 0xfc, 0xc0, 0xc0, 0xc0, 0xfe, 0x00, 0x00 } },
    { 'F', { 0x00, 0x00, 0xc0, 0xc0, 0xc0, 0xc0, 0xfc, 0xc0, 0xc0, 0xc0, 0xfe, 0x00, 0x00 } },
    { 'G', { 0x00, 0x00, 0x3e, 0x63, 0xc3, 0xc3, 0xcf, 0xc0, 0xc0, 0x63, 0x3e, 0x00, 0x00 } },
    { 'H', { 0x00, 0x00, 0xc3, 0xc3, 0xc3, 0xc3, 0xff, 0xc3, 0xc3, 0xc3, 0xc3, 0x00, 0x00 } },
    { 'I', { 0x00, 0x00, 0x7e, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x7e, 0x00, 0x00 } },
    { 'J', { 0x00, 0x00, 0x38, 0x6c, 0xc6, 0x06, 0x06, 0x06, 0x06, 0x06, 0x0f, 0x00, 0x00 } },
    { 'K', { 0x00, 0x00, 0xc6, 0xcc, 0xd8, 0xf0, 0xe0, 0xf0, 0xd8, 0xcc, 0xc6, 0x00, 0x00 } },
    { 'L', { 0x00, 0x00, 0xfe, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0x00, 0x00 } },
    { 'M', { 0x00, 0x00, 0xc3, 0xc3, 0xc3, 0xc3, 0xdb, 0xdb, 0xff, 0xe7, 0xc3, 0x00, 0x00 } },
    { 'N', { 0x00, 0x00, 0xc3, 0xc3, 0xc7, 0xcf, 0xdb, 0xdb, 0xf3, 0xe3, 0xc3, 0x00, 0x00 } },
    { 'O', { 0x00, 0x00, 0x3c, 0x66, 0xc3, 0xc3, 0xc3, 0xc3, 0xc3, 0x66, 0x3c, 0x00, 0x00 } },
    { 'P', { 0x00, 0x00, 0xc0, 0xc0, 0xc0, 0xc0, 0xfc, 0xc6, 0xc3, 0xc6, 0xfc, 0x00, 0x00 } },
    { 'Q', { 0x00, 0x02, 0x3b, 0x66, 0xce, 0xdb, 0xc3, 0xc3, 0xc3, 0x66, 0x3c, 0x00, 0x00 } },
    { 'R', { 0x00, 0x00, 0xc3, 0xc6, 0xcc, 0xd8, 0xfc, 0xc6, 0xc3, 0xc6, 0xfc, 0x00, 0x00 } },
    { 'S', { 0x00, 0x00, 0x7e, 0xc3, 0x03, 0x06, 0x3c, 0x60, 0xc0, 0xc3, 0x7e, 0x00, 0x00 } },
    { 'T', { 0x00, 0x00, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0xff, 0x00, 0x00 } },
    { 'U', { 0x00, 0x00, 0x3c, 0x66, 0xc3, 0xc3, 0xc3, 0xc3, 0xc3, 0xc3, 0xc3, 0x00, 0x00 } },
    { 'V', { 0x00, 0x00, 0x18, 0x3c, 0x3c, 0x66, 0x66, 0x66, 0xc3, 0xc3, 0xc3, 0x00, 0x00 } },
    { 'W', { 0x00, 0x00, 0xc3, 0xe7, 0xff, 0xdb, 0xdb, 0xc3, 0xc3, 0xc3, 0xc3, 0x00, 0x00 } },
    { 'X', { 0x00, 0x00, 0xc3, 0xc3, 0x66, 0x3c, 0x18, 0x18, 0x3c, 0x66, 0xc3, 0x00, 0x00 } },
    { 'Y', { 0x00, 0x00, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x3c, 0x66, 0xc3, 0x00, 0x00 } },
    { 'Z', { 0x00, 0x00, 0xff, 0xc0, 0x60, 0x30, 0x18, 0x0c, 0x06, 0x03, 0xff, 0x00, 0x00 } },
    { '0', { 0x00, 0x00, 0x3c, 0x66, 0xe3, 0xf3, 0xdb, 0xcf, 0xc7, 0x66, 0x3c, 0x00, 0x00 } },
    { '1', { 0x00, 0x00, 0x7e, 0x18, 0x18, 0x18, 0x18, 0x18, 0x78, 0x38, 0x18, 0x00, 0x00 } },
    { '2', { 0x00, 0x00, 0xfe, 0xc0, 0x60, 0x30, 0x18, 0x0c, 0x06, 0xc6, 0x7c, 0x00, 0x00 } },
    { '3', { 0x00, 0x00, 0x7c, 0xc6, 0x06, 0x06, 0x3c, 0x06, 0x06, 0xc6, 0x7c, 0x00, 0x00 } },
    { '.', { 0x00, 0x00, 0x18, 0x18, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00 } },
    { ',', { 0x10, 0x08, 0x18, 0x18, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00 } },
    { '!', { 0x00, 0x00, 0x18, 0x18, 0x00, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x00, 0x00 } },
};

static const GLubyte *glyph_rows(char c)
{
    for (size_t i = 0; i < sizeof(font) / sizeof(font[0]); i++)
        if (font[i].ch == c)
            return font[i].rows;
    return NULL;
}

/* One string: glyphs 8x13 with the origin two rows above the bottom (the descender). */
static void text(const char *s, float xorig, float yorig, float xmove, float ymove)
{
    for (; *s; s++) {
        const GLubyte *g = glyph_rows(*s);
        if (g)
            glBitmap(8, 13, xorig, yorig, xmove, ymove, g);
        else
            glBitmap(0, 0, 0, 0, xmove, ymove, NULL);   /* a space moves the raster position only */
    }
}

/* A glyph scaled by 3 (24x39): too tall for llvmpipe's 512x32 bitmap cache. */
static void big_glyph(char c)
{
    static GLubyte big[39 * 3];
    const GLubyte *g = glyph_rows(c);
    for (int j = 0; j < 39; j++)
        for (int b = 0; b < 3; b++) {
            GLubyte v = 0;
            for (int k = 0; k < 8; k++) {
                const int col = b * 8 + k;
                if (g[j / 3] & (0x80 >> (col / 3)))
                    v |= (GLubyte)(0x80 >> k);
            }
            big[j * 3 + b] = v;
        }
    glBitmap(24, 39, 0, 0, 26, 0, big);
}

static void draw(void)
{
    glClearColor(0.08f, 0.1f, 0.16f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    frag_ortho(240, 160);

    /* plain strings, one colour each; the colour set after glRasterPos is not used */
    glColor3f(1, 0.9f, 0.2f);
    glRasterPos2f(4.3f, 146.6f);
    glColor3f(0, 0, 1);
    text("THE QUICK BROWN FOX", 0, 2, 9, 0);
    glColor3f(0.3f, 1, 1);
    glRasterPos2f(4.7f, 132.2f);
    text("JUMPS OVER THE LAZY DOG!", 0, 2, 7.5f, 0);
    /* fractional origins and moves: a sloping baseline */
    glColor3f(1, 0.4f, 1);
    glRasterPos2f(6.5f, 118.45f);
    text("0123, ABC.", 0.5f, 2.25f, 8.75f, -0.7f);

    /* overlapping glyphs under additive blending */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.25f, 0.5f, 0.25f);
    glWindowPos2f(110.2f, 100.8f);
    text("OVERLAP", 0, 0, 5, 0.5f);
    glColor3f(0.5f, 0.25f, 0.125f);
    glWindowPos2f(112.6f, 103.1f);
    text("OVERLAP", 0, 0, 5, 0.5f);

    /* a big glyph drawn while smaller ones are pending, under non-commutative blending */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 0.2f, 0.2f, 0.6f);
    glWindowPos2i(150, 40);
    text("MY", 0, 0, 12, 0);
    glColor4f(0.2f, 0.4f, 1, 0.7f);
    glWindowPos2f(148.5f, 30.25f);
    big_glyph('G');
    big_glyph('L');
    glDisable(GL_BLEND);

    /* a rotated modelview moves the raster position to fractional window coordinates */
    glPushMatrix();
    glTranslatef(20, 60, 0);
    glRotatef(17, 0, 0, 1);
    glColor3f(0.9f, 0.9f, 0.9f);
    for (int i = 0; i < 5; i++) {
        glRasterPos2f(0, (float)(i * 9) + 0.3f);
        text("ROTATED", 0, 0, 8, 0);
    }
    glPopMatrix();

    /* depth: text at z 0.25 and 0.75 against a tilted quad */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.3f, 0.2f);
    glVertex3f(100, 60, 0.8f);
    glVertex3f(236, 60, -0.8f);
    glVertex3f(236, 90, -0.8f);
    glVertex3f(100, 90, 0.8f);
    glEnd();
    glColor3f(1, 0.6f, 0.2f);
    glRasterPos3f(101.5f, 70.5f, 0.5f);
    text("DEPTH TESTED", 0, 0, 8, 0);
    glColor3f(0.6f, 1, 0.2f);
    glRasterPos3f(103.5f, 80.5f, -0.5f);
    text("DEPTH TESTED", 0, 0, 8, 0);
    glDisable(GL_DEPTH_TEST);

    /* fog from the raster position's eye distance */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    const GLfloat fog_colour[4] = { 0.1f, 0.3f, 0.6f, 1 };
    glFogfv(GL_FOG_COLOR, fog_colour);
    glColor3f(1, 1, 1);
    for (int i = 0; i < 3; i++) {
        glRasterPos3f(4.5f + 36.0f * (float)i, 20.5f, -0.3f - 0.3f * (float)i);
        text("FOG", 0, 0, 8, 0);
    }
    glDisable(GL_FOG);

    /* scissor: the box changes between glyphs of one string */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 60, 160);
    glColor3f(1, 1, 0.5f);
    glWindowPos2f(40.5f, 4.5f);
    text("SCI", 0, 0, 8, 0);
    glScissor(68, 0, 40, 160);
    text("SSORED", 0, 0, 8, 0);
    glDisable(GL_SCISSOR_TEST);

    /* stencil: text written to stencil, then a quad drawn where it is not */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(0, 0, 0, 0);
    glWindowPos2i(180, 140);
    text("HI", 0, 0, 9, 0);
    glColorMask(1, 1, 1, 1);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    frag_flat_quad(176, 136, 204, 156, 0.9f, 0.5f, 0.1f, 1);
    glDisable(GL_STENCIL_TEST);

    /* off the buffer edges, and an invalid raster position (nothing drawn, nothing moved) */
    glColor3f(0.7f, 0.7f, 1);
    glWindowPos2f(-13.5f, 150.5f);
    text("EDGE", 0, 0, 8, 0);
    glWindowPos2f(200.25f, -6.0f);
    text("EDGE", 0, 0, 8, 0);
    glRasterPos2f(300, 80);
    text("NOTHING", 0, 0, 8, 0);
}

const struct scene scene_frag_bitmap_text = {
    .name = "frag_bitmap_text",
    .summary = "glBitmap text, 8x13 font: colours, fractional positions/origins/moves, cache merging, depth, fog, scissor, stencil",
    .width = 240, .height = 160, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
