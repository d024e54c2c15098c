/* tex_subimage — a texture updated in place: glTexSubImage2D patches (RGB, LUMINANCE and BGRA client
 * data, with UNPACK_ROW_LENGTH, SKIP_PIXELS/ROWS and alignment 1), a glTexSubImage2D into a mipmap
 * level, then glCopyTexSubImage2D from the framebuffer; the texture is drawn after each step.  Presses
 * on the pixel unpacker's layouts and on sub-image stores into llvmpipe's storage. */
#include "scene.h"
#include "scene_textures.h"

static void show(int slot)
{
    glViewport((slot % 3) * 80, (slot / 3) * 80, 80, 80);
    glEnable(GL_TEXTURE_2D);
    tex_quad(-0.95f, -0.95f, 0.95f, 0.95f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    glDisable(GL_TEXTURE_2D);
}

static void draw(void)
{
    static GLubyte base[32 * 32 * 4], patch[20 * 20 * 4];
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_rings(base, 32, 32);
    tex_noise(patch, 20, 20, 4, 31u);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    show(0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 5, 7, 9, GL_RGB, GL_UNSIGNED_BYTE, patch);
    show(1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 20);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 14, 10, 11, 13, GL_LUMINANCE, GL_UNSIGNED_BYTE, patch);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 20, 20, 12, 12, GL_BGRA, GL_UNSIGNED_BYTE, patch);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    show(2);
    glTexSubImage2D(GL_TEXTURE_2D, 1, 2, 2, 9, 6, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    show(3);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glFlush();
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 10, 10, 24, 20);
    show(4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 32, GL_RGBA, GL_UNSIGNED_SHORT, patch);
    show(5);
}

const struct scene scene_tex_subimage = {
    .name = "tex_subimage",
    .summary = "glTexSubImage2D with row length/skips/BGRA/LUMINANCE/ushort, level update, glCopyTexSubImage2D",
    .width = 240, .height = 160,
    .draw = draw,
};
