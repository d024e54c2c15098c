/* tex_lod_controls — a plane receding in perspective with a mip chain of distinct level colours, drawn
 * under GL_TEXTURE_BASE_LEVEL/MAX_LEVEL, GL_TEXTURE_MIN_LOD/MAX_LOD (including MIN > MAX), the texture
 * LOD bias and glTexEnv(GL_TEXTURE_FILTER_CONTROL) bias, NEAREST and LINEAR mip filters.  Presses on
 * texture-facts §3.2-§3.3: bias quantised to 1/256, min_lod = max(MIN_LOD, 0), the clamps applied only
 * when they bind, and level selection between BASE and the last level. */
#include "scene.h"
#include "scene_textures.h"

struct lod_case {
    GLenum min_filter;
    GLint base, max_level;
    GLfloat min_lod, max_lod, bias, unit_bias;
};

static void draw(void)
{
    static const struct lod_case cases[8] = {
        {GL_NEAREST_MIPMAP_NEAREST, 0, 1000, -1000.0f, 1000.0f, 0.0f, 0.0f},
        {GL_LINEAR_MIPMAP_LINEAR, 0, 1000, -1000.0f, 1000.0f, 0.0f, 0.0f},
        {GL_NEAREST_MIPMAP_LINEAR, 2, 4, -1000.0f, 1000.0f, 0.0f, 0.0f},
        {GL_LINEAR_MIPMAP_NEAREST, 0, 1000, 1.5f, 3.25f, 0.0f, 0.0f},
        {GL_LINEAR_MIPMAP_LINEAR, 0, 1000, -1000.0f, 1000.0f, 1.3f, 0.0f},
        {GL_NEAREST_MIPMAP_NEAREST, 1, 1000, -1000.0f, 1000.0f, -0.7f, 0.45f},
        {GL_LINEAR_MIPMAP_LINEAR, 0, 1000, 2.5f, 1.0f, 0.0f, 0.0f},
        {GL_LINEAR_MIPMAP_LINEAR, 0, 1000, -1000.0f, 1000.0f, 0.0f, -1.2f},
    };
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    tex_upload_level_colours(64, 64, 21u);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.8f, 0.0f);
    for (int i = 0; i < 8; i++) {
        const struct lod_case *c = &cases[i];
        glViewport((i % 4) * 80, (i / 4) * 100, 80, 100);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, c->min_filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, c->base);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, c->max_level);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, c->min_lod);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, c->max_lod);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, c->bias);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, c->unit_bias);
        glBegin(GL_TRIANGLES);
        glTexCoord2f(0.0f, 0.0f);  glVertex3f(-3.0f, 0.0f, -0.6f);
        glTexCoord2f(3.0f, 0.0f);  glVertex3f(3.0f, 0.0f, -0.6f);
        glTexCoord2f(3.0f, 30.0f); glVertex3f(3.0f, 0.0f, -39.0f);
        glTexCoord2f(0.0f, 0.0f);  glVertex3f(-3.0f, 0.0f, -0.6f);
        glTexCoord2f(3.0f, 30.0f); glVertex3f(3.0f, 0.0f, -39.0f);
        glTexCoord2f(0.0f, 30.0f); glVertex3f(-3.0f, 0.0f, -39.0f);
        glEnd();
    }
}

const struct scene scene_tex_lod_controls = {
    .name = "tex_lod_controls",
    .summary = "BASE/MAX_LEVEL, MIN/MAX_LOD (also MIN > MAX), LOD bias and FILTER_CONTROL bias on coloured levels",
    .width = 320, .height = 200,
    .draw = draw,
};
