/* tex_wrap_modes — a 4x4 grid of quads with texcoords in [-1.3, 2.2], one per (WRAP_S, WRAP_T) pair of
 * GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, LINEAR filtering and a border colour
 * outside [0,1].  GL_CLAMP or MIRRORED_REPEAT on either axis moves the lookup to llvmpipe's float path
 * (texture-facts §1, §4): border colour clamped per tap, mirror(), float lerps.  The right half repeats
 * the grid with a 13x7 (non-power-of-two) texture and NEAREST. */
#include "scene.h"
#include "scene_textures.h"

static const GLenum wraps[4] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT};

static void grid(int x0, GLenum filter)
{
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            glViewport(x0 + i * 56, j * 56, 56, 56);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[i]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[j]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
            tex_quad(-0.95f, -0.95f, 0.95f, 0.95f, 0.0f, -1.3f, -1.1f, 2.2f, 2.05f);
        }
}

static void draw(void)
{
    static GLubyte img[16 * 8 * 4], odd[13 * 7 * 4];
    static const GLfloat border[4] = {1.2f, 0.35f, -0.1f, 0.8f};
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_rings(img, 16, 8);
    tex_noise(odd, 13, 7, 4, 77u);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 13, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, odd);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    grid(0, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    grid(224, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glViewport(0, 0, 448, 224);
}

const struct scene scene_tex_wrap_modes = {
    .name = "tex_wrap_modes",
    .summary = "every WRAP_S x WRAP_T pair, LINEAR 16x8 and NEAREST 13x7, border colour out of range",
    .width = 448, .height = 224,
    .draw = draw,
};
