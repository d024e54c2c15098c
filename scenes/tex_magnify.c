/* tex_magnify — an 8x8 noise texture and a 4x2 one magnified across the buffer with GL_NEAREST and
 * GL_LINEAR, slightly rotated and in perspective.  Presses on the AoS 8.8 coordinates
 * (lrintf(s * width*256) - 128), the pmulhrsw-style lerp s then t, and floor() for NEAREST
 * (llvmpipe-facts §4 Texturing, texture-facts §3.5). */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte img[8 * 8 * 4], small[4 * 2 * 4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_noise(img, 8, 8, 4, 5u);
    tex_noise(small, 4, 2, 4, 6u);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, small);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.5, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 4; i++) {
        glViewport((i % 2) * 120, (i / 2) * 80, 120, 80);
        glBindTexture(GL_TEXTURE_2D, tex[i / 2]);
        const GLenum f = (i % 2) ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -2.2f);
        glRotatef(17.0f + 9.0f * (float)i, 0.3f, 0.4f, 1.0f);
        tex_quad(-1.0f, -1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    }
}

const struct scene scene_tex_magnify = {
    .name = "tex_magnify",
    .summary = "8x8 and 4x2 textures magnified, NEAREST and LINEAR, rotated in perspective",
    .width = 240, .height = 160,
    .draw = draw,
};
