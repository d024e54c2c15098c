/* tex_checker_horizon — a checkerboard plane receding to the horizon under glFrustum, drawn six times
 * (one viewport each) with every minification filter (GL_NEAREST .. GL_LINEAR_MIPMAP_LINEAR), mipmaps
 * from gluBuild2DMipmaps.  Presses on the per-quad LOD (rho² from the 2x2 quad, including pixels outside
 * the triangle), the piecewise-linear log2, the min/mag switch at lambda 0, the 8-bit mip blend with a
 * truncated weight and the perspective-correct texcoord divided by q (llvmpipe-texture-facts §2, §3). */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte img[64 * 64 * 4];
    static const GLubyte a[4] = {235, 235, 225, 255}, b[4] = {30, 60, 140, 255};
    static const GLenum filters[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    glClearColor(0.55f, 0.7f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tex_checker(img, 64, 64, 8, a, b, 11u);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.4, 0.4, 0.5, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(8.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, -1.0f, 0.0f);
    for (int i = 0; i < 6; i++) {
        glViewport((i % 3) * 100, (i / 3) * 80, 100, 80);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[i]);
        glBegin(GL_TRIANGLES);
        glTexCoord2f(-12.0f, 0.0f);  glVertex3f(-30.0f, 0.0f, -1.0f);
        glTexCoord2f(12.0f, 0.0f);   glVertex3f(30.0f, 0.0f, -1.0f);
        glTexCoord2f(12.0f, 24.0f);  glVertex3f(30.0f, 0.0f, -59.0f);
        glTexCoord2f(-12.0f, 0.0f);  glVertex3f(-30.0f, 0.0f, -1.0f);
        glTexCoord2f(12.0f, 24.0f);  glVertex3f(30.0f, 0.0f, -59.0f);
        glTexCoord2f(-12.0f, 24.0f); glVertex3f(-30.0f, 0.0f, -59.0f);
        glEnd();
    }
}

const struct scene scene_tex_checker_horizon = {
    .name = "tex_checker_horizon",
    .summary = "checkerboard plane to the horizon, all six minification filters, gluBuild2DMipmaps",
    .width = 300, .height = 160, .depth_bits = 24,
    .draw = draw,
};
