/* tex_multitexture — two and three texture units applied in order: unit 0 MODULATE with a mipmapped
 * base texture, unit 1 ADD / DECAL / BLEND with a luminance or RGBA detail texture and its own texture
 * matrix (glActiveTexture + glMatrixMode(GL_TEXTURE)), unit 2 REPLACE with an ALPHA texture, texcoords
 * from glMultiTexCoord2f.  Presses on units chained on the float colour (texture-facts §6) and on
 * per-unit texture stacks and varyings (VARY_TEX0 + 4*unit). */
#include "scene.h"
#include "scene_textures.h"

static void draw(void)
{
    static GLubyte base[32 * 32 * 4], detail[8 * 8 * 4], alpha[16 * 16];
    static const GLubyte a[4] = {200, 160, 120, 255}, b[4] = {90, 60, 40, 255};
    static const GLfloat env[4] = {0.2f, 0.6f, 0.9f, 1.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_checker(base, 32, 32, 4, a, b, 41u);
    tex_noise(detail, 8, 8, 4, 42u);
    tex_noise(alpha, 16, 16, 1, 43u);
    GLuint tex[4];
    glGenTextures(4, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, base);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, detail);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, detail);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(3.0f, 2.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 16, 16, 0, GL_ALPHA, GL_UNSIGNED_BYTE, alpha);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    static const GLenum modes[4] = {GL_ADD, GL_DECAL, GL_BLEND, GL_MODULATE};
    for (int i = 0; i < 8; i++) {
        glViewport((i % 4) * 80, (i / 4) * 80, 80, 80);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, tex[1 + (i & 1)]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[(i / 2) % 4]);
        glActiveTexture(GL_TEXTURE2);
        if (i >= 4)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -2.6f);
        glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(12.0f * (float)i, 0.0f, 0.0f, 1.0f);
        static const float p[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 6; v++) {
            glColor3f(0.6f + 0.4f * p[v][0], 0.8f, 0.6f + 0.4f * p[v][1]);
            glMultiTexCoord2f(GL_TEXTURE0, p[v][0] * 1.5f + 1.5f, p[v][1] * 1.5f + 1.5f);
            glMultiTexCoord2f(GL_TEXTURE1, p[v][0] * 0.5f + 0.5f, p[v][1] * 0.5f + 0.5f);
            glMultiTexCoord2f(GL_TEXTURE2, p[v][1] * 0.5f + 0.5f, p[v][0] * 0.5f + 0.5f);
            glVertex2f(p[v][0], p[v][1]);
        }
        glEnd();
    }
}

const struct scene scene_tex_multitexture = {
    .name = "tex_multitexture",
    .summary = "three texture units in order (MODULATE, ADD/DECAL/BLEND with a texture matrix, ALPHA REPLACE)",
    .width = 320, .height = 160,
    .draw = draw,
};
