/* tex_projective — projective texturing: glTexCoord4f with q != 1 at the vertices (a slide projected
 * onto a tilted quad), plus a texture matrix with a perspective row, LINEAR_MIPMAP_LINEAR.  Presses on
 * the texcoord divided by the interpolated q at every quad pixel, s * (1.0f / q) (texture-facts §2), and
 * on the LOD of projected coordinates. */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte img[32 * 32 * 4];
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_rings(img, 32, 32);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);

    glViewport(0, 0, 128, 128);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(-30.0f, 1.0f, 0.2f, 0.0f);
    static const float q[4] = {1.0f, 2.5f, 0.6f, 1.7f};
    static const float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const int tri[6] = {0, 1, 2, 0, 2, 3};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 6; k++) {
        const int v = tri[k];
        glTexCoord4f(st[v][0] * q[v], st[v][1] * q[v], 0.0f, q[v]);
        glVertex2f(xy[v][0], xy[v][1]);
    }
    glEnd();

    glViewport(128, 0, 128, 128);
    static const GLfloat proj[16] = {1, 0, 0, 0.35f, 0, 1, 0, -0.2f, 0, 0, 1, 0, 0, 0, 0, 1};
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 0.3f, 1.0f, 0.0f);
    tex_quad(-1.0f, -1.0f, 1.0f, 1.0f, 0.0f, -0.5f, -0.5f, 2.0f, 2.0f);
}

const struct scene scene_tex_projective = {
    .name = "tex_projective",
    .summary = "projective texcoords (q != 1 per vertex) and a texture matrix with a perspective row",
    .width = 256, .height = 128,
    .draw = draw,
};
