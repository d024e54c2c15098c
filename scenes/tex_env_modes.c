/* tex_env_modes — every texture environment (MODULATE, DECAL, REPLACE, BLEND, ADD; columns) on every
 * base format (RGBA, RGB, ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY; rows), over smoothly coloured
 * triangles with a float env colour.  Presses on texture-facts §6: the COMBINE forms per base format,
 * float arithmetic per fragment (INTERPOLATE as a*c + b*(1-c), ADD saturated), then RNE to 8 bits. */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static const GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD};
    static const GLint formats[6] = {GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY};
    static const GLfloat env[4] = {0.9f, 0.45f, 0.15f, 0.6f};
    static GLubyte img[16 * 16 * 4];
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_rings(img, 16, 16);
    GLuint tex[6];
    glGenTextures(6, tex);
    for (int f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    uint32_t seed = 99u;
    for (int f = 0; f < 6; f++)
        for (int m = 0; m < 5; m++) {
            glViewport(m * 48, f * 40, 48, 40);
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
            glBegin(GL_TRIANGLES);
            for (int v = 0; v < 6; v++) {
                static const float p[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
                const float r = scene_rand_range(&seed, 0.0f, 1.0f);
                const float g = scene_rand_range(&seed, 0.0f, 1.0f);
                const float b = scene_rand_range(&seed, 0.0f, 1.0f);
                const float a = scene_rand_range(&seed, 0.0f, 1.0f);
                glColor4f(r, g, b, a);
                glTexCoord2f(p[v][0] * 0.6f + 0.5f, p[v][1] * 0.7f + 0.5f);
                glVertex2f(p[v][0], p[v][1]);
            }
            glEnd();
        }
}

const struct scene scene_tex_env_modes = {
    .name = "tex_env_modes",
    .summary = "5 texture environments x 6 base formats, smooth colours, float env colour",
    .width = 240, .height = 240,
    .draw = draw,
};
