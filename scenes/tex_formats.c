/* tex_formats — one quad per internal format (ALPHA4, LUMINANCE4, LUMINANCE4_ALPHA4, LUMINANCE6_ALPHA2,
 * INTENSITY4, RGB5, RGB5_A1, RGBA4, RGBA2, R3_G3_B2, RGB4, RGB10, RGB10_A2, RGBA12, LUMINANCE16, legacy
 * 1..4) over a colour gradient, REPLACE or MODULATE, NEAREST and LINEAR.  Presses on texture-facts §5:
 * llvmpipe's storage choice, quantisation (v*(2^b-1)+127)/255, bit replication back to 8 bits, and the
 * float path for formats wider than 8 bits. */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static const GLint formats[20] = {GL_ALPHA4, GL_LUMINANCE4, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2,
                                      GL_INTENSITY4, GL_RGB5, GL_RGB5_A1, GL_RGBA4, GL_RGBA2, GL_R3_G3_B2,
                                      GL_RGB4, GL_RGB10, GL_RGB10_A2, GL_RGBA12, GL_LUMINANCE16, GL_INTENSITY16,
                                      1, 2, 3, 4};
    static GLubyte img[12 * 12 * 4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_noise(img, 12, 12, 4, 1234u);
    glEnable(GL_TEXTURE_2D);
    GLuint tex[20];
    glGenTextures(20, tex);
    for (int i = 0; i < 20; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i], 12, 12, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        const GLenum f = (i & 1) ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (i & 2) ? GL_MODULATE : GL_REPLACE);
        glViewport((i % 5) * 64, (i / 5) * 64, 64, 64);
        glBegin(GL_TRIANGLES);
        glColor4f(1.0f, 0.2f, 0.4f, 1.0f); glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.9f, -0.9f);
        glColor4f(0.3f, 1.0f, 0.2f, 0.7f); glTexCoord2f(1.0f, 0.0f); glVertex2f(0.9f, -0.9f);
        glColor4f(0.2f, 0.4f, 1.0f, 0.3f); glTexCoord2f(1.0f, 1.0f); glVertex2f(0.9f, 0.9f);
        glColor4f(1.0f, 0.2f, 0.4f, 1.0f); glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.9f, -0.9f);
        glColor4f(0.2f, 0.4f, 1.0f, 0.3f); glTexCoord2f(1.0f, 1.0f); glVertex2f(0.9f, 0.9f);
        glColor4f(0.9f, 0.9f, 0.9f, 0.5f); glTexCoord2f(0.0f, 1.0f); glVertex2f(-0.9f, 0.9f);
        glEnd();
    }
}

const struct scene scene_tex_formats = {
    .name = "tex_formats",
    .summary = "20 internal formats (sized, packed, 16-bit, legacy 1-4), NEAREST/LINEAR, REPLACE/MODULATE",
    .width = 320, .height = 256,
    .draw = draw,
};
