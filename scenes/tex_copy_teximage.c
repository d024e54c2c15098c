/* tex_copy_teximage — render a coloured scene, capture it with glCopyTexImage2D (RGB and LUMINANCE
 * internal formats, a region partly outside the buffer is avoided), clear, and draw the captured
 * textures on rotated quads, LINEAR with MODULATE; glCopyTexImage1D feeds a 1D texture from one row.
 * Presses on framebuffer reads in GL window coordinates (bottom row first) into llvmpipe's storage. */
#include "scene.h"
#include "scene_textures.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(33.0f, 1.0f, 2.0f, 0.5f);
    shape_cube(GL_QUADS, 1.0f, 0.4f, 0.1f);
    glFlush();
    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 40, 128, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 50, 50, 64, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 40, 96, 64, 0);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glLoadIdentity();
        glTranslatef(i ? 0.45f : -0.45f, 0.35f, 0.0f);
        glRotatef(i ? -20.0f : 15.0f, 0.0f, 0.0f, 1.0f);
        glColor3f(1.0f, 0.9f, i ? 0.6f : 1.0f);
        tex_quad(-0.45f, -0.35f, 0.45f, 0.35f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    }
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    tex_quad(-0.9f, -0.9f, 0.9f, -0.2f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f);
}

const struct scene scene_tex_copy_teximage = {
    .name = "tex_copy_teximage",
    .summary = "glCopyTexImage2D (RGB, LUMINANCE) and glCopyTexImage1D of a rendered cube, drawn back",
    .width = 192, .height = 192, .depth_bits = 24,
    .draw = draw,
};
