/* tex_matrix_anim — eight frames of a texture-matrix animation: glRotatef, glTranslatef and glScalef on
 * the GL_TEXTURE stack (pushed and popped) around the same quad, REPEAT and LINEAR_MIPMAP_NEAREST.
 * Presses on the texture matrix applied in the vertex stage as MUL + 3 MAD only when it is not the
 * identity (texture-facts §7), and on the texture stack of the active unit. */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte img[32 * 32 * 4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_rings(img, 32, 32);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int frame = 0; frame < 8; frame++) {
        glViewport((frame % 4) * 64, (frame / 4) * 64, 64, 64);
        glMatrixMode(GL_TEXTURE);
        glPushMatrix();
        glTranslatef(0.5f, 0.5f, 0.0f);
        glRotatef(22.5f * (float)frame, 0.0f, 0.0f, 1.0f);
        glScalef(1.0f + 0.4f * (float)frame, 1.0f + 0.25f * (float)frame, 1.0f);
        glTranslatef(-0.5f + 0.07f * (float)frame, -0.5f, 0.0f);
        glMatrixMode(GL_MODELVIEW);
        tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
        glMatrixMode(GL_TEXTURE);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    }
}

const struct scene scene_tex_matrix_anim = {
    .name = "tex_matrix_anim",
    .summary = "texture-matrix animation: glRotatef/glScalef/glTranslatef on GL_TEXTURE, eight frames",
    .width = 256, .height = 128,
    .draw = draw,
};
