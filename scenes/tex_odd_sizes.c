/* tex_odd_sizes — non-power-of-two textures (13x7, 5x3, 1x9, 17x1, 3x3) with full mipmap chains,
 * REPEAT over texcoords up to 3.5, NEAREST, LINEAR and LINEAR_MIPMAP_LINEAR, in perspective.  Presses on
 * llvmpipe's NPOT REPEAT rules ((int)(min(fract(s), 0.99999994)*n) and the 8-bit
 * lrintf(fract(s)*n*256) form, texture-facts §4) and level sizes max(1, w >> l). */
#include "scene.h"
#include "scene_textures.h"

static void mip_chain(int w, int h, uint32_t seed)
{
    static GLubyte img[17 * 17 * 4];
    for (int level = 0;; level++) {
        tex_noise(img, w, h, 4, seed + (uint32_t)level);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static void draw(void)
{
    static const int sizes[5][2] = {{13, 7}, {5, 3}, {1, 9}, {17, 1}, {3, 3}};
    static const GLenum filters[3] = {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint tex[5];
    glGenTextures(5, tex);
    for (int i = 0; i < 5; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        mip_chain(sizes[i][0], sizes[i][1], 100u * (uint32_t)(i + 1));
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 5; i++)
        for (int f = 0; f < 3; f++) {
            glViewport(i * 64, f * 64, 64, 64);
            glBindTexture(GL_TEXTURE_2D, tex[i]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f ? GL_LINEAR : GL_NEAREST);
            glLoadIdentity();
            glTranslatef(0.0f, 0.0f, -2.5f);
            glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
            glRotatef(10.0f * (float)i, 0.0f, 0.0f, 1.0f);
            tex_quad(-1.0f, -1.0f, 1.0f, 1.0f, 0.0f, -0.25f, -0.5f, 3.5f, 3.0f);
        }
}

const struct scene scene_tex_odd_sizes = {
    .name = "tex_odd_sizes",
    .summary = "NPOT textures 13x7 5x3 1x9 17x1 3x3 with mip chains, REPEAT, three filters, perspective",
    .width = 320, .height = 192,
    .draw = draw,
};
