/* tex_lines_points — textured lines (widths 1 to 4) and points (sizes 1 to 8) in perspective with a
 * mipmapped texture (GL_LINEAR_MIPMAP_LINEAR) and MODULATE.  Presses on texture LOD for non-triangle
 * primitives: a line's per-quad derivatives come from its own attribute planes (evaluated at quad
 * pixels off the line), a point's texcoord is constant so it is always magnified. */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte img[64 * 64 * 4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_noise(img, 64, 64, 4, 555u);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    uint32_t seed = 2024u;
    for (int i = 0; i < 40; i++) {
        glLineWidth((float)(1 + i % 4));
        glBegin(GL_LINES);
        for (int v = 0; v < 2; v++) {
            const float w = scene_rand_range(&seed, 1.2f, 4.0f);
            const float s = scene_rand_range(&seed, -3.0f, 3.0f);
            const float t = scene_rand_range(&seed, -3.0f, 3.0f);
            const float x = scene_rand_range(&seed, -0.9f, 0.9f);
            const float y = scene_rand_range(&seed, -0.65f, 0.65f);
            glColor3f(0.6f + 0.4f * (float)v, 0.9f, 1.0f - 0.4f * (float)v);
            glTexCoord2f(s, t);
            glVertex3f(x * w, y * w, -w);
        }
        glEnd();
    }
    for (int i = 0; i < 24; i++) {
        glPointSize((float)(1 + i % 8));
        const float w = scene_rand_range(&seed, 1.2f, 4.0f);
        const float s = scene_rand_range(&seed, -3.0f, 3.0f);
        const float t = scene_rand_range(&seed, -3.0f, 3.0f);
        const float x = scene_rand_range(&seed, -0.9f, 0.9f);
        const float y = scene_rand_range(&seed, -0.65f, 0.65f);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glTexCoord2f(s, t);
        glVertex3f(x * w, y * w, -w);
        glEnd();
    }
}

const struct scene scene_tex_lines_points = {
    .name = "tex_lines_points",
    .summary = "mipmapped textured lines (widths 1-4) and points (sizes 1-8) in perspective",
    .width = 256, .height = 192,
    .draw = draw,
};
