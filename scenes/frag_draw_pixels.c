/* frag_draw_pixels — glDrawPixels of RGBA, RGB, LUMINANCE and LUMINANCE_ALPHA images at fractional
 * raster positions, unzoomed and under glPixelZoom: integer zooms, 0.5, 1.5, 2.3, 0.3, negative ones,
 * images running off the buffer (llvmpipe clips the zoomed quad like geometry), through blending and
 * the depth test, and zoomed DEPTH_COMPONENT and STENCIL_INDEX images. */
#define GL_GLEXT_PROTOTYPES 1   /* glWindowPos (GL 1.4) */
#include "frag_common.h"

static void draw(void)
{
    static GLubyte img[24 * 16 * 4], lum[13 * 9];
    static GLfloat depth[20 * 20];
    static GLubyte sten[20 * 20];
    uint32_t seed = 31337;
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 24; i++) {
            GLubyte *p = &img[(j * 24 + i) * 4];
            p[0] = (GLubyte)(i * 10);
            p[1] = (GLubyte)(j * 15);
            p[2] = (GLubyte)(255 - i * 8);
            p[3] = (GLubyte)(((i / 4 + j / 4) & 1) ? 255 : 96);
        }
    for (int k = 0; k < 13 * 9; k++)
        lum[k] = (GLubyte)(scene_rand_u32(&seed) >> 24);
    for (int k = 0; k < 400; k++) {
        depth[k] = (float)(k % 20) / 19.0f;
        sten[k] = (GLubyte)((k / 20) * 13);
    }
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2f(3.4f, 4.6f);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glWindowPos2f(30.5f, 2.5f);
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, img);
    glWindowPos2i(60, 4);
    glDrawPixels(13, 9, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glPixelZoom(2, 3);
    glWindowPos2i(80, 2);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-2, 1);
    glWindowPos2i(190, 60);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    /* non-integer zooms, each in a few formats */
    static const float zooms[][2] = {
        { 0.5f, 0.5f }, { 1.5f, 1.5f }, { 2.3f, 1.7f }, { -1.5f, 0.5f }, { 0.3f, -2.3f }, { -0.5f, -1.25f },
    };
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA };
    for (int k = 0; k < 6; k++) {
        const float px = 100.0f + 35.0f * (float)(k % 3) + (zooms[k][0] < 0 ? 30.0f : 0.0f);
        const float py = 40.0f + 24.0f * (float)(k / 3) + (zooms[k][1] < 0 ? 20.0f : 0.0f);
        glPixelZoom(zooms[k][0], zooms[k][1]);
        glWindowPos2f(px + 0.3f, py + 0.6f);
        /* the 13x9 luminance image is one byte a pixel: only GL_LUMINANCE reads it within bounds */
        glDrawPixels(k == 5 ? 13 : 20, k == 5 ? 9 : 12, k == 5 ? GL_LUMINANCE : formats[k % 4], GL_UNSIGNED_BYTE,
                     k == 5 ? lum : img);
    }
    /* off the edges: the zoomed quad is clipped */
    glPixelZoom(2.3f, 1.5f);
    glWindowPos2i(180, 80);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-1.5f, -2.3f);
    glWindowPos2i(12, 10);
    glDrawPixels(24, 16, GL_RGB, GL_UNSIGNED_BYTE, img);
    /* blending under a zoom */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPixelZoom(1.25f, 0.75f);
    glWindowPos2i(10, 30);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_BLEND);
    /* zoomed depth image with the raster colour, then an image depth-tested against it */
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0.5f, 0);
    glPixelZoom(1.5f, 0.75f);
    glWindowPos3f(10, 60, 0.0f);
    glDrawPixels(20, 20, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glColor3f(0, 1, 1);
    glPixelZoom(1, 1);
    glWindowPos3f(10, 60, 0.5f);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);   /* passes where the depth image is > 0.5 */
    glDisable(GL_DEPTH_TEST);
    /* zoomed stencil image revealed by a stencil test */
    glPixelZoom(0.7f, 1.3f);
    glWindowPos2i(44, 62);
    glDrawPixels(20, 20, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sten);
    glPixelZoom(1, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_LESS, 100, 0xff);
    frag_ortho(200, 100);
    frag_flat_quad(40, 58, 62, 92, 1, 1, 1, 1);
}

const struct scene scene_frag_draw_pixels = {
    .name = "frag_draw_pixels", .summary = "glDrawPixels RGBA/RGB/LUMINANCE(_ALPHA), integer and non-integer zooms, clipped, blending, zoomed depth and stencil images",
    .width = 200, .height = 100, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
